# cmocka tests of libtitan3d's pipeline stages against independently
# computed values; no X server needed.
t3d_cmocka = dependency('cmocka')
# exact: the fast paths against the code they replaced, bit for bit
foreach part : ['matrix', 'light', 'clip', 'setup', 'pack', 'exact']
  test('t3d_' + part,
    executable('test_t3d_' + part, 'test_t3d_' + part + '.c',
      c_args : t3d_c_args,
      dependencies : [t3d_core_dep, t3d_cmocka]),
    suite : 'unit_t3d', timeout : 120)
endforeach

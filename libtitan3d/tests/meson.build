# cmocka tests of libtitan3d's pipeline stages against independently
# computed values; no X server needed.
t3d_cmocka = dependency('cmocka')
foreach part : ['matrix', 'light', 'clip', 'setup', 'pack']
  test('t3d_' + part,
    executable('test_t3d_' + part, 'test_t3d_' + part + '.c',
      dependencies : [t3d_core_dep, t3d_cmocka]),
    suite : 'unit_t3d', timeout : 120)
endforeach

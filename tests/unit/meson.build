# cmocka unit tests of the board, one executable per board part.
cmocka_dep = dependency('cmocka')
hwemu_priv_inc = include_directories('../../hwemu')

unit_parts = ['board', 'pixmem', 'iop', 'dma', 'ipe_scan', 'ipe_interp',
  'pixel_logic', 'pce', 'ramdac', 'video', 'cmdbuf', 'paths', 'tables', 'texture', 'ipe_shade', 'ipe_line', 'ipe_sphere', 'compositing', 'multipass', 'engine', 'wid_pseudo', 'pattern', 'display_buffers']

foreach part : unit_parts
  exe = executable('test_' + part,
    'test_' + part + '.c', 'test_util.c',
    include_directories : hwemu_priv_inc,
    dependencies : [hwemu_dep, cmocka_dep],
  )
  test(part, exe, suite : 'unit', timeout : 300)
  if part == 'paths'
    # the scalar pixel loops too, where the host has the SIMD ones
    test(part + '_scalar', exe, suite : 'unit', timeout : 300,
         env : ['TITAN_SIMD=0'])
  endif
endforeach

# The cycle model against the paper's Table 1 (the rows of bench/table1.c).
test_model = executable('test_model',
  'test_model.c', 'test_util.c', '../../bench/table1.c',
  include_directories : [hwemu_priv_inc, include_directories('../../bench')],
  dependencies : [hwemu_dep, cmocka_dep, m_dep],
)
test('model', test_model, suite : 'unit', timeout : 300)

# COMPOSITE (ISA 3) against pixman itself, the stock Xvfb's arithmetic.
pixman_unit_dep = dependency('pixman-1', required : false)
if pixman_unit_dep.found()
  test_render_composite = executable('test_render_composite',
    'test_render_composite.c', 'test_util.c',
    include_directories : hwemu_priv_inc,
    dependencies : [hwemu_dep, cmocka_dep, pixman_unit_dep],
  )
  test('render_composite', test_render_composite, suite : 'unit',
       timeout : 300)
endif

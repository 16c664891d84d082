# hwemu: the Stardent 3000 rendering engine as a static library (no X).
hwemu_inc = include_directories('include')

hwemu_lib = static_library('hwemu',
  'board.c',
  'pixmem.c',
  'iop.c',
  'iop_check.c',
  'iop_regs.c',
  'iop_draw2d.c',
  'iop_poly.c',
  'iop_dma.c',
  'iop_quad.c',
  'iop_tables.c',
  'tables.c',
  'pattern.c',
  'ipe_shade.c',
  'texture.c',
  'dma.c',
  'ipe_scan.c',
  'ipe_interp.c',
  'pixel_logic.c',
  'pce.c',
  'ramdac.c',
  'video.c',
  'stats.c',
  'cmdbuf.c',
  'render_fast.c',
  'render_ref.c',
  include_directories : hwemu_inc,
  dependencies : [m_dep],
  c_args : cc.get_supported_arguments(['-O3']),
)

hwemu_dep = declare_dependency(
  include_directories : hwemu_inc,
  link_with : hwemu_lib,
  dependencies : [m_dep],
)

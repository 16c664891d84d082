# Xtitan: our DDX (this directory and ext3d/) plus xlib_ops, linked with the
# xorg-server subproject's libraries as hw/vfb links Xvfb.

titan3d_inc = include_directories('../proto')

xtitan_sources = files(
  'titan_args.c',
  'titan_border8.c',
  'titan_cmap.c',
  'titan_dbe.c',
  'titan_input.c',
  'titan_monitor.c',
  'titan_output.c',
  'titan_randr.c',
  'titan_redirect8.c',
  'titan_render8.c',
  'titan_screen.c',
  'titan_stereo.c',
  'titan_stereo_ext.c',
  'titan_video.c',
  'titan_visuals.c',
  'ext3d/titan3d.c',
  'ext3d/titan3d_context.c',
  'ext3d/titan3d_pseudo.c',
  'ext3d/titan3d_query.c',
  'ext3d/titan3d_reloc.c',
  'ext3d/titan3d_reloc_2d.c',
  'ext3d/titan3d_reloc_3d.c',
  'ext3d/titan3d_submit.c',
  'ext3d/titan3d_tables.c',
  'ext3d/titan3d_swap.c',
)
xtitan_args = get_option('planted_overread') ? ['-DTITAN_PLANTED_OVERREAD'] : []

xtitan = executable('Xtitan',
  xtitan_sources, xlib_ops_sources,
  include_directories : [titan3d_inc, include_directories('../xlib_ops')],
  dependencies : [xserver_dep, hwemu_dep, m_dep, thread_dep],
  c_args : xtitan_args,
  link_with : xserver_libs,
  install : true,
)

install_man('../man/Xtitan.1')

python3 = find_program('python3', required : false)
if python3.found()
  test('titan3d-protocol', python3,
    args : [files('ext3d/test_titan3d.py'), xtitan.full_path()],
    depends : xtitan, timeout : 60)
endif

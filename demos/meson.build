# issue 8: demos of libtitan3d. Each takes -display NAME, animates until
# its window is closed, and with --frames N --screenshot FILE draws N
# frames, writes the window's pixels as PNG and exits 0.
png_t3d = dependency('libpng', required : false)
if is_variable('libtitan3d_dep') and png_t3d.found()
  demo_lib = static_library('t3d_demo', 'demo.c', 'teapot_data.c', 'bezier.c',
    'shapes.c', 'figure1_scene.c',
    dependencies : [libtitan3d_dep, png_t3d, m_dep])
  demo_dep = declare_dependency(link_with : demo_lib,
    dependencies : [libtitan3d_dep, png_t3d, m_dep])
  foreach d : ['teapot', 'wireframe', 'molecule', 'texture', 'lookup2d',
      'transparency', 'fsaa', 'shadows', 'csg', 'radiosity', 'figure1',
      'pseudocolor']
    executable(d, d + '.c', dependencies : demo_dep, install : true)
  endforeach
endif

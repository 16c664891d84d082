# issue 8: the X client benchmarks of scripts/bench --3d (not tests). This
# file is read after libtitan3d and the server (top-level meson.build),
# since bench/meson.build comes before them. Sources are in bench/.
if is_variable('libtitan3d_dep')
  xext_bench = dependency('xext', required : false)
  t3d_bench = executable('t3d_bench',
    '../t3d_bench.c', '../t3d_raw.c', '../t3d_reply.c', '../t3d_scene.c',
    '../t3d_scene_lib.c', '../t3d_scene_pkt.c',
    include_directories : include_directories('../../proto'),
    dependencies : [libtitan3d_dep, hwemu_dep, xext_bench, m_dep],
  )
  # the multi-pass algorithms of §4.7-§4.11 (issue 9), with the demos'
  # closed meshes
  t3d_mp_bench = executable('t3d_mp_bench',
    '../t3d_mp_bench.c', '../t3d_reply.c', '../../demos/shapes.c',
    '../../demos/figure1_scene.c',
    include_directories : include_directories('../../proto', '../../demos'),
    dependencies : [libtitan3d_dep, x11_t3d, m_dep],
  )
endif

# the same triangle and line workloads through Mesa (GLX, OpenGL 1.x)
gl_bench_dep = dependency('gl', required : false)
x11_bench = dependency('x11', required : false)
if gl_bench_dep.found() and x11_bench.found()
  gl_bench = executable('gl_bench', '../gl_bench.c', '../t3d_scene.c',
    include_directories : include_directories('../../libtitan3d'),
    dependencies : [gl_bench_dep, x11_bench, hwemu_dep, m_dep],
  )
endif

# the PNG bar plot of scripts/bench --3d
png_bench = dependency('libpng', required : false)
if png_bench.found()
  bench_plot = executable('bench_plot', '../bench_plot.c', '../bench_font.c',
    dependencies : [png_bench, m_dep],
  )
endif

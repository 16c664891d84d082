# The differential test client (see README.md). Needs libX11 and libpng;
# run it through tests/diff/run, which starts both servers.
xdiff_exe = executable('xdiff',
  'xdiff.c', 'target.c', 'scene.c', 'gcgen.c', 'ops.c', 'compare.c', 'png.c',
  'render.c', 'cmap.c',
  dependencies : [dependency('x11'), dependency('xrender'), dependency('libpng'), m_dep],
  install : false)

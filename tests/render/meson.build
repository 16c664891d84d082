# RENDER clients (tests/render/run): a cairo xlib client, when cairo is
# there (Debian's libcairo2-dev, scripts/setup).
cairo_dep = dependency('cairo-xlib', required : false)
if cairo_dep.found()
  executable('cairo_client', 'cairo_client.c',
    dependencies : [cairo_dep, dependency('x11')],
    install : false)
endif

# Triangles, TriStrip, TriFan, Trapezoids and AddTraps (tests/render/run)
executable('shapes_client', 'shapes_client.c',
  dependencies : [dependency('x11'), dependency('xrender')],
  install : false)

# RENDER on an 8-bit PseudoColor window (tests/render/run, issue 11)
executable('render8_client', 'render8_client.c',
  dependencies : [dependency('x11'), dependency('xrender')],
  install : false)

# xlib_ops: X drawing semantics -> engine packets. Compiled into Xtitan by
# the DDX's meson.build (it needs the xserver's include directories).
xlib_ops_sources = files(
  'xo_arc.c',
  'xo_bitmap.c',
  'xo_copy.c',
  'xo_depth8.c',
  'xo_engine.c',
  'xo_fill.c',
  'xo_gc.c',
  'xo_glyph.c',
  'xo_image.c',
  'xo_line.c',
  'xo_pattern.c',
  'xo_rect.c',
  'xo_render.c',
  'xo_render_composite.c',
  'xo_render_glyphs.c',
  'xo_render_traps.c',
  'xo_reqnames.c',
  'xo_reqstats.c',
  'xo_screen.c',
  'xo_wid.c',
  'xo_wideline.c',
)
xlib_ops_inc = include_directories('.')

# xlib_ops: X drawing semantics to engine packets. Compiled into Xtitan by
# ddx/meson.build, with xserver_dep and hwemu_dep. Filled in by xlib_ops.
xlib_ops_sources = files()

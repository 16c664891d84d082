project('xtitan', 'c',
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>= 1.0',
  default_options : [
                     # gnu11: C11 plus the GNU names; the xorg-server subproject's
                     # configure checks run with this project's c_std, and in strict
                     # c11 they miss SO_PEERCRED, typeof, strndup and the input thread
                     'c_std=gnu11', 'warning_level=2', 'buildtype=debugoptimized',
                     'b_ndebug=if-release'])

cc = meson.get_compiler('c')
add_project_arguments('-D_GNU_SOURCE', language : 'c')
add_project_arguments(cc.get_supported_arguments(['-Wshadow', '-Wno-unused-parameter',
  '-Wmissing-prototypes', '-Wstrict-prototypes']), language : 'c')

thread_dep = dependency('threads')
m_dep = cc.find_library('m', required : false)

subdir('hwemu')
subdir('bench')
subdir('tests/unit')
subdir('tests/diff')
subdir('tests/fuzz')
# issue 8: the TITAN-3D client library (its pipeline tests need no server)
subdir('libtitan3d')

# The X server (issue 3): Xtitan, its TITAN-3D extension and its tools, when
# the xorg-server subproject is there (option 'server', scripts/unpack-xserver).
subdir('ddx/xserver')
if xserver_found
  subdir('xlib_ops')
  subdir('ddx')
  subdir('tools')
  subdir('tests/render')
  subdir('tests/stats')
endif
# issue 8: libtitan3d's integration client and demos (libX11, libXext)
subdir('tests/t3d')
subdir('demos')
# issue 8: the 3D benchmark clients (scripts/bench --3d), after libtitan3d
subdir('bench/t3d')

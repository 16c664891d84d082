project('xtitan', 'c',
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>= 1.0',
  default_options : ['c_std=c11', 'warning_level=2', 'buildtype=debugoptimized',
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

# libtitan3d (issue 8): the TITAN-3D client library, the host pipeline of
# §5 one stage per file. The stages without X (t3d_core) are a static
# library the unit tests link; the shared library adds the protocol and
# the API and needs libX11 and libXext.
t3d_core = static_library('t3d_core',
  't3d_matrix.c',
  't3d_light.c',
  't3d_clip.c',
  't3d_setup.c',
  't3d_pack.c',
  dependencies : [hwemu_dep, m_dep],
  pic : true,
)
t3d_core_dep = declare_dependency(
  link_with : t3d_core,
  include_directories : include_directories('.'),
  dependencies : [hwemu_dep, m_dep],
)

subdir('tests')

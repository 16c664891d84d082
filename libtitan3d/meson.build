# libtitan3d (issue 8): the TITAN-3D client library, the host pipeline of
# §5 one stage per file. The stages without X (t3d_core) are a static
# library the unit tests link; the shared library adds the protocol and
# the API and needs libX11 and libXext.
# -ffp-contract=off: every product and sum rounded on its own, as written,
# whatever the target (no fused multiply-adds on an FMA machine), so the
# packets' bits do not depend on the compiler's choices (the SSE2 paths of
# t3d_pipe.h and t3d_setup.c give the scalar code's bits only so)
t3d_c_args = cc.get_supported_arguments(['-ffp-contract=off'])
t3d_core = static_library('t3d_core',
  't3d_matrix.c',
  't3d_light.c',
  't3d_clip.c',
  't3d_setup.c',
  't3d_pack.c',
  c_args : t3d_c_args,
  dependencies : [hwemu_dep, m_dep],
  pic : true,
)
t3d_core_dep = declare_dependency(
  link_with : t3d_core,
  include_directories : include_directories('.'),
  dependencies : [hwemu_dep, m_dep],
)

subdir('tests')

x11_t3d = dependency('x11', required : false)
xext_t3d = dependency('xext', required : false)
if x11_t3d.found() and xext_t3d.found()
  t3d_map = meson.current_source_dir() / 'libtitan3d.map'
  libtitan3d = shared_library('titan3d',
    't3d_wire.c',
    't3d_context.c',
    't3d_api.c',
    't3d_prim.c',
    't3d_linetab.c',
    't3d_sphere.c',
    't3d_texture.c',
    't3d_pseudo.c',
    't3d_summed_area.c',
    't3d_composite.c',
    't3d_antialias.c',
    't3d_multipass.c',
    't3d_transparency.c',
    't3d_shadow.c',
    't3d_csg.c',
    't3d_radiosity.c',
    link_whole : t3d_core,
    c_args : t3d_c_args,
    include_directories : include_directories('../proto'),
    dependencies : [hwemu_dep, m_dep, x11_t3d, xext_t3d],
    link_args : ['-Wl,--version-script=' + t3d_map],
    link_depends : t3d_map,
    version : '1.0.0',
    soversion : '1',
    install : true,
  )
  install_headers('titan3d.h')
  libtitan3d_dep = declare_dependency(
    link_with : libtitan3d,
    include_directories : include_directories('.'),
    dependencies : [x11_t3d],
  )
  import('pkgconfig').generate(libtitan3d,
    name : 'libtitan3d',
    description : 'TITAN-3D client library: the Stardent 3000 host pipeline on Xtitan',
    version : '1.0.0',
    requires_private : ['x11', 'xext'],
  )
  install_man('../man/libtitan3d.3')
endif

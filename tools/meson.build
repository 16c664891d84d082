# Client tools for a running Xtitan: titanstat (board statistics) and
# titanshot (monitor image to PNG), over the TITAN-3D extension.
x11_dep = dependency('x11', required : get_option('server'))
png_dep = dependency('libpng', required : get_option('server'))

if x11_dep.found()
  titan3d_client = static_library('titan3d_client', 'titan3d_client.c',
    include_directories : include_directories('../proto'),
    dependencies : x11_dep)
  titan3d_client_dep = declare_dependency(
    link_with : titan3d_client,
    include_directories : include_directories('.', '../proto'),
    dependencies : x11_dep)

  executable('titanstat', 'titanstat.c',
    dependencies : [titan3d_client_dep, hwemu_dep], install : true)
  if png_dep.found()
    executable('titanshot', 'titanshot.c',
      dependencies : [titan3d_client_dep, png_dep], install : true)
  endif
endif

# The xorg-server dependency (DESIGN.md): Debian's xorg-server-source as a
# subproject, configured the way Debian builds Xvfb, minus what a virtual
# framebuffer does not use. Our DDX links its internal static libraries the
# way hw/vfb/meson.build does. Sets xserver_found, xserver_dep and
# xserver_libs for xlib_ops/ and ddx/.

# Debian's compiled-in defaults (strings /usr/bin/Xvfb): above all the font
# path, whose order decides which helvetica a client gets.
debian_font_path = ','.join([
  '/usr/share/fonts/X11/misc',
  '/usr/share/fonts/X11/cyrillic',
  '/usr/share/fonts/X11/100dpi/:unscaled',
  '/usr/share/fonts/X11/75dpi/:unscaled',
  '/usr/share/fonts/X11/Type1',
  '/usr/share/fonts/X11/100dpi',
  '/usr/share/fonts/X11/75dpi',
  'built-ins',
])

xserver_proj = subproject('xorg-server', required : get_option('server'),
  default_options : [
    'default_font_path=' + debian_font_path,
    'xkb_dir=/usr/share/X11/xkb',
    'xkb_output_dir=/var/lib/xkb',
    'xkb_bin_dir=/usr/bin',
    # no hardware, no other servers, no GL
    'xorg=false', 'xephyr=false', 'xnest=false', 'xvfb=false',
    'xwin=false', 'xquartz=false', 'glamor=false', 'glx=false',
    'udev=false', 'udev_kms=false', 'hal=false', 'systemd_logind=false',
    'dri1=false', 'dri2=false', 'dri3=false', 'drm=false',
    'pciaccess=false', 'int10=false', 'vgahw=false', 'dga=false',
    'linux_apm=false', 'linux_acpi=false', 'xf86-input-inputtest=false',
    'xselinux=false', 'secure-rpc=false', 'libunwind=false',
    'docs=false', 'devel-docs=false', 'docs-pdf=false',
    # Debian's Xvfb offers SECURITY
    'xcsecurity=true',
    # their code, their warnings: keep our build log about our code
    'warning_level=0', 'werror=false', 'c_std=gnu99',
  ])

xserver_found = xserver_proj.found()
if xserver_found
  xserver_version = '.'.join([xserver_proj.get_variable('major').to_string(),
                              xserver_proj.get_variable('minor').to_string(),
                              xserver_proj.get_variable('patch').to_string()])
  deb = run_command('dpkg-query', '-W', '-f=${Version}', 'xorg-server-source',
                    check : false)
  deb_version = deb.returncode() == 0 ? deb.stdout().strip() : 'unknown'
  message('Xtitan: building against xorg-server @0@ (Debian xorg-server-source @1@)'.format(
          xserver_version, deb_version))

  xserver_dep = declare_dependency(
    compile_args : ['-DHAVE_DIX_CONFIG_H'],
    include_directories : xserver_proj.get_variable('inc'),
    dependencies : xserver_proj.get_variable('common_dep'))

  # As hw/vfb links Xvfb, plus the extension list (mi/miinitext.c) that the
  # patch offers as a library.
  xserver_libs = [
    xserver_proj.get_variable('libxserver_main'),
    xserver_proj.get_variable('libxserver_fb'),
    xserver_proj.get_variable('libxserver'),
    xserver_proj.get_variable('libxserver_xkb_stubs'),
    xserver_proj.get_variable('libxserver_xi_stubs'),
    xserver_proj.get_variable('libxserver_miinitext'),
  ]
endif

# libtitan3d's integration client, run by tests/t3d/run on an Xtitan.
if is_variable('libtitan3d_dep')
  executable('t3d_check', 't3d_check.c', 'check_common.c',
    dependencies : [libtitan3d_dep, m_dep])
  executable('t3d_pseudo_check', 't3d_pseudo_check.c', 'check_common.c',
    dependencies : [libtitan3d_dep, m_dep])
  executable('t3d_summed_area_check', 't3d_summed_area_check.c',
    'check_common.c', dependencies : [libtitan3d_dep, m_dep])
  executable('t3d_outline_check', 't3d_outline_check.c', 'check_common.c',
    dependencies : [libtitan3d_dep, m_dep])
  executable('t3d_multipass_check', 't3d_multipass_check.c', 'check_common.c',
    'mp_common.c',
    'mp_transparency.c', 'mp_fsaa.c', 'mp_shadows.c', 'mp_csg.c',
    'mp_radiosity.c', 'mp_errors.c',
    dependencies : [libtitan3d_dep, m_dep])
endif

/*
 * The multi-pass checks' shared helpers and entry points (tests/t3d/
 * t3d_multipass_check.c runs them).
 */
#ifndef MP_CHECK_H
#define MP_CHECK_H

#include "check_common.h"

void rect(t3d_context *c, double x0, double y0, double x1, double y1,
	  double z);
/* a box x0..x1, y0..y1, z0..z1 as a closed mesh, counter-clockwise seen
 * from outside */
extern const int box_tri[12][3];
void box_verts(const double b[6], double v[8][3]);
void box_draw(t3d_context *c, const double b[6]);

void check_facing(Display *dpy, t3d_conn *conn);
void check_transparency(Display *dpy, t3d_conn *conn);
void check_fsaa_edge(Display *dpy, t3d_conn *conn);
void check_shadows(Display *dpy, t3d_conn *conn);
void check_shadow_lights(Display *dpy, t3d_conn *conn);
void check_shadow_specular(Display *dpy, t3d_conn *conn);
void check_csg(Display *dpy, t3d_conn *conn);
void check_radiosity(Display *dpy, t3d_conn *conn);
void check_errors(Display *dpy, t3d_conn *conn);

#endif

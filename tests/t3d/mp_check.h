/*
 * The multi-pass checks' shared helpers and entry points (tests/t3d/
 * t3d_multipass_check.c runs them).
 */
#ifndef MP_CHECK_H
#define MP_CHECK_H

#include <stdbool.h>
#include <stdint.h>

#include <X11/Xlib.h>

#include "titan3d.h"

#define W 320
#define H 240

extern int passed, failed;
extern uint32_t pix[W * H]; /* read-back scratch */

void result(bool ok, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
Window make_window_sized(Display *dpy, int x, int y, int w, int h);
Window make_window(Display *dpy, int x, int y); /* W x H */
int chan(uint32_t p, int k); /* 0 r, 1 g, 2 b */
/* x 0..W, y 0..H (y up) onto the window: window x = x - 0.5, window
 * y = H - y - 0.5; eye z 0..-10 is window depth 0..1 */
void ortho_setup(t3d_context *c);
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

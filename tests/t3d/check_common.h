/*
 * What the libtitan3d checks share: the display named by -display, the
 * PASS/FAIL lines and their counts, mapped W x H windows, the read-back
 * scratch, a pixel's channels and the orthographic setup whose object
 * units are window pixels.
 */
#ifndef CHECK_COMMON_H
#define CHECK_COMMON_H

#include <stdbool.h>
#include <stdint.h>

#include <X11/Xlib.h>

#include "titan3d.h"

#define W 320
#define H 240

extern int passed, failed;
extern uint32_t pix[W * H]; /* read-back scratch */

/* XOpenDisplay of the argument after -display (else $DISPLAY); NULL after
 * the lines "FAIL cannot open display ..." and "0 passed, 1 failed" */
Display *open_display_arg(int argc, char **argv);
void result(bool ok, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
Window make_window_sized(Display *dpy, int x, int y, int w, int h);
Window make_window(Display *dpy, int x, int y); /* W x H */
/* a W x H window at x, y into *w and a context on it with the
 * T3D_BUFFER_* set buffers; NULL after a FAIL line "<what> context: ..." */
t3d_context *window_context(Display *dpy, t3d_conn *conn, Window *w, int x,
			    int y, const char *what, unsigned buffers);
int chan(uint32_t p, int k); /* 0 r, 1 g, 2 b */
/* x 0..W, y 0..H (y up) onto the window: window x = x - 0.5, window
 * y = H - y - 0.5; eye z 0..-far is window depth 0..1 */
void ortho_depth(t3d_context *c, double far);
void ortho_setup(t3d_context *c); /* ortho_depth(c, 10) */

#endif

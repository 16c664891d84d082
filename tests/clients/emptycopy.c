/*
 * emptycopy: CopyArea of nothing, with graphics exposures on (issue 12):
 * a window onto itself, width 0 and height 32768 from y -16384, where mi's
 * miHandleExposures made a region of the empty box and pixman asserted (in
 * the stock Xvfb too), and a source far past 16 bits (x 30000 + 20000).
 * The first must answer NoExpose, the second GraphicsExpose, as Xvfb does.
 *
 *   emptycopy DISPLAY      exit 0 when both answer as they should
 */
#define _POSIX_C_SOURCE 200809L
#include <X11/Xlib.h>
#include <stdio.h>

#include "xopen.h"

int
main(int argc, char **argv)
{
	Display *d = argc == 2 ? xopen_retry(argv[1]) : NULL;
	Window w;
	GC gc;
	XEvent ev;
	int noexpose = 0, graphics = 0;

	if (!d) {
		fprintf(stderr, "usage: emptycopy DISPLAY (a server to open)\n");
		return 2;
	}
	w = XCreateSimpleWindow(d, DefaultRootWindow(d), 10, 10, 100, 100, 0, 0,
				0);
	gc = XCreateGC(d, w, 0, NULL);
	XMapWindow(d, w);
	XSetGraphicsExposures(d, gc, True);
	XCopyArea(d, w, w, gc, 5, -16384, 0, 32768, 20, 20);
	XSync(d, False);
	while (XPending(d)) {
		XNextEvent(d, &ev);
		noexpose += ev.type == NoExpose;
		graphics += ev.type == GraphicsExpose;
	}
	XCopyArea(d, w, w, gc, 30000, 5, 20000, 10, 0, 0);
	XSync(d, False);
	while (XPending(d)) {
		XNextEvent(d, &ev);
		graphics += ev.type == GraphicsExpose && ev.xgraphicsexpose.count == 0;
	}
	XCloseDisplay(d);
	printf("emptycopy: %d NoExpose, %d GraphicsExpose\n", noexpose, graphics);
	return noexpose == 1 && graphics == 1 ? 0 : 1;
}

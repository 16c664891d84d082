/*
 * cmapclient: the short clients of the colormap/cursor regression test
 * (tests/cmap/run). Each mode is one client that does its job and exits,
 * so the run script can interleave them on one server:
 *
 *   cmapclient DISPLAY warp
 *       warps the pointer to the middle of the screen
 *   cmapclient DISPLAY install N ORDER [hold-ms]
 *       creates N colormaps of the default visual and installs them, then
 *       exits (or is killed) without freeing them; ORDER says what the
 *       most recently installed map is when the client goes:
 *         last    its own last map (the sprite's installed map dies)
 *         default the default map, installed again after its own
 *         middle  one of its own maps that is not the last, reinstalled
 *         mixed   its maps, the default, and its first map again
 *   cmapclient DISPLAY cursors K
 *       K times: a window under the pointer with a cursor-font cursor (a
 *       different glyph each time), mapped, the pointer warped into it,
 *       drawn on, destroyed
 *   cmapclient DISPLAY draw K
 *       K frames of fills and lines in a window of its own, the pointer
 *       moving across it
 *   cmapclient DISPLAY churn K
 *       K rounds of resources nobody sees (an unmapped window with a
 *       cursor, a pixmap drawn on, a colormap allocated in and freed, a
 *       font), for a session's background: it leaves the screen, the
 *       pointer and the installed maps alone
 *
 * Every mode checks the server answers (XSync) before it exits; exit 1 when
 * the connection is lost (an X IO error), 2 on bad arguments.
 */
#define _POSIX_C_SOURCE 200809L
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/cursorfont.h>

#include "xopen.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static int
io_error(Display *dpy)
{
	(void)dpy;
	fprintf(stderr, "cmapclient: lost the connection to the server\n");
	exit(1);
}

static int
x_error(Display *dpy, XErrorEvent *e)
{
	char text[128];

	XGetErrorText(dpy, e->error_code, text, sizeof(text));
	fprintf(stderr, "cmapclient: X error %s (request %d)\n", text,
		e->request_code);
	exit(1);
}

static void
sleep_ms(long ms)
{
	struct timespec ts = { ms / 1000, (ms % 1000) * 1000000L };

	nanosleep(&ts, NULL);
}

static void
warp(Display *dpy, int scr)
{
	XWarpPointer(dpy, None, RootWindow(dpy, scr), 0, 0, 0, 0,
		     DisplayWidth(dpy, scr) / 2, DisplayHeight(dpy, scr) / 2);
}

static int
install(Display *dpy, int scr, int n, const char *order, long hold_ms)
{
	Window root = RootWindow(dpy, scr);
	Colormap *maps = calloc((size_t)n, sizeof(*maps));

	if (!maps)
		return 2;
	for (int i = 0; i < n; i++) {
		maps[i] = XCreateColormap(dpy, root, DefaultVisual(dpy, scr),
					  AllocNone);
		XInstallColormap(dpy, maps[i]);
	}
	if (strcmp(order, "default") == 0) {
		XInstallColormap(dpy, DefaultColormap(dpy, scr));
	} else if (strcmp(order, "middle") == 0 && n > 1) {
		XInstallColormap(dpy, maps[n / 2 - (n % 2 == 0)]);
	} else if (strcmp(order, "mixed") == 0) {
		XInstallColormap(dpy, DefaultColormap(dpy, scr));
		XInstallColormap(dpy, maps[0]);
	} else if (strcmp(order, "last") != 0 && strcmp(order, "middle") != 0) {
		fprintf(stderr, "cmapclient: unknown order %s\n", order);
		return 2;
	}
	XSync(dpy, False);
	if (hold_ms > 0)
		sleep_ms(hold_ms);
	free(maps);
	return 0; /* the maps are left for CloseDownClient to free */
}

static int
cursors(Display *dpy, int scr, int k)
{
	Window root = RootWindow(dpy, scr), child, rw;
	int rx, ry, wx, wy;
	unsigned int mask;
	GC gc = DefaultGC(dpy, scr);

	for (int i = 0; i < k; i++) {
		Window w;
		Cursor c;

		XQueryPointer(dpy, root, &rw, &child, &rx, &ry, &wx, &wy,
			      &mask);
		w = XCreateSimpleWindow(dpy, root, rx - 40, ry - 40, 80, 80, 1,
					BlackPixel(dpy, scr),
					WhitePixel(dpy, scr));
		/* the cursor font's glyphs are the even numbers below 154 */
		c = XCreateFontCursor(dpy, (unsigned)(i * 2 + 4) % XC_num_glyphs);
		XDefineCursor(dpy, w, c);
		XMapWindow(dpy, w);
		XWarpPointer(dpy, None, w, 0, 0, 0, 0, 40 + i % 7, 40 - i % 5);
		XSetForeground(dpy, gc, (unsigned long)(0x102030 * (i + 1)));
		XFillRectangle(dpy, w, gc, 10, 10, 60, 60);
		XDrawLine(dpy, w, gc, 0, 0, 79, 79);
		XSync(dpy, False);
		XDestroyWindow(dpy, w);
		XFreeCursor(dpy, c);
		XSync(dpy, False);
	}
	return 0;
}

static int
draw(Display *dpy, int scr, int k)
{
	Window root = RootWindow(dpy, scr);
	Window w = XCreateSimpleWindow(dpy, root, 30, 30, 200, 150, 2,
				       BlackPixel(dpy, scr),
				       WhitePixel(dpy, scr));
	GC gc = XCreateGC(dpy, w, 0, NULL);

	XMapWindow(dpy, w);
	for (int i = 0; i < k; i++) {
		XSetForeground(dpy, gc, (unsigned long)(0x00ff00 ^ (i * 0x010203)));
		XFillRectangle(dpy, w, gc, (i * 7) % 150, (i * 5) % 100, 50, 50);
		XDrawLine(dpy, w, gc, 0, i % 150, 199, 149 - i % 150);
		XWarpPointer(dpy, None, w, 0, 0, 0, 0, (i * 13) % 200,
			     (i * 11) % 150);
		if (i % 16 == 0)
			XSync(dpy, False);
	}
	XSync(dpy, False);
	XFreeGC(dpy, gc);
	XDestroyWindow(dpy, w);
	return 0;
}

static int
churn(Display *dpy, int scr, int k)
{
	Window root = RootWindow(dpy, scr);

	for (int i = 0; i < k; i++) {
		Window w = XCreateSimpleWindow(dpy, root, 0, 0, 64, 64, 0, 0, 0);
		Pixmap p = XCreatePixmap(dpy, w, 64, 64,
					 (unsigned)DefaultDepth(dpy, scr));
		GC gc = XCreateGC(dpy, p, 0, NULL);
		Cursor c = XCreateFontCursor(dpy, (unsigned)(i * 2) % XC_num_glyphs);
		Colormap m = XCreateColormap(dpy, root, DefaultVisual(dpy, scr),
					     AllocNone);
		XColor col = { .red = (unsigned short)(i * 997),
			       .green = 0x8000, .blue = 0x4000 };
		Font f = XLoadFont(dpy, "fixed");

		XDefineCursor(dpy, w, c);
		XAllocColor(dpy, m, &col);
		XSetForeground(dpy, gc, col.pixel);
		XSetFont(dpy, gc, f);
		XFillRectangle(dpy, p, gc, i % 32, i % 32, 32, 32);
		XDrawString(dpy, p, gc, 2, 20, "churn", 5);
		if (i % 2 == 0) /* the rest is left for CloseDownClient */
			continue;
		XUnloadFont(dpy, f);
		XFreeColormap(dpy, m);
		XFreeCursor(dpy, c);
		XFreeGC(dpy, gc);
		XFreePixmap(dpy, p);
		XDestroyWindow(dpy, w);
		if (i % 8 == 7)
			XSync(dpy, False);
	}
	return 0;
}

int
main(int argc, char **argv)
{
	Display *dpy;
	int scr, rc = 2;

	if (argc < 3) {
		fprintf(stderr, "usage: cmapclient DISPLAY warp|install N ORDER [hold-ms]|cursors K|draw K|churn K\n");
		return 2;
	}
	dpy = xopen_retry(argv[1]);
	if (!dpy) {
		fprintf(stderr, "cmapclient: cannot open display %s\n", argv[1]);
		return 1;
	}
	XSetIOErrorHandler(io_error);
	XSetErrorHandler(x_error);
	scr = DefaultScreen(dpy);
	if (strcmp(argv[2], "warp") == 0) {
		warp(dpy, scr);
		rc = 0;
	} else if (strcmp(argv[2], "install") == 0 && argc >= 5) {
		rc = install(dpy, scr, atoi(argv[3]), argv[4],
			     argc > 5 ? atol(argv[5]) : 0);
	} else if (strcmp(argv[2], "cursors") == 0 && argc >= 4) {
		rc = cursors(dpy, scr, atoi(argv[3]));
	} else if (strcmp(argv[2], "draw") == 0 && argc >= 4) {
		rc = draw(dpy, scr, atoi(argv[3]));
	} else if (strcmp(argv[2], "churn") == 0 && argc >= 4) {
		rc = churn(dpy, scr, atoi(argv[3]));
	} else {
		fprintf(stderr, "cmapclient: unknown mode %s\n", argv[2]);
	}
	if (rc == 0)
		XSync(dpy, False);
	XCloseDisplay(dpy);
	return rc;
}

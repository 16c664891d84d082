/*
 * tests/video: DBE swaps and what they leave (§3.2, §5), by copy
 * (-vram 256k, the stock Xvfb) and by display-buffer select (-vram 1m,
 * ddx/titan_dbe.c). A double-buffered 24-bit window goes through swaps
 * with each swap action, core drawing into its front, a move, a resize,
 * other windows taking the window Ids, unmap, map and destroy. After each
 * step:
 *
 *   - XGetImage of the window is the new front, pixel for pixel, and the
 *     swap action's back buffer shows at the next swap (Background: the
 *     window's background; Untouched: the old front; Copied: the new
 *     front) -- the protocol checks, which pass on the stock Xvfb too;
 *   - on Xtitan, the monitor image (TITAN-3D GetMonitorImage, after the
 *     RAMDACs' identity tables) equals XGetImage of the root over the
 *     area the windows use, within a few refreshes: whatever display
 *     buffer an Id selects, the viewer sees the X contents.
 *
 * Last, the statistics' swaps: --expect select wants swaps by select and
 * none by copy, --expect copy the opposite. Prints PASS/FAIL lines and
 * "N passed, N failed".
 *
 *   dbeflip DISPLAY [--expect select|copy]
 */
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/Xdbe.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "titan3d_client.h"

#define AREA_W 480
#define AREA_H 320 /* the monitor rows compared (the cursor sits lower) */
#define BG 0x102030u

static Display *dpy;
static int scr, major = -1, npass, nfail;
static Window win;
static XdbeBackBuffer back;
static GC gc;

static void check(int ok, const char *what)
{
	if (ok)
		npass++;
	else
		nfail++;
	printf("%s %s\n", ok ? "PASS" : "FAIL", what);
	fflush(stdout);
}

static void fill(Drawable d, uint32_t colour, int x, int y, int w, int h)
{
	XSetForeground(dpy, gc, colour);
	XFillRectangle(dpy, d, gc, x, y, (unsigned)w, (unsigned)h);
}

static void swap(int action)
{
	XdbeSwapInfo si = { win, (XdbeSwapAction)action };

	XdbeSwapBuffers(dpy, &si, 1);
	XSync(dpy, False);
}

/* Whether the w x h rectangle of the window at x, y is colour; the first
 * wrong pixel in *bad. */
static int window_is(int x, int y, int w, int h, uint32_t colour,
		     char *bad, size_t badlen)
{
	XImage *im = XGetImage(dpy, win, x, y, (unsigned)w, (unsigned)h,
			       AllPlanes, ZPixmap);
	int ok = im != NULL;

	snprintf(bad, badlen, "no image");
	for (int j = 0; ok && j < h; j++)
		for (int i = 0; ok && i < w; i++) {
			uint32_t p = (uint32_t)XGetPixel(im, i, j) & 0xffffff;
			if (p != colour) {
				snprintf(bad, badlen, "pixel %d,%d is "
					 "0x%06x, want 0x%06x", x + i, y + j,
					 p, colour);
				ok = 0;
			}
		}
	if (im)
		XDestroyImage(im);
	return ok;
}

static void expect_window(const char *step, int x, int y, int w, int h,
			  uint32_t colour)
{
	char bad[128], what[256];
	int ok = window_is(x, y, w, h, colour, bad, sizeof(bad));

	snprintf(what, sizeof(what), "%s: GetImage of the window is 0x%06x%s%s",
		 step, colour, ok ? "" : ": ", ok ? "" : bad);
	check(ok, what);
}

/* One comparison of the monitor with the root's contents; the first
 * difference in *bad. */
static int monitor_is_root(char *bad, size_t badlen)
{
	static uint32_t mon[1280 * 64];
	XImage *im = XGetImage(dpy, RootWindow(dpy, scr), 0, 0, AREA_W,
			       AREA_H, AllPlanes, ZPixmap);
	int ok = im != NULL, w, h;

	snprintf(bad, badlen, "no root image");
	for (int r0 = 0; ok && r0 < AREA_H; r0 += 64) {
		int n = AREA_H - r0 < 64 ? AREA_H - r0 : 64;

		if (!titan3d_get_monitor_rows(dpy, major, scr, r0, n, mon,
					      sizeof(mon) / 4, &w, &h)) {
			snprintf(bad, badlen, "GetMonitorImage failed");
			ok = 0;
			break;
		}
		for (int j = 0; ok && j < n; j++)
			for (int i = 0; ok && i < AREA_W; i++) {
				uint32_t m = mon[(size_t)j * w + i] & 0xffffff;
				uint32_t p = (uint32_t)XGetPixel(im, i, r0 + j)
					     & 0xffffff;
				if (m != p) {
					snprintf(bad, badlen, "monitor %d,%d "
						 "is 0x%06x, the screen holds "
						 "0x%06x", i, r0 + j, m, p);
					ok = 0;
				}
			}
	}
	if (im)
		XDestroyImage(im);
	return ok;
}

/* The monitor shows the screen's contents within a few refreshes. */
static void expect_monitor(const char *step)
{
	char bad[160], what[256];
	int ok = 0;

	if (major < 0)
		return; /* not Xtitan: no monitor image */
	for (int tries = 0; tries < 100 && !ok; tries++) {
		ok = monitor_is_root(bad, sizeof(bad));
		if (!ok)
			usleep(20000);
	}
	snprintf(what, sizeof(what), "%s: the monitor shows the screen%s%s",
		 step, ok ? "" : ": ", ok ? "" : bad);
	check(ok, what);
}

static long long stat_of(int k)
{
	titan3d_stats st;
	long long n;

	if (major < 0 || !titan3d_get_stats(dpy, major, scr, &st))
		return -1;
	n = st.num_scalars > k ? (long long)st.scalar[k] : -1;
	titan3d_stats_free(&st);
	return n;
}

static void make_window(int x, int y, int w, int h)
{
	XSetWindowAttributes a;

	a.override_redirect = True;
	a.background_pixel = BG;
	a.border_pixel = 0x00ff00;
	win = XCreateWindow(dpy, RootWindow(dpy, scr), x, y, (unsigned)w,
			    (unsigned)h, 2, 24, InputOutput,
			    DefaultVisual(dpy, scr),
			    CWOverrideRedirect | CWBackPixel | CWBorderPixel,
			    &a);
	XMapRaised(dpy, win);
	back = XdbeAllocateBackBufferName(dpy, win, XdbeUndefined);
	XSync(dpy, False);
}

/* The swap actions (DBE spec §"SwapBuffers"): what the back buffer
 * holds after a swap shows as the front of the next one. */
static void swap_actions(int w, int h)
{
	fill(back, 0xc00000, 0, 0, w, h);
	swap(XdbeUndefined);
	expect_window("Undefined swap", 0, 0, w, h, 0xc00000);
	expect_monitor("Undefined swap");

	fill(back, 0x00c000, 0, 0, w, h);
	swap(XdbeBackground);
	expect_window("Background swap", 0, 0, w, h, 0x00c000);
	expect_monitor("Background swap");
	swap(XdbeUndefined);
	expect_window("the swap after Background", 0, 0, w, h, BG);
	expect_monitor("the swap after Background");

	/* core drawing into the front of a swapped window */
	fill(win, 0x4040ff, 0, 0, w, h);
	XSync(dpy, False);
	expect_window("front drawn after a swap", 0, 0, w, h, 0x4040ff);
	expect_monitor("front drawn after a swap");
	fill(back, 0xe0e000, 0, 0, w, h);
	swap(XdbeUntouched);
	expect_window("Untouched swap", 0, 0, w, h, 0xe0e000);
	swap(XdbeUndefined);
	expect_window("the swap after Untouched (the old front)", 0, 0, w, h,
		      0x4040ff);
	expect_monitor("the swap after Untouched");

	fill(back, 0xff00ff, 0, 0, w, h);
	swap(XdbeCopied);
	expect_window("Copied swap", 0, 0, w, h, 0xff00ff);
	swap(XdbeUndefined);
	expect_window("the swap after Copied (the new front)", 0, 0, w, h,
		      0xff00ff);
	expect_monitor("the swap after Copied");
}

int main(int argc, char **argv)
{
	const char *name = argc > 1 ? argv[1] : NULL, *expect = "";
	int vmaj, vmin, w = 120, h = 80;
	long long sel0, copy0;
	Window others[20];

	for (int i = 2; i < argc; i++)
		if (!strcmp(argv[i], "--expect") && i + 1 < argc)
			expect = argv[++i];
	for (int tries = 0; tries < 20 && !dpy; tries++)
		if (!(dpy = XOpenDisplay(name)))
			usleep(500000);
	if (!dpy) {
		fprintf(stderr, "dbeflip: cannot open display\n");
		return 2;
	}
	scr = DefaultScreen(dpy);
	if (!XdbeQueryExtension(dpy, &vmaj, &vmin)) {
		fprintf(stderr, "dbeflip: no DOUBLE-BUFFER extension\n");
		return 2;
	}
	if (DefaultDepth(dpy, scr) != 24) {
		fprintf(stderr, "dbeflip: wants a depth-24 root\n");
		return 2;
	}
	{
		int op, ev, er;

		/* the monitor checks need Xtitan's TITAN-3D */
		if (!XQueryExtension(dpy, TITAN3D_NAME, &op, &ev, &er) ||
		    !titan3d_open(dpy, &major, &vmaj, &vmin))
			major = -1;
	}
	sel0 = stat_of(TITAN3D_STAT_DBE_SWAPS_SELECT);
	copy0 = stat_of(TITAN3D_STAT_DBE_SWAPS_COPY);
	make_window(40, 40, w, h);
	gc = XCreateGC(dpy, back, 0, NULL);
	swap_actions(w, h);

	/* part of the front drawn: the monitor follows it */
	fill(win, 0x808080, 10, 10, 20, 20);
	XSync(dpy, False);
	expect_window("a rectangle drawn in the front", 10, 10, 20, 20,
		      0x808080);
	expect_monitor("a rectangle drawn in the front");

	XMoveWindow(dpy, win, 200, 100);
	XSync(dpy, False);
	expect_monitor("moved");
	fill(back, 0x20c0c0, 0, 0, w, h);
	swap(XdbeUndefined);
	expect_window("a swap after the move", 0, 0, w, h, 0x20c0c0);
	expect_monitor("a swap after the move");

	w = 160, h = 100;
	XResizeWindow(dpy, win, (unsigned)w, (unsigned)h);
	XSync(dpy, False);
	fill(back, 0xa05000, 0, 0, w, h);
	swap(XdbeUndefined);
	expect_window("a swap after the resize", 0, 0, w, h, 0xa05000);
	expect_monitor("a swap after the resize");

	/* twenty drawn windows take the 15 window Ids in turn */
	for (int k = 0; k < 20; k++) {
		XSetWindowAttributes a;

		a.override_redirect = True;
		a.background_pixel = 0x303030u + (uint32_t)k;
		others[k] = XCreateWindow(dpy, RootWindow(dpy, scr),
					  10 + 23 * (k % 20), 250, 20, 20, 0,
					  24, InputOutput,
					  DefaultVisual(dpy, scr),
					  CWOverrideRedirect | CWBackPixel, &a);
		XMapRaised(dpy, others[k]);
		fill(others[k], 0x600000u + (uint32_t)k * 9, 2, 2, 16, 16);
	}
	XSync(dpy, False);
	expect_monitor("twenty windows drawn after the swaps");
	fill(back, 0x5050a0, 0, 0, w, h);
	swap(XdbeUndefined);
	expect_window("a swap among twenty windows", 0, 0, w, h, 0x5050a0);
	expect_monitor("a swap among twenty windows");
	for (int k = 0; k < 20; k++)
		fill(others[k], 0x700000u + (uint32_t)k * 9, 4, 4, 12, 12);
	XSync(dpy, False);
	expect_monitor("the twenty windows drawn again");

	XUnmapWindow(dpy, win);
	XSync(dpy, False);
	expect_monitor("unmapped");
	XMapRaised(dpy, win);
	XSync(dpy, False);
	fill(back, 0x3090f0, 0, 0, w, h);
	swap(XdbeUndefined);
	expect_window("a swap after mapping again", 0, 0, w, h, 0x3090f0);
	expect_monitor("a swap after mapping again");
	XDestroyWindow(dpy, win);
	XSync(dpy, False);
	expect_monitor("destroyed");

	if (major >= 0 && expect[0]) {
		long long sel = stat_of(TITAN3D_STAT_DBE_SWAPS_SELECT) - sel0;
		long long copy = stat_of(TITAN3D_STAT_DBE_SWAPS_COPY) - copy0;
		char what[160];
		int want_sel = !strcmp(expect, "select");

		snprintf(what, sizeof(what), "statistics: %lld swaps by "
			 "select, %lld by copy (want %s)", sel, copy,
			 want_sel ? "select > 0, copy 0" : "copy > 0, select 0");
		check(want_sel ? sel > 0 && copy == 0 : copy > 0 && sel == 0,
		      what);
	}
	printf("%d passed, %d failed\n", npass, nfail);
	return nfail ? 1 : 0;
}

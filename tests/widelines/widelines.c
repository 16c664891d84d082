/*
 * widelines: wide lines of width 1, 2 and 4 (the widths the board draws
 * natively, §4.1, §4.4) on the server under test beside a reference
 * server (the stock Xvfb, whose pixels are mi's): random PolySegment and
 * PolyLine requests, horizontal and vertical (the board's case) mixed with
 * diagonal, zero-length and far-off segments, every cap and join style,
 * both coordinate modes, all sixteen functions and plane masks, clipped by
 * rectangles and by an overlapping window; the windows' pixels compared
 * after each batch.
 *
 *   widelines DISPLAY REFERENCE-DISPLAY [-seed N] [-batches N]
 *
 * Exit 0 when every batch matched, 1 when pixels differ (the batch and its
 * requests are printed), 2 on bad arguments or a display it cannot open.
 */
#define _POSIX_C_SOURCE 200809L
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include "wincmp.h"
#include "xopen.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define WIN_W 200
#define WIN_H 150
#define PER_BATCH 6

struct side {
	Display *dpy;
	Window win, over;
	GC gc;
};

static unsigned long rng_state = 1;

static unsigned
rnd(unsigned n)
{
	rng_state = rng_state * 6364136223846793005UL + 1442695040888963407UL;
	return n ? (unsigned)(rng_state >> 33) % n : 0;
}

static short
coord(int span)
{
	/* not the 16-bit extremes: the stock Xvfb's mi dies on some of
	 * those (tests/degenerate covers them) */
	static const short far[] = { -16000, -1000, -3, -1, 0, 1, 1000,
				     16000 };

	if (rnd(12) == 0)
		return far[rnd(sizeof(far) / sizeof(far[0]))];
	return (short)((int)rnd((unsigned)span + 20) - 10);
}

/* A point: often on the previous one's row or column (the board's case). */
static void
next_point(XPoint *p, const XPoint *prev)
{
	unsigned k = prev ? rnd(10) : 9;

	p->x = k < 4 ? prev->x : coord(WIN_W);
	p->y = k >= 4 && k < 8 ? prev->y : coord(WIN_H);
	if (k == 8 && prev)
		*p = *prev; /* zero length */
}

static void
open_side(struct side *s, const char *name)
{
	int scr;

	s->dpy = xopen_retry(name);
	if (!s->dpy) {
		fprintf(stderr, "widelines: cannot open display %s\n", name);
		exit(2);
	}
	scr = DefaultScreen(s->dpy);
	s->win = XCreateSimpleWindow(s->dpy, RootWindow(s->dpy, scr), 10, 10,
				     WIN_W, WIN_H, 0, 0, 0x808080);
	/* a window over part of it: the clip list has several boxes */
	s->over = XCreateSimpleWindow(s->dpy, RootWindow(s->dpy, scr), 90, 60,
				      50, 40, 0, 0, 0x204060);
	s->gc = XCreateGC(s->dpy, s->win, 0, NULL);
	XMapWindow(s->dpy, s->win);
	XMapRaised(s->dpy, s->over);
	XSync(s->dpy, False);
}

/* One random GC state and one request, the same on every side. */
static void
one_request(struct side *sides, char *what, size_t len)
{
	static const unsigned widths[] = { 1, 2, 4, 1, 2, 4, 3, 0 };
	XGCValues v;
	XPoint pts[8];
	XSegment segs[6];
	XRectangle clip[2];
	int n = 2 + (int)rnd(6), mode = rnd(4) == 0 ? CoordModePrevious
						    : CoordModeOrigin;
	int kind = (int)rnd(3), clipped = rnd(4) == 0;

	v.line_width = (int)widths[rnd(8)];
	v.cap_style = (int)rnd(4);
	v.join_style = (int)rnd(3);
	v.function = rnd(3) ? GXcopy : (int)rnd(16);
	v.plane_mask = rnd(4) ? ~0UL : (unsigned long)rnd(1u << 24);
	v.foreground = rnd(1u << 24);
	v.line_style = rnd(8) ? LineSolid : LineOnOffDash;
	for (int k = 0; k < n; k++)
		next_point(&pts[k], k ? &pts[k - 1] : NULL);
	for (int k = 0; k < n && k < 6; k++) {
		XPoint a, b;

		next_point(&a, NULL);
		next_point(&b, &a);
		segs[k] = (XSegment){ a.x, a.y, b.x, b.y };
	}
	for (int k = 0; k < 2; k++)
		clip[k] = (XRectangle){ (short)rnd(WIN_W), (short)rnd(WIN_H),
					(unsigned short)(1 + rnd(WIN_W)),
					(unsigned short)(1 + rnd(WIN_H)) };
	snprintf(what, len, "%s n=%d width=%d cap=%d join=%d function=%d "
		 "planes=0x%lx fg=0x%lx style=%d mode=%d clip=%d first=(%d,%d)-(%d,%d)",
		 kind == 0 ? "PolyLine" : kind == 1 ? "PolySegment" : "PolyLine2",
		 n, v.line_width, v.cap_style, v.join_style, v.function,
		 v.plane_mask, v.foreground, v.line_style, mode, clipped,
		 kind == 1 ? segs[0].x1 : pts[0].x, kind == 1 ? segs[0].y1 : pts[0].y,
		 kind == 1 ? segs[0].x2 : pts[1].x, kind == 1 ? segs[0].y2 : pts[1].y);
	for (int s = 0; s < 2; s++) {
		Display *d = sides[s].dpy;
		GC gc = sides[s].gc;

		XChangeGC(d, gc, GCLineWidth | GCCapStyle | GCJoinStyle |
			  GCFunction | GCPlaneMask | GCForeground | GCLineStyle,
			  &v);
		if (clipped)
			XSetClipRectangles(d, gc, 0, 0, clip, 2, Unsorted);
		else
			XSetClipMask(d, gc, None);
		if (kind == 0)
			XDrawLines(d, sides[s].win, gc, pts, n, mode);
		else if (kind == 1)
			XDrawSegments(d, sides[s].win, gc, segs, n < 6 ? n : 6);
		else
			XDrawLines(d, sides[s].win, gc, pts, 2, mode);
	}
}

int
main(int argc, char **argv)
{
	struct side sides[2];
	const char *names[2] = { NULL, NULL };
	int nn = 0, ndiff = 0;
	long batches = 500;
	char what[PER_BATCH][256];

	for (int i = 1; i < argc; i++) {
		if (strcmp(argv[i], "-seed") == 0 && i + 1 < argc)
			rng_state = strtoul(argv[++i], NULL, 0) * 2 + 1;
		else if (strcmp(argv[i], "-batches") == 0 && i + 1 < argc)
			batches = strtol(argv[++i], NULL, 0);
		else if (nn < 2 && argv[i][0] != '-')
			names[nn++] = argv[i];
		else
			nn = 3;
	}
	if (nn != 2 || batches < 1) {
		fprintf(stderr, "usage: widelines DISPLAY REFERENCE-DISPLAY [-seed N] [-batches N]\n");
		return 2;
	}
	for (int k = 0; k < 2; k++)
		open_side(&sides[k], names[k]);
	for (long b = 0; b < batches; b++) {
		int x, y;
		unsigned long pa, pb;

		for (int k = 0; k < 2; k++)
			XClearWindow(sides[k].dpy, sides[k].win);
		for (int r = 0; r < PER_BATCH; r++)
			one_request(sides, what[r], sizeof(what[r]));
		if (!windows_agree(sides[0].dpy, sides[0].win, sides[1].dpy,
				   sides[1].win, WIN_W, WIN_H, &x, &y, &pa, &pb)) {
			fprintf(stderr, "widelines: batch %ld: pixel %d,%d is 0x%06lx, the reference's 0x%06lx; its requests:\n",
				b, x, y, pa, pb);
			for (int r = 0; r < PER_BATCH; r++)
				fprintf(stderr, "  %s\n", what[r]);
			ndiff++;
		}
	}
	printf("widelines: %ld batches of %d requests, %d differ from the reference\n",
	       batches, PER_BATCH, ndiff);
	for (int k = 0; k < 2; k++)
		XCloseDisplay(sides[k].dpy);
	return ndiff ? 1 : 0;
}

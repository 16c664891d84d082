/*
 * degenerate: degenerate inputs to the mi code Xtitan calls (issue 14):
 * wide and dashed lines, segments, rectangles, wide and filled arcs,
 * polygons and spans, with zero and one pixel widths or heights, huge and
 * negative coordinates, angles past 360 degrees, one-element dash lists and
 * dash offsets past the list's length, every cap, join, fill rule and arc
 * mode. Each batch is drawn on the server under test and on a reference
 * server (the stock Xvfb) and the two windows' pixels are compared.
 *
 *   degenerate DISPLAY REFERENCE-DISPLAY [-seed N] [-batches N] [-from N]
 *
 * -from N skips the batches before N (generated, not sent), to resume
 * after a server died. Exit 0 when every batch was served and matched, 1
 * when pixels differ, 3 when the server under test was lost, 4 when the
 * reference was lost (each prints the batch and its requests), 2 on bad
 * arguments.
 */
#define _POSIX_C_SOURCE 200809L
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include "wincmp.h"
#include "xopen.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define WIN_W 160
#define WIN_H 120
#define PER_BATCH 8

struct side {
	Display *dpy;
	Window win;
	GC gc;
};

static unsigned long rng_state = 1;

static unsigned
rnd(unsigned n)
{
	rng_state = rng_state * 6364136223846793005UL + 1442695040888963407UL;
	return n ? (unsigned)(rng_state >> 33) % n : 0;
}

/* A coordinate: mostly in the window, sometimes at the extremes. */
static short
coord(int span)
{
	static const short far[] = { -32768, -32767, -16384, -1000, -1, 0,
				     1, 1000, 16383, 32766, 32767 };

	if (rnd(6) == 0)
		return far[rnd(sizeof(far) / sizeof(far[0]))];
	return (short)((int)rnd((unsigned)span + 40) - 20);
}

/* A size: 0 and 1 often, sometimes huge. */
static unsigned short
size(int span)
{
	switch (rnd(6)) {
	case 0: return 0;
	case 1: return 1;
	case 2: return (unsigned short)(rnd(2) ? 65535 : 32767);
	default: return (unsigned short)rnd((unsigned)span);
	}
}

static short
angle(void)
{
	static const short odd[] = { 0, 360 * 64, -360 * 64, 500 * 64,
				     -500 * 64, 32767, -32768, 1, -1 };

	if (rnd(3) == 0)
		return odd[rnd(sizeof(odd) / sizeof(odd[0]))];
	return (short)((int)rnd(720 * 64) - 360 * 64);
}

/* the batch being drawn, for the report when a server goes away */
static char (*pending)[512];
static int npending;
static long pending_batch = -1;

static Display *reference;

static int
io_error(Display *dpy)
{
	fprintf(stderr, "degenerate: lost the connection to %s (%s) in batch %ld; its requests:\n",
		DisplayString(dpy), dpy == reference ? "the reference" :
		"the server under test", pending_batch);
	for (int r = 0; r < npending; r++)
		fprintf(stderr, "  %s\n", pending[r]);
	printf("lost %s in batch %ld\n",
	       dpy == reference ? "reference" : "server", pending_batch);
	fflush(stdout);
	exit(dpy == reference ? 4 : 3);
}

static void
open_side(struct side *s, const char *name)
{
	int scr;

	s->dpy = xopen_retry(name);
	if (!s->dpy) {
		fprintf(stderr, "degenerate: cannot open display %s\n", name);
		exit(1);
	}
	scr = DefaultScreen(s->dpy);
	s->win = XCreateSimpleWindow(s->dpy, RootWindow(s->dpy, scr), 10, 10,
				     WIN_W, WIN_H, 0, 0, 0);
	s->gc = XCreateGC(s->dpy, s->win, 0, NULL);
	XMapWindow(s->dpy, s->win);
	XSync(s->dpy, False);
}

/* One random GC state and one request, the same on every side; its
 * description goes into what (for the report of a difference). */
static void
one_request(struct side *sides, int nsides, char *what, size_t len)
{
	static const int styles[] = { LineSolid, LineOnOffDash, LineDoubleDash };
	unsigned lw = rnd(4) == 0 ? rnd(2) : rnd(24);
	int style = styles[rnd(3)], cap = (int)rnd(4), join = (int)rnd(3);
	char dash[8];
	int ndash = rnd(3) == 0 ? 1 : 1 + (int)rnd(8);
	int off = rnd(2) ? (int)rnd(64) : 65535;
	int kind = (int)rnd(8);
	XPoint pts[8];
	XSegment segs[4];
	XArc arc;
	XRectangle rect;
	int npts = 1 + (int)rnd(8), shape = (int)rnd(3);

	for (int k = 0; k < ndash; k++)
		dash[k] = (char)(1 + rnd(rnd(2) ? 3 : 20));
	for (int k = 0; k < npts; k++) {
		if (k > 0 && rnd(4) == 0)
			pts[k] = pts[k - 1]; /* zero-length segments */
		else {
			pts[k].x = coord(WIN_W);
			pts[k].y = coord(WIN_H);
		}
	}
	for (int k = 0; k < 4; k++) {
		segs[k].x1 = coord(WIN_W);
		segs[k].y1 = coord(WIN_H);
		segs[k].x2 = rnd(3) ? coord(WIN_W) : segs[k].x1;
		segs[k].y2 = rnd(3) ? coord(WIN_H) : segs[k].y1;
	}
	arc.x = coord(WIN_W);
	arc.y = coord(WIN_H);
	arc.width = size(WIN_W);
	arc.height = size(WIN_H);
	arc.angle1 = angle();
	arc.angle2 = angle();
	rect.x = coord(WIN_W);
	rect.y = coord(WIN_H);
	rect.width = size(WIN_W);
	rect.height = size(WIN_H);
	snprintf(what, len,
		 "kind %d lw %u style %d cap %d join %d dashes %d:%d,%d,%d.. off %d shape %d "
		 "arc %d,%d %ux%u %d,%d rect %d,%d %ux%u pts",
		 kind, lw, style, cap, join, ndash, dash[0], dash[1 % ndash],
		 dash[2 % ndash], off, shape, arc.x, arc.y, arc.width,
		 arc.height, arc.angle1, arc.angle2, rect.x, rect.y,
		 rect.width, rect.height);
	for (int k = 0; k < (kind == 2 ? 4 : npts); k++) {
		size_t used = strlen(what);

		if (kind == 2)
			snprintf(what + used, len - used, " %d,%d-%d,%d",
				 segs[k].x1, segs[k].y1, segs[k].x2, segs[k].y2);
		else
			snprintf(what + used, len - used, " %d,%d", pts[k].x,
				 pts[k].y);
	}

	for (int s = 0; s < nsides; s++) {
		Display *d = sides[s].dpy;
		GC gc = sides[s].gc;
		Window w = sides[s].win;

		XSetForeground(d, gc, 0xff0000u >> (kind % 3 * 8));
		XSetBackground(d, gc, 0x204060);
		XSetLineAttributes(d, gc, lw, style, cap, join);
		XSetDashes(d, gc, off, dash, ndash);
		XSetFillRule(d, gc, kind & 1 ? WindingRule : EvenOddRule);
		XSetArcMode(d, gc, kind & 2 ? ArcPieSlice : ArcChord);
		switch (kind) {
		case 0: XDrawLines(d, w, gc, pts, npts, CoordModeOrigin); break;
		case 1: XDrawLines(d, w, gc, pts, npts, CoordModePrevious); break;
		case 2: XDrawSegments(d, w, gc, segs, 4); break;
		case 3: XDrawArc(d, w, gc, arc.x, arc.y, arc.width, arc.height,
				 arc.angle1, arc.angle2); break;
		case 4: XFillArc(d, w, gc, arc.x, arc.y, arc.width, arc.height,
				 arc.angle1, arc.angle2); break;
		case 5: XFillPolygon(d, w, gc, pts, npts,
				     shape == 0 ? Complex : shape == 1 ? Nonconvex : Convex,
				     CoordModeOrigin); break;
		case 6: XDrawRectangle(d, w, gc, rect.x, rect.y, rect.width,
				       rect.height); break;
		default: XFillRectangle(d, w, gc, rect.x, rect.y, rect.width,
					rect.height); break;
		}
	}
}

static int
same_pixels(struct side *a, struct side *b, int *bx, int *by)
{
	unsigned long pa, pb;

	return windows_agree(a->dpy, a->win, b->dpy, b->win, WIN_W, WIN_H, bx,
			     by, &pa, &pb);
}

int
main(int argc, char **argv)
{
	struct side sides[2];
	const char *names[2] = { NULL, NULL };
	int nn = 0, ndiff = 0;
	long batches = 200, from = 0;
	char what[PER_BATCH][512];

	for (int i = 1; i < argc; i++) {
		if (strcmp(argv[i], "-seed") == 0 && i + 1 < argc)
			rng_state = strtoul(argv[++i], NULL, 0) * 2 + 1;
		else if (strcmp(argv[i], "-batches") == 0 && i + 1 < argc)
			batches = strtol(argv[++i], NULL, 0);
		else if (strcmp(argv[i], "-from") == 0 && i + 1 < argc)
			from = strtol(argv[++i], NULL, 0);
		else if (nn < 2 && argv[i][0] != '-')
			names[nn++] = argv[i];
		else
			nn = 3;
	}
	if (nn != 2 || batches < 1) {
		fprintf(stderr, "usage: degenerate DISPLAY REFERENCE-DISPLAY [-seed N] [-batches N]\n");
		return 2;
	}
	XSetIOErrorHandler(io_error);
	for (int k = 0; k < 2; k++)
		open_side(&sides[k], names[k]);
	reference = sides[1].dpy;
	for (long b = 0; b < batches; b++) {
		int x = -1, y = -1;

		if (b < from) { /* the same random stream, nothing sent */
			for (int r = 0; r < PER_BATCH; r++)
				one_request(sides, 0, what[r], sizeof(what[r]));
			continue;
		}
		for (int k = 0; k < 2; k++)
			XClearWindow(sides[k].dpy, sides[k].win);
		pending = what;
		pending_batch = b;
		for (int r = 0; r < PER_BATCH; r++) {
			one_request(sides, 2, what[r], sizeof(what[r]));
			npending = r + 1;
		}
		for (int k = 0; k < 2; k++)
			XSync(sides[k].dpy, False);
		if (!same_pixels(&sides[0], &sides[1], &x, &y)) {
			fprintf(stderr, "degenerate: batch %ld: pixel %d,%d differs from the reference; its requests:\n",
				b, x, y);
			for (int r = 0; r < PER_BATCH; r++)
				fprintf(stderr, "  %s\n", what[r]);
			ndiff++;
		}
	}
	printf("degenerate: batches %ld..%ld of %d requests, %d differ from the reference\n",
	       from, batches - 1, PER_BATCH, ndiff);
	for (int k = 0; k < 2; k++)
		XCloseDisplay(sides[k].dpy);
	return ndiff ? 1 : 0;
}

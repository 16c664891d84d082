/*
 * degenarcs: degenerate wide dashed arcs (issue 14). The request that makes
 * mi's miComputeArcs read past its one-element arc array, a zero-height
 * OnOffDash arc of width 10 or 11 starting in an 'off' dash, and its
 * neighbours: arc heights 0 and 1, arc widths 0..20, line widths 1..20,
 * every cap and join, both dash styles, the dash offsets 0, 2, 7, 0x99 and
 * 0xfe78, the dash list of the report and a few random ones, and a few
 * angle pairs around the reported 180, 180 degrees.
 *
 *   degenarcs DISPLAY [REFERENCE-DISPLAY] [-seed N]
 *
 * Draws every case into a window of DISPLAY; with a reference display it
 * draws the same there and compares the two windows' pixels after every
 * batch (one arc size and line width: both styles, five offsets) (the server under test must draw what the reference draws). Exit
 * 0 when every batch was served (and matched), 1 when the connection was
 * lost or pixels differ, 2 on bad arguments.
 */
#define _POSIX_C_SOURCE 200809L
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include "wincmp.h"
#include "xopen.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define WIN_W 128
#define WIN_H 64

struct side {
	Display *dpy;
	Window win;
	GC gc;
};

static const char report_dashes[] = { 8, 1, 2, 3, 1, 1, 1, 1, 1, 11, 2, 8 };
static const int offsets[] = { 0, 2, 7, 0x99, 0xfe78 };
static const int caps[] = { CapNotLast, CapButt, CapRound, CapProjecting };
static const int joins[] = { JoinMiter, JoinRound, JoinBevel };
static const int angles[][2] = {
	{ 180 * 64, 180 * 64 }, { 0, 360 * 64 }, { 90 * 64, -270 * 64 },
	{ 45 * 64, 400 * 64 },
};

static int
io_error(Display *dpy)
{
	fprintf(stderr, "degenarcs: lost the connection to %s\n",
		DisplayString(dpy));
	exit(1);
}

static void
open_side(struct side *s, const char *name)
{
	int scr;

	s->dpy = xopen_retry(name);
	if (!s->dpy) {
		fprintf(stderr, "degenarcs: cannot open display %s\n", name);
		exit(1);
	}
	scr = DefaultScreen(s->dpy);
	s->win = XCreateSimpleWindow(s->dpy, RootWindow(s->dpy, scr), 10, 10,
				     WIN_W, WIN_H, 0, BlackPixel(s->dpy, scr),
				     BlackPixel(s->dpy, scr));
	s->gc = XCreateGC(s->dpy, s->win, 0, NULL);
	XSetForeground(s->dpy, s->gc, 0xffffff);
	XSetBackground(s->dpy, s->gc, 0x3060c0);
	XMapWindow(s->dpy, s->win);
	XSync(s->dpy, False);
}

static void
draw_case(struct side *s, int h, int w, int lw, int style, int off,
	  const char *dash, int ndash, int cap, int join, int ang)
{
	XSetLineAttributes(s->dpy, s->gc, (unsigned)lw, style, cap, join);
	XSetDashes(s->dpy, s->gc, off, dash, ndash);
	XDrawArc(s->dpy, s->win, s->gc, 20 + (lw & 7), 20, (unsigned)w,
		 (unsigned)h, angles[ang][0], angles[ang][1]);
}

/* Both windows' pixels, compared; names the batch on a difference. */
static int
same_pixels(struct side *a, struct side *b, const char *batch)
{
	unsigned long pa, pb;
	int x, y;

	if (windows_agree(a->dpy, a->win, b->dpy, b->win, WIN_W, WIN_H, &x, &y,
			  &pa, &pb))
		return 1;
	fprintf(stderr, "degenarcs: %s: pixel %d,%d is 0x%06lx, the reference has 0x%06lx\n",
		batch, x, y, pa, pb);
	return 0;
}

int
main(int argc, char **argv)
{
	struct side sides[2];
	int nsides = 0, ndiff = 0;
	unsigned seed = 1;
	long cases = 0, batches = 0;
	char dashes[4][16];
	int ndashes[4];

	for (int i = 1; i < argc; i++) {
		if (strcmp(argv[i], "-seed") == 0 && i + 1 < argc)
			seed = (unsigned)strtoul(argv[++i], NULL, 0);
		else if (nsides < 2 && argv[i][0] != '-')
			nsides++;
		else {
			fprintf(stderr, "usage: degenarcs DISPLAY [REFERENCE-DISPLAY] [-seed N]\n");
			return 2;
		}
	}
	if (nsides == 0) {
		fprintf(stderr, "usage: degenarcs DISPLAY [REFERENCE-DISPLAY] [-seed N]\n");
		return 2;
	}
	XSetIOErrorHandler(io_error);
	for (int i = 1, k = 0; i < argc && k < nsides; i++) {
		if (strcmp(argv[i], "-seed") == 0) {
			i++;
			continue;
		}
		open_side(&sides[k++], argv[i]);
	}

	memcpy(dashes[0], report_dashes, sizeof(report_dashes));
	ndashes[0] = sizeof(report_dashes);
	srand(seed);
	for (int d = 1; d < 4; d++) {
		/* one-element lists too, and offsets past the list's length */
		ndashes[d] = d == 1 ? 1 : 1 + rand() % 15;
		for (int k = 0; k < ndashes[d]; k++)
			dashes[d][k] = (char)(1 + rand() % 12);
	}

	for (int d = 0; d < 4; d++)
	for (int h = 0; h <= 1; h++)
	for (int w = 0; w <= 20; w++)
	for (int lw = 1; lw <= 20; lw++) {
		char batch[96];

		for (int k = 0; k < nsides; k++)
			XClearWindow(sides[k].dpy, sides[k].win);
		for (int style = 0; style < 2; style++)
		for (int o = 0; o < 5; o++) {
			/* cap and join cycle so that every pair meets every
			 * width, style and offset across the batches */
			int c = (int)(cases % 4), j = (int)((cases / 4) % 3);
			int ang = (int)((cases / 12) % 4);

			for (int k = 0; k < nsides; k++)
				draw_case(&sides[k], h, w, lw,
					  style ? LineDoubleDash : LineOnOffDash,
					  offsets[o], dashes[d], ndashes[d],
					  caps[c], joins[j],
					  d == 0 && h == 0 ? 0 : ang);
			cases++;
		}
		batches++;
		snprintf(batch, sizeof(batch),
			 "dash list %d, arc %dx%d, line width %d", d, w, h, lw);
		for (int k = 0; k < nsides; k++)
			XSync(sides[k].dpy, False);
		if (nsides == 2 && !same_pixels(&sides[0], &sides[1], batch))
			ndiff++;
	}
	printf("degenarcs: %ld arcs in %ld batches, %d batch(es) differ from the reference\n",
	       cases, batches, ndiff);
	for (int k = 0; k < nsides; k++)
		XCloseDisplay(sides[k].dpy);
	return ndiff ? 1 : 0;
}

/*
 * extremes: the drawing cases of issue 12's undefined-behaviour reports,
 * drawn on two servers and compared pixel by pixel. Zero-width
 * PolySegment / PolyLine whose ends lie near -32768 and +32767 (clipped
 * to one and to several clip rectangles, solid and dashed, so the error
 * term is unwound over ~32768 steps), and zero-width arcs (ellipses, odd
 * and even circles, partial angles) wholly inside the clip, the fb-style
 * rasteriser's octant shift; and zero-width / zero-height CopyArea with
 * graphics exposures (the request behind issue 12's pixman assertion).
 *
 *   extremes -a DISPLAY -b DISPLAY     exit 0: identical; 1: a case differs
 *                                      (named, with its first pixel); 2: usage
 *                                      or connection error
 *
 * Run against a sanitized server, its log carries any UBSan report.
 */
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 640
#define H 480

typedef struct side {
	Display *dpy;
	Window win;
	GC gc;
} side;

static int open_side(side *s, const char *name)
{
	XSetWindowAttributes wa;

	s->dpy = XOpenDisplay(name);
	if (!s->dpy) {
		fprintf(stderr, "extremes: cannot open display %s\n", name);
		return 0;
	}
	wa.override_redirect = True;
	wa.background_pixel = 0;
	s->win = XCreateWindow(s->dpy, DefaultRootWindow(s->dpy), 10, 20, W, H,
			       0, CopyFromParent, InputOutput, CopyFromParent,
			       CWOverrideRedirect | CWBackPixel, &wa);
	XMapWindow(s->dpy, s->win);
	s->gc = XCreateGC(s->dpy, s->win, 0, NULL);
	XSync(s->dpy, False);
	return 1;
}

/* the GC state of one case: clip, line style */
static void set_gc(side *s, int nclip, int dashed, unsigned long fg)
{
	XRectangle r[3] = { { 0, 0, W, H }, { 30, 40, 200, 150 },
			    { 300, 200, 250, 200 } };

	XSetForeground(s->dpy, s->gc, fg);
	if (nclip == 1)
		XSetClipRectangles(s->dpy, s->gc, 0, 0, r, 1, Unsorted);
	else
		XSetClipRectangles(s->dpy, s->gc, 0, 0, r + 1, 2, Unsorted);
	XSetLineAttributes(s->dpy, s->gc, 0,
			   dashed ? LineOnOffDash : LineSolid, CapButt,
			   JoinMiter);
}

static void draw_segments(side *s, int seed)
{
	XSegment seg[8] = {
		{ -32768, -32768, 32767, 32000 },
		{ 32767, -32768, -32768, 31000 },
		{ -32768, 100, 32767, 300 },
		{ -30000, -32768, 400, 32767 },
		{ 32767, 32767, -32768, -32000 },
		{ -32768, 32767, 32767, -32768 },
		{ 100, -32768, 300, 32767 },
		{ -32768, -20000, 32767, 20000 },
	};

	for (int i = 0; i < 8; i++) {
		seg[i].x1 = (short)(seg[i].x1 + seed * (i & 1 ? -1 : 1));
		seg[i].y2 = (short)(seg[i].y2 - seed);
	}
	XDrawSegments(s->dpy, s->win, s->gc, seg, 8);
}

static void draw_lines(side *s, int seed)
{
	XPoint p[5] = { { -32768, -32768 }, { 32767, (short)(200 + seed) },
			{ 10, 32767 }, { (short)(-32000 + seed), 50 },
			{ 32767, -32768 } };

	XDrawLines(s->dpy, s->win, s->gc, p, 5, CoordModeOrigin);
}

static void draw_arcs(side *s, int seed)
{
	XArc a[10] = {
		{ 10, 10, 101, 41, 0, 360 * 64 },
		{ 150, 10, 40, 130, 0, 360 * 64 },
		{ 200, 150, 77, 77, 0, 360 * 64 },
		{ 300, 20, 78, 78, 0, 360 * 64 },
		{ 20, 200, 300, 90, 45 * 64, 200 * 64 },
		{ 400, 250, 201, 199, -30 * 64, -300 * 64 },
		{ 5, 5, 630, 470, 10 * 64, 350 * 64 },
		{ 0, 0, 639, 479, 0, 360 * 64 },
		{ 330, 100, 3, 250, 90 * 64, 180 * 64 },
		{ 100, 300, 251, 5, 0, 360 * 64 },
	};

	for (int i = 0; i < 10; i++) {
		a[i].angle1 = (short)(a[i].angle1 + seed * 97);
		if (a[i].width + seed < W - a[i].x)
			a[i].width = (unsigned short)(a[i].width + seed);
	}
	XDrawArcs(s->dpy, s->win, s->gc, a, 10);
}

/* issue 12's pixman assertion (pixman_region_append_non_o: r->x1 < r->x2):
 * a zero-width CopyArea of the window onto itself from partly outside it,
 * with graphics exposures, makes mi/miexpose.c's miHandleExposures build a
 * region of the empty source box; the copy itself draws nothing */
static void draw_empty_copy(side *s, int seed)
{
	XSetGraphicsExposures(s->dpy, s->gc, True);
	XFillRectangle(s->dpy, s->win, s->gc, 100, 100, 50, 50);
	XCopyArea(s->dpy, s->win, s->win, s->gc, 170, -16384 + seed, 0, 32768,
		  176, 129);
	XCopyArea(s->dpy, s->win, s->win, s->gc, -30, 20, 80 + (unsigned)seed, 0,
		  200, 200);
	XSetGraphicsExposures(s->dpy, s->gc, False);
}

/* 0 when the two windows hold the same pixels, else prints the first */
static int compare(side *a, side *b, const char *what)
{
	XImage *ia = XGetImage(a->dpy, a->win, 0, 0, W, H, AllPlanes, ZPixmap);
	XImage *ib = XGetImage(b->dpy, b->win, 0, 0, W, H, AllPlanes, ZPixmap);
	int bad = 0;

	if (!ia || !ib) {
		fprintf(stderr, "extremes: %s: GetImage failed\n", what);
		bad = 1;
	}
	for (int y = 0; !bad && y < H; y++)
		for (int x = 0; !bad && x < W; x++) {
			unsigned long pa = XGetPixel(ia, x, y) & 0xffffff;
			unsigned long pb = XGetPixel(ib, x, y) & 0xffffff;

			if (pa != pb) {
				printf("DIFF %s: pixel (%d,%d) a=0x%06lx b=0x%06lx\n",
				       what, x, y, pa, pb);
				bad = 1;
			}
		}
	if (ia)
		XDestroyImage(ia);
	if (ib)
		XDestroyImage(ib);
	return bad;
}

typedef void (*draw_fn)(side *, int);

int main(int argc, char **argv)
{
	const char *da = NULL, *db = NULL;
	static const struct {
		const char *name;
		draw_fn draw;
	} kinds[] = { { "PolySegment", draw_segments },
		      { "PolyLine", draw_lines },
		      { "PolyArc", draw_arcs },
		      { "CopyArea of width or height 0", draw_empty_copy } };
	side s[2];
	int ncase = 0, nbad = 0;

	for (int i = 1; i + 1 < argc; i += 2) {
		if (!strcmp(argv[i], "-a"))
			da = argv[i + 1];
		else if (!strcmp(argv[i], "-b"))
			db = argv[i + 1];
	}
	if (!da || !db || argc != 5) {
		fprintf(stderr, "usage: extremes -a DISPLAY -b DISPLAY\n");
		return 2;
	}
	if (!open_side(&s[0], da) || !open_side(&s[1], db))
		return 2;
	for (int k = 0; k < (int)(sizeof kinds / sizeof kinds[0]); k++)
		for (int nclip = 1; nclip <= 2; nclip++)
			for (int dashed = 0; dashed <= 1; dashed++)
				for (int seed = 0; seed < 4; seed++) {
					char what[96];

					snprintf(what, sizeof what,
						 "%s clip %d %s seed %d",
						 kinds[k].name, nclip,
						 dashed ? "dashed" : "solid",
						 seed);
					for (int i = 0; i < 2; i++) {
						XClearWindow(s[i].dpy, s[i].win);
						set_gc(&s[i], nclip, dashed,
						       0xff8000 + (unsigned)seed);
						kinds[k].draw(&s[i], seed * 3);
						XSync(s[i].dpy, False);
					}
					ncase++;
					nbad += compare(&s[0], &s[1], what);
				}
	printf("extremes: %d cases, %d differ\n", ncase, nbad);
	return nbad ? 1 : 0;
}

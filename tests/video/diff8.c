/*
 * tests/video: 8-bit windows against the stock Xvfb at depth 8 (§3: the
 * 8-bit visuals' pixels are one byte of the board's words). The same
 * random requests go to an 8-bit PseudoColor window tree on both servers
 * (a parent, two overlapping children, so that clips have many boxes and
 * window Ids clip in the engine), with a depth-8 pixmap and tile and a
 * bitmap stipple, every GC attribute random (all 16 functions, plane
 * masks and pixels with bits above the depth, wide and dashed lines, fill
 * styles, clip rectangles); after every op the window tree's and the
 * pixmap's pixel values (GetImage) must be equal. On Xvfb the window's
 * visual is the root's; on Xtitan it is one of the root's 8-bit siblings
 * of 24-bit TrueColor.
 *
 *   diff8 REF_DISPLAY TEST_DISPLAY [-seeds A-B] [-ops N]
 *
 * Prints one line per failing seed and "N passed, N failed" (seeds).
 */
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define WW 300
#define WH 220
#define PW 64

typedef struct {
	Display *dpy;
	Window win, kid[2];
	Pixmap pix, tile, stip, bits;
	GC gc;
	Font font;
	int errors;
} srv;

static uint64_t rs;

static uint32_t rnd(void)
{
	rs ^= rs << 13;
	rs ^= rs >> 7;
	rs ^= rs << 17;
	return (uint32_t)(rs >> 11);
}

static int below(int n)
{
	return (int)(rnd() % (uint32_t)n);
}

static int errcount;

static int on_error(Display *d, XErrorEvent *e)
{
	(void)d;
	(void)e;
	errcount++;
	return 0;
}

static int open_srv(srv *s, const char *name)
{
	XVisualInfo vi;
	XSetWindowAttributes a;

	s->dpy = XOpenDisplay(name);
	if (!s->dpy) {
		fprintf(stderr, "diff8: cannot open display %s\n", name);
		return 0;
	}
	if (!XMatchVisualInfo(s->dpy, DefaultScreen(s->dpy), 8, PseudoColor,
			      &vi)) {
		fprintf(stderr, "diff8: %s has no 8-bit PseudoColor visual\n",
			name);
		return 0;
	}
	a.colormap = XCreateColormap(s->dpy, DefaultRootWindow(s->dpy),
				     vi.visual, AllocNone);
	a.background_pixel = 0;
	a.border_pixel = 1;
	a.override_redirect = True;
	s->win = XCreateWindow(s->dpy, DefaultRootWindow(s->dpy), 0, 0, WW, WH,
			       0, 8, InputOutput, vi.visual,
			       CWColormap | CWBackPixel | CWBorderPixel |
			       CWOverrideRedirect, &a);
	a.background_pixel = 7;
	s->kid[0] = XCreateWindow(s->dpy, s->win, 40, 30, 120, 90, 2, 8,
				  InputOutput, vi.visual,
				  CWColormap | CWBackPixel | CWBorderPixel, &a);
	a.background_pixel = 200;
	s->kid[1] = XCreateWindow(s->dpy, s->win, 110, 70, 130, 100, 3, 8,
				  InputOutput, vi.visual,
				  CWColormap | CWBackPixel | CWBorderPixel, &a);
	XMapSubwindows(s->dpy, s->win);
	XMapWindow(s->dpy, s->win);
	s->pix = XCreatePixmap(s->dpy, s->win, PW, PW, 8);
	s->tile = XCreatePixmap(s->dpy, s->win, 13, 11, 8);
	s->stip = XCreatePixmap(s->dpy, s->win, 16, 9, 1);
	s->bits = XCreatePixmap(s->dpy, s->win, PW, PW, 1);
	s->gc = XCreateGC(s->dpy, s->win, 0, NULL);
	s->font = XLoadFont(s->dpy, "fixed");
	XSetErrorHandler(on_error);
	XSync(s->dpy, False);
	return 1;
}

/* Pixmap contents from the seed: the same on both servers. */
static void fill_pixmaps(srv *s, uint64_t seed)
{
	GC g8 = XCreateGC(s->dpy, s->pix, 0, NULL);
	GC g1 = XCreateGC(s->dpy, s->stip, 0, NULL);

	rs = seed * 0x9e3779b97f4a7c15ull + 1;
	for (int y = 0; y < PW; y += 4)
		for (int x = 0; x < PW; x += 4) {
			XSetForeground(s->dpy, g8, rnd() & 0xff);
			XFillRectangle(s->dpy, s->pix, g8, x, y, 4, 4);
		}
	for (int y = 0; y < 11; y++)
		for (int x = 0; x < 13; x++) {
			XSetForeground(s->dpy, g8, rnd() & 0xff);
			XDrawPoint(s->dpy, s->tile, g8, x, y);
		}
	for (int y = 0; y < 9; y++)
		for (int x = 0; x < 16; x++) {
			XSetForeground(s->dpy, g1, rnd() & 1);
			XDrawPoint(s->dpy, s->stip, g1, x, y);
		}
	XSetForeground(s->dpy, g1, 0);
	XFillRectangle(s->dpy, s->bits, g1, 0, 0, PW, PW);
	XFreeGC(s->dpy, g8);
	XFreeGC(s->dpy, g1);
	XSetWindowBackground(s->dpy, s->win, 0);
	XClearWindow(s->dpy, s->win);
	XClearWindow(s->dpy, s->kid[0]);
	XClearWindow(s->dpy, s->kid[1]);
}

static void random_gc(srv *s)
{
	XGCValues v;
	unsigned long m = GCFunction | GCPlaneMask | GCForeground |
			  GCBackground | GCLineWidth | GCLineStyle |
			  GCCapStyle | GCJoinStyle | GCFillStyle |
			  GCTileStipXOrigin | GCTileStipYOrigin | GCTile |
			  GCStipple | GCSubwindowMode | GCGraphicsExposures |
			  GCDashOffset | GCFont | GCArcMode;
	char dash[3];

	v.function = below(16);
	v.plane_mask = below(3) == 0 ? rnd() : below(2) ? 0xff : ~0ul;
	v.foreground = below(4) == 0 ? rnd() : rnd() & 0xff;
	v.background = below(4) == 0 ? rnd() : rnd() & 0xff;
	v.line_width = below(3) ? 0 : below(12);
	v.line_style = below(3);
	v.cap_style = below(4);
	v.join_style = below(3);
	v.fill_style = below(4);
	v.ts_x_origin = below(40) - 20;
	v.ts_y_origin = below(40) - 20;
	v.tile = s->tile;
	v.stipple = s->stip;
	v.subwindow_mode = below(4) == 0 ? IncludeInferiors : ClipByChildren;
	v.graphics_exposures = False;
	v.dash_offset = below(10);
	v.font = s->font;
	v.arc_mode = below(2);
	XChangeGC(s->dpy, s->gc, m, &v);
	dash[0] = (char)(1 + below(8));
	dash[1] = (char)(1 + below(8));
	dash[2] = (char)(1 + below(8));
	XSetDashes(s->dpy, s->gc, 0, dash, 1 + below(3));
	if (below(5) == 0) {
		XRectangle r[3];

		for (int i = 0; i < 3; i++) {
			r[i].x = (short)below(WW);
			r[i].y = (short)below(WH);
			r[i].width = (unsigned short)(1 + below(150));
			r[i].height = (unsigned short)(1 + below(120));
		}
		XSetClipRectangles(s->dpy, s->gc, below(20), below(20), r, 3,
				   Unsorted);
	} else {
		XSetClipMask(s->dpy, s->gc, None);
	}
}

static Drawable target(srv *s, int k)
{
	return k == 0 ? s->win : s->kid[k - 1];
}

static const char *op_names[] = {
	"FillRectangle", "PolyLine", "PolySegment", "PolyRectangle", "PolyArc",
	"FillArc", "FillPolygon", "PolyPoint", "DrawString", "ImageString",
	"PutImage Z", "PutImage XY", "CopyArea win-win", "CopyArea win-pix",
	"CopyArea pix-win", "CopyPlane pix-win", "CopyPlane win-bitmap",
	"ClearArea", "CopyPlane bitmap-win",
};
#define NOPS (int)(sizeof(op_names) / sizeof(op_names[0]))

static int coord(int n)
{
	return below(n + 40) - 20;
}

/* One random op, its parameters from the current rng state. */
static void op(srv *s, int o)
{
	Display *d = s->dpy;
	Drawable w = target(s, below(3));
	XPoint p[8];
	XSegment sg[4];
	XArc a[2];
	int n = 2 + below(6);

	for (int i = 0; i < 8; i++) {
		p[i].x = (short)coord(WW);
		p[i].y = (short)coord(WH);
	}
	switch (o) {
	case 0:
		XFillRectangle(d, w, s->gc, coord(WW), coord(WH),
			       1 + below(120), 1 + below(100));
		break;
	case 1:
		XDrawLines(d, w, s->gc, p, n, CoordModeOrigin);
		break;
	case 2:
		for (int i = 0; i < 4; i++) {
			sg[i].x1 = (short)coord(WW);
			sg[i].y1 = (short)coord(WH);
			sg[i].x2 = (short)coord(WW);
			sg[i].y2 = (short)coord(WH);
		}
		XDrawSegments(d, w, s->gc, sg, 4);
		break;
	case 3:
		XDrawRectangle(d, w, s->gc, coord(WW), coord(WH), below(120),
			       below(100));
		break;
	case 4:
	case 5:
		for (int i = 0; i < 2; i++) {
			a[i].x = (short)coord(WW);
			a[i].y = (short)coord(WH);
			a[i].width = (unsigned short)below(120);
			a[i].height = (unsigned short)below(100);
			a[i].angle1 = (short)(below(720) * 64 - 360 * 64);
			a[i].angle2 = (short)(below(720) * 64 - 360 * 64);
		}
		if (o == 4)
			XDrawArcs(d, w, s->gc, a, 2);
		else
			XFillArcs(d, w, s->gc, a, 2);
		break;
	case 6:
		XFillPolygon(d, w, s->gc, p, n, below(3), CoordModeOrigin);
		break;
	case 7:
		XDrawPoints(d, w, s->gc, p, 8, CoordModeOrigin);
		break;
	case 8:
		XDrawString(d, w, s->gc, coord(WW), coord(WH), "Xtitan 8-bit", 12);
		break;
	case 9:
		XDrawImageString(d, w, s->gc, coord(WW), coord(WH), "PseudoColor",
				 11);
		break;
	case 10:
	case 11: {
		int iw = 1 + below(70), ih = 1 + below(50);
		XImage *im = XCreateImage(d, DefaultVisual(d, DefaultScreen(d)),
					  8, o == 10 ? ZPixmap : XYPixmap, 0,
					  NULL, (unsigned)iw, (unsigned)ih, 32,
					  0);
		size_t sz = (size_t)im->bytes_per_line * (size_t)ih *
			    (o == 10 ? 1 : 8);

		im->data = malloc(sz);
		for (size_t i = 0; i < sz; i++)
			im->data[i] = (char)rnd();
		XPutImage(d, w, s->gc, im, 0, 0, coord(WW), coord(WH),
			  (unsigned)iw, (unsigned)ih);
		XDestroyImage(im);
		break;
	}
	case 12:
		XCopyArea(d, w, target(s, below(3)), s->gc, coord(WW), coord(WH),
			  (unsigned)below(150), (unsigned)below(120), coord(WW),
			  coord(WH));
		break;
	case 13:
		XCopyArea(d, w, s->pix, s->gc, coord(WW), coord(WH),
			  (unsigned)below(PW), (unsigned)below(PW), coord(PW),
			  coord(PW));
		break;
	case 14:
		XCopyArea(d, s->pix, w, s->gc, coord(PW), coord(PW),
			  (unsigned)below(PW + 10), (unsigned)below(PW + 10),
			  coord(WW), coord(WH));
		break;
	case 15:
		XCopyPlane(d, s->pix, w, s->gc, coord(PW), coord(PW),
			   (unsigned)below(PW), (unsigned)below(PW), coord(WW),
			   coord(WH), 1ul << below(8));
		break;
	case 16: {
		GC g1 = XCreateGC(d, s->bits, 0, NULL);

		XCopyPlane(d, w, s->bits, g1, coord(WW), coord(WH),
			   (unsigned)below(PW), (unsigned)below(PW), coord(PW),
			   coord(PW), 1ul << below(8));
		XFreeGC(d, g1);
		break;
	}
	case 17:
		XClearArea(d, w, coord(WW), coord(WH), (unsigned)below(100),
			   (unsigned)below(100), False);
		break;
	case 18:
		XCopyPlane(d, s->bits, w, s->gc, coord(PW), coord(PW),
			   (unsigned)below(PW), (unsigned)below(PW), coord(WW),
			   coord(WH), 1);
		break;
	}
}

/* Pixel values of the window tree (the parent, IncludeInferiors by
 * GetImage's definition of a window's contents) and of the pixmaps. */
static XImage *grab(srv *s, int which)
{
	XSync(s->dpy, False);
	if (which == 0)
		return XGetImage(s->dpy, s->win, 0, 0, WW, WH, 0xff, ZPixmap);
	if (which == 1)
		return XGetImage(s->dpy, s->pix, 0, 0, PW, PW, 0xff, ZPixmap);
	return XGetImage(s->dpy, s->bits, 0, 0, PW, PW, 1, ZPixmap);
}

static int compare(srv *a, srv *b, int *wx, int *wy, int *what,
		   unsigned long *va, unsigned long *vb)
{
	for (int k = 0; k < 3; k++) {
		XImage *ia = grab(a, k), *ib = grab(b, k);
		int w = k ? PW : WW, h = k ? PW : WH, bad = 0;

		if (!ia || !ib)
			bad = 1;
		for (int y = 0; !bad && y < h; y++)
			for (int x = 0; !bad && x < w; x++) {
				*va = XGetPixel(ia, x, y);
				*vb = XGetPixel(ib, x, y);
				if (*va != *vb) {
					*wx = x;
					*wy = y;
					bad = 1;
				}
			}
		if (ia)
			XDestroyImage(ia);
		if (ib)
			XDestroyImage(ib);
		if (bad) {
			*what = k;
			return 0;
		}
	}
	return 1;
}

int main(int argc, char **argv)
{
	srv a, b;
	int s0 = 1, s1 = 30, nops = 40, pass = 0, fail = 0;

	if (argc < 3) {
		fprintf(stderr, "usage: diff8 REF TEST [-seeds A-B] [-ops N]\n");
		return 2;
	}
	for (int i = 3; i + 1 < argc; i += 2) {
		if (!strcmp(argv[i], "-seeds"))
			sscanf(argv[i + 1], "%d-%d", &s0, &s1);
		else if (!strcmp(argv[i], "-ops"))
			nops = atoi(argv[i + 1]);
	}
	if (!open_srv(&a, argv[1]) || !open_srv(&b, argv[2]))
		return 2;
	for (int seed = s0; seed <= s1; seed++) {
		int ok = 1, x = 0, y = 0, what = 0;
		unsigned long va = 0, vb = 0;

		fill_pixmaps(&a, (uint64_t)seed);
		fill_pixmaps(&b, (uint64_t)seed);
		for (int k = 0; k < nops && ok; k++) {
			uint64_t st = (uint64_t)seed << 32 | (uint64_t)k;
			int o;

			for (int t = 0; t < 2; t++) {
				srv *s = t ? &b : &a;

				rs = st * 0x2545f4914f6cdd1dull + 7;
				random_gc(s);
				o = below(NOPS);
				op(s, o);
			}
			if (!compare(&a, &b, &x, &y, &what, &va, &vb)) {
				static const char *wn[] = { "window tree",
							    "depth-8 pixmap",
							    "bitmap" };

				printf("FAIL seed %d op %d (%s): %s pixel "
				       "(%d,%d) is %lu on the reference, %lu "
				       "under test\n", seed, k, op_names[o],
				       wn[what], x, y, va, vb);
				ok = 0;
			}
		}
		if (ok)
			pass++;
		else
			fail++;
	}
	printf("%d passed, %d failed\n", pass, fail);
	return fail ? 1 : 0;
}

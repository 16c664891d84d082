/*
 * The per-request counts of titanstat (issues 10 and 15), checked
 * exactly: this client zeroes the statistics (titanstat -reset), issues
 * a known list of requests, each by itself (the plural Xlib calls, which
 * never join a request to the one before), then runs titanstat and
 * compares its request table row by row with what each request must have
 * been: thin segments and arcs inside the window natively on the board,
 * wide dashed arcs, rectangles outlines and polygons through mi, drawing
 * on a pixmap by fb, RENDER composites through a transform as fallbacks
 * (with their reason), untransformed ones on the board. No other request
 * type may show a count (an mi decomposition's pieces counted as requests
 * of their own would). Then titanstat -reset must leave none.
 *
 *   stats_client TITANSTAT    (the display from $DISPLAY)
 *
 * PASS/FAIL lines; exit status 0 when all passed.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/Xrender.h>

#include "../common/xopen.h"

enum { BOARD, MI, FALLBACK, PIXMAP, NPATH };

typedef struct row {
	const char *name;
	unsigned long long n[NPATH];
} row;

/* What the requests below must give. */
static row expected[] = {
	{ "PolySegment", { 10, 0, 0, 0 } },
	{ "PolyArc", { 3, 5, 0, 0 } },
	{ "PolyFillRectangle", { 2, 0, 0, 4 } },
	{ "CopyArea", { 3, 0, 0, 1 } },
	{ "PolyRectangle", { 0, 2, 0, 0 } },
	{ "FillPoly", { 0, 2, 0, 0 } },
	{ "ImageText8", { 3, 0, 0, 0 } },
	{ "PolyText8", { 2, 0, 0, 0 } },
	{ "ClearArea", { 1, 0, 0, 0 } },
	{ "GetImage", { 2, 0, 0, 1 } }, /* board: as many as Xlib sent */
	{ "PutImage", { 1, 0, 0, 1 } },
	{ "RENDER:Composite", { 2, 0, 3, 1 } },
	{ "RENDER:FillRectangles", { 0, 1, 0, 0 } },
};
#define NEXPECTED (sizeof(expected) / sizeof(expected[0]))

static int failures;
static unsigned long getimage_win = 2;

static void check(int ok, const char *what)
{
	printf("%s %s\n", ok ? "PASS" : "FAIL", what);
	if (!ok)
		failures++;
}

/* titanstat's request table and the count of the "transform" reason. */
typedef struct table {
	row rows[128];
	char names[128][64];
	int n;
	unsigned long long transform;
	int found_table;
} table;

static int read_table(const char *titanstat, const char *args, table *t)
{
	char cmd[1024], line[512];
	int in_rows = 0, in_reasons = 0;
	FILE *f;

	memset(t, 0, sizeof(*t));
	snprintf(cmd, sizeof(cmd), "%s %s", titanstat, args);
	f = popen(cmd, "r");
	if (!f)
		return 0;
	while (fgets(line, sizeof(line), f)) {
		unsigned long long v[NPATH], c;
		char name[64], why[256];
		int len = (int)strlen(line);

		if (strncmp(line, "  request ", 10) == 0) {
			in_rows = t->found_table = 1;
			continue;
		}
		if (strncmp(line, "RENDER fallback reasons", 23) == 0) {
			in_rows = 0;
			in_reasons = 1;
			continue;
		}
		if (len < 3 || line[0] != ' ') {
			in_rows = 0;
			continue;
		}
		/* "  NAME (may have spaces)  b  m  f  p": the last four */
		if (in_rows && t->n < 128) {
			char *end = line + len, *p = end;
			int k;

			for (k = NPATH - 1; k >= 0; k--) {
				while (p > line && (p[-1] == ' ' ||
						    p[-1] == '\n'))
					p--;
				while (p > line && p[-1] != ' ')
					p--;
				v[k] = strtoull(p, NULL, 10);
			}
			while (p > line && p[-1] == ' ')
				p--;
			snprintf(t->names[t->n], sizeof(t->names[0]), "%.*s",
				 (int)(p - line - 2), line + 2);
			t->rows[t->n].name = t->names[t->n];
			memcpy(t->rows[t->n].n, v, sizeof(v));
			t->n++;
		} else if (in_reasons &&
			   sscanf(line, " %63s %llu %255[^\n]", name, &c,
				  why) == 3 &&
			   strcmp(name, "RENDER:Composite") == 0 &&
			   strcmp(why, "transform") == 0) {
			t->transform = c;
		}
	}
	return pclose(f) == 0;
}

static const row *find(const table *t, const char *name)
{
	for (int k = 0; k < t->n; k++)
		if (strcmp(t->rows[k].name, name) == 0)
			return &t->rows[k];
	return NULL;
}

static Picture argb_picture(Display *dpy, Window root, Pixmap *pix)
{
	XRenderPictFormat *f = XRenderFindStandardFormat(dpy,
							 PictStandardARGB32);
	XRenderColor c = { 0x8000, 0x2000, 0x1000, 0x8000 };
	Picture p;

	*pix = XCreatePixmap(dpy, root, 32, 32, 32);
	p = XRenderCreatePicture(dpy, *pix, f, 0, NULL);
	XRenderFillRectangle(dpy, PictOpSrc, p, &c, 0, 0, 32, 32);
	return p;
}

/* The requests whose counts `expected` lists, each its own request. */
static void draw(Display *dpy, Window win, Pixmap pix, GC thin, GC wide,
		 Picture wpic, Picture ppic, Picture src, Picture tsrc)
{
	XSegment seg[3] = { { 5, 5, 60, 8 }, { 5, 20, 5, 60 }, { 9, 9, 40,
								   40 } };
	XArc arc = { 100, 30, 40, 30, 0, 360 * 64 };
	XArc small = { 160, 30, 20, 20, 0, 270 * 64 };
	XRectangle r = { 4, 4, 20, 10 };
	XPoint poly[4] = { { 200, 100 }, { 260, 110 }, { 240, 160 },
			   { 190, 150 } };
	XRenderColor c = { 0x4000, 0x8000, 0x2000, 0xc000 };
	XRectangle rr[2] = { { 10, 150, 20, 20 }, { 40, 150, 20, 20 } };
	XImage *img;
	unsigned long n;

	for (int k = 0; k < 10; k++)
		XDrawSegments(dpy, win, thin, seg, 3);
	for (int k = 0; k < 5; k++)
		XDrawArcs(dpy, win, wide, &arc, 1);
	for (int k = 0; k < 3; k++)
		XDrawArcs(dpy, win, thin, &small, 1);
	for (int k = 0; k < 4; k++)
		XFillRectangles(dpy, pix, thin, &r, 1);
	for (int k = 0; k < 2; k++)
		XFillRectangles(dpy, win, thin, &r, 1);
	XCopyArea(dpy, pix, win, thin, 0, 0, 30, 30, 200, 10);
	XCopyArea(dpy, pix, win, thin, 0, 0, 30, 30, 240, 10);
	XCopyArea(dpy, win, pix, thin, 0, 0, 30, 30, 30, 30);
	XCopyArea(dpy, pix, pix, thin, 0, 0, 10, 10, 50, 50);
	XDrawRectangles(dpy, win, thin, &r, 1);
	XDrawRectangles(dpy, win, thin, &r, 1);
	XFillPolygon(dpy, win, thin, poly, 4, Convex, CoordModeOrigin);
	XFillPolygon(dpy, win, thin, poly, 4, Complex, CoordModeOrigin);
	for (int k = 0; k < 3; k++)
		XDrawImageString(dpy, win, thin, 20, 120, "board", 5);
	XDrawString(dpy, win, thin, 20, 140, "text", 4);
	XDrawString(dpy, win, thin, 60, 140, "more", 4);
	XClearArea(dpy, win, 250, 150, 20, 20, False);
	/* libX11 may send XGetImage of a window as more than one request;
	 * each is one on the board */
	n = NextRequest(dpy);
	for (int k = 0; k < 2; k++)
		XDestroyImage(XGetImage(dpy, win, 0, 0, 16, 16, AllPlanes,
					ZPixmap));
	getimage_win = NextRequest(dpy) - n;
	img = XGetImage(dpy, pix, 0, 0, 16, 16, AllPlanes, ZPixmap);
	XPutImage(dpy, win, thin, img, 0, 0, 100, 100, 16, 16);
	XPutImage(dpy, pix, thin, img, 0, 0, 40, 0, 16, 16);
	XDestroyImage(img);
	for (int k = 0; k < 3; k++)
		XRenderComposite(dpy, PictOpOver, tsrc, None, wpic, 0, 0, 0, 0,
				 120 + 20 * k, 160, 16, 16);
	for (int k = 0; k < 2; k++)
		XRenderComposite(dpy, PictOpOver, src, None, wpic, 0, 0, 0, 0,
				 10 + 20 * k, 100, 16, 16);
	XRenderComposite(dpy, PictOpOver, src, None, ppic, 0, 0, 0, 0, 0, 0,
			 16, 16);
	XRenderFillRectangles(dpy, PictOpOver, wpic, &c, rr, 2);
	XSync(dpy, False);
}

int main(int argc, char **argv)
{
	Display *dpy;
	Window root, win;
	Pixmap pix, spix, tpix;
	GC thin, wide;
	XGCValues gv;
	XSetWindowAttributes wa = { .background_pixel = 0xffffff,
				    .override_redirect = True };
	XEvent ev;
	Picture wpic, ppic, src, tsrc;
	XTransform half = { { { XDoubleToFixed(0.5), 0, 0 },
			      { 0, XDoubleToFixed(0.5), 0 },
			      { 0, 0, XDoubleToFixed(1) } } };
	char dashes[2] = { 6, 3 };
	char args[512], reset[600];
	table t;
	int ok;

	if (argc != 2) {
		fprintf(stderr, "usage: stats_client TITANSTAT\n");
		return 2;
	}
	dpy = xopen_retry(NULL);
	if (!dpy) {
		fprintf(stderr, "stats_client: cannot open display\n");
		return 2;
	}
	root = DefaultRootWindow(dpy);
	/* away from the software cursor at the screen's centre */
	win = XCreateWindow(dpy, root, 10, 10, 300, 200, 0, CopyFromParent,
			    InputOutput, CopyFromParent,
			    CWBackPixel | CWOverrideRedirect, &wa);
	XSelectInput(dpy, win, ExposureMask);
	XMapWindow(dpy, win);
	do
		XNextEvent(dpy, &ev);
	while (ev.type != Expose);
	pix = XCreatePixmap(dpy, win, 64, 64, DefaultDepth(dpy, 0));
	gv.foreground = 0x204080;
	gv.background = 0xf0e0d0;
	gv.font = XLoadFont(dpy, "fixed");
	thin = XCreateGC(dpy, win, GCForeground | GCBackground | GCFont, &gv);
	gv.line_width = 6;
	gv.line_style = LineOnOffDash;
	wide = XCreateGC(dpy, win, GCForeground | GCLineWidth | GCLineStyle,
			 &gv);
	XSetDashes(dpy, wide, 0, dashes, 2);
	wpic = XRenderCreatePicture(dpy, win, XRenderFindVisualFormat(dpy,
				    DefaultVisual(dpy, 0)), 0, NULL);
	ppic = XRenderCreatePicture(dpy, pix, XRenderFindVisualFormat(dpy,
				    DefaultVisual(dpy, 0)), 0, NULL);
	src = argb_picture(dpy, root, &spix);
	tsrc = argb_picture(dpy, root, &tpix);
	XRenderSetPictureTransform(dpy, tsrc, &half);
	XSync(dpy, False);

	snprintf(args, sizeof(args), "-display %s", DisplayString(dpy));
	snprintf(reset, sizeof(reset), "%s -reset", args);
	check(read_table(argv[1], reset, &t), "titanstat -reset runs");
	draw(dpy, win, pix, thin, wide, wpic, ppic, src, tsrc);

	for (size_t k = 0; k < NEXPECTED; k++)
		if (strcmp(expected[k].name, "GetImage") == 0)
			expected[k].n[BOARD] = getimage_win;
	ok = read_table(argv[1], args, &t);
	check(ok && t.found_table, "titanstat prints the request table");
	for (size_t k = 0; k < NEXPECTED; k++) {
		const row *e = &expected[k], *g = find(&t, e->name);
		char what[256];

		snprintf(what, sizeof(what), "%s: board %llu, mi %llu, "
			 "fallback %llu, pixmap %llu (got %llu %llu %llu %llu)",
			 e->name, e->n[BOARD], e->n[MI], e->n[FALLBACK],
			 e->n[PIXMAP], g ? g->n[BOARD] : 0, g ? g->n[MI] : 0,
			 g ? g->n[FALLBACK] : 0, g ? g->n[PIXMAP] : 0);
		check(g && memcmp(g->n, e->n, sizeof(e->n)) == 0, what);
	}
	/* no other request type drew: nothing counted twice */
	for (int k = 0; k < t.n; k++) {
		int known = strcmp(t.rows[k].name, "(server, no request)") == 0;
		char what[256];

		for (size_t j = 0; j < NEXPECTED && !known; j++)
			known = strcmp(t.rows[k].name, expected[j].name) == 0;
		snprintf(what, sizeof(what), "no count for %s", t.rows[k].name);
		if (!known)
			check(0, what);
	}
	check(t.transform == 3, "RENDER:Composite fallback reason "
	      "'transform' for 3 requests");

	snprintf(reset, sizeof(reset), "%s -reset", args);
	check(read_table(argv[1], reset, &t), "titanstat -reset runs again");
	ok = read_table(argv[1], args, &t) && t.found_table;
	for (int k = 0; k < t.n; k++)
		ok = ok && strcmp(t.rows[k].name, "(server, no request)") == 0;
	check(ok && t.transform == 0,
	      "after titanstat -reset no request type has a count");

	XCloseDisplay(dpy);
	printf("%d failed\n", failures);
	return failures ? 1 : 0;
}

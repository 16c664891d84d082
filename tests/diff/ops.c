/*
 * ops: the random operation generator of the differential test, one
 * generator per X request family: PolyPoint, PolyLine, PolySegment,
 * PolyRectangle, PolyArc, FillPolygon, PolyFillRectangle, PolyFillArc,
 * PutImage, CopyArea, CopyPlane, PolyText8/16, ImageText8/16, ClearArea,
 * window configuration (move, resize, stacking, map/unmap, backgrounds,
 * borders) and GetImage (its data goes into the op's digest).
 * No paper section: the X protocol is the spec here. Every op first changes
 * a few attributes of the GC it uses, draws with coordinates that run off
 * the drawable and negative, and writes a description (request, drawable,
 * arguments, full GC state) for the report.
 */
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "xdiff.h"
#include "xdiff_render.h"

typedef struct op {
	xd_target *t;
	xd_rng *r;
	char *desc;
	size_t len, o;
	int g;      /* GC index used */
	int dst;    /* destination drawable index */
	int dw, dh; /* its size */
} op;

static void say(op *p, const char *fmt, ...)
{
	if (p->o >= p->len)
		return;
	va_list ap;
	va_start(ap, fmt);
	int n = vsnprintf(p->desc + p->o, p->len - p->o, fmt, ap);
	va_end(ap);
	if (n > 0)
		p->o += (size_t)n;
	if (p->o >= p->len)
		p->o = p->len;
}

static void say_gc(op *p)
{
	char buf[1024];
	xd_gc_describe(&p->t->m.gc[p->g], buf, sizeof buf);
	say(p, " | gc%d: %s", p->g, buf);
}

static void drawable_size(const xd_target *t, int d, int *w, int *h)
{
	if (d < XD_NWIN)
		*w = t->m.win[d].w, *h = t->m.win[d].h;
	else if (d == XD_PIX24)
		*w = XD_PIX24_W, *h = XD_PIX24_H;
	else
		*w = XD_BITMAP_W, *h = XD_BITMAP_H;
}

/* Mostly windows (what the engine draws), the big top-levels most, and
 * sometimes the pixmap (drawn by fb on both servers, then copied). */
static void pick_target(op *p)
{
	int k = xd_range(p->r, 0, 99);
	p->dst = k < 35 ? 0 : k < 65 ? 1 : k < 90 ? xd_range(p->r, 2, XD_NWIN - 1) : XD_PIX24;
	drawable_size(p->t, p->dst, &p->dw, &p->dh);
	p->g = xd_range(p->r, 0, XD_NGC - 1);
	if (xd_chance(p->r, 80))
		xd_gc_mutate(p->t, p->r, p->g, xd_range(p->r, 1, 4));
}

static Drawable D(op *p) { return p->t->draw[p->dst]; }
static GC G(op *p) { return p->t->gc[p->g]; }

/* A coordinate along a side of length n, sometimes off the drawable. */
static int coord(op *p, int n)
{
	return xd_chance(p->r, 80) ? xd_range(p->r, -20, n + 20) : xd_range(p->r, -200, n + 200);
}

static void random_points(op *p, XPoint *pt, int n, int mode)
{
	for (int i = 0; i < n; i++) {
		if (mode == CoordModePrevious && i > 0) {
			pt[i].x = (short)xd_range(p->r, -60, 60);
			pt[i].y = (short)xd_range(p->r, -60, 60);
		} else {
			pt[i].x = (short)coord(p, p->dw);
			pt[i].y = (short)coord(p, p->dh);
		}
	}
}

static void say_points(op *p, const XPoint *pt, int n)
{
	for (int i = 0; i < n && i < 24; i++)
		say(p, " (%d,%d)", pt[i].x, pt[i].y);
	if (n > 24)
		say(p, " ...");
}

static void op_poly_point(op *p)
{
	XPoint pt[64];
	int n = xd_range(p->r, 1, 64);
	int mode = xd_chance(p->r, 50) ? CoordModeOrigin : CoordModePrevious;
	random_points(p, pt, n, mode);
	XDrawPoints(p->t->dpy, D(p), G(p), pt, n, mode);
	say(p, "PolyPoint %s n=%d mode=%s", xd_draw_name(p->dst), n, mode ? "Previous" : "Origin");
	say_points(p, pt, n);
}

static void op_poly_line(op *p)
{
	XPoint pt[16];
	int n = xd_range(p->r, 2, 14);
	int mode = xd_chance(p->r, 60) ? CoordModeOrigin : CoordModePrevious;
	random_points(p, pt, n, mode);
	bool closed = mode == CoordModeOrigin && xd_chance(p->r, 25);
	if (closed)
		pt[n++] = pt[0]; /* a closed path joins at its start instead of capping */
	if (xd_chance(p->r, 10))
		pt[1] = mode == CoordModeOrigin ? pt[0] : (XPoint){ 0, 0 }; /* zero-length segment */
	XDrawLines(p->t->dpy, D(p), G(p), pt, n, mode);
	say(p, "PolyLine %s n=%d mode=%s%s", xd_draw_name(p->dst), n, mode ? "Previous" : "Origin",
	    closed ? " closed" : "");
	say_points(p, pt, n);
}

static void op_poly_segment(op *p)
{
	XSegment s[12];
	int n = xd_range(p->r, 1, 12);
	say(p, "PolySegment %s n=%d", xd_draw_name(p->dst), n);
	for (int i = 0; i < n; i++) {
		s[i].x1 = (short)coord(p, p->dw), s[i].y1 = (short)coord(p, p->dh);
		int k = xd_range(p->r, 0, 9);
		if (k == 0) /* horizontal, vertical, degenerate */
			s[i].x2 = (short)coord(p, p->dw), s[i].y2 = s[i].y1;
		else if (k == 1)
			s[i].x2 = s[i].x1, s[i].y2 = (short)coord(p, p->dh);
		else if (k == 2)
			s[i].x2 = s[i].x1, s[i].y2 = s[i].y1;
		else
			s[i].x2 = (short)coord(p, p->dw), s[i].y2 = (short)coord(p, p->dh);
		say(p, " (%d,%d)-(%d,%d)", s[i].x1, s[i].y1, s[i].x2, s[i].y2);
	}
	XDrawSegments(p->t->dpy, D(p), G(p), s, n);
}

static void random_rects(op *p, XRectangle *rc, int n)
{
	for (int i = 0; i < n; i++) {
		rc[i].x = (short)coord(p, p->dw), rc[i].y = (short)coord(p, p->dh);
		rc[i].width = (unsigned short)xd_range(p->r, 0, xd_chance(p->r, 80) ? 120 : 400);
		rc[i].height = (unsigned short)xd_range(p->r, 0, xd_chance(p->r, 80) ? 100 : 300);
		say(p, " %dx%d+%d+%d", rc[i].width, rc[i].height, rc[i].x, rc[i].y);
	}
}

static void op_poly_rectangle(op *p)
{
	XRectangle rc[8];
	int n = xd_range(p->r, 1, 8);
	say(p, "PolyRectangle %s n=%d", xd_draw_name(p->dst), n);
	random_rects(p, rc, n);
	XDrawRectangles(p->t->dpy, D(p), G(p), rc, n);
}

static void op_poly_fill_rectangle(op *p)
{
	XRectangle rc[8];
	int n = xd_range(p->r, 1, 8);
	say(p, "PolyFillRectangle %s n=%d", xd_draw_name(p->dst), n);
	random_rects(p, rc, n);
	XFillRectangles(p->t->dpy, D(p), G(p), rc, n);
}

static void random_arcs(op *p, XArc *a, int n)
{
	for (int i = 0; i < n; i++) {
		a[i].x = (short)coord(p, p->dw), a[i].y = (short)coord(p, p->dh);
		a[i].width = (unsigned short)xd_range(p->r, 0, xd_chance(p->r, 85) ? 120 : 300);
		a[i].height = xd_chance(p->r, 30) ? a[i].width : (unsigned short)xd_range(p->r, 0, 120);
		int k = xd_range(p->r, 0, 3);
		a[i].angle1 = (short)(k == 0 ? 0 : xd_range(p->r, -360 * 64, 360 * 64));
		a[i].angle2 = (short)(k <= 1 ? 360 * 64 : xd_range(p->r, -400 * 64, 400 * 64));
		say(p, " %dx%d+%d+%d %d,%d", a[i].width, a[i].height, a[i].x, a[i].y, a[i].angle1, a[i].angle2);
	}
}

static void op_poly_arc(op *p)
{
	XArc a[6];
	int n = xd_range(p->r, 1, 6);
	say(p, "PolyArc %s n=%d", xd_draw_name(p->dst), n);
	random_arcs(p, a, n);
	XDrawArcs(p->t->dpy, D(p), G(p), a, n);
}

static void op_poly_fill_arc(op *p)
{
	XArc a[6];
	int n = xd_range(p->r, 1, 6);
	say(p, "PolyFillArc %s n=%d", xd_draw_name(p->dst), n);
	random_arcs(p, a, n);
	XFillArcs(p->t->dpy, D(p), G(p), a, n);
}

static long cross(XPoint o, XPoint a, XPoint b)
{
	return (long)(a.x - o.x) * (b.y - o.y) - (long)(a.y - o.y) * (b.x - o.x);
}

static int cmp_point(const void *a, const void *b)
{
	const XPoint *p = a, *q = b;
	return p->x != q->x ? p->x - q->x : p->y - q->y;
}

/* Strict convex hull (monotone chain): a Convex shape hint must be true,
 * else the result is undefined by the protocol. */
static int convex_hull(XPoint *pt, int n, XPoint *out)
{
	qsort(pt, (size_t)n, sizeof *pt, cmp_point);
	int k = 0;
	for (int i = 0; i < n; i++) {
		while (k >= 2 && cross(out[k - 2], out[k - 1], pt[i]) <= 0)
			k--;
		out[k++] = pt[i];
	}
	for (int i = n - 2, lo = k + 1; i >= 0; i--) {
		while (k >= lo && cross(out[k - 2], out[k - 1], pt[i]) <= 0)
			k--;
		out[k++] = pt[i];
	}
	return k > 1 ? k - 1 : k;
}

static int cmp_int(const void *a, const void *b)
{
	return *(const int *)a - *(const int *)b;
}

static void op_fill_polygon(op *p)
{
	XPoint pt[24], hull[50];
	int n = xd_range(p->r, 3, 20);
	int shape = xd_range(p->r, Complex, Convex);
	int cx = coord(p, p->dw), cy = coord(p, p->dh);
	int rad = xd_range(p->r, 5, xd_chance(p->r, 80) ? 120 : 300);
	XPoint *use = pt;
	if (shape == Complex) {
		for (int i = 0; i < n; i++)
			pt[i].x = (short)(cx + xd_range(p->r, -rad, rad)), pt[i].y = (short)(cy + xd_range(p->r, -rad, rad));
	} else {
		/* Nonconvex: star-shaped around (cx,cy), angles sorted, so simple. */
		int ang[24];
		for (int i = 0; i < n; i++)
			ang[i] = xd_range(p->r, 0, 3599);
		qsort(ang, (size_t)n, sizeof ang[0], cmp_int);
		for (int i = 0; i < n; i++) {
			double a = ang[i] * 3.14159265358979 / 1800.0;
			int rr = shape == Nonconvex ? xd_range(p->r, rad / 4, rad) : rad;
			pt[i].x = (short)(cx + (int)(rr * cos(a)));
			pt[i].y = (short)(cy + (int)(rr * sin(a)));
		}
		if (shape == Convex) {
			n = convex_hull(pt, n, hull);
			use = hull;
			if (n < 3) /* degenerate hull: still a valid, if empty, request */
				n = n < 1 ? 1 : n;
		}
	}
	int mode = CoordModeOrigin;
	XPoint sent[50];
	memcpy(sent, use, sizeof(XPoint) * (size_t)n);
	if (xd_chance(p->r, 25)) {
		mode = CoordModePrevious;
		for (int i = n - 1; i > 0; i--)
			sent[i].x = (short)(sent[i].x - sent[i - 1].x), sent[i].y = (short)(sent[i].y - sent[i - 1].y);
	}
	static const char *const shapes[] = { "Complex", "Nonconvex", "Convex" };
	say(p, "FillPolygon %s shape=%s mode=%s n=%d", xd_draw_name(p->dst), shapes[shape],
	    mode ? "Previous" : "Origin", n);
	say_points(p, sent, n);
	XFillPolygon(p->t->dpy, D(p), G(p), sent, n, shape, mode);
}

static void op_put_image(op *p)
{
	static const char *const fmts[] = { "XYBitmap", "XYPixmap", "ZPixmap" };
	int format = xd_range(p->r, XYBitmap, ZPixmap);
	int w = xd_range(p->r, 1, xd_chance(p->r, 80) ? 100 : 260);
	int h = xd_range(p->r, 1, xd_chance(p->r, 80) ? 80 : 200);
	int depth = format == XYBitmap ? 1 : p->t->depth;
	XImage *im = xd_create_image(p->t, depth, format, w, h);
	xd_random_fill_image(im, p->r);
	int sx = xd_range(p->r, 0, w - 1), sy = xd_range(p->r, 0, h - 1);
	int pw = xd_range(p->r, 1, w - sx), ph = xd_range(p->r, 1, h - sy);
	int dx = coord(p, p->dw), dy = coord(p, p->dh);
	XPutImage(p->t->dpy, D(p), G(p), im, sx, sy, dx, dy, (unsigned)pw, (unsigned)ph);
	XDestroyImage(im);
	say(p, "PutImage %s format=%s image %dx%d src (%d,%d) size %dx%d to (%d,%d)", xd_draw_name(p->dst),
	    fmts[format], w, h, sx, sy, pw, ph, dx, dy);
}

/* Any window, or the pixmap: the source of a copy. */
static int pick_source(op *p, bool allow_bitmap)
{
	int k = xd_range(p->r, 0, 9);
	if (allow_bitmap && k == 0)
		return XD_BITMAP;
	if (k <= 2)
		return XD_PIX24;
	return xd_chance(p->r, 40) ? p->dst < XD_NWIN ? p->dst : 0 : xd_range(p->r, 0, XD_NWIN - 1);
}

static void copy_rect(op *p, int src, int *sx, int *sy, int *w, int *h, int *dx, int *dy)
{
	int sw, sh;
	drawable_size(p->t, src, &sw, &sh);
	*sx = xd_range(p->r, -40, sw), *sy = xd_range(p->r, -40, sh);
	*w = xd_range(p->r, 1, xd_chance(p->r, 80) ? 120 : 300);
	*h = xd_range(p->r, 1, xd_chance(p->r, 80) ? 100 : 250);
	if (src == p->dst && xd_chance(p->r, 70)) { /* overlapping scroll */
		*dx = *sx + xd_range(p->r, -25, 25), *dy = *sy + xd_range(p->r, -25, 25);
	} else {
		*dx = coord(p, p->dw), *dy = coord(p, p->dh);
	}
}

static void op_copy_area(op *p)
{
	int src = pick_source(p, false);
	int sx, sy, w, h, dx, dy;
	copy_rect(p, src, &sx, &sy, &w, &h, &dx, &dy);
	XCopyArea(p->t->dpy, p->t->draw[src], D(p), G(p), sx, sy, (unsigned)w, (unsigned)h, dx, dy);
	say(p, "CopyArea %s -> %s %dx%d+%d+%d to (%d,%d)", xd_draw_name(src), xd_draw_name(p->dst), w, h, sx, sy,
	    dx, dy);
}

static void op_copy_plane(op *p)
{
	int src = pick_source(p, true);
	if (xd_chance(p->r, 25))
		src = XD_BITMAP;
	int sx, sy, w, h, dx, dy;
	unsigned long plane = src == XD_BITMAP ? 1 : 1UL << xd_range(p->r, 0, p->t->depth - 1);
	if (src != XD_BITMAP && xd_chance(p->r, 15)) {
		/* deep source into the bitmap, drawn with the depth-1 GC */
		p->dst = XD_BITMAP;
		drawable_size(p->t, p->dst, &p->dw, &p->dh);
		copy_rect(p, src, &sx, &sy, &w, &h, &dx, &dy);
		XGCValues v;
		v.function = xd_range(p->r, 0, 15);
		v.foreground = xd_range(p->r, 0, 1), v.background = xd_range(p->r, 0, 1);
		XChangeGC(p->t->dpy, p->t->gc1, GCFunction | GCForeground | GCBackground, &v);
		XCopyPlane(p->t->dpy, p->t->draw[src], D(p), p->t->gc1, sx, sy, (unsigned)w, (unsigned)h, dx, dy,
			   plane);
		say(p, "CopyPlane %s -> bitmap plane 0x%lx %dx%d+%d+%d to (%d,%d) | bitmap gc: function=%s fg=%lu bg=%lu",
		    xd_draw_name(src), plane, w, h, sx, sy, dx, dy, xd_function_names[v.function], v.foreground,
		    v.background);
		return;
	}
	copy_rect(p, src, &sx, &sy, &w, &h, &dx, &dy);
	XCopyPlane(p->t->dpy, p->t->draw[src], D(p), G(p), sx, sy, (unsigned)w, (unsigned)h, dx, dy, plane);
	say(p, "CopyPlane %s -> %s plane 0x%lx %dx%d+%d+%d to (%d,%d)", xd_draw_name(src), xd_draw_name(p->dst), plane,
	    w, h, sx, sy, dx, dy);
}

static char random_char(op *p)
{
	return (char)(xd_chance(p->r, 85) ? xd_range(p->r, 32, 126) : xd_range(p->r, 0, 255));
}

static XChar2b random_char2b(op *p)
{
	XChar2b c;
	switch (xd_range(p->r, 0, 3)) {
	case 0: c.byte1 = 0, c.byte2 = (unsigned char)random_char(p); break;          /* 8-bit range */
	case 1: c.byte1 = (unsigned char)xd_range(p->r, 0x21, 0x50), c.byte2 = (unsigned char)xd_range(p->r, 0x21, 0x7e); break; /* JIS rows */
	case 2: c.byte1 = (unsigned char)xd_range(p->r, 0, 0x25), c.byte2 = (unsigned char)xd_range(p->r, 0, 255); break; /* ISO 10646 */
	default: c.byte1 = (unsigned char)xd_range(p->r, 0, 255), c.byte2 = (unsigned char)xd_range(p->r, 0, 255); break;
	}
	return c;
}

/* Text ops with a font in the GC; the shadow records it. */
static void ensure_font(op *p)
{
	xd_gcv *v = &p->t->m.gc[p->g];
	if (v->font < 0 || xd_chance(p->r, 40)) {
		v->font = xd_range(p->r, 0, XD_NFONT - 1);
		XSetFont(p->t->dpy, G(p), p->t->font[v->font]);
	}
}

static void op_poly_text(op *p, bool wide)
{
	ensure_font(p);
	enum { MAXI = 4, MAXC = 20 };
	XTextItem it[MAXI];
	XTextItem16 it16[MAXI];
	char chars[MAXI][MAXC];
	XChar2b chars16[MAXI][MAXC];
	int n = xd_range(p->r, 1, MAXI);
	int x = coord(p, p->dw), y = coord(p, p->dh);
	say(p, "PolyText%s %s at (%d,%d) items=%d:", wide ? "16" : "8", xd_draw_name(p->dst), x, y, n);
	for (int i = 0; i < n; i++) {
		int nc = xd_range(p->r, 0, MAXC);
		int delta = xd_chance(p->r, 60) ? 0 : xd_range(p->r, -12, 12);
		int f = xd_chance(p->r, 70) ? -1 : xd_range(p->r, 0, XD_NFONT - 1);
		Font font = f < 0 ? None : p->t->font[f];
		if (f >= 0)
			p->t->m.gc[p->g].font = f; /* PolyText's font change stays in the GC */
		say(p, " [font=%s delta=%d \"", f < 0 ? "same" : xd_font_names[f], delta);
		for (int c = 0; c < nc; c++) {
			if (wide) {
				chars16[i][c] = random_char2b(p);
				say(p, "\\x%02x%02x", chars16[i][c].byte1, chars16[i][c].byte2);
			} else {
				chars[i][c] = random_char(p);
				unsigned char u = (unsigned char)chars[i][c];
				say(p, u >= 32 && u < 127 && u != '"' && u != '\\' ? "%c" : "\\x%02x", u);
			}
		}
		say(p, "\"]");
		it[i] = (XTextItem){ chars[i], nc, delta, font };
		it16[i] = (XTextItem16){ chars16[i], nc, delta, font };
	}
	if (wide)
		XDrawText16(p->t->dpy, D(p), G(p), x, y, it16, n);
	else
		XDrawText(p->t->dpy, D(p), G(p), x, y, it, n);
}

static void op_image_text(op *p, bool wide)
{
	ensure_font(p);
	char s[64];
	XChar2b s16[64];
	int n = xd_range(p->r, 1, 48);
	int x = coord(p, p->dw), y = coord(p, p->dh);
	say(p, "ImageText%s %s at (%d,%d) n=%d \"", wide ? "16" : "8", xd_draw_name(p->dst), x, y, n);
	for (int c = 0; c < n; c++) {
		if (wide) {
			s16[c] = random_char2b(p);
			say(p, "\\x%02x%02x", s16[c].byte1, s16[c].byte2);
		} else {
			s[c] = random_char(p);
			unsigned char u = (unsigned char)s[c];
			say(p, u >= 32 && u < 127 && u != '"' && u != '\\' ? "%c" : "\\x%02x", u);
		}
	}
	say(p, "\"");
	if (wide)
		XDrawImageString16(p->t->dpy, D(p), G(p), x, y, s16, n);
	else
		XDrawImageString(p->t->dpy, D(p), G(p), x, y, s, n);
}

static void op_clear_area(op *p)
{
	int w = xd_range(p->r, 0, XD_NWIN - 1);
	xd_win *m = &p->t->m.win[w];
	int x = xd_range(p->r, -30, m->w), y = xd_range(p->r, -30, m->h);
	int cw = xd_chance(p->r, 15) ? 0 : xd_range(p->r, 1, 200); /* 0: to the window's edge */
	int ch = xd_chance(p->r, 15) ? 0 : xd_range(p->r, 1, 160);
	bool expose = xd_chance(p->r, 50);
	XClearArea(p->t->dpy, p->t->draw[w], x, y, (unsigned)cw, (unsigned)ch, expose);
	say(p, "ClearArea %s %dx%d+%d+%d exposures=%d", xd_draw_name(w), cw, ch, x, y, expose);
}

static void clamp_toplevel(xd_win *m)
{
	if (m->parent >= 0)
		return;
	if (m->w < 1) m->w = 1;
	if (m->h < 1) m->h = 1;
	int maxw = XD_AREA_W - 2 * m->bw, maxh = XD_AREA_H - 2 * m->bw;
	if (m->w > maxw) m->w = maxw;
	if (m->h > maxh) m->h = maxh;
	if (m->x < 0) m->x = 0;
	if (m->y < 0) m->y = 0;
	if (m->x + m->w + 2 * m->bw > XD_AREA_W) m->x = XD_AREA_W - m->w - 2 * m->bw;
	if (m->y + m->h + 2 * m->bw > XD_AREA_H) m->y = XD_AREA_H - m->h - 2 * m->bw;
}

static void op_window(op *p)
{
	Display *d = p->t->dpy;
	int i = xd_range(p->r, 0, XD_NWIN - 1);
	xd_win *m = &p->t->m.win[i];
	Window w = p->t->draw[i];
	switch (xd_range(p->r, 0, 7)) {
	case 0:
	case 1: /* move: the server copies the window's pixels (CopyWindow) */
		m->x += xd_range(p->r, -60, 60), m->y += xd_range(p->r, -60, 60);
		clamp_toplevel(m);
		XMoveWindow(d, w, m->x, m->y);
		say(p, "MoveWindow %s to (%d,%d)", xd_draw_name(i), m->x, m->y);
		break;
	case 2: /* move and resize */
		m->x += xd_range(p->r, -40, 40), m->y += xd_range(p->r, -40, 40);
		m->w += xd_range(p->r, -50, 50), m->h += xd_range(p->r, -50, 50);
		if (m->w < 1) m->w = 1;
		if (m->h < 1) m->h = 1;
		clamp_toplevel(m);
		XMoveResizeWindow(d, w, m->x, m->y, (unsigned)m->w, (unsigned)m->h);
		say(p, "MoveResizeWindow %s to %dx%d+%d+%d", xd_draw_name(i), m->w, m->h, m->x, m->y);
		break;
	case 3:
		if (xd_chance(p->r, 50)) {
			XRaiseWindow(d, w);
			say(p, "RaiseWindow %s", xd_draw_name(i));
		} else {
			XLowerWindow(d, w);
			say(p, "LowerWindow %s", xd_draw_name(i));
		}
		break;
	case 4:
		if (m->mapped && xd_chance(p->r, 70)) {
			XUnmapWindow(d, w);
			m->mapped = false;
			say(p, "UnmapWindow %s", xd_draw_name(i));
		} else {
			XMapWindow(d, w);
			m->mapped = true;
			say(p, "MapWindow %s", xd_draw_name(i));
		}
		break;
	case 5: {
		xd_set_background(p->t, i, p->r);
		bool all = xd_chance(p->r, 50);
		if (all)
			XClearWindow(d, w);
		else
			XClearArea(d, w, xd_range(p->r, -10, m->w), xd_range(p->r, -10, m->h),
				   (unsigned)xd_range(p->r, 0, 150), (unsigned)xd_range(p->r, 0, 150), True);
		static const char *const kinds[] = { "pixel", "pixmap", "ParentRelative" };
		say(p, "ChangeWindowAttributes %s background=%s 0x%06lx tile %dx%d then %s", xd_draw_name(i),
		    kinds[m->bg_kind], m->bg_pixel, m->bg_tile_w, m->bg_tile_h,
		    all ? "ClearWindow" : "ClearArea(exposures)");
		break;
	}
	case 6:
		if (xd_chance(p->r, 50)) {
			m->bw = xd_range(p->r, 0, 6);
			if (xd_no_borders)
				m->bw = 0;
			clamp_toplevel(m);
			XWindowChanges c = { .x = m->x, .y = m->y, .width = m->w, .height = m->h, .border_width = m->bw };
			XConfigureWindow(d, w, CWX | CWY | CWWidth | CWHeight | CWBorderWidth, &c);
			say(p, "ConfigureWindow %s border_width=%d %dx%d+%d+%d", xd_draw_name(i), m->bw, m->w, m->h,
			    m->x, m->y);
		} else if (xd_chance(p->r, 50)) {
			unsigned long px = xd_u32(p->r) & p->t->pixmask;
			XSetWindowBorder(d, w, px);
			say(p, "ChangeWindowAttributes %s border_pixel=0x%06lx", xd_draw_name(i), px);
		} else {
			int tw = xd_range(p->r, 1, 20), th = xd_range(p->r, 1, 20);
			Pixmap px = xd_random_pixmap(p->t, p->r, tw, th, p->t->depth);
			XSetWindowBorderPixmap(d, w, px);
			XFreePixmap(d, px);
			say(p, "ChangeWindowAttributes %s border_pixmap %dx%d", xd_draw_name(i), tw, th);
		}
		break;
	default: {
		int parent = m->parent;
		Window pw = parent < 0 ? p->t->top : p->t->draw[parent];
		int dir = xd_chance(p->r, 50) ? RaiseLowest : LowerHighest;
		XCirculateSubwindows(d, pw, dir);
		say(p, "CirculateWindow %s %s",
		    parent >= 0 ? xd_draw_name(parent) : p->t->top == p->t->root ? "root" : "frame",
		    dir == RaiseLowest ? "RaiseLowest" : "LowerHighest");
		break;
	}
	}
}

/* GetImage: the data read back, in every format, goes into the digest.
 * Windows may be obscured (contents then undefined by the protocol), so
 * the root (always fully visible) and the pixmaps are read. */
static void op_get_image(op *p)
{
	int src = xd_range(p->r, 0, 2);
	Drawable dr = src == 0 ? p->t->top : p->t->draw[src == 1 ? XD_PIX24 : XD_BITMAP];
	int sw = src == 0 ? XD_AREA_W : src == 1 ? XD_PIX24_W : XD_BITMAP_W;
	int sh = src == 0 ? XD_AREA_H : src == 1 ? XD_PIX24_H : XD_BITMAP_H;
	int w = xd_range(p->r, 1, 150), h = xd_range(p->r, 1, 120);
	if (w > sw) w = sw;
	if (h > sh) h = sh;
	int x = xd_range(p->r, 0, sw - w), y = xd_range(p->r, 0, sh - h);
	int format = xd_chance(p->r, 50) ? ZPixmap : XYPixmap;
	unsigned long pm = xd_chance(p->r, 50) ? AllPlanes : xd_u32(p->r);
	const char *name = src == 0 ? (p->t->top == p->t->root ? "root" : "frame") : xd_draw_name(src == 1 ? XD_PIX24 : XD_BITMAP);
	say(p, "GetImage %s %dx%d+%d+%d format=%s planemask=0x%lx", name, w, h, x, y,
	    format == ZPixmap ? "ZPixmap" : "XYPixmap", pm);
	XImage *im = XGetImage(p->t->dpy, dr, x, y, (unsigned)w, (unsigned)h, pm, format);
	p->t->log.getimages++;
	if (!im) {
		xd_log_fold(p->t, 0xdead);
		return;
	}
	xd_log_fold(p->t, ((uint64_t)im->depth << 32) | (uint64_t)im->format);
	for (int yy = 0; yy < h; yy++)
		for (int xx = 0; xx < w; xx++)
			xd_log_fold(p->t, XGetPixel(im, xx, yy));
	XDestroyImage(im);
}

typedef struct family {
	const char *name;
	int weight;
	void (*run)(op *p);
} family;

static void op_poly_text8(op *p) { op_poly_text(p, false); }
static void op_poly_text16(op *p) { op_poly_text(p, true); }
static void op_image_text8(op *p) { op_image_text(p, false); }
static void op_image_text16(op *p) { op_image_text(p, true); }

/* RENDER (render.c): the op's drawable, described in full */
static void op_render(op *p, void (*fn)(xd_target *, xd_rng *, int, int, int,
					char *, size_t))
{
	fn(p->t, p->r, p->dst, p->dw, p->dh, p->desc + p->o, p->len - p->o);
	p->o += strlen(p->desc + p->o);
}
static void op_render_composite(op *p) { op_render(p, xd_render_composite); }
static void op_render_glyphs(op *p) { op_render(p, xd_render_glyphs); }
static void op_render_fill(op *p) { op_render(p, xd_render_fill); }
static void op_render_traps(op *p) { op_render(p, xd_render_traps); }

/* colormap requests (cmap.c), the 8-bit category only */
static void op_cmap(op *p)
{
	xd_cmap_op(p->t, p->r, p->dst, p->dw, p->dh, p->g, p->desc + p->o, p->len - p->o);
	p->o += strlen(p->desc + p->o);
}

static bool is_render(void (*run)(op *))
{
	return run == op_render_composite || run == op_render_glyphs ||
	       run == op_render_fill || run == op_render_traps;
}

static const family families[] = {
	{ "PolyPoint", 5, op_poly_point },
	{ "PolyLine", 10, op_poly_line },
	{ "PolySegment", 8, op_poly_segment },
	{ "PolyRectangle", 6, op_poly_rectangle },
	{ "PolyArc", 8, op_poly_arc },
	{ "FillPolygon", 8, op_fill_polygon },
	{ "PolyFillRectangle", 8, op_poly_fill_rectangle },
	{ "PolyFillArc", 7, op_poly_fill_arc },
	{ "PutImage", 6, op_put_image },
	{ "CopyArea", 8, op_copy_area },
	{ "CopyPlane", 5, op_copy_plane },
	{ "PolyText8", 4, op_poly_text8 },
	{ "PolyText16", 3, op_poly_text16 },
	{ "ImageText8", 4, op_image_text8 },
	{ "ImageText16", 3, op_image_text16 },
	{ "ClearArea", 3, op_clear_area },
	{ "Window", 6, op_window },
	{ "GetImage", 2, op_get_image },
	{ "RenderComposite", 6, op_render_composite },
	{ "RenderCompositeGlyphs", 4, op_render_glyphs },
	{ "RenderFillRectangles", 3, op_render_fill },
	{ "RenderTrapezoids", 2, op_render_traps },
	{ "Colormap", 8, op_cmap },
};

bool xd_render = true;

/* The 8-bit category adds colormap requests (its RENDER requests draw
 * with the 8-bit visual's indexed format, render.c); the 24-bit
 * category's streams stay what they were. */
static int weight(const family *f)
{
	if (is_render(f->run) && !xd_render)
		return 0;
	if (f->run == op_cmap && xd_depth != 8)
		return 0;
	return f->weight;
}

/* Runs one random op on target t from stream r and describes it. */
void xd_op_run(xd_target *t, xd_rng *r, char *desc, size_t len)
{
	op p = { .t = t, .r = r, .desc = desc, .len = len };
	desc[0] = 0;
	int total = 0;
	for (size_t i = 0; i < sizeof families / sizeof families[0]; i++)
		total += weight(&families[i]);
	int k = xd_range(r, 0, total - 1);
	const family *f = families;
	while (k >= weight(f))
		k -= weight(f), f++;
	pick_target(&p);
	f->run(&p);
	bool uses_gc = f->run != op_clear_area && f->run != op_window && f->run != op_get_image &&
		       !is_render(f->run) && f->run != op_cmap && p.dst != XD_BITMAP;
	if (uses_gc)
		say_gc(&p);
}

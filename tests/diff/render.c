/*
 * render: the differential test's RENDER requests (issue 15; the RENDER
 * protocol is the spec): Composite with random operators (mostly Clear ..
 * Saturate, sometimes the disjoint, conjoint and blend ones), sources
 * (solid fills with arbitrary 16-bit colours, pixmaps of the a8r8g8b8,
 * x8r8g8b8, a8 and a1 formats with premultiplied random contents, repeat
 * none / normal / pad, sometimes a transform, a window), masks (none, a8,
 * a1, a8r8g8b8 with component alpha, solid), destinations (windows and
 * the depth-24 pixmap) with client clip rectangles and subwindow modes;
 * CompositeGlyphs from glyph sets of several formats and sizes, with and
 * without a mask format and with overlapping advances; FillRectangles;
 * Trapezoids, Triangles, TriStrip, TriFan (small and large, degenerate
 * and flat ones, with a8, a1 or no mask format and either poly edge) and
 * AddTraps (onto a window, and into an a8 / a1 mask then composited).
 * Pictures and glyph sets live for one op.
 */
#include <stdlib.h>
#include <string.h>

#include <X11/extensions/Xrender.h>

#include "xdiff_render.h"

static XRenderPictFormat *std_format(xd_target *t, int k)
{
	static const int std[4] = { PictStandardARGB32, PictStandardRGB24,
				    PictStandardA8, PictStandardA1 };
	return XRenderFindStandardFormat(t->dpy, std[k]);
}

/* The picture format of the scene's windows and pixmap: x8r8g8b8, or in
 * the 8-bit category (-depth 8) the 8-bit PseudoColor visual's indexed
 * format, which fits the depth-8 pixmap too. */
static XRenderPictFormat *draw_format(xd_target *t)
{
	return xd_depth == 8 ? XRenderFindVisualFormat(t->dpy, t->visual)
			     : std_format(t, 1);
}

static const int fmt_depth[4] = { 32, 24, 8, 1 };
static const char *const fmt_name[4] = { "a8r8g8b8", "x8r8g8b8", "a8", "a1" };

/* premultiplied random pixel, extremes often */
static uint32_t premul(xd_rng *r)
{
	int k = xd_range(r, 0, 7);
	if (k == 0)
		return 0;
	if (k == 1)
		return 0xffffffffu;
	uint32_t a = k == 2 ? 0xff : (uint32_t)xd_range(r, 0, 255), v = a << 24;
	for (int c = 0; c < 3; c++)
		v |= (uint32_t)xd_range(r, 0, (int)a) << (8 * c);
	return v;
}

/* A pixmap of format k (0..3) with random contents, w x h. */
static Pixmap fmt_pixmap(xd_target *t, xd_rng *r, int k, int w, int h)
{
	int depth = fmt_depth[k];
	Pixmap p = XCreatePixmap(t->dpy, t->root, (unsigned)w, (unsigned)h,
				 (unsigned)depth);
	XImage *im = XCreateImage(t->dpy, NULL, (unsigned)depth, ZPixmap, 0,
				  NULL, (unsigned)w, (unsigned)h, 32, 0);
	im->data = malloc((size_t)im->bytes_per_line * (size_t)h);
	for (int y = 0; y < h; y++)
		for (int x = 0; x < w; x++) {
			unsigned long v = k < 2 ? premul(r)
					  : k == 2 ? (xd_chance(r, 30)
						      ? (xd_chance(r, 50) ? 0 : 255)
						      : (unsigned long)xd_range(r, 0, 255))
					  : (unsigned long)xd_range(r, 0, 1);
			XPutPixel(im, x, y, v);
		}
	GC gc = XCreateGC(t->dpy, p, 0, NULL);
	XPutImage(t->dpy, p, gc, im, 0, 0, 0, 0, (unsigned)w, (unsigned)h);
	XFreeGC(t->dpy, gc);
	XDestroyImage(im);
	return p;
}

static XRenderColor random_color(xd_rng *r)
{
	XRenderColor c;
	uint32_t v = premul(r);
	if (xd_chance(r, 60)) { /* 8-bit colours, as Xft's */
		c.alpha = (unsigned short)((v >> 24) * 257);
		c.red = (unsigned short)((v >> 16 & 0xff) * 257);
		c.green = (unsigned short)((v >> 8 & 0xff) * 257);
		c.blue = (unsigned short)((v & 0xff) * 257);
	} else {
		c.alpha = (unsigned short)xd_range(r, 0, 0xffff);
		c.red = (unsigned short)xd_range(r, 0, c.alpha);
		c.green = (unsigned short)xd_range(r, 0, c.alpha);
		c.blue = (unsigned short)xd_range(r, 0, c.alpha);
	}
	return c;
}

static int random_op(xd_rng *r)
{
	int k = xd_range(r, 0, 99);
	if (k < 88)
		return xd_range(r, PictOpClear, PictOpSaturate);
	if (k < 94)
		return xd_range(r, PictOpDisjointClear, PictOpDisjointXor);
	if (k < 97)
		return xd_range(r, PictOpConjointClear, PictOpConjointXor);
	return xd_range(r, PictOpMultiply, PictOpHSLLuminosity);
}

/* In the 8-bit category an operator that does not read the destination
 * (Src or Clear: pixman fetches no destination for them), and no window
 * as a source: the stock Xvfb at depth 8 maps a pixel of an indexed
 * picture to a colour by a table it fills only for the 73 cells RENDER
 * allocated in the default colormap, so reading any other pixel value
 * (which core drawing leaves everywhere) gives what that memory held:
 * Xvfb against Xvfb differs then. tests/render/render8_client reads
 * defined pixels of an 8-bit window. */
static int dst_op(int op)
{
	if (xd_depth != 8)
		return op;
	return op % 4 == 0 ? PictOpClear : PictOpSrc;
}

/* A source or mask picture; what it is goes into desc. */
static Picture operand(xd_target *t, xd_rng *r, bool mask, char *desc,
		       size_t len)
{
	int k = xd_range(r, 0, 99);
	if (k < (mask ? 10 : 30)) {
		XRenderColor c = random_color(r);
		snprintf(desc, len, "solid(%04x,%04x,%04x,%04x)", c.red,
			 c.green, c.blue, c.alpha);
		return XRenderCreateSolidFill(t->dpy, &c);
	}
	if (!mask && k < 36 && xd_depth != 8) { /* a window of the scene */
		int wi = xd_range(r, 0, XD_NWIN - 1);
		XRenderPictureAttributes pa = { .subwindow_mode =
						xd_chance(r, 50) ? IncludeInferiors
								 : ClipByChildren };
		snprintf(desc, len, "window %s", xd_draw_name(wi));
		return XRenderCreatePicture(t->dpy, t->draw[wi],
					    draw_format(t), CPSubwindowMode,
					    &pa);
	}
	int f = mask ? (xd_chance(r, 50) ? 2 : xd_range(r, 0, 3))
		     : xd_range(r, 0, 3);
	int w = xd_chance(r, 30) ? 1 : xd_range(r, 1, 48);
	int h = xd_chance(r, 30) ? 1 : xd_range(r, 1, 40);
	Pixmap p = fmt_pixmap(t, r, f, w, h);
	XRenderPictureAttributes pa;
	unsigned long m = CPRepeat;
	int rk = xd_range(r, 0, 9);
	pa.repeat = rk < 5 ? RepeatNone : rk < 9 ? RepeatNormal : RepeatPad;
	if (mask && xd_chance(r, 30)) {
		pa.component_alpha = True;
		m |= CPComponentAlpha;
	}
	Picture pic = XRenderCreatePicture(t->dpy, p, std_format(t, f), m, &pa);
	XFreePixmap(t->dpy, p);
	bool xf = xd_chance(r, 5);
	if (xf) {
		XTransform tr = { { { 0x10000, 0x2000, 0 },
				    { 0, 0x10000, 0 },
				    { 0, 0, 0x10000 } } };
		XRenderSetPictureTransform(t->dpy, pic, &tr);
	}
	if (xd_chance(r, 10))
		XRenderSetPictureFilter(t->dpy, pic, xd_chance(r, 50) ? "good"
								      : "nearest",
					NULL, 0);
	snprintf(desc, len, "%s %dx%d repeat=%d%s%s", fmt_name[f], w, h,
		 pa.repeat, (m & CPComponentAlpha) ? " ca" : "",
		 xf ? " transformed" : "");
	return pic;
}

/* The destination picture on the op's drawable, with a client clip
 * sometimes and a subwindow mode. */
static Picture dest(xd_target *t, xd_rng *r, int dst, char *desc, size_t len)
{
	XRenderPictureAttributes pa = { .subwindow_mode =
					xd_chance(r, 20) ? IncludeInferiors
							 : ClipByChildren };
	Picture pic = XRenderCreatePicture(t->dpy, t->draw[dst],
					   draw_format(t), CPSubwindowMode,
					   &pa);
	int n = xd_chance(r, 25) ? xd_range(r, 1, 4) : 0;
	if (n) {
		XRectangle rc[4];
		for (int i = 0; i < n; i++) {
			rc[i].x = (short)xd_range(r, -10, 200);
			rc[i].y = (short)xd_range(r, -10, 150);
			rc[i].width = (unsigned short)xd_range(r, 1, 180);
			rc[i].height = (unsigned short)xd_range(r, 1, 140);
		}
		XRenderSetPictureClipRectangles(t->dpy, pic, xd_range(r, -5, 5),
						xd_range(r, -5, 5), rc, n);
	}
	snprintf(desc, len, "%s%s clip=%d", xd_draw_name(dst),
		 pa.subwindow_mode == IncludeInferiors ? " IncludeInferiors" : "",
		 n);
	return pic;
}

void xd_render_composite(xd_target *t, xd_rng *r, int dst, int dw, int dh,
			 char *desc, size_t len)
{
	char ds[96], ss[96], ms[96] = "none";
	Picture d = dest(t, r, dst, ds, sizeof ds);
	int op = dst_op(random_op(r));
	Picture s = operand(t, r, false, ss, sizeof ss);
	Picture m = xd_chance(r, 60) ? operand(t, r, true, ms, sizeof ms) : None;
	int x = xd_range(r, -20, dw), y = xd_range(r, -20, dh);
	int w = xd_range(r, 1, 160), h = xd_range(r, 1, 120);
	int sx = xd_range(r, -30, 60), sy = xd_range(r, -30, 60);
	int mx = xd_range(r, -30, 60), my = xd_range(r, -30, 60);
	XRenderComposite(t->dpy, op, s, m, d, sx, sy, mx, my, x, y,
			 (unsigned)w, (unsigned)h);
	snprintf(desc, len, "RenderComposite op=%d dst=%s src=%s (%d,%d) "
		 "mask=%s (%d,%d) at %d,%d %dx%d", op, ds, ss, sx, sy, ms, mx,
		 my, x, y, w, h);
	XRenderFreePicture(t->dpy, s);
	if (m)
		XRenderFreePicture(t->dpy, m);
	XRenderFreePicture(t->dpy, d);
}

/* A glyph set of format k (a8, a1, or argb32 for subpixel text), glyphs
 * 0..n-1 of one size (a "font"), random coverage. */
static GlyphSet glyph_set(xd_target *t, xd_rng *r, int k, int gw, int gh,
			  int n)
{
	XRenderPictFormat *f = std_format(t, k == 0 ? 2 : k == 1 ? 3 : 0);
	GlyphSet gs = XRenderCreateGlyphSet(t->dpy, f);
	for (int g = 0; g < n; g++) {
		XGlyphInfo gi = { .width = (unsigned short)gw,
				  .height = (unsigned short)gh,
				  .x = (short)xd_range(r, -2, 2),
				  .y = (short)xd_range(r, gh - 4, gh),
				  .xOff = (short)xd_range(r, gw - 3, gw + 1),
				  .yOff = 0 };
		int bpp = k == 0 ? 8 : k == 1 ? 1 : 32;
		int stride = ((gw * bpp + 31) / 32) * 4;
		char *img = calloc((size_t)stride, (size_t)gh);
		for (int y = 0; y < gh; y++)
			for (int x = 0; x < gw; x++) {
				if (!xd_chance(r, 60))
					continue;
				if (k == 0)
					img[y * stride + x] = (char)xd_range(r, 1, 255);
				else if (k == 1)
					img[y * stride + x / 8] |= (char)(1 << (x % 8));
				else {
					uint32_t v = premul(r);
					memcpy(img + y * stride + 4 * x, &v, 4);
				}
			}
		Glyph id = (Glyph)g;
		XRenderAddGlyphs(t->dpy, gs, &id, &gi, 1, img, stride * gh);
		free(img);
	}
	return gs;
}

void xd_render_glyphs(xd_target *t, xd_rng *r, int dst, int dw, int dh,
		      char *desc, size_t len)
{
	char ds[96], ss[96];
	Picture d = dest(t, r, dst, ds, sizeof ds);
	int op = dst_op(xd_chance(r, 70) ? PictOpOver : random_op(r));
	Picture s = operand(t, r, false, ss, sizeof ss);
	int k = xd_range(r, 0, 9) < 6 ? 0 : xd_range(r, 1, 2);
	int gw = xd_range(r, 4, 20), gh = xd_range(r, 6, 26), ng = 12;
	GlyphSet gs = glyph_set(t, r, k, gw, gh, ng);
	int mk = xd_range(r, 0, 3); /* mask format: none, the set's, a8, argb */
	XRenderPictFormat *mf = mk == 0 ? NULL
			       : mk == 1 ? std_format(t, k == 0 ? 2 : k == 1 ? 3 : 0)
			       : mk == 2 ? std_format(t, 2) : std_format(t, 0);
	char str[40];
	int n = xd_range(r, 1, 30);
	for (int i = 0; i < n; i++)
		str[i] = (char)xd_range(r, 0, ng - 1);
	int x = xd_range(r, -20, dw), y = xd_range(r, 0, dh + 10);
	int sx = xd_range(r, -10, 30), sy = xd_range(r, -10, 30);
	XRenderCompositeString8(t->dpy, op, s, d, mf, gs, sx, sy, x, y, str, n);
	snprintf(desc, len, "RenderCompositeGlyphs8 op=%d dst=%s src=%s (%d,%d) "
		 "glyphs=%s %dx%d mask=%d n=%d at %d,%d", op, ds, ss, sx, sy,
		 k == 0 ? "a8" : k == 1 ? "a1" : "argb32", gw, gh, mk, n, x, y);
	XRenderFreeGlyphSet(t->dpy, gs);
	XRenderFreePicture(t->dpy, s);
	XRenderFreePicture(t->dpy, d);
}

void xd_render_fill(xd_target *t, xd_rng *r, int dst, int dw, int dh,
		    char *desc, size_t len)
{
	char ds[96];
	Picture d = dest(t, r, dst, ds, sizeof ds);
	int op = dst_op(random_op(r));
	XRenderColor c = random_color(r);
	XRectangle rc[6];
	int n = xd_range(r, 1, 6);
	for (int i = 0; i < n; i++) {
		rc[i].x = (short)xd_range(r, -20, dw);
		rc[i].y = (short)xd_range(r, -20, dh);
		rc[i].width = (unsigned short)xd_range(r, 1, 120);
		rc[i].height = (unsigned short)xd_range(r, 1, 90);
	}
	XRenderFillRectangles(t->dpy, op, d, &c, rc, n);
	snprintf(desc, len, "RenderFillRectangles op=%d dst=%s colour=%04x,%04x,"
		 "%04x,%04x n=%d first %d,%d %dx%d", op, ds, c.red, c.green,
		 c.blue, c.alpha, n, rc[0].x, rc[0].y, rc[0].width,
		 rc[0].height);
	XRenderFreePicture(t->dpy, d);
}

/* A fixed-point coordinate in lo..hi with a random fraction (whole
 * pixels often). */
static XFixed rnd_fixed(xd_rng *r, int lo, int hi)
{
	int f = xd_chance(r, 30) ? 0 : xd_range(r, 0, 0xffff);
	return XDoubleToFixed(xd_range(r, lo, hi)) + f;
}

/* A point near the last (small shapes, as text and icons), or anywhere
 * on the drawable; sometimes on the last one's scan line or column
 * (flat edges, degenerate triangles). */
static XPointFixed rnd_point(xd_rng *r, const XPointFixed *near, int dw,
			     int dh)
{
	XPointFixed p;
	if (near && xd_chance(r, 60)) {
		int nx = near->x >> 16, ny = near->y >> 16;
		p.x = rnd_fixed(r, nx - 40, nx + 40);
		p.y = rnd_fixed(r, ny - 30, ny + 30);
	} else {
		p.x = rnd_fixed(r, -15, dw + 15);
		p.y = rnd_fixed(r, -15, dh + 15);
	}
	if (near && xd_chance(r, 10))
		p.y = near->y;
	if (near && xd_chance(r, 5))
		p.x = near->x;
	return p;
}

static XRenderPictFormat *shape_mask(xd_target *t, xd_rng *r,
				     const char **name)
{
	int k = xd_range(r, 0, 99);
	*name = k < 65 ? "a8" : k < 85 ? "a1" : "none";
	return k < 65 ? std_format(t, 2) : k < 85 ? std_format(t, 3) : NULL;
}

static void trapezoids(xd_target *t, xd_rng *r, Picture d, Picture s,
		       int op, int dw, int dh, char *what, size_t len)
{
	XTrapezoid tz[3];
	int n = xd_range(r, 1, 3);
	for (int i = 0; i < n; i++) {
		int top = xd_range(r, -10, dh), bot = top + xd_range(r, 1, 80);
		int l = xd_range(r, -10, dw), rr = l + xd_range(r, 1, 120);
		tz[i].top = XDoubleToFixed(top + xd_range(r, 0, 3) / 4.0);
		tz[i].bottom = XDoubleToFixed(bot);
		tz[i].left.p1.x = XDoubleToFixed(l);
		tz[i].left.p1.y = tz[i].top;
		tz[i].left.p2.x = XDoubleToFixed(l + xd_range(r, -30, 30) + 0.3);
		tz[i].left.p2.y = tz[i].bottom;
		tz[i].right.p1.x = XDoubleToFixed(rr);
		tz[i].right.p1.y = tz[i].top;
		tz[i].right.p2.x = XDoubleToFixed(rr + xd_range(r, -30, 30) + 0.7);
		tz[i].right.p2.y = tz[i].bottom;
	}
	XRenderPictFormat *mf = xd_chance(r, 70) ? std_format(t, 2)
			       : xd_chance(r, 50) ? std_format(t, 3) : NULL;
	XRenderCompositeTrapezoids(t->dpy, op, s, d, mf, xd_range(r, -10, 10),
				   xd_range(r, -10, 10), tz, n);
	snprintf(what, len, "RenderTrapezoids n=%d mask=%s", n,
		 mf ? (mf->depth == 8 ? "a8" : "a1") : "none");
}

/* Triangles, TriStrip or TriFan (mi turns the last two into
 * Triangles), with a mask format or without (then the picture's poly
 * edge decides a1 or a8). */
static void triangles(xd_target *t, xd_rng *r, Picture d, Picture s, int op,
		      int dw, int dh, char *what, size_t len)
{
	const char *mname;
	XRenderPictFormat *mf = shape_mask(t, r, &mname);
	bool sharp = xd_chance(r, 50);
	if (!mf) {
		XRenderPictureAttributes pa = { .poly_edge = sharp
						? PolyEdgeSharp : PolyEdgeSmooth };
		XRenderChangePicture(t->dpy, d, CPPolyEdge, &pa);
	}
	int kind = xd_range(r, 0, 2);
	int xs = xd_range(r, -10, 10), ys = xd_range(r, -10, 10);
	XPointFixed pts[10];
	int np = kind == 0 ? 3 * xd_range(r, 1, 3) : xd_range(r, 3, 10);
	for (int i = 0; i < np; i++)
		pts[i] = rnd_point(r, i ? &pts[i - 1] : NULL, dw, dh);
	if (kind == 0)
		XRenderCompositeTriangles(t->dpy, op, s, d, mf, xs, ys,
					  (const XTriangle *)(const void *)pts,
					  np / 3);
	else if (kind == 1)
		XRenderCompositeTriStrip(t->dpy, op, s, d, mf, xs, ys, pts, np);
	else
		XRenderCompositeTriFan(t->dpy, op, s, d, mf, xs, ys, pts, np);
	snprintf(what, len, "Render%s points=%d first %.2f,%.2f mask=%s%s",
		 kind == 0 ? "Triangles" : kind == 1 ? "TriStrip" : "TriFan",
		 np, XFixedToDouble(pts[0].x), XFixedToDouble(pts[0].y), mname,
		 mf ? "" : sharp ? " sharp" : " smooth");
}

/* AddTraps into the destination window's picture (pixman rasterises
 * only into alpha-only images: nothing changes) and into an a8 or a1
 * pixmap picture, which then masks a composite of the source onto the
 * destination. */
static void add_traps(xd_target *t, xd_rng *r, Picture d, Picture s, int op,
		      int dw, int dh, char *what, size_t len)
{
	XTrap tr[4];
	int n = xd_range(r, 1, 4);
	for (int i = 0; i < n; i++) {
		XFixed y0 = rnd_fixed(r, -10, dh), y1 = y0 + rnd_fixed(r, 0, 70);
		XFixed l = rnd_fixed(r, -10, dw);
		tr[i].top.y = y0;
		tr[i].top.left = l;
		tr[i].top.right = l + rnd_fixed(r, 0, 90);
		tr[i].bottom.y = y1;
		tr[i].bottom.left = l + rnd_fixed(r, -30, 30);
		tr[i].bottom.right = tr[i].bottom.left + rnd_fixed(r, -5, 90);
	}
	int xo = xd_range(r, -10, 10), yo = xd_range(r, -10, 10);
	if (xd_chance(r, 30)) {
		XRenderAddTraps(t->dpy, d, xo, yo, tr, n);
		snprintf(what, len, "RenderAddTraps n=%d onto the window", n);
		return;
	}
	int f = xd_chance(r, 75) ? 2 : 3, mw = xd_range(r, 1, 200),
	    mh = xd_range(r, 1, 150);
	Pixmap p = XCreatePixmap(t->dpy, t->root, (unsigned)mw, (unsigned)mh,
				 (unsigned)fmt_depth[f]);
	XRenderPictureAttributes pa = { .repeat = xd_chance(r, 20) };
	Picture m = XRenderCreatePicture(t->dpy, p, std_format(t, f), CPRepeat,
					 &pa);
	XFreePixmap(t->dpy, p);
	XRenderColor clear = { 0, 0, 0, 0 };
	XRenderFillRectangle(t->dpy, PictOpSrc, m, &clear, 0, 0, (unsigned)mw,
			     (unsigned)mh);
	XRenderAddTraps(t->dpy, m, xo, yo, tr, n);
	int x = xd_range(r, -20, dw), y = xd_range(r, -20, dh);
	XRenderComposite(t->dpy, op, s, m, d, xd_range(r, -10, 30),
			 xd_range(r, -10, 30), 0, 0, x, y, (unsigned)mw,
			 (unsigned)mh);
	XRenderFreePicture(t->dpy, m);
	snprintf(what, len, "RenderAddTraps n=%d into %s %dx%d repeat=%d, "
		 "composited at %d,%d", n, fmt_name[f], mw, mh, pa.repeat, x, y);
}

/* The shape requests: Trapezoids, Triangles / TriStrip / TriFan and
 * AddTraps. */
void xd_render_traps(xd_target *t, xd_rng *r, int dst, int dw, int dh,
		     char *desc, size_t len)
{
	char ds[96], ss[96], what[128];
	Picture d = dest(t, r, dst, ds, sizeof ds);
	int op = dst_op(xd_chance(r, 70) ? PictOpOver : random_op(r));
	Picture s = operand(t, r, false, ss, sizeof ss);
	int k = xd_range(r, 0, 99);
	if (k < 45)
		trapezoids(t, r, d, s, op, dw, dh, what, sizeof what);
	else if (k < 85)
		triangles(t, r, d, s, op, dw, dh, what, sizeof what);
	else
		add_traps(t, r, d, s, op, dw, dh, what, sizeof what);
	snprintf(desc, len, "%s op=%d dst=%s src=%s", what, op, ds, ss);
	XRenderFreePicture(t->dpy, s);
	XRenderFreePicture(t->dpy, d);
}

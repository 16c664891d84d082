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
 * Trapezoids. Pictures and glyph sets live for one op.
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
	if (!mask && k < 36) { /* a window of the scene */
		int wi = xd_range(r, 0, XD_NWIN - 1);
		XRenderPictureAttributes pa = { .subwindow_mode =
						xd_chance(r, 50) ? IncludeInferiors
								 : ClipByChildren };
		snprintf(desc, len, "window %s", xd_draw_name(wi));
		return XRenderCreatePicture(t->dpy, t->draw[wi],
					    std_format(t, 1), CPSubwindowMode,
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
					   std_format(t, 1), CPSubwindowMode,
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
	int op = random_op(r);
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
	int op = xd_chance(r, 70) ? PictOpOver : random_op(r);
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
	int op = random_op(r);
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

void xd_render_traps(xd_target *t, xd_rng *r, int dst, int dw, int dh,
		     char *desc, size_t len)
{
	char ds[96], ss[96];
	Picture d = dest(t, r, dst, ds, sizeof ds);
	int op = xd_chance(r, 70) ? PictOpOver : random_op(r);
	Picture s = operand(t, r, false, ss, sizeof ss);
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
	snprintf(desc, len, "RenderTrapezoids op=%d dst=%s src=%s n=%d mask=%s",
		 op, ds, ss, n, mf ? (mf->depth == 8 ? "a8" : "a1") : "none");
	XRenderFreePicture(t->dpy, s);
	XRenderFreePicture(t->dpy, d);
}

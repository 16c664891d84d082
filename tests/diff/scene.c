/*
 * scene: the window tree, pixmaps and GCs one seed draws on, created the
 * same on both servers: two overlapping top-level windows, children that
 * stick out of their parent and are partly obscured, a grandchild, pixel,
 * pixmap and ParentRelative backgrounds, a depth-24 pixmap and a bitmap.
 * No paper section: test fixture. The geometry is random per seed but kept
 * inside the compared area (XD_AREA_W x XD_AREA_H from the root origin).
 */
#include <stdlib.h>
#include <string.h>

#include "xdiff.h"

bool xd_no_borders;
int xd_depth = 24;

XImage *xd_create_image(xd_target *t, int depth, int format, int w, int h)
{
	XImage *im = XCreateImage(t->dpy, t->visual, depth, format, 0, NULL, w, h, 32, 0);
	if (!im) {
		fprintf(stderr, "xdiff: XCreateImage %dx%d depth %d format %d failed\n", w, h, depth, format);
		exit(2);
	}
	size_t planes = format == ZPixmap ? 1 : (size_t)depth;
	im->data = calloc(planes * im->bytes_per_line * h + 1, 1);
	if (!im->data) {
		fprintf(stderr, "xdiff: out of memory for a %dx%d image\n", w, h);
		exit(2);
	}
	return im;
}

/* Few-colour patterns make raster-op and stipple mistakes visible; noise
 * catches everything else. */
void xd_random_fill_image(XImage *im, xd_rng *r)
{
	unsigned long pal[4];
	unsigned long mask = im->depth >= 24 ? 0xffffff : (1UL << im->depth) - 1;
	for (int i = 0; i < 4; i++)
		pal[i] = xd_u32(r) & mask;
	if (im->depth == 1) {
		pal[0] = 0;
		pal[1] = 1;
	}
	int mode = xd_range(r, 0, 3);
	int cell = xd_range(r, 1, 7);
	for (int y = 0; y < im->height; y++)
		for (int x = 0; x < im->width; x++) {
			unsigned long v;
			switch (mode) {
			case 0: v = xd_u32(r) & mask; break;
			case 1: v = pal[xd_next(r) & 1]; break;
			case 2: v = pal[((x / cell) + (y / cell)) & 1]; break;
			default: v = pal[(x * 3 + y) / cell % 4 & (im->depth == 1 ? 1 : 3)]; break;
			}
			XPutPixel(im, x, y, v);
		}
}

Pixmap xd_random_pixmap(xd_target *t, xd_rng *r, int w, int h, int depth)
{
	Pixmap p = XCreatePixmap(t->dpy, t->root, w, h, depth);
	XImage *im = xd_create_image(t, depth, ZPixmap, w, h);
	xd_random_fill_image(im, r);
	XPutImage(t->dpy, p, depth == 1 ? t->plain1 : t->plain, im, 0, 0, 0, 0, w, h);
	XDestroyImage(im);
	return p;
}

static void gc_defaults(xd_gcv *v)
{
	memset(v, 0, sizeof *v);
	v->function = GXcopy;
	v->planemask = 0xffffffffUL;
	v->fg = 0;
	v->bg = 1;
	v->line_style = LineSolid;
	v->cap_style = CapButt;
	v->join_style = JoinMiter;
	v->fill_style = FillSolid;
	v->fill_rule = EvenOddRule;
	v->arc_mode = ArcPieSlice;
	v->subwindow_mode = ClipByChildren;
	v->graphics_exposures = true;
	v->clip_kind = XD_CLIP_NONE;
	v->ndash = 2;
	v->dash[0] = v->dash[1] = 4;
	v->font = -1;
}

static void random_geometry(xd_win *w, xd_rng *r, int i)
{
	switch (i) {
	case 0: /* top-level, bottom */
		w->parent = -1;
		w->x = xd_range(r, 0, 60), w->y = xd_range(r, 0, 60);
		w->w = xd_range(r, 280, 400), w->h = xd_range(r, 200, 300);
		break;
	case 1: /* top-level overlapping 0 */
		w->parent = -1;
		w->x = xd_range(r, 180, 300), w->y = xd_range(r, 110, 180);
		w->w = xd_range(r, 220, 320), w->h = xd_range(r, 180, 280);
		break;
	case 2: /* child of 0, may stick out to the top left */
		w->parent = 0;
		w->x = xd_range(r, -40, 120), w->y = xd_range(r, -40, 100);
		w->w = xd_range(r, 80, 200), w->h = xd_range(r, 60, 150);
		break;
	case 3: /* child of 0 reaching under window 1 and past 0's edge */
		w->parent = 0;
		w->x = xd_range(r, 180, 320), w->y = xd_range(r, 120, 260);
		w->w = xd_range(r, 100, 200), w->h = xd_range(r, 60, 140);
		break;
	case 4: /* grandchild, inside 2 */
		w->parent = 2;
		w->x = xd_range(r, -10, 60), w->y = xd_range(r, -10, 50);
		w->w = xd_range(r, 20, 90), w->h = xd_range(r, 20, 70);
		break;
	default: /* child of 1 */
		w->parent = 1;
		w->x = xd_range(r, -20, 150), w->y = xd_range(r, -20, 120);
		w->w = xd_range(r, 50, 160), w->h = xd_range(r, 40, 120);
		break;
	}
	w->bw = xd_range(r, 0, 4);
	if (xd_no_borders)
		w->bw = 0;
	if (w->parent < 0) { /* keep top-levels inside the compared area */
		if (w->x + w->w + 2 * w->bw > XD_AREA_W)
			w->w = XD_AREA_W - w->x - 2 * w->bw;
		if (w->y + w->h + 2 * w->bw > XD_AREA_H)
			w->h = XD_AREA_H - w->y - 2 * w->bw;
	}
	w->mapped = true;
}

/* Picks and sets a background for window i (pixel, tile or ParentRelative). */
void xd_set_background(xd_target *t, int i, xd_rng *r)
{
	xd_win *w = &t->m.win[i];
	int k = xd_range(r, 0, 9);
	Window win = t->draw[i];
	if (k < 6 || (k == 9 && w->parent < 0)) {
		w->bg_kind = XD_BG_PIXEL;
		w->bg_pixel = xd_u32(r) & t->pixmask;
		XSetWindowBackground(t->dpy, win, w->bg_pixel);
	} else if (k < 9) {
		w->bg_kind = XD_BG_PIXMAP;
		w->bg_tile_w = xd_range(r, 1, 40), w->bg_tile_h = xd_range(r, 1, 40);
		Pixmap p = xd_random_pixmap(t, r, w->bg_tile_w, w->bg_tile_h, t->depth);
		XSetWindowBackgroundPixmap(t->dpy, win, p);
		XFreePixmap(t->dpy, p);
	} else {
		w->bg_kind = XD_BG_PARENT;
		XSetWindowBackgroundPixmap(t->dpy, win, ParentRelative);
	}
}

void xd_scene_create(xd_target *t, uint64_t seed)
{
	xd_rng r = xd_rng_for(seed, 0xfffffff0u);
	Display *d = t->dpy;

	if (t->depth == 8) {
		/* An 8-bit frame over the compared area holds the scene; its
		 * colormap (all cells free) is the seed's. */
		XSetWindowAttributes a;
		t->cmap = XCreateColormap(d, t->root, t->visual, AllocNone);
		XVisualInfo vi;
		if (XMatchVisualInfo(d, t->screen, 8, GrayScale, &vi))
			t->cmap_gray = XCreateColormap(d, t->root, vi.visual, AllocNone);
		a.colormap = t->cmap;
		a.background_pixel = 0x23;
		a.border_pixel = 0;
		a.override_redirect = True;
		a.backing_store = NotUseful;
		t->top = XCreateWindow(d, t->root, 0, 0, XD_AREA_W, XD_AREA_H, 0, 8, InputOutput, t->visual,
				       CWColormap | CWBackPixel | CWBorderPixel | CWOverrideRedirect | CWBackingStore,
				       &a);
		XMapWindow(d, t->top);
	} else {
		/* A solid root, so only our windows make the picture. */
		XSetWindowBackground(d, t->root, 0x203040);
		XClearWindow(d, t->root);
	}

	t->draw[XD_PIX24] = XCreatePixmap(d, t->root, XD_PIX24_W, XD_PIX24_H, (unsigned)t->depth);
	t->draw[XD_BITMAP] = XCreatePixmap(d, t->root, XD_BITMAP_W, XD_BITMAP_H, 1);
	t->plain = XCreateGC(d, t->draw[XD_PIX24], 0, NULL);
	t->plain1 = XCreateGC(d, t->draw[XD_BITMAP], 0, NULL);

	for (int i = 0; i < XD_NWIN; i++) {
		xd_win *w = &t->m.win[i];
		random_geometry(w, &r, i);
		Window parent = w->parent < 0 ? t->top : t->draw[w->parent];
		XSetWindowAttributes a;
		a.border_pixel = xd_u32(&r) & t->pixmask;
		a.colormap = t->cmap;
		a.event_mask = ExposureMask;
		a.bit_gravity = xd_chance(&r, 30) ? NorthWestGravity : ForgetGravity;
		a.backing_store = NotUseful;
		t->draw[i] = XCreateWindow(d, parent, w->x, w->y, w->w, w->h, w->bw, t->depth, InputOutput,
					   t->visual, CWBorderPixel | CWEventMask | CWBitGravity | CWBackingStore |
					   (t->cmap ? CWColormap : 0), &a);
		xd_set_background(t, i, &r);
	}
	for (int i = 0; i < XD_NWIN; i++)
		XMapWindow(d, t->draw[i]);

	XImage *im = xd_create_image(t, t->depth, ZPixmap, XD_PIX24_W, XD_PIX24_H);
	xd_random_fill_image(im, &r);
	XPutImage(d, t->draw[XD_PIX24], t->plain, im, 0, 0, 0, 0, XD_PIX24_W, XD_PIX24_H);
	XDestroyImage(im);
	im = xd_create_image(t, 1, ZPixmap, XD_BITMAP_W, XD_BITMAP_H);
	xd_random_fill_image(im, &r);
	XPutImage(d, t->draw[XD_BITMAP], t->plain1, im, 0, 0, 0, 0, XD_BITMAP_W, XD_BITMAP_H);
	XDestroyImage(im);

	for (int g = 0; g < XD_NGC; g++) {
		t->gc[g] = XCreateGC(d, t->draw[XD_PIX24], 0, NULL);
		gc_defaults(&t->m.gc[g]);
		xd_gc_mutate(t, &r, g, xd_range(&r, 0, 6));
	}
	t->gc1 = XCreateGC(d, t->draw[XD_BITMAP], 0, NULL);
	xd_sync_and_drain(t);
}

void xd_scene_destroy(xd_target *t)
{
	Display *d = t->dpy;
	for (int i = 0; i < XD_NWIN; i++)
		if (t->m.win[i].parent < 0)
			XDestroyWindow(d, t->draw[i]);
	if (t->top != t->root) {
		XDestroyWindow(d, t->top);
		XFreeColormap(d, t->cmap);
		if (t->cmap_gray)
			XFreeColormap(d, t->cmap_gray);
		t->top = t->root;
		t->cmap = t->cmap_gray = None;
	}
	XFreePixmap(d, t->draw[XD_PIX24]);
	XFreePixmap(d, t->draw[XD_BITMAP]);
	for (int g = 0; g < XD_NGC; g++)
		XFreeGC(d, t->gc[g]);
	XFreeGC(d, t->gc1);
	XFreeGC(d, t->plain);
	XFreeGC(d, t->plain1);
	memset(t->draw, 0, sizeof t->draw);
	xd_sync_and_drain(t);
}

void xd_scene_describe(const xd_target *t, char *buf, size_t len)
{
	static const char *const kinds[] = { "pixel", "pixmap", "ParentRelative" };
	size_t o = 0;
	buf[0] = 0;
	for (int i = 0; i < XD_NWIN && o < len; i++) {
		const xd_win *w = &t->m.win[i];
		int n = snprintf(buf + o, len - o, "%s%s %dx%d+%d+%d in %s border %d background %s", i ? "; " : "",
				 xd_draw_name(i), w->w, w->h, w->x, w->y, w->parent < 0 ? "root" : xd_draw_name(w->parent),
				 w->bw, kinds[w->bg_kind]);
		if (n > 0)
			o += (size_t)n;
		if (o < len && w->bg_kind == XD_BG_PIXEL)
			o += (size_t)snprintf(buf + o, len - o, " 0x%06lx", w->bg_pixel);
		else if (o < len && w->bg_kind == XD_BG_PIXMAP)
			o += (size_t)snprintf(buf + o, len - o, " %dx%d", w->bg_tile_w, w->bg_tile_h);
	}
}

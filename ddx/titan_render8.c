/*
 * RENDER on 8-bit windows in the rgba quadrant (§3 video-out: such a
 * window's pixel is the low byte of each 32-bit board word, which the
 * RAMDACs index through its Id, §4.4). No RENDER format describes that
 * layout (c8 and g8 are 8 bits a pixel) and the board has no indexed
 * compositing (§4.5 composites rgba words), so every operation that reads
 * or writes such a picture is a host fallback: for the call, fb's window
 * pixmap of each 8-bit window it names is an 8 bpp view of the screen
 * (the screen's size, as the screen pixmap of Xvfb at depth 8 is, so
 * repeat and coordinates are pixman's there), holding the low bytes of
 * the window's words over the area the operation can reach; afterwards
 * the destination's bytes go back under its composite clip, a changed
 * byte as a word with that byte low, an unchanged pixel left as it was.
 * The quadrant is read and written between xo_prepare_access and
 * xo_finish_access (the engine has finished before the read and the
 * video sees the write), so the count of host fallbacks shows them.
 *
 * Areas: a destination, its composite clip's extents; a source or a mask
 * (no clip of its own at the pixel level), its border box on the screen.
 * Outside those the view reads 0. Not viewed: an alpha map on an 8-bit
 * window (pixman then reads the word layout as bytes).
 * The 8-bit PseudoColor format's colour table is built as Xvfb's at
 * depth 8 builds it for its default colormap (r8_InitIndexed), so colours
 * map to the same pixels.
 * CompositeRects is not wrapped: mi's fills Src and Clear by core fills
 * (the board's, in the window's own pixel format) and composites the
 * others through Composite, which is.
 */
#ifdef HAVE_DIX_CONFIG_H
#include <dix-config.h>
#endif

#include <stdlib.h>
#include <string.h>

#include "colormapst.h"
#include "fb.h"
#include "mipict.h"
#include "picturestr.h"
#include "privates.h"
#include "scrnintstr.h"
#include "servermd.h"
#include "windowstr.h"

#include "titan.h"
#include "titan_render8.h"

/* the wrapped PictureScreen hooks (fb's, below xlib_ops') */
typedef struct render8 {
	CompositeProcPtr Composite;
	GlyphsProcPtr Glyphs;
	TrapezoidsProcPtr Trapezoids;
	TrianglesProcPtr Triangles;
	AddTrapsProcPtr AddTraps;
	AddTrianglesProcPtr AddTriangles;
	InitIndexedProcPtr InitIndexed;
	Bool logged;
} render8;

static DevPrivateKeyRec render8_key;

static render8 *
r8_get(ScreenPtr screen)
{
	return dixLookupPrivate(&screen->devPrivates, &render8_key);
}

/* one window's view: fb's pixmap for it during the call */
typedef struct view8 {
	WindowPtr win;
	PixmapPtr saved;  /* fb's window pixmap (the screen's) */
	PixmapPtr pix;    /* the 8 bpp view */
	uint8_t *bits;
	BoxRec box;       /* filled from the quadrant */
	PicturePtr dst;   /* written back under its clip, or NULL */
} view8;

typedef struct views8 {
	view8 v[3];
	int n;
	PicturePtr pict[3]; /* the pictures on them, and their formats */
	CARD32 format[3];
	int npict;
	Bool access;
} views8;

static Bool
window8_in_quadrant(PicturePtr p)
{
	DrawablePtr d = p ? p->pDrawable : NULL;
	ScreenPtr screen;

	if (!d || d->type != DRAWABLE_WINDOW || d->depth != 8 ||
	    d->bitsPerPixel != 32)
		return FALSE;
	screen = d->pScreen;
	return (*screen->GetWindowPixmap)((WindowPtr)d) ==
	       (*screen->GetScreenPixmap)(screen);
}

static void
box_union(BoxPtr a, const BoxRec *b)
{
	if (b->x1 >= b->x2 || b->y1 >= b->y2)
		return;
	if (a->x1 >= a->x2 || a->y1 >= a->y2) {
		*a = *b;
		return;
	}
	a->x1 = min(a->x1, b->x1);
	a->y1 = min(a->y1, b->y1);
	a->x2 = max(a->x2, b->x2);
	a->y2 = max(a->y2, b->y2);
}

/* the area of p's window the operation can read (dst: write) */
static BoxRec
reach(PicturePtr p, Bool dst)
{
	WindowPtr win = (WindowPtr)p->pDrawable;
	ScreenPtr screen = win->drawable.pScreen;
	int bw = wBorderWidth(win);
	BoxRec b;

	if (dst) {
		b = *RegionExtents(p->pCompositeClip);
	} else {
		b.x1 = win->drawable.x - bw;
		b.y1 = win->drawable.y - bw;
		b.x2 = win->drawable.x + win->drawable.width + bw;
		b.y2 = win->drawable.y + win->drawable.height + bw;
	}
	b.x1 = max(b.x1, 0);
	b.y1 = max(b.y1, 0);
	b.x2 = min(b.x2, screen->width);
	b.y2 = min(b.y2, screen->height);
	return b;
}

static void
note(views8 *vs, PicturePtr p, Bool dst)
{
	WindowPtr win;
	BoxRec b;
	int k;

	if (!window8_in_quadrant(p))
		return;
	win = (WindowPtr)p->pDrawable;
	b = reach(p, dst);
	for (k = 0; k < vs->n && vs->v[k].win != win; k++)
		;
	if (k == vs->n) {
		memset(&vs->v[k], 0, sizeof(vs->v[k]));
		vs->v[k].win = win;
		vs->n++;
	}
	box_union(&vs->v[k].box, &b);
	if (dst)
		vs->v[k].dst = p;
	for (k = 0; k < vs->npict && vs->pict[k] != p; k++)
		;
	if (k == vs->npict) {
		vs->pict[k] = p;
		vs->format[k] = p->format;
		vs->npict++;
	}
}

static const uint32_t *
screen_words(ScreenPtr screen, size_t *stride)
{
	PixmapPtr spix = (*screen->GetScreenPixmap)(screen);

	*stride = (size_t)spix->devKind;
	return spix->devPrivate.ptr;
}

/* The low bytes of the window's words over v->box into a fresh view. */
static Bool
view_make(ScreenPtr screen, view8 *v)
{
	int w = screen->width, h = screen->height;
	int stride = PixmapBytePad(w, 8);
	size_t sstride;
	const uint32_t *words = screen_words(screen, &sstride);
	const BoxRec *b = &v->box;

	v->bits = calloc((size_t)stride, (size_t)h);
	v->pix = v->bits ? (*screen->CreatePixmap)(screen, 0, 0, 8, 0) : NULL;
	if (!v->pix || !words ||
	    !(*screen->ModifyPixmapHeader)(v->pix, w, h, 8, 8, stride,
					   v->bits))
		return FALSE;
	v->pix->screen_x = 0;
	v->pix->screen_y = 0;
	for (int y = b->y1; y < b->y2; y++) {
		const uint32_t *s = (const uint32_t *)
			((const uint8_t *)words + (size_t)y * sstride);
		uint8_t *d = v->bits + (size_t)y * (size_t)stride;

		for (int x = b->x1; x < b->x2; x++)
			d[x] = (uint8_t)s[x];
	}
	return TRUE;
}

/* The destination's bytes back into its words, under its composite clip
 * (pixman writes nowhere else): a changed byte as the word's low byte
 * with the others 0, as every 8-bit window's words hold it. */
static void
view_write_back(ScreenPtr screen, const view8 *v)
{
	RegionPtr clip = v->dst->pCompositeClip;
	int n = RegionNumRects(clip);
	const BoxRec *r = RegionRects(clip);
	size_t sstride;
	uint32_t *words = (uint32_t *)screen_words(screen, &sstride);
	int stride = v->pix->devKind;

	for (int i = 0; i < n; i++) {
		int x1 = max(r[i].x1, v->box.x1), x2 = min(r[i].x2, v->box.x2);
		int y1 = max(r[i].y1, v->box.y1), y2 = min(r[i].y2, v->box.y2);

		for (int y = y1; y < y2; y++) {
			uint32_t *d = (uint32_t *)
				((uint8_t *)words + (size_t)y * sstride);
			const uint8_t *s = v->bits + (size_t)y * (size_t)stride;

			for (int x = x1; x < x2; x++)
				if ((uint8_t)d[x] != s[x])
					d[x] = s[x];
		}
	}
}

static void
views_free(ScreenPtr screen, views8 *vs)
{
	for (int k = 0; k < vs->n; k++) {
		view8 *v = &vs->v[k];

		if (v->pix)
			(*screen->DestroyPixmap)(v->pix);
		free(v->bits);
	}
}

/* Before the wrapped hook: the engine finished (the software cursor taken
 * off the sources first, as fb's SourceValidate would, so its restore is
 * in the quadrant before the read), the views made and put in place of
 * fb's window pixmaps. FALSE when the memory for them is not there. */
static Bool
views_begin(ScreenPtr screen, views8 *vs, PicturePtr src, PicturePtr mask)
{
	titan_screen *ts = titan_screen_get(screen);
	render8 *r8 = r8_get(screen);

	if (vs->n == 0)
		return TRUE;
	if (!r8->logged)
		LogMessageVerb(X_INFO, 0, "Xtitan: RENDER on an 8-bit window "
			       "through an 8 bpp host view of its pixels "
			       "(host fallback)\n");
	r8->logged = TRUE;
	if (window8_in_quadrant(src))
		miCompositeSourceValidate(src);
	if (window8_in_quadrant(mask))
		miCompositeSourceValidate(mask);
	xo_prepare_access(&ts->eng);
	vs->access = TRUE;
	/* nested in xlib_ops' own bracket, that one has not flushed what
	 * the cursor's removal queued */
	xo_flush(&ts->eng);
	tb_wait(ts->eng.board);
	for (int k = 0; k < vs->n; k++)
		if (!view_make(screen, &vs->v[k]))
			return FALSE;
	for (int k = 0; k < vs->n; k++) {
		view8 *v = &vs->v[k];
		DevPrivateKey key = fbGetWinPrivateKey(v->win);

		v->saved = dixLookupPrivate(&v->win->devPrivates, key);
		dixSetPrivate(&v->win->devPrivates, key, v->pix);
	}
	/* CreatePicture put the drawable's 32 bits per pixel in the
	 * format's code (c32); the view has the depth's 8 */
	for (int k = 0; k < vs->npict; k++)
		vs->pict[k]->format = PICT_FORMAT(8,
			PICT_FORMAT_TYPE(vs->format[k]),
			PICT_FORMAT_A(vs->format[k]),
			PICT_FORMAT_R(vs->format[k]),
			PICT_FORMAT_G(vs->format[k]),
			PICT_FORMAT_B(vs->format[k]));
	return TRUE;
}

static void
views_end(ScreenPtr screen, views8 *vs, Bool ran)
{
	titan_screen *ts = titan_screen_get(screen);

	for (int k = 0; k < vs->npict; k++)
		vs->pict[k]->format = vs->format[k];
	for (int k = 0; k < vs->n; k++) {
		view8 *v = &vs->v[k];

		if (v->saved)
			dixSetPrivate(&v->win->devPrivates,
				      fbGetWinPrivateKey(v->win), v->saved);
		if (ran && v->dst)
			view_write_back(screen, v);
	}
	views_free(screen, vs);
	if (vs->access)
		xo_finish_access(&ts->eng);
}

/* Calls the wrapped hook through the PictureScreen's pointer with the
 * views in place; an operation whose views could not be made draws
 * nothing (pixman could not read the word layout as bytes) and says so. */
#define R8_CALL(screen, vs, src, mask, field, call) do { \
	PictureScreenPtr ps_ = GetPictureScreen(screen); \
	render8 *r_ = r8_get(screen); \
	Bool ok_ = views_begin(screen, vs, src, mask); \
	if (ok_) { \
		ps_->field = r_->field; \
		call; \
		r_->field = ps_->field; \
		ps_->field = r8_##field; \
	} else { \
		ErrorF("Xtitan: RENDER " #field " on 8-bit window: no " \
		       "memory for its 8 bpp view; not drawn\n"); \
	} \
	views_end(screen, vs, ok_); \
} while (0)

static void
r8_Composite(CARD8 op, PicturePtr src, PicturePtr mask, PicturePtr dst,
	     INT16 xs, INT16 ys, INT16 xm, INT16 ym, INT16 xd, INT16 yd,
	     CARD16 w, CARD16 h)
{
	ScreenPtr screen = dst->pDrawable->pScreen;
	views8 vs = { .n = 0 };

	note(&vs, dst, TRUE);
	note(&vs, src, FALSE);
	note(&vs, mask, FALSE);
	R8_CALL(screen, &vs, src, mask, Composite,
		(*ps_->Composite)(op, src, mask, dst, xs, ys, xm, ym, xd, yd,
				  w, h));
}

static void
r8_Glyphs(CARD8 op, PicturePtr src, PicturePtr dst, PictFormatPtr mf,
	  INT16 xs, INT16 ys, int nlist, GlyphListPtr lists, GlyphPtr *glyphs)
{
	ScreenPtr screen = dst->pDrawable->pScreen;
	views8 vs = { .n = 0 };

	note(&vs, dst, TRUE);
	note(&vs, src, FALSE);
	R8_CALL(screen, &vs, src, NULL, Glyphs,
		(*ps_->Glyphs)(op, src, dst, mf, xs, ys, nlist, lists,
			       glyphs));
}

static void
r8_Trapezoids(CARD8 op, PicturePtr src, PicturePtr dst, PictFormatPtr mf,
	      INT16 xs, INT16 ys, int n, xTrapezoid *traps)
{
	ScreenPtr screen = dst->pDrawable->pScreen;
	views8 vs = { .n = 0 };

	note(&vs, dst, TRUE);
	note(&vs, src, FALSE);
	R8_CALL(screen, &vs, src, NULL, Trapezoids,
		(*ps_->Trapezoids)(op, src, dst, mf, xs, ys, n, traps));
}

static void
r8_Triangles(CARD8 op, PicturePtr src, PicturePtr dst, PictFormatPtr mf,
	     INT16 xs, INT16 ys, int n, xTriangle *tris)
{
	ScreenPtr screen = dst->pDrawable->pScreen;
	views8 vs = { .n = 0 };

	note(&vs, dst, TRUE);
	note(&vs, src, FALSE);
	R8_CALL(screen, &vs, src, NULL, Triangles,
		(*ps_->Triangles)(op, src, dst, mf, xs, ys, n, tris));
}

static void
r8_AddTraps(PicturePtr p, INT16 xo, INT16 yo, int n, xTrap *traps)
{
	ScreenPtr screen = p->pDrawable->pScreen;
	views8 vs = { .n = 0 };

	note(&vs, p, TRUE);
	R8_CALL(screen, &vs, NULL, NULL, AddTraps,
		(*ps_->AddTraps)(p, xo, yo, n, traps));
}

static void
r8_AddTriangles(PicturePtr p, INT16 xo, INT16 yo, int n, xTriangle *tris)
{
	ScreenPtr screen = p->pDrawable->pScreen;
	views8 vs = { .n = 0 };

	note(&vs, p, TRUE);
	R8_CALL(screen, &vs, NULL, NULL, AddTriangles,
		(*ps_->AddTriangles)(p, xo, yo, n, tris));
}

/* The 8-bit PseudoColor format's colour table as the stock Xvfb at depth
 * 8 builds it. There the visual is the root's, so its format takes the
 * default colormap, where white (pixel 1) and black (pixel 0) were
 * allocated first, and mi allocates RENDER's colour cube and grey ramp
 * there by the default policy (71 cells); here the root is 24-bit, the
 * dix gives the format a colormap of its own, and mi would fill all 256
 * cells (another cube), so every colour would map to other pixels. The
 * same two cells first, and mi's policy for a default colormap, give
 * Xvfb's table (its 73 index values, pixel for pixel). */
static Bool
r8_InitIndexed(ScreenPtr screen, PictFormatPtr f)
{
	PictureScreenPtr ps = GetPictureScreen(screen);
	render8 *r8 = r8_get(screen);
	ColormapPtr cm = f->index.pColormap;
	Colormap def = screen->defColormap;
	Bool as_xvfb = cm && cm->pVisual->class == PseudoColor &&
		       cm->pVisual->ColormapEntries == 256 && cm->mid != def;
	Bool ok;

	if (as_xvfb) {
		unsigned short ones = 0xffff, zero = 0;
		Pixel wp = 1, bp = 0; /* Xvfb's at depth 8 */

		if (AllocColor(cm, &ones, &ones, &ones, &wp, 0) != Success ||
		    AllocColor(cm, &zero, &zero, &zero, &bp, 0) != Success)
			as_xvfb = FALSE;
	}
	if (as_xvfb)
		screen->defColormap = cm->mid;
	ps->InitIndexed = r8->InitIndexed;
	ok = (*ps->InitIndexed)(screen, f);
	r8->InitIndexed = ps->InitIndexed;
	ps->InitIndexed = r8_InitIndexed;
	screen->defColormap = def;
	return ok;
}

#define WRAP(field) do { r8->field = ps->field; ps->field = r8_##field; } while (0)
#define UNWRAP(field) do { \
	if (ps->field == r8_##field) \
		ps->field = r8->field; \
} while (0)

Bool
titan_render8_init(ScreenPtr screen)
{
	PictureScreenPtr ps = GetPictureScreenIfSet(screen);
	render8 *r8;

	if (!ps)
		return TRUE;
	if (!dixRegisterPrivateKey(&render8_key, PRIVATE_SCREEN,
				   sizeof(render8)))
		return FALSE;
	r8 = r8_get(screen);
	r8->logged = FALSE;
	WRAP(Composite);
	WRAP(Glyphs);
	WRAP(Trapezoids);
	WRAP(Triangles);
	WRAP(AddTraps);
	WRAP(AddTriangles);
	WRAP(InitIndexed);
	return TRUE;
}

void
titan_render8_fini(ScreenPtr screen)
{
	PictureScreenPtr ps = GetPictureScreenIfSet(screen);
	render8 *r8;

	if (!ps || !dixPrivateKeyRegistered(&render8_key))
		return;
	r8 = r8_get(screen);
	UNWRAP(Composite);
	UNWRAP(Glyphs);
	UNWRAP(Trapezoids);
	UNWRAP(Triangles);
	UNWRAP(AddTraps);
	UNWRAP(AddTriangles);
	UNWRAP(InitIndexed);
}

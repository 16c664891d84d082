/*
 * GC validation choosing xlib_ops routines: CreateGC wraps fb's GCFuncs;
 * ValidateGC lets fb compute the composite clip and its reduced pixel
 * values, then points the GC's ops at the engine (drawable in the rgba
 * quadrant) or at fb (pixmaps, redirected windows), the seam the DDX
 * offers in the xserver's own words (GCFuncs / GCOps).
 */
#include "xo_priv.h"

GCOps xo_window_ops;
GCOps xo_pixmap_ops;

void xo_ops_init(void)
{
	xo_pixmap_ops = fbGCOps;
	xo_pixmap_ops.CopyArea = xo_pix_CopyArea;
	xo_pixmap_ops.CopyPlane = xo_pix_CopyPlane;

	/* fb's own mi decompositions stay mi's: they call back into these */
	xo_window_ops = fbGCOps;
	xo_window_ops.FillSpans = xo_FillSpans;
	xo_window_ops.SetSpans = xo_SetSpans;
	xo_window_ops.PutImage = xo_PutImage;
	xo_window_ops.CopyArea = xo_CopyArea;
	xo_window_ops.CopyPlane = xo_CopyPlane;
	xo_window_ops.PolyPoint = xo_PolyPoint;
	xo_window_ops.Polylines = xo_Polylines;
	xo_window_ops.PolySegment = xo_PolySegment;
	xo_window_ops.PolyRectangle = miPolyRectangle;
	xo_window_ops.PolyArc = xo_PolyArc;
	xo_window_ops.FillPolygon = miFillPolygon;
	xo_window_ops.PolyFillRect = xo_PolyFillRect;
	xo_window_ops.PolyFillArc = miPolyFillArc;
	xo_window_ops.PolyText8 = miPolyText8;
	xo_window_ops.PolyText16 = miPolyText16;
	xo_window_ops.ImageText8 = miImageText8;
	xo_window_ops.ImageText16 = miImageText16;
	xo_window_ops.ImageGlyphBlt = xo_ImageGlyphBlt;
	xo_window_ops.PolyGlyphBlt = xo_PolyGlyphBlt;
	xo_window_ops.PushPixels = xo_PushPixels;
}

static void xo_ValidateGC(GCPtr, unsigned long, DrawablePtr);
static void xo_ChangeGC(GCPtr, unsigned long);
static void xo_CopyGC(GCPtr, unsigned long, GCPtr);
static void xo_DestroyGC(GCPtr);
static void xo_ChangeClip(GCPtr, int, void *, int);
static void xo_DestroyClip(GCPtr);
static void xo_CopyClip(GCPtr, GCPtr);

static const GCFuncs xo_gc_funcs = {
	xo_ValidateGC, xo_ChangeGC, xo_CopyGC, xo_DestroyGC,
	xo_ChangeClip, xo_DestroyClip, xo_CopyClip,
};

#define UNWRAP(gc) ((gc)->funcs = xo_gc_priv(gc)->wrapped_funcs)
#define REWRAP(gc) do { \
	xo_gc_priv(gc)->wrapped_funcs = (gc)->funcs; \
	(gc)->funcs = &xo_gc_funcs; \
} while (0)

static void xo_ValidateGC(GCPtr gc, unsigned long changes, DrawablePtr d)
{
	UNWRAP(gc);
	(*gc->funcs->ValidateGC)(gc, xo_depth8_changes(gc, changes), d);
	REWRAP(gc);
	gc->ops = xo_in_engine(d) ? &xo_window_ops : &xo_pixmap_ops;
	if (xo_in_engine(d))
		xo_gc_cut_to_depth(gc, d);
}

static void xo_ChangeGC(GCPtr gc, unsigned long mask)
{
	UNWRAP(gc);
	(*gc->funcs->ChangeGC)(gc, mask);
	REWRAP(gc);
}

static void xo_CopyGC(GCPtr src, unsigned long mask, GCPtr dst)
{
	UNWRAP(dst);
	(*dst->funcs->CopyGC)(src, mask, dst);
	REWRAP(dst);
}

static void xo_DestroyGC(GCPtr gc)
{
	UNWRAP(gc);
	(*gc->funcs->DestroyGC)(gc);
	REWRAP(gc);
}

static void xo_ChangeClip(GCPtr gc, int type, void *value, int nrects)
{
	UNWRAP(gc);
	(*gc->funcs->ChangeClip)(gc, type, value, nrects);
	REWRAP(gc);
}

static void xo_DestroyClip(GCPtr gc)
{
	UNWRAP(gc);
	(*gc->funcs->DestroyClip)(gc);
	REWRAP(gc);
}

static void xo_CopyClip(GCPtr dst, GCPtr src)
{
	UNWRAP(dst);
	(*dst->funcs->CopyClip)(dst, src);
	REWRAP(dst);
}

Bool xo_CreateGC(GCPtr gc)
{
	ScreenPtr screen = gc->pScreen;
	xo_screen *s = xo_scr(screen);
	Bool ok;

	screen->CreateGC = s->CreateGC;
	ok = (*screen->CreateGC)(gc);
	s->CreateGC = screen->CreateGC;
	screen->CreateGC = xo_CreateGC;
	if (ok) {
		REWRAP(gc);
		gc->ops = &xo_pixmap_ops;
	}
	return ok;
}

/*
 * RENDER on windows: fb (pixman) draws into the rgba quadrant's data plane
 * directly, so each entry point that may touch window pixels is bracketed
 * with xo_prepare_access / xo_finish_access, EXA's PrepareAccess /
 * FinishAccess seam: the engine is flushed and waited for, and the board
 * counts a fallback (the DESIGN's "anything that must touch window pixels
 * directly ... is counted"). Pictures on pixmaps cost nothing.
 */
#include "xo_priv.h"

static Bool pict_in_engine(PicturePtr p)
{
	return p && p->pDrawable && xo_in_engine(p->pDrawable);
}

#define PS_CALL(screen, field, call) do { \
	PictureScreenPtr ps_ = GetPictureScreen(screen); \
	xo_screen *s_ = xo_scr(screen); \
	ps_->field = s_->field; \
	call; \
	s_->field = ps_->field; \
	ps_->field = xo_##field; \
} while (0)

#define BRACKET(screen, cond, call) do { \
	xo_engine *e_ = xo_screen_engine(screen); \
	Bool a_ = (cond); \
	if (a_) \
		xo_prepare_access(e_); \
	call; \
	if (a_) \
		xo_finish_access(e_); \
} while (0)

static void xo_Composite(CARD8 op, PicturePtr src, PicturePtr mask,
			 PicturePtr dst, INT16 xs, INT16 ys, INT16 xm, INT16 ym,
			 INT16 xd, INT16 yd, CARD16 w, CARD16 h)
{
	ScreenPtr screen = dst->pDrawable->pScreen;

	BRACKET(screen, pict_in_engine(src) || pict_in_engine(mask) ||
		pict_in_engine(dst),
		PS_CALL(screen, Composite, (*ps_->Composite)(op, src, mask, dst,
			xs, ys, xm, ym, xd, yd, w, h)));
}

static void xo_Glyphs(CARD8 op, PicturePtr src, PicturePtr dst,
		      PictFormatPtr mf, INT16 xs, INT16 ys, int nlist,
		      GlyphListPtr lists, GlyphPtr *glyphs)
{
	ScreenPtr screen = dst->pDrawable->pScreen;

	BRACKET(screen, pict_in_engine(src) || pict_in_engine(dst),
		PS_CALL(screen, Glyphs, (*ps_->Glyphs)(op, src, dst, mf, xs, ys,
			nlist, lists, glyphs)));
}

static void xo_CompositeRects(CARD8 op, PicturePtr dst, xRenderColor *color,
			      int n, xRectangle *rects)
{
	ScreenPtr screen = dst->pDrawable->pScreen;

	BRACKET(screen, pict_in_engine(dst),
		PS_CALL(screen, CompositeRects, (*ps_->CompositeRects)(op, dst,
			color, n, rects)));
}

static void xo_Trapezoids(CARD8 op, PicturePtr src, PicturePtr dst,
			  PictFormatPtr mf, INT16 xs, INT16 ys, int n,
			  xTrapezoid *traps)
{
	ScreenPtr screen = dst->pDrawable->pScreen;

	BRACKET(screen, pict_in_engine(src) || pict_in_engine(dst),
		PS_CALL(screen, Trapezoids, (*ps_->Trapezoids)(op, src, dst, mf,
			xs, ys, n, traps)));
}

static void xo_Triangles(CARD8 op, PicturePtr src, PicturePtr dst,
			 PictFormatPtr mf, INT16 xs, INT16 ys, int n,
			 xTriangle *tris)
{
	ScreenPtr screen = dst->pDrawable->pScreen;

	BRACKET(screen, pict_in_engine(src) || pict_in_engine(dst),
		PS_CALL(screen, Triangles, (*ps_->Triangles)(op, src, dst, mf,
			xs, ys, n, tris)));
}

static void xo_AddTraps(PicturePtr p, INT16 xo, INT16 yo, int n, xTrap *traps)
{
	ScreenPtr screen = p->pDrawable->pScreen;

	BRACKET(screen, pict_in_engine(p),
		PS_CALL(screen, AddTraps, (*ps_->AddTraps)(p, xo, yo, n,
			traps)));
}

static void xo_AddTriangles(PicturePtr p, INT16 xo, INT16 yo, int n,
			    xTriangle *tris)
{
	ScreenPtr screen = p->pDrawable->pScreen;

	BRACKET(screen, pict_in_engine(p),
		PS_CALL(screen, AddTriangles, (*ps_->AddTriangles)(p, xo, yo, n,
			tris)));
}

static void xo_RasterizeTrapezoid(PicturePtr p, xTrapezoid *trap, int xo,
				  int yo)
{
	ScreenPtr screen = p->pDrawable->pScreen;

	BRACKET(screen, pict_in_engine(p),
		PS_CALL(screen, RasterizeTrapezoid, (*ps_->RasterizeTrapezoid)(
			p, trap, xo, yo)));
}

#define WRAP(field) do { s->field = ps->field; ps->field = xo_##field; } while (0)
#define UNWRAP(field) (ps->field = s->field)

Bool xo_render_init(ScreenPtr screen)
{
	PictureScreenPtr ps = GetPictureScreenIfSet(screen);
	xo_screen *s = xo_scr(screen);

	if (!ps) {
		LogMessage(X_WARNING, "Xtitan: RENDER not initialised before "
			   "xo_screen_init; its fallbacks are not counted\n");
		return TRUE;
	}
	WRAP(Composite);
	WRAP(Glyphs);
	WRAP(CompositeRects);
	WRAP(Trapezoids);
	WRAP(Triangles);
	WRAP(AddTraps);
	WRAP(AddTriangles);
	WRAP(RasterizeTrapezoid);
	return TRUE;
}

void xo_render_fini(ScreenPtr screen)
{
	PictureScreenPtr ps = GetPictureScreenIfSet(screen);
	xo_screen *s = xo_scr(screen);

	if (!ps || ps->Composite != xo_Composite)
		return;
	UNWRAP(Composite);
	UNWRAP(Glyphs);
	UNWRAP(CompositeRects);
	UNWRAP(Trapezoids);
	UNWRAP(Triangles);
	UNWRAP(AddTraps);
	UNWRAP(AddTriangles);
	UNWRAP(RasterizeTrapezoid);
}

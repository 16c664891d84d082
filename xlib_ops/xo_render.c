/*
 * RENDER on windows (§4.5 compositing): Composite onto a window runs as
 * the board's COMPOSITE packets (xo_render_composite.c); CompositeGlyphs
 * is fbGlyphs' (the glyphs ADDed into a mask in system memory, then one
 * Composite of the source through it, or one per glyph without a mask
 * format: xo_render_glyphs.c) and FillRectangles mi's (core fills for Src
 * and Clear, else Composite of a solid), so both reach the board through
 * Composite.
 * Trapezoids and Triangles (TriStrip, TriFan) are fbTrapezoids' and
 * fbTriangles' (a mask rasterised by pixman, the composite on the board:
 * xo_render_traps.c); AddTraps and AddTriangles change no pixel of a
 * window (pixman's rasteriser takes only alpha-only images).
 * What the board cannot do exactly goes to fb (pixman), which draws into the rgba quadrant's data
 * plane directly: bracketed with xo_prepare_access / xo_finish_access,
 * EXA's PrepareAccess / FinishAccess seam (flushed, waited for, counted
 * as a fallback, and counted here per request type). Pictures on pixmaps
 * cost nothing. docs/render.md lists the cases.
 */
#include "xo_render_priv.h"

/* an alpha-only picture on a window (none exists in the rgba quadrant's
 * formats), or RasterizeTrapezoid, which dix never calls with fb's
 * Trapezoids */
#define TRAP_WHY "rasterisation into an alpha-only window picture"

static const char *const req_names[XO_RQ_COUNT] = {
	"Composite", "CompositeGlyphs", "FillRectangles", "Trapezoids",
	"Triangles", "AddTraps", "AddTriangles", "RasterizeTrapezoid"
};

/* A request of type rq that touched window pixels went to pixman; the
 * first time for each reason it is logged. */
static void count_fallback(ScreenPtr screen, enum xo_render_req rq,
			   const char *why)
{
	xo_screen *s = xo_scr(screen);

	s->render_fallbacks[rq]++;
	if (!why)
		why = "not done by the board";
	xo_reqstats_reason(screen, why);
	for (int k = 0; k < s->render_nwhy; k++)
		if (s->render_why[k] == why)
			return;
	if (s->render_nwhy < XO_RENDER_WHY_MAX)
		s->render_why[s->render_nwhy++] = why;
	LogMessageVerb(X_INFO, 0, "Xtitan: RENDER %s on pixman (host fallback): "
		   "%s\n", req_names[rq], why);
}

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
	const char *why = "a window read into a pixmap";
	Bool touch = pict_in_engine(src) || pict_in_engine(mask) ||
		     pict_in_engine(dst);

	if (pict_in_engine(dst)) {
		if (xo_render_composite(op, src, mask, dst, xs, ys, xm, ym,
					xd, yd, w, h, &why)) {
			xo_scr(screen)->render_board[XO_RQ_COMPOSITE]++;
			return;
		}
	}
	if (touch)
		count_fallback(screen, XO_RQ_COMPOSITE, why);
	BRACKET(screen, touch,
		PS_CALL(screen, Composite, (*ps_->Composite)(op, src, mask, dst,
			xs, ys, xm, ym, xd, yd, w, h)));
}

/* On a window: fbGlyphs' compositing with the window's composites on the
 * board (xo_render_glyphs.c). */
static void xo_Glyphs(CARD8 op, PicturePtr src, PicturePtr dst,
		      PictFormatPtr mf, INT16 xs, INT16 ys, int nlist,
		      GlyphListPtr lists, GlyphPtr *glyphs)
{
	ScreenPtr screen = dst->pDrawable->pScreen;

	Bool touch = pict_in_engine(src) || pict_in_engine(dst);
	const char *why = "a window source onto a pixmap";

	if (pict_in_engine(dst) &&
	    xo_render_glyphs(op, src, dst, mf, xs, ys, nlist, lists, glyphs,
			     &why)) {
		xo_scr(screen)->render_board[XO_RQ_GLYPHS]++;
		return;
	}
	if (touch)
		count_fallback(screen, XO_RQ_GLYPHS, why);
	BRACKET(screen, touch,
		PS_CALL(screen, Glyphs, (*ps_->Glyphs)(op, src, dst, mf, xs, ys,
			nlist, lists, glyphs)));
}

/* mi's: core fills (on the board) for Src and Clear, else Composite of a
 * solid picture per rectangle (xo_Composite); fb's is mi's too. */
static void xo_CompositeRects(CARD8 op, PicturePtr dst, xRenderColor *color,
			      int n, xRectangle *rects)
{
	ScreenPtr screen = dst->pDrawable->pScreen;

	if (pict_in_engine(dst))
		xo_scr(screen)->render_board[XO_RQ_FILL_RECTANGLES]++;
	PS_CALL(screen, CompositeRects, (*ps_->CompositeRects)(op, dst,
		color, n, rects));
}

/* On a window: fbTrapezoids' compositing, the mask rasterised by pixman
 * and the composite on the board (xo_render_traps.c). */
static void xo_Trapezoids(CARD8 op, PicturePtr src, PicturePtr dst,
			  PictFormatPtr mf, INT16 xs, INT16 ys, int n,
			  xTrapezoid *traps)
{
	ScreenPtr screen = dst->pDrawable->pScreen;
	Bool touch = pict_in_engine(src) || pict_in_engine(dst);

	if (pict_in_engine(dst) &&
	    xo_render_trapezoids(op, src, dst, mf, xs, ys, n, traps)) {
		xo_scr(screen)->render_board[XO_RQ_TRAPEZOIDS]++;
		return;
	}
	if (touch)
		count_fallback(screen, XO_RQ_TRAPEZOIDS, pict_in_engine(dst)
			       ? "a4 mask, non-Porter-Duff operator or "
				 "coordinates beyond 16 bits"
			       : "a window source onto a pixmap");
	BRACKET(screen, touch,
		PS_CALL(screen, Trapezoids, (*ps_->Trapezoids)(op, src, dst, mf,
			xs, ys, n, traps)));
}

/* On a window: fbTriangles' compositing (each triangle as pixman's two
 * trapezoids), the mask rasterised by pixman and the composite on the
 * board (xo_render_traps.c); TriStrip and TriFan arrive here as mi's
 * Triangles. */
static void xo_Triangles(CARD8 op, PicturePtr src, PicturePtr dst,
			 PictFormatPtr mf, INT16 xs, INT16 ys, int n,
			 xTriangle *tris)
{
	ScreenPtr screen = dst->pDrawable->pScreen;
	Bool touch = pict_in_engine(src) || pict_in_engine(dst);

	if (pict_in_engine(dst) &&
	    xo_render_triangles(op, src, dst, mf, xs, ys, n, tris)) {
		xo_scr(screen)->render_board[XO_RQ_TRIANGLES]++;
		return;
	}
	if (touch)
		count_fallback(screen, XO_RQ_TRIANGLES, pict_in_engine(dst)
			       ? "a4 mask, non-Porter-Duff operator or "
				 "coordinates beyond 16 bits"
			       : "a window source onto a pixmap");
	BRACKET(screen, touch,
		PS_CALL(screen, Triangles, (*ps_->Triangles)(op, src, dst, mf,
			xs, ys, n, tris)));
}

/* pixman rasterises AddTraps and AddTriangles only into alpha-only
 * images (pixman_rasterize_edges refuses others), so on a window's
 * a8r8g8b8 or x8r8g8b8 picture they change no pixel: done, exactly,
 * with nothing drawn and no host access. */
static Bool adds_nothing(PicturePtr p)
{
	return pict_in_engine(p) && PICT_FORMAT_TYPE(p->format) != PICT_TYPE_A;
}

static void xo_AddTraps(PicturePtr p, INT16 xo, INT16 yo, int n, xTrap *traps)
{
	ScreenPtr screen = p->pDrawable->pScreen;

	if (adds_nothing(p)) {
		xo_scr(screen)->render_board[XO_RQ_ADD_TRAPS]++;
		return;
	}
	if (pict_in_engine(p))
		count_fallback(screen, XO_RQ_ADD_TRAPS, TRAP_WHY);
	BRACKET(screen, pict_in_engine(p),
		PS_CALL(screen, AddTraps, (*ps_->AddTraps)(p, xo, yo, n,
			traps)));
}

static void xo_AddTriangles(PicturePtr p, INT16 xo, INT16 yo, int n,
			    xTriangle *tris)
{
	ScreenPtr screen = p->pDrawable->pScreen;

	if (adds_nothing(p)) {
		xo_scr(screen)->render_board[XO_RQ_ADD_TRIANGLES]++;
		return;
	}
	if (pict_in_engine(p))
		count_fallback(screen, XO_RQ_ADD_TRIANGLES, TRAP_WHY);
	BRACKET(screen, pict_in_engine(p),
		PS_CALL(screen, AddTriangles, (*ps_->AddTriangles)(p, xo, yo, n,
			tris)));
}

static void xo_RasterizeTrapezoid(PicturePtr p, xTrapezoid *trap, int xo,
				  int yo)
{
	ScreenPtr screen = p->pDrawable->pScreen;

	if (pict_in_engine(p))
		count_fallback(screen, XO_RQ_RASTERIZE_TRAPEZOID, TRAP_WHY);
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
	for (int k = 0; k < XO_RQ_COUNT; k++)
		if (s->render_board[k] || s->render_fallbacks[k])
			LogMessage(X_INFO, "Xtitan: RENDER %s: %llu on the "
				   "board, %llu on pixman\n", req_names[k],
				   (unsigned long long)s->render_board[k],
				   (unsigned long long)s->render_fallbacks[k]);
	UNWRAP(Composite);
	UNWRAP(Glyphs);
	UNWRAP(CompositeRects);
	UNWRAP(Trapezoids);
	UNWRAP(Triangles);
	UNWRAP(AddTraps);
	UNWRAP(AddTriangles);
	UNWRAP(RasterizeTrapezoid);
}

/*
 * RENDER on the board (xo_render*.c): the request types and what decides
 * whether one runs as COMPOSITE packets or on pixman as a counted
 * fallback (docs/render.md).
 */
#ifndef XO_RENDER_PRIV_H
#define XO_RENDER_PRIV_H

#include "xo_priv.h"

enum xo_render_req {
	XO_RQ_COMPOSITE = 0, XO_RQ_GLYPHS, XO_RQ_FILL_RECTANGLES,
	XO_RQ_TRAPEZOIDS, XO_RQ_TRIANGLES, XO_RQ_ADD_TRAPS,
	XO_RQ_ADD_TRIANGLES, XO_RQ_RASTERIZE_TRAPEZOID, XO_RQ_COUNT
};

/* Composite onto dst (a window in the engine) as COMPOSITE packets; FALSE
 * with the reason in *why when the board cannot do it exactly (nothing
 * emitted then). */
Bool xo_render_composite(CARD8 op, PicturePtr src, PicturePtr mask,
			 PicturePtr dst, INT16 xs, INT16 ys, INT16 xm,
			 INT16 ym, INT16 xd, INT16 yd, CARD16 w, CARD16 h,
			 const char **why);

/* Whether a composite of src onto dst (a window in the engine) with op
 * may go to the board as far as the source decides (FALSE with the
 * reason in *why): callers that build a mask first ask before. */
Bool xo_render_source_ok(CARD8 op, PicturePtr src, PicturePtr dst,
			 const char **why);

/* xo_render_composite with the mask already in the engine's data buffer
 * (mask: a DATA image, its pixel (0, 0) under destination (xd, yd); ca:
 * component alpha), as the host builds glyph and trapezoid masks there
 * (the DMA reads them in system memory; no picture, no copy). */
Bool xo_render_composite_data(CARD8 op, PicturePtr src,
			      const tb_cmp_image *mask, Bool ca,
			      PicturePtr dst, INT16 xs, INT16 ys, INT16 xd,
			      INT16 yd, CARD16 w, CARD16 h, const char **why);

/* CompositeGlyphs onto dst (a window in the engine) as fbGlyphs does,
 * its composites through CompositePicture (xo_render_glyphs.c); FALSE
 * with the reason in *why when it cannot (a mask format other than a8,
 * a1, a8r8g8b8; out of memory), before anything is drawn. */
Bool xo_render_glyphs(CARD8 op, PicturePtr src, PicturePtr dst,
		      PictFormatPtr mf, INT16 xs, INT16 ys, int nlist,
		      GlyphListPtr list, GlyphPtr *glyphs, const char **why);

/* Trapezoids onto dst (a window in the engine) as fbTrapezoids does, the
 * mask rasterised by pixman, its composites through CompositePicture
 * (xo_render_traps.c); FALSE when it cannot (an a4 mask format, a
 * disjoint / conjoint / blend operator, coordinates beyond 16 bits),
 * before anything is drawn (or, out of memory, part way). */
Bool xo_render_trapezoids(CARD8 op, PicturePtr src, PicturePtr dst,
			  PictFormatPtr mf, INT16 xs, INT16 ys, int n,
			  xTrapezoid *traps);

/* Triangles (and so TriStrip and TriFan, which mi turns into Triangles)
 * onto dst as fbTriangles does: each triangle as pixman's two
 * trapezoids, then as xo_render_trapezoids (xo_render_traps.c), with
 * the same limits. */
Bool xo_render_triangles(CARD8 op, PicturePtr src, PicturePtr dst,
			 PictFormatPtr mf, INT16 xs, INT16 ys, int n,
			 xTriangle *tris);

#endif

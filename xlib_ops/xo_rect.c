/*
 * Rectangle and span requests on windows: PolyFillRect (fbPolyFillRect),
 * FillSpans (fbFillSpans), SetSpans (fbSetSpans) and PolyPoint
 * (fbPolyPoint), each clipped box by box as fb clips them and drawn by
 * FILL_RECT, SPANS, DMA_WRITE or BITMAP packets (§3 instruction set); in a
 * window that holds a window Id, a primitive cut by several boxes is one
 * packet clipped to the clip's extents, the tag plane rejecting the rest
 * (§4.4 clip mask), when that costs the board less (xo_tags_pay). Approximates nothing: the clipping arithmetic is fb's, so the
 * pixels are.
 */
#include "xo_priv.h"

/* The instruction xo_fill_rect draws gc's fill style with. */
static enum tb_opcode fill_opcode(GCPtr gc)
{
	switch (gc->fillStyle) {
	case FillSolid:
		return TB_OP_FILL_RECT;
	case FillTiled:
		return TB_OP_DMA_WRITE;
	default:
		return TB_OP_BITMAP;
	}
}

void xo_PolyFillRect(DrawablePtr d, GCPtr gc, int nrect, xRectangle *prect)
{
	xo_engine *eng = xo_screen_engine(d->pScreen);
	RegionPtr clip = fbGetCompositeClip(gc);
	BoxPtr ext = RegionExtents(clip);
	int wid = xo_draw_id(d, gc);
	int nbox = RegionNumRects(clip);
	BoxPtr boxes = RegionRects(clip);
	enum tb_opcode op = fill_opcode(gc);
	Bool rmw = xo_rop_reads_dst(gc);

	xo_load_gc(eng, gc);
	while (nrect--) {
		int x1 = prect->x + d->x, y1 = prect->y + d->y;
		int x2 = x1 + (int)prect->width, y2 = y1 + (int)prect->height;

		prect++;
		x1 = max(x1, ext->x1);
		y1 = max(y1, ext->y1);
		x2 = min(x2, ext->x2);
		y2 = min(y2, ext->y2);
		if (x1 >= x2 || y1 >= y2)
			continue;
		if (nbox == 1) {
			xo_fill_rect(eng, gc, d, x1, y1, x2 - x1, y2 - y1);
			continue;
		}
		if (wid >= 0) {
			BoxRec prim = { x1, y1, x2, y2 };

			if (xo_tags_pay(clip, &prim, op, rmw)) {
				/* the tags clip to the clipList */
				xo_clip_begin(eng, wid);
				xo_fill_rect(eng, gc, d, x1, y1, x2 - x1,
					     y2 - y1);
				continue;
			}
			xo_clip_end(eng);
		}
		for (int i = 0; i < nbox; i++) {
			int px1 = max(boxes[i].x1, x1), py1 = max(boxes[i].y1, y1);
			int px2 = min(boxes[i].x2, x2), py2 = min(boxes[i].y2, y2);

			if (px1 < px2 && py1 < py2)
				xo_fill_rect(eng, gc, d, px1, py1, px2 - px1,
					     py2 - py1);
		}
	}
	if (wid >= 0)
		xo_clip_end(eng);
	xo_maybe_flush(eng);
}

/* One span, clipped as fbFillSpans clips it; a span of a non-solid fill
 * style (one packet per piece) goes whole under the tags (wid >= 0) when
 * that pays. */
static void fill_span(xo_engine *eng, GCPtr gc, DrawablePtr d, RegionPtr clip,
		      int wid, xo_spanbuf *sb, int x1, int y, int x2)
{
	BoxPtr ext = RegionExtents(clip);
	int nbox = RegionNumRects(clip);
	BoxPtr b = RegionRects(clip);

	if (y < ext->y1 || ext->y2 <= y)
		return;
	x1 = max(x1, ext->x1);
	x2 = min(x2, ext->x2);
	if (x1 >= x2)
		return;
	if (wid >= 0 && nbox > 1) {
		BoxRec prim = { x1, y, x2, y + 1 };

		if (xo_tags_pay(clip, &prim, fill_opcode(gc),
				xo_rop_reads_dst(gc))) {
			xo_clip_begin(eng, wid);
			xo_fill_rect(eng, gc, d, x1, y, x2 - x1, 1);
			return;
		}
		xo_clip_end(eng);
	}
	for (int i = 0; i < nbox; i++, b++) {
		int px1, px2;

		if (nbox > 1 && !(b->y1 <= y && y < b->y2))
			continue;
		px1 = nbox > 1 ? max(b->x1, x1) : x1;
		px2 = nbox > 1 ? min(b->x2, x2) : x2;
		if (px2 <= px1)
			continue;
		if (sb)
			xo_span_add(sb, px1, y, px2 - px1);
		else
			xo_fill_rect(eng, gc, d, px1, y, px2 - px1, 1);
	}
}

void xo_FillSpans(DrawablePtr d, GCPtr gc, int n, DDXPointPtr ppt,
		  int *pwidth, int sorted)
{
	xo_engine *eng = xo_screen_engine(d->pScreen);
	RegionPtr clip = fbGetCompositeClip(gc);
	xo_spanbuf sb;
	Bool solid = gc->fillStyle == FillSolid;
	/* solid pieces share one SPANS packet: the tags would save nothing */
	int wid = solid ? -1 : xo_draw_id(d, gc);

	xo_load_gc(eng, gc);
	xo_span_init(&sb, eng);
	while (n--) {
		fill_span(eng, gc, d, clip, wid, solid ? &sb : NULL, ppt->x,
			  ppt->y, ppt->x + *pwidth);
		ppt++;
		pwidth++;
	}
	xo_span_flush(&sb);
	if (wid >= 0)
		xo_clip_end(eng);
	xo_maybe_flush(eng);
}

/* One span of SetSpans source pixels, x1..x2 on row y, by DMA_WRITE. */
/* bpp: bytes a pixel of the spans, 1 for depth 8 (xo_depth8.c) */
static void set_span(xo_engine *eng, const char *src, int bpp, int x0,
		     int x1, int x2, int y)
{
	uint32_t off = tb_data_append(&eng->cb, src + (x1 - x0) * bpp,
				      (size_t)(x2 - x1) * bpp);

	tb_emit_dma(&eng->cb, TB_OP_DMA_WRITE,
		    bpp == 1 ? TB_DMA_2D_PACKED8 : TB_DMA_2D_UNPACKED, x1, y,
		    x2 - x1, 1, off, (uint32_t)(x2 - x1) * bpp);
}

void xo_SetSpans(DrawablePtr d, GCPtr gc, char *src, DDXPointPtr ppt,
		 int *pwidth, int nspans, int sorted)
{
	xo_engine *eng = xo_screen_engine(d->pScreen);
	RegionPtr clip = fbGetCompositeClip(gc);
	BoxPtr ext = RegionExtents(clip);
	int wid = xo_draw_id(d, gc);
	Bool rmw = xo_rop_reads_dst(gc);
	int bpp = xo_depth_packed8(d->depth) ? 1 : 4;

	xo_load_gc(eng, gc);
	while (nspans--) {
		int nbox = RegionNumRects(clip);
		BoxPtr b = RegionRects(clip);

		if (wid >= 0) {
			BoxRec prim = { max(ppt->x, ext->x1), ppt->y,
					min(ppt->x + *pwidth, ext->x2),
					ppt->y + 1 };

			if (ext->y1 <= prim.y1 && prim.y1 < ext->y2 &&
			    prim.x1 < prim.x2 &&
			    xo_tags_pay(clip, &prim, TB_OP_DMA_WRITE, rmw)) {
				xo_clip_begin(eng, wid);
				set_span(eng, src, bpp, ppt->x, prim.x1,
					 prim.x2, prim.y1);
				nbox = 0;
			} else {
				xo_clip_end(eng);
			}
		}
		for (; nbox--; b++) {
			int x1 = ppt->x, x2 = x1 + *pwidth;

			if (b->y1 > ppt->y)
				break;
			if (b->y2 <= ppt->y)
				continue;
			x1 = max(x1, b->x1);
			x2 = min(x2, b->x2);
			if (x1 < x2)
				set_span(eng, src, bpp, ppt->x, x1, x2,
					 ppt->y);
		}
		src += PixmapBytePad(*pwidth, d->depth);
		ppt++;
		pwidth++;
	}
	xo_clip_end(eng);
	xo_maybe_flush(eng);
}

void xo_PolyPoint(DrawablePtr d, GCPtr gc, int mode, int npt, xPoint *pts)
{
	xo_engine *eng = xo_screen_engine(d->pScreen);
	RegionPtr clip = fbGetCompositeClip(gc);
	int nbox = RegionNumRects(clip);
	BoxPtr b = RegionRects(clip);
	xo_spanbuf sb;

	if (mode == CoordModePrevious) {
		for (int i = 1; i < npt; i++) {
			pts[i].x += pts[i - 1].x;
			pts[i].y += pts[i - 1].y;
		}
	}
	/* fbDots: solid foreground whatever the fill style; the points share
	 * one SPANS packet, so box by box costs the board nothing more */
	xo_load_gc(eng, gc);
	xo_span_init(&sb, eng);
	for (; nbox--; b++) {
		for (int i = 0; i < npt; i++) {
			int x = pts[i].x + d->x, y = pts[i].y + d->y;

			if (b->x1 <= x && x < b->x2 && b->y1 <= y && y < b->y2)
				xo_span_add(&sb, x, y, 1);
		}
	}
	xo_span_flush(&sb);
	xo_maybe_flush(eng);
}

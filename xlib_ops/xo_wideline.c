/*
 * Wide lines of width 1, 2 and 4 on the board's own line instruction
 * (§4.1: the IPE compares the normalised edge function with "a predefined
 * line width (major axis dependent)"; §4.4: "line width could be equal to
 * one, two or four pixels ... primarily applicable to straight horizontal
 * and vertical lines"). Where that test gives exactly mi's pixels it is
 * used: a solid horizontal or vertical segment drawn alone (PolySegment,
 * a two-point PolyLine) without round caps (or at width 1 with them,
 * under a rop for which mi adds a pixel at each end), which
 * miWideSegment draws as
 * the rectangle it hands to PolyFillRect (x from x1, less lw / 2 for a
 * projecting cap, lw rows from y1 - lw / 2; the xRectangle's 16-bit
 * fields wrapping as there). Each clipped piece of that rectangle is one
 * POLYLINE segment of the board: the distance function d = (y - yc) 2^16
 * (yc = the top row + lw / 2, so -T <= d < T picks the lw rows) and the
 * perpendicular end functions through the piece's first and last pixel.
 * Diagonal segments, round caps, joins, dashes and other fill styles stay
 * on mi's spans (mi's polygon edges are not the board's edge test there).
 */
#include "xo_priv.h"

#include <stdlib.h>

#define XO_WIDE_BATCH 256

typedef struct wide_batch {
	xo_engine *eng;
	uint32_t flags, n;
	int rgb[3];
	tb_line_seg seg[XO_WIDE_BATCH];
} wide_batch;

static void batch_flush(wide_batch *wb)
{
	if (wb->n)
		tb_emit_polyline(&wb->eng->cb, wb->flags, 0, 0, wb->seg, wb->n);
	wb->n = 0;
}

/* One piece [x1, x2) x [y1, y2) of a line whose lw rows (horizontal) or
 * columns start at c0. */
static void piece(wide_batch *wb, Bool horiz, int c0, int lw, int x1, int y1,
		  int x2, int y2)
{
	tb_line_seg *s = &wb->seg[wb->n];
	int64_t one = 1 << 16, mid = c0 + (lw >> 1);

	s->x = x1;
	s->y = y1;
	s->w = x2 - x1;
	s->h = y2 - y1;
	if (horiz) {
		s->d = (tb_linfn){ 0, one, -mid * one };
		s->p0 = (tb_linfn){ one, 0, -(int64_t)x1 * one };
		s->p1 = (tb_linfn){ -one, 0, (int64_t)(x2 - 1) * one };
	} else {
		s->d = (tb_linfn){ one, 0, -mid * one };
		s->p0 = (tb_linfn){ 0, one, -(int64_t)y1 * one };
		s->p1 = (tb_linfn){ 0, -one, (int64_t)(y2 - 1) * one };
	}
	s->r = (tb_linfn){ 0, 0, (int64_t)wb->rgb[0] << 16 };
	s->g = (tb_linfn){ 0, 0, (int64_t)wb->rgb[1] << 16 };
	s->b = (tb_linfn){ 0, 0, (int64_t)wb->rgb[2] << 16 };
	s->z = (tb_linfn){ 0, 0, 0 };
	if (++wb->n == XO_WIDE_BATCH)
		batch_flush(wb);
}

/* The segment's rectangle as miWideSegment builds it, clipped as
 * fbPolyFillRect clips, in pieces. */
static void segment(wide_batch *wb, DrawablePtr d, GCPtr gc, int x1, int y1,
		    int x2, int y2)
{
	int ex[2] = { x1, x2 }, ey[2] = { y1, y2 };
	RegionPtr clip = fbGetCompositeClip(gc);
	BoxPtr ext = RegionExtents(clip), box = RegionRects(clip);
	int nbox = RegionNumRects(clip), lw = gc->lineWidth;
	Bool proj = gc->capStyle == CapProjecting;
	Bool horiz = y1 == y2;
	xRectangle r;
	int rx, ry, rw, rh;

	/* top to bottom, left to right */
	if (y2 < y1 || (y2 == y1 && x2 < x1)) {
		int t = x1;
		x1 = x2;
		x2 = t;
		t = y1;
		y1 = y2;
		y2 = t;
	}
	if (horiz) {
		rx = x1 - (proj ? lw >> 1 : 0);
		rw = x2 - rx + (proj ? (lw + 1) >> 1 : 0);
		ry = y1 - (lw >> 1);
		rh = lw;
	} else {
		ry = y1 - (proj ? lw >> 1 : 0);
		rh = y2 - ry + (proj ? (lw + 1) >> 1 : 0);
		rx = x1 - (lw >> 1);
		rw = lw;
	}
	r.x = (INT16)rx;
	r.y = (INT16)ry;
	r.width = (CARD16)rw;
	r.height = (CARD16)rh;
	/* width 1, round caps, nothing wrapped: the end pixels are the
	 * rectangle's first and the one after its last */
	Bool ends = gc->capStyle == CapRound;
	if (ends && r.x == rx && r.y == ry && r.width == rw &&
	    r.height == rh && (horiz ? r.width : r.height) < 0xffff) {
		if (horiz)
			r.width++;
		else
			r.height++;
		ends = FALSE;
	}
	int fx1 = r.x + d->x, fy1 = r.y + d->y;
	int fx2 = fx1 + (int)r.width, fy2 = fy1 + (int)r.height;
	/* the rows (columns) of the line: those of the rectangle */
	int c0 = horiz ? fy1 : fx1;

	fx1 = max(fx1, ext->x1);
	fy1 = max(fy1, ext->y1);
	fx2 = min(fx2, ext->x2);
	fy2 = min(fy2, ext->y2);
	for (int i = 0; fx1 < fx2 && fy1 < fy2 && i < nbox; i++) {
		int px1 = max(box[i].x1, fx1), py1 = max(box[i].y1, fy1);
		int px2 = min(box[i].x2, fx2), py2 = min(box[i].y2, fy2);

		if (px1 < px2 && py1 < py2)
			piece(wb, horiz, c0, lw, px1, py1, px2, py2);
	}
	/* width 1, round caps: miLineOnePoint's PolyPoint at each end (an
	 * easy rop, so the one inside the rectangle may be drawn twice) */
	if (!ends)
		return;
	for (int k = 0; k < 2; k++) {
		int px = ex[k] + d->x, py = ey[k] + d->y;

		for (int i = 0; i < nbox; i++)
			if (px >= box[i].x1 && px < box[i].x2 &&
			    py >= box[i].y1 && py < box[i].y2) {
				piece(wb, TRUE, py, 1, px, py, px + 1, py + 1);
				break;
			}
	}
}

/* mi's rops that need span groups (miwideline.c): the others give the
 * same pixel drawn twice as once */
#define XO_CAREFUL_ROP(rop) (((rop) & 0xc) == 0x8 || ((rop) & 0x3) == 0x2)

/* Round caps only at width 1 under an easy rop: miWideLine then adds
 * miLineOnePoint's single pixel at each end (wider ones are arcs). */
static Bool native_gc(GCPtr gc)
{
	FbGCPrivPtr fp = fbGetGCPrivate(gc);

	return (gc->lineWidth == 1 || gc->lineWidth == 2 ||
		gc->lineWidth == 4) &&
	       gc->lineStyle == LineSolid && gc->fillStyle == FillSolid &&
	       (gc->capStyle != CapRound ||
		(gc->lineWidth == 1 && !XO_CAREFUL_ROP(gc->alu))) &&
	       (uint32_t)fp->fg <= 0xffffffu;
}

/* A segment native_gc's GC draws on the board: horizontal or vertical,
 * and with round caps not of zero length (mi draws that one by arcs). */
static Bool native_seg(GCPtr gc, int x1, int y1, int x2, int y2)
{
	if (x1 != x2 && y1 != y2)
		return FALSE;
	return gc->capStyle != CapRound || x1 != x2 || y1 != y2;
}

static void batch_begin(wide_batch *wb, xo_engine *eng, GCPtr gc)
{
	FbGCPrivPtr fp = fbGetGCPrivate(gc);
	uint32_t fg = (uint32_t)fp->fg;

	wb->eng = eng;
	wb->n = 0;
	wb->flags = TB_POLYLINE_COMPACT |
		    (gc->lineWidth == 1 ? 0u : gc->lineWidth == 2 ? 1u : 2u);
	wb->rgb[0] = (int)(fg >> 16 & 0xff);
	wb->rgb[1] = (int)(fg >> 8 & 0xff);
	wb->rgb[2] = (int)(fg & 0xff);
}

void xo_wide_segments(DrawablePtr d, GCPtr gc, int nseg, xSegment *seg)
{
	xo_engine *eng = xo_screen_engine(d->pScreen);
	wide_batch *wb = NULL;

	if (!native_gc(gc)) {
		miPolySegment(d, gc, nseg, seg);
		return;
	}
	/* a segment at a time, as miPolySegment draws them: a constant
	 * source makes their order immaterial under any rop */
	for (int k = 0; k < nseg; k++) {
		const xSegment *s = &seg[k];

		if (!native_seg(gc, s->x1, s->y1, s->x2, s->y2)) {
			if (wb)
				batch_flush(wb);
			miPolySegment(d, gc, 1, (xSegment *)s);
			continue;
		}
		if (!wb) {
			wb = malloc(sizeof(*wb));
			if (!wb) {
				miPolySegment(d, gc, nseg - k,
					      (xSegment *)s);
				return;
			}
			batch_begin(wb, eng, gc);
		}
		/* mi's fill calls may have loaded other registers */
		xo_load_gc(eng, gc);
		segment(wb, d, gc, s->x1, s->y1, s->x2, s->y2);
	}
	if (wb) {
		batch_flush(wb);
		free(wb);
	}
	xo_maybe_flush(eng);
}

Bool xo_wide_line2(DrawablePtr d, GCPtr gc, int mode, DDXPointPtr pt)
{
	xo_engine *eng = xo_screen_engine(d->pScreen);
	/* miWideLine adds relative points in int */
	int x1 = pt[0].x, y1 = pt[0].y;
	int x2 = mode == CoordModePrevious ? x1 + pt[1].x : pt[1].x;
	int y2 = mode == CoordModePrevious ? y1 + pt[1].y : pt[1].y;
	wide_batch *wb;

	if (!native_gc(gc) || !native_seg(gc, x1, y1, x2, y2))
		return FALSE;
	wb = malloc(sizeof(*wb));
	if (!wb)
		return FALSE;
	batch_begin(wb, eng, gc);
	xo_load_gc(eng, gc);
	segment(wb, d, gc, x1, y1, x2, y2);
	batch_flush(wb);
	free(wb);
	xo_maybe_flush(eng);
	return TRUE;
}

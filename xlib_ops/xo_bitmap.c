/*
 * 1-bit images drawn by the engine's BITMAP instruction (§4.4 "bitmap":
 * non-aligned with regard to word or bounding-box boundaries, stippled or
 * opaque stippled colour assignment). The bits are copied into the data
 * buffer once; each clip box is a packet naming its first bit, or, in a
 * window holding a window Id, one packet over the clip's extents that the
 * tag plane clips (§4.4 clip mask).
 * xo_push_image is fbPushImage: solid fills are transparent BITMAPs, other
 * fill styles fill each run of 1 bits like fbPushPattern.
 */
#include "xo_priv.h"

void xo_bitmap_clipped(xo_engine *eng, RegionPtr clip, const uint8_t *bits,
		       uint32_t stride, int bitx, int x, int y, int w, int h,
		       Bool opaque)
{
	int wid = xo_clip_id(eng, clip);
	int nbox = RegionNumRects(clip);
	BoxPtr b = RegionRects(clip);
	Bool uploaded = FALSE;
	uint32_t off = 0;

	if (wid >= 0) {
		BoxPtr ext = RegionExtents(clip);
		BoxRec prim = { max(x, ext->x1), max(y, ext->y1),
				min(x + w, ext->x2), min(y + h, ext->y2) };

		if (prim.x1 >= prim.x2 || prim.y1 >= prim.y2)
			return;
		if (xo_tags_pay(clip, &prim, TB_OP_BITMAP,
				xo_loaded_rop_reads_dst(eng))) {
			xo_clip_begin(eng, wid);
			b = ext;
			nbox = 1;
		} else {
			xo_clip_end(eng);
		}
	}
	for (; nbox--; b++) {
		int x1 = max(x, b->x1), y1 = max(y, b->y1);
		int x2 = min(x + w, b->x2), y2 = min(y + h, b->y2);

		if (x1 >= x2 || y1 >= y2)
			continue;
		if (!uploaded) {
			off = tb_data_append(&eng->cb, bits, (size_t)stride * h);
			uploaded = TRUE;
		}
		tb_emit_bitmap(&eng->cb, opaque ? TB_BITMAP_OPAQUE : 0, x1, y1,
			       x2 - x1, y2 - y1, off + (uint32_t)(y1 - y) * stride,
			       stride, (uint32_t)(bitx + x1 - x));
	}
}

static Bool bit_at(const uint8_t *row, int i)
{
	return (row[i >> 3] >> (i & 7)) & 1;
}

/* fbPushPattern: runs of 1 bits of one clipped piece, filled. */
static void push_pattern(xo_engine *eng, GCPtr gc, DrawablePtr d,
			 const uint8_t *bits, uint32_t stride, int bitx, int x,
			 int y, int w, int h)
{
	for (int r = 0; r < h; r++) {
		const uint8_t *row = bits + (size_t)r * stride;
		int i = 0;

		while (i < w) {
			int start;

			if (!bit_at(row, bitx + i)) {
				i++;
				continue;
			}
			start = i;
			while (i < w && bit_at(row, bitx + i))
				i++;
			xo_fill_rect(eng, gc, d, x + start, y + r, i - start, 1);
		}
	}
}

void xo_push_image(xo_engine *eng, GCPtr gc, DrawablePtr d,
		   const uint8_t *bits, uint32_t stride, int bitx, int x,
		   int y, int w, int h)
{
	RegionPtr clip = fbGetCompositeClip(gc);
	BoxPtr ext = RegionExtents(clip);
	int wid = xo_draw_id(d, gc);
	int nbox = RegionNumRects(clip);
	BoxPtr boxes = RegionRects(clip);

	xo_load_gc(eng, gc);
	if (gc->fillStyle == FillSolid) {
		xo_bitmap_clipped(eng, clip, bits, stride, bitx, x, y, w, h,
				  FALSE);
		return;
	}
	if (wid >= 0) {
		BoxRec prim = { max(x, ext->x1), max(y, ext->y1),
				min(x + w, ext->x2), min(y + h, ext->y2) };

		/* the runs are packets of the fill style: as many as boxes
		 * cut them, roughly */
		if (prim.x1 < prim.x2 && prim.y1 < prim.y2 &&
		    xo_tags_pay(clip, &prim, TB_OP_FILL_RECT,
				xo_rop_reads_dst(gc))) {
			xo_clip_begin(eng, wid);
			boxes = ext;
			nbox = 1;
		} else {
			xo_clip_end(eng);
		}
	}
	for (int i = 0; i < nbox; i++) {
		BoxPtr b = boxes + i;
		int x1 = max(x, b->x1), y1 = max(y, b->y1);
		int x2 = min(x + w, b->x2), y2 = min(y + h, b->y2);

		if (x1 >= x2 || y1 >= y2)
			continue;
		push_pattern(eng, gc, d, bits + (size_t)(y1 - y) * stride,
			     stride, bitx + x1 - x, x1, y1, x2 - x1, y2 - y1);
	}
}

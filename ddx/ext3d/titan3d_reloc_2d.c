/*
 * TITAN-3D's packet checker, the ISA 1 drawing packets: rectangles (FILL_RECT,
 * CLEAR, PATTERN), spans, staircase lines, bitmaps, DMA and area copy,
 * and FENCE; each clipped to the window and moved to the screen
 * (titan3d_reloc.c has the walk they share).
 */
#include <stdlib.h>
#include <string.h>

#include "titan3d_reloc_walk.h"

/* ---- rectangles ---- */

bool reloc_op_rect(walk *w, uint32_t words)
{
	const uint32_t *p = w->p;
	int32_t out[4], dx, dy;
	uint32_t op = TB_HDR_OP(p[0]), flags = TB_HDR_FLAGS(p[0]);

	if (!reloc_need(w, words) || !reloc_check_size(w, (int32_t)p[3], (int32_t)p[4]))
		return false;
	if (op == TB_OP_CLEAR && (flags & TB_CLEAR_DEPTH) &&
	    !reloc_depth_ok(w, true))
		return false;
	for (int k = 0; k < reloc_nclips(w); k++) {
		uint32_t *q;

		if (!reloc_clipped_box(w, k, out, &dx, &dy))
			continue;
		q = reloc_emit_boxed(w, words, out);
		if (op == TB_OP_PATTERN) {
			/* the pattern stays anchored to the window: phase by
			 * the window origin, not by the clip */
			uint32_t rx = p[7] & 0xffff, ry = p[7] >> 16;
			uint32_t ox = p[6] & 0xffff, oy = p[6] >> 16;

			if (rx >= 1 && rx <= 32 && ry >= 1 && ry <= 32 &&
			    ox < 32 && oy < 32) {
				ox = (uint32_t)((((int)ox - w->t->ox) % (int)rx +
						 (int)rx) % (int)rx);
				oy = (uint32_t)((((int)oy - w->t->oy) % (int)ry +
						 (int)ry) % (int)ry);
				q[6] = ox | oy << 16;
			}
		}
	}
	return true;
}

bool reloc_op_spans(walk *w)
{
	const uint32_t *p = w->p;
	uint32_t n;

	if (w->len < 2)
		return reloc_refuse(w, "length %u: SPANS takes 2 + 3n words", w->len);
	n = p[1];
	if (n > (w->len - 2) / 3 || w->len != 2 + 3 * n)
		return reloc_refuse(w, "length %u does not hold %u spans", w->len, n);
	for (int k = 0; k < reloc_nclips(w); k++) {
		t3d_rect c = reloc_clip(w, k);
		uint32_t kept = 0, *q = NULL;
		size_t at = w->r->out.ncmd;

		for (uint32_t i = 0; i < n; i++) {
			int32_t out[4], dx, dy;

			if ((int32_t)p[4 + 3 * i] < 0)
				return reloc_refuse(w, "span %u: negative width", i);
			if (!reloc_clip_rect(w, &c, (int32_t)p[2 + 3 * i],
				       (int32_t)p[3 + 3 * i],
				       (int32_t)p[4 + 3 * i], 1, out, &dx, &dy))
				continue;
			if (!q) {
				q = reloc_emit(w, TB_OP_SPANS, 0, 2 + 3 * n);
				at = (size_t)(q - w->r->out.cmd);
			}
			q = w->r->out.cmd + at;
			q[2 + 3 * kept] = (uint32_t)out[0];
			q[3 + 3 * kept] = (uint32_t)out[1];
			q[4 + 3 * kept] = (uint32_t)out[2];
			kept++;
		}
		if (q) { /* shrink to the spans kept */
			q[0] = TB_HDR(TB_OP_SPANS, 0, 2 + 3 * kept);
			q[1] = kept;
			w->r->out.ncmd = at + 2 + 3 * kept;
		}
	}
	return true;
}

/* ---- lines: the staircase walked on the host to find its run inside
 * the clip (a staircase is monotone in x and y, so the pixels inside a
 * rectangle are one run) ---- */

bool reloc_op_line(walk *w)
{
	const uint32_t *p = w->p;
	uint32_t flags = TB_HDR_FLAGS(p[0]);
	int sx = flags & TB_LINE_XNEG ? -1 : 1, sy = flags & TB_LINE_YNEG ? -1 : 1;
	bool ymajor = flags & TB_LINE_YMAJOR, zero = flags & TB_LINE_STEP_ON_ZERO;
	int32_t A = (int32_t)p[4], B = (int32_t)p[5];
	uint32_t count = p[3];

	if (!reloc_need(w, TB_LINE_WORDS))
		return false;
	if (flags & ~(TB_LINE_XNEG | TB_LINE_YNEG | TB_LINE_YMAJOR |
		      TB_LINE_STEP_ON_ZERO))
		return reloc_refuse(w, "unknown flags 0x%x", flags);
	if (count > LINE_MAX_COUNT)
		return reloc_refuse(w, "count %u exceeds %u", count, LINE_MAX_COUNT);
	for (int k = 0; k < reloc_nclips(w); k++) {
		t3d_rect c = reloc_clip(w, k);
		int64_t x = (int64_t)(int32_t)p[1] + w->t->ox;
		int64_t y = (int64_t)(int32_t)p[2] + w->t->oy;
		int64_t f = (int32_t)p[6], fx = 0, fy = 0, ff = 0;
		uint32_t first = count, run = 0;

		for (uint32_t i = 0; i < count; i++) {
			bool in = x >= c.x1 && x < c.x2 && y >= c.y1 && y < c.y2;

			if (in && first == count) {
				first = i;
				fx = x;
				fy = y;
				ff = f;
			}
			if (in)
				run++;
			else if (first != count)
				break;
			if (ymajor) {
				y += sy;
				f += B;
				if (f > 0 || (zero && f == 0)) {
					x += sx;
					f += A;
				}
			} else {
				x += sx;
				f += A;
				if (f > 0 || (zero && f == 0)) {
					y += sy;
					f += B;
				}
			}
			if (f > INT32_MAX || f < INT32_MIN)
				return reloc_refuse(w, "edge function overflows 32 bits at pixel %u",
					      i + 1);
		}
		if (run) {
			uint32_t *q = reloc_emit(w, TB_OP_LINE, flags, TB_LINE_WORDS);

			q[1] = (uint32_t)fx;
			q[2] = (uint32_t)fy;
			q[3] = run;
			q[4] = (uint32_t)A;
			q[5] = (uint32_t)B;
			q[6] = (uint32_t)(int32_t)ff;
		}
	}
	return true;
}

/* ---- bitmaps and DMA ---- */

bool reloc_op_bitmap(walk *w)
{
	const uint32_t *p = w->p;

	if (!reloc_need(w, TB_BITMAP_WORDS) ||
	    !reloc_check_size(w, (int32_t)p[3], (int32_t)p[4]))
		return false;
	for (int k = 0; k < reloc_nclips(w); k++) {
		int32_t out[4], dx, dy;
		uint32_t *q;

		if (!reloc_clipped_box(w, k, out, &dx, &dy))
			continue;
		q = reloc_emit_boxed(w, TB_BITMAP_WORDS, out);
		q[5] = p[5] + (uint32_t)dy * p[6];
		q[7] = p[7] + (uint32_t)dx;
	}
	return true;
}

/* Bytes per pixel of the rectangle formats, 0 for packed 1-bit. */
static uint32_t reloc_dma_bpp(uint32_t fmt)
{
	switch (fmt) {
	case TB_DMA_2D_UNPACKED: return 4;
	case TB_DMA_2D_PACKED8: return 1;
	case TB_DMA_3D_VIRTUAL: return 8;
	default: return 0;
	}
}

static bool reloc_op_dma_physical(walk *w)
{
	const uint32_t *p = w->p;
	uint32_t n = p[3], stride = p[6] ? p[6] : 12;
	uint64_t end;

	if (p[4] != 1)
		return reloc_refuse(w, "3D physical DMA takes h = 1, not %u", p[4]);
	if (stride < 12)
		return reloc_refuse(w, "3D physical stride %u below 12", stride);
	end = (uint64_t)p[5] + (n ? (uint64_t)(n - 1) * stride + 12 : 0);
	if (end > w->nwords * 4)
		return reloc_refuse(w, "%u points at offset %u lie past the %zu-byte data buffer",
			      n, p[5], w->nwords * 4);
	for (uint32_t i = 0; i < n; i++)
		reloc_swap_words(w, (uint64_t)p[5] + (uint64_t)i * stride, 12);
	for (int k = 0; k < reloc_nclips(w); k++) {
		t3d_rect c = reloc_clip(w, k);
		uint32_t kept = 0, off = 0, *pts = NULL;

		for (uint32_t i = 0; i < n; i++) {
			const uint8_t *src = w->r->out.data + p[5] +
				(size_t)i * stride;
			uint32_t pt[3];
			int64_t x, y;

			memcpy(pt, src, sizeof(pt));
			x = (int64_t)(pt[0] & 0xffff) + w->t->ox;
			y = (int64_t)(pt[0] >> 16) + w->t->oy;
			if (x < c.x1 || x >= c.x2 || y < c.y1 || y >= c.y2)
				continue;
			if (!pts) {
				void *where;

				off = tb_data_alloc(&w->r->out, (size_t)n * 12,
						    &where);
				pts = where;
				src = w->r->out.data + p[5] + (size_t)i * stride;
				memcpy(pt, src, sizeof(pt));
			}
			pts = (uint32_t *)(void *)(w->r->out.data + off);
			pts[3 * kept] = (uint32_t)x | (uint32_t)y << 16;
			pts[3 * kept + 1] = pt[1];
			pts[3 * kept + 2] = pt[2];
			kept++;
		}
		if (kept) {
			uint32_t *q = reloc_emit(w, TB_OP_DMA_WRITE,
					   TB_DMA_3D_PHYSICAL, TB_DMA_WORDS);

			q[1] = q[2] = 0;
			q[3] = kept;
			q[4] = 1;
			q[5] = off;
			q[6] = 12;
		}
	}
	return true;
}

bool reloc_op_dma(walk *w)
{
	const uint32_t *p = w->p;
	uint32_t op = TB_HDR_OP(p[0]), fmt = TB_HDR_FLAGS(p[0]);
	uint32_t bpp = reloc_dma_bpp(fmt), stride = p[6];
	bool read = op == TB_OP_DMA_READ;

	if (!reloc_need(w, TB_DMA_WORDS))
		return false;
	if (fmt >= TB_DMA_FORMAT_COUNT)
		return reloc_refuse(w, "unknown DMA format %u", fmt);
	if (read && !w->t->allow_dma_read)
		return reloc_refuse(w, "DMA_READ needs a shared-memory buffer (SubmitShm) to read into; use ReadPixels");
	if (read && w->t->swapped)
		return reloc_refuse(w, "DMA_READ for a client of the other byte order; use ReadPixels");
	if ((fmt == TB_DMA_3D_VIRTUAL || fmt == TB_DMA_3D_PHYSICAL) &&
	    !reloc_depth_ok(w, true))
		return false;
	if (fmt == TB_DMA_3D_PHYSICAL) {
		if (read)
			return reloc_refuse(w, "3D physical DMA_READ is not carried by TITAN-3D 1.0");
		return reloc_op_dma_physical(w);
	}
	if (!reloc_check_size(w, (int32_t)p[3], (int32_t)p[4]))
		return false;
	for (int k = 0; k < reloc_nclips(w); k++) {
		int32_t out[4], dx, dy;
		uint32_t *q, rowbytes;

		if (!reloc_clipped_box(w, k, out, &dx, &dy))
			continue;
		if (fmt == TB_DMA_2D_PACKED1 && !read && dx % 8 != 0) {
			/* a column cut inside a byte: the same pixels as an
			 * opaque bitmap, which has a bit offset */
			q = reloc_emit(w, TB_OP_BITMAP, TB_BITMAP_OPAQUE,
				 TB_BITMAP_WORDS);
			memcpy(q + 1, out, sizeof(out));
			q[5] = p[5] + (uint32_t)dy * stride;
			q[6] = stride;
			q[7] = (uint32_t)dx;
			continue;
		}
		q = reloc_emit_boxed(w, TB_DMA_WORDS, out);
		q[5] = p[5] + (uint32_t)dy * stride +
			(bpp ? (uint32_t)dx * bpp : (uint32_t)dx / 8);
		q[6] = stride;
		rowbytes = bpp ? (uint32_t)out[2] * bpp
			: ((uint32_t)out[2] + 7) / 8;
		for (int32_t row = 0; row < out[3]; row++) {
			uint64_t at = (uint64_t)q[5] + (uint64_t)row * stride;

			if (read && at + rowbytes > w->ndata)
				return reloc_refuse(w, "DMA_READ row %d at offset %llu runs past the %zu-byte data buffer",
					      row, (unsigned long long)at,
					      w->ndata);
			if (read)
				reloc_record_read(w, (uint32_t)at, rowbytes);
			else if (bpp >= 4)
				reloc_swap_words(w, at, rowbytes);
		}
	}
	return true;
}

bool reloc_op_copy(walk *w)
{
	const uint32_t *p = w->p;
	int32_t out[4], dx, dy;

	if (!reloc_need(w, TB_COPY_WORDS) ||
	    !reloc_check_size(w, (int32_t)p[5], (int32_t)p[6]))
		return false;
	for (int k = 0; k < reloc_nclips(w); k++) {
		t3d_rect c = reloc_clip(w, k);
		int64_t sx, sy;
		uint32_t *q;

		if (!reloc_clip_rect(w, &c, (int32_t)p[3], (int32_t)p[4],
			       (int32_t)p[5], (int32_t)p[6], out, &dx, &dy))
			continue;
		sx = (int64_t)(int32_t)p[1] + w->t->ox + dx;
		sy = (int64_t)(int32_t)p[2] + w->t->oy + dy;
		/* the source must lie in the quadrant: cut both sides */
		if (sx < 0) { out[0] -= (int32_t)sx; out[2] += (int32_t)sx; sx = 0; }
		if (sy < 0) { out[1] -= (int32_t)sy; out[3] += (int32_t)sy; sy = 0; }
		if (sx + out[2] > TB_QUAD_W) out[2] = (int32_t)(TB_QUAD_W - sx);
		if (sy + out[3] > TB_QUAD_H) out[3] = (int32_t)(TB_QUAD_H - sy);
		if (out[2] <= 0 || out[3] <= 0)
			continue;
		q = reloc_emit(w, TB_OP_COPY_AREA, 0, TB_COPY_WORDS);
		q[1] = (uint32_t)sx;
		q[2] = (uint32_t)sy;
		memcpy(q + 3, out, sizeof(out));
	}
	return true;
}

bool reloc_op_fence(walk *w)
{
	uint32_t *q;

	if (!reloc_need(w, TB_FENCE_WORDS))
		return false;
	q = reloc_emit(w, TB_OP_FENCE, 0, TB_FENCE_WORDS);
	q[1] = w->p[1];
	return true;
}


/*
 * The COMPOSITE kernel (ISA 3; §4.5 compositing, §3.3 PCE chain scan_line
 * -> draw_dma / draw_copy / draw_flat -> composite -> memop_rmw): each
 * destination pixel of the rectangle reads its source and mask operands
 * (solid, DATA rows brought by the IOP's DMA, or SRC_QUAD read in full
 * first, like an area copy, so overlap is correct in any scan order),
 * combines them with the destination word as pixman does
 * (compositing.c) and writes the result through the pixel logic's clip
 * mask. An X8R8G8B8 destination reads its bits 24-31 as 0xff and keeps
 * them. Two implementations that must agree bit for bit: rows at a time
 * (fast path) and each IPE's own pixels (reference path). Exact.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render_composite.h"

struct opnd {
	const struct tb_cmp_operand *o;
	const uint8_t *data; /* DATA: the image's first row */
	uint32_t *px;        /* QUAD: the image, read first (w * h) */
};

static void opnd_init(struct tb_exec *e, const struct tb_cmp_operand *o,
		      struct opnd *v)
{
	v->o = o;
	v->data = NULL;
	v->px = NULL;
	if (o->kind == TB_CMP_DATA) {
		v->data = e->data + o->a0;
	} else if (o->kind == TB_CMP_QUAD) {
		v->px = malloc((size_t)o->w * (size_t)o->h * 4);
		if (!v->px) {
			fprintf(stderr, "hwemu: out of memory for a COMPOSITE "
				"operand\n");
			abort();
		}
		for (int row = 0; row < o->h; row++)
			memcpy(v->px + (size_t)row * (size_t)o->w,
			       e->pl.src + (size_t)(o->a1 + (uint32_t)row) *
						   TB_QUAD_W + o->a0,
			       (size_t)o->w * 4);
	}
}

/* The operand's pixel at image coordinates (sx, sy), as a8r8g8b8. */
static uint32_t fetch(const struct opnd *v, int64_t sx, int64_t sy)
{
	const struct tb_cmp_operand *o = v->o;
	if (o->kind == TB_CMP_SOLID)
		return o->a0;
	if (o->repeat) {
		sx %= o->w;
		sy %= o->h;
		if (sx < 0)
			sx += o->w;
		if (sy < 0)
			sy += o->h;
	} else if (sx < 0 || sy < 0 || sx >= o->w || sy >= o->h) {
		return 0;
	}
	uint32_t p;
	if (o->kind == TB_CMP_QUAD) {
		p = v->px[(size_t)sy * (size_t)o->w + (size_t)sx];
	} else {
		const uint8_t *row = v->data + (size_t)sy * o->a1;
		switch (o->fmt) {
		case TB_CFMT_A8:
			return (uint32_t)row[sx] << 24;
		case TB_CFMT_A1:
			return (row[sx >> 3] >> (sx & 7) & 1) ? 0xff000000u : 0;
		default:
			p = dma_load32(row + (size_t)sx * 4);
			break;
		}
	}
	return o->fmt == TB_CFMT_X8R8G8B8 ? p | 0xff000000u : p;
}

/* n pixels of the operand's row for destination (x, y) on. */
static void fetch_row(const struct opnd *v, const tb_rect *r, int x, int y,
		      int n, uint32_t *out)
{
	const struct tb_cmp_operand *o = v->o;
	int64_t sx = (int64_t)o->ox + (x - r->x), sy = (int64_t)o->oy +
							(y - r->y);
	if (o->kind == TB_CMP_DATA && !o->repeat && o->fmt == TB_CFMT_A8 &&
	    sy >= 0 && sy < o->h && sx >= 0 && sx + n <= o->w) {
		const uint8_t *row = v->data + (size_t)sy * o->a1 + sx;
		for (int k = 0; k < n; k++)
			out[k] = (uint32_t)row[k] << 24;
		return;
	}
	for (int k = 0; k < n; k++)
		out[k] = fetch(v, sx + k, sy);
}

struct job {
	struct tb_exec *e;
	const tb_rect *r;
	unsigned op;
	bool x8, has_mask, ca;
	struct opnd src, mask;
};

static uint32_t pixel(const struct job *j, int x, int y)
{
	const tb_rect *r = j->r;
	const struct tb_cmp_operand *so = j->src.o, *mo = j->mask.o;
	uint32_t s = fetch(&j->src, (int64_t)so->ox + (x - r->x),
			   (int64_t)so->oy + (y - r->y));
	uint32_t m = j->has_mask
		     ? fetch(&j->mask, (int64_t)mo->ox + (x - r->x),
			     (int64_t)mo->oy + (y - r->y))
		     : 0;
	uint32_t d0 = j->e->pl.dst[(size_t)y * TB_QUAD_W + (size_t)x];
	uint32_t d = j->x8 ? d0 | 0xff000000u : d0;
	uint32_t v = render_combine(j->op, s, m, j->has_mask, j->ca, d);
	return j->x8 ? (v & 0xffffffu) | (d0 & 0xff000000u) : v;
}

#define ROW_MAX 256

/* Fast path: a scan line at a time, in runs of ROW_MAX pixels. */
static void run_fast(struct job *j)
{
	struct tb_exec *e = j->e;
	const tb_rect *r = j->r;
	uint32_t s[ROW_MAX], m[ROW_MAX], v[ROW_MAX];
	struct pce_acc acc;
	memset(&acc, 0, sizeof(acc));
	pce_account_rows(e, r->x, r->y, r->w, r->h, true);
	bool solid = j->src.o->kind == TB_CMP_SOLID;
	for (int y = r->y; y < r->y + r->h; y++) {
		const uint32_t *drow = e->pl.dst + (size_t)y * TB_QUAD_W;
		for (int x = r->x; x < r->x + r->w; x += ROW_MAX) {
			int n = r->x + r->w - x;
			if (n > ROW_MAX)
				n = ROW_MAX;
			if (!solid)
				fetch_row(&j->src, r, x, y, n, s);
			if (j->has_mask)
				fetch_row(&j->mask, r, x, y, n, m);
			for (int k = 0; k < n; k++) {
				uint32_t d0 = drow[x + k];
				uint32_t d = j->x8 ? d0 | 0xff000000u : d0;
				uint32_t sv = solid ? j->src.o->a0 : s[k];
				uint32_t c = render_combine(j->op, sv,
							    j->has_mask ? m[k]
									: 0,
							    j->has_mask, j->ca,
							    d);
				v[k] = j->x8 ? (c & 0xffffffu) |
						       (d0 & 0xff000000u)
					     : c;
			}
			unsigned cnt[TB_IPE_COLS] = { 0 };
			pl_row(&e->pl, x, y, n, v, 0, NULL, NULL, cnt);
			for (int i = 0; i < TB_IPE_COLS; i++)
				acc.written[(y & 3) * TB_IPE_COLS + i] += cnt[i];
		}
	}
	pce_acc_flush(e, &acc);
}

/* Reference path: IPE (i, j) visits its own pixels, x mod 5 = i and
 * y mod 4 = j, of the rectangle (Id alignment to its corner). */
static void run_ref(struct job *j)
{
	struct tb_exec *e = j->e;
	const tb_rect *r = j->r;
	if (r->w <= 0 || r->h <= 0)
		return;
	for (int jj = 0; jj < TB_IPE_ROWS; jj++)
		for (int ii = 0; ii < TB_IPE_COLS; ii++) {
			int x0 = scan_align(r->x, r->x + r->w - 1, TB_IPE_COLS,
					    ii, 1);
			int y0 = scan_align(r->y, r->y + r->h - 1, TB_IPE_ROWS,
					    jj, 1);
			for (int y = y0; y < r->y + r->h; y += TB_IPE_ROWS)
				for (int x = x0; x < r->x + r->w;
				     x += TB_IPE_COLS) {
					bool w = pl_pixel(&e->pl, x, y,
							  pixel(j, x, y), 0, 0);
					pce_account_pixel(e, x, y, true, w);
				}
		}
}

/* The DATA operands' pixels move over the S_bus and through the IOP of
 * their scan line: charged as the destination rows they feed. */
static void account_data(struct tb_exec *e)
{
	const tb_rect *r = &e->in->u.composite.rect;
	const struct tb_cmp_operand *o[2] = { &e->in->u.composite.src,
					      &e->in->u.composite.mask };
	for (int k = 0; k < 2; k++) {
		if (o[k]->kind != TB_CMP_DATA || r->w == 0 || r->h == 0)
			continue;
		uint64_t row = composite_row_bytes(o[k]->fmt, r->w);
		iop_rows(e->b, r->y, r->h, (row + 3) / 4);
		e->b->stats.dma_bytes_in += row * (uint64_t)r->h;
	}
}

void composite_run(struct tb_exec *e)
{
	const struct tb_instr *in = e->in;
	struct job j = {
		.e = e,
		.r = &in->u.composite.rect,
		.op = in->flags,
		.x8 = in->u.composite.dfmt == TB_CFMT_X8R8G8B8,
		.has_mask = in->u.composite.mask.kind != TB_CMP_NONE,
		.ca = in->u.composite.ca,
	};
	account_data(e);
	opnd_init(e, &in->u.composite.src, &j.src);
	opnd_init(e, &in->u.composite.mask, &j.mask);
	if (e->b->impl == &tb_render_ref)
		run_ref(&j);
	else
		run_fast(&j);
	free(j.src.px);
	free(j.mask.px);
}

/*
 * TITAN-3D's packet checker (issue 8): every packet a client submits is
 * checked and rewritten before the board sees it, so that a context draws
 * only inside its window and only into its own quadrants. Per packet:
 * opcode and length; coordinates (and the constant terms of edge and
 * attribute functions) moved from window to screen space; bounding boxes,
 * rectangles, spans and line runs clipped to the window; the quadrant
 * registers mapped from buffer numbers to the context's quadrants; the
 * clip registers forced: CLIP_MODE DST against the window's Id (§4.4) when
 * it has one, else the packet repeated once per clip box, clipped to it.
 * VIDEO packets (the RAMDACs and the display are the server's) and the
 * clip, Id and tag registers are refused. The board checks the rest
 * (ranges, data references) as it does for any submitter.
 *
 * Approximates: a real Stardent host library ran the clip test itself;
 * here the server does it, since it cannot trust the client.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "titan/board.h"
#include "titan3d_reloc.h"

#define LINE_MAX_COUNT 65536u /* longer than any line inside a quadrant */
#define LINFN_BOUND_AB (INT64_C(1) << 50) /* the board's bounds, docs/isa.md */
#define LINFN_BOUND_C (INT64_C(1) << 61)

void t3d_regs_init(t3d_regs *r)
{
	memset(r, 0, sizeof(*r));
	r->planemask = 0xffffffffu;
	r->rop = TB_ROP_COPY;
	r->zfunc = TB_Z_ALWAYS;
	r->write_en = TB_WE_DATA;
	r->clear_z = 0xffffffffu;
	r->buf[0] = r->buf[1] = TITAN3D_BUFFER_WINDOW;
	r->buf[2] = TITAN3D_BUFFER_Z;
	r->buf[3] = TITAN3D_BUFFER_BUILDUP;
	r->buf[4] = TITAN3D_BUFFER_BUILDUP2;
}

/* The quadrant registers, in t3d_regs.buf order. */
static const enum tb_reg quad_regs[5] = {
	TB_REG_DST_QUAD, TB_REG_SRC_QUAD, TB_REG_Z_QUAD, TB_REG_BUILDUP_QUAD,
	TB_REG_BUILDUP2_QUAD
};
static const char *const quad_reg_names[5] = {
	"DST_QUAD", "SRC_QUAD", "Z_QUAD", "BUILDUP_QUAD", "BUILDUP2_QUAD"
};

static int quad_reg_index(uint32_t reg)
{
	for (int k = 0; k < 5; k++)
		if (quad_regs[k] == reg)
			return k;
	return -1;
}

void t3d_reloc_init(t3d_reloc *r)
{
	memset(r, 0, sizeof(*r));
	tb_cmdbuf_init(&r->out);
}

void t3d_reloc_fini(t3d_reloc *r)
{
	tb_cmdbuf_fini(&r->out);
	free(r->src_offset);
	free(r->reads);
	memset(r, 0, sizeof(*r));
}

uint32_t t3d_reloc_client_offset(const t3d_reloc *r, uint32_t out_index)
{
	return out_index < r->nout ? r->src_offset[out_index] : r->err_offset;
}

/* ---- the walk's state ---- */

typedef struct walk {
	t3d_reloc *r;
	const t3d_target *t;
	t3d_regs *regs;
	const uint32_t *p; /* the packet */
	uint32_t len, offset;
	bool ok;
	uint8_t *swapped; /* per data word: already in host order */
	size_t nwords;
	size_t ndata;     /* the client's bytes (DMA_READ writes only those) */
} walk;

static bool refuse(walk *w, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));

static bool refuse(walk *w, const char *fmt, ...)
{
	va_list ap;
	int n;

	n = snprintf(w->r->err, sizeof(w->r->err),
		     "packet at byte offset %u (%s): ", w->offset,
		     tb_opcode_name(TB_HDR_OP(w->p[0])));
	va_start(ap, fmt);
	if (n > 0 && (size_t)n < sizeof(w->r->err))
		vsnprintf(w->r->err + n, sizeof(w->r->err) - (size_t)n, fmt,
			  ap);
	va_end(ap);
	w->r->err_offset = w->offset;
	w->ok = false;
	return false;
}

/* Records that the next output packet comes from client offset off. */
static void mark(walk *w, uint32_t off)
{
	t3d_reloc *r = w->r;

	if (r->nout == r->out_cap) {
		size_t cap = r->out_cap ? r->out_cap * 2 : 64;
		uint32_t *n = realloc(r->src_offset, cap * sizeof(*n));

		if (!n)
			abort(); /* as tb_cmdbuf does: no half-built buffers */
		r->src_offset = n;
		r->out_cap = cap;
	}
	r->src_offset[r->nout++] = off;
}

static uint32_t *emit(walk *w, uint32_t op, uint32_t flags, uint32_t len)
{
	tb_cmdbuf *cb = &w->r->out;
	uint32_t *p;

	mark(w, w->offset);
	if (cb->ncmd + len > cb->cmd_cap) {
		size_t cap = cb->cmd_cap ? cb->cmd_cap : 256;

		while (cap < cb->ncmd + len)
			cap *= 2;
		p = realloc(cb->cmd, cap * sizeof(*p));
		if (!p)
			abort();
		cb->cmd = p;
		cb->cmd_cap = cap;
	}
	p = cb->cmd + cb->ncmd;
	cb->ncmd += len;
	p[0] = TB_HDR(op, flags, len);
	return p;
}

static void emit_reg(walk *w, enum tb_reg reg, uint32_t value)
{
	uint32_t *p = emit(w, TB_OP_LOAD_REG, 0, 3);

	p[1] = reg;
	p[2] = value;
}

/* ---- where packets may draw ---- */

static int dst_buffer(const walk *w)
{
	return (int)w->regs->buf[0];
}

static bool clipped_by_boxes(const walk *w)
{
	return dst_buffer(w) == TITAN3D_BUFFER_WINDOW && w->t->wid <= 0;
}

static int nclips(const walk *w)
{
	return clipped_by_boxes(w) ? w->t->nboxes : 1;
}

/* Clip rectangle k: a box of the window's clip list, or its extent. */
static t3d_rect clip(const walk *w, int k)
{
	t3d_rect c = w->t->extent;

	if (clipped_by_boxes(w)) {
		const t3d_rect *b = &w->t->boxes[k];

		if (b->x1 > c.x1) c.x1 = b->x1;
		if (b->y1 > c.y1) c.y1 = b->y1;
		if (b->x2 < c.x2) c.x2 = b->x2;
		if (b->y2 < c.y2) c.y2 = b->y2;
	}
	return c;
}

/* The clip registers the destination calls for. */
static void force_clip(walk *w)
{
	bool by_id = dst_buffer(w) == TITAN3D_BUFFER_WINDOW && w->t->wid > 0;

	emit_reg(w, TB_REG_CLIP_MODE, by_id ? TB_CLIP_DST : TB_CLIP_NONE);
	if (by_id)
		emit_reg(w, TB_REG_WINDOW_ID, (uint32_t)w->t->wid);
}

/* x, y, w, h (window space) moved to the screen and clipped to c; false
 * when nothing is left. dx, dy: how far the origin corner moved inward. */
static bool clip_rect(const walk *w, const t3d_rect *c, int32_t x, int32_t y,
		      int32_t wd, int32_t ht, int32_t out[4], int32_t *dx,
		      int32_t *dy)
{
	int64_t x1 = (int64_t)x + w->t->ox, y1 = (int64_t)y + w->t->oy;
	int64_t x2 = x1 + wd, y2 = y1 + ht;
	int64_t cx1 = x1 < c->x1 ? c->x1 : x1, cy1 = y1 < c->y1 ? c->y1 : y1;
	int64_t cx2 = x2 > c->x2 ? c->x2 : x2, cy2 = y2 > c->y2 ? c->y2 : y2;

	if (cx1 >= cx2 || cy1 >= cy2)
		return false;
	out[0] = (int32_t)cx1;
	out[1] = (int32_t)cy1;
	out[2] = (int32_t)(cx2 - cx1);
	out[3] = (int32_t)(cy2 - cy1);
	*dx = (int32_t)(cx1 - x1);
	*dy = (int32_t)(cy1 - y1);
	return true;
}

/* The packet's rectangle (x, y, w, h in words 1-4) clipped to clip k;
 * false when none of it is left there. */
static bool clipped_box(const walk *w, int k, int32_t out[4], int32_t *dx,
			int32_t *dy)
{
	t3d_rect c = clip(w, k);

	return clip_rect(w, &c, (int32_t)w->p[1], (int32_t)w->p[2],
			 (int32_t)w->p[3], (int32_t)w->p[4], out, dx, dy);
}

/* A copy of the packet (words long) with its rectangle replaced by out;
 * the caller then moves what the clip moved. */
static uint32_t *emit_boxed(walk *w, uint32_t words, const int32_t out[4])
{
	uint32_t *q = emit(w, TB_HDR_OP(w->p[0]), TB_HDR_FLAGS(w->p[0]), words);

	memcpy(q + 1, out, 4 * sizeof(*q));
	memcpy(q + 5, w->p + 5, (words - 5) * sizeof(*q));
	return q;
}

static bool need(walk *w, uint32_t words)
{
	if (w->len != words)
		return refuse(w, "length %u, the packet takes %u words", w->len,
			      words);
	return true;
}

static bool check_size(walk *w, int32_t wd, int32_t ht)
{
	if (wd < 0 || ht < 0)
		return refuse(w, "negative size %dx%d", wd, ht);
	return true;
}

/* ---- registers ---- */

static bool buffer_ok(walk *w, uint32_t b, const char *what)
{
	if (b >= TITAN3D_BUFFER_COUNT)
		return refuse(w, "%s buffer %u is not a TITAN-3D buffer", what,
			      b);
	if (w->t->quad[b] < 0)
		return refuse(w, "%s buffer %u was not created with the context",
			      what, b);
	return true;
}

static bool load_reg(walk *w, uint32_t reg, uint32_t v)
{
	t3d_regs *r = w->regs;

	switch (reg) {
	case TB_REG_FG: r->fg = v; break;
	case TB_REG_BG: r->bg = v; break;
	case TB_REG_PLANEMASK: r->planemask = v; break;
	case TB_REG_ROP:
		if (v > TB_ROP_SET)
			return refuse(w, "ROP value %u out of range 0..15", v);
		r->rop = v;
		break;
	case TB_REG_ZFUNC:
		if (v >= TB_Z_COUNT)
			return refuse(w, "ZFUNC value %u out of range", v);
		r->zfunc = v;
		break;
	case TB_REG_WRITE_EN:
		if (v & ~(TB_WE_DATA | TB_WE_Z))
			return refuse(w, "WRITE_EN 0x%x: a client writes data and z, the tag plane is the server's",
				      v);
		r->write_en = v;
		break;
	case TB_REG_CLEAR_Z: r->clear_z = v; break;
	case TB_REG_DST_QUAD:
	case TB_REG_SRC_QUAD:
	case TB_REG_Z_QUAD:
	case TB_REG_BUILDUP_QUAD:
	case TB_REG_BUILDUP2_QUAD: {
		int k = quad_reg_index(reg);

		if (!buffer_ok(w, v, quad_reg_names[k]))
			return false;
		if (k == 2 && v != TITAN3D_BUFFER_Z)
			return refuse(w, "Z_QUAD must be the Z buffer (%u)",
				      TITAN3D_BUFFER_Z);
		/* the Z buffer is shared: it is written only through the
		 * window's clip, as Z_QUAD */
		if (k != 2 && k != 1 && v == TITAN3D_BUFFER_Z)
			return refuse(w, "the Z buffer is written through Z_QUAD only");
		r->buf[k] = v;
		break;
	}
	case TB_REG_CLIP_MODE:
	case TB_REG_WINDOW_ID:
	case TB_REG_SRC_ID:
	case TB_REG_TAG:
		return refuse(w, "register %u is set by the server (window clipping, §4.4)",
			      reg);
	default:
		return refuse(w, "register %u is not available to TITAN-3D 1.0 clients",
			      reg);
	}
	return true;
}

/* Every register of the client's state, as the board needs it now. */
static void emit_state(walk *w)
{
	const t3d_regs *r = w->regs;

	emit_reg(w, TB_REG_FG, r->fg);
	emit_reg(w, TB_REG_BG, r->bg);
	emit_reg(w, TB_REG_PLANEMASK, r->planemask);
	emit_reg(w, TB_REG_ROP, r->rop);
	emit_reg(w, TB_REG_ZFUNC, r->zfunc);
	emit_reg(w, TB_REG_WRITE_EN, r->write_en);
	emit_reg(w, TB_REG_CLEAR_Z, r->clear_z);
	for (int k = 0; k < 5; k++)
		if (w->t->quad[r->buf[k]] >= 0)
			emit_reg(w, quad_regs[k],
				 (uint32_t)w->t->quad[r->buf[k]]);
	force_clip(w);
}

static bool op_load_reg(walk *w)
{
	uint32_t n;
	int old_dst = dst_buffer(w);

	if (w->len < 1 || (w->len - 1) % 2 != 0)
		return refuse(w, "length %u: LOAD_REG takes 1 + 2n words",
			      w->len);
	n = (w->len - 1) / 2;
	for (uint32_t i = 0; i < n; i++)
		if (!load_reg(w, w->p[1 + 2 * i], w->p[2 + 2 * i]))
			return false;
	/* the client's pairs, translated: buffer numbers become quadrants */
	for (uint32_t i = 0; i < n; i++) {
		uint32_t reg = w->p[1 + 2 * i], v = w->p[2 + 2 * i];

		if (quad_reg_index(reg) >= 0)
			v = (uint32_t)w->t->quad[v];
		emit_reg(w, (enum tb_reg)reg, v);
	}
	if (dst_buffer(w) != old_dst)
		force_clip(w);
	return true;
}

/* Whether the registers ask for a buffer the context lacks. */
static bool depth_ok(walk *w, bool uses_z)
{
	if (uses_z && w->t->quad[TITAN3D_BUFFER_Z] < 0)
		return refuse(w, "depth test or depth write without a Z buffer");
	return true;
}

/* ---- rectangles ---- */

static bool op_rect(walk *w, uint32_t words)
{
	const uint32_t *p = w->p;
	int32_t out[4], dx, dy;
	uint32_t op = TB_HDR_OP(p[0]), flags = TB_HDR_FLAGS(p[0]);

	if (!need(w, words) || !check_size(w, (int32_t)p[3], (int32_t)p[4]))
		return false;
	if (op == TB_OP_CLEAR && (flags & TB_CLEAR_DEPTH) &&
	    !depth_ok(w, true))
		return false;
	for (int k = 0; k < nclips(w); k++) {
		uint32_t *q;

		if (!clipped_box(w, k, out, &dx, &dy))
			continue;
		q = emit_boxed(w, words, out);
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

static bool op_spans(walk *w)
{
	const uint32_t *p = w->p;
	uint32_t n;

	if (w->len < 2)
		return refuse(w, "length %u: SPANS takes 2 + 3n words", w->len);
	n = p[1];
	if (n > (w->len - 2) / 3 || w->len != 2 + 3 * n)
		return refuse(w, "length %u does not hold %u spans", w->len, n);
	for (int k = 0; k < nclips(w); k++) {
		t3d_rect c = clip(w, k);
		uint32_t kept = 0, *q = NULL;
		size_t at = w->r->out.ncmd;

		for (uint32_t i = 0; i < n; i++) {
			int32_t out[4], dx, dy;

			if ((int32_t)p[4 + 3 * i] < 0)
				return refuse(w, "span %u: negative width", i);
			if (!clip_rect(w, &c, (int32_t)p[2 + 3 * i],
				       (int32_t)p[3 + 3 * i],
				       (int32_t)p[4 + 3 * i], 1, out, &dx, &dy))
				continue;
			if (!q) {
				q = emit(w, TB_OP_SPANS, 0, 2 + 3 * n);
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

static bool op_line(walk *w)
{
	const uint32_t *p = w->p;
	uint32_t flags = TB_HDR_FLAGS(p[0]);
	int sx = flags & TB_LINE_XNEG ? -1 : 1, sy = flags & TB_LINE_YNEG ? -1 : 1;
	bool ymajor = flags & TB_LINE_YMAJOR, zero = flags & TB_LINE_STEP_ON_ZERO;
	int32_t A = (int32_t)p[4], B = (int32_t)p[5];
	uint32_t count = p[3];

	if (!need(w, TB_LINE_WORDS))
		return false;
	if (flags & ~(TB_LINE_XNEG | TB_LINE_YNEG | TB_LINE_YMAJOR |
		      TB_LINE_STEP_ON_ZERO))
		return refuse(w, "unknown flags 0x%x", flags);
	if (count > LINE_MAX_COUNT)
		return refuse(w, "count %u exceeds %u", count, LINE_MAX_COUNT);
	for (int k = 0; k < nclips(w); k++) {
		t3d_rect c = clip(w, k);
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
				return refuse(w, "edge function overflows 32 bits at pixel %u",
					      i + 1);
		}
		if (run) {
			uint32_t *q = emit(w, TB_OP_LINE, flags, TB_LINE_WORDS);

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

/* ---- polygons: bounding box clipped, functions moved ---- */

static int64_t get64(const uint32_t *q)
{
	return (int64_t)((uint64_t)q[0] | (uint64_t)q[1] << 32);
}

static void put64(uint32_t *q, int64_t v)
{
	q[0] = (uint32_t)(uint64_t)v;
	q[1] = (uint32_t)((uint64_t)v >> 32);
}

/* f(X - ox, Y - oy) = A X + B Y + (C - A ox - B oy) */
static bool move_linfn(walk *w, const uint32_t *in, uint32_t *out, int k)
{
	int64_t A = get64(in), B = get64(in + 2), C = get64(in + 4);

	if (A > LINFN_BOUND_AB || A < -LINFN_BOUND_AB ||
	    B > LINFN_BOUND_AB || B < -LINFN_BOUND_AB ||
	    C > LINFN_BOUND_C || C < -LINFN_BOUND_C)
		return refuse(w, "linear function %d out of range", k);
	put64(out, A);
	put64(out + 2, B);
	put64(out + 4, C - A * w->t->ox - B * w->t->oy);
	return true;
}

static bool op_polygon(walk *w, int nedges)
{
	const uint32_t *p = w->p;
	uint32_t flags = TB_HDR_FLAGS(p[0]);
	bool ext = flags & TB_POLY_EXT;
	uint32_t words = ext ? TB_POLY_EXT_WORDS(nedges) : TB_POLY_WORDS(nedges);
	uint32_t fn0 = ext ? 6 : 5, nfn = (uint32_t)nedges + (ext ? 5 : 4);
	uint32_t moved[(4 + 5) * TB_LINFN_WORDS];
	bool uses_z = w->regs->zfunc != TB_Z_ALWAYS ||
		(w->regs->write_en & TB_WE_Z);

	if (!need(w, words) || !check_size(w, (int32_t)p[3], (int32_t)p[4]) ||
	    !depth_ok(w, uses_z))
		return false;
	for (uint32_t f = 0; f < nfn; f++)
		if (!move_linfn(w, p + fn0 + f * TB_LINFN_WORDS,
				moved + f * TB_LINFN_WORDS, (int)f))
			return false;
	for (int k = 0; k < nclips(w); k++) {
		int32_t out[4], dx, dy;
		uint32_t *q;

		if (!clipped_box(w, k, out, &dx, &dy))
			continue;
		q = emit_boxed(w, words, out);
		memcpy(q + fn0, moved, nfn * TB_LINFN_WORDS * sizeof(*q));
	}
	return true;
}

/* ---- bitmaps and DMA ---- */

static void swap_words(walk *w, uint64_t off, uint64_t bytes)
{
	uint8_t *d = w->r->out.data;

	if (!w->t->swapped)
		return;
	for (uint64_t i = off / 4; i < (off + bytes + 3) / 4 && i < w->nwords;
	     i++) {
		if (w->swapped[i])
			continue;
		w->swapped[i] = 1;
		uint32_t v;

		memcpy(&v, d + i * 4, 4);
		v = __builtin_bswap32(v);
		memcpy(d + i * 4, &v, 4);
	}
}

static bool op_bitmap(walk *w)
{
	const uint32_t *p = w->p;

	if (!need(w, TB_BITMAP_WORDS) ||
	    !check_size(w, (int32_t)p[3], (int32_t)p[4]))
		return false;
	for (int k = 0; k < nclips(w); k++) {
		int32_t out[4], dx, dy;
		uint32_t *q;

		if (!clipped_box(w, k, out, &dx, &dy))
			continue;
		q = emit_boxed(w, TB_BITMAP_WORDS, out);
		q[5] = p[5] + (uint32_t)dy * p[6];
		q[7] = p[7] + (uint32_t)dx;
	}
	return true;
}

/* Bytes per pixel of the rectangle formats, 0 for packed 1-bit. */
static uint32_t dma_bpp(uint32_t fmt)
{
	switch (fmt) {
	case TB_DMA_2D_UNPACKED: return 4;
	case TB_DMA_2D_PACKED8: return 1;
	case TB_DMA_3D_VIRTUAL: return 8;
	default: return 0;
	}
}

static void record_read(walk *w, uint32_t off, uint32_t bytes)
{
	t3d_reloc *r = w->r;

	if (r->nreads == r->reads_cap) {
		size_t cap = r->reads_cap ? r->reads_cap * 2 : 16;
		t3d_span *n = realloc(r->reads, cap * sizeof(*n));

		if (!n)
			abort();
		r->reads = n;
		r->reads_cap = cap;
	}
	r->reads[r->nreads++] = (t3d_span){ off, bytes };
}

static bool op_dma_physical(walk *w)
{
	const uint32_t *p = w->p;
	uint32_t n = p[3], stride = p[6] ? p[6] : 12;
	uint64_t end;

	if (p[4] != 1)
		return refuse(w, "3D physical DMA takes h = 1, not %u", p[4]);
	if (stride < 12)
		return refuse(w, "3D physical stride %u below 12", stride);
	end = (uint64_t)p[5] + (n ? (uint64_t)(n - 1) * stride + 12 : 0);
	if (end > w->nwords * 4)
		return refuse(w, "%u points at offset %u lie past the %zu-byte data buffer",
			      n, p[5], w->nwords * 4);
	for (uint32_t i = 0; i < n; i++)
		swap_words(w, (uint64_t)p[5] + (uint64_t)i * stride, 12);
	for (int k = 0; k < nclips(w); k++) {
		t3d_rect c = clip(w, k);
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
			uint32_t *q = emit(w, TB_OP_DMA_WRITE,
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

static bool op_dma(walk *w)
{
	const uint32_t *p = w->p;
	uint32_t op = TB_HDR_OP(p[0]), fmt = TB_HDR_FLAGS(p[0]);
	uint32_t bpp = dma_bpp(fmt), stride = p[6];
	bool read = op == TB_OP_DMA_READ;

	if (!need(w, TB_DMA_WORDS))
		return false;
	if (fmt >= TB_DMA_FORMAT_COUNT)
		return refuse(w, "unknown DMA format %u", fmt);
	if (read && !w->t->allow_dma_read)
		return refuse(w, "DMA_READ needs a shared-memory buffer (SubmitShm) to read into; use ReadPixels");
	if (read && w->t->swapped)
		return refuse(w, "DMA_READ for a client of the other byte order; use ReadPixels");
	if ((fmt == TB_DMA_3D_VIRTUAL || fmt == TB_DMA_3D_PHYSICAL) &&
	    !depth_ok(w, true))
		return false;
	if (fmt == TB_DMA_3D_PHYSICAL) {
		if (read)
			return refuse(w, "3D physical DMA_READ is not carried by TITAN-3D 1.0");
		return op_dma_physical(w);
	}
	if (!check_size(w, (int32_t)p[3], (int32_t)p[4]))
		return false;
	for (int k = 0; k < nclips(w); k++) {
		int32_t out[4], dx, dy;
		uint32_t *q, rowbytes;

		if (!clipped_box(w, k, out, &dx, &dy))
			continue;
		if (fmt == TB_DMA_2D_PACKED1 && !read && dx % 8 != 0) {
			/* a column cut inside a byte: the same pixels as an
			 * opaque bitmap, which has a bit offset */
			q = emit(w, TB_OP_BITMAP, TB_BITMAP_OPAQUE,
				 TB_BITMAP_WORDS);
			memcpy(q + 1, out, sizeof(out));
			q[5] = p[5] + (uint32_t)dy * stride;
			q[6] = stride;
			q[7] = (uint32_t)dx;
			continue;
		}
		q = emit_boxed(w, TB_DMA_WORDS, out);
		q[5] = p[5] + (uint32_t)dy * stride +
			(bpp ? (uint32_t)dx * bpp : (uint32_t)dx / 8);
		q[6] = stride;
		rowbytes = bpp ? (uint32_t)out[2] * bpp
			: ((uint32_t)out[2] + 7) / 8;
		for (int32_t row = 0; row < out[3]; row++) {
			uint64_t at = (uint64_t)q[5] + (uint64_t)row * stride;

			if (read && at + rowbytes > w->ndata)
				return refuse(w, "DMA_READ row %d at offset %llu runs past the %zu-byte data buffer",
					      row, (unsigned long long)at,
					      w->ndata);
			if (read)
				record_read(w, (uint32_t)at, rowbytes);
			else if (bpp >= 4)
				swap_words(w, at, rowbytes);
		}
	}
	return true;
}

static bool op_copy(walk *w)
{
	const uint32_t *p = w->p;
	int32_t out[4], dx, dy;

	if (!need(w, TB_COPY_WORDS) ||
	    !check_size(w, (int32_t)p[5], (int32_t)p[6]))
		return false;
	for (int k = 0; k < nclips(w); k++) {
		t3d_rect c = clip(w, k);
		int64_t sx, sy;
		uint32_t *q;

		if (!clip_rect(w, &c, (int32_t)p[3], (int32_t)p[4],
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
		q = emit(w, TB_OP_COPY_AREA, 0, TB_COPY_WORDS);
		q[1] = (uint32_t)sx;
		q[2] = (uint32_t)sy;
		memcpy(q + 3, out, sizeof(out));
	}
	return true;
}

static bool op_fence(walk *w)
{
	uint32_t *q;

	if (!need(w, TB_FENCE_WORDS))
		return false;
	q = emit(w, TB_OP_FENCE, 0, TB_FENCE_WORDS);
	q[1] = w->p[1];
	return true;
}

/* ---- ISA 2 ---- */

/*
 * COMPACT segments: the box as x | y << 16 (window-relative, int16 each
 * from TITAN-3D clients) and w | h << 16, six int32 functions relative to
 * the box's corner (a clip that moves the corner by dx, dy adds
 * A dx + B dy to C), z an absolute int64 function.
 */
static bool op_polyline_compact(walk *w)
{
	const uint32_t *p = w->p;
	uint32_t flags = TB_HDR_FLAGS(p[0]), n = w->len >= 4 ? p[1] : 0;

	if (w->len < 4 || n > (w->len - 4) / TB_POLYLINE_CSEG_WORDS ||
	    w->len != TB_POLYLINE_CWORDS(n))
		return refuse(w, "length %u: a COMPACT POLYLINE of %u segments takes %u words",
			      w->len, n, 4 + n * TB_POLYLINE_CSEG_WORDS);
	for (int k = 0; k < nclips(w); k++) {
		t3d_rect c = clip(w, k);
		uint32_t kept = 0, *q = NULL;
		size_t at = 0;

		for (uint32_t i = 0; i < n; i++) {
			const uint32_t *seg = p + 4 + i * TB_POLYLINE_CSEG_WORDS;
			int32_t out[4], dx, dy;
			uint32_t *o, zfn[TB_LINFN_WORDS];

			if (!clip_rect(w, &c, (int16_t)(seg[0] & 0xffff),
				       (int16_t)(seg[0] >> 16),
				       (int32_t)(seg[1] & 0xffff),
				       (int32_t)(seg[1] >> 16), out, &dx, &dy))
				continue;
			if (!move_linfn(w, seg + 2 + 18, zfn, 6))
				return false;
			if (!q) {
				q = emit(w, TB_OP_POLYLINE, flags, w->len);
				at = (size_t)(q - w->r->out.cmd);
				q[2] = p[2];
				q[3] = p[3];
			}
			q = w->r->out.cmd + at;
			o = q + 4 + kept * TB_POLYLINE_CSEG_WORDS;
			o[0] = (uint32_t)out[0] | (uint32_t)out[1] << 16;
			o[1] = (uint32_t)out[2] | (uint32_t)out[3] << 16;
			for (int f = 0; f < 6; f++) {
				int64_t A = (int32_t)seg[2 + 3 * f];
				int64_t B = (int32_t)seg[3 + 3 * f];
				int64_t C = (int32_t)seg[4 + 3 * f] + A * dx +
					B * dy;

				if (C > INT32_MAX || C < INT32_MIN)
					return refuse(w, "segment %u: function %d overflows 32 bits when clipped",
						      i, f);
				o[2 + 3 * f] = (uint32_t)A;
				o[3 + 3 * f] = (uint32_t)B;
				o[4 + 3 * f] = (uint32_t)(int32_t)C;
			}
			memcpy(o + 2 + 18, zfn, sizeof(zfn));
			kept++;
		}
		if (q) {
			q[0] = TB_HDR(TB_OP_POLYLINE, flags,
				      TB_POLYLINE_CWORDS(kept));
			q[1] = kept;
			w->r->out.ncmd = at + TB_POLYLINE_CWORDS(kept);
		}
	}
	return true;
}

static bool op_polyline(walk *w)
{
	const uint32_t *p = w->p;
	uint32_t flags = TB_HDR_FLAGS(p[0]), n, *moved;
	bool uses_z = w->regs->zfunc != TB_Z_ALWAYS ||
		(w->regs->write_en & TB_WE_Z);

	if (!depth_ok(w, uses_z))
		return false;
	if (flags & TB_POLYLINE_COMPACT)
		return op_polyline_compact(w);
	if (w->len < 4)
		return refuse(w, "length %u: POLYLINE takes 4 + 46n words",
			      w->len);
	n = p[1];
	if (n > (w->len - 4) / TB_POLYLINE_SEG_WORDS ||
	    w->len != TB_POLYLINE_WORDS(n))
		return refuse(w, "length %u does not hold %u segments", w->len,
			      n);
	moved = malloc(((size_t)n + 1) * 7 * TB_LINFN_WORDS * sizeof(*moved));
	if (!moved)
		abort();
	for (uint32_t i = 0; i < n; i++) {
		const uint32_t *seg = p + 4 + i * TB_POLYLINE_SEG_WORDS;

		if (!check_size(w, (int32_t)seg[2], (int32_t)seg[3]))
			break;
		for (int f = 0; f < 7; f++)
			if (!move_linfn(w, seg + 4 + f * TB_LINFN_WORDS,
					moved + (i * 7 + f) * TB_LINFN_WORDS, f))
				break;
		if (!w->ok)
			break;
	}
	for (int k = 0; w->ok && k < nclips(w); k++) {
		t3d_rect c = clip(w, k);
		uint32_t kept = 0, *q = NULL;
		size_t at = 0;

		for (uint32_t i = 0; i < n; i++) {
			const uint32_t *seg = p + 4 + i * TB_POLYLINE_SEG_WORDS;
			int32_t out[4], dx, dy;
			uint32_t *o;

			if (!clip_rect(w, &c, (int32_t)seg[0], (int32_t)seg[1],
				       (int32_t)seg[2], (int32_t)seg[3], out,
				       &dx, &dy))
				continue;
			if (!q) {
				q = emit(w, TB_OP_POLYLINE, flags, w->len);
				at = (size_t)(q - w->r->out.cmd);
				q[2] = p[2];
				q[3] = p[3];
			}
			q = w->r->out.cmd + at;
			o = q + 4 + kept * TB_POLYLINE_SEG_WORDS;
			memcpy(o, out, sizeof(out));
			memcpy(o + 4, moved + i * 7 * TB_LINFN_WORDS,
			       7 * TB_LINFN_WORDS * sizeof(*o));
			kept++;
		}
		if (q) {
			q[0] = TB_HDR(TB_OP_POLYLINE, flags,
				      TB_POLYLINE_WORDS(kept));
			q[1] = kept;
			w->r->out.ncmd = at + TB_POLYLINE_WORDS(kept);
		}
	}
	free(moved);
	return w->ok;
}

/*
 * A sphere's s function is written against the x^2 + y^2 table at the
 * client's (window) coordinates; the table holds X^2 + Y^2 of quadrant
 * addresses, X = x + ox: x^2 + y^2 = Q - 2 ox X - 2 oy Y + ox^2 + oy^2, so
 * s gains k (2 ox X + 2 oy Y - ox^2 - oy^2) >> 16. Exact for integer k;
 * for a fractional k the split rounds differently from the IPEs' product
 * by at most one unit of h^2 (2^-24 of the radius squared).
 */
static bool op_sphere(walk *w)
{
	const uint32_t *p = w->p;
	static const int fns[4] = { 7, 13, 20, 27 }; /* s, zc, nl, nh */
	uint32_t moved[4][TB_LINFN_WORDS];
	uint64_t k;
	__int128 ox = w->t->ox, oy = w->t->oy;
	int64_t sa, sb, sc;
	bool uses_z = w->regs->zfunc != TB_Z_ALWAYS ||
		(w->regs->write_en & TB_WE_Z);

	if (!need(w, TB_SPHERE_WORDS) ||
	    !check_size(w, (int32_t)p[3], (int32_t)p[4]) || !depth_ok(w, uses_z))
		return false;
	for (int f = 0; f < 4; f++)
		if (!move_linfn(w, p + fns[f], moved[f], f))
			return false;
	k = (uint64_t)p[5] | (uint64_t)p[6] << 32;
	if (k > (UINT64_C(1) << 48))
		return refuse(w, "sphere scale k out of range");
	sa = get64(moved[0]) + (int64_t)(((__int128)k * 2 * ox) >> 16);
	sb = get64(moved[0] + 2) + (int64_t)(((__int128)k * 2 * oy) >> 16);
	sc = get64(moved[0] + 4) -
		(int64_t)(((__int128)k * (ox * ox + oy * oy)) >> 16);
	put64(moved[0], sa);
	put64(moved[0] + 2, sb);
	put64(moved[0] + 4, sc);
	for (int c = 0; c < nclips(w); c++) {
		int32_t out[4], dx, dy;
		uint32_t *q;

		if (!clipped_box(w, c, out, &dx, &dy))
			continue;
		q = emit_boxed(w, TB_SPHERE_WORDS, out);
		for (int f = 0; f < 4; f++)
			memcpy(q + fns[f], moved[f], sizeof(moved[f]));
	}
	return true;
}

static bool op_compute(walk *w)
{
	const uint32_t *p = w->p;
	uint32_t src = p[5];

	if (!need(w, TB_COMPUTE_WORDS) ||
	    !check_size(w, (int32_t)p[3], (int32_t)p[4]))
		return false;
	if (src >= TB_SRC_COUNT)
		return refuse(w, "unknown source %u", src);
	for (int k = 0; k < nclips(w); k++) {
		int32_t out[4], dx, dy;
		uint32_t *q;

		if (!clipped_box(w, k, out, &dx, &dy))
			continue;
		q = emit_boxed(w, TB_COMPUTE_WORDS, out);
		if (src == TB_SRC_QUAD) {
			q[6] = (uint32_t)((int32_t)p[6] + w->t->ox + dx);
			q[7] = (uint32_t)((int32_t)p[7] + w->t->oy + dy);
		} else if (src == TB_SRC_DATA) {
			q[6] = p[6] + (uint32_t)dy * p[7] + (uint32_t)dx * 4;
			for (int32_t row = 0; row < out[3]; row++)
				swap_words(w, (uint64_t)q[6] +
					   (uint64_t)row * p[7],
					   (uint64_t)out[2] * 4);
		}
	}
	return true;
}

/* Entries a table kind takes (isa.h, enum tb_table_kind): what a
 * TABLE_LOAD reads from the data buffer. */
static uint32_t table_entries(uint32_t kind, uint32_t slot)
{
	if (kind >= TB_TABLE_KIND_COUNT)
		return 0;
	switch (kind) {
	case TB_TABLE_XY2: return 0; /* computed by the IPEs */
	case TB_TABLE_DEPTHCUE:
	case TB_TABLE_LOOKUP2D: return 65536;
	case TB_TABLE_PATTERN: return 32 * 32;
	case TB_TABLE_TEXTURE: return slot == 0 ? 256 * 256 : 64 * 64;
	default: return 4096;
	}
}

size_t t3d_table_bytes(uint32_t kind, uint32_t slot)
{
	return (size_t)table_entries(kind, slot) * 4;
}

static bool op_table_load(walk *w)
{
	const uint32_t *p = w->p;
	uint32_t kind = TB_HDR_FLAGS(p[0]), b = p[2], *q;
	uint64_t bytes;

	if (!need(w, TB_TABLE_LOAD_WORDS))
		return false;
	if (kind >= TB_TABLE_KIND_COUNT)
		return refuse(w, "unknown table kind %u", kind);
	if (b != TITAN3D_BUFFER_TABLE && b != TITAN3D_BUFFER_TABLE2 &&
	    b != TITAN3D_BUFFER_TEXTURE)
		return refuse(w, "tables go into the TABLE, TABLE2 or TEXTURE buffer, not buffer %u",
			      b);
	if (!buffer_ok(w, b, "TABLE_LOAD"))
		return false;
	bytes = (uint64_t)table_entries(kind, p[1]) * 4;
	if (bytes && (uint64_t)p[5] + bytes > w->nwords * 4)
		return refuse(w, "the table's %llu bytes at offset %u lie past the %zu-byte data buffer",
			      (unsigned long long)bytes, p[5], w->nwords * 4);
	swap_words(w, p[5], bytes);
	q = emit(w, TB_OP_TABLE_LOAD, kind, TB_TABLE_LOAD_WORDS);
	q[1] = p[1];
	q[2] = (uint32_t)w->t->quad[b];
	q[3] = p[3];
	q[4] = p[4];
	q[5] = p[5];
	w->r->tables_loaded = true;
	return true;
}

static bool one_packet(walk *w)
{
	uint32_t op = TB_HDR_OP(w->p[0]);

	switch (op) {
	case TB_OP_NOP: return true;
	case TB_OP_LOAD_REG: return op_load_reg(w);
	case TB_OP_FILL_RECT: return op_rect(w, 5);
	case TB_OP_CLEAR: return op_rect(w, TB_CLEAR_WORDS);
	case TB_OP_PATTERN: return op_rect(w, TB_PATTERN_WORDS);
	case TB_OP_SPANS: return op_spans(w);
	case TB_OP_LINE: return op_line(w);
	case TB_OP_TRIANGLE: return op_polygon(w, 3);
	case TB_OP_QUAD: return op_polygon(w, 4);
	case TB_OP_BITMAP: return op_bitmap(w);
	case TB_OP_COPY_AREA: return op_copy(w);
	case TB_OP_DMA_WRITE:
	case TB_OP_DMA_READ: return op_dma(w);
	case TB_OP_FENCE: return op_fence(w);
	case TB_OP_POLYLINE: return op_polyline(w);
	case TB_OP_SPHERE: return op_sphere(w);
	case TB_OP_COMPUTE: return op_compute(w);
	case TB_OP_TABLE_LOAD: return op_table_load(w);
	case TB_OP_VIDEO:
		return refuse(w, "the RAMDACs and the display are the server's");
	default:
		if (op < TB_OP_COUNT)
			return refuse(w, "%s is not carried by TITAN-3D 1.0",
				      tb_opcode_name(op));
		return refuse(w, "unknown opcode 0x%x", op);
	}
}

bool t3d_reloc_run(t3d_reloc *r, const t3d_target *t, t3d_regs *regs,
		   const uint32_t *cmd, size_t ncmd, const void *data,
		   size_t ndata)
{
	walk w = { .r = r, .t = t, .regs = regs, .ok = true };
	t3d_regs accepted;
	static const uint32_t prelude = TB_HDR(TB_OP_NOP, 0, 1);
	size_t at = 0;

	tb_cmdbuf_reset(&r->out);
	r->nout = 0;
	r->nreads = 0;
	r->tables_loaded = false;
	r->err[0] = '\0';
	w.nwords = (ndata + 3) / 4;
	w.ndata = ndata;
	if (ndata) {
		void *where;

		tb_data_alloc(&r->out, w.nwords * 4, &where);
		memset(where, 0, w.nwords * 4);
		memcpy(where, data, ndata);
	}
	w.swapped = t->swapped ? calloc(w.nwords ? w.nwords : 1, 1) : NULL;
	if (t->swapped && !w.swapped)
		abort();
	/* the client's registers and the forced clip, before its packets */
	w.p = &prelude;
	w.offset = 0;
	emit_state(&w);
	accepted = *regs;
	while (at < ncmd) {
		uint32_t len = TB_HDR_LEN(cmd[at]);

		w.p = cmd + at;
		w.offset = (uint32_t)(at * 4);
		if (len == 0) {
			refuse(&w, "length 0");
			break;
		}
		if (len > ncmd - at) {
			refuse(&w, "length %u runs past the %zu-word buffer",
			       len, ncmd);
			break;
		}
		w.len = len;
		if (!one_packet(&w)) {
			*regs = accepted;
			break;
		}
		accepted = *regs;
		at += len;
	}
	free(w.swapped);
	return w.ok;
}

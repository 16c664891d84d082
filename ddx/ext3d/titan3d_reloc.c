/*
 * TITAN-3D's packet checker (issue 8), its core: the walk over a client's
 * buffer, the clip rectangles, the registers and the dispatch; the packet
 * families are checked in titan3d_reloc_2d.c and titan3d_reloc_3d.c. every packet a client submits is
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
#include "titan3d_reloc_walk.h"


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

bool reloc_refuse(walk *w, const char *fmt, ...)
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
static void reloc_mark(walk *w, uint32_t off)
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

uint32_t *reloc_emit(walk *w, uint32_t op, uint32_t flags, uint32_t len)
{
	tb_cmdbuf *cb = &w->r->out;
	uint32_t *p;

	reloc_mark(w, w->offset);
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

static void reloc_emit_reg(walk *w, enum tb_reg reg, uint32_t value)
{
	uint32_t *p = reloc_emit(w, TB_OP_LOAD_REG, 0, 3);

	p[1] = reg;
	p[2] = value;
}

/* ---- where packets may draw ---- */

static int reloc_dst_buffer(const walk *w)
{
	return (int)w->regs->buf[0];
}

/* Per clip box: a window without an Id of its own, and drawing into a
 * context's own buffer that writes the shared Z buffer (the screen's,
 * under other windows too; the window-Id clip tests the destination's
 * tags only), e.g. CSG's union into the buildup area (§4.10) or the back
 * buffer with the depth test. */
static bool reloc_clipped_by_boxes(const walk *w)
{
	if (reloc_dst_buffer(w) == TITAN3D_BUFFER_WINDOW)
		return w->t->wid <= 0;
	return w->regs->buf[2] == TITAN3D_BUFFER_Z &&
	       (w->regs->write_en & TB_WE_Z);
}

int reloc_nclips(const walk *w)
{
	return reloc_clipped_by_boxes(w) ? w->t->nboxes : 1;
}

/* Clip rectangle k: a box of the window's clip list, or its extent. */
t3d_rect reloc_clip(const walk *w, int k)
{
	t3d_rect c = w->t->extent;

	if (reloc_clipped_by_boxes(w)) {
		const t3d_rect *b = &w->t->boxes[k];

		if (b->x1 > c.x1) c.x1 = b->x1;
		if (b->y1 > c.y1) c.y1 = b->y1;
		if (b->x2 < c.x2) c.x2 = b->x2;
		if (b->y2 < c.y2) c.y2 = b->y2;
	}
	return c;
}

bool reloc_by_id(const walk *w)
{
	return reloc_dst_buffer(w) == TITAN3D_BUFFER_WINDOW && w->t->wid > 0;
}

/* The clip registers the destination calls for. */
static void reloc_force_clip(walk *w)
{
	bool by_id = reloc_by_id(w);

	reloc_emit_reg(w, TB_REG_CLIP_MODE, by_id ? TB_CLIP_DST : TB_CLIP_NONE);
	if (by_id)
		reloc_emit_reg(w, TB_REG_WINDOW_ID, (uint32_t)w->t->wid);
}

/* x, y, w, h (window space) moved to the screen and clipped to c; false
 * when nothing is left. dx, dy: how far the origin corner moved inward. */
bool reloc_clip_rect(const walk *w, const t3d_rect *c, int32_t x, int32_t y,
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
bool reloc_clipped_box(const walk *w, int k, int32_t out[4], int32_t *dx,
			int32_t *dy)
{
	t3d_rect c = reloc_clip(w, k);

	return reloc_clip_rect(w, &c, (int32_t)w->p[1], (int32_t)w->p[2],
			 (int32_t)w->p[3], (int32_t)w->p[4], out, dx, dy);
}

/* A copy of the packet (words long) with its rectangle replaced by out;
 * the caller then moves what the clip moved. */
uint32_t *reloc_emit_boxed(walk *w, uint32_t words, const int32_t out[4])
{
	uint32_t *q = reloc_emit(w, TB_HDR_OP(w->p[0]), TB_HDR_FLAGS(w->p[0]), words);

	memcpy(q + 1, out, 4 * sizeof(*q));
	memcpy(q + 5, w->p + 5, (words - 5) * sizeof(*q));
	return q;
}

bool reloc_need(walk *w, uint32_t words)
{
	if (w->len != words)
		return reloc_refuse(w, "length %u, the packet takes %u words", w->len,
			      words);
	return true;
}

bool reloc_check_size(walk *w, int32_t wd, int32_t ht)
{
	if (wd < 0 || ht < 0)
		return reloc_refuse(w, "negative size %dx%d", wd, ht);
	return true;
}

/* ---- registers ---- */

bool reloc_buffer_ok(walk *w, uint32_t b, const char *what)
{
	if (b >= TITAN3D_BUFFER_COUNT)
		return reloc_refuse(w, "%s buffer %u is not a TITAN-3D buffer", what,
			      b);
	if (w->t->quad[b] < 0)
		return reloc_refuse(w, "%s buffer %u was not created with the context",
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
			return reloc_refuse(w, "ROP value %u out of range 0..15", v);
		r->rop = v;
		break;
	case TB_REG_ZFUNC:
		if (v >= TB_Z_COUNT)
			return reloc_refuse(w, "ZFUNC value %u out of range", v);
		r->zfunc = v;
		break;
	case TB_REG_WRITE_EN:
		if (v & ~(TB_WE_DATA | TB_WE_Z))
			return reloc_refuse(w, "WRITE_EN 0x%x: a client writes data and z, the tag plane is the server's",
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

		if (!reloc_buffer_ok(w, v, quad_reg_names[k]))
			return false;
		/* a buildup buffer is the context's own, so it may also
		 * hold a depth: CSG's stage depth (§4.10) */
		if (k == 2 && v != TITAN3D_BUFFER_Z &&
		    v != TITAN3D_BUFFER_BUILDUP && v != TITAN3D_BUFFER_BUILDUP2)
			return reloc_refuse(w, "Z_QUAD must be the Z buffer (%u) or a buildup buffer (%u, %u)",
				      TITAN3D_BUFFER_Z, TITAN3D_BUFFER_BUILDUP,
				      TITAN3D_BUFFER_BUILDUP2);
		/* the Z buffer is shared: it is written only through the
		 * window's clip, as Z_QUAD */
		if (k != 2 && k != 1 && v == TITAN3D_BUFFER_Z)
			return reloc_refuse(w, "the Z buffer is written through Z_QUAD only");
		r->buf[k] = v;
		break;
	}
	case TB_REG_CLIP_MODE:
	case TB_REG_WINDOW_ID:
	case TB_REG_SRC_ID:
	case TB_REG_TAG:
		return reloc_refuse(w, "register %u is set by the server (window clipping, §4.4)",
			      reg);
	default:
		return reloc_refuse(w, "register %u is not available to TITAN-3D 1.0 clients",
			      reg);
	}
	return true;
}

/* Every register of the client's state, as the board needs it now. */
static void emit_state(walk *w)
{
	const t3d_regs *r = w->regs;

	reloc_emit_reg(w, TB_REG_FG, r->fg);
	reloc_emit_reg(w, TB_REG_BG, r->bg);
	reloc_emit_reg(w, TB_REG_PLANEMASK, r->planemask);
	reloc_emit_reg(w, TB_REG_ROP, r->rop);
	reloc_emit_reg(w, TB_REG_ZFUNC, r->zfunc);
	reloc_emit_reg(w, TB_REG_WRITE_EN, r->write_en);
	reloc_emit_reg(w, TB_REG_CLEAR_Z, r->clear_z);
	for (int k = 0; k < 5; k++)
		if (w->t->quad[r->buf[k]] >= 0)
			reloc_emit_reg(w, quad_regs[k],
				 (uint32_t)w->t->quad[r->buf[k]]);
	reloc_force_clip(w);
	/* the window's pseudo-colour register into the entry of the Id it
	 * holds now (§4.2), whoever held that Id before */
	if (w->t->wid > 0) {
		uint32_t *p = reloc_emit(w, TB_OP_VIDEO, TB_VIDEO_WID_PSEUDO, 4);

		p[1] = (uint32_t)w->t->wid;
		p[2] = w->t->pseudo >= 0;
		p[3] = w->t->pseudo >= 0 ? (uint32_t)w->t->pseudo : 0;
	}
}

static bool op_load_reg(walk *w)
{
	uint32_t n;
	int old_dst = reloc_dst_buffer(w);

	if (w->len < 1 || (w->len - 1) % 2 != 0)
		return reloc_refuse(w, "length %u: LOAD_REG takes 1 + 2n words",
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
		reloc_emit_reg(w, (enum tb_reg)reg, v);
	}
	if (reloc_dst_buffer(w) != old_dst)
		reloc_force_clip(w);
	return true;
}

/* Whether the registers ask for a buffer the context lacks. */
bool reloc_depth_ok(walk *w, bool uses_z)
{
	if (uses_z && w->regs->buf[2] == TITAN3D_BUFFER_Z &&
	    w->t->quad[TITAN3D_BUFFER_Z] < 0)
		return reloc_refuse(w, "depth test or depth write without a Z buffer");
	return true;
}

/* ---- linear functions ---- */

int64_t reloc_get64(const uint32_t *q)
{
	return (int64_t)((uint64_t)q[0] | (uint64_t)q[1] << 32);
}

void reloc_put64(uint32_t *q, int64_t v)
{
	q[0] = (uint32_t)(uint64_t)v;
	q[1] = (uint32_t)((uint64_t)v >> 32);
}

/* f(X - ox, Y - oy) = A X + B Y + (C - A ox - B oy) */
bool reloc_move_linfn(walk *w, const uint32_t *in, uint32_t *out, int k)
{
	int64_t A = reloc_get64(in), B = reloc_get64(in + 2), C = reloc_get64(in + 4);

	if (A > LINFN_BOUND_AB || A < -LINFN_BOUND_AB ||
	    B > LINFN_BOUND_AB || B < -LINFN_BOUND_AB ||
	    C > LINFN_BOUND_C || C < -LINFN_BOUND_C)
		return reloc_refuse(w, "linear function %d out of range", k);
	reloc_put64(out, A);
	reloc_put64(out + 2, B);
	reloc_put64(out + 4, C - A * w->t->ox - B * w->t->oy);
	return true;
}

/* ---- data buffer ---- */

void reloc_swap_words(walk *w, uint64_t off, uint64_t bytes)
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

void reloc_record_read(walk *w, uint32_t off, uint32_t bytes)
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

static bool one_packet(walk *w)
{
	uint32_t op = TB_HDR_OP(w->p[0]);

	switch (op) {
	case TB_OP_NOP: return true;
	case TB_OP_LOAD_REG: return op_load_reg(w);
	case TB_OP_FILL_RECT: return reloc_op_rect(w, 5);
	case TB_OP_CLEAR: return reloc_op_rect(w, TB_CLEAR_WORDS);
	case TB_OP_PATTERN: return reloc_op_rect(w, TB_PATTERN_WORDS);
	case TB_OP_SPANS: return reloc_op_spans(w);
	case TB_OP_LINE: return reloc_op_line(w);
	case TB_OP_TRIANGLE: return reloc_op_polygon(w, 3);
	case TB_OP_QUAD: return reloc_op_polygon(w, 4);
	case TB_OP_BITMAP: return reloc_op_bitmap(w);
	case TB_OP_COPY_AREA: return reloc_op_copy(w);
	case TB_OP_DMA_WRITE:
	case TB_OP_DMA_READ: return reloc_op_dma(w);
	case TB_OP_FENCE: return reloc_op_fence(w);
	case TB_OP_POLYLINE: return reloc_op_polyline(w);
	case TB_OP_SPHERE: return reloc_op_sphere(w);
	case TB_OP_COMPUTE: return reloc_op_compute(w);
	case TB_OP_TABLE_LOAD: return reloc_op_table_load(w);
	case TB_OP_VIDEO:
		return reloc_refuse(w, "the RAMDACs and the display are the server's");
	default:
		if (op < TB_OP_COUNT)
			return reloc_refuse(w, "%s is not carried by TITAN-3D 1.0",
				      tb_opcode_name(op));
		return reloc_refuse(w, "unknown opcode 0x%x", op);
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
			reloc_refuse(&w, "length 0");
			break;
		}
		if (len > ncmd - at) {
			reloc_refuse(&w, "length %u runs past the %zu-word buffer",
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

/*
 * Packet builders (titan/cmdbuf.h): the system-memory side of §3, a
 * command buffer of packets and a separate data buffer of pixel data, plus
 * the host's setup arithmetic for edge and attribute functions (§5,
 * "engine setup tasks"). Exact: the packets are the layouts of titan/isa.h
 * and docs/isa.md.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "titan/cmdbuf.h"

static void *grow(void *p, size_t *cap, size_t need, size_t elem)
{
	if (need <= *cap)
		return p;
	size_t n = *cap ? *cap : 256;
	while (n < need)
		n *= 2;
	void *q = realloc(p, n * elem);
	if (!q) {
		fprintf(stderr, "tb_cmdbuf: out of memory growing to %zu "
			"bytes\n", n * elem);
		abort();
	}
	*cap = n;
	return q;
}

void tb_cmdbuf_init(tb_cmdbuf *cb)
{
	memset(cb, 0, sizeof(*cb));
}

void tb_cmdbuf_fini(tb_cmdbuf *cb)
{
	free(cb->cmd);
	free(cb->data);
	memset(cb, 0, sizeof(*cb));
}

/* A buffer grown past this for one large operand (a 4 M-pixel RENDER
 * image, a big PutImage) gives the memory back when it is emptied, so a
 * server that lives for days does not keep its largest request's size
 * in every buffer of the ring. */
#define TB_CMDBUF_KEEP_BYTES ((size_t)4 << 20)

void tb_cmdbuf_reset(tb_cmdbuf *cb)
{
	if (cb->data_cap > TB_CMDBUF_KEEP_BYTES) {
		free(cb->data);
		cb->data = NULL;
		cb->data_cap = 0;
	}
	if (cb->cmd_cap * sizeof(*cb->cmd) > TB_CMDBUF_KEEP_BYTES) {
		free(cb->cmd);
		cb->cmd = NULL;
		cb->cmd_cap = 0;
	}
	cb->ncmd = 0;
	cb->ndata = 0;
	cb->span_end = 0; /* no open SPANS packet (one has ncmd >= 2) */
	cb->line_end = 0;
	cb->fill_end = 0;
	cb->reg_end = 0;
	cb->pat_end = 0;
}

bool tb_cmdbuf_flush(tb_cmdbuf *cb, tb_board *board, tb_status *status)
{
	bool ok = tb_submit(board, cb->cmd, cb->ncmd, cb->data, cb->ndata,
			    status);
	tb_cmdbuf_reset(cb);
	return ok;
}

static uint32_t *words(tb_cmdbuf *cb, size_t n)
{
	cb->cmd = grow(cb->cmd, &cb->cmd_cap, cb->ncmd + n, sizeof(uint32_t));
	uint32_t *w = cb->cmd + cb->ncmd;
	cb->ncmd += n;
	return w;
}

/* Reserves n bytes at the next 4-byte boundary; only the alignment gap is
 * zeroed, so the caller decides whether the bytes themselves need it. */
static uint32_t data_reserve(tb_cmdbuf *cb, size_t n, void **ptr)
{
	size_t off = (cb->ndata + 3) & ~(size_t)3;
	if (off + n > UINT32_MAX) {
		fprintf(stderr, "tb_cmdbuf: data buffer beyond 4 GiB\n");
		abort();
	}
	cb->data = grow(cb->data, &cb->data_cap, off + n, 1);
	memset(cb->data + cb->ndata, 0, off - cb->ndata);
	cb->ndata = off + n;
	*ptr = cb->data + off;
	return (uint32_t)off;
}

uint32_t tb_data_alloc(tb_cmdbuf *cb, size_t n, void **ptr)
{
	void *p;
	uint32_t off = data_reserve(cb, n, &p);
	memset(p, 0, n);
	if (ptr)
		*ptr = p;
	return off;
}

/* Copies straight in: zeroing bytes about to be overwritten doubled the
 * host's cost of every DMA operand. */
uint32_t tb_data_append(tb_cmdbuf *cb, const void *src, size_t n)
{
	void *p;
	uint32_t off = data_reserve(cb, n, &p);
	if (n)
		memcpy(p, src, n);
	return off;
}

void tb_emit_nop(tb_cmdbuf *cb, uint32_t len)
{
	if (len < 1 || len > 0xffffu) {
		fprintf(stderr, "tb_emit_nop: length %u outside 1..65535\n",
			len);
		abort();
	}
	uint32_t *w = words(cb, len);
	w[0] = TB_HDR(TB_OP_NOP, 0, len);
	memset(w + 1, 0, (len - 1) * sizeof(uint32_t));
}

void tb_emit_reg(tb_cmdbuf *cb, enum tb_reg reg, uint32_t value)
{
	uint32_t *w = words(cb, 3);
	w[0] = TB_HDR(TB_OP_LOAD_REG, 0, 3);
	w[1] = (uint32_t)reg;
	w[2] = value;
}

/* LOAD_REG's length field is 16 bits */
#define REGS_PER_PACKET ((0xffffu - 1) / 2)

void tb_emit_reg_join(tb_cmdbuf *cb, enum tb_reg reg, uint32_t value)
{
	if (cb->reg_end != 0 && cb->reg_end == cb->ncmd &&
	    (TB_HDR_LEN(cb->cmd[cb->reg_hdr]) - 1) / 2 < REGS_PER_PACKET) {
		uint32_t *w = words(cb, 2);
		uint32_t *h = cb->cmd + cb->reg_hdr;
		h[0] = TB_HDR(TB_OP_LOAD_REG, 0, TB_HDR_LEN(h[0]) + 2);
		w[0] = (uint32_t)reg;
		w[1] = value;
	} else {
		tb_emit_reg(cb, reg, value);
		cb->reg_hdr = cb->ncmd - 3;
	}
	cb->reg_end = cb->ncmd;
}

/* The words of n more items of a list packet (header, count, shared
 * words, then the items of item words each: SPANS, a LINE list, a
 * FILL_RECT list; a PATTERN list's three shared words): added to the
 * buffer's last packet when that is the open list (*hdr its header's
 * offset, valid while *end == ncmd) with room, else a new list of n whose
 * shared words the caller writes. n is at most (0xffff - 2 - shared) /
 * item, the 16-bit length's room. */
static uint32_t *list_items(tb_cmdbuf *cb, size_t *hdr, size_t *end,
			    uint32_t op, uint32_t flags, uint32_t item,
			    uint32_t shared, uint32_t n)
{
	uint32_t most = (0xffffu - 2 - shared) / item;
	uint32_t *w;
	if (*end != 0 && *end == cb->ncmd && cb->cmd[*hdr + 1] + n <= most) {
		w = words(cb, (size_t)item * n);
		uint32_t *h = cb->cmd + *hdr;
		h[1] += n;
		h[0] = TB_HDR(op, flags, 2 + shared + item * h[1]);
	} else {
		size_t len = 2 + shared + (size_t)item * n;
		w = words(cb, len);
		w[0] = TB_HDR(op, flags, (uint32_t)len);
		w[1] = n;
		*hdr = cb->ncmd - len;
		w += 2 + shared;
	}
	*end = cb->ncmd;
	return w;
}

static uint32_t *list_item(tb_cmdbuf *cb, size_t *hdr, size_t *end,
			   uint32_t op, uint32_t flags, uint32_t item)
{
	return list_items(cb, hdr, end, op, flags, item, 0, 1);
}

static void emit_rect(uint32_t *w, int x, int y, int wd, int h)
{
	w[0] = (uint32_t)x;
	w[1] = (uint32_t)y;
	w[2] = (uint32_t)wd;
	w[3] = (uint32_t)h;
}

void tb_emit_fill_rect(tb_cmdbuf *cb, int x, int y, int wd, int h)
{
	uint32_t *w = words(cb, 5);
	w[0] = TB_HDR(TB_OP_FILL_RECT, 0, 5);
	emit_rect(w + 1, x, y, wd, h);
}

void tb_emit_fill_rect_join(tb_cmdbuf *cb, int x, int y, int wd, int h)
{
	emit_rect(list_item(cb, &cb->fill_hdr, &cb->fill_end, TB_OP_FILL_RECT,
			    TB_FILL_LIST, 4),
		  x, y, wd, h);
}

/* The length field is 16 bits: longer lists go out as several packets. */
#define SPANS_PER_PACKET ((0xffffu - 2) / 3)

void tb_emit_span(tb_cmdbuf *cb, int x, int y, int wd)
{
	uint32_t *w = list_item(cb, &cb->span_hdr, &cb->span_end, TB_OP_SPANS,
				0, 3);
	w[0] = (uint32_t)x;
	w[1] = (uint32_t)y;
	w[2] = (uint32_t)wd;
}

void tb_emit_span_column(tb_cmdbuf *cb, int x, int y, int n)
{
	while (n > 0) {
		uint32_t k = n < (int)SPANS_PER_PACKET ? (uint32_t)n
						       : SPANS_PER_PACKET;
		uint32_t *w = list_items(cb, &cb->span_hdr, &cb->span_end,
					 TB_OP_SPANS, 0, 3, 0, k);
		for (uint32_t i = 0; i < k; i++, w += 3) {
			w[0] = (uint32_t)x;
			w[1] = (uint32_t)(y++);
			w[2] = 1;
		}
		n -= (int)k;
	}
}

void tb_emit_spans(tb_cmdbuf *cb, const int32_t *xyw, uint32_t n)
{
	do {
		uint32_t k = n < SPANS_PER_PACKET ? n : SPANS_PER_PACKET;
		uint32_t *w = words(cb, 2 + 3 * (size_t)k);
		w[0] = TB_HDR(TB_OP_SPANS, 0, 2 + 3 * k);
		w[1] = k;
		for (uint32_t i = 0; i < 3 * k; i++)
			w[2 + i] = (uint32_t)xyw[i];
		xyw += 3 * k;
		n -= k;
	} while (n > 0);
}

void tb_emit_line(tb_cmdbuf *cb, uint32_t flags, int x, int y, uint32_t count,
		  int32_t a, int32_t b, int32_t c)
{
	uint32_t *w = words(cb, TB_LINE_WORDS);
	w[0] = TB_HDR(TB_OP_LINE, flags, TB_LINE_WORDS);
	w[1] = (uint32_t)x;
	w[2] = (uint32_t)y;
	w[3] = count;
	w[4] = (uint32_t)a;
	w[5] = (uint32_t)b;
	w[6] = (uint32_t)c;
}

void tb_emit_line_join(tb_cmdbuf *cb, uint32_t flags, int x, int y,
		       uint32_t count, int32_t a, int32_t b, int32_t c)
{
	uint32_t *w = list_item(cb, &cb->line_hdr, &cb->line_end, TB_OP_LINE,
				TB_LINE_LIST, 7);
	w[0] = flags;
	w[1] = (uint32_t)x;
	w[2] = (uint32_t)y;
	w[3] = count;
	w[4] = (uint32_t)a;
	w[5] = (uint32_t)b;
	w[6] = (uint32_t)c;
}

static uint32_t *emit_linfn(uint32_t *w, const tb_linfn *f)
{
	const int64_t v[3] = { f->a, f->b, f->c };
	for (int i = 0; i < 3; i++) {
		*w++ = (uint32_t)((uint64_t)v[i] & 0xffffffffu);
		*w++ = (uint32_t)((uint64_t)v[i] >> 32);
	}
	return w;
}

void tb_emit_polygon(tb_cmdbuf *cb, uint32_t flags, int x, int y, int wd,
		     int h, const tb_linfn *edges, int nedges,
		     const tb_linfn *r, const tb_linfn *g, const tb_linfn *b,
		     const tb_linfn *z)
{
	if (nedges != 3 && nedges != 4) {
		fprintf(stderr, "tb_emit_polygon: %d edges (a TRIANGLE has 3, "
			"a QUAD 4)\n", nedges);
		abort();
	}
	uint32_t len = TB_POLY_WORDS(nedges);
	uint32_t *w = words(cb, len);
	w[0] = TB_HDR(nedges == 3 ? TB_OP_TRIANGLE : TB_OP_QUAD, flags, len);
	emit_rect(w + 1, x, y, wd, h);
	w += 5;
	for (int k = 0; k < nedges; k++)
		w = emit_linfn(w, &edges[k]);
	const tb_linfn zero = { 0, 0, 0 };
	w = emit_linfn(w, r ? r : &zero);
	w = emit_linfn(w, g ? g : &zero);
	w = emit_linfn(w, b ? b : &zero);
	emit_linfn(w, z ? z : &zero);
}

void tb_emit_polygon_ext(tb_cmdbuf *cb, uint32_t flags, uint32_t mode,
			 int x, int y, int wd, int h, const tb_linfn *edges,
			 int nedges, const tb_linfn *r, const tb_linfn *g,
			 const tb_linfn *b, const tb_linfn *z,
			 const tb_linfn *a)
{
	if (nedges != 3 && nedges != 4) {
		fprintf(stderr, "tb_emit_polygon_ext: %d edges (a TRIANGLE has "
			"3, a QUAD 4)\n", nedges);
		abort();
	}
	uint32_t len = TB_POLY_EXT_WORDS(nedges);
	uint32_t *w = words(cb, len);
	w[0] = TB_HDR(nedges == 3 ? TB_OP_TRIANGLE : TB_OP_QUAD,
		      flags | TB_POLY_EXT, len);
	emit_rect(w + 1, x, y, wd, h);
	w[5] = mode;
	w += 6;
	for (int k = 0; k < nedges; k++)
		w = emit_linfn(w, &edges[k]);
	const tb_linfn zero = { 0, 0, 0 };
	const tb_linfn *attr[5] = { r, g, b, z, a };
	for (int k = 0; k < 5; k++)
		w = emit_linfn(w, attr[k] ? attr[k] : &zero);
}

void tb_emit_bitmap(tb_cmdbuf *cb, uint32_t flags, int x, int y, int wd,
		    int h, uint32_t offset, uint32_t stride, uint32_t bitx)
{
	uint32_t *w = words(cb, TB_BITMAP_WORDS);
	w[0] = TB_HDR(TB_OP_BITMAP, flags, TB_BITMAP_WORDS);
	emit_rect(w + 1, x, y, wd, h);
	w[5] = offset;
	w[6] = stride;
	w[7] = bitx;
}

void tb_emit_copy_area(tb_cmdbuf *cb, int sx, int sy, int dx, int dy, int wd,
		       int h)
{
	uint32_t *w = words(cb, TB_COPY_WORDS);
	w[0] = TB_HDR(TB_OP_COPY_AREA, 0, TB_COPY_WORDS);
	w[1] = (uint32_t)sx;
	w[2] = (uint32_t)sy;
	w[3] = (uint32_t)dx;
	w[4] = (uint32_t)dy;
	w[5] = (uint32_t)wd;
	w[6] = (uint32_t)h;
}

void tb_emit_dma(tb_cmdbuf *cb, enum tb_opcode op, enum tb_dma_format fmt,
		 int x, int y, int wd, int h, uint32_t offset, uint32_t stride)
{
	uint32_t *w = words(cb, TB_DMA_WORDS);
	w[0] = TB_HDR(op, fmt, TB_DMA_WORDS);
	emit_rect(w + 1, x, y, wd, h);
	w[5] = offset;
	w[6] = stride;
}

void tb_emit_clear(tb_cmdbuf *cb, uint32_t flags, int x, int y, int wd, int h)
{
	uint32_t *w = words(cb, TB_CLEAR_WORDS);
	w[0] = TB_HDR(TB_OP_CLEAR, flags, TB_CLEAR_WORDS);
	emit_rect(w + 1, x, y, wd, h);
}

void tb_emit_table_load(tb_cmdbuf *cb, enum tb_table_kind kind,
			uint32_t slot, int quad, int x, int y, uint32_t offset)
{
	uint32_t *w = words(cb, TB_TABLE_LOAD_WORDS);
	w[0] = TB_HDR(TB_OP_TABLE_LOAD, kind, TB_TABLE_LOAD_WORDS);
	w[1] = slot;
	w[2] = (uint32_t)quad;
	w[3] = (uint32_t)x;
	w[4] = (uint32_t)y;
	w[5] = offset;
}

void tb_emit_pattern(tb_cmdbuf *cb, enum tb_pattern_style style, int x,
		     int y, int wd, int h, uint32_t slot, uint32_t ox,
		     uint32_t oy, uint32_t rx, uint32_t ry)
{
	uint32_t *w = words(cb, TB_PATTERN_WORDS);
	w[0] = TB_HDR(TB_OP_PATTERN, style, TB_PATTERN_WORDS);
	emit_rect(w + 1, x, y, wd, h);
	w[5] = slot;
	w[6] = ox | oy << 16;
	w[7] = rx | ry << 16;
}

void tb_emit_pattern_join(tb_cmdbuf *cb, enum tb_pattern_style style, int x,
			  int y, int wd, int h, uint32_t slot, uint32_t ox,
			  uint32_t oy, uint32_t rx, uint32_t ry)
{
	uint32_t flags = (uint32_t)style | TB_PATTERN_LIST;
	uint32_t org = ox | oy << 16, rep = rx | ry << 16;
	const uint32_t *o = cb->pat_end != 0 && cb->pat_end == cb->ncmd
				    ? cb->cmd + cb->pat_hdr
				    : NULL;
	/* only a list of the same style, array, offset and repeat grows */
	if (!o || TB_HDR_FLAGS(o[0]) != flags || o[2] != slot ||
	    o[3] != org || o[4] != rep)
		cb->pat_end = 0;
	uint32_t *w = list_items(cb, &cb->pat_hdr, &cb->pat_end,
				 TB_OP_PATTERN, flags, 4, 3, 1);
	uint32_t *hdr = cb->cmd + cb->pat_hdr;
	hdr[2] = slot;
	hdr[3] = org;
	hdr[4] = rep;
	emit_rect(w, x, y, wd, h);
}

void tb_emit_compute(tb_cmdbuf *cb, enum tb_compute_op op, int x, int y,
		     int wd, int h, enum tb_compute_src src, uint32_t a0,
		     uint32_t a1, uint32_t arg)
{
	uint32_t *w = words(cb, TB_COMPUTE_WORDS);
	w[0] = TB_HDR(TB_OP_COMPUTE, op, TB_COMPUTE_WORDS);
	emit_rect(w + 1, x, y, wd, h);
	w[5] = src;
	w[6] = a0;
	w[7] = a1;
	w[8] = arg;
}

void tb_emit_fence(tb_cmdbuf *cb, uint32_t seq)
{
	uint32_t *w = words(cb, TB_FENCE_WORDS);
	w[0] = TB_HDR(TB_OP_FENCE, 0, TB_FENCE_WORDS);
	w[1] = seq;
}

void tb_emit_ramdac_store(tb_cmdbuf *cb, int channel, int table, int index,
			  uint32_t value)
{
	uint32_t *w = words(cb, 5);
	w[0] = TB_HDR(TB_OP_VIDEO, TB_VIDEO_RAMDAC_STORE, 5);
	w[1] = (uint32_t)channel;
	w[2] = (uint32_t)table;
	w[3] = (uint32_t)index;
	w[4] = value;
}

void tb_emit_wid_select(tb_cmdbuf *cb, int wid, int table)
{
	uint32_t *w = words(cb, 3);
	w[0] = TB_HDR(TB_OP_VIDEO, TB_VIDEO_WID_SELECT, 3);
	w[1] = (uint32_t)wid;
	w[2] = (uint32_t)table;
}

void tb_emit_wid_attr(tb_cmdbuf *cb, int wid, int table,
		      enum tb_pixel_format format, int byte, int buffer)
{
	uint32_t *w = words(cb, 6);
	w[0] = TB_HDR(TB_OP_VIDEO, TB_VIDEO_WID_ATTR, 6);
	w[1] = (uint32_t)wid;
	w[2] = (uint32_t)table;
	w[3] = (uint32_t)format;
	w[4] = (uint32_t)byte;
	w[5] = (uint32_t)buffer;
}

void tb_emit_wid_pseudo(tb_cmdbuf *cb, int wid, bool on, int table)
{
	uint32_t *w = words(cb, 4);
	w[0] = TB_HDR(TB_OP_VIDEO, TB_VIDEO_WID_PSEUDO, 4);
	w[1] = (uint32_t)wid;
	w[2] = on ? 1u : 0u;
	w[3] = (uint32_t)table;
}

void tb_emit_post_copy(tb_cmdbuf *cb, int sx, int sy, int dx, int dy, int wd,
		       int h)
{
	uint32_t *w = words(cb, 7);
	w[0] = TB_HDR(TB_OP_VIDEO, TB_VIDEO_POST_COPY, 7);
	w[1] = (uint32_t)sx;
	w[2] = (uint32_t)sy;
	w[3] = (uint32_t)dx;
	w[4] = (uint32_t)dy;
	w[5] = (uint32_t)wd;
	w[6] = (uint32_t)h;
}

tb_linfn tb_edge_through(int x0, int y0, int x1, int y1)
{
	/* f = dy*(x - x0) - dx*(y - y0): with y down, positive on the side a
	 * viewer sees as the left of p0 -> p1 */
	int64_t dx = (int64_t)x1 - x0, dy = (int64_t)y1 - y0;
	tb_linfn f = { dy, -dx, dx * y0 - dy * x0 };
	return f;
}

static int64_t div_round(__int128 n, __int128 d)
{
	if (d < 0) {
		n = -n;
		d = -d;
	}
	__int128 q = n >= 0 ? (n + d / 2) / d : -((-n + d / 2) / d);
	return (int64_t)q;
}

tb_linfn tb_plane_through(const int xy[3][2], const int64_t v[3])
{
	__extension__ typedef __int128 i128;
	i128 x10 = xy[1][0] - xy[0][0], y10 = xy[1][1] - xy[0][1];
	i128 x20 = xy[2][0] - xy[0][0], y20 = xy[2][1] - xy[0][1];
	i128 v10 = (i128)v[1] - v[0], v20 = (i128)v[2] - v[0];
	i128 det = x10 * y20 - x20 * y10;
	tb_linfn f = { 0, 0, v[0] };
	if (det == 0)
		return f; /* degenerate: constant */
	f.a = div_round(v10 * y20 - v20 * y10, det);
	f.b = div_round(x10 * v20 - x20 * v10, det);
	f.c = v[0] - f.a * xy[0][0] - f.b * xy[0][1];
	return f;
}

/* f(x, y) = (ka (x - x0) + kb (y - y0)) * scale + c0 as integers */
static tb_linfn lin_from(double ka, double kb, int x0, int y0, double scale,
			 int64_t c0)
{
	tb_linfn f;
	f.a = llround(ka * scale);
	f.b = llround(kb * scale);
	f.c = c0 - f.a * x0 - f.b * y0;
	return f;
}

void tb_line_setup(tb_line_seg *s, int x0, int y0, int x1, int y1,
		   double grow, const int rgb0[3], const int rgb1[3],
		   uint32_t z0, uint32_t z1)
{
	double dx = x1 - x0, dy = y1 - y0, len = sqrt(dx * dx + dy * dy);
	if (len == 0) {
		dx = 1;
		dy = 0;
		len = 1;
	}
	double ux = dx / len, uy = dy / len, one = 65536.0;
	s->d = lin_from(-uy, ux, x0, y0, one, 0);
	s->p0 = lin_from(ux, uy, x0, y0, one, 0);
	s->p1 = lin_from(-ux, -uy, x1, y1, one, 0);
	/* attributes: v0 + (v1 - v0) * (distance along) / len */
	tb_linfn *c[3] = { &s->r, &s->g, &s->b };
	for (int k = 0; k < 3; k++) {
		double dv = (double)(rgb1[k] - rgb0[k]) / len;
		*c[k] = lin_from(ux * dv, uy * dv, x0, y0, one,
				 (int64_t)rgb0[k] << 16);
	}
	double dz = ((double)z1 - (double)z0) / len;
	s->z = lin_from(ux * dz, uy * dz, x0, y0, one, (int64_t)z0 << 16);
	int g = (int)ceil(grow);
	int bx0 = (x0 < x1 ? x0 : x1) - g, bx1 = (x0 < x1 ? x1 : x0) + g;
	int by0 = (y0 < y1 ? y0 : y1) - g, by1 = (y0 < y1 ? y1 : y0) + g;
	bx0 = bx0 < 0 ? 0 : bx0;
	by0 = by0 < 0 ? 0 : by0;
	bx1 = bx1 >= TB_QUAD_W ? TB_QUAD_W - 1 : bx1;
	by1 = by1 >= TB_QUAD_H ? TB_QUAD_H - 1 : by1;
	s->x = bx0;
	s->y = by0;
	s->w = bx1 - bx0 + 1;
	s->h = by1 - by0 + 1;
}

/* the normalised edge function through a -> b, positive on its left
 * (tb_edge_through's side), 16.16 */
static tb_linfn norm_edge(const int a[2], const int b[2])
{
	tb_linfn e = tb_edge_through(a[0], a[1], b[0], b[1]);
	double n = sqrt((double)e.a * e.a + (double)e.b * e.b);
	if (n == 0)
		n = 1;
	return lin_from(e.a / n, e.b / n, a[0], a[1], 65536.0, 0);
}

void tb_outline_setup(tb_line_seg *s, const int o[2], const int p[2],
		      const int q[2], const int r[2], double grow,
		      const int rgb[3], uint32_t z)
{
	s->d = norm_edge(p, q);
	s->p0 = norm_edge(o, p);
	s->p1 = norm_edge(q, r);
	tb_linfn *c[3] = { &s->r, &s->g, &s->b };
	for (int k = 0; k < 3; k++)
		*c[k] = (tb_linfn){ 0, 0, (int64_t)rgb[k] << 16 };
	s->z = (tb_linfn){ 0, 0, (int64_t)z << 16 };
	int g = (int)ceil(grow);
	int x0 = (p[0] < q[0] ? p[0] : q[0]) - g, x1 = (p[0] < q[0] ? q[0] : p[0]) + g;
	int y0 = (p[1] < q[1] ? p[1] : q[1]) - g, y1 = (p[1] < q[1] ? q[1] : p[1]) + g;
	x0 = x0 < 0 ? 0 : x0;
	y0 = y0 < 0 ? 0 : y0;
	x1 = x1 >= TB_QUAD_W ? TB_QUAD_W - 1 : x1;
	y1 = y1 >= TB_QUAD_H ? TB_QUAD_H - 1 : y1;
	s->x = x0;
	s->y = y0;
	s->w = x1 - x0 + 1;
	s->h = y1 - y0 + 1;
}

static uint32_t *emit_compact_seg(uint32_t *w, const tb_line_seg *s,
				  uint32_t k)
{
	w[0] = (uint32_t)s->x | (uint32_t)s->y << 16;
	w[1] = (uint32_t)s->w | (uint32_t)s->h << 16;
	w += 2;
	const tb_linfn *f[6] = { &s->d, &s->p0, &s->p1, &s->r, &s->g, &s->b };
	for (int i = 0; i < 6; i++) {
		/* relative to the box's corner, as int32 */
		int64_t c = f[i]->c + f[i]->a * s->x + f[i]->b * s->y;
		if (f[i]->a != (int32_t)f[i]->a ||
		    f[i]->b != (int32_t)f[i]->b || c != (int32_t)c) {
			fprintf(stderr, "tb_emit_polyline: segment %u function "
				"%d does not fit the compact layout\n", k, i);
			abort();
		}
		w[0] = (uint32_t)(int32_t)f[i]->a;
		w[1] = (uint32_t)(int32_t)f[i]->b;
		w[2] = (uint32_t)(int32_t)c;
		w += 3;
	}
	return emit_linfn(w, &s->z);
}

void tb_emit_polyline(tb_cmdbuf *cb, uint32_t flags, uint32_t style,
		      uint32_t filter, const tb_line_seg *segs, uint32_t n)
{
	bool compact = (flags & TB_POLYLINE_COMPACT) != 0;
	uint32_t len = compact ? TB_POLYLINE_CWORDS(n) : TB_POLYLINE_WORDS(n);
	uint32_t *w = words(cb, len);
	w[0] = TB_HDR(TB_OP_POLYLINE, flags, len);
	w[1] = n;
	w[2] = style;
	w[3] = filter;
	w += 4;
	for (uint32_t k = 0; k < n; k++) {
		const tb_line_seg *s = &segs[k];
		if (compact) {
			w = emit_compact_seg(w, s, k);
			continue;
		}
		emit_rect(w, s->x, s->y, s->w, s->h);
		w += 4;
		const tb_linfn *f[7] = { &s->d, &s->p0, &s->p1, &s->r, &s->g,
					 &s->b, &s->z };
		for (int i = 0; i < 7; i++)
			w = emit_linfn(w, f[i]);
	}
}

void tb_sphere_setup(tb_sphere *sp, double cx, double cy, double r,
		     uint32_t zc, uint32_t zr, const double l[3],
		     const double h[3], uint32_t colour, int diffuse,
		     int specular)
{
	/* h^2 = K (r^2 - (x - cx)^2 - (y - cy)^2), K = 2^24 / r^2, and
	 * (x - cx)^2 + (y - cy)^2 = Q - 2 cx x - 2 cy y + cx^2 + cy^2 */
	double K = 16777216.0 / (r * r);
	sp->k = (uint64_t)llround(K * 65536.0);
	sp->s.a = llround(K * 2 * cx);
	sp->s.b = llround(K * 2 * cy);
	sp->s.c = llround(K * (r * r - cx * cx - cy * cy));
	sp->zc = (tb_linfn){ 0, 0, (int64_t)zc << 16 };
	sp->zr = zr;
	/* index 4095 * N.v: the linear part in (index << 16) units and the
	 * N_z part's factor (N_z is 0.16) */
	const double *v[2] = { l, h };
	tb_linfn *f[2] = { &sp->nl, &sp->nh };
	int32_t *fz[2] = { &sp->nlz, &sp->nhz };
	for (int k = 0; k < 2; k++) {
		double sc = 4095.0 * 65536.0 / r;
		f[k]->a = llround(sc * v[k][0]);
		f[k]->b = llround(sc * v[k][1]);
		f[k]->c = llround(-sc * (v[k][0] * cx + v[k][1] * cy));
		*fz[k] = (int32_t)lround(4095.0 * v[k][2]);
	}
	sp->colour = colour;
	sp->slots = (uint32_t)diffuse | (uint32_t)specular << 4;
	int x0 = (int)floor(cx - r), x1 = (int)ceil(cx + r);
	int y0 = (int)floor(cy - r), y1 = (int)ceil(cy + r);
	x0 = x0 < 0 ? 0 : x0;
	y0 = y0 < 0 ? 0 : y0;
	x1 = x1 >= TB_QUAD_W ? TB_QUAD_W - 1 : x1;
	y1 = y1 >= TB_QUAD_H ? TB_QUAD_H - 1 : y1;
	sp->x = x0;
	sp->y = y0;
	sp->w = x1 - x0 + 1;
	sp->h = y1 - y0 + 1;
}

void tb_emit_sphere(tb_cmdbuf *cb, uint32_t flags, const tb_sphere *sp)
{
	uint32_t *w = words(cb, TB_SPHERE_WORDS);
	w[0] = TB_HDR(TB_OP_SPHERE, flags, TB_SPHERE_WORDS);
	emit_rect(w + 1, sp->x, sp->y, sp->w, sp->h);
	w[5] = (uint32_t)sp->k;
	w[6] = (uint32_t)(sp->k >> 32);
	uint32_t *p = emit_linfn(w + 7, &sp->s);
	p = emit_linfn(p, &sp->zc);
	*p++ = sp->zr;
	p = emit_linfn(p, &sp->nl);
	*p++ = (uint32_t)sp->nlz;
	p = emit_linfn(p, &sp->nh);
	*p++ = (uint32_t)sp->nhz;
	*p++ = sp->colour;
	*p = sp->slots;
}

/*
 * The fast path against the reference path (pixman style): thousands of
 * random valid packets (every implemented opcode, random registers, raster
 * ops, plane masks, clip modes, tags, z functions, overlapping copies, all
 * DMA formats) go to two boards, one per path. After every packet the work
 * region of every quadrant (data, tags, z) and the statistics must be
 * identical, as must DMA readbacks; at the end a checksum over all
 * quadrants. A failure names the packet, the pixel and the expected
 * (reference) value.
 */
#include <stdio.h>
#include <stdlib.h>
#include <stddef.h>
#include <string.h>

#include "test_util.h"

#define RX 37
#define RY 51
#define RW 200
#define RH 150
#define NPACKETS 10000

static uint64_t rng_state;

static uint32_t rnd(void)
{
	rng_state ^= rng_state >> 12;
	rng_state ^= rng_state << 25;
	rng_state ^= rng_state >> 27;
	return (uint32_t)((rng_state * 0x2545f4914f6cdd1dull) >> 32);
}

static int rr(int lo, int hi) /* inclusive */
{
	return lo + (int)(rnd() % (uint32_t)(hi - lo + 1));
}

struct pair {
	tb_board *b[2]; /* [0] reference, [1] fast */
	int quad[4];    /* A (rgba), Z (z of A), B (rgba), T (tables) */
};

static void submit_both(struct pair *p, tb_cmdbuf *cb, uint32_t n,
			const char *what)
{
	uint8_t *copy = NULL;
	if (cb->ndata) {
		copy = malloc(cb->ndata);
		memcpy(copy, cb->data, cb->ndata);
	}
	tb_status st[2];
	bool ok0 = tb_submit(p->b[0], cb->cmd, cb->ncmd, cb->data, cb->ndata,
			     &st[0]);
	bool ok1 = tb_submit(p->b[1], cb->cmd, cb->ncmd, copy, cb->ndata,
			     &st[1]);
	if (!ok0 || !ok1)
		fail_msg("packet %u (%s): generated packet rejected: %s / %s",
			 n, what, st[0].message, st[1].message);
	if (cb->ndata && memcmp(copy, cb->data, cb->ndata) != 0) {
		for (size_t k = 0; k < cb->ndata; k++)
			if (copy[k] != cb->data[k])
				fail_msg("packet %u (%s): readback byte %zu is "
					 "0x%02x, reference 0x%02x", n, what, k,
					 copy[k], cb->data[k]);
	}
	free(copy);
	tb_cmdbuf_reset(cb);
}

static void compare(struct pair *p, uint32_t n, const char *what)
{
	for (int q = 0; q < 4; q++) {
		const uint32_t *d0 = tb_quadrant_data(p->b[0], p->quad[q]);
		const uint32_t *d1 = tb_quadrant_data(p->b[1], p->quad[q]);
		const uint8_t *t0 = tb_quadrant_tags(p->b[0], p->quad[q]);
		const uint8_t *t1 = tb_quadrant_tags(p->b[1], p->quad[q]);
		for (int y = RY - 8; y < RY + RH + 8; y++) {
			size_t o = (size_t)y * TB_QUAD_W + RX - 8;
			if (memcmp(d0 + o, d1 + o, (RW + 16) * 4) == 0 &&
			    memcmp(t0 + o, t1 + o, RW + 16) == 0)
				continue;
			for (int x = RX - 8; x < RX + RW + 8; x++) {
				size_t i = (size_t)y * TB_QUAD_W + x;
				if (d0[i] != d1[i] || t0[i] != t1[i])
					fail_msg("packet %u (%s): quadrant %d pixel "
						 "%d,%d is %08x tag %u, reference "
						 "%08x tag %u", n, what, q, x, y,
						 d1[i], t1[i], d0[i], t0[i]);
			}
		}
	}
	tb_stats s0, s1;
	tb_stats_get(p->b[0], &s0);
	tb_stats_get(p->b[1], &s1);
	if (memcmp(&s0, &s1, sizeof(s0)) != 0) {
		const uint64_t *a = (const uint64_t *)&s0;
		const uint64_t *b = (const uint64_t *)&s1;
		static const struct { const char *name; size_t off; } f[] = {
			{ "packets", offsetof(tb_stats, packets) },
			{ "errors", offsetof(tb_stats, errors) },
			{ "instructions", offsetof(tb_stats, instructions) },
			{ "pce_runs", offsetof(tb_stats, pce_runs) },
			{ "ipe_pixels", offsetof(tb_stats, ipe_pixels) },
			{ "ipe_cycles", offsetof(tb_stats, ipe_cycles) },
			{ "iop_cycles", offsetof(tb_stats, iop_cycles) },
			{ "dma_bytes_in", offsetof(tb_stats, dma_bytes_in) },
			{ "dma_bytes_out", offsetof(tb_stats, dma_bytes_out) },
			{ "page_ins", offsetof(tb_stats, page_ins) },
			{ "page_outs", offsetof(tb_stats, page_outs) },
			{ "refresh_events", offsetof(tb_stats, refresh_events) },
			{ "fallbacks", offsetof(tb_stats, fallbacks) },
		};
		for (size_t k = 0; k < sizeof(s0) / 8; k++) {
			if (a[k] == b[k])
				continue;
			size_t g = 0;
			while (g + 1 < sizeof(f) / sizeof(f[0]) &&
			       f[g + 1].off <= k * 8)
				g++;
			fail_msg("packet %u (%s): statistics %s[%zu] is %llu, "
				 "reference %llu", n, what, f[g].name,
				 k - f[g].off / 8, (unsigned long long)b[k],
				 (unsigned long long)a[k]);
		}
	}
}

static void rand_regs(tb_cmdbuf *cb, struct pair *p)
{
	int k = rr(0, 4);
	while (k--) {
		switch (rr(0, 12)) {
		case 0: tb_emit_reg(cb, TB_REG_FG, rnd()); break;
		case 1: tb_emit_reg(cb, TB_REG_BG, rnd()); break;
		case 2: {
			static const uint32_t pm[] = { 0xffffffffu, 0x00ffffffu,
						       0, 0x0f0f00ffu };
			tb_emit_reg(cb, TB_REG_PLANEMASK,
				    rr(0, 4) == 4 ? rnd() : pm[rr(0, 3)]);
			break;
		}
		case 3:
			tb_emit_reg(cb, TB_REG_ROP,
				    rr(0, 2) ? (uint32_t)rr(0, 15) : TB_ROP_COPY);
			break;
		case 4: tb_emit_reg(cb, TB_REG_ZFUNC, (uint32_t)rr(0, 7)); break;
		case 5:
			tb_emit_reg(cb, TB_REG_CLIP_MODE, (uint32_t)rr(0, 3));
			break;
		case 6:
			tb_emit_reg(cb, TB_REG_WINDOW_ID, (uint32_t)rr(0, 3));
			break;
		case 7: tb_emit_reg(cb, TB_REG_SRC_ID, (uint32_t)rr(0, 3)); break;
		case 8:
			tb_emit_reg(cb, TB_REG_WRITE_EN,
				    rr(0, 1) ? TB_WE_DATA : (uint32_t)rr(0, 7));
			break;
		case 9: tb_emit_reg(cb, TB_REG_TAG, (uint32_t)rr(0, 3)); break;
		case 10:
			tb_emit_reg(cb, TB_REG_DST_QUAD,
				    (uint32_t)p->quad[rr(0, 1) ? 0 : 2]);
			break;
		case 11:
			tb_emit_reg(cb, TB_REG_SRC_QUAD,
				    (uint32_t)p->quad[rr(0, 1) ? 0 : 2]);
			break;
		default: tb_emit_reg(cb, TB_REG_CLEAR_Z, rnd()); break;
		}
	}
}

static void rand_rect(int *x, int *y, int *w, int *h, int maxw, int maxh)
{
	*w = rr(0, maxw);
	*h = rr(0, maxh);
	*x = rr(RX, RX + RW - *w);
	*y = rr(RY, RY + RH - *h);
}

static void rand_point(int *x, int *y)
{
	*x = rr(RX, RX + RW - 1);
	*y = rr(RY, RY + RH - 1);
}

/* A table of a random kind at a random origin of the table quadrant's
 * work region (x^2 + y^2, the whole quadrant, rarely). */
static const char *rand_table_load(tb_cmdbuf *cb, struct pair *p)
{
	static const struct { enum tb_table_kind kind; int slots, w, bits; }
	k4[] = { { TB_TABLE_PATTERN, 8, 32, 32 }, { TB_TABLE_PATTERN, 8, 32, 32 },
		 { TB_TABLE_INVERSE, 1, 64, 32 }, { TB_TABLE_SQRT, 1, 64, 16 },
		 { TB_TABLE_POWER, 1, 64, 16 }, { TB_TABLE_SHADING, 16, 64, 16 },
		 { TB_TABLE_PSEUDO, 16, 64, 24 }, { TB_TABLE_TEXTURE, 8, 64, 32 } };
	if (rr(0, 60) == 0) {
		tb_emit_table_load(cb, TB_TABLE_XY2, 0, p->quad[3], 0, 0, 0);
		return "TABLE_LOAD x^2+y^2";
	}
	int k = rr(0, (int)(sizeof(k4) / sizeof(k4[0])) - 1);
	int w = k4[k].w;
	uint32_t slot = (uint32_t)rr(k4[k].kind == TB_TABLE_TEXTURE ? 1 : 0,
				     k4[k].slots - 1);
	uint32_t *d;
	uint32_t off = tb_data_alloc(cb, (size_t)w * w * 4, (void **)&d);
	uint32_t mask = k4[k].bits == 32 ? ~0u : (1u << k4[k].bits) - 1;
	for (int i = 0; i < w * w; i++)
		d[i] = (rr(0, 3) ? rnd() : 0) & mask;
	tb_emit_table_load(cb, k4[k].kind, slot, p->quad[3],
			   rr(RX, RX + RW - w), rr(RY, RY + RH - w), off);
	return "TABLE_LOAD";
}

static const char *rand_instr(tb_cmdbuf *cb, struct pair *p)
{
	int x, y, w, h;
	switch (rr(0, 16)) {
	case 16: {
		rand_rect(&x, &y, &w, &h, 50, 30);
		uint32_t op = (uint32_t)rr(0, TB_COMPUTE_OP_COUNT - 1);
		uint32_t src = (uint32_t)rr(0, 2), a0 = 0, a1 = 0, arg = 0;
		if (src == TB_SRC_QUAD) {
			a0 = (uint32_t)rr(RX, RX + RW - w);
			a1 = (uint32_t)rr(RY, RY + RH - h);
		} else if (src == TB_SRC_DATA) {
			uint32_t *d;
			a1 = 4u * (uint32_t)w + 4u * (uint32_t)rr(0, 3);
			a0 = tb_data_alloc(cb, (size_t)a1 * (size_t)h + 4,
					   (void **)&d);
			for (size_t k = 0; k < ((size_t)a1 * h + 4) / 4; k++)
				d[k] = rnd();
		}
		arg = op == TB_COMPUTE_COMPOSITE ? (uint32_t)rr(0, 12)
		    : op == TB_COMPUTE_MAC ? rnd() & 0xffff
		    : op == TB_COMPUTE_ATTENUATE ? (uint32_t)rr(0, 255) : 0;
		tb_emit_compute(cb, (enum tb_compute_op)op, x, y, w, h,
				(enum tb_compute_src)src, a0, a1, arg);
		return "COMPUTE";
	}
	case 15: {
		tb_sphere sp;
		double l[3] = { 0.2, -0.3, 0.93 }, hv[3] = { -0.1, 0.1, 0.99 };
		double r = rr(10, 300) / 10.0;
		double cx = rr(RX + 31, RX + RW - 32) + rr(0, 15) / 16.0;
		double cy = rr(RY + 31, RY + RH - 32) + rr(0, 15) / 16.0;
		tb_sphere_setup(&sp, cx, cy, r, rnd() >> 1, rnd() >> 4, l, hv,
				rnd(), rr(0, 15), rr(0, 15));
		tb_emit_sphere(cb, (uint32_t)rr(0, 3), &sp);
		return "SPHERE";
	}
	case 14: {
		uint32_t flags = (uint32_t)rr(0, 2) |
				 (rr(0, 1) ? TB_POLYLINE_DEPTHCUE : 0) |
				 (rr(0, 1) ? TB_POLYLINE_AA : 0) |
				 (rr(0, 1) ? TB_POLYLINE_AA_ALPHA : 0) |
				 (rr(0, 2) ? 0 : TB_POLYLINE_STYLE) |
				 (rr(0, 1) ? TB_POLYLINE_COMPACT : 0) |
				 (rr(0, 3) ? 0 : TB_POLYLINE_OUTLINE);
		uint32_t filter = (uint32_t)rr(1 << 15, 3 << 16);
		uint32_t style = TB_POLYLINE_STYLE_WORD(rr(0, 7), rr(0, 31),
							rr(1, 32));
		/* 12-bit pseudo colour (§4.2): a table, or the Id's */
		int ps = rr(0, 5);
		style |= ps == 0 ? TB_POLYLINE_STYLE_PSEUDO |
				   TB_POLYLINE_STYLE_PSEUDO_TABLE(rr(0, 15))
			 : ps == 1 ? TB_POLYLINE_STYLE_PSEUDO_WID : 0;
		tb_line_seg seg[4];
		uint32_t n = (uint32_t)rr(1, 4);
		int x0, y0, x1, y1;
		rand_point(&x0, &y0);
		for (uint32_t k = 0; k < n; k++) {
			int c0[3], c1[3];
			for (int c = 0; c < 3; c++) {
				c0[c] = rr(0, 255);
				c1[c] = rr(0, 255);
			}
			x1 = x0 + rr(-25, 25);
			y1 = y0 + rr(-25, 25);
			x1 = x1 < RX ? RX : x1 >= RX + RW ? RX + RW - 1 : x1;
			y1 = y1 < RY ? RY : y1 >= RY + RH ? RY + RH - 1 : y1;
			tb_line_setup(&seg[k], x0, y0, x1, y1,
				      4 + filter / 65536.0, c0, c1, rnd(), rnd());
			x0 = x1;
			y0 = y1;
		}
		tb_emit_polyline(cb, flags, style, filter, seg, n);
		return "POLYLINE";
	}
	case 12:
		return rand_table_load(cb, p);
	case 13: {
		enum tb_pattern_style st = (enum tb_pattern_style)rr(0, 2);
		uint32_t slot = (uint32_t)rr(0, 7), ox = (uint32_t)rr(0, 31),
			 oy = (uint32_t)rr(0, 31), rx = (uint32_t)rr(1, 32),
			 ry = (uint32_t)rr(1, 32);
		if (rr(0, 1)) {
			/* a PATTERN list (TB_PATTERN_LIST) of 1..4 */
			int n = rr(1, 4);
			for (int k = 0; k < n; k++) {
				rand_rect(&x, &y, &w, &h, 60, 40);
				tb_emit_pattern_join(cb, st, x, y, w, h, slot,
						     ox, oy, rx, ry);
			}
			return "PATTERN list";
		}
		rand_rect(&x, &y, &w, &h, 60, 40);
		tb_emit_pattern(cb, st, x, y, w, h, slot, ox, oy, rx, ry);
		return "PATTERN";
	}
	case 0:
		if (rr(0, 1)) {
			/* a FILL_RECT list (TB_FILL_LIST) of 1..4 */
			int n = rr(1, 4);
			for (int k = 0; k < n; k++) {
				rand_rect(&x, &y, &w, &h, 60, 40);
				tb_emit_fill_rect_join(cb, x, y, w, h);
			}
			return "FILL_RECT list";
		}
		rand_rect(&x, &y, &w, &h, 60, 40);
		tb_emit_fill_rect(cb, x, y, w, h);
		return "FILL_RECT";
	case 1: {
		int32_t s[24];
		uint32_t n = (uint32_t)rr(1, 8);
		for (uint32_t k = 0; k < n; k++) {
			rand_rect(&x, &y, &w, &h, 50, 0);
			s[3 * k] = x;
			s[3 * k + 1] = y;
			s[3 * k + 2] = w;
		}
		tb_emit_spans(cb, s, n);
		return "SPANS";
	}
	case 2: {
		int x1, y1;
		if (rr(0, 1)) {
			/* a LINE list (TB_LINE_LIST) of 1..4 lines, as the
			 * X server sends them */
			int n = rr(1, 4);
			for (int k = 0; k < n; k++) {
				rand_point(&x, &y);
				rand_point(&x1, &y1);
				/* some along an axis, as the server sends
				 * horizontal and vertical lines into an open
				 * list (the board's closed-form case) */
				switch (rr(0, 5)) {
				case 0:
					y1 = y;
					break;
				case 1:
					x1 = x;
					break;
				}
				/* some styled (§4.4), every array loaded */
				uint32_t rep = (uint32_t)rr(1, 1024);
				uint32_t st = rr(0, 2) ? 0 :
					TB_LINE_STYLE_BITS(rr(0, 7),
							   rr(0, (int)rep - 1),
							   rep) |
					(rr(0, 1) ? TB_LINE_STYLE_DOUBLE : 0);
				tu_emit_bres_line_styled(cb, x, y, x1, y1,
							 rr(0, 1), st);
			}
			return "LINE list";
		}
		rand_point(&x, &y);
		rand_point(&x1, &y1);
		tu_emit_bres_line(cb, x, y, x1, y1, rr(0, 1));
		return "LINE";
	}
	case 3:
	case 4: {
		int n = rr(3, 4), v[4][2], rgb[3][3];
		uint32_t z[3];
		int cx = rr(RX + 30, RX + RW - 31), cy = rr(RY + 30, RY + RH - 31);
		int r = rr(1, 30);
		/* convex: points on a circle at increasing angles */
		double a0 = rr(0, 359) * 3.14159265 / 180;
		for (int k = 0; k < n; k++) {
			double a = a0 + k * (6.2831853 / n) +
				   rr(-20, 20) * 3.14159265 / 180;
			v[k][0] = cx + (int)(r * __builtin_cos(a));
			v[k][1] = cy + (int)(r * __builtin_sin(a));
		}
		bool flat = rr(0, 2) == 0;
		for (int k = 0; k < 3; k++) {
			for (int c = 0; c < 3; c++)
				rgb[k][c] = flat && k ? rgb[0][c] : rr(0, 255);
			z[k] = rnd();
		}
		uint32_t on = (uint32_t)rr(0, 15) & ((1u << n) - 1);
		if (rr(0, 1)) {
			tu_emit_poly(cb, n, (const int (*)[2])v, on,
				     (const int (*)[3])rgb, z);
			return n == 3 ? "TRIANGLE" : "QUAD";
		}
		/* ISA 2: a random shading mode over random attributes
		 * (texture coordinates up to 2^28, q up to 2^24) */
		uint32_t mode = (uint32_t)rr(0, 3) |
				TB_POLY_MODE_PSEUDO_TABLE(rr(0, 15)) |
				TB_POLY_MODE_TEXTURE_SLOT(rr(0, 7)) |
				(rr(0, 1) ? TB_POLY_MODE_ALPHA : 0) |
				(rr(0, 2) ? 0 : TB_POLY_MODE_ON_FG) |
				(rr(0, 2) ? 0 : TB_POLY_MODE_OVER) |
				(rr(0, 3) ? 0 : TB_POLY_MODE_UV_OUT) |
				TB_POLY_MODE_PASS(rr(0, 2) ? 0 : rr(1, 4));
		/* pseudo colour through the window Id's entry (§4.2) */
		if (TB_POLY_MODE_SHADE(mode) == TB_SHADE_PSEUDO && !rr(0, 2))
			mode = (mode & ~0xf0u) | TB_POLY_MODE_PSEUDO_WID;
		int64_t attr[5][3];
		for (int k = 0; k < 3; k++) {
			attr[0][k] = rnd() % (1u << 28);
			attr[1][k] = rnd() % (1u << 28);
			attr[2][k] = rnd() % (1u << 24);
			attr[3][k] = (int64_t)z[k] << 16;
			attr[4][k] = (int64_t)rr(-20, 280) * 65536;
		}
		tu_emit_poly_ext(cb, n, (const int (*)[2])v, on, mode, attr);
		return n == 3 ? "TRIANGLE ext" : "QUAD ext";
	}
	case 5: {
		rand_rect(&x, &y, &w, &h, 70, 20);
		uint32_t bitx = (uint32_t)rr(0, 40);
		uint32_t stride = (uint32_t)((bitx + (uint32_t)w + 7) / 8 +
					     (uint32_t)rr(0, 3));
		uint8_t *bits;
		uint32_t off = tb_data_alloc(cb, stride * (size_t)h + 1,
					     (void **)&bits);
		for (uint32_t k = 0; k < stride * (uint32_t)h; k++)
			bits[k] = (uint8_t)rnd();
		tb_emit_bitmap(cb, (uint32_t)rr(0, 3), x, y, w, h, off, stride,
			       bitx);
		return "BITMAP";
	}
	case 6: {
		rand_rect(&x, &y, &w, &h, 60, 40);
		int dx = x + rr(-8, 8), dy = y + rr(-6, 6);
		if (rr(0, 3) == 0) {
			dx = rr(RX, RX + RW - w);
			dy = rr(RY, RY + RH - h);
		}
		dx = dx < RX ? RX : dx > RX + RW - w ? RX + RW - w : dx;
		dy = dy < RY ? RY : dy > RY + RH - h ? RY + RH - h : dy;
		tb_emit_copy_area(cb, x, y, dx, dy, w, h);
		return "COPY_AREA";
	}
	case 7:
	case 8: {
		bool write = rr(0, 1);
		enum tb_dma_format f = (enum tb_dma_format)rr(0, 4);
		if (f == TB_DMA_3D_PHYSICAL) {
			int n = rr(0, 30);
			uint32_t *pt;
			uint32_t off = tb_data_alloc(cb, (size_t)n * 12,
						     (void **)&pt);
			for (int k = 0; k < n; k++) {
				rand_point(&x, &y);
				pt[3 * k] = (uint32_t)x | (uint32_t)y << 16;
				pt[3 * k + 1] = rnd();
				pt[3 * k + 2] = rnd();
			}
			tb_emit_dma(cb, write ? TB_OP_DMA_WRITE : TB_OP_DMA_READ,
				    f, 0, 0, n, 1, off, 12);
			return write ? "DMA_WRITE physical" : "DMA_READ physical";
		}
		rand_rect(&x, &y, &w, &h, 50, 30);
		uint32_t row = f == TB_DMA_2D_UNPACKED ? 4u * w
			     : f == TB_DMA_2D_PACKED8 ? (uint32_t)w
			     : f == TB_DMA_2D_PACKED1 ? (uint32_t)(w + 7) / 8
						      : 8u * w;
		uint32_t stride = row + (uint32_t)rr(0, 5);
		uint8_t *d;
		uint32_t off = tb_data_alloc(cb, (size_t)stride * h + 8,
					     (void **)&d);
		for (size_t k = 0; k < (size_t)stride * h + 8; k++)
			d[k] = (uint8_t)rnd();
		tb_emit_dma(cb, write ? TB_OP_DMA_WRITE : TB_OP_DMA_READ, f, x,
			    y, w, h, off, stride);
		return write ? "DMA_WRITE" : "DMA_READ";
	}
	case 9:
		rand_rect(&x, &y, &w, &h, 60, 40);
		tb_emit_clear(cb, (uint32_t)rr(0, 3), x, y, w, h);
		return "CLEAR";
	case 10:
		rand_rect(&x, &y, &w, &h, 40, 30);
		tb_emit_post_copy(cb, x, y, rr(0, 100), rr(0, 100), w, h);
		return "VIDEO post copy";
	default:
		tb_emit_fence(cb, rnd());
		return "FENCE";
	}
}

static uint64_t checksum(tb_board *b, const int *quads, int n)
{
	uint64_t h = 1469598103934665603ull;
	for (int q = 0; q < n; q++) {
		const uint32_t *d = tb_quadrant_data(b, quads[q]);
		const uint8_t *t = tb_quadrant_tags(b, quads[q]);
		for (size_t i = 0; i < (size_t)TB_QUAD_W * TB_QUAD_H; i++) {
			h = (h ^ d[i]) * 1099511628211ull;
			h = (h ^ t[i]) * 1099511628211ull;
		}
	}
	return h;
}

/* Two boards with the quadrants and tables of the random packets, the
 * same setup submitted to both. */
static void pair_open(struct pair *p_, tb_cmdbuf *cbp)
{
	struct pair p;
	char err[160];
	for (int k = 0; k < 2; k++) {
		tb_config cfg;
		tb_config_defaults(&cfg);
		cfg.path = k == 0 ? TB_PATH_REFERENCE : TB_PATH_FAST;
		p.b[k] = tb_board_create(&cfg, err, sizeof(err));
		assert_non_null(p.b[k]);
		p.quad[0] = tb_quadrant_alloc(p.b[k], TB_QUAD_RGBA, -1, err,
					      sizeof(err));
		p.quad[1] = tb_quadrant_alloc(p.b[k], TB_QUAD_Z, p.quad[0], err,
					      sizeof(err));
		p.quad[2] = tb_quadrant_alloc(p.b[k], TB_QUAD_RGBA, -1, err,
					      sizeof(err));
		p.quad[3] = tb_quadrant_alloc(p.b[k], TB_QUAD_TABLE, -1, err,
					      sizeof(err));
		assert_true(p.quad[0] >= 0 && p.quad[1] >= 0 && p.quad[2] >= 0 &&
			    p.quad[3] >= 0);
		tu_env t = { .b = p.b[k], .rgba = p.quad[0] };
		for (int q = 0; q < 4; q++)
			tu_pattern(&t, p.quad[q], 100 + (uint32_t)q);
	}
	tb_cmdbuf cb;
	tb_cmdbuf_init(&cb);
	tb_emit_reg(&cb, TB_REG_DST_QUAD, (uint32_t)p.quad[0]);
	tb_emit_reg(&cb, TB_REG_SRC_QUAD, (uint32_t)p.quad[0]);
	tb_emit_reg(&cb, TB_REG_Z_QUAD, (uint32_t)p.quad[1]);
	tb_emit_reg(&cb, TB_REG_BUILDUP_QUAD, (uint32_t)p.quad[2]);
	tb_emit_reg(&cb, TB_REG_BUILDUP2_QUAD, (uint32_t)p.quad[3]);
	/* some window Ids in both rgba quadrants' tag planes */
	tb_emit_reg(&cb, TB_REG_WRITE_EN, TB_WE_TAG);
	for (int k = 0; k < 40; k++) {
		int x, y, w, h;
		rand_rect(&x, &y, &w, &h, 80, 60);
		tb_emit_reg(&cb, TB_REG_TAG, (uint32_t)rr(0, 3));
		tb_emit_reg(&cb, TB_REG_DST_QUAD, (uint32_t)p.quad[k % 2 ? 2 : 0]);
		tb_emit_fill_rect(&cb, x, y, w, h);
	}
	tb_emit_reg(&cb, TB_REG_DST_QUAD, (uint32_t)p.quad[0]);
	tb_emit_reg(&cb, TB_REG_WRITE_EN, TB_WE_DATA);
	/* x^2 + y^2 over the table quadrant first (the tables below overwrite
	 * parts of it, the same on both boards), then every pattern array,
	 * so that any PATTERN packet is valid */
	tb_emit_table_load(&cb, TB_TABLE_XY2, 0, p.quad[3], 0, 0, 0);
	for (uint32_t k = 0; k < 8; k++) {
		uint32_t *d;
		uint32_t off = tb_data_alloc(&cb, 4096, (void **)&d);
		for (int i = 0; i < 1024; i++)
			d[i] = rr(0, 2) ? rnd() : 0;
		tb_emit_table_load(&cb, TB_TABLE_PATTERN, k, p.quad[3],
				   RX + 32 * (int)(k % 4), RY + 32 * (int)(k / 4),
				   off);
	}
	/* and every table an ISA 2 polygon may read, beyond the compared
	 * region (the final checksum covers them) */
	struct { enum tb_table_kind kind; uint32_t slot; int x, y, w; } tl[] = {
		{ TB_TABLE_INVERSE, 0, 300, 0, 64 },
		{ TB_TABLE_LOOKUP2D, 0, 400, 0, 256 },
		{ TB_TABLE_TEXTURE, 0, 700, 0, 256 },
		{ TB_TABLE_DEPTHCUE, 0, 0, 700, 256 },
		{ TB_TABLE_SQRT, 0, 300, 64, 64 },
	};
	for (size_t k = 0; k < sizeof(tl) / sizeof(tl[0]); k++) {
		uint32_t *d, n = (uint32_t)(tl[k].w * tl[k].w);
		uint32_t off = tb_data_alloc(&cb, (size_t)n * 4, (void **)&d);
		for (uint32_t i = 0; i < n; i++)
			d[i] = tl[k].kind == TB_TABLE_INVERSE
				? (i ? (1u << 24) / i : 0)
				: tl[k].kind == TB_TABLE_LOOKUP2D
				? rnd() & 0xffffff
				: tl[k].kind == TB_TABLE_DEPTHCUE
				? (rr(0, 3) ? rnd() & 0xff : 0)
				: tl[k].kind == TB_TABLE_SQRT ? rnd() & 0xffff
				: rnd();
		tb_emit_table_load(&cb, tl[k].kind, tl[k].slot, p.quad[3],
				   tl[k].x, tl[k].y, off);
	}
	for (uint32_t k = 0; k < 16 + 7 + 16; k++) {
		uint32_t *d;
		uint32_t off = tb_data_alloc(&cb, 4096 * 4, (void **)&d);
		for (uint32_t i = 0; i < 4096; i++)
			d[i] = rnd() & (k < 16 ? 0xffffffu
					: k < 23 ? ~0u : 0xffffu);
		tb_emit_table_load(&cb, k < 16 ? TB_TABLE_PSEUDO
				   : k < 23 ? TB_TABLE_TEXTURE
					    : TB_TABLE_SHADING,
				   k < 16 ? k : k < 23 ? k - 15 : k - 23,
				   p.quad[3], 64 * (int)(k % 16),
				   400 + 64 * (int)(k / 16), off);
	}
	/* the Ids the random WINDOW_ID takes, each on a pseudo-colour table */
	for (int wid = 0; wid < 4; wid++)
		tb_emit_wid_pseudo(&cb, wid, true, rr(0, 15));
	submit_both(&p, &cb, 0, "setup");
	compare(&p, 0, "setup");
	*p_ = p;
	*cbp = cb;
}

/* The register states the fast path has specialised loops for
 * (pl_span.c, render_fast_poly.c): GXcopy, full plane mask, the clip
 * mask on or off, z LESS / LEQUAL / off, z writes on or off, and every
 * instruction drawn under them. */
static void table1_regs(tb_cmdbuf *cb)
{
	static const uint32_t zf[] = { TB_Z_LESS, TB_Z_LEQUAL, TB_Z_ALWAYS };
	tb_emit_reg(cb, TB_REG_ROP, TB_ROP_COPY);
	tb_emit_reg(cb, TB_REG_PLANEMASK, 0xffffffffu);
	tb_emit_reg(cb, TB_REG_ZFUNC, zf[rr(0, 2)]);
	tb_emit_reg(cb, TB_REG_CLIP_MODE, rr(0, 3) ? TB_CLIP_DST : 0);
	tb_emit_reg(cb, TB_REG_WINDOW_ID, (uint32_t)rr(0, 3));
	tb_emit_reg(cb, TB_REG_WRITE_EN,
		    rr(0, 1) ? TB_WE_DATA | TB_WE_Z : TB_WE_DATA);
	if (rr(0, 3) == 0)
		tb_emit_reg(cb, TB_REG_CLEAR_Z, rnd());
	if (rr(0, 3) == 0)
		tb_emit_reg(cb, TB_REG_FG, rnd());
}

/* Wide rectangles (the specialised runs work in chunks of 64 pixels,
 * wider than rand_instr's): a fill, a clear or an area copy across most
 * of the work region, over window Ids that cover whole chunks or not. */
static const char *wide_instr(tb_cmdbuf *cb)
{
	int x, y, w, h;
	rand_rect(&x, &y, &w, &h, RW, 12);
	switch (rr(0, 2)) {
	case 0:
		tb_emit_fill_rect(cb, x, y, w, h);
		return "FILL_RECT wide";
	case 1:
		tb_emit_clear(cb, (uint32_t)rr(0, 3), x, y, w, h);
		return "CLEAR wide";
	default: {
		int sx = rr(RX, RX + RW - w), sy = rr(RY, RY + RH - h);
		tb_emit_copy_area(cb, sx, sy, x, y, w, h);
		return "COPY_AREA wide";
	}
	}
}

static void test_table1_states_agree(void **state)
{
	(void)state;
	struct pair p;
	tb_cmdbuf cb;
	rng_state = 0x243f6a8885a308d3ull;
	pair_open(&p, &cb);
	/* window 1 over most of the region, so that whole 64-pixel chunks
	 * are inside it, with the random Ids of pair_open here and there */
	tb_emit_reg(&cb, TB_REG_WRITE_EN, TB_WE_TAG);
	tb_emit_reg(&cb, TB_REG_CLIP_MODE, 0);
	tb_emit_reg(&cb, TB_REG_TAG, 1);
	tb_emit_fill_rect(&cb, RX, RY, RW, RH - 30);
	submit_both(&p, &cb, 0, "window 1");
	for (uint32_t n = 1; n <= NPACKETS / 2; n++) {
		table1_regs(&cb);
		uint64_t before = rng_state;
		const char *what = rr(0, 7) ? rand_instr(&cb, &p)
					    : wide_instr(&cb);
		submit_both(&p, &cb, n, what);
		compare(&p, n, what);
		if (rr(0, 2))
			continue;
		/* the same packet again: equal depths at every pixel, where
		 * LESS and LEQUAL differ */
		uint64_t after = rng_state;
		rng_state = before;
		what = rr(0, 7) ? rand_instr(&cb, &p) : wide_instr(&cb);
		rng_state = after;
		submit_both(&p, &cb, n, what);
		compare(&p, n, what);
	}
	assert_true(checksum(p.b[0], p.quad, 4) == checksum(p.b[1], p.quad, 4));
	tb_cmdbuf_fini(&cb);
	tb_board_destroy(p.b[0]);
	tb_board_destroy(p.b[1]);
}

/* The data, tags and z of quadrants A and Z in the box x, y, w, h. */
static void compare_box(struct pair *p, int x0, int y0, int w, int h,
			uint32_t n, const char *what)
{
	for (int q = 0; q < 2; q++) {
		const uint32_t *d0 = tb_quadrant_data(p->b[0], p->quad[q]);
		const uint32_t *d1 = tb_quadrant_data(p->b[1], p->quad[q]);
		const uint8_t *t0 = tb_quadrant_tags(p->b[0], p->quad[q]);
		const uint8_t *t1 = tb_quadrant_tags(p->b[1], p->quad[q]);
		for (int y = y0; y < y0 + h; y++)
			for (int x = x0; x < x0 + w; x++) {
				size_t i = (size_t)y * TB_QUAD_W + x;
				if (d0[i] != d1[i] || t0[i] != t1[i])
					fail_msg("packet %u (%s): quadrant %d "
						 "pixel %d,%d is %08x tag %u, "
						 "reference %08x tag %u", n,
						 what, q, x, y, d1[i], t1[i],
						 d0[i], t0[i]);
			}
	}
}

/* Shaded, z-buffered polygons and spheres at the quadrant's four corners
 * under the specialised states: the last pixels of the plane, where the
 * eight-pixel loops (pl_span_avx2.c, render_fast_sphere_avx2.c) stop
 * reading whole chunks, and rows that start at x = 0 or end at x = 1279. */
static void test_plane_corners_agree(void **state)
{
	(void)state;
	struct pair p;
	tb_cmdbuf cb;
	rng_state = 0x13198a2e03707344ull;
	pair_open(&p, &cb);
	static const int corner[4][2] = { { 0, 0 }, { TB_QUAD_W - 1, 0 },
		{ 0, TB_QUAD_H - 1 }, { TB_QUAD_W - 1, TB_QUAD_H - 1 } };
	const int S = 48;
	/* window Ids at the corners, the clip mask's test */
	tb_emit_reg(&cb, TB_REG_WRITE_EN, TB_WE_TAG);
	tb_emit_reg(&cb, TB_REG_CLIP_MODE, 0);
	for (int c = 0; c < 4; c++)
		for (int k = 0; k < 6; k++) {
			int w = rr(1, S), h = rr(1, S);
			int x = corner[c][0] ? TB_QUAD_W - w : 0;
			int y = corner[c][1] ? TB_QUAD_H - h : 0;
			tb_emit_reg(&cb, TB_REG_TAG, (uint32_t)rr(0, 3));
			tb_emit_fill_rect(&cb, x, y, w, h);
		}
	submit_both(&p, &cb, 0, "corner Ids");
	for (uint32_t n = 1; n <= 2000; n++) {
		table1_regs(&cb);
		int c = rr(0, 3), nv = rr(3, 4), v[4][2], rgb[3][3];
		uint32_t z[3];
		double a0 = rr(0, 359) * 3.14159265 / 180;
		int r = rr(1, 40);
		/* the centre within r of the corner: some vertices outside
		 * the quadrant, clipped by the box */
		int cx = corner[c][0] ? TB_QUAD_W - 1 - rr(0, r)
				      : rr(0, r);
		int cy = corner[c][1] ? TB_QUAD_H - 1 - rr(0, r)
				      : rr(0, r);
		for (int k = 0; k < nv; k++) {
			double a = a0 + k * (6.2831853 / nv);
			v[k][0] = cx + (int)(r * __builtin_cos(a));
			v[k][1] = cy + (int)(r * __builtin_sin(a));
			v[k][0] = v[k][0] < 0 ? 0 : v[k][0] > TB_QUAD_W - 1
					    ? TB_QUAD_W - 1 : v[k][0];
			v[k][1] = v[k][1] < 0 ? 0 : v[k][1] > TB_QUAD_H - 1
					    ? TB_QUAD_H - 1 : v[k][1];
		}
		for (int k = 0; k < 3; k++) {
			for (int ch = 0; ch < 3; ch++)
				rgb[k][ch] = rr(0, 255);
			z[k] = rnd();
		}
		const char *what = "corner polygon";
		if (rr(0, 2)) {
			tu_emit_poly(&cb, nv, (const int (*)[2])v,
				     (uint32_t)rr(0, 15) & ((1u << nv) - 1),
				     (const int (*)[3])rgb, z);
		} else {
			/* a sphere over the corner (the box clipped to the
			 * quadrant), every shading mode */
			tb_sphere sp;
			double l[3] = { 0.2, -0.3, 0.93 };
			double hv[3] = { -0.1, 0.1, 0.99 };
			tb_sphere_setup(&sp, cx + rr(0, 15) / 16.0,
					cy + rr(0, 15) / 16.0, rr(10, 300) / 10.0,
					rnd() >> 1, rnd() >> 4, l, hv, rnd(),
					rr(0, 15), rr(0, 15));
			tb_emit_sphere(&cb, (uint32_t)rr(0, 3), &sp);
			what = "corner sphere";
		}
		submit_both(&p, &cb, n, what);
		compare_box(&p, corner[c][0] ? TB_QUAD_W - 2 * S : 0,
			    corner[c][1] ? TB_QUAD_H - 2 * S : 0, 2 * S, 2 * S,
			    n, what);
	}
	assert_true(checksum(p.b[0], p.quad, 4) == checksum(p.b[1], p.quad, 4));
	tb_cmdbuf_fini(&cb);
	tb_board_destroy(p.b[0]);
	tb_board_destroy(p.b[1]);
}

static void test_random_packets_agree(void **state)
{
	(void)state;
	struct pair p;
	tb_cmdbuf cb;
	rng_state = 0x9e3779b97f4a7c15ull;
	pair_open(&p, &cb);
	uint64_t ops[TB_OP_COUNT] = { 0 };
	for (uint32_t n = 1; n <= NPACKETS; n++) {
		rand_regs(&cb, &p);
		const char *what = rand_instr(&cb, &p);
		submit_both(&p, &cb, n, what);
		compare(&p, n, what);
	}
	tb_stats st;
	tb_stats_get(p.b[1], &st);
	for (int op = 0; op < TB_OP_COUNT; op++)
		ops[op] = st.instructions[op];
	static const int needed[] = { TB_OP_LOAD_REG, TB_OP_FILL_RECT,
		TB_OP_SPANS, TB_OP_LINE, TB_OP_TRIANGLE, TB_OP_QUAD,
		TB_OP_BITMAP, TB_OP_COPY_AREA, TB_OP_DMA_WRITE, TB_OP_DMA_READ,
		TB_OP_CLEAR, TB_OP_FENCE, TB_OP_VIDEO, TB_OP_TABLE_LOAD,
		TB_OP_PATTERN, TB_OP_POLYLINE, TB_OP_SPHERE, TB_OP_COMPUTE };
	for (size_t k = 0; k < sizeof(needed) / sizeof(needed[0]); k++)
		if (ops[needed[k]] < 50)
			fail_msg("only %llu %s packets were exercised",
				 (unsigned long long)ops[needed[k]],
				 tb_opcode_name((uint32_t)needed[k]));
	/* the ISA 2 modes and PCEs were reached too */
	static const int pces[] = { TB_PCE_DRAW_PSEUDO, TB_PCE_DRAW_TEXTURE,
		TB_PCE_DRAW_LOOKUP2D, TB_PCE_PATTERN_TILE, TB_PCE_TABLE_GEN,
		TB_PCE_DRAW_DEPTHCUE, TB_PCE_DRAW_AALINE, TB_PCE_DRAW_SPHERE,
		TB_PCE_COMPUTE_MAC, TB_PCE_COMPUTE_PASS, TB_PCE_COMPOSITE };
	for (size_t k = 0; k < sizeof(pces) / sizeof(pces[0]); k++)
		if (st.pce_runs[pces[k]] < (pces[k] == TB_PCE_TABLE_GEN ? 2 : 50))
			fail_msg("only %llu %s PCE runs were exercised",
				 (unsigned long long)st.pce_runs[pces[k]],
				 tb_pce_name((enum tb_pce)pces[k]));
	print_message("%llu packets, %llu pixels written, %llu IPE cycles on "
		      "IPE 0 agreed\n", (unsigned long long)st.packets,
		      (unsigned long long)st.ipe_pixels[0] * TB_NUM_IPES,
		      (unsigned long long)st.ipe_cycles[0]);
	assert_true(checksum(p.b[0], p.quad, 4) == checksum(p.b[1], p.quad, 4));
	/* the display quadrant, through the monitor image */
	static uint32_t img[2][TB_QUAD_W * TB_QUAD_H];
	tb_video_scanout(p.b[0], img[0], TB_QUAD_W);
	tb_video_scanout(p.b[1], img[1], TB_QUAD_W);
	assert_memory_equal(img[0], img[1], sizeof(img[0]));
	tb_cmdbuf_fini(&cb);
	tb_board_destroy(p.b[0]);
	tb_board_destroy(p.b[1]);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_random_packets_agree),
		cmocka_unit_test(test_table1_states_agree),
		cmocka_unit_test(test_plane_corners_agree),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

/*
 * The board fuzzer's packet maker: one packet of docs/isa.md's layouts per
 * call, decoded from the input at one of four levels of randomness (see
 * fzb.h), ISA 2's TABLE_LOAD, PATTERN, COMPUTE, SPHERE and POLYLINE
 * included. Level 0 keeps every primitive small (at most 16 pixels a side)
 * so that millions of packets run in minutes; levels 1 and 2 use edge
 * values (0, -1, 1279, 1280, 1024, INT_MIN, INT_MAX, the data buffer's
 * end) that the IOP's checks must refuse or accept exactly.
 */
#include <string.h>

#include "fzb.h"

uint8_t fzb_u8(fzb_in *in)
{
	return in->pos < in->n ? in->p[in->pos++] : 0;
}

uint32_t fzb_u32(fzb_in *in)
{
	uint32_t v = 0;

	for (int i = 0; i < 4; i++)
		v |= (uint32_t)fzb_u8(in) << (8 * i);
	return v;
}

int fzb_done(const fzb_in *in)
{
	return in->pos >= in->n;
}

/* 0..n-1 from as few input bytes as n needs */
static uint32_t below(fzb_in *in, uint32_t n)
{
	uint32_t v;

	if (n <= 1)
		return 0;
	v = fzb_u8(in);
	if (n > 256)
		v |= (uint32_t)fzb_u8(in) << 8;
	if (n > 65536)
		v |= (uint32_t)fzb_u8(in) << 16 | (uint32_t)fzb_u8(in) << 24;
	return v % n;
}

static int put(fzb_buf *buf, const uint32_t *w, size_t n)
{
	if (buf->ncmd + n > FZB_MAX_WORDS)
		return 0;
	memcpy(buf->cmd + buf->ncmd, w, n * sizeof(*w));
	buf->ncmd += n;
	return 1;
}

/* n bytes of the input appended to the data buffer; its offset, or the
 * buffer's end when full (the packet then refers past it) */
static uint32_t data_add(fzb_in *in, fzb_buf *buf, size_t n)
{
	size_t off = (buf->ndata + 3) & ~(size_t)3;

	if (off + n > FZB_MAX_DATA)
		return (uint32_t)buf->ndata;
	memset(buf->data + buf->ndata, 0, off - buf->ndata);
	for (size_t i = 0; i < n; i++)
		buf->data[off + i] = fzb_u8(in);
	buf->ndata = off + n;
	return (uint32_t)off;
}

/* an edge value for a parameter word */
static uint32_t edge(fzb_in *in, const fzb_buf *buf)
{
	static const uint32_t v[] = {
		0, 1, 2, 15, 16, 1023, 1024, 1025, 1279, 1280, 1281, 0xffffffffu,
		0xfffffffeu, 0x7fffffffu, 0x80000000u, 0xffff, 0x10000, 0x8000,
	};
	uint8_t k = fzb_u8(in);

	if (k < 18)
		return v[k];
	if (k < 22)
		return (uint32_t)buf->ndata - (k - 18);
	if (k < 200)
		return k & 31;
	return fzb_u32(in);
}

static void linfn(uint32_t *w, int64_t a, int64_t b, int64_t c)
{
	int64_t f[3] = { a, b, c };

	for (int i = 0; i < 3; i++) {
		w[2 * i] = (uint32_t)(uint64_t)f[i];
		w[2 * i + 1] = (uint32_t)((uint64_t)f[i] >> 32);
	}
}

/* x, y, w, h of a rectangle of at most 16x16 inside the quadrant */
static void small_rect(fzb_in *in, uint32_t *w)
{
	w[0] = below(in, TB_QUAD_W - 16);
	w[1] = below(in, TB_QUAD_H - 16);
	w[2] = below(in, 17);
	w[3] = below(in, 17);
}

static void reg_value(fzb_in *in, uint32_t *w)
{
	static const uint32_t limit[TB_REG_COUNT] = {
		0, 0, 0, 16, TB_Z_COUNT, 4, 16, 16, 8, 3, 3, 3, 16, 0, 5, 5,
	};

	w[0] = below(in, TB_REG_COUNT);
	w[1] = limit[w[0]] ? below(in, limit[w[0]]) : fzb_u32(in);
	/* mostly fzb_run's quadrants: rgba 0 drawn and read, depth 1,
	 * buildup 3 and 4 */
	if (w[0] >= TB_REG_DST_QUAD && w[0] <= TB_REG_Z_QUAD && below(in, 8))
		w[1] = w[0] == TB_REG_Z_QUAD;
	else if (w[0] >= TB_REG_BUILDUP_QUAD && below(in, 8)) /* 3 and 4 */
		w[1] = 3 + (w[0] == TB_REG_BUILDUP2_QUAD);
}

static void poly_small(fzb_in *in, uint32_t *w, int nedges)
{
	int pts[4][2];
	uint32_t *f = w + 5;

	small_rect(in, w + 1);
	for (int i = 0; i < 4; i++) {
		pts[i][0] = (int)w[1] + (int)below(in, w[3] + 1);
		pts[i][1] = (int)w[2] + (int)below(in, w[4] + 1);
	}
	for (int i = 0; i < nedges; i++, f += TB_LINFN_WORDS) {
		const int *p = pts[i], *q = pts[(i + 1) % nedges];
		tb_linfn e = tb_edge_through(p[0], p[1], q[0], q[1]);

		linfn(f, e.a, e.b, e.c);
	}
	for (int i = 0; i < 4; i++, f += TB_LINFN_WORDS)
		linfn(f, (int8_t)fzb_u8(in), (int8_t)fzb_u8(in),
		      (int64_t)fzb_u8(in) << 16);
}

static size_t dma_small(fzb_in *in, fzb_buf *buf, uint32_t *w, uint32_t op)
{
	static const uint32_t bpp[TB_DMA_FORMAT_COUNT] = { 32, 8, 1, 64, 96 };
	uint32_t fmt = below(in, TB_DMA_FORMAT_COUNT);
	uint32_t rowbytes, rows;

	small_rect(in, w + 1);
	w[3] = 1 + below(in, 8);
	w[4] = 1 + below(in, 8);
	if (fmt == TB_DMA_3D_PHYSICAL)
		w[4] = 1;
	rowbytes = (w[3] * bpp[fmt] + 7) / 8;
	rows = w[4];
	w[6] = rowbytes;
	if (fmt == TB_DMA_3D_PHYSICAL)
		w[6] = 12;
	w[5] = data_add(in, buf, (size_t)rowbytes * rows);
	if (fmt == TB_DMA_3D_PHYSICAL && w[5] + rowbytes <= buf->ndata)
		for (uint32_t p = 0; p < w[3]; p++) { /* points in the quadrant */
			uint32_t xy = below(in, TB_QUAD_W) |
				      below(in, TB_QUAD_H) << 16;

			memcpy(buf->data + w[5] + 12 * p, &xy, 4);
		}
	w[0] = TB_HDR(op, fmt, TB_DMA_WORDS);
	return TB_DMA_WORDS;
}

/* ISA 2 packets (docs/isa.md): fzb_run loads the XY2 table and pattern
 * slot 0 into its table quadrant (id 2) before the program runs */
static size_t pattern_small(fzb_in *in, uint32_t *w)
{
	small_rect(in, w + 1);
	w[5] = below(in, 4) ? 0 : below(in, 8);
	w[6] = below(in, 32) | below(in, 32) << 16;
	w[7] = (1 + below(in, 32)) | (1 + below(in, 32)) << 16;
	w[0] = TB_HDR(TB_OP_PATTERN, below(in, TB_PATTERN_STYLE_COUNT),
		      TB_PATTERN_WORDS);
	return TB_PATTERN_WORDS;
}

static size_t compute_small(fzb_in *in, fzb_buf *buf, uint32_t *w)
{
	static const uint32_t arg_limit[TB_COMPUTE_OP_COUNT] = {
		TB_PD_COUNT, 0, 0, 0, 65536, 0, 256, 0, 0,
	};
	uint32_t op = below(in, TB_COMPUTE_OP_COUNT);

	small_rect(in, w + 1);
	w[5] = below(in, TB_SRC_COUNT);
	w[6] = below(in, TB_QUAD_W - 16);
	w[7] = below(in, TB_QUAD_H - 16);
	if (w[5] == TB_SRC_DATA) {
		w[7] = 4 * w[3];
		w[6] = data_add(in, buf, (size_t)w[7] * w[4]);
	}
	w[8] = arg_limit[op] ? below(in, arg_limit[op]) : 0;
	w[0] = TB_HDR(TB_OP_COMPUTE, op, TB_COMPUTE_WORDS);
	return TB_COMPUTE_WORDS;
}

/* COMPOSITE (ISA 3): a random operator over a small rectangle, the
 * source and mask solid, in the data buffer (any format, repeat, offsets
 * off the image) or a rectangle of SRC_QUAD; component alpha sometimes */
static void composite_operand(fzb_in *in, fzb_buf *buf, uint32_t *byte,
			      uint32_t *w, int mask)
{
	uint32_t kind = below(in, 4), fmt = below(in, TB_CFMT_COUNT);
	uint32_t iw = 1 + below(in, 24), ih = 1 + below(in, 24);
	if (!mask && kind == TB_CMP_NONE)
		kind = TB_CMP_SOLID;
	if (kind == TB_CMP_SOLID)
		fmt = TB_CFMT_A8R8G8B8;
	if (kind == TB_CMP_QUAD)
		fmt = below(in, 2);
	*byte = TB_COMPOSITE_OPERAND(kind, fmt, below(in, 2));
	w[0] = w[1] = w[2] = 0;
	w[3] = (uint32_t)((int32_t)below(in, 40) - 10);
	w[4] = (uint32_t)((int32_t)below(in, 40) - 10);
	if (kind == TB_CMP_SOLID) {
		w[0] = fzb_u8(in) * 0x01010101u;
	} else if (kind == TB_CMP_DATA) {
		uint32_t row = fmt == TB_CFMT_A1 ? (iw + 7) / 8
			       : fmt == TB_CFMT_A8 ? iw : 4 * iw;
		w[1] = row;
		w[0] = data_add(in, buf, (size_t)row * ih);
		w[2] = iw | ih << 16;
	} else if (kind == TB_CMP_QUAD) {
		w[0] = below(in, TB_QUAD_W - 24);
		w[1] = below(in, TB_QUAD_H - 24);
		w[2] = iw | ih << 16;
	}
}

static size_t composite_small(fzb_in *in, fzb_buf *buf, uint32_t *w)
{
	uint32_t sb, mb;
	small_rect(in, w + 1);
	composite_operand(in, buf, &sb, w + 6, 0);
	composite_operand(in, buf, &mb, w + 11, 1);
	w[5] = TB_COMPOSITE_FORMATS(below(in, 2), sb, mb,
				    (mb & 3u) != TB_CMP_NONE && below(in, 2));
	w[0] = TB_HDR(TB_OP_COMPOSITE, below(in, TB_RENDER_OP_COUNT),
		      TB_COMPOSITE_WORDS);
	return TB_COMPOSITE_WORDS;
}

static size_t table_load(fzb_in *in, fzb_buf *buf, uint32_t *w)
{
	w[1] = below(in, 8);                  /* pattern slot */
	w[2] = 2;                             /* fzb_run's table quadrant */
	w[3] = 32 * below(in, TB_QUAD_W / 32);
	w[4] = 32 * below(in, TB_QUAD_H / 32);
	w[5] = data_add(in, buf, 32 * 32 * 4);
	w[0] = TB_HDR(TB_OP_TABLE_LOAD, TB_TABLE_PATTERN, TB_TABLE_LOAD_WORDS);
	return TB_TABLE_LOAD_WORDS;
}

/* a small signed coefficient scaled by 2^shift */
static int64_t small_coef(fzb_in *in, int shift)
{
	return (int64_t)(int8_t)fzb_u8(in) * ((int64_t)1 << shift);
}

static size_t sphere_small(fzb_in *in, uint32_t *w)
{
	uint32_t *f = w + 7;

	small_rect(in, w + 1);
	w[5] = fzb_u8(in) << 8;            /* k, 16.16 fraction */
	w[6] = 0;
	linfn(f, small_coef(in, 8), small_coef(in, 8), small_coef(in, 20));
	linfn(f + 6, small_coef(in, 16), small_coef(in, 16), small_coef(in, 40));
	f[12] = fzb_u8(in) << 8;           /* zr */
	linfn(f + 13, small_coef(in, 8), small_coef(in, 8), small_coef(in, 20));
	f[19] = fzb_u8(in);                /* nlz */
	linfn(f + 20, small_coef(in, 8), small_coef(in, 8), small_coef(in, 20));
	f[26] = fzb_u8(in);                /* nhz */
	f[27] = fzb_u32(in);               /* colour */
	f[28] = below(in, 16) | below(in, 16) << 4;
	w[0] = TB_HDR(TB_OP_SPHERE, below(in, 4) ? 0 : below(in, 4),
		      TB_SPHERE_WORDS);
	return TB_SPHERE_WORDS;
}

/* a COMPACT polyline of one or two segments in small boxes */
static size_t polyline_small(fzb_in *in, uint32_t *w)
{
	uint32_t n = 1 + below(in, 2), *q = w + 4;

	w[1] = n;
	w[2] = 0;
	w[3] = (1 + below(in, 4)) << 14;      /* filter radius 0.25..1 */
	for (uint32_t i = 0; i < n; i++, q += TB_POLYLINE_CSEG_WORDS) {
		static const int32_t axis[4][2] = {
			{ 65536, 0 }, { -65536, 0 }, { 0, 65536 }, { 0, -65536 },
		};
		const int32_t *d = axis[below(in, 4)];

		q[0] = (8 + below(in, TB_QUAD_W - 32)) |
		       (8 + below(in, TB_QUAD_H - 32)) << 16;
		q[1] = below(in, 17) | below(in, 17) << 16;
		for (int k = 0; k < 18; k++)
			q[2 + k] = (uint32_t)(int32_t)small_coef(in, 12);
		q[2] = (uint32_t)d[0]; /* d normalised: A^2 + B^2 = 2^32 */
		q[3] = (uint32_t)d[1];
		linfn(q + 20, small_coef(in, 16), small_coef(in, 16),
		      small_coef(in, 40));
	}
	w[0] = TB_HDR(TB_OP_POLYLINE,
		      TB_POLYLINE_COMPACT | below(in, 3) |
			      (below(in, 4) ? 0 : below(in, 4) << 2),
		      TB_POLYLINE_CWORDS(n));
	return TB_POLYLINE_CWORDS(n);
}

/* Level 0: a well-formed packet; returns its length in words */
static size_t packet_valid(fzb_in *in, fzb_buf *buf, uint32_t *w,
			   int spheres)
{
	uint32_t op = below(in, TB_OP_COUNT);

	if (op == TB_OP_SPHERE && !spheres) /* its tables are not loaded */
		op = TB_OP_FILL_RECT;
	switch (op) {
	case TB_OP_PATTERN:
		return pattern_small(in, w);
	case TB_OP_COMPUTE:
		return compute_small(in, buf, w);
	case TB_OP_TABLE_LOAD:
		return table_load(in, buf, w);
	case TB_OP_COMPOSITE:
		return composite_small(in, buf, w);
	case TB_OP_SPHERE:
		return sphere_small(in, w);
	case TB_OP_POLYLINE:
		return polyline_small(in, w);
	case TB_OP_LOAD_REG: {
		uint32_t n = 1 + below(in, 3);

		for (uint32_t i = 0; i < n; i++)
			reg_value(in, w + 1 + 2 * i);
		w[0] = TB_HDR(op, 0, 1 + 2 * n);
		return 1 + 2 * n;
	}
	case TB_OP_FILL_RECT:
	case TB_OP_CLEAR:
		small_rect(in, w + 1);
		w[0] = TB_HDR(op, op == TB_OP_CLEAR ? 1 + below(in, 3) : 0, 5);
		return 5;
	case TB_OP_SPANS: {
		uint32_t n = 1 + below(in, 4);

		w[1] = n;
		for (uint32_t i = 0; i < n; i++) {
			small_rect(in, w + 2 + 3 * i);
			w[2 + 3 * i + 2] = below(in, 17);
		}
		w[0] = TB_HDR(op, 0, 2 + 3 * n);
		return 2 + 3 * n;
	}
	case TB_OP_LINE:
		w[1] = 20 + below(in, TB_QUAD_W - 40);
		w[2] = 20 + below(in, TB_QUAD_H - 40);
		w[3] = below(in, 17);
		for (int i = 4; i < 7; i++)
			w[i] = (uint32_t)((int)below(in, 129) - 64);
		w[0] = TB_HDR(op, below(in, 16), TB_LINE_WORDS);
		return TB_LINE_WORDS;
	case TB_OP_TRIANGLE:
	case TB_OP_QUAD: {
		int ne = op == TB_OP_TRIANGLE ? 3 : 4;

		poly_small(in, w, ne);
		w[0] = TB_HDR(op, below(in, 1u << ne), TB_POLY_WORDS(ne));
		return TB_POLY_WORDS(ne);
	}
	case TB_OP_BITMAP:
		small_rect(in, w + 1);
		w[6] = 4;
		w[7] = below(in, 9);
		w[5] = data_add(in, buf, 4 * 16 + 4);
		w[0] = TB_HDR(op, below(in, 4), TB_BITMAP_WORDS);
		return TB_BITMAP_WORDS;
	case TB_OP_COPY_AREA:
		small_rect(in, w + 1);
		small_rect(in, w + 3);
		w[0] = TB_HDR(op, 0, TB_COPY_WORDS);
		return TB_COPY_WORDS;
	case TB_OP_DMA_WRITE:
	case TB_OP_DMA_READ:
		return dma_small(in, buf, w, op);
	case TB_OP_FENCE:
		w[1] = fzb_u32(in);
		w[0] = TB_HDR(op, 0, TB_FENCE_WORDS);
		return TB_FENCE_WORDS;
	case TB_OP_VIDEO: {
		uint32_t sub = below(in, TB_VIDEO_OP_COUNT);
		static const uint32_t len[TB_VIDEO_OP_COUNT] = { 5, 3, 7, 2, 6, 4 };

		w[1] = below(in, 3);
		w[2] = below(in, TB_NUM_CMAPS);
		w[3] = below(in, 256);
		w[4] = below(in, 256);
		if (sub == TB_VIDEO_WID_SELECT) {
			w[1] = below(in, TB_NUM_WIDS);
		} else if (sub == TB_VIDEO_POST_COPY) {
			small_rect(in, w + 1);
			small_rect(in, w + 3);
		} else if (sub == TB_VIDEO_REFRESH_RATE) {
			w[1] = 1000 + below(in, 239001);
		} else if (sub == TB_VIDEO_WID_ATTR) {
			w[1] = below(in, TB_NUM_WIDS);
			w[3] = below(in, TB_PIXFMT_COUNT);
			w[4] = below(in, 4);
			w[5] = below(in, TB_NUM_DISPLAY_BUFFERS);
		}
		w[0] = TB_HDR(op, sub, len[sub]);
		return len[sub];
	}
	default:
		w[0] = TB_HDR(TB_OP_NOP, 0, 1);
		return 1;
	}
}

/* Level 1 (lie = 0) and 2: a valid packet's opcode and length with edge
 * parameters, random flags; at level 2 the length field lies. */
static size_t packet_edges(fzb_in *in, fzb_buf *buf, uint32_t *w, int lie,
			   int spheres)
{
	size_t n = packet_valid(in, buf, w, spheres);
	uint32_t op = TB_HDR_OP(w[0]), flags = TB_HDR_FLAGS(w[0]);
	uint32_t len = (uint32_t)n;

	for (size_t i = 1; i < n; i++)
		if (fzb_u8(in) < 96)
			w[i] = edge(in, buf);
	if (fzb_u8(in) < 64)
		flags = fzb_u8(in);
	if (lie) {
		static const int32_t d[] = { -1, 1, -2, 2, -3 };
		uint8_t k = fzb_u8(in);

		if (k < 5)
			len = (uint32_t)((int32_t)len + d[k]);
		else if (k < 7)
			len = k == 5 ? 0 : 0xffff;
		else
			len = fzb_u8(in) & 63;
		len &= 0xffff;
	}
	w[0] = TB_HDR(op, flags, len);
	return n;
}

/* Level 3: random words, a random header */
static size_t packet_random(fzb_in *in, uint32_t *w)
{
	size_t n = 1 + below(in, 16);

	for (size_t i = 0; i < n; i++)
		w[i] = fzb_u8(in) < 128 ? fzb_u32(in) : fzb_u8(in);
	if (fzb_u8(in) < 200) /* a plausible opcode and length */
		w[0] = TB_HDR(below(in, TB_OP_COUNT + 2), fzb_u8(in), n);
	return n;
}

void fzb_packet(fzb_in *in, fzb_buf *buf, int mix)
{
	/* the share of levels 1, 2, 3 out of 256, by mix */
	static const uint8_t share[4][3] = {
		{ 1, 1, 1 }, { 4, 2, 2 }, { 12, 6, 6 }, { 48, 32, 24 },
	};
	const uint8_t *sh = share[mix & 3];
	int spheres = mix & FZB_SPHERES;
	uint32_t w[64];
	int k = fzb_u8(in);
	size_t n;

	if (k < sh[0])
		n = packet_edges(in, buf, w, 0, spheres);
	else if ((k -= sh[0]) < sh[1])
		n = packet_edges(in, buf, w, 1, spheres);
	else if ((k -= sh[1]) < sh[2])
		n = packet_random(in, w);
	else
		n = packet_valid(in, buf, w, spheres);
	put(buf, w, n);
}

/*
 * The graphics IO processors (§3, §3.1, Figure 4): they read the command
 * buffer packet by packet, check each one completely (header, length,
 * parameters, coordinates, data references, registers, quadrants) before
 * any of it takes effect, charge their cycles (every IOP parses every
 * packet for the broadcast; pixel data moves on the IOP of its scan line,
 * y mod 4), and hand the decoded instruction to the IPEs' PCE chain. A
 * malformed packet stops the buffer with an error naming the packet, its
 * opcode and offset; the packets before it have run and the board stays
 * usable. Approximates: the S_bus and the pixel buses are not timed; an
 * IOP cycle is one 32-bit word parsed or moved.
 */
#include <stdio.h>
#include <string.h>

#include "board_priv.h"

static const char *const op_names[TB_OP_COUNT] = {
	"NOP", "LOAD_REG", "FILL_RECT", "SPANS", "LINE", "TRIANGLE", "QUAD",
	"BITMAP", "COPY_AREA", "DMA_WRITE", "DMA_READ", "CLEAR", "FENCE",
	"VIDEO", "TABLE_LOAD", "SPHERE", "COMPUTE", "POLYLINE", "PATTERN",
	"DIAG"
};

static const char *const err_names[TB_ERR_COUNT] = {
	"OK", "OPCODE", "LENGTH", "COORD", "DATA_REF", "REGISTER",
	"QUADRANT", "PARAM"
};

static const char *const reg_names[TB_REG_COUNT] = {
	"FG", "BG", "PLANEMASK", "ROP", "ZFUNC", "CLIP_MODE", "WINDOW_ID",
	"SRC_ID", "WRITE_EN", "DST_QUAD", "SRC_QUAD", "Z_QUAD", "TAG",
	"CLEAR_Z"
};

const char *tb_opcode_name(uint32_t opcode)
{
	return opcode < TB_OP_COUNT ? op_names[opcode] : "UNKNOWN";
}

const char *tb_error_name(enum tb_error error)
{
	return (unsigned)error < TB_ERR_COUNT ? err_names[error] : "UNKNOWN";
}

struct iop {
	tb_board *b;
	const uint32_t *p; /* parameter words (after the header) */
	uint32_t len;
	uint8_t *data;
	size_t ndata;
	tb_status *st;
	struct tb_instr in;
	enum tb_error err;
};

static bool fail(struct iop *c, enum tb_error err, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));

static bool fail(struct iop *c, enum tb_error err, const char *fmt, ...)
{
	c->err = err;
	if (!c->st)
		return false;
	char detail[128];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(detail, sizeof(detail), fmt, ap);
	va_end(ap);
	snprintf(c->st->message, sizeof(c->st->message),
		 "packet %u (%s) at offset 0x%x: %s", c->in.index,
		 tb_opcode_name(c->in.op), c->in.offset, detail);
	return false;
}

static int32_t sword(const struct iop *c, int k)
{
	return (int32_t)c->p[k];
}

static bool check_len(struct iop *c, uint32_t want)
{
	if (c->len == want)
		return true;
	return fail(c, TB_ERR_LENGTH, "length %u, %s takes %u words", c->len,
		    tb_opcode_name(c->in.op), want);
}

static bool check_flags(struct iop *c, uint32_t allowed)
{
	if ((c->in.flags & ~allowed) == 0)
		return true;
	return fail(c, TB_ERR_PARAM, "unknown flags 0x%x",
		    c->in.flags & ~allowed);
}

static bool check_rect(struct iop *c, const char *what, int32_t x, int32_t y,
		       int32_t w, int32_t h, tb_rect *out)
{
	if (w < 0 || h < 0)
		return fail(c, TB_ERR_COORD, "%s %dx%d has a negative size",
			    what, w, h);
	if (x < 0 || y < 0 || (int64_t)x + w > TB_QUAD_W ||
	    (int64_t)y + h > TB_QUAD_H)
		return fail(c, TB_ERR_COORD, "%s %d,%d %dx%d beyond quadrant",
			    what, x, y, w, h);
	out->x = x;
	out->y = y;
	out->w = w;
	out->h = h;
	return true;
}

static bool check_data(struct iop *c, const char *what, uint64_t offset,
		       uint64_t bytes)
{
	if (bytes == 0)
		return true;
	if (offset + bytes <= c->ndata && c->data)
		return true;
	return fail(c, TB_ERR_DATA_REF, "%s bytes 0x%llx..0x%llx beyond the "
		    "%zu-byte data buffer", what, (unsigned long long)offset,
		    (unsigned long long)(offset + bytes - 1), c->ndata);
}

static bool check_quad(struct iop *c, enum tb_reg r)
{
	uint32_t q = c->b->reg[r];
	if (pixmem_valid(&c->b->pm, (int)q))
		return true;
	return fail(c, TB_ERR_QUADRANT, "%s %u is not an allocated quadrant",
		    reg_names[r], q);
}

static bool reg_value_ok(struct iop *c, uint32_t r, uint32_t v)
{
	uint32_t max;
	switch (r) {
	case TB_REG_ROP: max = 15; break;
	case TB_REG_ZFUNC: max = TB_Z_COUNT - 1; break;
	case TB_REG_CLIP_MODE: max = TB_CLIP_BOTH; break;
	case TB_REG_WINDOW_ID:
	case TB_REG_SRC_ID:
	case TB_REG_TAG: max = TB_NUM_WIDS - 1; break;
	case TB_REG_WRITE_EN: max = TB_WE_DATA | TB_WE_TAG | TB_WE_Z; break;
	case TB_REG_DST_QUAD:
	case TB_REG_SRC_QUAD:
	case TB_REG_Z_QUAD:
		if (pixmem_valid(&c->b->pm, (int)v))
			return true;
		return fail(c, TB_ERR_QUADRANT, "%s value %u is not an "
			    "allocated quadrant", reg_names[r], v);
	default: return true;
	}
	if (r == TB_REG_WRITE_EN ? (v & ~max) == 0 : v <= max)
		return true;
	return fail(c, TB_ERR_REGISTER, "%s value %u out of range 0..%u",
		    reg_names[r], v, max);
}

static bool decode_load_reg(struct iop *c)
{
	if (c->len < 3 || (c->len - 1) % 2 != 0)
		return fail(c, TB_ERR_LENGTH, "length %u, LOAD_REG takes 1 + "
			    "2n words (register, value pairs)", c->len);
	if (!check_flags(c, 0))
		return false;
	for (uint32_t k = 0; k + 1 < c->len; k += 2) {
		uint32_t r = c->p[k];
		if (r >= TB_REG_COUNT)
			return fail(c, TB_ERR_REGISTER, "unknown register %u",
				    r);
		if (!reg_value_ok(c, r, c->p[k + 1]))
			return false;
	}
	return true;
}

static bool decode_spans(struct iop *c)
{
	if (c->len < 2)
		return check_len(c, 2);
	uint32_t n = c->p[0];
	if ((uint64_t)c->len != 2 + 3 * (uint64_t)n)
		return fail(c, TB_ERR_LENGTH, "length %u, SPANS of %u spans "
			    "takes %llu words", c->len, n,
			    (unsigned long long)(2 + 3 * (uint64_t)n));
	if (!check_flags(c, 0))
		return false;
	int ymin = TB_QUAD_H, ymax = -1;
	for (uint32_t k = 0; k < n; k++) {
		int32_t x = sword(c, 1 + 3 * k), y = sword(c, 2 + 3 * k);
		int32_t w = sword(c, 3 + 3 * k);
		if (w < 0 || x < 0 || y < 0 || y >= TB_QUAD_H ||
		    (int64_t)x + w > TB_QUAD_W)
			return fail(c, TB_ERR_COORD, "span %u (%d,%d width "
				    "%d) beyond quadrant", k, x, y, w);
		ymin = y < ymin ? y : ymin;
		ymax = y > ymax ? y : ymax;
	}
	c->in.u.spans.ymin = ymin;
	c->in.u.spans.ymax = ymax;
	c->in.u.spans.xyw = c->p + 1;
	c->in.u.spans.n = n;
	return true;
}

static bool decode_line(struct iop *c)
{
	if (!check_len(c, TB_LINE_WORDS) ||
	    !check_flags(c, TB_LINE_XNEG | TB_LINE_YNEG | TB_LINE_YMAJOR |
				    TB_LINE_STEP_ON_ZERO))
		return false;
	c->in.u.line.x = sword(c, 0);
	c->in.u.line.y = sword(c, 1);
	c->in.u.line.count = c->p[2];
	c->in.u.line.a = sword(c, 3);
	c->in.u.line.b = sword(c, 4);
	c->in.u.line.c = sword(c, 5);
	uint32_t count = c->in.u.line.count;
	uint32_t major = (c->in.flags & TB_LINE_YMAJOR) ? TB_QUAD_H
							: TB_QUAD_W;
	if (count > major)
		return fail(c, TB_ERR_COORD, "line of %u pixels beyond "
			    "quadrant", count);
	/* the staircase is walked once here so that a line leaving the
	 * quadrant is rejected before any of it is drawn */
	struct scan_stair st;
	scan_stair_init(&st, &c->in);
	int ymin = TB_QUAD_H, ymax = -1;
	for (uint32_t k = 0; k < count; k++) {
		if (st.x < 0 || st.y < 0 || st.x >= TB_QUAD_W ||
		    st.y >= TB_QUAD_H)
			return fail(c, TB_ERR_COORD, "line pixel %u at %d,%d "
				    "beyond quadrant", k, st.x, st.y);
		ymin = st.y < ymin ? st.y : ymin;
		ymax = st.y > ymax ? st.y : ymax;
		scan_stair_step(&st);
	}
	c->in.u.line.ymin = ymin;
	c->in.u.line.ymax = ymax;
	return true;
}

static tb_linfn read_linfn(const struct iop *c, int k)
{
	tb_linfn f;
	int64_t v[3];
	for (int i = 0; i < 3; i++)
		v[i] = (int64_t)((uint64_t)c->p[k + 2 * i] |
				 (uint64_t)c->p[k + 2 * i + 1] << 32);
	f.a = v[0];
	f.b = v[1];
	f.c = v[2];
	return f;
}

static bool linfn_ok(struct iop *c, const tb_linfn *f, const char *what)
{
	/* bounds that keep A*x + B*y + C inside int64 over the quadrant and
	 * one interleaved step beyond it */
	const int64_t ab = (int64_t)1 << 50, cmax = (int64_t)1 << 61;
	if (f->a >= -ab && f->a <= ab && f->b >= -ab && f->b <= ab &&
	    f->c >= -cmax && f->c <= cmax)
		return true;
	return fail(c, TB_ERR_PARAM, "%s coefficients out of range (|A|, |B| "
		    "<= 2^50, |C| <= 2^61)", what);
}

static bool decode_poly(struct iop *c, int nedges)
{
	if (!check_len(c, TB_POLY_WORDS(nedges)) ||
	    !check_flags(c, (1u << nedges) - 1))
		return false;
	if (!check_rect(c, "bounding box", sword(c, 0), sword(c, 1),
			sword(c, 2), sword(c, 3), &c->in.u.poly.bbox))
		return false;
	c->in.u.poly.nedges = nedges;
	int k = 4;
	char what[16];
	for (int e = 0; e < nedges; e++, k += TB_LINFN_WORDS) {
		c->in.u.poly.edge[e] = read_linfn(c, k);
		snprintf(what, sizeof(what), "edge %d", e);
		if (!linfn_ok(c, &c->in.u.poly.edge[e], what))
			return false;
	}
	tb_linfn *attr[4] = { &c->in.u.poly.r, &c->in.u.poly.g,
			      &c->in.u.poly.b, &c->in.u.poly.z };
	static const char *const attr_names[4] = { "r", "g", "b", "z" };
	for (int a = 0; a < 4; a++, k += TB_LINFN_WORDS) {
		*attr[a] = read_linfn(c, k);
		if (!linfn_ok(c, attr[a], attr_names[a]))
			return false;
	}
	return true;
}

static bool decode_bitmap(struct iop *c)
{
	if (!check_len(c, TB_BITMAP_WORDS) ||
	    !check_flags(c, TB_BITMAP_OPAQUE | TB_BITMAP_MSB_FIRST) ||
	    !check_rect(c, "rectangle", sword(c, 0), sword(c, 1), sword(c, 2),
			sword(c, 3), &c->in.u.bitmap.rect))
		return false;
	c->in.u.bitmap.offset = c->p[4];
	c->in.u.bitmap.stride = c->p[5];
	c->in.u.bitmap.bitx = c->p[6];
	const tb_rect *r = &c->in.u.bitmap.rect;
	if (r->w == 0 || r->h == 0)
		return true;
	uint64_t row = ((uint64_t)c->p[6] + (uint64_t)r->w + 7) / 8;
	return check_data(c, "bitmap", c->p[4],
			  (uint64_t)(r->h - 1) * c->p[5] + row);
}

static bool decode_copy(struct iop *c)
{
	tb_rect src = { 0, 0, 0, 0 };
	if (!check_len(c, TB_COPY_WORDS) || !check_flags(c, 0) ||
	    !check_rect(c, "source", sword(c, 0), sword(c, 1), sword(c, 4),
			sword(c, 5), &src) ||
	    !check_rect(c, "destination", sword(c, 2), sword(c, 3),
			sword(c, 4), sword(c, 5), &c->in.u.copy.dst))
		return false;
	c->in.u.copy.sx = src.x;
	c->in.u.copy.sy = src.y;
	return true;
}

static bool decode_dma(struct iop *c)
{
	if (!check_len(c, TB_DMA_WORDS))
		return false;
	uint32_t fmt = c->in.flags;
	if (fmt >= TB_DMA_FORMAT_COUNT)
		return fail(c, TB_ERR_PARAM, "unknown DMA format %u", fmt);
	c->in.u.dma.format = fmt;
	c->in.u.dma.offset = c->p[4];
	c->in.u.dma.stride = c->p[5];
	tb_rect *r = &c->in.u.dma.rect;
	if (fmt != TB_DMA_3D_PHYSICAL) {
		if (!check_rect(c, "rectangle", sword(c, 0), sword(c, 1),
				sword(c, 2), sword(c, 3), r))
			return false;
		if (r->w == 0 || r->h == 0)
			return true;
		if (c->in.op == TB_OP_DMA_READ && r->h > 1 &&
		    c->p[5] < dma_row_bytes(fmt, r->w))
			return fail(c, TB_ERR_PARAM, "read rows of %llu bytes "
				    "overlap at stride %u",
				    (unsigned long long)dma_row_bytes(fmt,
								      r->w),
				    c->p[5]);
		return check_data(c, "pixel data", c->p[4],
				  (uint64_t)(r->h - 1) * c->p[5] +
					  dma_row_bytes(fmt, r->w));
	}
	int32_t n = sword(c, 2);
	if (n < 0 || sword(c, 3) != 1)
		return fail(c, TB_ERR_PARAM, "3D physical DMA takes w = points "
			    "(>= 0) and h = 1, not %dx%d", n, sword(c, 3));
	if (c->p[5] != 0 && c->p[5] < 12)
		return fail(c, TB_ERR_PARAM, "3D physical point stride %u is "
			    "below 12 bytes", c->p[5]);
	r->x = r->y = 0;
	r->w = n;
	r->h = 1;
	if (n == 0)
		return true;
	uint32_t ps = dma_point_stride(c->p[5]);
	if (!check_data(c, "points", c->p[4], (uint64_t)(n - 1) * ps + 12))
		return false;
	for (int32_t k = 0; k < n; k++) {
		uint32_t xy = dma_load32(c->data + c->p[4] + (size_t)k * ps);
		uint32_t x = xy & 0xffffu, y = xy >> 16;
		if (x >= TB_QUAD_W || y >= TB_QUAD_H)
			return fail(c, TB_ERR_COORD, "point %d at %u,%u beyond "
				    "quadrant", k, x, y);
	}
	return true;
}

static bool decode_clear(struct iop *c)
{
	return check_len(c, TB_CLEAR_WORDS) &&
	       check_flags(c, TB_CLEAR_COLOR | TB_CLEAR_DEPTH) &&
	       check_rect(c, "rectangle", sword(c, 0), sword(c, 1),
			  sword(c, 2), sword(c, 3), &c->in.u.rect);
}

static bool decode_video(struct iop *c)
{
	static const uint32_t lens[TB_VIDEO_OP_COUNT] = { 5, 3, 7, 2 };
	uint32_t sub = c->in.flags;
	if (sub >= TB_VIDEO_OP_COUNT)
		return fail(c, TB_ERR_PARAM, "unknown VIDEO operation %u", sub);
	if (!check_len(c, lens[sub]))
		return false;
	for (uint32_t k = 0; k + 1 < c->len; k++)
		c->in.u.video.w[k] = c->p[k];
	const uint32_t *w = c->in.u.video.w;
	tb_rect r;
	switch (sub) {
	case TB_VIDEO_RAMDAC_STORE:
		if (w[0] > 2 || w[1] >= TB_NUM_CMAPS || w[2] > 255 ||
		    w[3] > 255)
			return fail(c, TB_ERR_PARAM, "RAMDAC store channel %u "
				    "table %u index %u value %u out of range "
				    "(0..2, 0..4, 0..255, 0..255)", w[0], w[1],
				    w[2], w[3]);
		return true;
	case TB_VIDEO_WID_SELECT:
		if (w[0] >= TB_NUM_WIDS || w[1] >= TB_NUM_CMAPS)
			return fail(c, TB_ERR_PARAM, "window Id %u -> table %u "
				    "out of range (0..15, 0..4)", w[0], w[1]);
		return true;
	case TB_VIDEO_POST_COPY:
		return check_rect(c, "source", (int32_t)w[0], (int32_t)w[1],
				  (int32_t)w[4], (int32_t)w[5], &r) &&
		       check_rect(c, "display rectangle", (int32_t)w[2],
				  (int32_t)w[3], (int32_t)w[4], (int32_t)w[5],
				  &r);
	case TB_VIDEO_REFRESH_RATE:
		if (w[0] < 1000 || w[0] > 240000)
			return fail(c, TB_ERR_PARAM, "refresh rate %u mHz "
				    "outside 1000..240000", w[0]);
		return true;
	}
	return true;
}

static bool decode(struct iop *c)
{
	switch (c->in.op) {
	case TB_OP_NOP: return true;
	case TB_OP_LOAD_REG: return decode_load_reg(c);
	case TB_OP_FILL_RECT:
		return check_len(c, 5) && check_flags(c, 0) &&
		       check_rect(c, "rectangle", sword(c, 0), sword(c, 1),
				  sword(c, 2), sword(c, 3), &c->in.u.rect);
	case TB_OP_SPANS: return decode_spans(c);
	case TB_OP_LINE: return decode_line(c);
	case TB_OP_TRIANGLE: return decode_poly(c, 3);
	case TB_OP_QUAD: return decode_poly(c, 4);
	case TB_OP_BITMAP: return decode_bitmap(c);
	case TB_OP_COPY_AREA: return decode_copy(c);
	case TB_OP_DMA_WRITE:
	case TB_OP_DMA_READ: return decode_dma(c);
	case TB_OP_CLEAR: return decode_clear(c);
	case TB_OP_FENCE:
		if (!check_len(c, TB_FENCE_WORDS) || !check_flags(c, 0))
			return false;
		c->in.u.seq = c->p[0];
		return true;
	case TB_OP_VIDEO: return decode_video(c);
	}
	if (c->in.op < TB_OP_COUNT)
		return fail(c, TB_ERR_OPCODE, "%s is not implemented on this "
			    "board revision", tb_opcode_name(c->in.op));
	return fail(c, TB_ERR_OPCODE, "unknown opcode 0x%02x", c->in.op);
}

/* ---- pixel logic state and quadrants for the decoded instruction ---- */

static bool is_3d(const struct tb_instr *in)
{
	if (in->op == TB_OP_TRIANGLE || in->op == TB_OP_QUAD)
		return true;
	return (in->op == TB_OP_DMA_WRITE || in->op == TB_OP_DMA_READ) &&
	       (in->u.dma.format == TB_DMA_3D_VIRTUAL ||
		in->u.dma.format == TB_DMA_3D_PHYSICAL);
}

static void setup_pl(const tb_board *b, const struct tb_instr *in,
		     struct tb_pl *pl)
{
	const uint32_t *reg = b->reg;
	uint32_t we = reg[TB_REG_WRITE_EN];
	/* flags worked out in locals and stored once: reading back bytes
	 * just stored (any_write from we_*) stalled store forwarding */
	bool we_data = (we & TB_WE_DATA) != 0, we_tag = (we & TB_WE_TAG) != 0;
	bool we_z = false, ztest = false;
	unsigned rop = reg[TB_REG_ROP];
	uint32_t pm = reg[TB_REG_PLANEMASK], zconst = 0;
	if (in->op == TB_OP_CLEAR) {
		bool colour = (in->flags & TB_CLEAR_COLOR) != 0;
		rop = TB_ROP_COPY;
		pm = 0xffffffffu;
		we_data = we_data && colour;
		we_tag = we_tag && colour;
		we_z = (in->flags & TB_CLEAR_DEPTH) != 0;
		zconst = reg[TB_REG_CLEAR_Z];
	} else if (is_3d(in) && in->op != TB_OP_DMA_READ) {
		we_z = (we & TB_WE_Z) != 0;
		ztest = reg[TB_REG_ZFUNC] != TB_Z_ALWAYS;
	}
	*pl = (struct tb_pl){
		.rop = rop,
		.pm = pm,
		.clip_dst = (reg[TB_REG_CLIP_MODE] & TB_CLIP_DST) != 0,
		.clip_src = in->op == TB_OP_COPY_AREA &&
			    (reg[TB_REG_CLIP_MODE] & TB_CLIP_SRC) != 0,
		.wid = (uint8_t)reg[TB_REG_WINDOW_ID],
		.srcid = (uint8_t)reg[TB_REG_SRC_ID],
		.we_data = we_data,
		.we_tag = we_tag,
		.we_z = we_z,
		.any_write = we_data || we_tag || we_z,
		.tag = (uint8_t)reg[TB_REG_TAG],
		.ztest = ztest,
		.zfunc = reg[TB_REG_ZFUNC],
		.zconst = zconst,
	};
}

/* Which quadrant registers the instruction reads. */
static void quads_used(const struct tb_instr *in, const struct tb_pl *pl,
		       bool *dst, bool *src, bool *z)
{
	*dst = *src = *z = false;
	switch (in->op) {
	case TB_OP_FILL_RECT: case TB_OP_SPANS: case TB_OP_LINE:
	case TB_OP_BITMAP: case TB_OP_DMA_WRITE:
	case TB_OP_TRIANGLE: case TB_OP_QUAD:
		*dst = true;
		*z = pl->ztest || pl->we_z;
		break;
	case TB_OP_COPY_AREA:
		*dst = *src = true;
		break;
	case TB_OP_DMA_READ:
		*src = true;
		*z = is_3d(in);
		break;
	case TB_OP_CLEAR:
		*dst = pl->we_data || pl->we_tag || pl->clip_dst;
		*z = pl->we_z;
		break;
	case TB_OP_VIDEO:
		*src = in->flags == TB_VIDEO_POST_COPY;
		break;
	}
}

static bool bind_quads(struct iop *c, struct tb_exec *e)
{
	tb_board *b = c->b;
	bool dst, src, z;
	quads_used(&c->in, &e->pl, &dst, &src, &z);
	if ((dst && !check_quad(c, TB_REG_DST_QUAD)) ||
	    (src && !check_quad(c, TB_REG_SRC_QUAD)) ||
	    (z && !check_quad(c, TB_REG_Z_QUAD)))
		return false;
	uint32_t zq = b->reg[TB_REG_Z_QUAD];
	uint32_t aliased = c->in.op == TB_OP_DMA_READ ? b->reg[TB_REG_SRC_QUAD]
						      : b->reg[TB_REG_DST_QUAD];
	if (z && (dst || src) && zq == aliased)
		return fail(c, TB_ERR_QUADRANT, "Z_QUAD %u is also the colour "
			    "quadrant", zq);
	char why[96];
	const enum tb_reg regs[3] = { TB_REG_DST_QUAD, TB_REG_SRC_QUAD,
				      TB_REG_Z_QUAD };
	const bool want[3] = { dst, src, z };
	for (int k = 0; k < 3; k++)
		if (want[k] && !pixmem_page_in(b, (int)b->reg[regs[k]], why,
					       sizeof(why)))
			return fail(c, TB_ERR_QUADRANT, "%s", why);
	if (dst) {
		struct tb_plane p = pixmem_plane(&b->pm,
						 (int)b->reg[TB_REG_DST_QUAD]);
		e->pl.dst = p.data;
		e->pl.dtag = p.tags;
	}
	if (src) {
		struct tb_plane p = pixmem_plane(&b->pm,
						 (int)b->reg[TB_REG_SRC_QUAD]);
		e->pl.src = p.data;
		e->pl.stag = p.tags;
	}
	if (z)
		e->pl.z = pixmem_plane(&b->pm, (int)zq).data;
	return true;
}

/* Rows of the destination (and z) quadrant the instruction may write,
 * for the host's post-copy bookkeeping (video_damage). */
static void written_rows(const struct tb_instr *in, int *y, int *h)
{
	const tb_rect *r = NULL;
	*y = 0;
	*h = 0;
	switch (in->op) {
	case TB_OP_FILL_RECT: case TB_OP_CLEAR: r = &in->u.rect; break;
	case TB_OP_SPANS:
		*y = in->u.spans.ymin;
		*h = in->u.spans.ymax - in->u.spans.ymin + 1;
		return;
	case TB_OP_LINE:
		*y = in->u.line.ymin;
		*h = in->u.line.ymax - in->u.line.ymin + 1;
		return;
	case TB_OP_TRIANGLE: case TB_OP_QUAD: r = &in->u.poly.bbox; break;
	case TB_OP_BITMAP: r = &in->u.bitmap.rect; break;
	case TB_OP_COPY_AREA: r = &in->u.copy.dst; break;
	case TB_OP_DMA_WRITE:
		if (in->u.dma.format == TB_DMA_3D_PHYSICAL) {
			*h = TB_QUAD_H; /* points anywhere */
			return;
		}
		r = &in->u.dma.rect;
		break;
	default: return;
	}
	*y = r->y;
	*h = r->h;
}

static void damage(tb_board *b, const struct tb_instr *in,
		   const struct tb_pl *pl)
{
	int y, h;
	written_rows(in, &y, &h);
	if (h <= 0)
		return;
	if (pl->dst)
		video_damage(b, (int)b->reg[TB_REG_DST_QUAD], y, h);
	if (pl->z && pl->we_z)
		video_damage(b, (int)b->reg[TB_REG_Z_QUAD], y, h);
}

/* ---- cycles and bytes of the IOPs ---- */

static void iop_rows(tb_board *b, int y, int h, uint64_t words)
{
	if (h <= 0 || words == 0)
		return;
	unsigned cy[TB_IPE_ROWS]; /* an IOP per IPE row: y mod 4 */
	scan_counts_rows(y, h, cy);
	for (int j = 0; j < TB_NUM_IOPS; j++)
		b->stats.iop_cycles[j] += (uint64_t)cy[j] * words;
}

static void iop_account(struct iop *c, const struct tb_exec *e)
{
	tb_board *b = c->b;
	tb_stats *st = &b->stats;
	for (int j = 0; j < TB_NUM_IOPS; j++)
		st->iop_cycles[j] += c->len; /* broadcast parse */
	const struct tb_instr *in = &c->in;
	if (in->op == TB_OP_BITMAP) {
		const tb_rect *r = &in->u.bitmap.rect;
		uint32_t first = in->u.bitmap.bitx / 8;
		uint64_t last = ((uint64_t)in->u.bitmap.bitx + r->w + 7) / 8;
		iop_rows(b, r->y, r->h, r->w ? (last - first + 3) / 4 : 0);
	}
	if (in->op != TB_OP_DMA_WRITE && in->op != TB_OP_DMA_READ)
		return;
	const tb_rect *r = &in->u.dma.rect;
	bool write = in->op == TB_OP_DMA_WRITE;
	if (in->u.dma.format == TB_DMA_3D_PHYSICAL) {
		for (int k = 0; k < r->w; k++) {
			int x, y;
			uint32_t z, rgba;
			dma_point(e, (uint32_t)k, &x, &y, &z, &rgba);
			st->iop_cycles[y & 3] += 3;
		}
		st->dma_bytes_in += (uint64_t)r->w * (write ? 12 : 4);
		if (!write)
			st->dma_bytes_out += (uint64_t)r->w * 8;
		return;
	}
	uint64_t row = dma_row_bytes(in->u.dma.format, r->w);
	iop_rows(b, r->y, r->h, (row + 3) / 4);
	if (write)
		st->dma_bytes_in += row * (uint64_t)r->h;
	else
		st->dma_bytes_out += row * (uint64_t)r->h;
}

/* ---- execution ---- */

static void apply_load_reg(struct iop *c)
{
	for (uint32_t k = 0; k + 1 < c->len; k += 2)
		c->b->reg[c->p[k]] = c->p[k + 1];
}

static void run_video(struct iop *c, struct tb_exec *e)
{
	tb_board *b = c->b;
	const uint32_t *w = c->in.u.video.w;
	switch (c->in.flags) {
	case TB_VIDEO_RAMDAC_STORE:
		b->dac.lut[w[0]][w[1]][w[2]] = (uint8_t)w[3];
		break;
	case TB_VIDEO_WID_SELECT:
		b->dac.wid_table[w[0]] = (uint8_t)w[1];
		break;
	case TB_VIDEO_POST_COPY: {
		struct tb_plane src = { (uint32_t *)e->pl.src,
					(uint8_t *)e->pl.stag };
		video_post_copy(b, &src, (int)w[0], (int)w[1], (int)w[2],
				(int)w[3], (int)w[4], (int)w[5], 1);
		break;
	}
	case TB_VIDEO_REFRESH_RATE:
		video_set_rate_mhz(&b->video, w[0]);
		break;
	}
}

static void execute(struct iop *c, struct tb_exec *e)
{
	tb_board *b = c->b;
	const struct tb_render_impl *impl = b->impl;
	const struct tb_instr *in = &c->in;
	if (!(in->op == TB_OP_VIDEO && in->flags == TB_VIDEO_POST_COPY))
		pce_begin(e); /* the post copy runs its own chain */
	switch (in->op) {
	case TB_OP_LOAD_REG: apply_load_reg(c); break;
	case TB_OP_FENCE: b->fence = in->u.seq; break;
	case TB_OP_VIDEO: run_video(c, e); break;
	case TB_OP_FILL_RECT:
		impl->fill(e, &in->u.rect, b->reg[TB_REG_FG]);
		break;
	case TB_OP_CLEAR:
		impl->fill(e, &in->u.rect, b->reg[TB_REG_BG]);
		break;
	case TB_OP_SPANS: impl->spans(e); break;
	case TB_OP_LINE: impl->line(e); break;
	case TB_OP_TRIANGLE:
	case TB_OP_QUAD: impl->polygon(e); break;
	case TB_OP_BITMAP: impl->bitmap(e); break;
	case TB_OP_COPY_AREA: impl->copy(e); break;
	case TB_OP_DMA_WRITE: impl->dma_write(e); break;
	case TB_OP_DMA_READ: impl->dma_read(e); break;
	}
}

static bool run_packet(struct iop *c)
{
	tb_board *b = c->b;
	if (!decode(c))
		return false;
	struct tb_exec e = { .b = b, .in = &c->in, .data = c->data,
			     .wdata = c->data, .ndata = c->ndata };
	setup_pl(b, &c->in, &e.pl);
	if (!bind_quads(c, &e)) {
		pixmem_release_busy(&b->pm);
		return false;
	}
	pce_chain_for(b, &c->in, &e.pl, &e.chain);
	damage(b, &c->in, &e.pl);
	iop_account(c, &e);
	execute(c, &e);
	pixmem_release_busy(&b->pm);
	b->stats.instructions[c->in.op]++;
	b->stats.packets++;
	return true;
}

bool tb_submit(tb_board *board, const uint32_t *cmd, size_t ncmd,
	       void *data, size_t ndata, tb_status *status)
{
	struct iop c = { .b = board, .data = data, .ndata = data ? ndata : 0,
			 .st = status };
	if (status)
		memset(status, 0, sizeof(*status));
	board->busy = true;
	size_t off = 0;
	uint32_t index = 0;
	bool ok = true;
	while (off < ncmd) {
		uint32_t h = cmd[off];
		/* the operands are set by decode for what each opcode reads
		 * (no memset of the whole union: it was a fifth of the cost of
		 * a small packet) */
		c.in.op = TB_HDR_OP(h);
		c.in.flags = TB_HDR_FLAGS(h);
		c.in.index = index;
		c.in.offset = (uint32_t)off;
		c.len = TB_HDR_LEN(h);
		c.p = cmd + off + 1;
		c.err = TB_OK;
		if (c.len == 0)
			ok = fail(&c, TB_ERR_LENGTH, "length 0");
		else if (c.len > ncmd - off)
			ok = fail(&c, TB_ERR_LENGTH, "length %u runs past the "
				  "end of the %zu-word buffer", c.len, ncmd);
		else
			ok = run_packet(&c);
		if (!ok)
			break;
		off += c.len;
		index++;
		pce_service_refresh(board); /* a PCE boundary */
	}
	board->busy = false;
	if (!ok) {
		board->stats.errors++;
		if (status) {
			status->error = c.err;
			status->packet_index = c.in.index;
			status->offset = c.in.offset;
			status->opcode = c.in.op;
		}
		return false;
	}
	if (status) {
		status->packet_index = index;
		status->offset = (uint32_t)off;
		snprintf(status->message, sizeof(status->message),
			 "%u packets run", index);
	}
	return true;
}

/*
 * The IOP's look-ahead (host only, no board state): while one packet
 * runs, the pixel memory rows the next packet's bounding box covers are
 * prefetched into the host's cache. The real IOPs overlap the parse of
 * the next packet with the IPEs' work on this one (the two-deep
 * instruction queue, §3.1); on the host, the rows of a small primitive
 * at a random place are cache misses, and issuing them one packet early
 * lets them overlap with this packet's pixels instead of stalling the
 * next packet's. Only a hint: it reads the next header and box without
 * validating them (decode does), and uses the quadrants bound now, which
 * a LOAD_REG between may change; a wrong guess costs a few loads.
 */
#include "iop_priv.h"

#define PREFETCH_ROWS 40 /* rows of one box; larger boxes stream */

/* The resident planes of the logical quadrant in register r, if any. */
static bool resident(const tb_board *b, enum tb_reg r, struct tb_plane *p)
{
	uint32_t q = b->reg[r];
	if (q >= TB_MAX_LOGICAL || !b->pm.lq[q].used || b->pm.lq[q].slot < 0)
		return false;
	*p = b->pm.phys[b->pm.lq[q].slot];
	return true;
}

/* A SPHERE's x^2 + y^2 words: the table's word for pixel (x, y) is at
 * (x, y) from the table's origin (its footprint is a whole quadrant). */
/* The box in words p[0..3] when it lies in the quadrant (the packet is
 * not validated yet: any words, so the sums in 64 bits). */
static bool box_of(const uint32_t *p, tb_rect *r)
{
	int64_t x = (int32_t)p[0], y = (int32_t)p[1];
	int64_t w = (int32_t)p[2], h = (int32_t)p[3];
	if (x < 0 || y < 0 || w <= 0 || h <= 0 || x + w > TB_QUAD_W ||
	    y + h > TB_QUAD_H)
		return false;
	*r = (tb_rect){ (int)x, (int)y, (int)w, (int)h };
	return true;
}

static void xy2_rows(const tb_board *b, int32_t x, int32_t y, int32_t w,
		     int32_t h)
{
	const struct tb_table_ent *t = &b->tables.ent[TB_TABLE_XY2][0];
	if (!t->loaded || t->quad < 0 || t->quad >= TB_MAX_LOGICAL ||
	    b->pm.lq[t->quad].slot < 0 || t->x != 0 || t->y != 0)
		return;
	const uint32_t *p = b->pm.phys[b->pm.lq[t->quad].slot].data;
	for (int32_t r = y; r < y + h && r < y + PREFETCH_ROWS; r++) {
		size_t i = (size_t)r * TB_QUAD_W + (size_t)x;
		host_prefetch(p + i);
		host_prefetch(p + i + (size_t)w - 1);
	}
}

static void box_rows(const tb_board *b, int32_t x, int32_t y, int32_t w,
		     int32_t h)
{
	struct tb_plane d, z;
	if (!resident(b, TB_REG_DST_QUAD, &d))
		return;
	bool have_z = resident(b, TB_REG_Z_QUAD, &z);
	bool tags = (b->reg[TB_REG_CLIP_MODE] & TB_CLIP_DST) != 0;
	if (h > PREFETCH_ROWS)
		h = PREFETCH_ROWS;
	/* the row's last word on another 64-byte line than its first
	 * (the planes are 2 MB aligned and rows 5120 bytes: the same for
	 * every row) */
	bool two = ((size_t)x * 4 & ~(size_t)63) !=
		   ((size_t)(x + w - 1) * 4 & ~(size_t)63);
	for (int32_t r = y; r < y + h; r++) {
		size_t i = (size_t)r * TB_QUAD_W + (size_t)x;
		size_t l = i + (size_t)w - 1;
		host_prefetch(d.data + i);
		if (two)
			host_prefetch(d.data + l);
		if (have_z) {
			host_prefetch(z.data + i);
			if (two)
				host_prefetch(z.data + l);
		}
		if (tags)
			host_prefetch(d.tags + i);
	}
}

void iop_prefetch_next(const tb_board *b, const uint32_t *cmd, size_t ncmd,
		       size_t off)
{
	if (off >= ncmd)
		return;
	uint32_t h = cmd[off], len = TB_HDR_LEN(h);
	const uint32_t *p = cmd + off + 1;
	if (len == 0 || len > ncmd - off)
		return;
	/* the packet's own words, and the next header: the command buffer
	 * was written long before (by the host, a whole frame at a time),
	 * and its reads stalled the decoders of small primitives */
	size_t end = off + len < ncmd ? off + len : ncmd - 1;
	for (size_t w = off + 16; w <= end && w < off + 256; w += 16)
		host_prefetch(cmd + w);
	host_prefetch(cmd + end);
	if (len < 5)
		return;
	tb_rect r;
	switch (TB_HDR_OP(h)) {
	case TB_OP_SPHERE:
		if (!box_of(p, &r))
			break;
		xy2_rows(b, r.x, r.y, r.w, r.h);
		box_rows(b, r.x, r.y, r.w, r.h);
		break;
	case TB_OP_TRIANGLE:
	case TB_OP_QUAD:
		if (box_of(p, &r))
			box_rows(b, r.x, r.y, r.w, r.h);
		break;
	case TB_OP_POLYLINE:
		if (!(TB_HDR_FLAGS(h) & TB_POLYLINE_COMPACT))
			break;
		for (uint32_t k = 0; k < p[0] && k < 16; k++) {
			size_t s = 3 + (size_t)k * TB_POLYLINE_CSEG_WORDS;
			if (s + 2 > len - 1)
				break;
			/* 16-bit fields: the sums cannot overflow */
			uint32_t box[4] = { p[s] & 0xffff, p[s] >> 16,
					    p[s + 1] & 0xffff, p[s + 1] >> 16 };
			if (box_of(box, &r))
				box_rows(b, r.x, r.y, r.w, r.h);
		}
		break;
	}
}

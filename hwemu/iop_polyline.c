/*
 * The IOP's decoder of POLYLINE (ISA 2; §4.1, §4.4): segments of
 * depth-cued, wide (1, 2, 4), styled and anti-aliased lines, each a
 * bounding box and seven linear functions (the normalised distance
 * function, the two perpendicular endpoint functions, r, g, b, z). Every
 * segment is checked (box in the quadrant, coefficients in range, the
 * distance function normalised) before any is drawn. Exact.
 */
#include <stdio.h>

#include "iop_priv.h"

static bool check_segment(struct iop *c, uint32_t k, const uint32_t *w)
{
	struct line_seg s;
	line_seg_read(w, c->in.flags, &s);
	/* the messages are formatted only for a failing check (a
	 * snprintf per segment was a tenth of a 10-pixel vector's time) */
	char what[40];
	const tb_rect *bb = &s.bbox;
	if (bb->w < 0 || bb->h < 0 || bb->x < 0 || bb->y < 0 ||
	    (int64_t)bb->x + bb->w > TB_QUAD_W ||
	    (int64_t)bb->y + bb->h > TB_QUAD_H) {
		tb_rect r;
		snprintf(what, sizeof(what), "segment %u bounding box", k);
		return iop_check_rect(c, what, bb->x, bb->y, bb->w, bb->h,
				      &r);
	}
	/* COMPACT's int32 words are in range whatever they hold */
	static const char *const names[7] = { "d", "p0", "p1", "r", "g", "b",
					      "z" };
	const tb_linfn *f[7] = { &s.d, &s.p0, &s.p1, &s.r, &s.g, &s.b, &s.z };
	bool compact = (c->in.flags & TB_POLYLINE_COMPACT) != 0;
	const int64_t ab = (int64_t)1 << 50, cmax = (int64_t)1 << 61;
	for (int i = compact ? 6 : 0; i < 7; i++) {
		if (f[i]->a >= -ab && f[i]->a <= ab && f[i]->b >= -ab &&
		    f[i]->b <= ab && f[i]->c >= -cmax && f[i]->c <= cmax)
			continue; /* iop_linfn_ok's bounds */
		snprintf(what, sizeof(what), "segment %u %s", k, names[i]);
		if (!iop_linfn_ok(c, f[i], what))
			return false;
	}
	/* A^2 + B^2 = 2^32 within 1/64 (the host's rounding) */
	const int64_t one = (int64_t)1 << 16;
	int64_t n2 = s.d.a * s.d.a + s.d.b * s.d.b;
	if (s.d.a < -one || s.d.a > one || s.d.b < -one || s.d.b > one ||
	    n2 < ((int64_t)1 << 32) - ((int64_t)1 << 26) ||
	    n2 > ((int64_t)1 << 32) + ((int64_t)1 << 26))
		return iop_fail(c, TB_ERR_PARAM, "segment %u distance function "
				"not normalised (A %lld, B %lld; A^2 + B^2 must "
				"be 2^32)", k, (long long)s.d.a,
				(long long)s.d.b);
	return true;
}

bool iop_decode_polyline(struct iop *c)
{
	if (c->len < 4)
		return iop_check_len(c, 4);
	uint32_t n = c->p[0], sw = TB_POLYLINE_SEG_WORDS_OF(c->in.flags);
	if ((uint64_t)c->len != 4 + (uint64_t)n * sw)
		return iop_fail(c, TB_ERR_LENGTH, "length %u, POLYLINE of %u "
				"segments takes %llu words", c->len, n,
				(unsigned long long)(4 + (uint64_t)n * sw));
	if (!iop_check_flags(c, 0xff))
		return false;
	if (TB_POLYLINE_WIDTH(c->in.flags) == 3)
		return iop_fail(c, TB_ERR_PARAM, "line width code 3 (codes 0, "
				"1, 2 are widths 1, 2, 4)");
	uint32_t style = c->p[1], filter = c->p[2];
	if (c->in.flags & TB_POLYLINE_STYLE) {
		uint32_t slot = style & 0xff, off = style >> 8 & 0xff;
		uint32_t rep = style >> 16 & 0xff;
		if (slot > 7 || off > 31 || rep < 1 || rep > 32)
			return iop_fail(c, TB_ERR_PARAM, "line style pattern %u "
					"offset %u repeat %u out of range (0..7, "
					"0..31, 1..32)", slot, off, rep);
	}
	/* the 12-bit pseudo-colour byte (§4.2): PSEUDO with a table, or
	 * PSEUDO_WID without one */
	uint32_t ps = TB_POLYLINE_STYLE_PSEUDO_OF(style);
	if (ps && (ps & 0x0f) != 1 && ps != 2)
		return iop_fail(c, TB_ERR_PARAM, "line style pseudo-colour "
				"byte 0x%02x (PSEUDO 0x01 with a table in bits "
				"4-7, or PSEUDO_WID 0x02 alone)", ps);
	if ((c->in.flags & TB_POLYLINE_AA) &&
	    (filter == 0 || filter > (4u << 16)))
		return iop_fail(c, TB_ERR_PARAM, "AA filter radius 0x%x out of "
				"range (0, 4 pixels]", filter);
	int ymin = TB_QUAD_H, ymax = -1;
	for (uint32_t k = 0; k < n; k++) {
		const uint32_t *w = c->p + 3 + k * sw;
		if (!check_segment(c, k, w))
			return false;
		struct line_seg s;
		line_seg_read(w, c->in.flags, &s);
		int y = s.bbox.y, h = s.bbox.h;
		if (h > 0) {
			ymin = y < ymin ? y : ymin;
			ymax = y + h - 1 > ymax ? y + h - 1 : ymax;
		}
	}
	c->in.u.polyline.seg = c->p + 3;
	c->in.u.polyline.n = n;
	c->in.u.polyline.style = style;
	c->in.u.polyline.filter = filter;
	c->in.u.polyline.ymin = ymin;
	c->in.u.polyline.ymax = ymax;
	return true;
}

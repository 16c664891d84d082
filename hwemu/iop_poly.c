/*
 * The IOP's decoder of the polygon instructions (§2.1, §4.2): TRIANGLE and
 * QUAD, a bounding box and linear functions A x + B y + C (edges, then the
 * attributes r, g, b, z, and with ISA 2's TB_POLY_EXT a mode word and the
 * alpha function a, §4.2, §4.6), each sent as three int64s low word first
 * and bounded so that no evaluation over the quadrant overflows. Exact.
 */
#include "iop_priv.h"

tb_linfn iop_read_linfn(const struct iop *c, int k)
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

bool iop_linfn_ok(struct iop *c, const tb_linfn *f, const char *what)
{
	/* bounds that keep A*x + B*y + C inside int64 over the quadrant and
	 * one interleaved step beyond it */
	const int64_t ab = (int64_t)1 << 50, cmax = (int64_t)1 << 61;
	if (f->a >= -ab && f->a <= ab && f->b >= -ab && f->b <= ab &&
	    f->c >= -cmax && f->c <= cmax)
		return true;
	return iop_fail(c, TB_ERR_PARAM, "%s coefficients out of range "
			"(|A|, |B| <= 2^50, |C| <= 2^61)", what);
}

/* iop_read_linfn and iop_linfn_ok in one, inline: the decoder of a
 * 100-pixel triangle was a tenth of its time in these calls; the message
 * is made only when the check fails. */
static inline bool read_ok(struct iop *c, int k, tb_linfn *f,
			   const char *what)
{
	const uint32_t *p = c->p + k;
	f->a = (int64_t)((uint64_t)p[0] | (uint64_t)p[1] << 32);
	f->b = (int64_t)((uint64_t)p[2] | (uint64_t)p[3] << 32);
	f->c = (int64_t)((uint64_t)p[4] | (uint64_t)p[5] << 32);
	const int64_t ab = (int64_t)1 << 50, cmax = (int64_t)1 << 61;
	if (f->a >= -ab && f->a <= ab && f->b >= -ab && f->b <= ab &&
	    f->c >= -cmax && f->c <= cmax)
		return true;
	return iop_linfn_ok(c, f, what);
}

static bool mode_ok(struct iop *c, uint32_t mode)
{
	if (mode & ~TB_POLY_MODE_MASK)
		return iop_fail(c, TB_ERR_PARAM, "unknown polygon mode bits "
				"0x%x", mode & ~TB_POLY_MODE_MASK);
	if (TB_POLY_MODE_PASS_OF(mode) >= TB_PASS_COUNT)
		return iop_fail(c, TB_ERR_PARAM, "unknown draw-phase operator "
				"%u", TB_POLY_MODE_PASS_OF(mode));
	if ((mode & TB_POLY_MODE_PSEUDO_WID) &&
	    (TB_POLY_MODE_SHADE(mode) != TB_SHADE_PSEUDO || (mode & 0xf0u)))
		return iop_fail(c, TB_ERR_PARAM, "PSEUDO_WID needs the PSEUDO "
				"shading mode and table bits 4-7 clear (mode "
				"0x%x)", mode);
	return true;
}

bool iop_decode_poly(struct iop *c, int nedges)
{
	bool ext = (c->in.flags & TB_POLY_EXT) != 0;
	if (!iop_check_len(c, ext ? TB_POLY_EXT_WORDS(nedges)
				  : TB_POLY_WORDS(nedges)) ||
	    !iop_check_flags(c, ((1u << nedges) - 1) | TB_POLY_EXT))
		return false;
	if (!iop_check_rect(c, "bounding box", iop_sword(c, 0),
			    iop_sword(c, 1), iop_sword(c, 2), iop_sword(c, 3),
			    &c->in.u.poly.bbox))
		return false;
	c->in.u.poly.nedges = nedges;
	c->in.u.poly.mode = ext ? c->p[4] : 0;
	c->in.u.poly.a = (tb_linfn){ 0, 0, 0 };
	if (ext && !mode_ok(c, c->p[4]))
		return false;
	int k = ext ? 5 : 4;
	static const char *const edge_names[4] = { "edge 0", "edge 1",
						   "edge 2", "edge 3" };
	for (int e = 0; e < nedges; e++, k += TB_LINFN_WORDS)
		if (!read_ok(c, k, &c->in.u.poly.edge[e], edge_names[e]))
			return false;
	tb_linfn *attr[5] = { &c->in.u.poly.r, &c->in.u.poly.g,
			      &c->in.u.poly.b, &c->in.u.poly.z,
			      &c->in.u.poly.a };
	static const char *const attr_names[5] = { "r", "g", "b", "z", "a" };
	for (int a = 0; a < (ext ? 5 : 4); a++, k += TB_LINFN_WORDS)
		if (!read_ok(c, k, attr[a], attr_names[a]))
			return false;
	return true;
}

/*
 * The IOP's decoder of SPHERE (ISA 2; §4.3): a bounding box, the MAC
 * scale of the x^2 + y^2 table, the linear functions of the in/out test,
 * the centre depth and the diffuse and specular terms, the base colour
 * and the two shading tables. Every field is checked before anything is
 * drawn. Exact.
 */
#include "iop_priv.h"

bool iop_decode_sphere(struct iop *c)
{
	if (!iop_check_len(c, TB_SPHERE_WORDS) ||
	    !iop_check_flags(c, TB_SPHERE_SHADED | TB_SPHERE_SPECULAR) ||
	    !iop_check_rect(c, "bounding box", iop_sword(c, 0),
			    iop_sword(c, 1), iop_sword(c, 2), iop_sword(c, 3),
			    &c->in.u.sphere.bbox))
		return false;
	uint64_t k = (uint64_t)c->p[4] | (uint64_t)c->p[5] << 32;
	if (k > ((uint64_t)1 << 40))
		return iop_fail(c, TB_ERR_PARAM, "sphere x^2+y^2 scale 0x%llx "
				"beyond 2^40 (radius below one pixel)",
				(unsigned long long)k);
	c->in.u.sphere.k = k;
	c->in.u.sphere.s = iop_read_linfn(c, 6);
	c->in.u.sphere.zc = iop_read_linfn(c, 12);
	c->in.u.sphere.zr = c->p[18];
	c->in.u.sphere.nl = iop_read_linfn(c, 19);
	c->in.u.sphere.nlz = iop_sword(c, 25);
	c->in.u.sphere.nh = iop_read_linfn(c, 26);
	c->in.u.sphere.nhz = iop_sword(c, 32);
	c->in.u.sphere.colour = c->p[33];
	c->in.u.sphere.slots = c->p[34];
	if (!iop_linfn_ok(c, &c->in.u.sphere.s, "s") ||
	    !iop_linfn_ok(c, &c->in.u.sphere.zc, "zc") ||
	    !iop_linfn_ok(c, &c->in.u.sphere.nl, "nl") ||
	    !iop_linfn_ok(c, &c->in.u.sphere.nh, "nh"))
		return false;
	if (c->p[34] > 0xff)
		return iop_fail(c, TB_ERR_TABLE, "sphere shading tables word "
				"0x%x: diffuse and specular are 0..15 each",
				c->p[34]);
	return true;
}

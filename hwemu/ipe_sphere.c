/*
 * Sphere drawing (§4.3, after Fuchs et al.): the quadrant holding x^2 + y^2
 * of every pixel address is an interpolator input; with the MAC's scale k
 * and a linear function s it gives h^2 = s - k Q, proportional to
 * R^2 - (x - cx)^2 - (y - cy)^2, whose sign is the in/out test. The
 * square-root table turns h^2 into the normal's z component N_z, which
 * sets the depth (zc - N_z zr) and, with the linear parts of N.L and N.H,
 * the indices of a diffuse and a specular shading table (4K x 16 each,
 * beside the square root). A filled circle is the in/out test alone.
 * Approximates: the index scales are this model's; precision is what the
 * 12-bit square-root and shading tables give.
 */
#include "board_priv.h"

static uint32_t clampi(int64_t v, uint32_t max)
{
	return v < 0 ? 0 : v > (int64_t)max ? max : (uint32_t)v;
}

static int64_t asr16(int64_t v)
{
	return v >= 0 ? v >> 16 : ~(~v >> 16);
}

bool sphere_pixel(const struct tb_exec *e, int x, int y, uint32_t *colour,
		  uint32_t *z)
{
	const struct tb_instr *in = e->in;
	uint64_t q = table_at(&e->tab[0], (uint32_t)(y * TB_QUAD_W + x));
	int64_t h2 = interp_eval(&in->u.sphere.s, x, y) -
		     (int64_t)((in->u.sphere.k * q) >> 16);
	if (h2 < 0)
		return false;
	bool shaded = (in->flags & TB_SPHERE_SHADED) != 0;
	bool spec = shaded && (in->flags & TB_SPHERE_SPECULAR);
	sphere_shade(e, h2, interp_eval(&in->u.sphere.zc, x, y),
		     shaded ? interp_eval(&in->u.sphere.nl, x, y) : 0,
		     spec ? interp_eval(&in->u.sphere.nh, x, y) : 0, colour, z);
	return true;
}

void sphere_shade(const struct tb_exec *e, int64_t h2, int64_t zc,
		  int64_t nl, int64_t nh, uint32_t *colour, uint32_t *z)
{
	const struct tb_instr *in = e->in;
	bool shaded = (in->flags & TB_SPHERE_SHADED) != 0;
	uint32_t nz = 0;
	if (e->tab[1].base) /* the square root, when shading or depth need it */
		nz = table_at(&e->tab[1], clampi(h2 >> 12, 4095)) & 0xffffu;
	*z = interp_depth(zc - (int64_t)nz * in->u.sphere.zr);
	uint32_t c = in->u.sphere.colour;
	if (!shaded) {
		*colour = c;
		return;
	}
	int64_t dl = asr16(nl + (int64_t)in->u.sphere.nlz * nz);
	uint64_t id = table_at(&e->tab[2], clampi(dl, 4095)) & 0xffffu;
	uint64_t is = 0;
	if (in->flags & TB_SPHERE_SPECULAR) {
		int64_t hl = asr16(nh + (int64_t)in->u.sphere.nhz * nz);
		is = table_at(&e->tab[3], clampi(hl, 4095)) & 0xffffu;
	}
	uint32_t out = 0;
	for (int sh = 0; sh <= 16; sh += 8) {
		uint64_t ch = (c >> sh) & 0xff;
		uint64_t v = (ch * id >> 16) + (255 * is >> 16);
		out |= (uint32_t)(v > 255 ? 255 : v) << sh;
	}
	*colour = out;
}

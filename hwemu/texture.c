/*
 * Point-sampled local texture with perspective (§4.6): two of the three
 * colour interpolators evaluate U = u*q and V = v*q linearly in screen
 * space and the third evaluates q; the division by q that perspective
 * inverse mapping needs is a lookup of the inverse table (4096 entries,
 * INV[i] = 2^24 / i) in pixel memory and two MAC multiplies; the texel is
 * read from a texture table (one 256 x 256 or up to seven 64 x 64) in
 * another quadrant, wrapping u, v to its size. No filtering (the paper:
 * "texture space is point sampled only"). With UV_OUT the divided u, v
 * themselves are written, the board's part of the summed-area mode (the
 * host filters them and the result comes back for a pixel multiply).
 * Approximates: the index scales
 * (values >> 12, q to 12 bits) are this model's; the precision of u, v is
 * what the 12-bit inverse table gives.
 */
#include "board_priv.h"

static int64_t clamp64(int64_t v, int64_t lo, int64_t hi)
{
	return v < lo ? lo : v > hi ? hi : v;
}

uint32_t texture_sample(const struct tb_exec *e, int64_t u, int64_t v,
			int64_t q)
{
	const struct tb_table_view *tex = &e->tab[0], *inv = &e->tab[1];
	int64_t qi = clamp64(q >> 12, 1, 4095);
	int64_t ui = clamp64(u >> 12, 0, ((int64_t)1 << 20) - 1);
	int64_t vi = clamp64(v >> 12, 0, ((int64_t)1 << 20) - 1);
	uint64_t w = table_at(inv, (uint32_t)qi);
	uint64_t tu = ((uint64_t)ui * w) >> TB_INV_FRAC;
	uint64_t tv = ((uint64_t)vi * w) >> TB_INV_FRAC;
	if (e->in->u.poly.mode & TB_POLY_MODE_UV_OUT) {
		/* the summed-area mode's board part: u, v for read-back */
		tu = tu > 0xffff ? 0xffff : tu;
		tv = tv > 0xffff ? 0xffff : tv;
		return (uint32_t)(tu | tv << 16);
	}
	uint32_t size = tex->w; /* square: 256 or 64 */
	return table_at(tex, ((uint32_t)tv & (size - 1)) * size +
				     ((uint32_t)tu & (size - 1)));
}

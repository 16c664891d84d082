/*
 * The draw_compute stage's shading modes for ISA 2 polygons (§4.2, §4.6):
 * the default mode packs the r, g, b interpolators' 8-bit values; the
 * pseudo-colour mode uses one interpolated channel at twelve bits to
 * index a 4096-entry 24-bit colour table (one of sixteen in a quadrant);
 * texture mode hands u*q, v*q and q to texture.c; the 2D-lookup mode
 * combines two interpolated scene attributes into a 16-bit index of the
 * 64K x 24 lookup table. The alpha interpolator optionally fills bits
 * 24-31 (generalised alpha, §2.3). Exact for these rules, which are the
 * model's reading of the paper (it gives table sizes, not index scales).
 */
#include "board_priv.h"

static int64_t asr(int64_t v, int frac)
{
	return v >= 0 ? v >> frac : ~(~v >> frac);
}

static uint32_t clamp(int64_t v, uint32_t max)
{
	return v < 0 ? 0 : v > (int64_t)max ? max : (uint32_t)v;
}

bool shade_on_edge(const struct tb_instr *in, int x, int y)
{
	for (int k = 0; k < in->u.poly.nedges; k++)
		if (interp_eval(&in->u.poly.edge[k], x, y) == 0)
			return true;
	return false;
}

uint32_t shade_pixel(const struct tb_exec *e, int64_t r, int64_t g,
		     int64_t b, int64_t a)
{
	uint32_t mode = e->in->u.poly.mode, px;
	switch (TB_POLY_MODE_SHADE(mode)) {
	case TB_SHADE_PSEUDO:
		px = table_at(&e->tab[0], clamp(asr(r, 12), 4095));
		break;
	case TB_SHADE_TEXTURE:
		px = texture_sample(e, r, g, b);
		break;
	case TB_SHADE_LOOKUP2D: {
		uint32_t u = interp_color(r), v = interp_color(g);
		px = table_at(&e->tab[0], v << 8 | u);
		break;
	}
	default:
		px = interp_color(r) << 16 | interp_color(g) << 8 |
		     interp_color(b);
		break;
	}
	if ((mode & TB_POLY_MODE_ALPHA) && !(mode & TB_POLY_MODE_UV_OUT))
		px = (px & 0xffffffu) | interp_color(a) << 24;
	return px;
}

/*
 * The depth-cue/filter table of §4.1 ("a superposition of a depth-cue
 * function ... and a filter function ... contained in a single table"):
 * 65536 8-bit entries indexed by z's high byte << 8 | the distance to the
 * line's centre in 1/16 pixel (docs/isa.md, POLYLINE). The depth cue is
 * linear in eye distance between the front and back distances the
 * application named: each z bucket's window z is taken back through the
 * projection (for a perspective one, window z is not linear in distance);
 * the filter is a cone: full intensity within half a pixel of the
 * centre, falling linearly to zero at the filter radius (an approximation
 * of the paper's unspecified "filter shape and size ... screen gamma").
 */
#include <math.h>
#include <stdlib.h>

#include "t3d_ctx.h"
#include "titan3dproto.h"

#define TAB_N 65536

static double cue(const t3d_context *ctx, int zhi)
{
	/* the bucket's middle in NDC, and the eye distance d of the point
	 * (0, 0, -d) the projection sends there: zn (m15 - m11 d) =
	 * m14 - m10 d */
	double zn = (zhi + 0.5) / 128.0 - 1;
	const double *m = ctx->cue_proj;
	double den = m[0] - zn * m[1];
	double d = den != 0 ? (m[2] - zn * m[3]) / den : ctx->cue_back;
	double f = ctx->cue_front, b = ctx->cue_back;
	double t = (d - f) / (b - f);

	t = t < 0 ? 0 : t > 1 ? 1 : t;
	return 1 - t * (1 - ctx->cue_far);
}

static double filter(const t3d_context *ctx, int dist16)
{
	double d = dist16 / 16.0, r = ctx->aa_radius;

	if (d <= 0.5)
		return 1;
	return d >= r ? 0 : 1 - (d - 0.5) / (r - 0.5);
}

int t3d_linetab_load(t3d_context *ctx)
{
	if (!ctx->table_dirty)
		return T3D_OK;
	if (ctx->xy2_loaded && !ctx->sphere_room)
		return t3d_fail(ctx, T3D_ESTATE, "the line table has no room "
				"beside the spheres' x^2+y^2 table");
	uint32_t *tab = malloc(TAB_N * sizeof(uint32_t));
	if (!tab)
		return t3d_fail(ctx, T3D_ENOMEM, "out of memory (line table)");
	for (int zhi = 0; zhi < 256; zhi++) {
		double c = ctx->cue ? cue(ctx, zhi) : 1;
		for (int d = 0; d < 256; d++)
			tab[zhi << 8 | d] = (uint32_t)lround(255 * c * filter(ctx, d));
	}
	t3d_pack_table(&ctx->pk, TB_TABLE_DEPTHCUE, 0, TITAN3D_BUFFER_TABLE,
		       ctx->cue_x, ctx->cue_y, tab, TAB_N);
	free(tab);
	ctx->table_dirty = false;
	return T3D_OK;
}

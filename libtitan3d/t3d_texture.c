/*
 * Texture (§4.6, "point sampling only, local texture"): texture images go
 * into the context's TEXTURE buffer as the board's texture tables (slot 0
 * the single 256 x 256 texture, slots 1-7 the 64 x 64 ones), the inverse
 * table 2^24 / i that replaces the division by q into the TABLE buffer,
 * and textured triangles become TEXTURE-mode polygons (t3d_setup_texture:
 * U = u q, V = v q and q linear in screen space, so the board's division
 * makes the mapping perspective-correct). Approximates what the board
 * does: no filtering, q resolved to 12 bits; texture coordinates must be
 * >= 0 (the board clamps U, V at 0) and the image wraps.
 * Also the 2D lookup mode (§4.6: "texture coordinates have a broader
 * application sense ... generic scene attributes"): two attributes per
 * vertex, 0..1 each, interpolated linearly (8.16) and combined into an
 * index of the 64K x 24 colour table.
 */
#include <stdlib.h>
#include <string.h>

#include "t3d_ctx.h"
#include "titan3dproto.h"

static int need(t3d_context *ctx)
{
	unsigned b = T3D_BUFFER_TABLE | T3D_BUFFER_TEXTURE;

	if ((ctx->buffers & b) != b)
		return t3d_fail(ctx, T3D_ESTATE, "texture needs a context with "
				"T3D_BUFFER_TEXTURE and T3D_BUFFER_TABLE (the "
				"inverse table)");
	return T3D_OK;
}

int t3d_texture_ready(t3d_context *ctx)
{
	if (ctx->inv_loaded)
		return T3D_OK;
	uint32_t *t = malloc(4096 * sizeof(uint32_t));
	if (!t)
		return t3d_fail(ctx, T3D_ENOMEM, "out of memory (inverse table)");
	t[0] = 1u << TB_INV_FRAC;
	for (uint32_t i = 1; i < 4096; i++)
		t[i] = (1u << TB_INV_FRAC) / i;
	t3d_pack_table(&ctx->pk, TB_TABLE_INVERSE, 0, TITAN3D_BUFFER_TABLE,
		       ctx->inv_x, ctx->inv_y, t, 4096);
	free(t);
	ctx->inv_loaded = true;
	return T3D_OK;
}

int t3d_texture_image(t3d_context *ctx, int slot, const uint32_t *texels)
{
	if (need(ctx))
		return ctx->err;
	if (slot < 0 || slot > 7 || !texels)
		return t3d_fail(ctx, T3D_EARG, "texture slot %d (0: 256 x 256, "
				"1-7: 64 x 64)", slot);
	if (ctx->in_begin)
		return t3d_fail(ctx, T3D_ESTATE, "t3d_texture_image inside "
				"t3d_begin");
	int size = slot ? 64 : 256;
	int x = slot ? 256 + 64 * (slot - 1) : 0;
	t3d_pack_table(&ctx->pk, TB_TABLE_TEXTURE, (uint32_t)slot,
		       TITAN3D_BUFFER_TEXTURE, x, 0, texels,
		       (size_t)size * size);
	ctx->tex_loaded[slot] = true;
	return t3d_maybe_flush(ctx);
}

int t3d_texture(t3d_context *ctx, int slot)
{
	if (slot < 0) {
		ctx->tex_slot = -1;
		return T3D_OK;
	}
	if (slot == T3D_SUMMED_AREA) { /* t3d_summed_area.c */
		if (!ctx->sat || !(ctx->buffers & T3D_BUFFER_TABLE))
			return t3d_fail(ctx, T3D_ESTATE, "summed-area texture "
					"needs an image (t3d_summed_area_image) "
					"and T3D_BUFFER_TABLE");
		ctx->tex_slot = slot;
		return T3D_OK;
	}
	if (need(ctx))
		return ctx->err;
	if (slot > 7 || !ctx->tex_loaded[slot])
		return t3d_fail(ctx, T3D_ESTATE, "texture slot %d has no image",
				slot);
	ctx->tex_slot = slot;
	return T3D_OK;
}

int t3d_lookup2d_table(t3d_context *ctx, const uint32_t *rgb)
{
	if (!(ctx->buffers & T3D_BUFFER_TABLE))
		return t3d_fail(ctx, T3D_ESTATE, "the 2D lookup table needs a "
				"context with T3D_BUFFER_TABLE");
	if (!rgb || ctx->in_begin)
		return t3d_fail(ctx, T3D_EARG, "t3d_lookup2d_table: no table or "
				"inside t3d_begin");
	for (int i = 0; i < 65536; i++)
		if (rgb[i] > 0xffffffu)
			return t3d_fail(ctx, T3D_EARG, "2D lookup entry %d is "
					"0x%x: 24 bits", i, rgb[i]);
	if (!ctx->lut && !(ctx->lut = malloc(65536 * sizeof(uint32_t))))
		return t3d_fail(ctx, T3D_ENOMEM, "out of memory (2D lookup)");
	memcpy(ctx->lut, rgb, 65536 * sizeof(uint32_t));
	ctx->lut_loaded = false;
	t3d_lookup2d_ready(ctx);
	return t3d_maybe_flush(ctx);
}

int t3d_lookup2d_ready(t3d_context *ctx)
{
	if (ctx->lut_loaded)
		return T3D_OK;
	if (!ctx->lut)
		return t3d_fail(ctx, T3D_ESTATE, "no 2D lookup table");
	t3d_pack_table(&ctx->pk, TB_TABLE_LOOKUP2D, 0, TITAN3D_BUFFER_TABLE,
		       ctx->lut_x, ctx->lut_y, ctx->lut, 65536);
	ctx->lut_loaded = true;
	return T3D_OK;
}

int t3d_lookup2d(t3d_context *ctx, bool on)
{
	if (on && !ctx->lut)
		return t3d_fail(ctx, T3D_ESTATE, "t3d_lookup2d: no table loaded "
				"(t3d_lookup2d_table)");
	ctx->lookup2d = on;
	return T3D_OK;
}

void t3d_texcoord2f(t3d_context *ctx, double s, double t)
{
	ctx->texcoord[0] = s;
	ctx->texcoord[1] = t;
}

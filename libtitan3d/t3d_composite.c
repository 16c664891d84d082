/*
 * Compositing (§4.5: "the PCE structure is very flexible in providing a
 * choice for selecting source data for compositing. It can be either an
 * image data residing in system memory or interpolated data, derived at
 * the IPE level"): both sources. Interpolated: polygons in the OVER mode
 * (t3d_prim.c, t3d_setup_alpha) with the alpha set here. System memory:
 * t3d_composite_image sends the image in the data buffer and one COMPUTE
 * COMPOSITE packet over its rectangle (§2.4's compute phase), which the
 * server clips to the window with the data moved along. Exact: the
 * arithmetic is the board's, 8-bit premultiplied channels.
 */
#include <string.h>

#include "t3d_ctx.h"

void t3d_alpha(t3d_context *ctx, double a)
{
	ctx->alpha = a < 0 ? 0 : a > 1 ? 1 : a;
}

void t3d_blend(t3d_context *ctx, bool on)
{
	ctx->blend = on;
}

int t3d_composite_image(t3d_context *ctx, int x, int y, int w, int h,
			const uint32_t *px, enum t3d_composite_op op)
{
	if (ctx->in_begin)
		return t3d_fail(ctx, T3D_ESTATE, "t3d_composite_image inside "
				"t3d_begin");
	if ((int)op < T3D_OP_CLEAR || op > T3D_OP_PLUS || !px || w <= 0 ||
	    h <= 0 || w > TB_QUAD_W || h > TB_QUAD_H)
		return t3d_fail(ctx, T3D_EARG, "t3d_composite_image: %dx%d, "
				"operator %d", w, h, (int)op);
	/* only the part inside the window: the server clips too, but the
	 * board's rectangle must not start left of or above the window */
	int x0 = x < 0 ? 0 : x, y0 = y < 0 ? 0 : y;
	int x1 = x + w > ctx->vp.win_w ? ctx->vp.win_w : x + w;
	int y1 = y + h > ctx->vp.win_h ? ctx->vp.win_h : y + h;
	if (x1 <= x0 || y1 <= y0)
		return ctx->err;
	size_t stride = (size_t)w * 4;
	const uint8_t *first = (const uint8_t *)(px + (size_t)(y0 - y) * w +
						 (x0 - x));
	t3d_pack_end_segments(&ctx->pk);
	t3d_pack_state(&ctx->pk);
	uint32_t off = tb_data_append(&ctx->pk.cb, first,
				      (size_t)(y1 - y0 - 1) * stride +
					      (size_t)(x1 - x0) * 4);
	tb_emit_compute(&ctx->pk.cb, TB_COMPUTE_COMPOSITE, x0, y0, x1 - x0,
			y1 - y0, TB_SRC_DATA, off, (uint32_t)stride,
			(uint32_t)op);
	return t3d_maybe_flush(ctx);
}

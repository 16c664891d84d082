/*
 * Transparency (§4.7): "a succession of stages, each composed of a
 * closest layer evaluation draw phase, followed by a shading integration
 * compute phase". Surfaces carry a transmission coefficient t
 * (t3d_transmission; 0 opaque). Per stage k:
 *
 *  - draw phase: the window and the Z buffer are cleared, the opaque
 *    polygons (t = 0) are drawn first into Z alone, one depth unit
 *    farther than they are: the bound "until an opaque surface"; then
 *    the scene is drawn with the two-depth visibility test (the PEEL
 *    operator: z less than this phase's closest so far in Z, and greater
 *    than the previous layer's depth in the BUILDUP buffer), so nothing
 *    behind the nearest opaque surface is found, each pixel the layer's
 *    reflected light c·(1 - t) with the opacity 1 - t in bits 24-31;
 *    then the Z buffer is copied into BUILDUP for the next stage;
 *  - integration: the IPE's multiply scales the layer by the light the
 *    layers in front let through (COMPUTE COMPOSITE OUT_REVERSE: layer ·
 *    (1 - opacity so far)), and the pixel add (COMPUTE ADD) adds it to
 *    the partial shading in BUILDUP2, whose bits 24-31 build up the
 *    opacity in front (a + a_k (1 - a)).
 *
 * A pixel whose layers reached an opaque surface (t = 0) has opacity 255
 * and no layer left within its bound; the stages stop after max_layers
 * or when a draw phase draws nothing (the context's pixel count, one
 * round trip per stage), which is the stage after every pixel reached
 * its opaque surface or its last layer: the passes are the transparent
 * layers in front of the opaque surfaces, plus one for those surfaces. The background shows through what is left (COMPOSITE
 * OVER_REVERSE of the FG register), and BUILDUP2 is copied to the window.
 * Approximates: surfaces at exactly the depth of the previous layer are
 * skipped (the test is strict); the arithmetic is the board's 8 bits.
 *
 * t3d_transparency_over composites transparent surfaces over what the
 * window and the Z buffer already hold (an opaque scene drawn by any
 * means: shadows, CSG, radiosity), peeling from the back: the buildup
 * buffer starts as the inverted opaque depth (an area copy with the
 * COPY_INVERTED raster op), the surfaces are drawn with their depth
 * inverted (~z, exact), so that the PEEL operator's "greater than the
 * previous layer" means nearer than it and the LESS test against the
 * phase's depth (BUILDUP2 as Z_QUAD) finds the farthest layer left; a
 * second draw of the surfaces with the EQUAL test composites just that
 * layer over the window (the OVER mode: the MAC and the add of the
 * integration), and its depth becomes the next stage's bound.
 */
#include "t3d_ctx.h"
#include "titan3dproto.h"

void t3d_transmission(t3d_context *ctx, double t)
{
	t3d_alpha(ctx, 1 - t);
}

static uint32_t pixel8(double r, double g, double b)
{
	double c[3] = { r, g, b };
	uint32_t p = 0;
	for (int k = 0; k < 3; k++) {
		double v = c[k] < 0 ? 0 : c[k] > 1 ? 1 : c[k];
		p |= (uint32_t)(v * 255 + 0.5) << (16 - 8 * k);
	}
	return p;
}

/* pixels the context wrote so far, or -1 (the error is recorded) */
static int64_t pixels_written(t3d_context *ctx)
{
	t3d_stats st;
	if (t3d_flush(ctx) != T3D_OK || t3d_stats_get(ctx, &st) != T3D_OK)
		return -1;
	return (int64_t)st.pixels;
}

/* The nearest opaque polygon's depth plus one unit into Z: the layers'
 * LESS test then finds the opaque surface itself and nothing behind it */
static void opaque_bound(t3d_context *ctx,
			 void (*draw)(t3d_context *ctx, void *arg), void *arg)
{
	ctx->pk.want.write_en = TB_WE_Z;
	ctx->pass_opaque = true;
	ctx->z_offset = -1;
	draw(ctx, arg);
	ctx->z_offset = 0;
	ctx->pass_opaque = false;
}

/* the checks both algorithms make before drawing: the buffers, the
 * layer count, a draw callback, outside t3d_begin and into the window */
static int check_args(t3d_context *ctx, const char *fn, int max_layers,
		      void (*draw)(t3d_context *ctx, void *arg))
{
	unsigned need = T3D_BUFFER_Z | T3D_BUFFER_BUILDUP | T3D_BUFFER_BUILDUP2;

	if ((ctx->buffers & need) != need)
		return t3d_fail(ctx, T3D_ESTATE, "transparency needs "
				"T3D_BUFFER_Z, T3D_BUFFER_BUILDUP and "
				"T3D_BUFFER_BUILDUP2");
	if (!draw || max_layers < 1 || max_layers > 255)
		return t3d_fail(ctx, T3D_EARG, "transparency with %d layers "
				"(1..255) or no draw function", max_layers);
	if (ctx->in_begin || ctx->pk.want.dst_buffer != TITAN3D_BUFFER_WINDOW)
		return t3d_fail(ctx, T3D_ESTATE, "%s inside t3d_begin or with "
				"the back buffer drawn", fn);
	return ctx->err;
}

/* both algorithms' end: the state as before but for the buildup buffers
 * the stages chose, and the stage count k unless the draw callback left
 * a t3d_begin open or the flush failed */
static int finish(t3d_context *ctx, t3d_hwstate save, int k)
{
	save.buildup = ctx->pk.want.buildup;
	save.buildup2 = ctx->pk.want.buildup2;
	ctx->pk.want = save;
	if (ctx->in_begin)
		return t3d_fail(ctx, T3D_ESTATE, "the draw callback left a "
				"t3d_begin open");
	int rc = t3d_flush(ctx);
	return rc ? rc : k;
}

int t3d_transparency_scene(t3d_context *ctx, int max_layers, double bg_r,
			   double bg_g, double bg_b,
			   void (*draw)(t3d_context *ctx, void *arg), void *arg)
{
	int err = check_args(ctx, "t3d_transparency_scene", max_layers, draw);
	if (err)
		return err;
	t3d_hwstate save = ctx->pk.want;
	const uint32_t far = 0xffffffffu;
	/* the partial shading (nothing, opacity 0) and the previous layer's
	 * depth (nearer than anything) */
	t3d_mp_clear(ctx, TITAN3D_BUFFER_BUILDUP2, true, 0, -1, 0);
	t3d_mp_clear(ctx, TITAN3D_BUFFER_BUILDUP, true, 0, -1, 0);
	int k;
	for (k = 0; k < max_layers; k++) {
		t3d_mp_clear(ctx, TITAN3D_BUFFER_WINDOW, true, 0,
			     TITAN3D_BUFFER_Z, far);
		ctx->pk.want.dst_buffer = TITAN3D_BUFFER_WINDOW;
		ctx->pk.want.zfunc = TB_Z_LESS;
		ctx->pk.want.buildup = TITAN3D_BUFFER_BUILDUP;
		ctx->pass_alpha = true; /* the same triangles as the layers */
		opaque_bound(ctx, draw, arg);
		int64_t before = ctx->in_begin ? -1 : pixels_written(ctx);
		if (before < 0) {
			ctx->pass_alpha = false;
			break;
		}
		ctx->pk.want.write_en = TB_WE_DATA | TB_WE_Z;
		ctx->pass_op = k ? TB_PASS_PEEL : TB_PASS_NONE;
		draw(ctx, arg);
		ctx->pass_op = TB_PASS_NONE;
		ctx->pass_alpha = false;
		ctx->pk.want.zfunc = save.zfunc;
		ctx->pk.want.write_en = save.write_en;
		if (ctx->in_begin)
			return t3d_fail(ctx, T3D_ESTATE, "the draw callback "
					"left a t3d_begin open");
		int64_t after = pixels_written(ctx);
		if (after < 0)
			break;
		if (after == before) /* no layer left anywhere */
			break;
		ctx->n_passes++;
		/* this layer's depth is the next stage's lower bound */
		t3d_mp_copy(ctx, TITAN3D_BUFFER_Z, TITAN3D_BUFFER_BUILDUP);
		t3d_mp_compute(ctx, TB_COMPUTE_COMPOSITE, TB_SRC_QUAD,
			       TITAN3D_BUFFER_BUILDUP2, TITAN3D_BUFFER_WINDOW,
			       TB_PD_OUT_REVERSE);
		t3d_mp_compute(ctx, TB_COMPUTE_ADD, TB_SRC_QUAD,
			       TITAN3D_BUFFER_WINDOW, TITAN3D_BUFFER_BUILDUP2, 0);
	}
	ctx->pk.want.fg = 0xff000000u | pixel8(bg_r, bg_g, bg_b);
	t3d_mp_compute(ctx, TB_COMPUTE_COMPOSITE, TB_SRC_FG, 0,
		       TITAN3D_BUFFER_BUILDUP2, TB_PD_OVER_REVERSE);
	t3d_mp_copy(ctx, TITAN3D_BUFFER_BUILDUP2, TITAN3D_BUFFER_WINDOW);
	return finish(ctx, save, k);
}

int t3d_transparency_over(t3d_context *ctx, int max_layers,
			  void (*draw)(t3d_context *ctx, void *arg), void *arg)
{
	const uint32_t WIN = TITAN3D_BUFFER_WINDOW, BU = TITAN3D_BUFFER_BUILDUP;
	const uint32_t BU2 = TITAN3D_BUFFER_BUILDUP2;

	int err = check_args(ctx, "t3d_transparency_over", max_layers, draw);
	if (err)
		return err;
	t3d_hwstate save = ctx->pk.want;
	bool blend = ctx->blend;
	/* the bound: the opaque depth, inverted */
	t3d_pack_end_segments(&ctx->pk);
	ctx->pk.want.dst_buffer = BU;
	ctx->pk.want.src_buffer = TITAN3D_BUFFER_Z;
	ctx->pk.want.zfunc = TB_Z_ALWAYS;
	ctx->pk.want.write_en = TB_WE_DATA;
	ctx->pk.want.planemask = 0xffffffffu;
	t3d_pack_state(&ctx->pk);
	tb_emit_reg(&ctx->pk.cb, TB_REG_ROP, TB_ROP_COPY_INVERTED);
	tb_emit_copy_area(&ctx->pk.cb, 0, 0, 0, 0, ctx->vp.win_w,
			  ctx->vp.win_h);
	tb_emit_reg(&ctx->pk.cb, TB_REG_ROP, TB_ROP_COPY);
	ctx->pk.want = save;
	int k;
	ctx->z_invert = true;
	for (k = 0; k < max_layers && !ctx->err; k++) {
		/* the phase's depth in BUILDUP2: nothing found yet */
		t3d_mp_clear(ctx, WIN, false, 0, (int)BU2, 0xffffffffu);
		int64_t before = pixels_written(ctx);
		/* find the farthest layer in front of the bound */
		ctx->pk.want.dst_buffer = WIN;
		ctx->pk.want.z_buffer = (int)BU2;
		ctx->pk.want.buildup = (int)BU;
		ctx->pk.want.zfunc = TB_Z_LESS;
		ctx->pk.want.write_en = TB_WE_Z;
		ctx->pass_op = TB_PASS_PEEL;
		ctx->pass_alpha = true; /* the same triangles as the OVER draw */
		draw(ctx, arg);
		ctx->pass_op = TB_PASS_NONE;
		ctx->pass_alpha = false;
		int64_t after = pixels_written(ctx);
		if (before < 0 || after < 0 || after == before) {
			ctx->pk.want = save;
			break;
		}
		/* composite that layer over the window */
		ctx->pk.want.zfunc = TB_Z_EQUAL;
		ctx->pk.want.write_en = TB_WE_DATA;
		ctx->blend = true;
		draw(ctx, arg);
		ctx->blend = blend;
		ctx->pk.want = save;
		ctx->n_passes++;
		t3d_mp_copy(ctx, BU2, BU);
		if (ctx->in_begin)
			break;
	}
	ctx->z_invert = false;
	ctx->blend = blend;
	return finish(ctx, save, k);
}

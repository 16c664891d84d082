/*
 * General anti-aliasing (§4.8): "a draw phase followed by a filter phase.
 * For each draw phase, the image is generated with a sub-pixel offset ...
 * The filter phase ... computes sub-pixel intensity contribution and
 * integrates the result to the partially integrated image. Filter
 * arithmetic is handled at the IPE MAC and assumes 16 bits for both the
 * normalized filter coefficients and the pixel color channel. ... A final
 * normalization phase truncates the 16 bits to 8 bits color channels."
 * The library drives the stages: it clears the two buildup quadrants (the
 * 16-bit r:g and b:a channels), runs the application's draw once per
 * sample with the viewport moved by the sample's offset, follows each
 * draw with a COMPUTE MAC of the window into the buildup (a box filter:
 * every sample weighs 1/n), and ends with a COMPUTE NORMALISE into the
 * window. t3d_antialias_scene is a box filter over the pixel with the
 * fixed patterns below; t3d_antialias_filter selects the kernel (box,
 * tent, Gaussian), its width (1 to 4 pixels: "the number of rendering
 * stages are determined by the filter kernel area") and a grid of
 * samples over it, with 16-bit coefficients normalised to sum to one.
 * Approximates: the kernel by its samples on a regular grid.
 */
#include <math.h>
#include <string.h>

#include "t3d_ctx.h"
#include "titan3dproto.h"

/* offsets in pixels from the pixel centre, for 1, 4 and 8 samples: a
 * point, a rotated grid, and an 8-queens pattern */
static const double pat1[1][2] = { { 0, 0 } };
static const double pat4[4][2] = { { -0.375, -0.125 }, { 0.125, -0.375 },
				   { 0.375, 0.125 }, { -0.125, 0.375 } };
static const double pat8[8][2] = {
	{ -0.4375, -0.0625 }, { -0.3125, 0.3125 }, { -0.1875, -0.4375 },
	{ -0.0625, 0.1875 }, { 0.0625, -0.1875 }, { 0.1875, 0.4375 },
	{ 0.3125, -0.3125 }, { 0.4375, 0.0625 } };

int t3d_antialias_offsets(int samples, double (*out)[2])
{
	const double (*p)[2] = samples == 1 ? pat1 : samples == 4 ? pat4 :
			       samples == 8 ? pat8 : NULL;

	if (!p)
		return T3D_EARG;
	if (out)
		memcpy(out, p, (size_t)samples * sizeof(p[0]));
	return T3D_OK;
}

static void clear_buildup(t3d_context *ctx, uint32_t buf)
{
	uint32_t dst = ctx->pk.want.dst_buffer, bg = ctx->pk.want.bg;

	ctx->pk.want.dst_buffer = buf;
	ctx->pk.want.bg = 0;
	t3d_pack_clear(&ctx->pk, true, false, 0, 0, ctx->vp.win_w,
		       ctx->vp.win_h);
	ctx->pk.want.dst_buffer = dst;
	ctx->pk.want.bg = bg;
}

static void compute(t3d_context *ctx, enum tb_compute_op op,
		    enum tb_compute_src src, uint32_t arg)
{
	t3d_pack_end_segments(&ctx->pk);
	t3d_pack_state(&ctx->pk);
	tb_emit_reg(&ctx->pk.cb, TB_REG_BUILDUP_QUAD, TITAN3D_BUFFER_BUILDUP);
	tb_emit_reg(&ctx->pk.cb, TB_REG_BUILDUP2_QUAD, TITAN3D_BUFFER_BUILDUP2);
	tb_emit_compute(&ctx->pk.cb, op, 0, 0, ctx->vp.win_w, ctx->vp.win_h,
			src, 0, 0, arg);
}

/* the stages: a draw phase per sample, each followed by its filter
 * phase (MAC with the sample's normalised coefficient), then the
 * normalisation phase */
static int run(t3d_context *ctx, int n, const double (*off)[2],
	       const uint32_t *weight,
	       void (*draw)(t3d_context *ctx, void *arg), void *arg)
{
	unsigned need = T3D_BUFFER_BUILDUP | T3D_BUFFER_BUILDUP2;

	if ((ctx->buffers & need) != need)
		return t3d_fail(ctx, T3D_ESTATE, "full-scene anti-aliasing needs "
				"T3D_BUFFER_BUILDUP and T3D_BUFFER_BUILDUP2");
	if (ctx->in_begin ||
	    ctx->pk.want.dst_buffer != TITAN3D_BUFFER_WINDOW)
		return t3d_fail(ctx, T3D_ESTATE, "anti-aliasing inside "
				"t3d_begin or with the back buffer drawn");
	clear_buildup(ctx, TITAN3D_BUFFER_BUILDUP);
	clear_buildup(ctx, TITAN3D_BUFFER_BUILDUP2);
	for (int k = 0; k < n && !ctx->err; k++) {
		/* the image moves by the offset, so the pixel centre sees the
		 * scene at centre - offset; t3d_viewport inside draw keeps it */
		ctx->jitter[0] = off[k][0];
		ctx->jitter[1] = off[k][1];
		ctx->vp.x += off[k][0];
		ctx->vp.y += off[k][1];
		draw(ctx, arg);
		ctx->vp.x -= off[k][0];
		ctx->vp.y -= off[k][1];
		ctx->jitter[0] = ctx->jitter[1] = 0;
		if (ctx->in_begin)
			return t3d_fail(ctx, T3D_ESTATE, "the draw callback "
					"left a t3d_begin open");
		compute(ctx, TB_COMPUTE_MAC, TB_SRC_QUAD, weight[k]);
		ctx->n_passes++;
		/* sent now: the draw callback may draw through another
		 * context (t3d_subpixel_offset), whose next sample must not
		 * overtake this filter phase */
		t3d_flush(ctx);
	}
	compute(ctx, TB_COMPUTE_NORMALISE, TB_SRC_QUAD, 0);
	return t3d_flush(ctx);
}

int t3d_antialias_scene(t3d_context *ctx, int samples,
			void (*draw)(t3d_context *ctx, void *arg), void *arg)
{
	double off[8][2];
	uint32_t weight[8];

	if (!draw || t3d_antialias_offsets(samples, off) != T3D_OK)
		return t3d_fail(ctx, T3D_EARG, "anti-aliasing with %d samples "
				"(1, 4 or 8)", samples);
	for (int k = 0; k < samples; k++)
		weight[k] = samples == 1 ? 65535u : 65536u / (uint32_t)samples;
	return run(ctx, samples, (const double (*)[2])off, weight, draw, arg);
}

/* the kernel's value at (x, y), r its half width */
static double kernel(enum t3d_filter f, double x, double y, double r)
{
	switch (f) {
	case T3D_FILTER_TENT:
		return (1 - fabs(x) / r) * (1 - fabs(y) / r);
	case T3D_FILTER_GAUSSIAN: {
		double s = r / 2; /* the support is two standard deviations */
		return exp(-(x * x + y * y) / (2 * s * s));
	}
	default:
		return 1;
	}
}

int t3d_antialias_filter_weights(enum t3d_filter f, double width, int grid,
				 double (*off)[2], uint32_t *weight)
{
	if ((int)f < T3D_FILTER_BOX || f > T3D_FILTER_GAUSSIAN ||
	    !(width >= 1 && width <= 4) || grid < 1 || grid > 8)
		return T3D_EARG;
	int n = grid * grid;
	double w[64], sum = 0, r = width / 2;
	for (int j = 0; j < grid; j++)
		for (int i = 0; i < grid; i++) {
			int k = j * grid + i;
			off[k][0] = -r + width * (i + 0.5) / grid;
			off[k][1] = -r + width * (j + 0.5) / grid;
			w[k] = kernel(f, off[k][0], off[k][1], r);
			sum += w[k];
		}
	/* normalised 16-bit coefficients summing to 65536 (one sample:
	 * 65535, the largest a coefficient holds); the rounding's
	 * remainder goes to the largest */
	if (n == 1) {
		weight[0] = 65535;
		return T3D_OK;
	}
	int64_t total = 0;
	int big = 0;
	for (int k = 0; k < n; k++) {
		weight[k] = (uint32_t)llround(w[k] / sum * 65536);
		total += weight[k];
		if (weight[k] > weight[big])
			big = k;
	}
	weight[big] = (uint32_t)((int64_t)weight[big] + 65536 - total);
	if (weight[big] > 65535)
		weight[big] = 65535;
	return T3D_OK;
}

int t3d_antialias_filter(t3d_context *ctx, enum t3d_filter f, double width,
			 int grid, void (*draw)(t3d_context *ctx, void *arg),
			 void *arg)
{
	double off[64][2];
	uint32_t weight[64];

	if (!draw || t3d_antialias_filter_weights(f, width, grid, off,
						  weight) != T3D_OK)
		return t3d_fail(ctx, T3D_EARG, "anti-aliasing filter %d, width "
				"%g (1..4 pixels), %d x %d samples (1..8)",
				(int)f, width, grid, grid);
	return run(ctx, grid * grid, (const double (*)[2])off, weight, draw,
		   arg);
}

void t3d_subpixel_offset(t3d_context *ctx, double dx, double dy)
{
	ctx->vp.x += dx - ctx->jitter[0];
	ctx->vp.y += dy - ctx->jitter[1];
	ctx->jitter[0] = dx;
	ctx->jitter[1] = dy;
}

void t3d_get_subpixel_offset(const t3d_context *ctx, double *dx, double *dy)
{
	*dx = ctx->jitter[0];
	*dy = ctx->jitter[1];
}

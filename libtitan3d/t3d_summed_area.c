/*
 * Summed-area texture (§4.6, "filtered texture using summed area lookup
 * [5] in system memory: in this mode the renderer performs inverse
 * mapping and stores texture coordinates (u, v) in one pixel memory
 * quadrant. Subsequently, the Stardent 3000 vector processor scans the
 * image bounding box, retrieves texture coordinates and applies repeated
 * integration filtering in a summed area lookup table form. Filtered
 * texture pixels are then copied from system memory to the pixel memory.
 * A destination shaded image is textured by applying the pixel multiply
 * operation to a source filtered texture image"). The passes of
 * t3d_summed_area_scene:
 *
 *  - shade: the scene drawn as usual, its summed-area polygons shaded
 *    (lit, coloured) but not textured, into the window and the Z buffer;
 *  - inverse mapping: BUILDUP cleared to 0xffffffff (no surface), the
 *    summed-area polygons drawn again into it in TEXTURE mode with UV_OUT
 *    (the board's perspective division writes u | v << 16) under the
 *    EQUAL depth test, so only the visible surfaces leave coordinates;
 *  - the host (the vector processor's part): BUILDUP read back over the
 *    S_bus; per pixel a box of the texture as wide as the pixel's
 *    footprint (the largest change of u, and of v, to the neighbouring
 *    pixels, at least one texel) averaged from the summed-area tables in
 *    four lookups per channel, wrapping at the image's edges;
 *  - multiply: the filtered image back by DMA as a COMPUTE MULTIPLY's
 *    source over the rows that hold a surface; pixels of no surface are
 *    0xffffffff, which leaves the window as it is.
 *
 * Approximates: the footprint is the box Crow's method takes (axis-
 * aligned, from neighbour differences of the board's integer texel
 * coordinates), so it blurs anisotropic footprints more than needed.
 */
#include <stdlib.h>
#include <string.h>

#include "t3d_ctx.h"
#include "titan3dproto.h"

#define NONE 0xffffffffu
#define BAND_PIXELS (64 * 1024) /* one COMPUTE packet's rows at most */

void t3d_summed_area_free(t3d_context *ctx)
{
	free(ctx->sat);
	ctx->sat = NULL;
	ctx->sat_w = ctx->sat_h = 0;
}

/* sat[((y * (w + 1)) + x) * 4 + c]: the sum of channel c (0 b, 1 g, 2 r,
 * 3 a: byte order of the pixel) over texels [0, x) x [0, y); 255 * 4096^2
 * fits 32 bits */
int t3d_summed_area_image(t3d_context *ctx, int w, int h,
			  const uint32_t *texels)
{
	if (w < 1 || h < 1 || w > 4096 || h > 4096 || !texels)
		return t3d_fail(ctx, T3D_EARG, "summed-area image %dx%d "
				"(1..4096 each way)", w, h);
	size_t n = (size_t)(w + 1) * (size_t)(h + 1) * 4;
	uint32_t *sat = malloc(n * sizeof(*sat));
	if (!sat)
		return t3d_fail(ctx, T3D_ENOMEM, "out of memory (summed-area "
				"table of %dx%d)", w, h);
	size_t row = (size_t)(w + 1) * 4;
	memset(sat, 0, row * sizeof(*sat));
	for (int y = 0; y < h; y++) {
		uint32_t *above = sat + (size_t)y * row, *cur = above + row;
		uint32_t run[4] = { 0, 0, 0, 0 };
		memset(cur, 0, 4 * sizeof(*cur));
		for (int x = 0; x < w; x++) {
			uint32_t t = texels[(size_t)y * w + x];
			for (int c = 0; c < 4; c++) {
				run[c] += t >> (8 * c) & 255;
				cur[(x + 1) * 4 + c] = above[(x + 1) * 4 + c] +
						       run[c];
			}
		}
	}
	free(ctx->sat);
	ctx->sat = sat;
	ctx->sat_w = w;
	ctx->sat_h = h;
	return T3D_OK;
}

/* Channel sums over [x0, x1) x [y0, y1) inside the image. */
static void box_sum(const t3d_context *ctx, int x0, int y0, int x1, int y1,
		    uint64_t s[4])
{
	size_t row = (size_t)(ctx->sat_w + 1) * 4;
	const uint32_t *a = ctx->sat + (size_t)y0 * row + (size_t)x0 * 4;
	const uint32_t *b = ctx->sat + (size_t)y0 * row + (size_t)x1 * 4;
	const uint32_t *c = ctx->sat + (size_t)y1 * row + (size_t)x0 * 4;
	const uint32_t *d = ctx->sat + (size_t)y1 * row + (size_t)x1 * 4;
	for (int k = 0; k < 4; k++)
		s[k] += (uint64_t)d[k] - b[k] - c[k] + a[k];
}

static int wrap(int v, int n)
{
	v %= n;
	return v < 0 ? v + n : v;
}

/* The mean texel of the box [u0, u0 + wu) x [v0, v0 + wv) of the wrapped
 * image (wu <= width, wv <= height): at most four pieces. */
uint32_t t3d_summed_area_box(const t3d_context *ctx, int u0, int v0, int wu,
			     int wv)
{
	int W = ctx->sat_w, H = ctx->sat_h;
	int x0 = wrap(u0, W), y0 = wrap(v0, H);
	int xs[2][2] = { { x0, x0 + wu < W ? x0 + wu : W },
			 { 0, x0 + wu > W ? x0 + wu - W : 0 } };
	int ys[2][2] = { { y0, y0 + wv < H ? y0 + wv : H },
			 { 0, y0 + wv > H ? y0 + wv - H : 0 } };
	uint64_t s[4] = { 0, 0, 0, 0 };
	for (int i = 0; i < 2; i++)
		for (int j = 0; j < 2; j++)
			if (xs[i][1] > xs[i][0] && ys[j][1] > ys[j][0])
				box_sum(ctx, xs[i][0], ys[j][0], xs[i][1],
					ys[j][1], s);
	uint64_t n = (uint64_t)wu * (uint64_t)wv;
	uint32_t px = 0;
	for (int k = 0; k < 4; k++)
		px |= (uint32_t)((s[k] + n / 2) / n) << (8 * k);
	return px;
}

/* The change of coordinate k (0 u, 1 v) from p to q, the shorter way
 * round the wrapped image; -1 when q has no surface. */
static int change(const t3d_context *ctx, uint32_t p, uint32_t q, int k)
{
	if (q == NONE)
		return -1;
	int n = k ? ctx->sat_h : ctx->sat_w;
	int d = (int)(q >> (16 * k) & 0xffff) - (int)(p >> (16 * k) & 0xffff);
	d = wrap(d, n);
	return d > n / 2 ? n - d : d;
}

/* The footprint's width along coordinate k of pixel (x, y) of the w x h
 * read-back: the largest change to the pixels around it. */
static int footprint(const t3d_context *ctx, const uint32_t *uv, int w,
		     int h, int x, int y, int k)
{
	uint32_t p = uv[(size_t)y * w + x];
	int f = 1;
	static const int dx[4] = { 1, -1, 0, 0 }, dy[4] = { 0, 0, 1, -1 };
	for (int i = 0; i < 4; i++) {
		int nx = x + dx[i], ny = y + dy[i];
		if (nx < 0 || ny < 0 || nx >= w || ny >= h)
			continue;
		int d = change(ctx, p, uv[(size_t)ny * w + nx], k);
		f = d > f ? d : f;
	}
	int n = k ? ctx->sat_h : ctx->sat_w;
	return f < n ? f : n;
}

void t3d_summed_area_filter(const t3d_context *ctx, const uint32_t *uv,
			    int w, int h, uint32_t *out)
{
	for (int y = 0; y < h; y++)
		for (int x = 0; x < w; x++) {
			uint32_t p = uv[(size_t)y * w + x];
			if (p == NONE) {
				out[(size_t)y * w + x] = NONE;
				continue;
			}
			int wu = footprint(ctx, uv, w, h, x, y, 0);
			int wv = footprint(ctx, uv, w, h, x, y, 1);
			int u = (int)(p & 0xffff), v = (int)(p >> 16);
			out[(size_t)y * w + x] =
				t3d_summed_area_box(ctx, u - wu / 2, v - wv / 2,
						    wu, wv);
		}
}

/* COMPUTE MULTIPLY of rows [y0, y1) of the filtered image onto the
 * window, in bands that fit a buffer. */
static void multiply(t3d_context *ctx, const uint32_t *img, int w, int y0,
		     int y1)
{
	int band = BAND_PIXELS / w > 0 ? BAND_PIXELS / w : 1;
	t3d_pack_end_segments(&ctx->pk);
	t3d_pack_state(&ctx->pk);
	for (int y = y0; y < y1; y += band) {
		int n = y + band < y1 ? band : y1 - y;
		uint32_t off = tb_data_append(&ctx->pk.cb, img + (size_t)y * w,
					      (size_t)n * w * 4);
		tb_emit_compute(&ctx->pk.cb, TB_COMPUTE_MULTIPLY, 0, y, w, n,
				TB_SRC_DATA, off, (uint32_t)w * 4, 0);
		t3d_maybe_flush(ctx);
	}
}

static int check_args(t3d_context *ctx, void (*draw)(t3d_context *, void *))
{
	unsigned need = T3D_BUFFER_Z | T3D_BUFFER_BUILDUP | T3D_BUFFER_TABLE;
	if ((ctx->buffers & need) != need)
		return t3d_fail(ctx, T3D_ESTATE, "summed-area texture needs "
				"T3D_BUFFER_Z, T3D_BUFFER_BUILDUP (the u, v "
				"quadrant) and T3D_BUFFER_TABLE (the inverse "
				"table)");
	if (!ctx->sat)
		return t3d_fail(ctx, T3D_ESTATE, "no summed-area image "
				"(t3d_summed_area_image)");
	if (!draw || ctx->in_begin || ctx->sa_pass)
		return t3d_fail(ctx, T3D_ESTATE, "t3d_summed_area_scene: no "
				"draw function, inside t3d_begin or inside "
				"itself");
	if (!ctx->depth)
		return t3d_fail(ctx, T3D_ESTATE, "t3d_summed_area_scene needs "
				"the depth test on (the coordinates are kept "
				"for the visible surfaces)");
	if (ctx->pk.want.dst_buffer != TITAN3D_BUFFER_WINDOW)
		return t3d_fail(ctx, T3D_ESTATE, "t3d_summed_area_scene draws "
				"into the window, not the back buffer");
	return T3D_OK;
}

int t3d_summed_area_scene(t3d_context *ctx,
			  void (*draw)(t3d_context *ctx, void *arg), void *arg)
{
	if (check_args(ctx, draw))
		return ctx->err;
	int w = ctx->vp.win_w, h = ctx->vp.win_h;
	t3d_hwstate save = ctx->pk.want;

	ctx->sa_pass = T3D_SA_SHADE;
	draw(ctx, arg);
	t3d_mp_clear(ctx, TITAN3D_BUFFER_BUILDUP, true, NONE, -1, 0);
	ctx->pk.want.dst_buffer = TITAN3D_BUFFER_BUILDUP;
	ctx->pk.want.zfunc = TB_Z_EQUAL;
	ctx->pk.want.write_en = TB_WE_DATA;
	ctx->sa_pass = T3D_SA_UV;
	draw(ctx, arg);
	ctx->sa_pass = T3D_SA_NONE;
	ctx->pk.want = save;
	ctx->n_passes += 2;
	if (ctx->err)
		return ctx->err;

	uint32_t *uv = malloc((size_t)w * h * 2 * sizeof(*uv));
	if (!uv)
		return t3d_fail(ctx, T3D_ENOMEM, "out of memory (summed-area "
				"read-back)");
	uint32_t *img = uv + (size_t)w * h;
	int rc = t3d_read_pixels(ctx, T3D_READ_BACK, 0, 0, w, h, uv);
	if (rc == T3D_OK) {
		t3d_summed_area_filter(ctx, uv, w, h, img);
		int y0 = h, y1 = 0;
		for (int y = 0; y < h; y++)
			for (int x = 0; x < w; x++)
				if (uv[(size_t)y * w + x] != NONE) {
					y0 = y < y0 ? y : y0;
					y1 = y + 1;
					break;
				}
		if (y0 < y1)
			multiply(ctx, img, w, y0, y1);
		rc = t3d_flush(ctx);
	}
	free(uv);
	return rc;
}

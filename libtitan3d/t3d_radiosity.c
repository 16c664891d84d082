/*
 * Radiosity (§4.11): "the renderer is used as an accelerator for the
 * hemi-cube rendering part of the form-factor computation". The
 * hemi-cube at a point of a patch is five views of the scene (the top
 * face 128 x 128, four half side faces 128 x 64) drawn as an item buffer:
 * flat-shaded polygons whose colour is the patch's Id (Id + 1, 16 bits),
 * depth buffered. The plane mask packs two hemi-cubes into the two
 * 16-bit halves of each word ("we can pack the data for two five faced
 * hemi-cube cells in one draw buffer quadrant"): a 384 x 128 rectangle at
 * the window's top-left holds both, read back with ReadPixels (IOP DMA)
 * and decoded on the host, which sums the delta form factors (Cohen and
 * Greenberg) and solves by progressive refinement (Cohen et al. 1988),
 * shooting the two patches with the most unshot power per board pass.
 * The solution is displayed Gouraud shaded, vertex radiosities averaged
 * over the coplanar patches that share the vertex.
 *
 * Approximates: the hemi-cube's point sampling (aliasing of small or
 * distant patches), form factors from each patch's centre, patches as
 * planar convex quads.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "t3d_ctx.h"
#include "titan3dproto.h"

#define RES T3D_HEMICUBE_RES
#define HALF (RES / 2)
#define HC_W (3 * RES) /* top | +u, -u | +v, -v */
#define HC_H RES

static double now_s(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static void sub(const double a[3], const double b[3], double o[3])
{
	for (int k = 0; k < 3; k++)
		o[k] = a[k] - b[k];
}

static void cross(const double a[3], const double b[3], double o[3])
{
	o[0] = a[1] * b[2] - a[2] * b[1];
	o[1] = a[2] * b[0] - a[0] * b[2];
	o[2] = a[0] * b[1] - a[1] * b[0];
}

static double norm(double v[3])
{
	double l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
	if (l > 0)
		for (int k = 0; k < 3; k++)
			v[k] /= l;
	return l;
}

/* centre, unit normal and area of a planar quad */
static double patch_frame(const t3d_patch *p, double c[3], double n[3])
{
	double d0[3], d1[3];
	for (int k = 0; k < 3; k++)
		c[k] = (p->v[0][k] + p->v[1][k] + p->v[2][k] + p->v[3][k]) / 4;
	sub(p->v[2], p->v[0], d0);
	sub(p->v[3], p->v[1], d1);
	cross(d0, d1, n);
	return norm(n) / 2;
}

/* the delta form factor of a cell (§4.11's host part): top face cells
 * at (x, y, 1), side cells at (x, 1, z), x, y in -1..1, z in 0..1 */
static double dff_top(int i, int j)
{
	double x = -1 + (i + 0.5) * 2.0 / RES, y = -1 + (j + 0.5) * 2.0 / RES;
	double r = x * x + y * y + 1, da = 4.0 / (RES * RES);
	return da / (M_PI * r * r);
}

static double dff_side(int i, int row)
{
	double x = -1 + (i + 0.5) * 2.0 / RES, z = 1 - (row + 0.5) / HALF;
	double r = x * x + z * z + 1, da = 4.0 / (RES * RES);
	return z * da / (M_PI * r * r);
}

struct saved {
	t3d_mstack stack[2];
	int mode;
	t3d_vport vp;
	bool lighting, flat, depth;
	int cull, item_alpha;
	t3d_hwstate want;
	double color[3];
};

static void save(t3d_context *ctx, struct saved *s)
{
	memcpy(s->stack, ctx->stack, sizeof(s->stack));
	s->mode = ctx->mode;
	s->vp = ctx->vp;
	s->lighting = ctx->lighting;
	s->flat = ctx->flat;
	s->depth = ctx->depth;
	s->cull = ctx->cull;
	s->item_alpha = ctx->item_alpha;
	s->want = ctx->pk.want;
	memcpy(s->color, ctx->color, sizeof(s->color));
}

static void restore(t3d_context *ctx, const struct saved *s)
{
	memcpy(ctx->stack, s->stack, sizeof(s->stack));
	ctx->mode = s->mode;
	ctx->vp = s->vp;
	ctx->lighting = s->lighting;
	ctx->flat = s->flat;
	ctx->depth = s->depth;
	ctx->cull = s->cull;
	ctx->item_alpha = s->item_alpha;
	int bu = ctx->pk.want.buildup, bu2 = ctx->pk.want.buildup2;
	ctx->pk.want = s->want;
	ctx->pk.want.buildup = bu;
	ctx->pk.want.buildup2 = bu2;
	ctx->normal_dirty = true;
	memcpy(ctx->color, s->color, sizeof(s->color));
}

static void id_color(t3d_context *ctx, uint32_t id, bool high)
{
	/* low half: g:b = the Id; high half: the Id's low byte in r and
	 * its high byte in bits 24-31 (the ALPHA mode) */
	if (high) {
		ctx->color[0] = (id & 255) / 255.0;
		ctx->color[1] = ctx->color[2] = 0;
		ctx->item_alpha = (int)(id >> 8);
	} else {
		ctx->color[0] = 0;
		ctx->color[1] = (id >> 8) / 255.0;
		ctx->color[2] = (id & 255) / 255.0;
		ctx->item_alpha = -1;
	}
}

/* one hemi-cube into one 16-bit half of the item buffer */
static void draw_hemicube(t3d_context *ctx, const t3d_patch *p, int n,
			  const double pt[3], const double nrm[3], int self,
			  bool high, double size)
{
	double u[3], v[3], a[3] = { 1, 0, 0 };
	if (fabs(nrm[0]) > 0.6)
		a[0] = 0, a[1] = 1;
	cross(nrm, a, u);
	norm(u);
	cross(nrm, u, v);
	t3d_pack_end_segments(&ctx->pk);
	ctx->pk.want.planemask = high ? 0xffff0000u : 0x0000ffffu;
	ctx->pk.want.bg = 0;
	ctx->pk.want.clear_z = 0xffffffffu;
	t3d_pack_clear(&ctx->pk, !high, true, 0, 0, HC_W, HC_H);
	ctx->pk.want.zfunc = TB_Z_LESS;
	ctx->pk.want.write_en = TB_WE_DATA | TB_WE_Z;
	double nr = size * 1e-4, fr = size * 4;
	/* the faces: direction, up, viewport */
	const double *dir[5] = { nrm, u, NULL, v, NULL };
	double mu[3], mv[3];
	for (int k = 0; k < 3; k++)
		mu[k] = -u[k], mv[k] = -v[k];
	dir[2] = mu;
	dir[4] = mv;
	for (int f = 0; f < 5; f++) {
		int vx = f == 0 ? 0 : RES + RES * ((f - 1) / 2);
		int vy = f == 0 ? 0 : HALF * ((f - 1) % 2);
		ctx->mode = T3D_PROJECTION;
		t3d_load_identity(ctx);
		if (f == 0)
			t3d_frustum(ctx, -nr, nr, -nr, nr, nr, fr);
		else
			t3d_frustum(ctx, -nr, nr, 0, nr, nr, fr);
		ctx->mode = T3D_MODELVIEW;
		t3d_load_identity(ctx);
		const double *up = f == 0 ? v : nrm;
		t3d_look_at(ctx, pt[0], pt[1], pt[2], pt[0] + dir[f][0],
			    pt[1] + dir[f][1], pt[2] + dir[f][2], up[0], up[1],
			    up[2]);
		t3d_viewport(ctx, vx, vy, RES, f == 0 ? RES : HALF);
		for (int j = 0; j < n; j++) {
			if (j == self)
				continue;
			id_color(ctx, (uint32_t)j + 1, high);
			t3d_begin(ctx, T3D_QUADS);
			for (int k = 0; k < 4; k++)
				t3d_vertex3f(ctx, p[j].v[k][0], p[j].v[k][1],
					     p[j].v[k][2]);
			t3d_end(ctx);
		}
	}
}

static double scene_size(const t3d_patch *p, int n)
{
	double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
	for (int j = 0; j < n; j++)
		for (int k = 0; k < 4; k++)
			for (int a = 0; a < 3; a++) {
				lo[a] = fmin(lo[a], p[j].v[k][a]);
				hi[a] = fmax(hi[a], p[j].v[k][a]);
			}
	double d[3] = { hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2] };
	return sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}

int t3d_hemicube_form_factors(t3d_context *ctx, const t3d_patch *p, int n,
			      int count, const double (*point)[3],
			      const double (*normal)[3], const int *self,
			      double *const *F, t3d_radiosity_info *info)
{
	if (!(ctx->buffers & T3D_BUFFER_Z))
		return t3d_fail(ctx, T3D_ESTATE, "hemi-cubes need T3D_BUFFER_Z");
	if (ctx->vp.win_w < HC_W || ctx->vp.win_h < HC_H)
		return t3d_fail(ctx, T3D_ESTATE, "hemi-cubes need a window of "
				"at least %dx%d (it is %dx%d)", HC_W, HC_H,
				ctx->vp.win_w, ctx->vp.win_h);
	if (!p || n < 1 || n > 65535 || count < 1 || count > 2 || !point ||
	    !normal || !F)
		return t3d_fail(ctx, T3D_EARG, "t3d_hemicube_form_factors: %d "
				"patches (1..65535), %d hemi-cubes (1..2)", n,
				count);
	if (ctx->in_begin || ctx->pk.want.dst_buffer != TITAN3D_BUFFER_WINDOW)
		return t3d_fail(ctx, T3D_ESTATE, "hemi-cubes inside t3d_begin "
				"or with the back buffer drawn");
	uint32_t *cells = malloc((size_t)HC_W * HC_H * sizeof(*cells));
	if (!cells)
		return t3d_fail(ctx, T3D_ENOMEM, "hemi-cube: out of memory");
	struct saved s;
	save(ctx, &s);
	double size = scene_size(p, n);
	ctx->lighting = false;
	ctx->flat = true;
	ctx->cull = T3D_CULL_BACK; /* patches receive on their front */
	ctx->depth = true;
	for (int h = 0; h < count; h++) {
		double nn[3] = { normal[h][0], normal[h][1], normal[h][2] };
		norm(nn);
		draw_hemicube(ctx, p, n, point[h], nn, self ? self[h] : -1,
			      h == 1, size);
	}
	restore(ctx, &s);
	double t0 = now_s();
	int rc = t3d_read_pixels(ctx, T3D_READ_COLOR, 0, 0, HC_W, HC_H, cells);
	double t1 = now_s();
	if (info) {
		info->cells += (uint64_t)HC_W * HC_H * 2;
		info->readback_s += t1 - t0;
		info->hemicube_passes++;
	}
	ctx->n_passes++;
	for (int h = 0; h < count && rc == T3D_OK; h++) {
		memset(F[h], 0, (size_t)n * sizeof(double));
		for (int y = 0; y < HC_H; y++)
			for (int x = 0; x < HC_W; x++) {
				if (x >= RES && y >= RES)
					continue;
				uint32_t w = cells[y * HC_W + x];
				uint32_t id = h ? w >> 16 : w & 0xffff;
				if (!id || id > (uint32_t)n)
					continue;
				double d = x < RES ? dff_top(x, y) :
					   dff_side(x % RES, y % HALF);
				F[h][id - 1] += d;
			}
	}
	free(cells);
	return rc;
}

void t3d_radiosity_init(t3d_patch *p, int n)
{
	for (int j = 0; j < n; j++)
		for (int k = 0; k < 3; k++)
			p[j].rad[k] = p[j].unshot[k] = p[j].emit[k];
}

static double power(const t3d_patch *p, double area)
{
	return (p->unshot[0] + p->unshot[1] + p->unshot[2]) * area;
}

int t3d_radiosity_solve(t3d_context *ctx, t3d_patch *p, int n,
			int max_shots, double threshold,
			t3d_radiosity_info *info)
{
	t3d_radiosity_info dummy;
	if (!info)
		info = &dummy;
	memset(info, 0, sizeof(*info));
	if (!p || n < 1 || max_shots < 0)
		return t3d_fail(ctx, T3D_EARG, "t3d_radiosity_solve: %d patches, "
				"%d shots", n, max_shots);
	double *area = malloc((size_t)n * sizeof(double));
	double *F0 = malloc((size_t)n * 2 * sizeof(double));
	if (!area || !F0) {
		free(area);
		free(F0);
		return t3d_fail(ctx, T3D_ENOMEM, "radiosity: out of memory");
	}
	double total = 0, t0 = now_s();
	for (int j = 0; j < n; j++) {
		double c[3], nn[3];
		area[j] = patch_frame(&p[j], c, nn);
		for (int k = 0; k < 3; k++)
			info->emitted_power[k] += p[j].emit[k] * area[j];
	}
	total = info->emitted_power[0] + info->emitted_power[1] +
		info->emitted_power[2];
	int rc = T3D_OK;
	while (info->shots < max_shots && rc == T3D_OK) {
		/* the two patches with the most unshot power */
		int best[2] = { -1, -1 };
		for (int j = 0; j < n; j++) {
			double pw = power(&p[j], area[j]);
			if (best[0] < 0 || pw > power(&p[best[0]], area[best[0]])) {
				best[1] = best[0];
				best[0] = j;
			} else if (best[1] < 0 ||
				   pw > power(&p[best[1]], area[best[1]])) {
				best[1] = j;
			}
		}
		if (power(&p[best[0]], area[best[0]]) <= threshold * total)
			break;
		int count = best[1] >= 0 && info->shots + 1 < max_shots &&
			    power(&p[best[1]], area[best[1]]) > threshold * total ? 2 : 1;
		double pt[2][3], nn[2][3];
		double *F[2] = { F0, F0 + n };
		for (int h = 0; h < count; h++)
			patch_frame(&p[best[h]], pt[h], nn[h]);
		rc = t3d_hemicube_form_factors(ctx, p, n, count,
					       (const double (*)[3])pt,
					       (const double (*)[3])nn, best, F,
					       info);
		for (int h = 0; h < count && rc == T3D_OK; h++) {
			t3d_patch *s = &p[best[h]];
			for (int j = 0; j < n; j++) {
				if (F[h][j] <= 0 || j == best[h])
					continue;
				for (int k = 0; k < 3; k++) {
					double d = p[j].reflect[k] * s->unshot[k] *
						   F[h][j] * area[best[h]] / area[j];
					p[j].rad[k] += d;
					p[j].unshot[k] += d;
				}
			}
			memset(s->unshot, 0, sizeof(s->unshot));
			info->shots++;
		}
	}
	for (int j = 0; j < n; j++)
		for (int k = 0; k < 3; k++)
			info->unshot_power[k] += p[j].unshot[k] * area[j];
	info->solve_s = now_s() - t0;
	free(area);
	free(F0);
	return rc;
}

int t3d_radiosity_draw(t3d_context *ctx, const t3d_patch *p, int n,
		       double exposure)
{
	if (!p || n < 1)
		return t3d_fail(ctx, T3D_EARG, "t3d_radiosity_draw: %d patches",
				n);
	double (*nn)[3] = malloc((size_t)n * sizeof(*nn));
	if (!nn)
		return t3d_fail(ctx, T3D_ENOMEM, "radiosity: out of memory");
	double size = scene_size(p, n), eps = size * 1e-6;
	for (int j = 0; j < n; j++) {
		double c[3];
		patch_frame(&p[j], c, nn[j]);
	}
	bool lighting = ctx->lighting;
	ctx->lighting = false;
	for (int j = 0; j < n && !ctx->err; j++) {
		t3d_begin(ctx, T3D_QUADS);
		for (int k = 0; k < 4; k++) {
			/* the vertex's radiosity: the mean over the coplanar
			 * patches that have it as a corner */
			double sum[3] = { 0, 0, 0 };
			int m = 0;
			for (int i = 0; i < n; i++) {
				if (nn[i][0] * nn[j][0] + nn[i][1] * nn[j][1] +
				    nn[i][2] * nn[j][2] < 0.99)
					continue;
				for (int q = 0; q < 4; q++)
					if (fabs(p[i].v[q][0] - p[j].v[k][0]) < eps &&
					    fabs(p[i].v[q][1] - p[j].v[k][1]) < eps &&
					    fabs(p[i].v[q][2] - p[j].v[k][2]) < eps) {
						for (int a = 0; a < 3; a++)
							sum[a] += p[i].rad[a];
						m++;
						break;
					}
			}
			t3d_color3f(ctx, fmin(1, sum[0] / m * exposure),
				    fmin(1, sum[1] / m * exposure),
				    fmin(1, sum[2] / m * exposure));
			t3d_vertex3f(ctx, p[j].v[k][0], p[j].v[k][1],
				     p[j].v[k][2]);
		}
		t3d_end(ctx);
	}
	ctx->lighting = lighting;
	free(nn);
	return ctx->err;
}

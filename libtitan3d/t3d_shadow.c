/*
 * Shadows (§4.9): shadow volumes [Crow], "per light source ... a model
 * draw phase, a shadow draw phase, and an intensity compute phase". Per
 * light: the scene is drawn lit by that light alone (depth buffered);
 * the shadow volumes of the casters are drawn with the depth test and no
 * depth write, front faces incrementing and back faces decrementing the
 * pixel's depth count (the COUNT_INC / COUNT_DEC draw-phase operators on
 * bits 24-31; the facing is the host's, from the projected winding); the
 * compute phase (ATTENUATE) scales the pixels whose count is positive.
 * With several lights each light's image is added into the buildup
 * buffer (pixel add). Options, after the shadow passes: ambient
 * thresholding (the ambient-only image, pixel max with the sum) and a
 * specular pass per light (specular alone, removed in shadow, added).
 *
 * The volume of a closed caster (t3d_shadow_volume) is its silhouette
 * extruded away from the light by a distance, closed by the extruded
 * faces that look away from the light (the dark cap); the faces towards
 * the light are left out, the caster's own surface closing the volume
 * there (the z-pass count is the same, and they would fight its depth).
 * Approximates: the z-pass count assumes the eye outside every volume
 * and no volume cut by the near or far plane; counts wrap beyond 127
 * overlapping volumes.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "t3d_ctx.h"
#include "titan3dproto.h"

static uint32_t unit8(double v)
{
	return (uint32_t)lround((v < 0 ? 0 : v > 1 ? 1 : v) * 255);
}

/* the count byte back to 0: a fill under the plane mask of bits 24-31 */
static void reset_counts(t3d_context *ctx)
{
	t3d_hwstate save = ctx->pk.want;
	t3d_pack_end_segments(&ctx->pk);
	ctx->pk.want.planemask = 0xff000000u;
	ctx->pk.want.fg = 0;
	ctx->pk.want.zfunc = TB_Z_ALWAYS;
	ctx->pk.want.write_en = TB_WE_DATA;
	t3d_pack_state(&ctx->pk);
	tb_emit_fill_rect(&ctx->pk.cb, 0, 0, ctx->vp.win_w, ctx->vp.win_h);
	save.buildup = ctx->pk.want.buildup;
	save.buildup2 = ctx->pk.want.buildup2;
	ctx->pk.want = save;
}

struct lightsave {
	t3d_lightsrc light[T3D_MAX_LIGHTS];
	double ambient[3];
};

/* light i alone (or none: i < 0), with or without the scene's ambient,
 * diffuse and specular terms */
static void only_light(t3d_context *ctx, const struct lightsave *s, int i,
		       bool ambient, bool diffuse, bool specular)
{
	for (int k = 0; k < T3D_MAX_LIGHTS; k++) {
		ctx->light.light[k] = s->light[k];
		ctx->light.light[k].on = k == i && s->light[k].on;
		if (!diffuse)
			memset(ctx->light.light[k].diffuse, 0,
			       sizeof(ctx->light.light[k].diffuse));
		if (!specular)
			memset(ctx->light.light[k].specular, 0,
			       sizeof(ctx->light.light[k].specular));
	}
	for (int k = 0; k < 3; k++)
		ctx->light.ambient[k] = ambient ? s->ambient[k] : 0;
}

static void restore_lights(t3d_context *ctx, const struct lightsave *s)
{
	memcpy(ctx->light.light, s->light, sizeof(s->light));
	memcpy(ctx->light.ambient, s->ambient, sizeof(s->ambient));
}

/* one light's image in the window: model, shadow and intensity phases */
static void light_pass(t3d_context *ctx, uint32_t bg, int light,
		       uint32_t keep, void (*model)(t3d_context *, void *),
		       void (*casters)(t3d_context *, void *), void *arg)
{
	t3d_hwstate save = ctx->pk.want;
	t3d_mp_clear(ctx, TITAN3D_BUFFER_WINDOW, true, bg, TITAN3D_BUFFER_Z,
		     0xffffffffu);
	ctx->pk.want.zfunc = TB_Z_LEQUAL;
	ctx->pk.want.write_en = TB_WE_DATA | TB_WE_Z;
	ctx->shadow_pass = light;
	model(ctx, arg);
	ctx->shadow_pass = -1;
	/* the shadow draw phase: counts only, against the model's depth */
	bool lighting = ctx->lighting;
	int cull = ctx->cull;
	ctx->lighting = false;
	ctx->cull = T3D_CULL_NONE;
	ctx->pk.want.zfunc = TB_Z_LESS;
	ctx->pk.want.write_en = TB_WE_DATA;
	ctx->pass_facing = true;
	ctx->shadow_light = light;
	casters(ctx, arg);
	ctx->shadow_light = -1;
	ctx->pass_facing = false;
	ctx->lighting = lighting;
	ctx->cull = cull;
	ctx->pk.want.zfunc = save.zfunc;
	ctx->pk.want.write_en = save.write_en;
	t3d_mp_compute(ctx, TB_COMPUTE_ATTENUATE, TB_SRC_FG, 0,
		       TITAN3D_BUFFER_WINDOW, keep);
	reset_counts(ctx);
	ctx->n_passes++;
	t3d_maybe_flush(ctx);
}

int t3d_shadow_scene(t3d_context *ctx, const t3d_shadow_params *p,
		     void (*model)(t3d_context *ctx, void *arg),
		     void (*casters)(t3d_context *ctx, void *arg), void *arg)
{
	if (!p || !model || !casters || p->nlights < 1 ||
	    p->nlights > T3D_MAX_LIGHTS || !(p->attenuation >= 0) ||
	    p->attenuation > 1 ||
	    (p->flags & ~(T3D_SHADOW_AMBIENT | T3D_SHADOW_SPECULAR)))
		return t3d_fail(ctx, T3D_EARG, "t3d_shadow_scene: %d lights "
				"(1..%d), attenuation %g (0..1), flags 0x%x",
				p ? p->nlights : 0, T3D_MAX_LIGHTS,
				p ? p->attenuation : 0, p ? p->flags : 0);
	bool sum = p->nlights > 1 || p->flags;
	unsigned need = T3D_BUFFER_Z | (sum ? T3D_BUFFER_BUILDUP : 0);
	if ((ctx->buffers & need) != need)
		return t3d_fail(ctx, T3D_ESTATE, "shadows need T3D_BUFFER_Z%s",
				sum ? " and, with several lights or options, "
				      "T3D_BUFFER_BUILDUP" : "");
	if (ctx->in_begin || ctx->pk.want.dst_buffer != TITAN3D_BUFFER_WINDOW)
		return t3d_fail(ctx, T3D_ESTATE, "t3d_shadow_scene inside "
				"t3d_begin or with the back buffer drawn");
	if (ctx->err)
		return ctx->err;
	uint32_t keep = unit8(p->attenuation);
	struct lightsave s;
	memcpy(s.light, ctx->light.light, sizeof(s.light));
	memcpy(s.ambient, ctx->light.ambient, sizeof(s.ambient));
	bool ambient_max = p->flags & T3D_SHADOW_AMBIENT;
	bool spec = p->flags & T3D_SHADOW_SPECULAR;
	uint32_t bg = unit8(p->clear[0]) << 16 | unit8(p->clear[1]) << 8 |
		      unit8(p->clear[2]);
	if (!sum) {
		light_pass(ctx, bg, 0, keep, model, casters, arg);
		return t3d_flush(ctx);
	}
	const uint32_t W = TITAN3D_BUFFER_WINDOW, B = TITAN3D_BUFFER_BUILDUP;
	t3d_mp_clear(ctx, B, true, 0, -1, 0);
	for (int i = 0; i < p->nlights && !ctx->err; i++) {
		/* the ambient term goes with light 0 unless thresholded */
		/* the background once, in the first light's image */
		only_light(ctx, &s, i, i == 0 && !ambient_max, true, !spec);
		light_pass(ctx, i == 0 ? bg : 0, i, keep, model, casters, arg);
		t3d_mp_compute(ctx, TB_COMPUTE_ADD, TB_SRC_QUAD, W, B, 0);
	}
	if (ambient_max) {
		only_light(ctx, &s, -1, true, false, false);
		t3d_hwstate save = ctx->pk.want;
		t3d_mp_clear(ctx, W, true, bg, TITAN3D_BUFFER_Z, 0xffffffffu);
		ctx->pk.want.zfunc = TB_Z_LEQUAL;
		ctx->pk.want.write_en = TB_WE_DATA | TB_WE_Z;
		model(ctx, arg);
		ctx->pk.want.zfunc = save.zfunc;
		ctx->pk.want.write_en = save.write_en;
		t3d_mp_compute(ctx, TB_COMPUTE_MAX, TB_SRC_QUAD, W, B, 0);
		ctx->n_passes++;
	}
	for (int i = 0; spec && i < p->nlights && !ctx->err; i++) {
		only_light(ctx, &s, i, false, false, true);
		light_pass(ctx, 0, i, 0, model, casters, arg);
		t3d_mp_compute(ctx, TB_COMPUTE_ADD, TB_SRC_QUAD, W, B, 0);
	}
	restore_lights(ctx, &s);
	t3d_mp_copy(ctx, B, W);
	return t3d_flush(ctx);
}

int t3d_shadow_pass(const t3d_context *ctx)
{
	return ctx->shadow_pass;
}

/* ---- the volume of a closed mesh ---- */

struct edge { int a, b, tri; bool lit; };

static int edge_cmp(const void *x, const void *y)
{
	const struct edge *e = x, *f = y;
	int ea = e->a < e->b ? e->a : e->b, eb = e->a < e->b ? e->b : e->a;
	int fa = f->a < f->b ? f->a : f->b, fb = f->a < f->b ? f->b : f->a;
	return ea != fa ? (ea > fa) - (ea < fa) : (eb > fb) - (eb < fb);
}

static void away(const t3d_lightsrc *l, const double p[3], double ext,
		 double out[3])
{
	double d[3], n = 0;
	for (int k = 0; k < 3; k++) {
		d[k] = l->point ? p[k] - l->pos[k] : -l->pos[k];
		n += d[k] * d[k];
	}
	n = n > 0 ? sqrt(n) : 1;
	for (int k = 0; k < 3; k++)
		out[k] = p[k] + d[k] / n * ext;
}

static void eye_vertex(t3d_context *ctx, const double p[3])
{
	t3d_vertex3f(ctx, p[0], p[1], p[2]);
}

int t3d_shadow_volume(t3d_context *ctx, const double (*v)[3], int nv,
		      const int (*tri)[3], int ntri, double extent)
{
	if (ctx->shadow_light < 0)
		return t3d_fail(ctx, T3D_ESTATE, "t3d_shadow_volume outside the "
				"casters callback of t3d_shadow_scene");
	if (!v || !tri || nv < 3 || ntri < 1 || !(extent > 0))
		return t3d_fail(ctx, T3D_EARG, "t3d_shadow_volume: %d vertices, "
				"%d triangles, extent %g", nv, ntri, extent);
	const t3d_lightsrc *l = &ctx->light.light[ctx->shadow_light];
	double (*e)[3] = malloc((size_t)nv * 2 * sizeof(*e));
	struct edge *ed = malloc((size_t)ntri * 3 * sizeof(*ed));
	bool *lit = malloc((size_t)ntri * sizeof(*lit));
	if (!e || !ed || !lit) {
		free(e); free(ed); free(lit);
		return t3d_fail(ctx, T3D_ENOMEM, "t3d_shadow_volume: out of "
				"memory");
	}
	const double *m = t3d_mstack_top(&ctx->stack[T3D_MODELVIEW]);
	for (int i = 0; i < nv; i++) {
		double o[4] = { v[i][0], v[i][1], v[i][2], 1 }, q[4];
		t3d_mat_apply(m, o, q);
		for (int k = 0; k < 3; k++)
			e[i][k] = q[k] / (q[3] != 0 ? q[3] : 1);
		away(l, e[i], extent, e[nv + i]);
	}
	int bad = 0;
	for (int t = 0; t < ntri; t++) {
		const int *x = tri[t];
		if (x[0] < 0 || x[0] >= nv || x[1] < 0 || x[1] >= nv ||
		    x[2] < 0 || x[2] >= nv) {
			bad = t + 1;
			break;
		}
		double u[3], w[3], n[3], d = 0;
		for (int k = 0; k < 3; k++) {
			u[k] = e[x[1]][k] - e[x[0]][k];
			w[k] = e[x[2]][k] - e[x[0]][k];
		}
		n[0] = u[1] * w[2] - u[2] * w[1];
		n[1] = u[2] * w[0] - u[0] * w[2];
		n[2] = u[0] * w[1] - u[1] * w[0];
		for (int k = 0; k < 3; k++)
			d += n[k] * (l->point ? l->pos[k] - e[x[0]][k] : l->pos[k]);
		lit[t] = d > 0;
		for (int j = 0; j < 3; j++)
			ed[t * 3 + j] = (struct edge){ x[j], x[(j + 1) % 3], t,
						       lit[t] };
	}
	if (bad) {
		free(e); free(ed); free(lit);
		return t3d_fail(ctx, T3D_EARG, "t3d_shadow_volume: triangle %d "
				"names a vertex beyond %d", bad - 1, nv);
	}
	int mode = ctx->mode;
	t3d_matrix_mode(ctx, T3D_MODELVIEW);
	t3d_push_matrix(ctx);
	t3d_load_identity(ctx);
	/* the sides: each silhouette edge a -> b of a lit face, as the
	 * quad b, a, a', b' (outward like the mesh) */
	qsort(ed, (size_t)ntri * 3, sizeof(*ed), edge_cmp);
	t3d_begin(ctx, T3D_QUADS);
	for (int i = 0; i + 1 < ntri * 3; i++) {
		if (edge_cmp(&ed[i], &ed[i + 1]) != 0)
			continue;
		const struct edge *a = &ed[i], *b = &ed[i + 1];
		i++;
		if (a->lit == b->lit)
			continue;
		const struct edge *s = a->lit ? a : b;
		eye_vertex(ctx, e[s->b]);
		eye_vertex(ctx, e[s->a]);
		eye_vertex(ctx, e[nv + s->a]);
		eye_vertex(ctx, e[nv + s->b]);
	}
	t3d_end(ctx);
	/* the dark cap: faces away from the light, extruded */
	t3d_begin(ctx, T3D_TRIANGLES);
	for (int t = 0; t < ntri; t++)
		if (!lit[t])
			for (int j = 0; j < 3; j++)
				eye_vertex(ctx, e[nv + tri[t][j]]);
	t3d_end(ctx);
	t3d_pop_matrix(ctx);
	t3d_matrix_mode(ctx, (enum t3d_matrix_mode)mode);
	free(e); free(ed); free(lit);
	return ctx->err;
}

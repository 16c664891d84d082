/*
 * The immediate-mode API's state (issue 8): matrices on their stacks
 * (§5 transformation), the viewport, lights and materials (§5 shading),
 * polygon and line modes (§4.1, §4.2), the visibility test and clear.
 * Each call only records state; t3d_prim.c applies it to vertices and
 * t3d_pack.c turns it into register loads. Close to OpenGL 1.x by design
 * (docs/libtitan3d.md says how a GL subset would map onto it).
 */
#include <math.h>
#include <string.h>

#include "t3d_ctx.h"
#include "titan3dproto.h"

static double *cur(t3d_context *ctx)
{
	return t3d_mstack_top(&ctx->stack[ctx->mode]);
}

static void touched(t3d_context *ctx)
{
	if (ctx->mode == T3D_MODELVIEW)
		ctx->normal_dirty = true;
}

static void mult(t3d_context *ctx, const double m[16])
{
	t3d_mat_mul(cur(ctx), cur(ctx), m);
	touched(ctx);
}

int t3d_matrix_mode(t3d_context *ctx, enum t3d_matrix_mode mode)
{
	if (mode != T3D_MODELVIEW && mode != T3D_PROJECTION)
		return t3d_fail(ctx, T3D_EARG, "matrix mode %d", (int)mode);
	ctx->mode = mode;
	return T3D_OK;
}

void t3d_load_identity(t3d_context *ctx)
{
	t3d_mat_identity(cur(ctx));
	touched(ctx);
}

void t3d_load_matrix(t3d_context *ctx, const double m[16])
{
	memcpy(cur(ctx), m, 16 * sizeof(double));
	touched(ctx);
}

void t3d_mult_matrix(t3d_context *ctx, const double m[16])
{
	mult(ctx, m);
}

int t3d_perspective(t3d_context *ctx, double fovy, double aspect, double n,
		    double f)
{
	double m[16];

	if (!t3d_mat_perspective(m, fovy, aspect, n, f))
		return t3d_fail(ctx, T3D_EARG, "t3d_perspective(%g, %g, %g, %g)",
				fovy, aspect, n, f);
	mult(ctx, m);
	return T3D_OK;
}

int t3d_frustum(t3d_context *ctx, double l, double r, double b, double t,
		double n, double f)
{
	double m[16];

	if (!t3d_mat_frustum(m, l, r, b, t, n, f))
		return t3d_fail(ctx, T3D_EARG, "t3d_frustum: empty volume");
	mult(ctx, m);
	return T3D_OK;
}

int t3d_ortho(t3d_context *ctx, double l, double r, double b, double t,
	      double n, double f)
{
	double m[16];

	if (!t3d_mat_ortho(m, l, r, b, t, n, f))
		return t3d_fail(ctx, T3D_EARG, "t3d_ortho: empty volume");
	mult(ctx, m);
	return T3D_OK;
}

int t3d_look_at(t3d_context *ctx, double ex, double ey, double ez,
		double cx, double cy, double cz, double ux, double uy,
		double uz)
{
	double m[16], e[3] = { ex, ey, ez }, c[3] = { cx, cy, cz };
	double u[3] = { ux, uy, uz };

	if (!t3d_mat_look_at(m, e, c, u))
		return t3d_fail(ctx, T3D_EARG, "t3d_look_at: eye on the centre "
				"or up along the view");
	mult(ctx, m);
	return T3D_OK;
}

void t3d_translate(t3d_context *ctx, double x, double y, double z)
{
	double m[16];

	t3d_mat_translation(m, x, y, z);
	mult(ctx, m);
}

int t3d_rotate(t3d_context *ctx, double deg, double x, double y, double z)
{
	double m[16];

	if (!t3d_mat_rotation(m, deg, x, y, z))
		return t3d_fail(ctx, T3D_EARG, "t3d_rotate about a zero axis");
	mult(ctx, m);
	return T3D_OK;
}

void t3d_scale(t3d_context *ctx, double x, double y, double z)
{
	double m[16];

	t3d_mat_scaling(m, x, y, z);
	mult(ctx, m);
}

int t3d_push_matrix(t3d_context *ctx)
{
	if (!t3d_mstack_push(&ctx->stack[ctx->mode]))
		return t3d_fail(ctx, T3D_ESTATE, "matrix stack overflow (%d)",
				T3D_STACK_DEPTH);
	return T3D_OK;
}

int t3d_pop_matrix(t3d_context *ctx)
{
	if (!t3d_mstack_pop(&ctx->stack[ctx->mode]))
		return t3d_fail(ctx, T3D_ESTATE, "matrix stack underflow");
	touched(ctx);
	return T3D_OK;
}

int t3d_viewport(t3d_context *ctx, int x, int y, int w, int h)
{
	if (w <= 0 || h <= 0 || w > 4 * TB_QUAD_W || h > 4 * TB_QUAD_H)
		return t3d_fail(ctx, T3D_EARG, "viewport %dx%d", w, h);
	ctx->vp.x = x + ctx->jitter[0];
	ctx->vp.y = y + ctx->jitter[1];
	ctx->vp.w = w;
	ctx->vp.h = h;
	return T3D_OK;
}

/* ---- shading ---- */

void t3d_lighting(t3d_context *ctx, bool on)
{
	ctx->lighting = on;
}

static t3d_lightsrc *light(t3d_context *ctx, int i)
{
	if (i < 0 || i >= T3D_MAX_LIGHTS) {
		t3d_fail(ctx, T3D_EARG, "light %d (0..%d)", i, T3D_MAX_LIGHTS - 1);
		return NULL;
	}
	return &ctx->light.light[i];
}

int t3d_light_directional(t3d_context *ctx, int i, double x, double y,
			  double z)
{
	t3d_lightsrc *s = light(ctx, i);
	double d[4] = { x, y, z, 0 }, e[4];

	if (!s)
		return T3D_EARG;
	t3d_mat_apply(t3d_mstack_top(&ctx->stack[T3D_MODELVIEW]), d, e);
	s->point = false;
	memcpy(s->pos, e, sizeof(s->pos));
	return T3D_OK;
}

int t3d_light_point(t3d_context *ctx, int i, double x, double y, double z,
		    double constant, double linear, double quadratic)
{
	t3d_lightsrc *s = light(ctx, i);
	double p[4] = { x, y, z, 1 }, e[4];

	if (!s)
		return T3D_EARG;
	if (constant < 0 || linear < 0 || quadratic < 0 ||
	    constant + linear + quadratic <= 0)
		return t3d_fail(ctx, T3D_EARG, "light %d attenuation", i);
	t3d_mat_apply(t3d_mstack_top(&ctx->stack[T3D_MODELVIEW]), p, e);
	s->point = true;
	memcpy(s->pos, e, sizeof(s->pos));
	s->atten[0] = constant;
	s->atten[1] = linear;
	s->atten[2] = quadratic;
	return T3D_OK;
}

int t3d_light_color(t3d_context *ctx, int i, const double diffuse[3],
		    const double specular[3])
{
	t3d_lightsrc *s = light(ctx, i);

	if (!s)
		return T3D_EARG;
	if (diffuse)
		memcpy(s->diffuse, diffuse, sizeof(s->diffuse));
	if (specular)
		memcpy(s->specular, specular, sizeof(s->specular));
	return T3D_OK;
}

int t3d_light_enable(t3d_context *ctx, int i, bool on)
{
	t3d_lightsrc *s = light(ctx, i);

	if (!s)
		return T3D_EARG;
	s->on = on;
	return T3D_OK;
}

void t3d_ambient(t3d_context *ctx, double r, double g, double b)
{
	ctx->light.ambient[0] = r;
	ctx->light.ambient[1] = g;
	ctx->light.ambient[2] = b;
}

void t3d_two_side(t3d_context *ctx, bool on)
{
	ctx->light.two_side = on;
}

void t3d_material(t3d_context *ctx, const double ambient[3],
		  const double diffuse[3], const double specular[3],
		  double shininess)
{
	if (ambient)
		memcpy(ctx->mat.ambient, ambient, sizeof(ctx->mat.ambient));
	if (diffuse)
		memcpy(ctx->mat.diffuse, diffuse, sizeof(ctx->mat.diffuse));
	if (specular)
		memcpy(ctx->mat.specular, specular, sizeof(ctx->mat.specular));
	ctx->mat.shininess = shininess < 0 ? 0 : shininess > 128 ? 128 : shininess;
}

/* ---- modes ---- */

int t3d_polygon_mode(t3d_context *ctx, unsigned mode)
{
	if (!mode || (mode & ~(T3D_FILL | T3D_OUTLINE)))
		return t3d_fail(ctx, T3D_EARG, "polygon mode 0x%x", mode);
	ctx->poly_mode = mode;
	return T3D_OK;
}

void t3d_outline_color(t3d_context *ctx, double r, double g, double b)
{
	ctx->outline_rgb[0] = r;
	ctx->outline_rgb[1] = g;
	ctx->outline_rgb[2] = b;
}

void t3d_shade_flat(t3d_context *ctx, bool on)
{
	ctx->flat = on;
}

void t3d_cull(t3d_context *ctx, enum t3d_cull cull)
{
	ctx->cull = cull;
}

int t3d_line_width(t3d_context *ctx, int width)
{
	if (width != 1 && width != 2 && width != 4)
		return t3d_fail(ctx, T3D_EARG, "line width %d: the board draws "
				"1, 2 or 4 (§4.4)", width);
	ctx->line_width = width;
	return T3D_OK;
}

static int need_table(t3d_context *ctx, const char *what)
{
	if (!(ctx->buffers & T3D_BUFFER_TABLE))
		return t3d_fail(ctx, T3D_ESTATE, "%s needs a context with "
				"T3D_BUFFER_TABLE", what);
	return T3D_OK;
}

int t3d_depth_cue(t3d_context *ctx, bool on, double front, double back,
		  double far)
{
	if (on) {
		if (need_table(ctx, "depth cue"))
			return ctx->err;
		if (!(front > 0) || !(back > front) || far < 0 || far > 1)
			return t3d_fail(ctx, T3D_EARG, "depth cue %g..%g to %g",
					front, back, far);
		const double *m = t3d_mstack_top(&ctx->stack[T3D_PROJECTION]);
		ctx->cue_proj[0] = m[10];
		ctx->cue_proj[1] = m[11];
		ctx->cue_proj[2] = m[14];
		ctx->cue_proj[3] = m[15];
		ctx->cue_front = front;
		ctx->cue_back = back;
		ctx->cue_far = far;
	}
	if (on || on != ctx->cue)
		ctx->table_dirty = true;
	ctx->cue = on;
	return T3D_OK;
}

int t3d_line_antialias(t3d_context *ctx, bool on, double radius)
{
	if (on) {
		if (need_table(ctx, "anti-aliasing"))
			return ctx->err;
		if (!(radius > 0.5) || radius > 4)
			return t3d_fail(ctx, T3D_EARG, "filter radius %g (0.5..4]",
					radius);
		if (radius != ctx->aa_radius)
			ctx->table_dirty = true;
		ctx->aa_radius = radius;
	}
	ctx->aa = on;
	return T3D_OK;
}

int t3d_depth_test(t3d_context *ctx, bool on)
{
	if (on && !(ctx->buffers & T3D_BUFFER_Z))
		return t3d_fail(ctx, T3D_ESTATE, "depth test without "
				"T3D_BUFFER_Z");
	ctx->depth = on;
	ctx->pk.want.zfunc = on ? TB_Z_LEQUAL : TB_Z_ALWAYS;
	ctx->pk.want.write_en = TB_WE_DATA | (on ? TB_WE_Z : 0);
	return T3D_OK;
}

int t3d_draw_buffer(t3d_context *ctx, enum t3d_draw_buffer buf)
{
	if (buf == T3D_BACK && !(ctx->buffers & T3D_BUFFER_BUILDUP))
		return t3d_fail(ctx, T3D_ESTATE, "a back buffer needs a context "
				"with T3D_BUFFER_BUILDUP");
	if (buf != T3D_BACK && buf != T3D_FRONT)
		return t3d_fail(ctx, T3D_EARG, "draw buffer %d", (int)buf);
	ctx->pk.want.dst_buffer = buf == T3D_BACK ? TITAN3D_BUFFER_BUILDUP :
						   TITAN3D_BUFFER_WINDOW;
	return T3D_OK;
}

int t3d_swap(t3d_context *ctx)
{
	if (!(ctx->buffers & T3D_BUFFER_BUILDUP))
		return t3d_fail(ctx, T3D_ESTATE, "t3d_swap needs a context with "
				"T3D_BUFFER_BUILDUP (the back buffer)");
	if (ctx->in_begin)
		return t3d_fail(ctx, T3D_ESTATE, "t3d_swap inside t3d_begin");
	/* the server's VIDEO POST_COPY is not a client's to use: an area
	 * copy from the back buffer into the window (§5's post rendering
	 * area copy) */
	t3d_pack_copy_to_window(&ctx->pk, TITAN3D_BUFFER_BUILDUP,
				TITAN3D_BUFFER_WINDOW, 0, 0, ctx->vp.win_w,
				ctx->vp.win_h);
	return t3d_flush(ctx);
}

static uint32_t pixel(double r, double g, double b)
{
	double c[3] = { r, g, b };
	uint32_t p = 0;

	for (int k = 0; k < 3; k++) {
		double v = c[k] < 0 ? 0 : c[k] > 1 ? 1 : c[k];
		p = p << 8 | (uint32_t)lround(v * 255);
	}
	return p;
}

int t3d_clear(t3d_context *ctx, unsigned what, double r, double g, double b,
	      double depth)
{
	if (ctx->in_begin)
		return t3d_fail(ctx, T3D_ESTATE, "t3d_clear inside t3d_begin");
	if (what & ~(T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH))
		return t3d_fail(ctx, T3D_EARG, "clear bits 0x%x", what);
	if ((what & T3D_CLEAR_DEPTH) && !(ctx->buffers & T3D_BUFFER_Z))
		return t3d_fail(ctx, T3D_ESTATE, "depth clear without "
				"T3D_BUFFER_Z");
	ctx->pk.want.bg = pixel(r, g, b);
	double z = depth < 0 ? 0 : depth > 1 ? 1 : depth;
	ctx->pk.want.clear_z = (uint32_t)llround(z * T3D_Z_MAX);
	t3d_pack_clear(&ctx->pk, what & T3D_CLEAR_COLOR, what & T3D_CLEAR_DEPTH,
		       0, 0, ctx->vp.win_w, ctx->vp.win_h);
	return t3d_maybe_flush(ctx);
}

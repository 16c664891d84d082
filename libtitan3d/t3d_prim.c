/*
 * Primitives through the host pipeline (§5): each vertex is transformed
 * to eye space, shaded (t3d_light.c) and projected to clip space; the
 * assembled triangles, quads and line segments are clip-tested, clipped
 * (t3d_clip.c), divided and set up (t3d_setup.c) and packed (t3d_pack.c).
 * Polygons are drawn in fill, outline or fill+outline mode (§4.2, Figure
 * 9); outlines are POLYLINE segments along the polygon's own edges (not
 * the diagonals a clipped polygon is split along), biased towards the
 * viewer by T3D_OUTLINE_BIAS so that they win over their own fill. Quads
 * go as one QUAD packet when unclipped, convex and planar in colour and
 * depth, else as two triangles. With a texture enabled the triangles are
 * the ISA 2 layout in TEXTURE mode (the texel is the pixel: no lighting);
 * with blending on, in OVER mode (§4.5: the shaded, premultiplied colour
 * composited over the window's pixels with the interpolated alpha).
 */
#include <math.h>
#include <string.h>

#include "t3d_ctx.h"

int t3d_begin(t3d_context *ctx, enum t3d_prim prim)
{
	if (ctx->in_begin)
		return t3d_fail(ctx, T3D_ESTATE, "t3d_begin inside t3d_begin");
	if ((int)prim < T3D_TRIANGLES || prim > T3D_LINE_LOOP)
		return t3d_fail(ctx, T3D_EARG, "primitive %d", (int)prim);
	ctx->in_begin = true;
	ctx->prim = prim;
	ctx->nv = 0;
	ctx->count = 0;
	return T3D_OK;
}

void t3d_color3f(t3d_context *ctx, double r, double g, double b)
{
	ctx->color[0] = r;
	ctx->color[1] = g;
	ctx->color[2] = b;
	/* the material's ambient and diffuse colour follow (glColorMaterial's
	 * default) until t3d_material sets them */
	memcpy(ctx->mat.ambient, ctx->color, sizeof(ctx->mat.ambient));
	memcpy(ctx->mat.diffuse, ctx->color, sizeof(ctx->mat.diffuse));
}

void t3d_normal3f(t3d_context *ctx, double x, double y, double z)
{
	ctx->normal[0] = x;
	ctx->normal[1] = y;
	ctx->normal[2] = z;
}

/* ---- lines ---- */

static uint32_t line_flags(const t3d_context *ctx)
{
	uint32_t f = ctx->line_width == 4 ? 2 : ctx->line_width == 2 ? 1 : 0;

	if (ctx->cue)
		f |= TB_POLYLINE_DEPTHCUE;
	if (ctx->aa)
		f |= TB_POLYLINE_AA;
	return f;
}

/* A pseudo-colour line (§4.2): r carries the 12-bit index (t3d_index1f)
 * from a's to b's along the segment, with 12 fraction bits, as a linear
 * function of the projection onto a -> b; the board takes the window's
 * table (PSEUDO_WID). */
static uint32_t pseudo_line(const t3d_svert *a, const t3d_svert *b,
			    tb_line_seg *seg)
{
	double ax = (double)a->x / T3D_SUBPIXEL, ay = (double)a->y / T3D_SUBPIXEL;
	double dx = (double)b->x / T3D_SUBPIXEL - ax;
	double dy = (double)b->y / T3D_SUBPIXEL - ay;
	double l2 = dx * dx + dy * dy, i0 = a->uv[0], di = b->uv[0] - i0;
	double ka = l2 > 0 ? di * dx / l2 * 4096 : 0;
	double kb = l2 > 0 ? di * dy / l2 * 4096 : 0;
	seg->r = (tb_linfn){ llround(ka), llround(kb),
			     llround(i0 * 4096 - ka * ax - kb * ay) + 2048 };
	return TB_POLYLINE_STYLE_PSEUDO_WID;
}

static void segment(t3d_context *ctx, t3d_cvert a, t3d_cvert b, double bias,
		    const double *rgb)
{
	if (ctx->pass_opaque || ctx->sa_pass == T3D_SA_UV ||
	    !t3d_clip_line(&a, &b))
		return;
	t3d_svert s[2];
	t3d_project(&ctx->vp, &a, &s[0]);
	t3d_project(&ctx->vp, &b, &s[1]);
	for (int i = 0; i < 2; i++) {
		s[i].z = s[i].z > bias ? s[i].z - bias : 0;
		if (rgb)
			for (int k = 0; k < 3; k++)
				s[i].rgb[k] = 255 * rgb[k];
	}
	if ((ctx->cue || ctx->aa) && t3d_linetab_load(ctx))
		return;
	double grow = ctx->line_width / 2.0 + (ctx->aa ? ctx->aa_radius : 0);
	uint32_t filter = ctx->aa ? (uint32_t)(ctx->aa_radius * 65536) : 0;
	tb_line_seg seg;
	t3d_setup_line(&ctx->vp, &s[0], &s[1], grow, &seg);
	uint32_t style = ctx->pseudo && !rgb ? pseudo_line(&s[0], &s[1], &seg)
					     : 0;
	t3d_pack_segment_style(&ctx->pk, line_flags(ctx), style, filter, &seg);
	ctx->n_seg++;
}

/* ---- polygons ---- */

int64_t t3d_winding(const t3d_svert *v, int n)
{
	/* twice the area in the y-up view (the window's y runs down, so
	 * the shoelace sum of window coordinates is negated): > 0 is
	 * counter-clockwise there, OpenGL's front face */
	int64_t a = 0;
	for (int i = 0; i < n; i++) {
		const t3d_svert *p = &v[i], *q = &v[(i + 1) % n];
		a += (int64_t)p->x * q->y - (int64_t)q->x * p->y;
	}
	return -a;
}

static bool culled(const t3d_context *ctx, const t3d_svert *v, int n)
{
	if (ctx->cull == T3D_CULL_NONE)
		return false;
	int64_t a = t3d_winding(v, n);
	return ctx->cull == T3D_CULL_BACK ? a <= 0 : a >= 0;
}

/* the CSG stage's depth, nearer than the union's (t3d_csg.c); the
 * inverted depth ~z of back-to-front peeling (t3d_transparency.c):
 * floor((K - v) / 2^16) = ~floor(v / 2^16) for K = 2^48 - 1 */
static void z_offset(const t3d_context *ctx, t3d_poly_setup *s)
{
	s->z.c -= (int64_t)ctx->z_offset << TB_Z_FRAC;
	if (ctx->z_invert)
		s->z = (tb_linfn){ -s->z.a, -s->z.b,
				   ((int64_t)1 << (32 + TB_Z_FRAC)) - 1 - s->z.c };
}

static void triangle(t3d_context *ctx, const t3d_svert v[3])
{
	t3d_poly_setup s;

	if (ctx->tex_slot == T3D_SUMMED_AREA && ctx->sa_pass == T3D_SA_UV) {
		/* the summed-area mode's inverse mapping (§4.6): the
		 * divided u, v for the host, no texture table */
		if (t3d_texture_ready(ctx))
			return;
		if (t3d_setup_texture(&ctx->vp, v, &s)) {
			z_offset(ctx, &s);
			t3d_pack_polygon_ext(&ctx->pk, &s, TB_SHADE_TEXTURE |
					     TB_POLY_MODE_UV_OUT);
			ctx->n_tri++;
		}
		return;
	}
	if (ctx->tex_slot >= 0 && ctx->tex_slot < T3D_SUMMED_AREA) {
		if (t3d_texture_ready(ctx))
			return;
		if (t3d_setup_texture(&ctx->vp, v, &s)) {
			z_offset(ctx, &s);
			t3d_pack_polygon_ext(&ctx->pk, &s,
				TB_SHADE_TEXTURE |
				TB_POLY_MODE_TEXTURE_SLOT(ctx->tex_slot) |
				TB_POLY_MODE_PASS(ctx->cur_pass));
			ctx->n_tri++;
		}
		return;
	}
	if (!t3d_setup_triangle(&ctx->vp, v, &s))
		return;
	z_offset(ctx, &s);
	if (ctx->item_alpha >= 0) {
		/* an item buffer's high half (§4.11): the Id's high byte in
		 * bits 24-31 */
		s.a = (tb_linfn){ 0, 0, ((int64_t)ctx->item_alpha << TB_COLOR_FRAC) +
					(1 << (TB_COLOR_FRAC - 1)) };
		t3d_pack_polygon_ext(&ctx->pk, &s, TB_SHADE_RGB |
				     TB_POLY_MODE_ALPHA |
				     TB_POLY_MODE_PASS(ctx->cur_pass));
		ctx->n_tri++;
		return;
	}
	if (ctx->lookup2d) {
		if (t3d_lookup2d_ready(ctx))
			return;
		/* the two attributes in the r and g interpolators (8.16) */
		tb_linfn *f[2] = { &s.r, &s.g };
		for (int k = 0; k < 2; k++) {
			double val[3] = { v[0].uv[k], v[1].uv[k], v[2].uv[k] };
			*f[k] = t3d_linear_function(&v[0], &v[1], &v[2], val,
						    1 << TB_COLOR_FRAC);
			f[k]->c += 1 << (TB_COLOR_FRAC - 1);
		}
		t3d_pack_polygon_ext(&ctx->pk, &s, TB_SHADE_LOOKUP2D);
		ctx->n_tri++;
		return;
	}
	if (ctx->pseudo) {
		/* the index in the r interpolator, 12 fraction bits (§4.2);
		 * the board takes the window's table (PSEUDO_WID) */
		if (t3d_pseudo_ready(ctx))
			return;
		double val[3] = { v[0].uv[0], v[1].uv[0], v[2].uv[0] };
		s.r = t3d_linear_function(&v[0], &v[1], &v[2], val, 1 << 12);
		s.r.c += 1 << 11;
		t3d_pack_polygon_ext(&ctx->pk, &s, TB_SHADE_PSEUDO |
				     TB_POLY_MODE_PSEUDO_WID |
				     TB_POLY_MODE_PASS(ctx->cur_pass));
		ctx->n_tri++;
		return;
	}
	if (ctx->blend) {
		t3d_setup_alpha(v, &s);
		t3d_pack_polygon_ext(&ctx->pk, &s, TB_SHADE_RGB |
				     TB_POLY_MODE_OVER | TB_POLY_MODE_ALPHA);
	} else if (ctx->pass_alpha) {
		/* a transparency layer (§4.7): reflected light c·(1 - t)
		 * and the opacity 1 - t in bits 24-31 */
		t3d_setup_alpha(v, &s);
		t3d_pack_polygon_ext(&ctx->pk, &s, TB_SHADE_RGB |
				     TB_POLY_MODE_ALPHA |
				     TB_POLY_MODE_PASS(ctx->cur_pass));
	} else if (ctx->cur_pass) {
		t3d_pack_polygon_ext(&ctx->pk, &s, TB_SHADE_RGB |
				     TB_POLY_MODE_PASS(ctx->cur_pass));
	} else {
		t3d_pack_polygon(&ctx->pk, &s);
	}
	ctx->n_tri++;
}

static void fill(t3d_context *ctx, const t3d_cvert *in, int n)
{
	t3d_cvert clipped[T3D_CLIP_MAX_VERTS];
	t3d_svert s[T3D_CLIP_MAX_VERTS];
	unsigned codes = 0;

	for (int i = 0; i < n; i++) {
		codes |= t3d_clip_code(in[i].clip);
		if (ctx->pass_opaque && in[i].alpha < 1)
			return; /* transmits some light: not a bound */
	}
	const t3d_cvert *v = in;
	if (codes) {
		n = t3d_clip_polygon(in, n, clipped);
		v = clipped;
		ctx->n_clipped++;
	}
	if (n < 3)
		return;
	for (int i = 0; i < n; i++)
		t3d_project(&ctx->vp, &v[i], &s[i]);
	if (culled(ctx, s, n)) {
		ctx->n_culled++;
		return;
	}
	ctx->cur_pass = ctx->pass_op;
	if (ctx->pass_facing) /* shadow volumes (§4.9) */
		ctx->cur_pass = t3d_winding(s, n) > 0 ? TB_PASS_COUNT_INC :
							TB_PASS_COUNT_DEC;
	t3d_poly_setup q;
	if (n == 4 && !codes && ctx->tex_slot < 0 && !ctx->blend &&
	    !ctx->lookup2d && !ctx->pseudo && !ctx->pass_alpha &&
	    ctx->item_alpha < 0 &&
	    t3d_setup_quad(&ctx->vp, s, &q)) {
		z_offset(ctx, &q);
		if (ctx->cur_pass)
			t3d_pack_polygon_ext(&ctx->pk, &q, TB_SHADE_RGB |
					     TB_POLY_MODE_PASS(ctx->cur_pass));
		else
			t3d_pack_polygon(&ctx->pk, &q);
		ctx->n_quad++;
		return;
	}
	/* the fan s[0], s[i], s[i + 1]: s[i - 1] is done with, so the
	 * first vertex goes there and the three are consecutive */
	triangle(ctx, s);
	for (int i = 2; i + 1 < n; i++) {
		s[i - 1] = s[0];
		triangle(ctx, &s[i - 1]);
	}
}

/* Anti-aliased outlines (§4.2, Figure 11) of a polygon inside the view
 * volume: each edge an OUTLINE segment whose end functions are the
 * adjacent edges, so the filter index in a corner is the smaller distance
 * inside both edges and the larger outside both (no highlighted or
 * notched corners, as two line ends would give). False for a polygon
 * that needs clipping (its edges are drawn as anti-aliased lines). */
static bool aa_outline(t3d_context *ctx, const t3d_cvert *v, int n,
		       double bias, const double *rgb)
{
	t3d_svert s[4];

	if (ctx->pass_opaque || ctx->sa_pass == T3D_SA_UV)
		return true; /* lines are not drawn in these passes */
	for (int i = 0; i < n; i++)
		if (t3d_clip_code(v[i].clip))
			return false;
	for (int i = 0; i < n; i++) {
		t3d_project(&ctx->vp, &v[i], &s[i]);
		s[i].z = s[i].z > bias ? s[i].z - bias : 0;
		if (rgb)
			for (int k = 0; k < 3; k++)
				s[i].rgb[k] = 255 * rgb[k];
	}
	/* the corners at the pixel centres the segments start from: drop
	 * those that fall on the one before (an edge of no length has no
	 * direction); fewer than three left, or no area, are lines */
	t3d_svert k[4];
	int m = 0;
	for (int i = 0; i < n; i++) {
		int a[2], b[2];
		t3d_pixel_centre(&ctx->vp, &s[i], a);
		if (m)
			t3d_pixel_centre(&ctx->vp, &k[m - 1], b);
		if (!m || a[0] != b[0] || a[1] != b[1])
			k[m++] = s[i];
	}
	if (m > 1) {
		int a[2], b[2];
		t3d_pixel_centre(&ctx->vp, &k[0], a);
		t3d_pixel_centre(&ctx->vp, &k[m - 1], b);
		m -= a[0] == b[0] && a[1] == b[1];
	}
	int64_t turn = 0;
	for (int i = 0; i < m; i++) {
		int a[2], b[2];
		t3d_pixel_centre(&ctx->vp, &k[i], a);
		t3d_pixel_centre(&ctx->vp, &k[(i + 1) % m], b);
		turn -= (int64_t)a[0] * b[1] - (int64_t)b[0] * a[1];
	}
	if (m < 3 || turn == 0)
		return false;
	n = m;
	for (int i = 0; i < n; i++)
		s[i] = turn > 0 ? k[i] : k[n - 1 - i]; /* counter-clockwise */
	if (t3d_linetab_load(ctx))
		return true;
	double grow = ctx->line_width / 2.0 + ctx->aa_radius;
	uint32_t filter = (uint32_t)(ctx->aa_radius * 65536);
	for (int i = 0; i < n; i++) {
		tb_line_seg seg;
		t3d_setup_outline(&ctx->vp, &s[(i + n - 1) % n], &s[i],
				  &s[(i + 1) % n], &s[(i + 2) % n], grow, &seg);
		uint32_t style = ctx->pseudo && !rgb ?
			pseudo_line(&s[i], &s[(i + 1) % n], &seg) : 0;
		t3d_pack_segment_style(&ctx->pk,
				       line_flags(ctx) | TB_POLYLINE_OUTLINE,
				       style, filter, &seg);
		ctx->n_seg++;
	}
	return true;
}

static void polygon(t3d_context *ctx, const t3d_cvert *vin, int n)
{
	t3d_cvert flat[4];
	const t3d_cvert *v = vin;

	/* the summed-area inverse mapping draws its own surfaces' fill */
	if (ctx->sa_pass == T3D_SA_UV) {
		if (ctx->tex_slot == T3D_SUMMED_AREA &&
		    (ctx->poly_mode & T3D_FILL))
			fill(ctx, vin, n);
		return;
	}

	if (ctx->flat) {
		/* one colour, the last vertex's (OpenGL's provoking vertex):
		 * constant colour functions, exact bytes (§4.11's item
		 * buffers draw object Ids this way) */
		for (int i = 0; i < n; i++) {
			flat[i] = vin[i];
			memcpy(flat[i].rgb, vin[n - 1].rgb, sizeof(flat[i].rgb));
		}
		v = flat;
	}
	if (ctx->poly_mode & T3D_FILL)
		fill(ctx, v, n);
	if (!(ctx->poly_mode & T3D_OUTLINE))
		return;
	if (ctx->cull != T3D_CULL_NONE) {
		/* outlines of culled faces are culled too */
		t3d_cvert c[T3D_CLIP_MAX_VERTS];
		t3d_svert s[T3D_CLIP_MAX_VERTS];
		int m = t3d_clip_polygon(v, n, c);
		for (int i = 0; i < m; i++)
			t3d_project(&ctx->vp, &c[i], &s[i]);
		if (m < 3 || culled(ctx, s, m))
			return;
	}
	bool both = ctx->poly_mode & T3D_FILL;
	double bias = both && ctx->depth ? T3D_OUTLINE_BIAS : 0;
	if (ctx->aa && aa_outline(ctx, v, n, bias, both ? ctx->outline_rgb :
						       NULL))
		return;
	for (int i = 0; i < n; i++)
		segment(ctx, v[i], v[(i + 1) % n], bias,
			both ? ctx->outline_rgb : NULL);
}

/* ---- assembly ---- */

static void shade(t3d_context *ctx, const double eye[4], double rgb[3])
{
	if (!ctx->lighting) {
		memcpy(rgb, ctx->color, 3 * sizeof(double));
		return;
	}
	if (ctx->normal_dirty) {
		t3d_mat_normal_matrix(t3d_mstack_top(&ctx->stack[T3D_MODELVIEW]),
				      ctx->normal_m);
		ctx->normal_dirty = false;
	}
	const double *m = ctx->normal_m, *n = ctx->normal;
	double ne[3], p[3] = { eye[0], eye[1], eye[2] };
	T3D_UNROLL
	for (int i = 0; i < 3; i++)
		ne[i] = m[i * 3] * n[0] + m[i * 3 + 1] * n[1] + m[i * 3 + 2] * n[2];
	/* x / 1 is x: an affine model view leaves nothing to divide */
	double w = eye[3] != 0 ? eye[3] : 1;
	if (w != 1)
		for (int i = 0; i < 3; i++)
			p[i] = eye[i] / w;
	t3d_light_vertex_cached(&ctx->light, &ctx->mat, &ctx->light_cache, p,
				ne, rgb);
}

/* where t3d_vertex3f builds the vertex: the primitives that collect
 * their vertices in ctx->v take it in place (no copy), the others from
 * tmp */
static t3d_cvert *vertex_slot(t3d_context *ctx, t3d_cvert *tmp)
{
	switch (ctx->prim) {
	case T3D_TRIANGLES:
	case T3D_QUADS:
	case T3D_QUAD_STRIP:
	case T3D_LINES:
		return &ctx->v[ctx->nv];
	default:
		return tmp;
	}
}

/* v is vertex_slot's */
static void assemble(t3d_context *ctx, const t3d_cvert *v)
{
	long i = ctx->count++;

	switch (ctx->prim) {
	case T3D_TRIANGLES:
	case T3D_QUADS: {
		int need = ctx->prim == T3D_TRIANGLES ? 3 : 4;
		ctx->nv++;
		if (ctx->nv == need) {
			polygon(ctx, ctx->v, need);
			ctx->nv = 0;
		}
		break;
	}
	case T3D_TRIANGLE_STRIP:
		/* v[0], v[1]: the two vertices before this one; every
		 * other triangle is reversed to keep the strip's winding */
		if (i >= 2) {
			t3d_cvert t[3] = { ctx->v[0], ctx->v[1], *v };
			if (i & 1) {
				t[0] = ctx->v[1];
				t[1] = ctx->v[0];
			}
			polygon(ctx, t, 3);
			ctx->v[0] = ctx->v[1];
			ctx->v[1] = *v;
		} else {
			ctx->v[i] = *v;
		}
		break;
	case T3D_TRIANGLE_FAN:
		if (i == 0)
			ctx->first = *v;
		if (i >= 2) {
			t3d_cvert t[3] = { ctx->first, ctx->v[0], *v };
			polygon(ctx, t, 3);
		}
		ctx->v[0] = *v;
		break;
	case T3D_QUAD_STRIP:
		ctx->nv++;
		if (ctx->nv == 4) {
			t3d_cvert q[4] = { ctx->v[0], ctx->v[1], ctx->v[3],
					   ctx->v[2] };
			polygon(ctx, q, 4);
			ctx->v[0] = ctx->v[2];
			ctx->v[1] = ctx->v[3];
			ctx->nv = 2;
		}
		break;
	case T3D_LINES:
		ctx->nv++;
		if (ctx->nv == 2) {
			segment(ctx, ctx->v[0], ctx->v[1], 0, NULL);
			ctx->nv = 0;
		}
		break;
	default: /* strip, loop */
		if (i == 0)
			ctx->first = *v;
		else
			segment(ctx, ctx->v[0], *v, 0, NULL);
		ctx->v[0] = *v;
		break;
	}
}

void t3d_vertex3f(t3d_context *ctx, double x, double y, double z)
{
	double obj[4] = { x, y, z, 1 }, eye[4];
	t3d_cvert tmp;

	if (!ctx->in_begin) {
		t3d_fail(ctx, T3D_ESTATE, "t3d_vertex3f outside t3d_begin");
		return;
	}
	t3d_cvert *v = vertex_slot(ctx, &tmp);
	t3d_mat_apply(t3d_mstack_top(&ctx->stack[T3D_MODELVIEW]), obj, eye);
	shade(ctx, eye, v->rgb);
	v->alpha = ctx->alpha;
	double size = ctx->lookup2d ? 255 : ctx->tex_slot == 0 ? 256 : 64;
	v->uv[0] = ctx->texcoord[0] * size;
	v->uv[1] = ctx->texcoord[1] * size;
	if (ctx->tex_slot == T3D_SUMMED_AREA && !ctx->lookup2d) {
		v->uv[0] = ctx->texcoord[0] * ctx->sat_w;
		v->uv[1] = ctx->texcoord[1] * ctx->sat_h;
	}
	if (ctx->pseudo && ctx->tex_slot < 0 && !ctx->lookup2d)
		v->uv[0] = ctx->index; /* the pseudo-colour index (§4.2) */
	t3d_mat_apply(t3d_mstack_top(&ctx->stack[T3D_PROJECTION]), eye, v->clip);
	assemble(ctx, v);
	t3d_maybe_flush(ctx);
}

int t3d_end(t3d_context *ctx)
{
	if (!ctx->in_begin)
		return t3d_fail(ctx, T3D_ESTATE, "t3d_end without t3d_begin");
	if (ctx->prim == T3D_LINE_LOOP && ctx->count >= 2)
		segment(ctx, ctx->v[0], ctx->first, 0, NULL);
	ctx->in_begin = false;
	ctx->nv = 0;
	t3d_maybe_flush(ctx);
	return ctx->err;
}

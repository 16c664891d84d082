/*
 * A Table 1 scene through libtitan3d's whole host pipeline (the paper's
 * system columns, §5: "transformation, clip test, shading (single
 * directional light, diffused only), perspective divide, scaling,
 * integer conversion, and engine setup"): each window-pixel vertex is
 * taken back to eye space under the shared projection, so the library
 * transforms, projects and sets it up to land where the scene put it.
 */
#include <math.h>

#include "t3d_scene.h"

static void vertex(t3d_context *ctx, const struct t3d_scene *s,
		   const struct t3d_bvert *v, bool normal)
{
	double e[3];
	t3d_scene_eye(s, v, e);
	t3d_color3f(ctx, v->rgb[0], v->rgb[1], v->rgb[2]);
	if (normal)
		t3d_normal3f(ctx, v->n[0], v->n[1], v->n[2]);
	t3d_vertex3f(ctx, e[0], e[1], e[2]);
}

int t3d_scene_setup(t3d_context *ctx, const struct t3d_scene *s)
{
	static const double white[3] = { 1, 1, 1 }, black[3] = { 0, 0, 0 };
	static const double grey[3] = { 0.6, 0.6, 0.6 };

	t3d_matrix_mode(ctx, T3D_PROJECTION);
	t3d_load_identity(ctx);
	t3d_perspective(ctx, T3D_SCENE_FOVY, (double)s->w / s->h,
			      T3D_SCENE_NEAR, T3D_SCENE_FAR);
	t3d_matrix_mode(ctx, T3D_MODELVIEW);
	t3d_load_identity(ctx);
	t3d_depth_test(ctx, true);
	switch (s->row) {
	case ROW_POLYLINE:
	case ROW_AALINE:
		t3d_lighting(ctx, false);
		t3d_line_width(ctx, 1);
		t3d_depth_cue(ctx, true, 5, 10, 0.1);
		t3d_line_antialias(ctx, s->row == ROW_AALINE, 1.5);
		break;
	case ROW_TRIANGLE:
	case ROW_QUAD:
	case ROW_SPHERE:
		t3d_lighting(ctx, true);
		t3d_ambient(ctx, 0.15, 0.15, 0.15);
		t3d_light_directional(ctx, 0, 0, 0, T3D_SCENE_LIGHT_Z);
		/* diffuse only for polygons (§5); the spheres' highlight as
		 * bench/board_bench draws them */
		t3d_light_color(ctx, 0, white,
				      s->row == ROW_SPHERE ? white : black);
		t3d_light_enable(ctx, 0, true);
		t3d_material(ctx, grey, grey,
			     s->row == ROW_SPHERE ? grey : black, 20);
		break;
	default:
		break;
	}
	return t3d_error(ctx); /* the first error sticks */
}

int t3d_scene_draw(t3d_context *ctx, const struct t3d_scene *s)
{
	const struct t3d_bvert *v = s->v;
	size_t nv = (size_t)s->items * (size_t)s->per_item;

	switch (s->row) {
	case ROW_POLYLINE:
		for (int i = 0; i < s->items; i++) {
			t3d_begin(ctx, T3D_LINE_STRIP);
			for (int k = 0; k < s->per_item; k++)
				vertex(ctx, s, &v[i * s->per_item + k], false);
			t3d_end(ctx);
		}
		break;
	case ROW_AALINE:
	case ROW_TRIANGLE:
	case ROW_QUAD:
		t3d_begin(ctx, s->row == ROW_AALINE ? T3D_LINES
			       : s->row == ROW_TRIANGLE ? T3D_TRIANGLES
			       : T3D_QUADS);
		for (size_t k = 0; k < nv; k++)
			vertex(ctx, s, &v[k], s->row != ROW_AALINE);
		t3d_end(ctx);
		break;
	case ROW_SPHERE:
		for (size_t k = 0; k < nv; k++) {
			double e[3];
			t3d_scene_eye(s, &v[k], e);
			t3d_color3f(ctx, v[k].rgb[0], v[k].rgb[1], v[k].rgb[2]);
			/* s->sphere_r pixels at distance d */
			t3d_sphere(ctx, e[0], e[1], e[2],
				   t3d_scene_sphere_radius(s, v[k].d));
		}
		break;
	case ROW_CLEAR:
		for (int i = 0; i < s->items; i++)
			t3d_clear(ctx, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH,
				  0.1 * (i % 4), 0.2, 0.3, 1);
		break;
	default:
		break;
	}
	return t3d_error(ctx);
}

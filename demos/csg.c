/*
 * csg: constructive solid geometry displayed pixel by pixel (§4.10). Two
 * products of a normalised tree, unioned: on the left a sphere minus a
 * cylinder bored through it minus a box cut from its top; on the right
 * the intersection of a cube and a sphere (a rounded die). Each
 * primitive is a stage of four phases; the cavities' walls are the
 * subtracted primitives' back faces.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "demo.h"
#include "shapes.h"

struct prim {
	mesh *m;
	double rgb[3];
};

static void draw_prim(t3d_context *c, void *arg)
{
	const struct prim *p = arg;
	t3d_color3f(c, p->rgb[0], p->rgb[1], p->rgb[2]);
	mesh_draw(c, p->m);
}

static void floor_scene(t3d_context *c)
{
	static const double a[3] = { 0.75, 0.75, 0.7 }, b[3] = { 0.3, 0.35, 0.45 };
	floor_draw(c, -6, 6, -6, 6, -1.3, 12, a, b);
}

int main(int argc, char **argv)
{
	demo d;

	if (!demo_open(&d, "csg", argc, argv, 640, 480, T3D_BUFFER_Z |
		       T3D_BUFFER_BUILDUP | T3D_BUFFER_BUILDUP2))
		return 1;
	if (d.argc > 1) {
		fprintf(stderr, "csg: no options of its own\n");
		return 2;
	}
	struct prim p[5] = {
		{ mesh_sphere(0, 0, 0, 1.2, 24, 48), { 0.95, 0.7, 0.2 } },
		{ mesh_cylinder(0, 0, 0.5, -2, 2, 32), { 0.2, 0.8, 0.9 } },
		{ mesh_box(-0.5, 1.6, -1.6, 0.3, 0.55, 2), { 0.9, 0.3, 0.4 } },
		{ mesh_box(-0.9, 0.9, -0.9, 0.9, -0.9, 0.9), { 0.4, 0.6, 0.95 } },
		{ mesh_sphere(0, 0, 0, 1.2, 24, 48), { 0.4, 0.6, 0.95 } },
	};
	t3d_context *c = d.ctx;
	t3d_matrix_mode(c, T3D_PROJECTION);
	t3d_perspective(c, 40, (double)d.w / d.h, 2, 40);
	t3d_matrix_mode(c, T3D_MODELVIEW);
	t3d_depth_test(c, true);
	t3d_lighting(c, true);
	double white[3] = { 0.6, 0.6, 0.6 };
	t3d_material(c, NULL, NULL, white, 30);
	for (long f = 0; demo_next(&d, f); f++) {
		t3d_load_identity(c);
		t3d_look_at(c, 0, -8, 3.5, 0, 0, 0, 0, 0, 1);
		t3d_light_directional(c, 0, 0.6, -1, 1.4);
		t3d_light_enable(c, 0, true);
		t3d_clear(c, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0.08, 0.08, 0.12, 1);
		floor_scene(c);
		/* each product has its own placement: its primitives' draw
		 * functions run under this modelview */
		t3d_push_matrix(c);
		t3d_translate(c, -1.7, 0, 0.1);
		t3d_rotate(c, 20 + 3.0 * (double)f, 0, 0, 1);
		t3d_rotate(c, 25, 1, 0, 0);
		t3d_csg_prim left[3] = {
			{ draw_prim, &p[0], false, 0 },
			{ draw_prim, &p[1], true, 0 },
			{ draw_prim, &p[2], true, 0 } };
		t3d_csg_scene(c, left, 3);
		t3d_pop_matrix(c);
		t3d_push_matrix(c);
		t3d_translate(c, 1.8, 0.3, 0);
		t3d_rotate(c, -30 - 2.0 * (double)f, 0, 0, 1);
		t3d_rotate(c, 35, 1, 1, 0);
		t3d_csg_prim right[2] = {
			{ draw_prim, &p[3], false, 1 },
			{ draw_prim, &p[4], false, 1 } };
		t3d_csg_scene(c, right, 2);
		t3d_pop_matrix(c);
		if (t3d_finish(c) != T3D_OK) {
			fprintf(stderr, "csg: %s\n", t3d_error_message(c));
			break;
		}
	}
	for (int i = 0; i < 5; i++)
		mesh_free(p[i].m);
	return demo_close(&d);
}

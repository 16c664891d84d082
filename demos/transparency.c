/*
 * transparency: glass by the layered draw phases of §4.7. An opaque
 * checkered floor and an orange sphere stand behind three turning panes
 * of tinted glass (transmission 0.6, 0.5, 0.4) and inside a clear cube
 * (0.8); every pixel integrates its layers front to back, whatever order
 * they are drawn in. --layers N limits the draw phases (default 6).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "demo.h"
#include "shapes.h"

struct scene {
	long frame;
	mesh *sphere, *cube;
};

static void pane(t3d_context *c, double ang, const double rgb[3], double t)
{
	t3d_push_matrix(c);
	t3d_rotate(c, ang, 0, 0, 1);
	t3d_translate(c, 0, -1.9, 0);
	t3d_color3f(c, rgb[0], rgb[1], rgb[2]);
	t3d_transmission(c, t);
	t3d_normal3f(c, 0, -1, 0);
	pane_quad(c, -1.1, 1.1, 0.1, 2.3);
	t3d_pop_matrix(c);
}

static void draw(t3d_context *c, void *arg)
{
	const struct scene *s = arg;
	static const double a[3] = { 0.85, 0.85, 0.8 }, b[3] = { 0.25, 0.3, 0.4 };
	static const double tint[3][3] = { { 0.9, 0.15, 0.1 },
					   { 0.1, 0.8, 0.25 },
					   { 0.15, 0.3, 0.95 } };
	t3d_transmission(c, 0);
	floor_draw(c, -5, 5, -5, 5, 0, 10, a, b);
	t3d_color3f(c, 1.0, 0.55, 0.1);
	mesh_draw(c, s->sphere);
	double turn = 25 + 4.0 * (double)s->frame;
	for (int i = 0; i < 3; i++)
		pane(c, turn + 120 * i, tint[i], 0.6 - 0.1 * i);
	/* a clear cube round the sphere */
	t3d_color3f(c, 0.9, 0.9, 1.0);
	t3d_transmission(c, 0.8);
	mesh_draw(c, s->cube);
	t3d_transmission(c, 0);
}

int main(int argc, char **argv)
{
	demo d;
	int layers = 6;

	if (!demo_open(&d, "transparency", argc, argv, 640, 480, T3D_BUFFER_Z |
		       T3D_BUFFER_BUILDUP | T3D_BUFFER_BUILDUP2))
		return 1;
	for (int i = 1; i < d.argc; i++) {
		if (!strcmp(d.argv[i], "--layers") && i + 1 < d.argc) {
			layers = atoi(d.argv[++i]);
		} else {
			fprintf(stderr, "transparency: unknown option '%s' "
				"(--layers N)\n", d.argv[i]);
			return 2;
		}
	}
	struct scene s = { 0, mesh_sphere(0, 0, 0.9, 0.8, 16, 32),
			   mesh_box(-1.2, 1.2, -1.2, 1.2, 0.05, 2.0) };
	t3d_context *c = d.ctx;
	t3d_matrix_mode(c, T3D_PROJECTION);
	t3d_perspective(c, 45, (double)d.w / d.h, 1, 40);
	t3d_matrix_mode(c, T3D_MODELVIEW);
	t3d_lighting(c, true);
	t3d_two_side(c, true);
	for (long f = 0; demo_next(&d, f); f++) {
		s.frame = f;
		t3d_load_identity(c);
		t3d_look_at(c, 6.5 * sin(0.4), -6.5 * cos(0.4), 4.2, 0, 0, 0.9,
			    0, 0, 1);
		t3d_light_directional(c, 0, -0.4, -1, 1.5);
		t3d_light_enable(c, 0, true);
		int n = t3d_transparency_scene(c, layers, 0.1, 0.1, 0.15, draw,
					       &s);
		if (n < 0 || t3d_finish(c) != T3D_OK) {
			fprintf(stderr, "transparency: %s\n",
				t3d_error_message(c));
			break;
		}
		if (f == 0)
			printf("transparency: %d layers\n", n);
	}
	mesh_free(s.sphere);
	mesh_free(s.cube);
	return demo_close(&d);
}

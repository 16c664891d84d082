/*
 * fsaa: full-scene anti-aliasing by §4.8's draw and filter phases. A
 * pinwheel of thin blades and a turning cube over a checkered floor,
 * drawn once per sub-pixel sample and summed by the MAC with the
 * kernel's coefficients. --filter box|tent|gauss (default tent),
 * --width W pixels (1..4, default 2), --grid N (N x N samples, default
 * 4), --off for the aliased picture.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "demo.h"
#include "shapes.h"

struct scene {
	long frame;
	mesh *cube;
};

static void draw(t3d_context *c, void *arg)
{
	const struct scene *s = arg;
	static const double a[3] = { 0.9, 0.9, 0.85 }, b[3] = { 0.15, 0.2, 0.3 };
	t3d_clear(c, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0.05, 0.05, 0.1, 1);
	floor_draw(c, -8, 8, -8, 8, 0, 16, a, b);
	/* the pinwheel: 24 thin blades in the plane y = 2 */
	t3d_push_matrix(c);
	t3d_translate(c, 0, 2.5, 2.2);
	t3d_rotate(c, 2.0 * (double)s->frame, 0, 1, 0);
	t3d_normal3f(c, 0, -1, 0);
	t3d_begin(c, T3D_TRIANGLES);
	for (int i = 0; i < 24; i++) {
		double a0 = 2 * M_PI * i / 24, a1 = a0 + 0.05;
		double h = (double)i / 24;
		t3d_color3f(c, 0.5 + 0.5 * cos(6.28 * h), 0.5 + 0.5 * cos(6.28 * h - 2.1),
			    0.5 + 0.5 * cos(6.28 * h + 2.1));
		t3d_vertex3f(c, 0, 0, 0);
		t3d_vertex3f(c, 2 * cos(a0), 0, 2 * sin(a0));
		t3d_vertex3f(c, 2 * cos(a1), 0, 2 * sin(a1));
	}
	t3d_end(c);
	t3d_pop_matrix(c);
	t3d_push_matrix(c);
	t3d_translate(c, -2.2, -0.5, 0.8);
	t3d_rotate(c, 30 + 3.0 * (double)s->frame, 0, 0, 1);
	t3d_color3f(c, 0.95, 0.5, 0.2);
	mesh_draw(c, s->cube);
	t3d_pop_matrix(c);
}

int main(int argc, char **argv)
{
	demo d;
	enum t3d_filter filter = T3D_FILTER_TENT;
	double width = 2;
	int grid = 4;
	bool off = false;

	if (!demo_open(&d, "fsaa", argc, argv, 640, 480, T3D_BUFFER_Z |
		       T3D_BUFFER_BUILDUP | T3D_BUFFER_BUILDUP2))
		return 1;
	for (int i = 1; i < d.argc; i++) {
		const char *a = d.argv[i];
		bool has = i + 1 < d.argc;
		if (!strcmp(a, "--filter") && has) {
			const char *f = d.argv[++i];
			filter = !strcmp(f, "box") ? T3D_FILTER_BOX :
				 !strcmp(f, "gauss") ? T3D_FILTER_GAUSSIAN :
				 T3D_FILTER_TENT;
			if (strcmp(f, "box") && strcmp(f, "gauss") &&
			    strcmp(f, "tent")) {
				fprintf(stderr, "fsaa: filter '%s' (box, tent, "
					"gauss)\n", f);
				return 2;
			}
		} else if (!strcmp(a, "--width") && has) {
			width = atof(d.argv[++i]);
		} else if (!strcmp(a, "--grid") && has) {
			grid = atoi(d.argv[++i]);
		} else if (!strcmp(a, "--off")) {
			off = true;
		} else {
			fprintf(stderr, "fsaa: unknown option '%s' (--filter F "
				"--width W --grid N --off)\n", a);
			return 2;
		}
	}
	struct scene s = { 0, mesh_box(-0.8, 0.8, -0.8, 0.8, -0.8, 0.8) };
	t3d_context *c = d.ctx;
	t3d_matrix_mode(c, T3D_PROJECTION);
	t3d_perspective(c, 45, (double)d.w / d.h, 1, 60);
	t3d_matrix_mode(c, T3D_MODELVIEW);
	t3d_depth_test(c, true);
	t3d_lighting(c, true);
	t3d_two_side(c, true);
	for (long f = 0; demo_next(&d, f); f++) {
		s.frame = f;
		t3d_load_identity(c);
		t3d_look_at(c, 1.5, -7.5, 3.5, 0, 1, 1.5, 0, 0, 1);
		t3d_light_directional(c, 0, 0.5, -1, 1.2);
		t3d_light_enable(c, 0, true);
		int rc = off ? (draw(c, &s), T3D_OK) :
			 t3d_antialias_filter(c, filter, width, grid, draw, &s);
		if (rc != T3D_OK || t3d_finish(c) != T3D_OK) {
			fprintf(stderr, "fsaa: %s\n", t3d_error_message(c));
			break;
		}
	}
	mesh_free(s.cube);
	return demo_close(&d);
}

/*
 * wireframe: a depth-cued, anti-aliased wireframe (§4.1, Table 1's
 * "depth-cued, anti-aliased lines"): a turning torus (or, with --object
 * teapot, the teapot's patch grid) drawn as POLYLINE segments whose
 * intensity the board scales through the depth-cue/filter table: full at
 * the front of the object, an eighth at its back (linear in eye
 * distance), and a cone filter across each line. --no-aa and --no-cue switch either off; --width 1|2|4.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "demo.h"
#include "teapot.h"

#define RINGS 32
#define SIDES 14

static void torus_point(int i, int j, double p[3])
{
	double u = 2 * M_PI * i / RINGS, v = 2 * M_PI * j / SIDES;
	double R = 2.0, r = 0.75;

	p[0] = (R + r * cos(v)) * cos(u);
	p[1] = (R + r * cos(v)) * sin(u);
	p[2] = r * sin(v);
}

static void torus(t3d_context *c)
{
	double p[3];

	for (int i = 0; i < RINGS; i++) {
		t3d_begin(c, T3D_LINE_LOOP);
		for (int j = 0; j < SIDES; j++) {
			torus_point(i, j, p);
			t3d_vertex3f(c, p[0], p[1], p[2]);
		}
		t3d_end(c);
	}
	for (int j = 0; j < SIDES; j++) {
		t3d_begin(c, T3D_LINE_LOOP);
		for (int i = 0; i < RINGS; i++) {
			torus_point(i, j, p);
			t3d_vertex3f(c, p[0], p[1], p[2]);
		}
		t3d_end(c);
	}
}

static bezier_grid grids[TEAPOT_PATCHES];
static int npatches;

static void teapot(t3d_context *c)
{
	for (int p = 0; p < npatches; p++) {
		const bezier_grid *g = &grids[p];
		int n = g->n;
		for (int dir = 0; dir < 2; dir++)
			for (int i = 0; i <= n; i++) {
				t3d_begin(c, T3D_LINE_STRIP);
				for (int j = 0; j <= n; j++) {
					int k = dir ? j * (n + 1) + i : i * (n + 1) + j;
					t3d_vertex3f(c, g->pos[k][0], g->pos[k][1],
						     g->pos[k][2] - 1.5);
				}
				t3d_end(c);
			}
	}
}

int main(int argc, char **argv)
{
	demo d;
	bool aa = true, cue = true, pot = false;
	int width = 1;

	if (!demo_open(&d, "wireframe", argc, argv, 640, 480,
		       T3D_BUFFER_Z | T3D_BUFFER_TABLE))
		return 1;
	for (int i = 1; i < d.argc; i++) {
		const char *a = d.argv[i];
		if (!strcmp(a, "--no-aa"))
			aa = false;
		else if (!strcmp(a, "--no-cue"))
			cue = false;
		else if (!strcmp(a, "--width") && i + 1 < d.argc)
			width = atoi(d.argv[++i]);
		else if (!strcmp(a, "--object") && i + 1 < d.argc &&
			 !strcmp(d.argv[i + 1], "teapot"))
			pot = true, i++;
		else if (!strcmp(a, "--object") && i + 1 < d.argc &&
			 !strcmp(d.argv[i + 1], "torus"))
			i++;
		else {
			fprintf(stderr, "wireframe: options: --no-aa --no-cue "
				"--width 1|2|4 --object torus|teapot\n");
			return 2;
		}
	}
	if (pot) {
		teapot_patch patches[TEAPOT_PATCHES];
		npatches = teapot_patches(patches);
		for (int p = 0; p < npatches; p++)
			if (!bezier_tessellate(&patches[p], 6, &grids[p]))
				return 1;
	}
	t3d_context *c = d.ctx;
	t3d_matrix_mode(c, T3D_PROJECTION);
	t3d_perspective(c, 40, (double)d.w / d.h, 3, 20);
	t3d_matrix_mode(c, T3D_MODELVIEW);
	t3d_depth_test(c, true);
	if (t3d_line_width(c, width) != T3D_OK ||
	    t3d_depth_cue(c, cue, 5.2, 10.8, 0.12) != T3D_OK ||
	    t3d_line_antialias(c, aa, 1.5) != T3D_OK) {
		fprintf(stderr, "wireframe: %s\n", t3d_error_message(c));
		return demo_close(&d) | 1;
	}
	for (long f = 0; demo_next(&d, f); f++) {
		t3d_clear(c, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0, 0, 0, 1);
		t3d_load_identity(c);
		t3d_translate(c, 0, 0, -8);
		t3d_rotate(c, -60, 1, 0, 0);
		t3d_rotate(c, 20 + 3.0 * (double)f, 0, 0, 1);
		t3d_rotate(c, 25, 1, 0.3, 0);
		t3d_color3f(c, 0.3, 1.0, 0.55);
		if (pot)
			teapot(c);
		else
			torus(c);
		if (t3d_finish(c) != T3D_OK) {
			fprintf(stderr, "wireframe: %s\n", t3d_error_message(c));
			break;
		}
	}
	for (int p = 0; p < npatches; p++)
		bezier_free(&grids[p]);
	return demo_close(&d);
}

/*
 * molecule: shaded spheres with specular highlights (§4.3, Table 1's
 * "smoothly shaded spheres"): a turning benzene ring, six carbons and six
 * hydrogens, each atom one SPHERE packet the board shades through its
 * square-root and shading tables, the bonds POLYLINE segments. Spheres
 * need a screen smaller than the board's quadrant (libtitan3d's
 * t3d_sphere); run Xtitan with -screen 0 1024x768x24.
 */
#include <math.h>
#include <stdio.h>

#include "demo.h"

#define N 6

static void atoms(double pos[2 * N][3])
{
	for (int i = 0; i < N; i++) {
		double a = 2 * M_PI * i / N;
		pos[i][0] = 1.4 * cos(a);
		pos[i][1] = 1.4 * sin(a);
		pos[i][2] = 0;
		pos[N + i][0] = 2.5 * cos(a);
		pos[N + i][1] = 2.5 * sin(a);
		pos[N + i][2] = 0;
	}
}

int main(int argc, char **argv)
{
	demo d;
	double pos[2 * N][3];
	static const double spec[3] = { 0.9, 0.9, 0.9 };

	if (!demo_open(&d, "molecule", argc, argv, 640, 480,
		       T3D_BUFFER_Z | T3D_BUFFER_TABLE | T3D_BUFFER_TABLE2))
		return 1;
	if (d.argc > 1) {
		fprintf(stderr, "molecule: no options of its own\n");
		return 2;
	}
	atoms(pos);
	t3d_context *c = d.ctx;
	t3d_matrix_mode(c, T3D_PROJECTION);
	t3d_perspective(c, 40, (double)d.w / d.h, 3, 30);
	t3d_matrix_mode(c, T3D_MODELVIEW);
	t3d_depth_test(c, true);
	t3d_ambient(c, 0.12, 0.12, 0.12);
	t3d_light_enable(c, 0, true);
	for (long f = 0; demo_next(&d, f); f++) {
		t3d_clear(c, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0.05, 0.05, 0.1, 1);
		t3d_load_identity(c);
		t3d_light_directional(c, 0, -1, 1.2, 1.5);
		t3d_translate(c, 0, 0, -10);
		t3d_rotate(c, -55, 1, 0, 0);
		t3d_rotate(c, 15 + 2.5 * (double)f, 0, 0, 1);
		t3d_lighting(c, false);
		t3d_color3f(c, 0.6, 0.6, 0.65);
		t3d_line_width(c, 2);
		t3d_begin(c, T3D_LINES);
		for (int i = 0; i < N; i++) {
			const double *a = pos[i], *b = pos[(i + 1) % N], *h = pos[N + i];
			t3d_vertex3f(c, a[0], a[1], a[2]);
			t3d_vertex3f(c, b[0], b[1], b[2]);
			t3d_vertex3f(c, a[0], a[1], a[2]);
			t3d_vertex3f(c, h[0], h[1], h[2]);
		}
		t3d_end(c);
		t3d_lighting(c, true);
		for (int i = 0; i < 2 * N; i++) {
			if (i < N)
				t3d_color3f(c, 0.35, 0.35, 0.4);
			else
				t3d_color3f(c, 0.95, 0.95, 0.95);
			t3d_material(c, NULL, NULL, spec, 30);
			t3d_sphere(c, pos[i][0], pos[i][1], pos[i][2],
				   i < N ? 0.55 : 0.33);
		}
		if (t3d_finish(c) != T3D_OK) {
			fprintf(stderr, "molecule: %s\n", t3d_error_message(c));
			break;
		}
	}
	return demo_close(&d);
}

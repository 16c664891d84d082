/*
 * lookup2d: a scalar field shown through the board's 2D lookup (§4.6,
 * "texture coordinates have a broader application sense. They represent
 * generic scene attributes (such as temperature, stress, pressure etc.)
 * which are further superimposed on a rendered image"): a turning,
 * rippled plate whose vertices carry a temperature (from a hot spot) and
 * a stress (from the ripple's height); the board interpolates both across
 * each triangle and indexes a 256 x 256 colour table with them: hue from
 * the temperature with black isotherms every 1/8 of its range, brightness
 * from the stress. The isotherms stay smooth across triangle edges
 * because the attributes, not colours, are interpolated.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "demo.h"

#define N 28

static uint32_t hue(double t, double bright)
{
	/* blue, cyan, green, yellow, red */
	double r = t < 0.5 ? 0 : t < 0.75 ? (t - 0.5) * 4 : 1;
	double g = t < 0.25 ? t * 4 : t < 0.75 ? 1 : (1 - t) * 4;
	double b = t < 0.25 ? 1 : t < 0.5 ? (0.5 - t) * 4 : 0;
	int c[3] = { (int)(255 * r * bright), (int)(255 * g * bright),
		     (int)(255 * b * bright) };
	return (uint32_t)(c[0] << 16 | c[1] << 8 | c[2]);
}

static void make_table(uint32_t *lut)
{
	for (int v = 0; v < 256; v++)
		for (int u = 0; u < 256; u++) {
			uint32_t c = hue(u / 255.0, 0.35 + 0.65 * v / 255.0);
			if (u % 32 < 2)
				c = 0; /* isotherm */
			lut[v << 8 | u] = c;
		}
}

static void field(double x, double y, double ph, double *z, double *temp,
		  double *stress)
{
	double r = hypot(x - 0.6, y + 0.4);
	*z = 0.25 * sin(3 * x + ph) * cos(2.5 * y);
	*temp = exp(-r * r / 1.2);
	*stress = (*z / 0.25 + 1) / 2;
}

int main(int argc, char **argv)
{
	demo d;

	if (!demo_open(&d, "lookup2d", argc, argv, 640, 480,
		       T3D_BUFFER_Z | T3D_BUFFER_TABLE))
		return 1;
	if (d.argc > 1) {
		fprintf(stderr, "lookup2d: no options of its own\n");
		return 2;
	}
	uint32_t *lut = malloc(65536 * sizeof(uint32_t));
	if (!lut)
		return 1;
	make_table(lut);
	t3d_context *c = d.ctx;
	int rc = t3d_lookup2d_table(c, lut);
	free(lut);
	if (rc != T3D_OK) {
		fprintf(stderr, "lookup2d: %s\n", t3d_error_message(c));
		return demo_close(&d) | 1;
	}
	t3d_matrix_mode(c, T3D_PROJECTION);
	t3d_perspective(c, 40, (double)d.w / d.h, 1, 20);
	t3d_matrix_mode(c, T3D_MODELVIEW);
	t3d_depth_test(c, true);
	for (long f = 0; demo_next(&d, f); f++) {
		double ph = 0.15 * (double)f;
		t3d_clear(c, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0.1, 0.1, 0.1, 1);
		t3d_load_identity(c);
		t3d_translate(c, 0, 0, -5.5);
		t3d_rotate(c, -55, 1, 0, 0);
		t3d_rotate(c, 10 + 1.5 * (double)f, 0, 0, 1);
		t3d_lookup2d(c, true);
		for (int i = 0; i < N; i++) {
			t3d_begin(c, T3D_TRIANGLE_STRIP);
			for (int j = 0; j <= N; j++)
				for (int k = 1; k >= 0; k--) {
					double x = -2 + 4.0 * (i + k) / N, y = -2 + 4.0 * j / N;
					double z, temp, stress;
					field(x, y, ph, &z, &temp, &stress);
					t3d_texcoord2f(c, temp, stress);
					t3d_vertex3f(c, x, y, z);
				}
			t3d_end(c);
		}
		t3d_lookup2d(c, false);
		if (t3d_finish(c) != T3D_OK) {
			fprintf(stderr, "lookup2d: %s\n", t3d_error_message(c));
			break;
		}
	}
	return demo_close(&d);
}

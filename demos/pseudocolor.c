/*
 * pseudocolor: the 12-bit pseudo-colour mode of §4.2 ("single channel,
 * twelve bit pseudo color rendering, where the interpolated shading value
 * is used to index a table holding 4096 full color (24 bits) entries ...
 * sixteen unique color tables that are selected on a per window basis"):
 * a turning, rippled plate whose vertices carry one scalar (the ripple's
 * height and a hot spot, 0..4095) as their index, and a grid of lines
 * over it in the same mode at index 0 (the tables' darkest entry). The context loads two tables, a spectrum
 * with contour lines every 512 and a heat ramp, and puts its window on
 * one of them (--table heat chooses the second); the board looks every
 * pixel up in the window's table.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "demo.h"

#define N 24
#define SPECTRUM 2
#define HEAT 7

static void make_tables(uint32_t *spectrum, uint32_t *heat)
{
	for (int i = 0; i < 4096; i++) {
		double t = i / 4095.0;
		/* blue, cyan, green, yellow, red, with dark contours */
		double r = t < 0.5 ? 0 : t < 0.75 ? (t - 0.5) * 4 : 1;
		double g = t < 0.25 ? t * 4 : t < 0.75 ? 1 : (1 - t) * 4;
		double b = t < 0.25 ? 1 : t < 0.5 ? (0.5 - t) * 4 : 0;
		double k = i % 512 < 24 ? 0.25 : 1;
		spectrum[i] = (uint32_t)lround(255 * r * k) << 16 |
			      (uint32_t)lround(255 * g * k) << 8 |
			      (uint32_t)lround(255 * b * k);
		/* black, red, yellow, white */
		double hr = fmin(1, 3 * t), hg = fmin(1, fmax(0, 3 * t - 1));
		double hb = fmax(0, 3 * t - 2);
		heat[i] = (uint32_t)lround(255 * hr) << 16 |
			  (uint32_t)lround(255 * hg) << 8 |
			  (uint32_t)lround(255 * hb);
	}
}

/* the plate's height and its scalar, 0..4095 */
static double field(double x, double y, double ph, double *z)
{
	double r = hypot(x - 0.5, y + 0.3);
	*z = 0.25 * sin(3 * x + ph) * cos(2.5 * y);
	double s = 0.6 * exp(-r * r / 1.5) + 0.4 * (*z / 0.25 + 1) / 2;
	return 4095 * (s < 0 ? 0 : s > 1 ? 1 : s);
}

static void vertex(t3d_context *c, double x, double y, double ph, bool line)
{
	double z, s = field(x, y, ph, &z);
	t3d_index1f(c, line ? 0 : s);
	t3d_vertex3f(c, x, y, z + (line ? 0.02 : 0));
}

static void plate(t3d_context *c, double ph)
{
	for (int i = 0; i < N; i++) {
		t3d_begin(c, T3D_TRIANGLE_STRIP);
		for (int j = 0; j <= N; j++)
			for (int k = 1; k >= 0; k--)
				vertex(c, -2 + 4.0 * (i + k) / N, -2 + 4.0 * j / N,
				       ph, false);
		t3d_end(c);
	}
	/* every fourth grid line, a little above the plate */
	for (int i = 0; i <= N; i += 4)
		for (int dir = 0; dir < 2; dir++) {
			t3d_begin(c, T3D_LINE_STRIP);
			for (int j = 0; j <= N; j++) {
				double a = -2 + 4.0 * i / N, b = -2 + 4.0 * j / N;
				vertex(c, dir ? a : b, dir ? b : a, ph, true);
			}
			t3d_end(c);
		}
}

int main(int argc, char **argv)
{
	demo d;

	if (!demo_open(&d, "pseudocolor", argc, argv, 640, 480,
		       T3D_BUFFER_Z | T3D_BUFFER_TABLE))
		return 1;
	int table = SPECTRUM;
	for (int i = 1; i < d.argc; i++) {
		if (!strcmp(d.argv[i], "--table") && i + 1 < d.argc &&
		    (!strcmp(d.argv[i + 1], "heat") ||
		     !strcmp(d.argv[i + 1], "spectrum"))) {
			table = !strcmp(d.argv[++i], "heat") ? HEAT : SPECTRUM;
		} else {
			fprintf(stderr, "pseudocolor: options: --table "
				"spectrum|heat\n");
			return 2;
		}
	}
	uint32_t *tab = malloc(2 * 4096 * sizeof(uint32_t));
	if (!tab)
		return 1;
	make_tables(tab, tab + 4096);
	t3d_context *c = d.ctx;
	int rc = t3d_pseudocolor_table(c, SPECTRUM, tab);
	if (rc == T3D_OK)
		rc = t3d_pseudocolor_table(c, HEAT, tab + 4096);
	free(tab);
	if (rc == T3D_OK)
		rc = t3d_pseudocolor_window(c, table);
	if (rc != T3D_OK) {
		fprintf(stderr, "pseudocolor: %s\n", t3d_error_message(c));
		return demo_close(&d) | 1;
	}
	t3d_matrix_mode(c, T3D_PROJECTION);
	t3d_perspective(c, 40, (double)d.w / d.h, 1, 20);
	t3d_matrix_mode(c, T3D_MODELVIEW);
	t3d_depth_test(c, true);
	for (long f = 0; demo_next(&d, f); f++) {
		t3d_clear(c, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0.1, 0.1, 0.1, 1);
		t3d_load_identity(c);
		t3d_translate(c, 0, 0, -5.5);
		t3d_rotate(c, -55, 1, 0, 0);
		t3d_rotate(c, 10 + 1.5 * (double)f, 0, 0, 1);
		t3d_pseudocolor(c, true);
		plate(c, 0.15 * (double)f);
		t3d_pseudocolor(c, false);
		if (t3d_finish(c) != T3D_OK) {
			fprintf(stderr, "pseudocolor: %s\n", t3d_error_message(c));
			break;
		}
	}
	return demo_close(&d);
}

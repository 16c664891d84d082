/*
 * The multi-pass calls' refusals and the anti-aliasing coefficients.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mp_check.h"

/* ---- bad arguments: clear errors, and the context goes on ---- */

static void noop_draw(t3d_context *c, void *arg)
{
	(void)c;
	(void)arg;
}

void check_errors(Display *dpy, t3d_conn *conn)
{
	/* the filter coefficients: normalised to 1 (65536) and symmetric */
	int bad = 0, sets = 0;
	for (int f = 0; f < 3; f++)
		for (int g = 1; g <= 8; g++) {
			double off[64][2];
			uint32_t wt[64];
			if (t3d_antialias_filter_weights((enum t3d_filter)f, 2.5, g,
							 off, wt) != T3D_OK) {
				bad++;
				continue;
			}
			sets++;
			/* the kernel at each sample, normalised, worked out
			 * here: box 1, tent (1 - |x|/r)(1 - |y|/r), Gaussian
			 * sigma r / 2 */
			double r = 1.25, k[64], ksum = 0;
			for (int j = 0; j < g; j++)
				for (int i = 0; i < g; i++) {
					double x = -r + 2.5 * (i + 0.5) / g;
					double y = -r + 2.5 * (j + 0.5) / g;
					k[j * g + i] = f == 0 ? 1 : f == 1 ?
						(1 - fabs(x) / r) * (1 - fabs(y) / r) :
						exp(-(x * x + y * y) / (2 * (r / 2) * (r / 2)));
					ksum += k[j * g + i];
					if (fabs(off[j * g + i][0] - x) > 1e-9 ||
					    fabs(off[j * g + i][1] - y) > 1e-9)
						bad++;
				}
			uint64_t sum = 0;
			for (int q = 0; q < g * g; q++) {
				sum += wt[q];
				if (g > 1 && fabs(wt[q] - k[q] / ksum * 65536) > g * g)
					bad++;
			}
			if (sum != (g == 1 ? 65535u : 65536u))
				bad++;
		}
	double off[64][2];
	uint32_t wt[64];
	bad += t3d_antialias_filter_weights(T3D_FILTER_TENT, 5, 4, off, wt) != T3D_EARG;
	bad += t3d_antialias_filter_weights(T3D_FILTER_TENT, 2, 9, off, wt) != T3D_EARG;
	result(bad == 0 && sets == 24, "anti-aliasing coefficients: %d kernel "
	       "and grid choices at the grid's offsets, each within the "
	       "rounding of the kernel's normalised value and summing to one, "
	       "widths beyond 4 and grids beyond 8 refused (%d wrong)", sets, bad);

	Window w;
	t3d_context *c = window_context(dpy, conn, &w, 700, 40, "error",
					T3D_BUFFER_Z);
	if (!c)
		return;
	struct { int rc, want; const char *what; } e[6];
	int n = 0;
	e[n].rc = t3d_transparency_scene(c, 4, 0, 0, 0, noop_draw, NULL);
	e[n].want = T3D_ESTATE, e[n++].what = "transparency without buildup buffers";
	t3d_clear_error(c);
	e[n].rc = t3d_csg_scene(c, NULL, 0);
	e[n].want = T3D_ESTATE, e[n++].what = "CSG without buildup buffers";
	t3d_clear_error(c);
	double v[3][3] = { { 0 } };
	int tri[1][3] = { { 0, 1, 2 } };
	e[n].rc = t3d_shadow_volume(c, (const double (*)[3])v, 3,
				    (const int (*)[3])tri, 1, 10);
	e[n].want = T3D_ESTATE, e[n++].what = "a shadow volume outside t3d_shadow_scene";
	t3d_clear_error(c);
	t3d_shadow_params p = { .nlights = 0, .attenuation = 0.5 };
	e[n].rc = t3d_shadow_scene(c, &p, noop_draw, noop_draw, NULL);
	e[n].want = T3D_EARG, e[n++].what = "shadows with no light";
	t3d_clear_error(c);
	t3d_patch sq[1];
	memset(sq, 0, sizeof(sq));
	double pt[1][3] = { { 0, 0, 0 } }, nn[1][3] = { { 0, 0, 1 } }, f0[1];
	double *F[1] = { f0 };
	e[n].rc = t3d_hemicube_form_factors(c, sq, 1, 1, (const double (*)[3])pt,
					    (const double (*)[3])nn, NULL, F, NULL);
	e[n].want = T3D_ESTATE, e[n++].what = "hemi-cubes in a window smaller than 384x128";
	t3d_clear_error(c);
	e[n].rc = t3d_antialias_filter(c, T3D_FILTER_BOX, 1, 2, noop_draw, NULL);
	e[n].want = T3D_ESTATE, e[n++].what = "anti-aliasing without buildup buffers";
	t3d_clear_error(c);
	bad = 0;
	for (int i = 0; i < n; i++)
		if (e[i].rc != e[i].want) {
			bad++;
			printf("  %s: %d, want %d\n", e[i].what, e[i].rc, e[i].want);
		}
	/* and the context still draws */
	ortho_setup(c);
	t3d_clear(c, T3D_CLEAR_COLOR, 0, 0, 0, 1);
	t3d_color3f(c, 1, 0, 0);
	rect(c, 10, 10, 100, 100, -1);
	uint32_t got = 0;
	int rc = t3d_read_pixels(c, T3D_READ_COLOR, 50, H - 50, 1, 1, &got);
	result(bad == 0 && rc == T3D_OK && (got & 0xffffff) == 0xff0000,
	       "multi-pass calls without their buffers or with bad arguments "
	       "fail with T3D_ESTATE / T3D_EARG (%d of %d as expected), and the "
	       "context draws afterwards (%06x)", n - bad, n, got & 0xffffff);
	t3d_context_destroy(c);
	XDestroyWindow(dpy, w);
}

/*
 * Full-scene anti-aliasing (§4.8): monotone coverage across a slanted
 * edge for three kernels, against the coverage integrated here.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mp_check.h"

/* ---- full-scene anti-aliasing (§4.8) ---- */

/* the white half-plane left of the line through (100, -10) and (180,
 * H + 10), object coordinates */
static double edge_x(double y)
{
	return 100 + 80 * (y + 10) / (H + 20);
}

static void aa_scene(t3d_context *c, void *arg)
{
	(void)arg;
	t3d_clear(c, T3D_CLEAR_COLOR, 0, 0, 0, 1);
	t3d_color3f(c, 1, 1, 1);
	t3d_begin(c, T3D_TRIANGLES);
	t3d_vertex3f(c, -50, -10, -1);
	t3d_vertex3f(c, 180, H + 10, -1);
	t3d_vertex3f(c, -50, H + 10, -1);
	t3d_vertex3f(c, -50, -10, -1);
	t3d_vertex3f(c, 100, -10, -1);
	t3d_vertex3f(c, 180, H + 10, -1);
	t3d_end(c);
}

/* the kernel-weighted coverage of the half-plane at a pixel centre,
 * integrated on a fine grid (the kernels as libtitan3d's manual gives
 * them: box, tent (1 - |x|/r)(1 - |y|/r), Gaussian with sigma r / 2) */
static double coverage(int f, double width, double cx, double cy)
{
	double r = width / 2, sum = 0, in = 0;
	const int n = 96;
	for (int j = 0; j < n; j++)
		for (int i = 0; i < n; i++) {
			double u = -r + width * (i + 0.5) / n;
			double v = -r + width * (j + 0.5) / n;
			double k = f == 0 ? 1 : f == 1 ?
				(1 - fabs(u) / r) * (1 - fabs(v) / r) :
				exp(-(u * u + v * v) / (2 * (r / 2) * (r / 2)));
			sum += k;
			if (cx + u < edge_x(cy + v))
				in += k;
		}
	return in / sum;
}

void check_fsaa_edge(Display *dpy, t3d_conn *conn)
{
	Window w;
	t3d_context *c = window_context(dpy, conn, &w, 700, 320, "anti-aliasing",
					T3D_BUFFER_BUILDUP |
					T3D_BUFFER_BUILDUP2);
	if (!c)
		return;
	ortho_setup(c);
	static const struct { int f; double width; int grid; int tol; } k[3] = {
		{ T3D_FILTER_BOX, 1, 4, 20 },
		{ T3D_FILTER_TENT, 2, 4, 20 },
		{ T3D_FILTER_GAUSSIAN, 3, 6, 12 } };
	static const char *name[3] = { "box", "tent", "Gaussian" };
	for (int t = 0; t < 3; t++) {
		t3d_stats st0, st1;
		t3d_stats_get(c, &st0);
		int rc = t3d_antialias_filter(c, (enum t3d_filter)k[t].f,
					      k[t].width, k[t].grid, aa_scene, NULL);
		t3d_stats_get(c, &st1);
		if (rc == T3D_OK)
			rc = t3d_read_pixels(c, T3D_READ_COLOR, 0, 0, W, H, pix);
		int rising = 0, far = 0, rows = 0, partial_rows = 0, min_partial = 99;
		double worst = 0;
		for (int y = 5; y < H - 5 && rc == T3D_OK; y++) {
			double oy = H - y - 0.5;
			int xe = (int)floor(edge_x(oy));
			int partial = 0;
			for (int x = xe - 8; x <= xe + 8; x++) {
				int g = chan(pix[y * W + x], 1);
				int right = chan(pix[y * W + x + 1], 1);
				if (right > g && rising++ < 3)
					printf("  %s: row %d rises from %d at x %d to %d\n",
					       name[t], y, g, x, right);
				partial += g > 0 && g < 255;
				double want = 255 * coverage(k[t].f, k[t].width,
							     x + 0.5, oy);
				double e = fabs(g - want);
				worst = e > worst ? e : worst;
				if (e > k[t].tol && far++ < 3)
					printf("  %s: pixel %d,%d: %d, want %.1f\n",
					       name[t], x, y, g, want);
			}
			rows++;
			partial_rows += partial > 0;
			min_partial = partial < min_partial ? partial : min_partial;
		}
		/* a one-pixel box can miss every sample column of a row */
		int need = k[t].width > 1 ? 2 : 0;
		result(rc == T3D_OK && rising == 0 && far == 0 &&
		       min_partial >= need && rows > 200 &&
		       partial_rows * 2 > rows &&
		       st1.passes - st0.passes == (uint64_t)(k[t].grid * k[t].grid),
		       "full-scene anti-aliasing, %s filter %g pixels wide, %dx%d "
		       "samples: across a slanted edge every one of %d rows falls "
		       "monotonically (%d rises), %d rows with intermediate "
		       "values, at least %d a row (fewest %d), within %d of the kernel's coverage "
		       "integrated here (worst %.1f), %llu passes (%s)",
		       name[t], k[t].width, k[t].grid, k[t].grid, rows, rising,
		       partial_rows, need, min_partial, k[t].tol, worst,
		       (unsigned long long)(st1.passes - st0.passes),
		       t3d_error_message(c));
	}
	t3d_context_destroy(c);
	XDestroyWindow(dpy, w);
}

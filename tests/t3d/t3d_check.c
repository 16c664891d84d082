/*
 * Integration checks of libtitan3d on a running Xtitan (tests/t3d/run):
 * scenes drawn through the whole host pipeline (§5) into a window, read
 * back with ReadPixels and XGetImage, and compared with values computed
 * here independently: Gouraud colours at sample points by barycentric
 * interpolation, depth order of overlapping triangles, a perspective
 * square's silhouette from the pinhole formula, a lit quad's colour from
 * the lighting equation, depth read-back, and caught X errors. Prints
 * PASS/FAIL lines and "N passed, N failed"; exits 1 on any failure.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include "check_common.h"

static void check_gouraud(t3d_context *c)
{
	/* vertices in window pixel-centre coordinates (xw, yw) */
	double v[3][2] = { { 20.5, 10.25 }, { 300.0, 100.5 }, { 80.75, 225.0 } };
	double col[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };

	ortho_setup(c);
	t3d_depth_test(c, false);
	t3d_clear(c, T3D_CLEAR_COLOR, 0, 0, 0, 1);
	t3d_begin(c, T3D_TRIANGLES);
	for (int i = 0; i < 3; i++) {
		t3d_color3f(c, col[i][0], col[i][1], col[i][2]);
		t3d_vertex3f(c, v[i][0] + 0.5, H - v[i][1] - 0.5, -1);
	}
	t3d_end(c);
	int rc = t3d_read_pixels(c, T3D_READ_COLOR, 0, 0, W, H, pix);
	result(rc == T3D_OK, "gouraud: drawn and read back (%s)",
	       t3d_error_message(c));
	double det = (v[1][0] - v[0][0]) * (v[2][1] - v[0][1]) -
		     (v[2][0] - v[0][0]) * (v[1][1] - v[0][1]);
	int bad = 0, in = 0, out = 0;
	for (int y = 0; y < H; y += 4)
		for (int x = 0; x < W; x += 4) {
			double b1 = ((x - v[0][0]) * (v[2][1] - v[0][1]) -
				     (v[2][0] - v[0][0]) * (y - v[0][1])) / det;
			double b2 = ((v[1][0] - v[0][0]) * (y - v[0][1]) -
				     (x - v[0][0]) * (v[1][1] - v[0][1])) / det;
			double b0 = 1 - b1 - b2, m = 0.01;
			uint32_t p = pix[y * W + x];
			if (b0 > m && b1 > m && b2 > m) {
				double b[3] = { b0, b1, b2 };
				for (int k = 0; k < 3; k++)
					if (abs(chan(p, k) - (int)lround(255 * b[k])) > 2) {
						if (bad++ < 3)
							printf("  pixel %d,%d %06x, want channel "
							       "%d = %.1f\n", x, y, p & 0xffffff,
							       k, 255 * b[k]);
					}
				in++;
			} else if (b0 < -m || b1 < -m || b2 < -m) {
				if ((p & 0xffffff) != 0 && bad++ < 3)
					printf("  pixel %d,%d outside is %06x\n", x, y,
					       p & 0xffffff);
				out++;
			}
		}
	result(bad == 0 && in > 500 && out > 500, "gouraud: %d interior samples "
	       "within 2 of barycentric colours, %d outside samples clear "
	       "(%d wrong)", in, out, bad);
}

static void tri(t3d_context *c, double r, double g, double b, double z,
		const double v[3][2])
{
	t3d_color3f(c, r, g, b);
	t3d_begin(c, T3D_TRIANGLES);
	for (int i = 0; i < 3; i++)
		t3d_vertex3f(c, v[i][0], v[i][1], z);
	t3d_end(c);
}

static void check_depth_order(t3d_context *c)
{
	/* y up object coordinates of the ortho setup */
	double a[3][2] = { { 40, 40 }, { 220, 60 }, { 100, 200 } };
	double b[3][2] = { { 120, 30 }, { 290, 150 }, { 110, 210 } };
	int px = 140, py = H - 100; /* in both, window coordinates */
	uint32_t got[4];

	ortho_setup(c);
	for (int order = 0; order < 4; order++) {
		bool depth = order < 2;
		t3d_depth_test(c, depth);
		t3d_clear(c, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0, 0, 0, 1);
		/* green at eye z -2 (near), red at -6 (far) */
		if (order % 2 == 0) {
			tri(c, 0, 1, 0, -2, a);
			tri(c, 1, 0, 0, -6, b);
		} else {
			tri(c, 1, 0, 0, -6, b);
			tri(c, 0, 1, 0, -2, a);
		}
		t3d_read_pixels(c, T3D_READ_COLOR, px, py, 1, 1, &got[order]);
	}
	result((got[0] & 0xffffff) == 0x00ff00 && (got[1] & 0xffffff) == 0x00ff00,
	       "depth test: the near triangle wins in both orders (%06x %06x)",
	       got[0] & 0xffffff, got[1] & 0xffffff);
	result((got[2] & 0xffffff) == 0xff0000 && (got[3] & 0xffffff) == 0x00ff00,
	       "depth test off: the later triangle wins (%06x %06x)",
	       got[2] & 0xffffff, got[3] & 0xffffff);
	/* the depth buffer holds the near triangle's window z:
	 * ortho z -2 in 0..10 -> NDC 2*2/10 - 1 = -0.6 -> (1 - 0.6) / 2 */
	uint32_t z;
	t3d_depth_test(c, true);
	t3d_clear(c, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0, 0, 0, 1);
	tri(c, 0, 1, 0, -2, a);
	int rc = t3d_read_pixels(c, T3D_READ_DEPTH, px, py, 1, 1, &z);
	double want = 0.2 * 4294967295.0;
	result(rc == T3D_OK && fabs(z - want) < 65536, "depth read-back: %u, "
	       "want %.0f", z, want);
}

static void check_perspective(t3d_context *c)
{
	/* a 2x2 square at eye z -5, fovy 60, aspect W/H: its half width on
	 * screen is (1 / 5) / tan(30) * H / 2 pixels */
	double f = 1 / tan(M_PI / 6), half_h = H / 2.0 * f / 5;
	double cx = W / 2.0 - 0.5, cy = H / 2.0 - 0.5;
	int bad = 0;

	t3d_matrix_mode(c, T3D_PROJECTION);
	t3d_load_identity(c);
	t3d_perspective(c, 60, (double)W / H, 1, 20);
	t3d_matrix_mode(c, T3D_MODELVIEW);
	t3d_load_identity(c);
	t3d_depth_test(c, true);
	t3d_clear(c, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0, 0, 0, 1);
	t3d_color3f(c, 1, 1, 1);
	t3d_begin(c, T3D_QUADS);
	t3d_vertex3f(c, -1, -1, -5);
	t3d_vertex3f(c, 1, -1, -5);
	t3d_vertex3f(c, 1, 1, -5);
	t3d_vertex3f(c, -1, 1, -5);
	t3d_end(c);
	t3d_read_pixels(c, T3D_READ_COLOR, 0, 0, W, H, pix);
	for (int y = 0; y < H; y++)
		for (int x = 0; x < W; x++) {
			double dx = fabs(x - cx), dy = fabs(y - cy);
			bool lit = (pix[y * W + x] & 0xffffff) == 0xffffff;
			if (dx < half_h - 1 && dy < half_h - 1 && !lit)
				bad++;
			if ((dx > half_h + 1 || dy > half_h + 1) && lit)
				bad++;
		}
	t3d_stats st;
	t3d_stats_get(c, &st);
	result(bad == 0, "perspective: the square's silhouette is %.2f pixels "
	       "from the centre each way (%d pixels wrong, %llu QUAD packets)",
	       half_h, bad, (unsigned long long)st.quads);
}

static void check_lighting(t3d_context *c)
{
	/* a quad facing the viewer, lit from 60 degrees off its normal by a
	 * directional light: c = a_scene * m + m * cos 60 */
	double m[3] = { 1, 0.5, 0.25 };
	uint32_t p;

	ortho_setup(c);
	t3d_depth_test(c, false);
	t3d_clear(c, T3D_CLEAR_COLOR, 0, 0, 0, 1);
	t3d_lighting(c, true);
	t3d_ambient(c, 0.2, 0.2, 0.2);
	t3d_light_directional(c, 0, sin(M_PI / 3), 0, cos(M_PI / 3));
	t3d_light_enable(c, 0, true);
	t3d_color3f(c, m[0], m[1], m[2]);
	t3d_normal3f(c, 0, 0, 1);
	t3d_begin(c, T3D_QUADS);
	t3d_vertex3f(c, 50, 50, -1);
	t3d_vertex3f(c, 250, 50, -1);
	t3d_vertex3f(c, 250, 200, -1);
	t3d_vertex3f(c, 50, 200, -1);
	t3d_end(c);
	t3d_lighting(c, false);
	t3d_read_pixels(c, T3D_READ_COLOR, 150, H - 120, 1, 1, &p);
	bool ok = true;
	for (int k = 0; k < 3; k++) {
		double want = 255 * (0.2 * m[k] + m[k] * 0.5);
		ok = ok && abs(chan(p, k) - (int)lround(want)) <= 1;
	}
	result(ok, "lighting: %06x, want %02x%02x%02x", p & 0xffffff,
	       (int)lround(255 * 0.7), (int)lround(255 * 0.35),
	       (int)lround(255 * 0.175));
}

static void check_clip_and_getimage(Display *dpy, Window win, t3d_context *c)
{
	/* a triangle far larger than the window: clipped by the library */
	ortho_setup(c);
	t3d_depth_test(c, false);
	t3d_clear(c, T3D_CLEAR_COLOR, 0, 0, 0, 1);
	double big[3][2] = { { -2000, -2000 }, { 5000, -100 }, { -100, 5000 } };
	tri(c, 0, 0, 1, -1, big);
	int rc = t3d_finish(c);
	t3d_read_pixels(c, T3D_READ_COLOR, 0, 0, W, H, pix);
	int blue = 0;
	for (int i = 0; i < W * H; i++)
		blue += (pix[i] & 0xffffff) == 0x0000ff;
	t3d_stats st;
	t3d_stats_get(c, &st);
	result(rc == T3D_OK && blue == W * H && st.clipped > 0,
	       "clipping: a triangle around the window covers all %d pixels "
	       "(%d blue, %llu clipped)", W * H, blue,
	       (unsigned long long)st.clipped);
	XImage *im = XGetImage(dpy, win, 0, 0, W, H, AllPlanes, ZPixmap);
	int diff = 0;
	for (int y = 0; im && y < H; y++)
		for (int x = 0; x < W; x++)
			diff += (XGetPixel(im, x, y) & 0xffffff) !=
				(pix[y * W + x] & 0xffffff);
	result(im && diff == 0, "XGetImage agrees with ReadPixels (%d differ)",
	       diff);
	if (im)
		XDestroyImage(im);
}

static void check_outline(t3d_context *c)
{
	/* fill + outline: the fill's colour inside, the outline colour on
	 * the edges' pixels (the bottom edge lies on window row 200) */
	uint32_t edge, inside;

	ortho_setup(c);
	t3d_depth_test(c, true);
	t3d_clear(c, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0, 0, 0, 1);
	t3d_polygon_mode(c, T3D_FILL | T3D_OUTLINE);
	t3d_outline_color(c, 1, 1, 0);
	t3d_color3f(c, 0, 0, 1);
	t3d_begin(c, T3D_QUADS);
	t3d_vertex3f(c, 60.5, H - 200.5, -3);
	t3d_vertex3f(c, 260.5, H - 200.5, -3);
	t3d_vertex3f(c, 260.5, H - 40.5, -3);
	t3d_vertex3f(c, 60.5, H - 40.5, -3);
	t3d_end(c);
	t3d_polygon_mode(c, T3D_FILL);
	t3d_read_pixels(c, T3D_READ_COLOR, 150, 200, 1, 1, &edge);
	t3d_read_pixels(c, T3D_READ_COLOR, 150, 120, 1, 1, &inside);
	result((edge & 0xffffff) == 0xffff00 && (inside & 0xffffff) == 0x0000ff,
	       "fill+outline: edge %06x, inside %06x", edge & 0xffffff,
	       inside & 0xffffff);
}

static void hline(t3d_context *c, double y, double z)
{
	t3d_begin(c, T3D_LINES);
	t3d_vertex3f(c, 40.5, H - y - 0.5, z);
	t3d_vertex3f(c, 280.5, H - y - 0.5, z);
	t3d_end(c);
}

static void check_lines(Display *dpy, t3d_conn *conn)
{
	/* depth cue (§4.1) under an ortho projection: intensity 1 at eye
	 * distance 2, 0.2 at 8, linear between; anti-aliasing with a 1.5
	 * pixel cone: 1 on the centre row, 1/2 one row off, 0 two off */
	Window w = make_window(dpy, 500, 40);
	t3d_context *c = t3d_context_create(conn, w, T3D_BUFFER_Z |
					    T3D_BUFFER_TABLE);
	result(c != NULL, "a context with a table buffer (%s)",
	       c ? "created" : t3d_conn_error(conn));
	if (!c)
		return;
	ortho_setup(c);
	t3d_depth_test(c, true);
	t3d_clear(c, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0, 0, 0, 1);
	t3d_color3f(c, 1, 1, 1);
	int rc = t3d_depth_cue(c, true, 2, 8, 0.2);
	double d[3] = { 2, 5, 8 }, want[3] = { 1, 0.6, 0.2 };
	for (int i = 0; i < 3; i++)
		hline(c, 40 + 20 * i, -d[i]);
	t3d_depth_cue(c, false, 0, 0, 0);
	t3d_line_antialias(c, true, 1.5);
	hline(c, 150, -1);
	t3d_line_antialias(c, false, 0);
	uint32_t col[3], aa[5];
	for (int i = 0; i < 3 && rc == T3D_OK; i++)
		rc = t3d_read_pixels(c, T3D_READ_COLOR, 160, 40 + 20 * i, 1, 1,
				     &col[i]);
	if (rc == T3D_OK)
		rc = t3d_read_pixels(c, T3D_READ_COLOR, 160, 148, 1, 5, aa);
	bool ok = rc == T3D_OK;
	for (int i = 0; i < 3 && ok; i++)
		ok = abs(chan(col[i], 1) - (int)lround(255 * want[i])) <= 4;
	result(ok, "depth cue: intensities %d %d %d at distances 2 5 8, "
	       "want %.0f %.0f %.0f (%s)", chan(col[0], 1), chan(col[1], 1),
	       chan(col[2], 1), 255 * want[0], 255 * want[1], 255 * want[2],
	       t3d_error_message(c));
	int wa[5] = { 0, 128, 255, 128, 0 };
	ok = rc == T3D_OK;
	for (int i = 0; i < 5 && ok; i++)
		ok = abs(chan(aa[i], 1) - wa[i]) <= 4;
	result(ok, "anti-aliased line: rows 148..152 %d %d %d %d %d, want "
	       "0 128 255 128 0", chan(aa[0], 1), chan(aa[1], 1),
	       chan(aa[2], 1), chan(aa[3], 1), chan(aa[4], 1));
	t3d_context_destroy(c);
	XDestroyWindow(dpy, w);
}

static void check_spheres(Display *dpy, t3d_conn *conn)
{
	/* ortho: one object unit is one pixel, so a sphere of radius 50 at
	 * window pixel (160, 120) is the disc of radius 50 there */
	Window w;
	t3d_context *c = window_context(dpy, conn, &w, 500, 320, "sphere",
					T3D_BUFFER_Z | T3D_BUFFER_TABLE);
	if (!c)
		return;
	t3d_matrix_mode(c, T3D_PROJECTION);
	t3d_ortho(c, 0, W, 0, H, 0, 200);
	t3d_matrix_mode(c, T3D_MODELVIEW);
	t3d_depth_test(c, true);
	t3d_clear(c, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0, 0, 0, 1);
	double ox = 160.5, oy = H - 120 - 0.5, R = 50;
	t3d_color3f(c, 1, 0.5, 0);
	int rc = t3d_sphere(c, ox, oy, -100, R);
	if (rc == T3D_OK)
		rc = t3d_read_pixels(c, T3D_READ_COLOR, 0, 0, W, H, pix);
	int bad = 0;
	for (int y = 0; y < H && rc == T3D_OK; y++)
		for (int x = 0; x < W; x++) {
			double d = hypot(x - 160.0, y - 120.0);
			bool on = (pix[y * W + x] & 0xffffff) == 0xff8000;
			bad += (d < R - 1 && !on) || (d > R + 1 && on);
		}
	result(rc == T3D_OK && bad == 0, "flat sphere: the disc of radius %.0f "
	       "(%d pixels wrong; %s)", R, bad, t3d_error_message(c));
	/* lit from the viewer: brightest at the centre, diffuse falling as
	 * N_z = sqrt(1 - (r/R)^2); colour c (0.2 + 0.8 N_z) per channel with
	 * the default ambient 0.2 and no specular */
	t3d_lighting(c, true);
	t3d_light_directional(c, 0, 0, 0, 1);
	t3d_light_enable(c, 0, true);
	t3d_light_color(c, 0, (const double[3]){ 0.8, 0.8, 0.8 }, NULL);
	t3d_color3f(c, 1, 0.5, 0);
	t3d_clear(c, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0, 0, 0, 1);
	rc = t3d_sphere(c, ox, oy, -100, R);
	uint32_t p[3], z[2];
	double rr[3] = { 0, 30, 45 };
	for (int i = 0; i < 3 && rc == T3D_OK; i++)
		rc = t3d_read_pixels(c, T3D_READ_COLOR, 160 + (int)rr[i], 120, 1,
				     1, &p[i]);
	bool ok = rc == T3D_OK;
	int got[3] = { 0, 0, 0 }, want[3] = { 0, 0, 0 };
	for (int i = 0; i < 3 && ok; i++) {
		double nz = sqrt(1 - (rr[i] / R) * (rr[i] / R));
		got[i] = chan(p[i], 0);
		want[i] = (int)lround(255 * (0.2 + 0.8 * nz));
		ok = abs(got[i] - want[i]) <= 3;
	}
	result(ok, "lit sphere: red %d %d %d at r = 0, 30, 45, want %d %d %d",
	       got[0], got[1], got[2], want[0], want[1], want[2]);
	/* depth: z = zc - N_z zr, so the centre (window z 1/4) is nearer
	 * than a point 45 from it (1/2 - 0.436 / 4); a triangle at eye z
	 * -20, in front of the sphere, hides its left part */
	if (rc == T3D_OK)
		rc = t3d_read_pixels(c, T3D_READ_DEPTH, 160, 120, 1, 1, &z[0]);
	if (rc == T3D_OK)
		rc = t3d_read_pixels(c, T3D_READ_DEPTH, 205, 120, 1, 1, &z[1]);
	t3d_lighting(c, false);
	double tr[3][2] = { { 0, 0 }, { 150, 0 }, { 150, 240 } };
	tri(c, 0, 0, 1, -20, tr);
	uint32_t left, right;
	if (rc == T3D_OK)
		rc = t3d_read_pixels(c, T3D_READ_COLOR, 140, 120, 1, 1, &left);
	if (rc == T3D_OK)
		rc = t3d_read_pixels(c, T3D_READ_COLOR, 180, 120, 1, 1, &right);
	double zw0 = 0.25 * 4294967295.0, zw1 = (0.5 - 0.25 * sqrt(1 - 0.81)) *
					       4294967295.0;
	result(rc == T3D_OK && fabs(z[0] - zw0) < 2e7 && fabs(z[1] - zw1) < 2e7 && (left & 0xffffff) == 0x0000ff &&
	       chan(right, 0) > 100, "sphere depth: centre %u nearer than the "
	       "rim %u (want %.0f, %.0f); a nearer triangle hides it (%06x), "
	       "the sphere shows beside it (%06x)", z[0], z[1], zw0, zw1,
	       left & 0xffffff, right & 0xffffff);
	t3d_stats st;
	t3d_stats_get(c, &st);
	result(st.spheres == 2 && st.errors == 0, "%llu SPHERE packets, no "
	       "errors", (unsigned long long)st.spheres);
	t3d_context_destroy(c);
	XDestroyWindow(dpy, w);
}

static void check_texture(Display *dpy, t3d_conn *conn)
{
	/* a square receding in perspective, texel (u, v) = u | v << 8: each
	 * pixel shows which texel it sampled; the ray through the pixel's
	 * centre meets the square's plane at the texture coordinates
	 * computed here */
	Window w;
	t3d_context *c = window_context(dpy, conn, &w, 40, 320, "texture",
					T3D_BUFFER_Z | T3D_BUFFER_TABLE |
					T3D_BUFFER_TEXTURE);
	if (!c)
		return;
	uint32_t *tex = malloc(256 * 256 * sizeof(uint32_t));
	for (int v = 0; v < 256; v++)
		for (int u = 0; u < 256; u++)
			tex[v * 256 + u] = (uint32_t)(u | v << 8);
	double aspect = (double)W / H, k = tan(M_PI / 6);
	t3d_matrix_mode(c, T3D_PROJECTION);
	t3d_perspective(c, 60, aspect, 1, 20);
	t3d_matrix_mode(c, T3D_MODELVIEW);
	t3d_depth_test(c, true);
	t3d_clear(c, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0, 0, 0, 1);
	int rc = t3d_texture_image(c, 0, tex);
	free(tex);
	if (rc == T3D_OK)
		rc = t3d_texture(c, 0);
	/* P(s, t) = (-1 + 2 s, -1 + 2 t, -2 - 4 t) */
	double st[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
	t3d_begin(c, T3D_QUADS);
	for (int i = 0; i < 4; i++) {
		double s = st[i][0] * 0.999, t = st[i][1] * 0.999;
		t3d_texcoord2f(c, s, t);
		t3d_vertex3f(c, -1 + 2 * s, -1 + 2 * t, -2 - 4 * t);
	}
	t3d_end(c);
	t3d_texture(c, -1);
	if (rc == T3D_OK)
		rc = t3d_read_pixels(c, T3D_READ_COLOR, 0, 0, W, H, pix);
	int n = 0, bad = 0;
	for (int y = 0; y < H && rc == T3D_OK; y += 5)
		for (int x = 0; x < W; x += 5) {
			double xn = (x + 0.5) / W * 2 - 1, yn = 1 - (y + 0.5) / H * 2;
			double t = (1 + 2 * yn * k) / (2 - 4 * yn * k);
			double s = (xn * aspect * k * (2 + 4 * t) + 1) / 2;
			if (t < 0.01 || t > 0.98 || s < 0.01 || s > 0.98)
				continue;
			int u = (int)(pix[y * W + x] & 255);
			int v = (int)((pix[y * W + x] >> 8) & 255);
			if (fabs(u - s * 256 * 0.999) > 2.5 ||
			    fabs(v - t * 256 * 0.999) > 2.5) {
				if (bad++ < 3)
					printf("  pixel %d,%d texel %d,%d, want %.1f,%.1f\n",
					       x, y, u, v, s * 255.7, t * 255.7);
			}
			n++;
		}
	result(rc == T3D_OK && n > 300 && bad == 0, "texture: %d samples "
	       "read the perspective-correct texel (%d wrong; %s)", n, bad,
	       t3d_error_message(c));
	t3d_context_destroy(c);
	XDestroyWindow(dpy, w);
}

/* Porter-Duff OVER on the board's 8-bit premultiplied channels */
static int over(int s, int sa, int d)
{
	int v = (s * 255 + d * (255 - sa) + 127) / 255;
	return v > 255 ? 255 : v;
}

static void check_compositing(t3d_context *c)
{
	uint32_t p[2];

	/* a half-transparent red triangle over the blue clear colour */
	ortho_setup(c);
	t3d_depth_test(c, false);
	t3d_clear(c, T3D_CLEAR_COLOR, 0, 0, 1, 1);
	t3d_blend(c, true);
	t3d_alpha(c, 0.5);
	double v[3][2] = { { 10, 10 }, { 300, 10 }, { 10, 230 } };
	tri(c, 1, 0, 0, -1, v);
	t3d_blend(c, false);
	t3d_alpha(c, 1);
	/* a 4 x 4 image of premultiplied (a 0x40, r 0x40, g 0x20) composited
	 * at (200, 150) over the blue, OVER */
	uint32_t img[16];
	for (int i = 0; i < 16; i++)
		img[i] = 0x40402000u;
	int rc = t3d_composite_image(c, 200, 150, 4, 4, img, T3D_OP_OVER);
	if (rc == T3D_OK)
		rc = t3d_read_pixels(c, T3D_READ_COLOR, 50, H - 50, 1, 1, &p[0]);
	if (rc == T3D_OK)
		rc = t3d_read_pixels(c, T3D_READ_COLOR, 202, 152, 1, 1, &p[1]);
	/* alpha 0.5 is 128 on the board: premultiplied red 128 */
	int want0[3] = { over(128, 128, 0), over(0, 128, 0), over(0, 128, 255) };
	int want1[3] = { over(0x40, 0x40, 0), over(0x20, 0x40, 0),
			 over(0, 0x40, 255) };
	bool ok0 = rc == T3D_OK, ok1 = rc == T3D_OK;
	for (int k = 0; k < 3; k++) {
		ok0 = ok0 && abs(chan(p[0], k) - want0[k]) <= 1;
		ok1 = ok1 && abs(chan(p[1], k) - want1[k]) <= 1;
	}
	result(ok0, "blend: a red triangle of alpha 0.5 over blue is %06x, "
	       "want %02x%02x%02x (%s)", p[0] & 0xffffff, want0[0], want0[1],
	       want0[2], t3d_error_message(c));
	result(ok1, "composite: an image OVER blue is %06x, want %02x%02x%02x",
	       p[1] & 0xffffff, want1[0], want1[1], want1[2]);
}

static void check_lookup2d(Display *dpy, t3d_conn *conn)
{
	/* a table whose entry is its own index: each pixel shows the two
	 * interpolated attributes, compared with barycentric interpolation */
	Window w;
	t3d_context *c = window_context(dpy, conn, &w, 380, 320, "lookup2d",
					T3D_BUFFER_TABLE);
	if (!c)
		return;
	uint32_t *lut = malloc(65536 * sizeof(uint32_t));
	for (uint32_t i = 0; i < 65536; i++)
		lut[i] = i;
	ortho_setup(c);
	t3d_clear(c, T3D_CLEAR_COLOR, 0, 0, 0, 1);
	int rc = t3d_lookup2d_table(c, lut);
	free(lut);
	if (rc == T3D_OK)
		rc = t3d_lookup2d(c, true);
	double v[3][2] = { { 20.5, 10.5 }, { 300.5, 60.5 }, { 90.5, 230.5 } };
	double st[3][2] = { { 0, 0.1 }, { 1, 0.3 }, { 0.2, 1 } };
	t3d_begin(c, T3D_TRIANGLES);
	for (int i = 0; i < 3; i++) {
		t3d_texcoord2f(c, st[i][0], st[i][1]);
		t3d_vertex3f(c, v[i][0] + 0.5, H - v[i][1] - 0.5, -1);
	}
	t3d_end(c);
	t3d_lookup2d(c, false);
	if (rc == T3D_OK)
		rc = t3d_read_pixels(c, T3D_READ_COLOR, 0, 0, W, H, pix);
	double det = (v[1][0] - v[0][0]) * (v[2][1] - v[0][1]) -
		     (v[2][0] - v[0][0]) * (v[1][1] - v[0][1]);
	int n = 0, bad = 0;
	for (int y = 0; y < H && rc == T3D_OK; y += 5)
		for (int x = 0; x < W; x += 5) {
			double b1 = ((x - v[0][0]) * (v[2][1] - v[0][1]) -
				     (v[2][0] - v[0][0]) * (y - v[0][1])) / det;
			double b2 = ((v[1][0] - v[0][0]) * (y - v[0][1]) -
				     (x - v[0][0]) * (v[1][1] - v[0][1])) / det;
			double b0 = 1 - b1 - b2;
			if (b0 < 0.01 || b1 < 0.01 || b2 < 0.01)
				continue;
			double s = 255 * (b0 * st[0][0] + b1 * st[1][0] + b2 * st[2][0]);
			double t = 255 * (b0 * st[0][1] + b1 * st[1][1] + b2 * st[2][1]);
			uint32_t p = pix[y * W + x];
			bad += fabs((double)(p & 255) - s) > 1 ||
			       fabs((double)((p >> 8) & 255) - t) > 1;
			n++;
		}
	result(rc == T3D_OK && n > 300 && bad == 0, "2D lookup: %d samples "
	       "index the table at the interpolated attributes (%d wrong; %s)",
	       n, bad, t3d_error_message(c));
	t3d_context_destroy(c);
	XDestroyWindow(dpy, w);
}

static void check_double_buffer(Display *dpy, t3d_conn *conn)
{
	/* drawing into the back buffer leaves the window alone until the
	 * swap copies it in */
	Window w;
	t3d_context *c = window_context(dpy, conn, &w, 700, 40, "back-buffer",
					T3D_BUFFER_Z | T3D_BUFFER_BUILDUP);
	if (!c)
		return;
	uint32_t before, back, after, z;
	ortho_setup(c);
	t3d_depth_test(c, true);
	t3d_clear(c, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0, 1, 0, 1);
	int rc = t3d_draw_buffer(c, T3D_BACK);
	t3d_clear(c, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 1, 0, 0, 1);
	double v[3][2] = { { 10, 10 }, { 300, 10 }, { 10, 230 } };
	tri(c, 0, 0, 1, -2, v);
	if (rc == T3D_OK)
		rc = t3d_read_pixels(c, T3D_READ_COLOR, 40, H - 40, 1, 1, &before);
	if (rc == T3D_OK)
		rc = t3d_read_pixels(c, T3D_READ_BACK, 40, H - 40, 1, 1, &back);
	if (rc == T3D_OK)
		rc = t3d_read_pixels(c, T3D_READ_DEPTH, 40, H - 40, 1, 1, &z);
	if (rc == T3D_OK)
		rc = t3d_swap(c);
	if (rc == T3D_OK)
		rc = t3d_read_pixels(c, T3D_READ_COLOR, 40, H - 40, 1, 1, &after);
	uint32_t corner = 0;
	if (rc == T3D_OK)
		rc = t3d_read_pixels(c, T3D_READ_COLOR, W - 5, 5, 1, 1, &corner);
	result(rc == T3D_OK && (before & 0xffffff) == 0x00ff00 &&
	       (back & 0xffffff) == 0x0000ff && (after & 0xffffff) == 0x0000ff &&
	       (corner & 0xffffff) == 0xff0000 && fabs(z - 0.2 * 4294967295.0) < 65536,
	       "double buffer: window %06x while the back buffer has %06x, "
	       "after the swap %06x (corner %06x, depth tested in the back "
	       "buffer %u; %s)", before & 0xffffff, back & 0xffffff,
	       after & 0xffffff, corner & 0xffffff, z, t3d_error_message(c));
	t3d_context_destroy(c);
	XDestroyWindow(dpy, w);
}

/* vertices on the library's 1/16 pixel grid, so that the comparison
 * below sees the geometry the board gets */
static const double aa_tri[3][2] = { { 30.3125, 20.6875 }, { 290.0625, 70.1875 },
				     { 100.5625, 221.9375 } };

static void aa_draw(t3d_context *c, void *arg)
{
	(void)arg;
	t3d_clear(c, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0, 0, 0, 1);
	t3d_color3f(c, 1, 1, 1);
	t3d_begin(c, T3D_TRIANGLES);
	for (int i = 0; i < 3; i++)
		t3d_vertex3f(c, aa_tri[i][0] + 0.5, H - aa_tri[i][1] - 0.5, -1);
	t3d_end(c);
}

/* is window point (x, y) inside aa_tri (either winding)? */
static bool inside(double x, double y)
{
	int pos = 0, neg = 0;
	for (int i = 0; i < 3; i++) {
		const double *a = aa_tri[i], *b = aa_tri[(i + 1) % 3];
		double e = (b[0] - a[0]) * (y - a[1]) - (x - a[0]) * (b[1] - a[1]);
		pos += e > 0;
		neg += e < 0;
	}
	return pos == 3 || neg == 3;
}

static void check_fsaa(Display *dpy, t3d_conn *conn)
{
	/* four passes with the viewport moved by each sample's offset, the
	 * MAC summing them at 1/4 each, then normalised: a pixel shows
	 * (k ((16384 * 255) >> 8) + 128) >> 8 for the k samples inside */
	Window w;
	t3d_context *c = window_context(dpy, conn, &w, 700, 320, "anti-aliasing",
					T3D_BUFFER_Z | T3D_BUFFER_BUILDUP |
					T3D_BUFFER_BUILDUP2);
	if (!c)
		return;
	double off[4][2];
	ortho_setup(c);
	t3d_depth_test(c, true);
	int rc = t3d_antialias_offsets(4, off);
	if (rc == T3D_OK)
		rc = t3d_antialias_scene(c, 4, aa_draw, NULL);
	if (rc == T3D_OK)
		rc = t3d_read_pixels(c, T3D_READ_COLOR, 0, 0, W, H, pix);
	int bad = 0, partial = 0, levels[5] = { 0 };
	for (int y = 0; y < H && rc == T3D_OK; y++)
		for (int x = 0; x < W; x++) {
			int k = 0;
			for (int i = 0; i < 4; i++)
				k += inside(x - off[i][0], y - off[i][1]);
			int want = (k * ((16384 * 255) >> 8) + 128) >> 8;
			int got = chan(pix[y * W + x], 1);
			if (abs(got - want) > 1 && bad++ < 3)
				printf("  pixel %d,%d: %d, want %d (%d of 4 samples)\n",
				       x, y, got, want, k);
			partial += k > 0 && k < 4;
			levels[k]++;
		}
	result(rc == T3D_OK && bad == 0 && partial > 200, "full-scene "
	       "anti-aliasing, 4 samples: every pixel is its covered samples' "
	       "share (%d edge pixels of partial cover, %d wrong; %s)", partial,
	       bad, t3d_error_message(c));
	t3d_context_destroy(c);
	XDestroyWindow(dpy, w);
}

static void id_tri(t3d_context *c, uint32_t id, double z, const double v[3][2])
{
	/* the first two vertices in other colours: flat shading takes the
	 * last one's */
	t3d_begin(c, T3D_TRIANGLES);
	for (int i = 0; i < 3; i++) {
		uint32_t k = i == 2 ? id : 0xffffffu - id;
		t3d_color3f(c, (k >> 16) / 255.0, ((k >> 8) & 255) / 255.0,
			    (k & 255) / 255.0);
		t3d_vertex3f(c, v[i][0], v[i][1], z);
	}
	t3d_end(c);
}

static void check_item_buffer(t3d_context *c)
{
	/* §4.11's item buffer: object Ids drawn flat, nearest wins, read back
	 * exactly */
	double a[3][2] = { { 40, 40 }, { 220, 60 }, { 100, 200 } };
	double b[3][2] = { { 120, 30 }, { 290, 150 }, { 110, 210 } };
	uint32_t p[3];

	ortho_setup(c);
	t3d_depth_test(c, true);
	t3d_shade_flat(c, true);
	t3d_clear(c, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0, 0, 0, 1);
	id_tri(c, 0x123457, -6, b);
	id_tri(c, 0x00a5f1, -2, a);
	t3d_shade_flat(c, false);
	int rc = t3d_read_pixels(c, T3D_READ_COLOR, 140, H - 100, 1, 1, &p[0]);
	if (rc == T3D_OK)
		rc = t3d_read_pixels(c, T3D_READ_COLOR, 250, H - 130, 1, 1, &p[1]);
	if (rc == T3D_OK)
		rc = t3d_read_pixels(c, T3D_READ_COLOR, 60, H - 50, 1, 1, &p[2]);
	result(rc == T3D_OK && (p[0] & 0xffffff) == 0x00a5f1 &&
	       (p[1] & 0xffffff) == 0x123457 && (p[2] & 0xffffff) == 0x00a5f1,
	       "item buffer: Ids %06x (both), %06x, %06x read back exactly",
	       p[0] & 0xffffff, p[1] & 0xffffff, p[2] & 0xffffff);
}

static void check_errors(Display *dpy, t3d_conn *conn)
{
	/* a window that does not exist: an error message, no exit */
	t3d_context *bad = t3d_context_create(conn, 0x7ffffff0, T3D_BUFFER_Z);
	const char *m = t3d_conn_error(conn);
	result(!bad && m && strstr(m, "CreateContext"), "CreateContext on no "
	       "window fails with a message: %s", m ? m : "(none)");
	/* the conn stays usable after that */
	Window w2 = make_window(dpy, 400, 300);
	t3d_context *c2 = t3d_context_create(conn, w2, T3D_BUFFER_Z);
	result(c2 != NULL, "a context after the failure");
	if (!c2)
		return;
	XDestroyWindow(dpy, w2);
	XSync(dpy, False);
	/* the context went with its window */
	t3d_clear(c2, T3D_CLEAR_COLOR, 1, 0, 0, 1);
	int rc = t3d_finish(c2);
	result(rc != T3D_OK && strstr(t3d_error_message(c2), "BadContext"),
	       "drawing after the window was destroyed: %d, %s", rc,
	       t3d_error_message(c2));
	t3d_context_destroy(c2);
}

int main(int argc, char **argv)
{
	const char *display = NULL;

	for (int i = 1; i + 1 < argc; i++)
		if (!strcmp(argv[i], "-display"))
			display = argv[++i];
	Display *dpy = XOpenDisplay(display);
	if (!dpy) {
		fprintf(stderr, "cannot open display\n");
		return 2;
	}
	Window win = make_window(dpy, 30, 40);
	t3d_conn *conn = t3d_open(dpy);
	if (t3d_conn_error(conn)) {
		printf("FAIL t3d_open: %s\n0 passed, 1 failed\n",
		       t3d_conn_error(conn));
		return 1;
	}
	t3d_context *c = t3d_context_create(conn, win, T3D_BUFFER_Z);
	result(c != NULL, "context on a %dx%d window (%s, %s)", W, H,
	       c ? "created" : t3d_conn_error(conn),
	       t3d_conn_uses_shm(conn) ? "MIT-SHM" : "in-request");
	if (!c)
		return 1;
	check_gouraud(c);
	check_depth_order(c);
	check_perspective(c);
	check_lighting(c);
	check_clip_and_getimage(dpy, win, c);
	check_outline(c);
	check_compositing(c);
	check_item_buffer(c);
	t3d_stats st;
	int rc = t3d_stats_get(c, &st);
	result(rc == T3D_OK && st.submits > 0 && st.errors == 0 &&
	       (t3d_conn_uses_shm(conn) ? st.shm_submits == st.submits
					: st.shm_submits == 0),
	       "statistics: %llu submissions (%llu through MIT-SHM), %llu "
	       "packets, %llu pixels, %llu board cycles, no errors",
	       (unsigned long long)st.submits,
	       (unsigned long long)st.shm_submits,
	       (unsigned long long)st.packets, (unsigned long long)st.pixels,
	       (unsigned long long)st.cycles);
	check_lines(dpy, conn);
	check_spheres(dpy, conn);
	check_texture(dpy, conn);
	check_lookup2d(dpy, conn);
	check_double_buffer(dpy, conn);
	check_fsaa(dpy, conn);
	check_errors(dpy, conn);
	t3d_context_destroy(c);
	t3d_close(conn);
	XCloseDisplay(dpy);
	printf("%d passed, %d failed\n", passed, failed);
	return failed ? 1 : 0;
}

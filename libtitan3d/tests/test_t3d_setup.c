/*
 * t3d_setup.c (§5 perspective divide, scaling, integer conversion, engine
 * setup) against independent computations: the viewport mapping, edge
 * functions whose signs at pixel centres agree with an orientation
 * predicate on the subpixel vertices, the top-left rule covering a split
 * square exactly once, colours and z at sample pixels against barycentric
 * interpolation in double, and quads accepted only when convex and planar.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "t3d_pipe.h"

static t3d_vport vp640(void)
{
	t3d_vport vp = { 0, 0, 640, 480, 640, 480 };
	return vp;
}

static t3d_svert sv(double x, double y, double z, double r, double g,
		    double b)
{
	t3d_svert v;
	v.x = (int32_t)lround(x * T3D_SUBPIXEL);
	v.y = (int32_t)lround(y * T3D_SUBPIXEL);
	v.z = z;
	v.rgb[0] = r;
	v.rgb[1] = g;
	v.rgb[2] = b;
	return v;
}

static void test_project(void **state)
{
	t3d_vport vp = vp640();
	t3d_cvert c = { { 0, 0, 0, 2 }, { 0.5, 1, 2 }, { 0, 0 }, 1 };
	t3d_svert s;

	(void)state;
	t3d_project(&vp, &c, &s);
	/* the NDC centre is the window's centre, between pixels 319/320 */
	assert_int_equal(s.x, (int32_t)(319.5 * T3D_SUBPIXEL));
	assert_int_equal(s.y, (int32_t)(239.5 * T3D_SUBPIXEL));
	assert_true(fabs(s.z - T3D_Z_MAX / 2) < 1);
	assert_true(fabs(s.rgb[0] - 127.5) < 1e-9);
	assert_true(fabs(s.rgb[2] - 255) < 1e-9); /* clamped */
	/* NDC (-1, 1) is the top-left corner of pixel (0, 0) */
	t3d_cvert tl = { { -3, 3, -3, 3 }, { 0, 0, 0 }, { 0, 0 }, 1 };
	t3d_project(&vp, &tl, &s);
	assert_int_equal(s.x, -T3D_SUBPIXEL / 2);
	assert_int_equal(s.y, -T3D_SUBPIXEL / 2);
	assert_true(s.z == 0);
}

static void test_edge_matches_tb(void **state)
{
	(void)state;
	/* integer vertices: S * S times tb_edge_through's function */
	int p[4][4] = { { 3, 4, 17, 9 }, { 0, 0, -5, 12 }, { 100, 7, 100, 70 },
			{ 8, 8, 1, 8 } };
	for (int i = 0; i < 4; i++) {
		tb_linfn a = tb_edge_through(p[i][0], p[i][1], p[i][2], p[i][3]);
		tb_linfn b = t3d_edge_function(p[i][0] * T3D_SUBPIXEL,
					       p[i][1] * T3D_SUBPIXEL,
					       p[i][2] * T3D_SUBPIXEL,
					       p[i][3] * T3D_SUBPIXEL);
		int64_t s2 = T3D_SUBPIXEL * T3D_SUBPIXEL;
		assert_true(b.a == a.a * s2 && b.b == a.b * s2 &&
			    b.c == a.c * s2);
	}
}

/* orientation of (b - a) x (p - a) in subpixel units, the sign the edge
 * function must have at pixel p for a counter-clockwise triangle */
static int64_t orient(const t3d_svert *a, const t3d_svert *b, int64_t px,
		      int64_t py)
{
	return ((int64_t)b->x - a->x) * (py - a->y) -
	       (px - a->x) * ((int64_t)b->y - a->y);
}

static void test_edge_signs_random(void **state)
{
	t3d_vport vp = vp640();

	(void)state;
	srand(7);
	for (int t = 0; t < 300; t++) {
		t3d_svert v[3];
		for (int k = 0; k < 3; k++)
			v[k] = sv((rand() % 8000) / 100.0 - 5,
				  (rand() % 6000) / 100.0 - 5, 0, 0, 0, 0);
		t3d_poly_setup s;
		int64_t area = orient(&v[0], &v[1], v[2].x, v[2].y);
		if (!t3d_setup_triangle(&vp, v, &s)) {
			/* only when degenerate or covering no centre */
			continue;
		}
		assert_int_equal(s.nedges, 3);
		assert_true(area != 0);
		for (int y = s.y; y < s.y + s.h; y++)
			for (int x = s.x; x < s.x + s.w; x++)
				for (int k = 0; k < 3; k++) {
					int64_t o = orient(&v[k], &v[(k + 1) % 3],
						(int64_t)x * T3D_SUBPIXEL,
						(int64_t)y * T3D_SUBPIXEL);
					int64_t f = t3d_linfn_eval(&s.edge[k], x, y, 0);
					/* counter-clockwise on screen (area < 0):
					 * f = -o, else the edges are negated */
					assert_true(f == (area > 0 ? o : -o));
				}
		/* the box holds every centre inside and is inside the window */
		assert_true(s.x >= 0 && s.y >= 0 && s.x + s.w <= 640 &&
			    s.y + s.h <= 480);
	}
}

static bool drawn(const t3d_poly_setup *s, int x, int y)
{
	if (x < s->x || y < s->y || x >= s->x + s->w || y >= s->y + s->h)
		return false;
	for (int k = 0; k < s->nedges; k++) {
		int64_t f = t3d_linfn_eval(&s->edge[k], x, y, 0);
		if (f < 0 || (f == 0 && !(s->flags & TB_POLY_ON_EDGE(k))))
			return false;
	}
	return true;
}

static void test_top_left_rule(void **state)
{
	t3d_vport vp = vp640();
	/* the square with corners on pixel centres (10,10)..(18,18), split
	 * along either diagonal, both windings: the board must draw every
	 * centre of [10,18) x [10,18) once (the left and top edges belong to
	 * the square, the right and bottom do not) */
	double c[4][2] = { { 10, 10 }, { 18, 10 }, { 18, 18 }, { 10, 18 } };

	(void)state;
	for (int diag = 0; diag < 2; diag++)
		for (int rev = 0; rev < 2; rev++) {
			t3d_svert q[4];
			for (int k = 0; k < 4; k++) {
				int i = rev ? 3 - k : k;
				i = (i + diag) % 4;
				q[k] = sv(c[i][0], c[i][1], 0, 0, 0, 0);
			}
			t3d_svert t0[3] = { q[0], q[1], q[2] };
			t3d_svert t1[3] = { q[0], q[2], q[3] };
			t3d_poly_setup s0, s1;
			assert_true(t3d_setup_triangle(&vp, t0, &s0));
			assert_true(t3d_setup_triangle(&vp, t1, &s1));
			for (int y = 5; y < 25; y++)
				for (int x = 5; x < 25; x++) {
					int n = drawn(&s0, x, y) + drawn(&s1, x, y);
					int want = x >= 10 && x < 18 && y >= 10 &&
						   y < 18;
					if (n != want)
						fail_msg("diag %d rev %d pixel %d,%d drawn "
							 "%d times, want %d", diag, rev,
							 x, y, n, want);
				}
		}
}

static void test_interpolation(void **state)
{
	t3d_vport vp = vp640();
	/* colours and depth at vertices with fractional positions */
	t3d_svert v[3] = { sv(20.25, 30.5, 1e9, 10, 200, 0),
			   sv(220.75, 60, 3e9, 250, 20, 128),
			   sv(90, 250.125, 2e8, 60, 90, 255) };
	t3d_poly_setup s;

	(void)state;
	assert_true(t3d_setup_triangle(&vp, v, &s));
	double x0 = v[0].x / 16.0, y0 = v[0].y / 16.0;
	double x1 = v[1].x / 16.0, y1 = v[1].y / 16.0;
	double x2 = v[2].x / 16.0, y2 = v[2].y / 16.0;
	double det = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
	int samples = 0;
	for (int y = s.y; y < s.y + s.h; y += 7)
		for (int x = s.x; x < s.x + s.w; x += 5) {
			if (!drawn(&s, x, y))
				continue;
			/* barycentric weights by Cramer's rule */
			double b1 = ((x - x0) * (y2 - y0) - (x2 - x0) * (y - y0)) / det;
			double b2 = ((x1 - x0) * (y - y0) - (x - x0) * (y1 - y0)) / det;
			double b0 = 1 - b1 - b2;
			const tb_linfn *fn[3] = { &s.r, &s.g, &s.b };
			for (int k = 0; k < 3; k++) {
				double want = b0 * v[0].rgb[k] + b1 * v[1].rgb[k] +
					      b2 * v[2].rgb[k];
				int64_t got = t3d_linfn_eval(fn[k], x, y, TB_COLOR_FRAC);
				if (llabs(got - lround(want)) > 1)
					fail_msg("pixel %d,%d channel %d: %lld, want "
						 "%.2f", x, y, k, (long long)got, want);
			}
			double wz = b0 * v[0].z + b1 * v[1].z + b2 * v[2].z;
			int64_t gz = t3d_linfn_eval(&s.z, x, y, TB_Z_FRAC);
			assert_true(fabs((double)gz - wz) < 4);
			samples++;
		}
	assert_true(samples > 100);
}

static void test_quads(void **state)
{
	t3d_vport vp = vp640();
	/* a parallelogram with affine colours: one QUAD packet */
	t3d_svert p[4] = { sv(10, 10, 100, 0, 0, 0), sv(60, 20, 300, 50, 0, 0),
			   sv(70, 70, 600, 50, 100, 0), sv(20, 60, 400, 0, 100, 0) };
	t3d_poly_setup s;

	(void)state;
	assert_true(t3d_setup_quad(&vp, p, &s));
	assert_int_equal(s.nedges, 4);
	/* the centre is drawn with the average colour */
	assert_true(drawn(&s, 40, 40));
	assert_true(llabs(t3d_linfn_eval(&s.r, 40, 40, 16) - 25) <= 1);
	assert_true(llabs(t3d_linfn_eval(&s.g, 40, 40, 16) - 50) <= 1);
	/* a colour off the plane: two triangles instead */
	p[3].rgb[2] = 90;
	assert_false(t3d_setup_quad(&vp, p, &s));
	p[3].rgb[2] = 0;
	/* non-convex (a dart) */
	t3d_svert d[4] = { sv(10, 10, 0, 0, 0, 0), sv(60, 35, 0, 0, 0, 0),
			   sv(10, 60, 0, 0, 0, 0), sv(30, 35, 0, 0, 0, 0) };
	assert_false(t3d_setup_quad(&vp, d, &s));
	/* off the window: nothing to draw */
	t3d_svert off[3] = { sv(-50, -50, 0, 0, 0, 0), sv(-10, -50, 0, 0, 0, 0),
			     sv(-30, -10, 0, 0, 0, 0) };
	assert_false(t3d_setup_triangle(&vp, off, &s));
}

/* the board's texture arithmetic (docs/isa.md, TB_POLY_EXT TEXTURE) */
static int64_t board_texel(int64_t U, int64_t Q)
{
	int64_t q = Q >> 12, u = U >> 12;
	q = q < 1 ? 1 : q > 4095 ? 4095 : q;
	u = u < 0 ? 0 : u > (1 << 20) - 1 ? (1 << 20) - 1 : u;
	return (u * ((1 << 24) / q)) >> 24;
}

static void test_texture_perspective(void **state)
{
	t3d_vport vp = vp640();
	/* a triangle whose vertices lie at depths w = 1, 3 and 6: the
	 * texture coordinate at a pixel is the screen-space interpolation of
	 * u/w over that of 1/w, not of u */
	t3d_svert v[3] = { sv(30, 40, 0, 0, 0, 0), sv(600, 80, 0, 0, 0, 0),
			   sv(200, 460, 0, 0, 0, 0) };
	double w[3] = { 1, 3, 6 }, uv[3][2] = { { 0, 0 }, { 255, 20 },
						 { 40, 250 } };
	t3d_poly_setup s;

	(void)state;
	for (int i = 0; i < 3; i++) {
		v[i].w = w[i];
		v[i].uv[0] = uv[i][0];
		v[i].uv[1] = uv[i][1];
	}
	assert_true(t3d_setup_texture(&vp, v, &s));
	double x0 = 30, y0 = 40, x1 = 600, y1 = 80, x2 = 200, y2 = 460;
	double det = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
	int n = 0, far_from_affine = 0;
	for (int y = s.y; y < s.y + s.h; y += 9)
		for (int x = s.x; x < s.x + s.w; x += 7) {
			if (!drawn(&s, x, y))
				continue;
			double b1 = ((x - x0) * (y2 - y0) - (x2 - x0) * (y - y0)) / det;
			double b2 = ((x1 - x0) * (y - y0) - (x - x0) * (y1 - y0)) / det;
			double b[3] = { 1 - b1 - b2, b1, b2 }, num[2] = { 0, 0 }, den = 0;
			for (int i = 0; i < 3; i++) {
				den += b[i] / w[i];
				for (int k = 0; k < 2; k++)
					num[k] += b[i] * uv[i][k] / w[i];
			}
			int64_t U = t3d_linfn_eval(&s.r, x, y, 0);
			int64_t V = t3d_linfn_eval(&s.g, x, y, 0);
			int64_t Q = t3d_linfn_eval(&s.b, x, y, 0);
			double want[2] = { num[0] / den, num[1] / den };
			int64_t got[2] = { board_texel(U, Q), board_texel(V, Q) };
			for (int k = 0; k < 2; k++)
				if (fabs((double)got[k] - want[k]) > 1.5)
					fail_msg("pixel %d,%d: texel %c %lld, want %.2f",
						 x, y, "uv"[k], (long long)got[k],
						 want[k]);
			double affine = b[0] * uv[0][0] + b[1] * uv[1][0] +
					b[2] * uv[2][0];
			far_from_affine += fabs(affine - want[0]) > 10;
			n++;
		}
	/* the check is about perspective: most samples are far from what
	 * an affine mapping would give */
	assert_true(n > 500 && far_from_affine > n / 2);
	/* negative coordinates cannot be sent */
	v[1].uv[0] = -1;
	assert_false(t3d_setup_texture(&vp, v, &s));
}

static void test_alpha(void **state)
{
	t3d_vport vp = vp640();
	/* alpha 255, 0, 128 at the vertices: at the centroid alpha is 127.67
	 * and the premultiplied red (255 at every vertex) the same */
	t3d_svert v[3] = { sv(10, 10, 0, 255, 100, 0), sv(310, 10, 0, 255, 100, 0),
			   sv(10, 310, 0, 255, 100, 0) };
	double a[3] = { 255, 0, 128 };
	t3d_poly_setup s;

	(void)state;
	for (int i = 0; i < 3; i++)
		v[i].alpha = a[i];
	assert_true(t3d_setup_triangle(&vp, v, &s));
	t3d_setup_alpha(v, &s);
	int x = 110, y = 110; /* the centroid, a pixel centre */
	double want_a = (255 + 0 + 128) / 3.0;
	assert_true(llabs(t3d_linfn_eval(&s.a, x, y, 16) - lround(want_a)) <= 1);
	assert_true(llabs(t3d_linfn_eval(&s.r, x, y, 16) - lround(want_a)) <= 1);
	/* green 100 premultiplied: 100 * alpha / 255 */
	assert_true(llabs(t3d_linfn_eval(&s.g, x, y, 16) -
			  lround(100 * want_a / 255)) <= 1);
	/* at the opaque vertex the colour is unchanged */
	assert_true(llabs(t3d_linfn_eval(&s.g, 10, 10, 16) - 100) <= 1);
	assert_true(llabs(t3d_linfn_eval(&s.a, 10, 10, 16) - 255) <= 1);
}

static void test_line_setup(void **state)
{
	t3d_vport vp = vp640();
	t3d_svert a = sv(10.3, 20.4, 0, 0, 100, 255);
	t3d_svert b = sv(639.4, 20.4, 65536.0 * 1000, 255, 100, 0);
	tb_line_seg s;

	(void)state;
	t3d_setup_line(&vp, &a, &b, 2.5, &s);
	/* endpoints round to the centres (10, 20) and (639, 20); the box is
	 * grown by ceil(2.5) = 3 and cut at the window's last column */
	assert_int_equal(s.x, 7);
	assert_int_equal(s.y, 17);
	assert_int_equal(s.x + s.w, 640);
	assert_int_equal(s.h, 7);
	/* d is the distance to the centre line, p0 the distance along */
	assert_int_equal(t3d_linfn_eval(&s.d, 100, 23, 16), 3);
	assert_int_equal(t3d_linfn_eval(&s.p0, 100, 23, 16), 90);
	int64_t r = t3d_linfn_eval(&s.r, 10 + 629 / 2, 20, 16);
	assert_true(llabs(r - 127) <= 1);
}

/* An outline edge (§4.2, Figure 11) of the square (100, 100) .. (200,
 * 160), counter-clockwise as seen: the top edge from (200, 100) to (100,
 * 100), its neighbours the right and left edges. d and the adjacent
 * edges' functions are distances positive inside; the box reaches the
 * points outside both corners where both edges are 'grow' away. */
static void test_outline_setup(void **state)
{
	t3d_vport vp = vp640();
	t3d_svert o = sv(200, 160, 0, 0, 0, 0), p = sv(200, 100, 0, 0, 0, 0);
	t3d_svert q = sv(100, 100, 0, 0, 0, 0), r = sv(100, 160, 0, 0, 0, 0);
	tb_line_seg s;

	(void)state;
	t3d_setup_outline(&vp, &o, &p, &q, &r, 2, &s);
	assert_int_equal(t3d_linfn_eval(&s.d, 150, 103, 16), 3);
	assert_int_equal(t3d_linfn_eval(&s.d, 150, 97, 16), -3);
	/* p0 the right edge (x = 200), p1 the left (x = 100), both inside */
	assert_int_equal(t3d_linfn_eval(&s.p0, 190, 120, 16), 10);
	assert_int_equal(t3d_linfn_eval(&s.p1, 130, 120, 16), 30);
	assert_int_equal(t3d_linfn_eval(&s.p1, 98, 120, 16), -2);
	/* right angles: the corner points (202, 98) and (98, 98) */
	assert_int_equal(s.x, 98);
	assert_int_equal(s.y, 98);
	assert_true(s.x + s.w - 1 >= 202);
	assert_true(s.y + s.h - 1 >= 102);
	/* an acute corner reaches further: the top edge b -> a of the
	 * triangle a, c, b with 30 degrees at b = (300, 100) */
	t3d_svert a = sv(100, 100, 0, 0, 0, 0), b = sv(300, 100, 0, 0, 0, 0);
	t3d_svert c = sv(300 - 200 * cos(M_PI / 6), 100 + 200 * sin(M_PI / 6),
			 0, 0, 0, 0);
	t3d_setup_outline(&vp, &c, &b, &a, &c, 2, &s);
	assert_int_equal(t3d_linfn_eval(&s.d, 200, 104, 16), 4);
	/* grow / sin(15 degrees) = 7.7 pixels past the vertex along the
	 * bisector, 7.5 of them in x */
	assert_true(s.x + s.w - 1 >= 307);
	/* sharper than 29 degrees: the corner ends in the edge's
	 * perpendicular through b (a line's square cap), no further */
	t3d_svert c2 = sv(100, 120, 0, 0, 0, 0);
	t3d_setup_outline(&vp, &c2, &b, &a, &c2, 2, &s);
	assert_int_equal(t3d_linfn_eval(&s.p0, 297, 100, 16), 3);
	assert_int_equal(t3d_linfn_eval(&s.p0, 302, 100, 16), -2);
	assert_int_equal(s.x + s.w - 1, 302);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_project),
		cmocka_unit_test(test_edge_matches_tb),
		cmocka_unit_test(test_edge_signs_random),
		cmocka_unit_test(test_top_left_rule),
		cmocka_unit_test(test_interpolation),
		cmocka_unit_test(test_quads),
		cmocka_unit_test(test_texture_perspective),
		cmocka_unit_test(test_alpha),
		cmocka_unit_test(test_line_setup),
		cmocka_unit_test(test_outline_setup),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

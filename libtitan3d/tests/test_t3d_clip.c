/*
 * t3d_clip.c (§5 clip test and clipping) against hand-computed crossings:
 * a triangle poking through each of the six planes of the view volume
 * loses its tip and gains the two points where its edges cross the plane
 * (with the colours interpolated there), triangles inside or wholly
 * outside pass or vanish, and a segment is cut at the planes.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>
#include <cmocka.h>

#include "t3d_pipe.h"

static t3d_cvert vert(double x, double y, double z, double w, double r)
{
	t3d_cvert v;
	v.clip[0] = x;
	v.clip[1] = y;
	v.clip[2] = z;
	v.clip[3] = w;
	v.rgb[0] = r;
	v.rgb[1] = 1 - r;
	v.rgb[2] = 0.5;
	v.uv[0] = 10 * r;
	v.uv[1] = 0;
	return v;
}

/* axis a, sign s: coordinate a of the point along the plane's normal */
static t3d_cvert on_axis(int a, int s, double along, double across,
			 double r)
{
	double c[3] = { 0, 0, 0 };
	c[a] = s * along;
	c[(a + 1) % 3] = across;
	return vert(c[0], c[1], c[2], 1, r);
}

static bool has_point(const t3d_cvert *v, int n, const t3d_cvert *want)
{
	for (int i = 0; i < n; i++) {
		double d = 0;
		for (int k = 0; k < 4; k++)
			d += fabs(v[i].clip[k] - want->clip[k]);
		for (int k = 0; k < 3; k++)
			d += fabs(v[i].rgb[k] - want->rgb[k]);
		if (d < 1e-9)
			return true;
	}
	return false;
}

static void test_each_plane(void **state)
{
	(void)state;
	for (int plane = 0; plane < 6; plane++) {
		int a = plane / 2, s = plane % 2 ? 1 : -1;
		/* tip at 3 along the plane's outward normal, base at -1,
		 * w = 1: the plane is at 1, so the edges from the base
		 * (colour 0) to the tip (colour 1) cross at half way */
		t3d_cvert in[3] = { on_axis(a, s, -1, -0.5, 0),
				    on_axis(a, s, 3, 0, 1),
				    on_axis(a, s, -1, 0.5, 0) };
		t3d_cvert out[T3D_CLIP_MAX_VERTS];
		int n = t3d_clip_polygon(in, 3, out);

		assert_int_equal(t3d_clip_code(in[1].clip), 1u << plane);
		assert_int_equal(n, 4);
		t3d_cvert c0 = on_axis(a, s, 1, -0.25, 0.5);
		t3d_cvert c1 = on_axis(a, s, 1, 0.25, 0.5);
		assert_true(has_point(out, n, &in[0]));
		assert_true(has_point(out, n, &in[2]));
		assert_true(has_point(out, n, &c0));
		assert_true(has_point(out, n, &c1));
		for (int i = 0; i < n; i++)
			assert_int_equal(t3d_clip_code(out[i].clip) &
					 ~(1u << plane), 0);
	}
}

static void test_inside_outside(void **state)
{
	t3d_cvert in[3] = { vert(-0.5, -0.5, 0, 1, 0), vert(0.5, -0.5, 0, 1, 1),
			    vert(0, 0.5, 0.9, 1, 0) };
	t3d_cvert out[T3D_CLIP_MAX_VERTS];

	(void)state;
	assert_int_equal(t3d_clip_polygon(in, 3, out), 3);
	assert_memory_equal(in, out, sizeof(in));
	/* behind the eye (w < 0 and z beyond) and past the far plane */
	t3d_cvert far[3] = { vert(0, 0, 2, 1, 0), vert(1, 0, 3, 1, 0),
			     vert(0, 1, 5, 1, 0) };
	assert_int_equal(t3d_clip_polygon(far, 3, out), 0);
	/* every vertex outside some plane but not all outside one: kept */
	t3d_cvert big[3] = { vert(-5, -5, 0, 1, 0), vert(5, -5, 0, 1, 0),
			     vert(0, 10, 0, 1, 0) };
	int n = t3d_clip_polygon(big, 3, out);
	assert_true(n >= 4);
	for (int i = 0; i < n; i++)
		assert_int_equal(t3d_clip_code(out[i].clip), 0);
}

static void test_near_plane_perspective(void **state)
{
	/* a triangle crossing z = -w: w differs per vertex, the crossing
	 * lies where w + z = 0 along the edge, at t = 1/3 from the inside
	 * vertex (w + z = 1) to the outside one (w + z = -2) */
	t3d_cvert in[3] = { vert(0, 0, 0, 1, 0), vert(0, 0, -3, 1, 1),
			    vert(0.2, 0, 0, 1, 0) };
	t3d_cvert out[T3D_CLIP_MAX_VERTS];

	(void)state;
	int n = t3d_clip_polygon(in, 3, out);
	assert_int_equal(n, 4);
	t3d_cvert want = vert(0, 0, -1, 1, 1.0 / 3);
	assert_true(has_point(out, n, &want));
}

static void test_line(void **state)
{
	t3d_cvert a = vert(-3, 0, 0, 1, 0), b = vert(1, 0, 0, 1, 1);

	(void)state;
	assert_true(t3d_clip_line(&a, &b));
	assert_true(fabs(a.clip[0] + 1) < 1e-12);
	assert_true(fabs(a.rgb[0] - 0.5) < 1e-12);
	assert_true(fabs(b.clip[0] - 1) < 1e-12);
	t3d_cvert c = vert(2, 0, 0, 1, 0), d = vert(3, 5, 0, 1, 1);
	assert_false(t3d_clip_line(&c, &d));
	/* crosses two planes without entering the volume */
	t3d_cvert e = vert(-3, 0, 0, 1, 0), f = vert(0, 3, 0, 1, 1);
	assert_false(t3d_clip_line(&e, &f));
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_each_plane),
		cmocka_unit_test(test_inside_outside),
		cmocka_unit_test(test_near_plane_perspective),
		cmocka_unit_test(test_line),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

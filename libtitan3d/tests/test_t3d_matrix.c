/*
 * t3d_matrix.c (§5 transformation) against values worked out by hand:
 * rotations of the unit axes, a frustum's corners landing on the NDC cube,
 * a look-at that puts the centre on the -z axis, normals staying
 * perpendicular under non-uniform scaling, and the stack's bounds.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "t3d_pipe.h"

static void apply3(const double m[16], double x, double y, double z,
		   double out[4])
{
	double in[4] = { x, y, z, 1 };
	t3d_mat_apply(m, in, out);
}

#define NEAR(a, b) assert_true(fabs((a) - (b)) < 1e-9)

static void test_rotation_axes(void **state)
{
	double m[16], p[4];

	(void)state;
	assert_true(t3d_mat_rotation(m, 90, 0, 0, 1));
	apply3(m, 1, 0, 0, p); /* x -> y about z */
	NEAR(p[0], 0); NEAR(p[1], 1); NEAR(p[2], 0); NEAR(p[3], 1);
	assert_true(t3d_mat_rotation(m, 90, 1, 0, 0));
	apply3(m, 0, 1, 0, p); /* y -> z about x */
	NEAR(p[0], 0); NEAR(p[1], 0); NEAR(p[2], 1);
	assert_true(t3d_mat_rotation(m, 90, 0, 2, 0)); /* axis length 2 */
	apply3(m, 0, 0, 1, p); /* z -> x about y */
	NEAR(p[0], 1); NEAR(p[1], 0); NEAR(p[2], 0);
	/* 120 degrees about (1,1,1) permutes the axes x -> y -> z */
	assert_true(t3d_mat_rotation(m, 120, 1, 1, 1));
	apply3(m, 1, 0, 0, p);
	NEAR(p[0], 0); NEAR(p[1], 1); NEAR(p[2], 0);
	assert_false(t3d_mat_rotation(m, 30, 0, 0, 0));
}

static void test_compose(void **state)
{
	double t[16], s[16], r[16], m[16], p[4];

	(void)state;
	/* T * R * S applied to (1, 0, 0): scale to (2,0,0), rotate about z
	 * by 90 to (0,2,0), translate by (1,2,3) to (1,4,3) */
	t3d_mat_translation(t, 1, 2, 3);
	t3d_mat_rotation(r, 90, 0, 0, 1);
	t3d_mat_scaling(s, 2, 5, 7);
	t3d_mat_mul(m, t, r);
	t3d_mat_mul(m, m, s);
	apply3(m, 1, 0, 0, p);
	NEAR(p[0], 1); NEAR(p[1], 4); NEAR(p[2], 3);
	apply3(m, 0, 1, 0, p); /* (0,5,0) -> (-5,0,0) -> (-4,2,3) */
	NEAR(p[0], -4); NEAR(p[1], 2); NEAR(p[2], 3);
}

static void test_perspective_corners(void **state)
{
	double m[16], p[4];
	double n = 2, f = 10, fovy = 90, aspect = 2;

	(void)state;
	assert_true(t3d_mat_perspective(m, fovy, aspect, n, f));
	/* tan(45) = 1: the near plane's top is y = n, its right x = 2n */
	apply3(m, 2 * n, n, -n, p);
	NEAR(p[0] / p[3], 1); NEAR(p[1] / p[3], 1); NEAR(p[2] / p[3], -1);
	NEAR(p[3], n);
	apply3(m, -2 * f, -f, -f, p);
	NEAR(p[0] / p[3], -1); NEAR(p[1] / p[3], -1); NEAR(p[2] / p[3], 1);
	/* z = -4 is not a quarter of the way in NDC:
	 * zn = (f + n) / (f - n) - 2 f n / ((f - n) * 4) = 1.5 - 1.25 */
	apply3(m, 0, 0, -4, p);
	NEAR(p[2] / p[3], 0.25);
	assert_false(t3d_mat_perspective(m, 0, 1, 1, 2));
	assert_false(t3d_mat_perspective(m, 60, 1, 2, 1));
}

static void test_ortho(void **state)
{
	double m[16], p[4];

	(void)state;
	assert_true(t3d_mat_ortho(m, 0, 10, 0, 20, 1, 3));
	apply3(m, 10, 0, -3, p);
	NEAR(p[0], 1); NEAR(p[1], -1); NEAR(p[2], 1); NEAR(p[3], 1);
	apply3(m, 5, 10, -2, p);
	NEAR(p[0], 0); NEAR(p[1], 0); NEAR(p[2], 0);
}

static void test_look_at(void **state)
{
	double m[16], p[4];
	double eye[3] = { 5, 0, 0 }, c[3] = { 0, 0, 0 }, up[3] = { 0, 1, 0 };

	(void)state;
	assert_true(t3d_mat_look_at(m, eye, c, up));
	apply3(m, 0, 0, 0, p); /* the centre, 5 in front */
	NEAR(p[0], 0); NEAR(p[1], 0); NEAR(p[2], -5);
	apply3(m, 0, 1, 0, p); /* up stays up */
	NEAR(p[0], 0); NEAR(p[1], 1); NEAR(p[2], -5);
	/* looking down -x with y up, the right is forward x up = -z */
	apply3(m, 0, 0, 1, p);
	NEAR(p[0], -1); NEAR(p[1], 0); NEAR(p[2], -5);
	double same[3] = { 5, 0, 0 };
	assert_false(t3d_mat_look_at(m, eye, same, up));
}

static void test_normal_matrix(void **state)
{
	double m[16], n[9], r[16];

	(void)state;
	/* the plane x + y = 1 has normal (1, 1, 0) and tangent (1, -1, 0);
	 * after scaling by (2, 1, 1) and a rotation the transformed normal
	 * must stay perpendicular to the transformed tangent */
	t3d_mat_scaling(m, 2, 1, 1);
	t3d_mat_rotation(r, 33, 1, 2, 3);
	t3d_mat_mul(m, r, m);
	assert_true(t3d_mat_normal_matrix(m, n));
	double t4[4] = { 1, -1, 0, 0 }, tt[4];
	t3d_mat_apply(m, t4, tt);
	double nn[3];
	for (int i = 0; i < 3; i++)
		nn[i] = n[i * 3] * 1 + n[i * 3 + 1] * 1 + n[i * 3 + 2] * 0;
	NEAR(nn[0] * tt[0] + nn[1] * tt[1] + nn[2] * tt[2], 0);
	assert_true(fabs(nn[0]) + fabs(nn[1]) + fabs(nn[2]) > 0.1);
	t3d_mat_scaling(m, 1, 0, 1);
	assert_false(t3d_mat_normal_matrix(m, n));
}

static void test_stack(void **state)
{
	t3d_mstack s;
	double t[16];

	(void)state;
	t3d_mstack_init(&s);
	assert_false(t3d_mstack_pop(&s));
	t3d_mat_translation(t, 1, 0, 0);
	t3d_mat_mul(t3d_mstack_top(&s), t3d_mstack_top(&s), t);
	assert_true(t3d_mstack_push(&s));
	t3d_mat_mul(t3d_mstack_top(&s), t3d_mstack_top(&s), t);
	assert_true(fabs(t3d_mstack_top(&s)[12] - 2) < 1e-12);
	assert_true(t3d_mstack_pop(&s));
	assert_true(fabs(t3d_mstack_top(&s)[12] - 1) < 1e-12);
	int pushes = 0;
	while (t3d_mstack_push(&s))
		pushes++;
	assert_int_equal(pushes, T3D_STACK_DEPTH - 1);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_rotation_axes),
		cmocka_unit_test(test_compose),
		cmocka_unit_test(test_perspective_corners),
		cmocka_unit_test(test_ortho),
		cmocka_unit_test(test_look_at),
		cmocka_unit_test(test_normal_matrix),
		cmocka_unit_test(test_stack),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

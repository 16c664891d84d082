/*
 * t3d_light.c (§5 shading) against the lighting equation worked by hand:
 * ambient only, Lambert's cosine for a directional light, the Blinn
 * half-vector highlight, a point light's distance attenuation, two-sided
 * normals and clamping.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "t3d_pipe.h"

#define NEAR(a, b) assert_true(fabs((a) - (b)) < 1e-9)

static void setup(t3d_light_model *l, t3d_surface *m)
{
	t3d_lighting_init(l, m);
	for (int k = 0; k < 3; k++) {
		l->ambient[k] = 0.25;
		m->ambient[k] = 0.4;
		m->diffuse[k] = 0.5;
		m->specular[k] = 0;
	}
}

static void test_ambient_only(void **state)
{
	t3d_light_model l;
	t3d_surface m;
	double p[3] = { 0, 0, -5 }, n[3] = { 0, 0, 1 }, c[3];

	(void)state;
	setup(&l, &m);
	m.emission[1] = 0.3;
	t3d_light_vertex(&l, &m, p, n, c);
	NEAR(c[0], 0.1);
	NEAR(c[1], 0.4);
	NEAR(c[2], 0.1);
}

static void test_lambert(void **state)
{
	t3d_light_model l;
	t3d_surface m;
	double p[3] = { 0, 0, -5 }, c[3];

	(void)state;
	setup(&l, &m);
	l.light[0].on = true;
	l.light[0].diffuse[0] = 1;
	l.light[0].diffuse[1] = 0.5;
	l.light[0].diffuse[2] = 0;
	/* light from straight ahead, normal tilted 60 degrees: cos = 1/2 */
	l.light[0].pos[0] = 0;
	l.light[0].pos[1] = 0;
	l.light[0].pos[2] = 3; /* need not be unit length */
	double n[3] = { sin(M_PI / 3), 0, cos(M_PI / 3) };
	t3d_light_vertex(&l, &m, p, n, c);
	NEAR(c[0], 0.1 + 0.5 * 1 * 0.5);
	NEAR(c[1], 0.1 + 0.5 * 0.5 * 0.5);
	NEAR(c[2], 0.1);
	/* a normal facing away from the light gets no diffuse term: with
	 * two-sided lighting off it is not flipped */
	l.two_side = false;
	double back[3] = { 0, 0, -1 };
	t3d_light_vertex(&l, &m, p, back, c);
	NEAR(c[0], 0.1);
}

static void test_specular(void **state)
{
	t3d_light_model l;
	t3d_surface m;
	double p[3] = { 0, 0, -5 }, c[3];

	(void)state;
	setup(&l, &m);
	m.specular[0] = m.specular[1] = m.specular[2] = 0.5;
	m.shininess = 8;
	for (int k = 0; k < 3; k++)
		m.ambient[k] = m.diffuse[k] = 0;
	l.light[0].on = true;
	/* light along +x+z at 45 degrees, eye straight ahead: the half
	 * vector is 22.5 degrees from the eye; with the normal along it the
	 * highlight is full, with the normal along the eye cos(22.5)^8 */
	l.light[0].pos[0] = 1;
	l.light[0].pos[2] = 1;
	double h[3] = { sin(M_PI / 8), 0, cos(M_PI / 8) };
	t3d_light_vertex(&l, &m, p, h, c);
	NEAR(c[0], 0.5); /* (N.H)^8 = 1, no diffuse */
	double n[3] = { 0, 0, 1 };
	t3d_light_vertex(&l, &m, p, n, c);
	NEAR(c[0], 0.5 * pow(cos(M_PI / 8), 8));
	/* a light behind the surface gives no highlight either */
	l.light[0].pos[2] = -1;
	l.two_side = false;
	t3d_light_vertex(&l, &m, p, n, c);
	NEAR(c[0], 0);
}

static void test_point_attenuation(void **state)
{
	t3d_light_model l;
	t3d_surface m;
	double p[3] = { 0, 0, -5 }, n[3] = { 0, 1, 0 }, c[3];

	(void)state;
	setup(&l, &m);
	for (int k = 0; k < 3; k++)
		m.ambient[k] = 0;
	l.light[0].on = true;
	l.light[0].point = true;
	/* 2 above the vertex, straight along its normal: N.L = 1,
	 * attenuation 1 / (1 + 0.5 * 2 + 0.25 * 4) = 1/3 */
	l.light[0].pos[0] = 0;
	l.light[0].pos[1] = 2;
	l.light[0].pos[2] = -5;
	l.light[0].atten[0] = 1;
	l.light[0].atten[1] = 0.5;
	l.light[0].atten[2] = 0.25;
	t3d_light_vertex(&l, &m, p, n, c);
	NEAR(c[0], 0.5 / 3);
	/* from the side at 45 degrees and distance 2 sqrt 2 */
	l.light[0].pos[0] = 2;
	double d = 2 * sqrt(2.0);
	t3d_light_vertex(&l, &m, p, n, c);
	NEAR(c[1], 0.5 * cos(M_PI / 4) / (1 + 0.5 * d + 0.25 * d * d));
}

static void test_two_side_and_clamp(void **state)
{
	t3d_light_model l;
	t3d_surface m;
	double p[3] = { 0, 0, -5 }, c[3];

	(void)state;
	setup(&l, &m);
	l.light[0].on = true;
	l.light[1].on = true;
	/* the normal faces away from the viewer: two-sided flips it, so the
	 * light from the viewer's side lights it fully */
	double n[3] = { 0, 0, -1 };
	l.two_side = true;
	t3d_light_vertex(&l, &m, p, n, c);
	/* 0.1 + 0.5 + 0.5, clamped */
	NEAR(c[0], 1);
	l.light[1].on = false;
	t3d_light_vertex(&l, &m, p, n, c);
	NEAR(c[0], 0.6);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_ambient_only),
		cmocka_unit_test(test_lambert),
		cmocka_unit_test(test_specular),
		cmocka_unit_test(test_point_attenuation),
		cmocka_unit_test(test_two_side_and_clamp),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

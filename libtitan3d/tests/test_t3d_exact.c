/*
 * The fast paths of the per-vertex and per-triangle stages (the skipped
 * highlight, the cached light directions, the sign test that spares the
 * eye vector's normalisation, the inline llround, the SSE2 projection and
 * colour/depth fits) against the straightforward code they replaced, kept
 * here as the reference: the same inputs must give the same bits, on
 * random inputs and on the edges (halves, -0, NaN, degenerate triangles,
 * capped gradients, normals at right angles to the eye vector).
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "t3d_pipe.h"

/* ---- the reference: the stages as they were ---- */

static double ref_dot3(const double a[3], const double b[3])
{
	return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static bool ref_unit3(double v[3])
{
	double len = sqrt(ref_dot3(v, v));

	if (!(len > 0))
		return false;
	for (int k = 0; k < 3; k++)
		v[k] /= len;
	return true;
}

static double ref_clamp01(double v)
{
	return v < 0 ? 0 : v > 1 ? 1 : v;
}

static void ref_light_vertex(const t3d_light_model *l, const t3d_surface *m,
			     const double p[3], const double n_in[3],
			     double rgb[3])
{
	double n[3] = { n_in[0], n_in[1], n_in[2] };
	double v[3] = { -p[0], -p[1], -p[2] };
	double c[3];

	for (int k = 0; k < 3; k++)
		c[k] = m->emission[k] + l->ambient[k] * m->ambient[k];
	if (!ref_unit3(n)) {
		for (int k = 0; k < 3; k++)
			rgb[k] = ref_clamp01(c[k]);
		return;
	}
	if (!ref_unit3(v)) {
		v[0] = v[1] = 0;
		v[2] = 1;
	}
	if (l->two_side && ref_dot3(n, v) < 0)
		for (int k = 0; k < 3; k++)
			n[k] = -n[k];
	for (int i = 0; i < T3D_MAX_LIGHTS; i++) {
		const t3d_lightsrc *s = &l->light[i];
		double L[3], att = 1;

		if (!s->on)
			continue;
		if (s->point) {
			for (int k = 0; k < 3; k++)
				L[k] = s->pos[k] - p[k];
			double d = sqrt(ref_dot3(L, L));
			double q = s->atten[0] + s->atten[1] * d +
				   s->atten[2] * d * d;
			att = q > 0 ? 1 / q : 1;
		} else {
			memcpy(L, s->pos, sizeof(L));
		}
		if (!ref_unit3(L))
			continue;
		double nl = ref_dot3(n, L);
		if (nl <= 0)
			continue;
		double h[3] = { L[0] + v[0], L[1] + v[1], L[2] + v[2] };
		double spec = 0;
		if (ref_unit3(h)) {
			double nh = ref_dot3(n, h);
			spec = nh > 0 ? pow(nh, m->shininess) : 0;
		}
		for (int k = 0; k < 3; k++)
			c[k] += att * (m->diffuse[k] * s->diffuse[k] * nl +
				       m->specular[k] * s->specular[k] * spec);
	}
	for (int k = 0; k < 3; k++)
		rgb[k] = ref_clamp01(c[k]);
}

static void ref_project(const t3d_vport *vp, const t3d_cvert *c,
			t3d_svert *s)
{
	double w = c->clip[3] > 1e-300 ? c->clip[3] : 1e-300;
	double xn = c->clip[0] / w, yn = c->clip[1] / w, zn = c->clip[2] / w;
	double xw = vp->x + (xn + 1) * vp->w / 2 - 0.5;
	double yw = vp->y + (1 - yn) * vp->h / 2 - 0.5;
	double zw = (zn + 1) / 2 * T3D_Z_MAX;
	double lim = 1 << 20;

	xw = xw < -lim ? -lim : xw > lim ? lim : xw;
	yw = yw < -lim ? -lim : yw > lim ? lim : yw;
	s->x = (int32_t)lround(xw * T3D_SUBPIXEL);
	s->y = (int32_t)lround(yw * T3D_SUBPIXEL);
	s->z = zw < 0 ? 0 : zw > T3D_Z_MAX ? T3D_Z_MAX : zw;
	for (int k = 0; k < 3; k++) {
		double v = c->rgb[k];
		s->rgb[k] = 255.0 * (v < 0 ? 0 : v > 1 ? 1 : v);
	}
	s->w = w;
	s->uv[0] = c->uv[0];
	s->uv[1] = c->uv[1];
	s->alpha = 255.0 * (c->alpha < 0 ? 0 : c->alpha > 1 ? 1 : c->alpha);
}

static int64_t ref_cap(double v)
{
	if (v > 281474976710656.0)
		v = 281474976710656.0;
	if (v < -281474976710656.0)
		v = -281474976710656.0;
	return llround(v);
}

static tb_linfn ref_linear_function(const t3d_svert *v0, const t3d_svert *v1,
				    const t3d_svert *v2, const double val[3],
				    double scale)
{
	const double s = 1.0 / T3D_SUBPIXEL;
	double x0 = v0->x * s, y0 = v0->y * s;
	double x10 = (v1->x - v0->x) * s, y10 = (v1->y - v0->y) * s;
	double x20 = (v2->x - v0->x) * s, y20 = (v2->y - v0->y) * s;
	double f0 = val[0] * scale, f10 = (val[1] - val[0]) * scale;
	double f20 = (val[2] - val[0]) * scale;
	double det = x10 * y20 - x20 * y10;
	tb_linfn f = { 0, 0, llround(f0) };

	if (det == 0)
		return f;
	f.a = ref_cap((f10 * y20 - f20 * y10) / det);
	f.b = ref_cap((x10 * f20 - x20 * f10) / det);
	f.c = llround(f0 - (double)f.a * x0 - (double)f.b * y0);
	return f;
}

/* ---- inputs ---- */

static uint64_t rng = 0x9e3779b97f4a7c15u;

static double uni(void) /* [0, 1) */
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return (double)(rng >> 11) * 0x1p-53;
}

static double between(double a, double b)
{
	return a + (b - a) * uni();
}

/* a value near a half of 1/scale, or one of the awkward ones */
static double awkward(double scale)
{
	static const double odd[] = {
		0.5, -0.5, 1.5, -1.5, 2.5, -2.5, 0.49999999999999994,
		-0.49999999999999994, 0.0, -0.0, 4503599627370495.5,
		-4503599627370495.5, 2251799813685247.5, 4503599627370496.0,
		1e300, -1e300,
	};
	if (uni() < 0.3)
		return odd[(int)(uni() * (sizeof(odd) / sizeof(odd[0])))] /
		       scale;
	double k = floor(between(-70000, 70000));
	return (k + (uni() < 0.5 ? 0.5 : between(-1, 1))) / scale;
}

static bool same(const void *a, const void *b, size_t n)
{
	return memcmp(a, b, n) == 0;
}

/* ---- the tests ---- */

static void random_lights(t3d_light_model *l, t3d_surface *m)
{
	t3d_lighting_init(l, m);
	l->two_side = uni() < 0.7;
	for (int k = 0; k < 3; k++) {
		l->ambient[k] = between(0, 0.3);
		m->ambient[k] = between(0, 1);
		m->diffuse[k] = between(0, 1);
		m->emission[k] = uni() < 0.2 ? between(0, 0.2) : 0;
	}
	/* zero, -0, and non-zero highlights */
	int spec = (int)(uni() * 4);
	for (int k = 0; k < 3; k++)
		m->specular[k] = spec == 0 ? 0 : spec == 1 ? -0.0 :
				 spec == 2 && k == 1 ? 0 : between(0, 1);
	m->shininess = uni() < 0.5 ? floor(between(0, 129)) : between(0, 128);
	if (uni() < 0.05) /* outside t3d_material's range: pow may give inf */
		m->shininess = uni() < 0.5 ? NAN : -1e300;
	int nl = 1 + (int)(uni() * 3);
	for (int i = 0; i < nl; i++) {
		int j = (int)(uni() * T3D_MAX_LIGHTS);
		t3d_lightsrc *s = &l->light[j];
		s->on = true;
		s->point = uni() < 0.3;
		for (int k = 0; k < 3; k++) {
			s->pos[k] = between(-3, 3);
			s->diffuse[k] = between(0, 1);
			s->specular[k] = uni() < 0.5 ? 0 : between(0, 1);
		}
		if (uni() < 0.1)
			s->pos[0] = s->pos[1] = s->pos[2] = 0; /* no direction */
		s->atten[1] = between(0, 0.2);
		s->atten[2] = between(0, 0.05);
	}
}

static void random_vertex(double p[3], double n[3])
{
	for (int k = 0; k < 3; k++) {
		p[k] = between(-4, 4);
		n[k] = between(-1, 1);
	}
	p[2] -= 6;
	double r = uni();
	if (r < 0.25) {
		/* at right angles to the eye vector, give or take a few ulp:
		 * where the sign of n . v is decided by rounding */
		double t[3] = { 0.3, -0.7, 0.2 };
		double c[3] = { p[1] * t[2] - p[2] * t[1],
				p[2] * t[0] - p[0] * t[2],
				p[0] * t[1] - p[1] * t[0] };
		for (int k = 0; k < 3; k++)
			n[k] = c[k] * (1 + between(-1e-15, 1e-15));
	} else if (r < 0.35) {
		n[0] = n[1] = 0;
		n[2] = 1; /* unit already */
	} else if (r < 0.4) {
		p[0] = p[1] = p[2] = 0; /* at the eye */
	} else if (r < 0.45) {
		n[0] = n[1] = n[2] = 0;
	} else if (r < 0.5) {
		for (int k = 0; k < 3; k++)
			p[k] *= 1e-200; /* tiny distances */
	} else if (r < 0.52) {
		n[1] = NAN;
	}
}

static void test_light(void **state)
{
	(void)state;
	t3d_light_cache cache;
	memset(&cache, 0, sizeof(cache));
	for (int trial = 0; trial < 20000; trial++) {
		t3d_light_model l;
		t3d_surface m;
		random_lights(&l, &m);
		for (int v = 0; v < 8; v++) {
			double p[3], n[3], want[3], got[3], cached[3];
			random_vertex(p, n);
			ref_light_vertex(&l, &m, p, n, want);
			t3d_light_vertex(&l, &m, p, n, got);
			/* one cache across all the models: stale entries
			 * must be noticed */
			t3d_light_vertex_cached(&l, &m, &cache, p, n, cached);
			if (!same(want, got, sizeof(want)) ||
			    !same(want, cached, sizeof(want)))
				fail_msg("trial %d: %a %a %a, got %a %a %a, "
					 "cached %a %a %a", trial, want[0],
					 want[1], want[2], got[0], got[1],
					 got[2], cached[0], cached[1],
					 cached[2]);
		}
	}
}

static void test_project(void **state)
{
	(void)state;
	t3d_vport vp = { 3, 5, 640, 480, 646, 490 };
	for (int trial = 0; trial < 200000; trial++) {
		t3d_cvert c;
		double w = uni() < 0.05 ? (uni() < 0.5 ? 0 : -1) : between(0.5, 20);
		c.clip[3] = w;
		/* x, y landing on (or next to) a half of a subpixel */
		double xw = awkward(T3D_SUBPIXEL) * (uni() < 0.9 ? 0.01 : 1);
		double yw = awkward(T3D_SUBPIXEL) * (uni() < 0.9 ? 0.01 : 1);
		c.clip[0] = ((xw + 0.5 - vp.x) * 2 / vp.w - 1) * w;
		c.clip[1] = (1 - (yw + 0.5 - vp.y) * 2 / vp.h) * w;
		c.clip[2] = between(-1.2, 1.2) * w;
		if (uni() < 0.02)
			c.clip[(int)(uni() * 3)] = uni() < 0.5 ? NAN : INFINITY;
		for (int k = 0; k < 3; k++)
			c.rgb[k] = uni() < 0.1 ? (uni() < 0.5 ? -0.0 : NAN) :
							between(-0.2, 1.2);
		c.uv[0] = uni();
		c.uv[1] = uni();
		c.alpha = between(-0.2, 1.2);
		t3d_svert want, got;
		memset(&want, 0, sizeof(want));
		memset(&got, 0, sizeof(got));
		ref_project(&vp, &c, &want);
		t3d_project(&vp, &c, &got);
		if (!same(&want, &got, sizeof(want)))
			fail_msg("trial %d: x %d %d y %d %d", trial, want.x,
				 got.x, want.y, got.y);
	}
}

static t3d_svert random_svert(void)
{
	t3d_svert v;
	memset(&v, 0, sizeof(v));
	double span = uni() < 0.8 ? 40 : uni() < 0.5 ? 1 : 20000;
	v.x = (int32_t)between(100 * T3D_SUBPIXEL, (100 + span) * T3D_SUBPIXEL);
	v.y = (int32_t)between(100 * T3D_SUBPIXEL, (100 + span) * T3D_SUBPIXEL);
	v.z = uni() < 0.1 ? awkward(65536) + 1e9 : between(0, T3D_Z_MAX);
	for (int k = 0; k < 3; k++)
		v.rgb[k] = uni() < 0.3 ? awkward(65536) : between(0, 255);
	v.w = between(0.5, 10);
	v.uv[0] = between(0, 256);
	v.uv[1] = between(0, 256);
	v.alpha = between(0, 255);
	return v;
}

static void test_functions(void **state)
{
	(void)state;
	t3d_vport vp = { 0, 0, 1280, 1024, 1280, 1024 };
	for (int trial = 0; trial < 100000; trial++) {
		t3d_svert v[3] = { random_svert(), random_svert(),
				   random_svert() };
		double r = uni();
		if (r < 0.05) {
			v[2].x = v[1].x; /* degenerate or nearly */
			v[2].y = v[1].y + (uni() < 0.5);
		} else if (r < 0.1) {
			/* edge-on: a huge depth gradient, capped */
			v[1].x = v[0].x + 1;
			v[1].y = v[0].y;
			v[2].x = v[0].x;
			v[2].y = v[0].y + 1;
			v[1].z = v[0].z + 1e16;
		} else if (r < 0.15) {
			/* flat colours: the constant term alone, rounded */
			for (int k = 0; k < 3; k++)
				v[1].rgb[k] = v[2].rgb[k] = v[0].rgb[k];
			v[1].z = v[2].z = v[0].z;
		}
		double val[3][4];
		for (int i = 0; i < 3; i++) {
			val[0][i] = v[i].rgb[0];
			val[1][i] = v[i].rgb[1];
			val[2][i] = v[i].rgb[2];
		}
		for (int k = 0; k < 3; k++) {
			double sc = uni() < 0.5 ? 65536 : 1;
			tb_linfn a = ref_linear_function(&v[0], &v[1], &v[2],
							 val[k], sc);
			tb_linfn b = t3d_linear_function(&v[0], &v[1], &v[2],
							 val[k], sc);
			if (!same(&a, &b, sizeof(a)))
				fail_msg("trial %d: linear function", trial);
		}
		t3d_poly_setup s;
		memset(&s, 0, sizeof(s));
		if (!t3d_setup_triangle(&vp, v, &s))
			continue;
		tb_linfn want[4];
		double z[3] = { v[0].z, v[1].z, v[2].z };
		for (int k = 0; k < 3; k++) {
			want[k] = ref_linear_function(&v[0], &v[1], &v[2],
						      val[k], 65536);
			want[k].c += 1 << 15;
		}
		want[3] = ref_linear_function(&v[0], &v[1], &v[2], z, 65536);
		tb_linfn got[4] = { s.r, s.g, s.b, s.z };
		if (!same(want, got, sizeof(want)))
			fail_msg("trial %d: triangle's colour or depth", trial);
		/* alpha and premultiplied colours */
		t3d_setup_alpha(v, &s);
		double al[3] = { v[0].alpha, v[1].alpha, v[2].alpha };
		tb_linfn wa = ref_linear_function(&v[0], &v[1], &v[2], al,
						  65536);
		wa.c += 1 << 15;
		if (!same(&wa, &s.a, sizeof(wa)))
			fail_msg("trial %d: alpha", trial);
		for (int k = 0; k < 3; k++) {
			double pm[3];
			for (int i = 0; i < 3; i++)
				pm[i] = v[i].rgb[k] * v[i].alpha / 255.0;
			tb_linfn w = ref_linear_function(&v[0], &v[1], &v[2],
							 pm, 65536);
			w.c += 1 << 15;
			tb_linfn *c[3] = { &s.r, &s.g, &s.b };
			if (!same(&w, c[k], sizeof(w)))
				fail_msg("trial %d: premultiplied", trial);
		}
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_light),
		cmocka_unit_test(test_project),
		cmocka_unit_test(test_functions),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

/*
 * Shading at the vertices (§5, "shading (single directional light,
 * diffused only)" in Table 1's pipeline; the issue asks for diffuse and
 * specular from directional and point lights): the per-vertex colour the
 * board then interpolates linearly across a polygon (§2.1, the linear
 * colour functions). The model is Blinn-Phong in eye space with a local
 * viewer at the eye, the OpenGL 1.x fixed-function equation without spot
 * lights or separate specular colour:
 *   c = e + a_scene * m_a + sum_i att_i (m_d l_d (N.L) + m_s l_s (N.H)^s)
 * clamped to 0..1 per channel.
 */
#include <math.h>
#include <string.h>

#include "t3d_pipe.h"

void t3d_lighting_init(t3d_light_model *l, t3d_surface *m)
{
	memset(l, 0, sizeof(*l));
	for (int i = 0; i < T3D_MAX_LIGHTS; i++) {
		l->light[i].pos[2] = 1; /* towards the viewer */
		l->light[i].atten[0] = 1;
		for (int k = 0; k < 3; k++)
			l->light[i].diffuse[k] = l->light[i].specular[k] = 1;
	}
	for (int k = 0; k < 3; k++)
		l->ambient[k] = 0.2;
	l->two_side = true;
	memset(m, 0, sizeof(*m));
	for (int k = 0; k < 3; k++) {
		m->ambient[k] = 0.2;
		m->diffuse[k] = 0.8;
	}
	m->shininess = 0;
}

static double dot3(const double a[3], const double b[3])
{
	return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static bool unit3(double v[3])
{
	double len = sqrt(dot3(v, v));

	if (!(len > 0))
		return false;
	for (int k = 0; k < 3; k++)
		v[k] /= len;
	return true;
}

static double clamp01(double v)
{
	return v < 0 ? 0 : v > 1 ? 1 : v;
}

void t3d_light_vertex(const t3d_light_model *l, const t3d_surface *m,
		      const double p[3], const double n_in[3], double rgb[3])
{
	double n[3] = { n_in[0], n_in[1], n_in[2] };
	double v[3] = { -p[0], -p[1], -p[2] }; /* to the eye */
	double c[3];

	for (int k = 0; k < 3; k++)
		c[k] = m->emission[k] + l->ambient[k] * m->ambient[k];
	if (!unit3(n)) {
		for (int k = 0; k < 3; k++)
			rgb[k] = clamp01(c[k]);
		return;
	}
	if (!unit3(v)) {
		v[0] = v[1] = 0;
		v[2] = 1;
	}
	if (l->two_side && dot3(n, v) < 0)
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
			double d = sqrt(dot3(L, L));
			double q = s->atten[0] + s->atten[1] * d +
				   s->atten[2] * d * d;
			att = q > 0 ? 1 / q : 1;
		} else {
			memcpy(L, s->pos, sizeof(L));
		}
		if (!unit3(L))
			continue;
		double nl = dot3(n, L);
		if (nl <= 0)
			continue;
		double h[3] = { L[0] + v[0], L[1] + v[1], L[2] + v[2] };
		double spec = 0;
		if (unit3(h)) {
			double nh = dot3(n, h);
			spec = nh > 0 ? pow(nh, m->shininess) : 0;
		}
		for (int k = 0; k < 3; k++)
			c[k] += att * (m->diffuse[k] * s->diffuse[k] * nl +
				       m->specular[k] * s->specular[k] * spec);
	}
	for (int k = 0; k < 3; k++)
		rgb[k] = clamp01(c[k]);
}

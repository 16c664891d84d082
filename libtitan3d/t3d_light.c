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

static inline double dot3(const double a[3], const double b[3])
{
	return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static inline __attribute__((always_inline))
bool unit3(double v[3])
{
	double d = dot3(v, v);

	/* sqrt(1) is 1 and x / 1 is x: a unit vector stays as it is */
	if (d == 1)
		return true;
	double len = sqrt(d);
	if (!(len > 0))
		return false;
	T3D_UNROLL
	for (int k = 0; k < 3; k++)
		v[k] /= len;
	return true;
}

static inline double clamp01(double v)
{
	return v < 0 ? 0 : v > 1 ? 1 : v;
}

/* The sign of n . v, v = q / |q| as unit3 rounds it, for a unit n (the
 * caller's, normalised), when it is certainly the sign of the
 * unnormalised n . q: -1 or +1, else 0 (the caller then normalises).
 * With u = 2^-53 and S = sum |n_k q_k| <= sqrt(3) |n| max |q_k| < 2 qa
 * (qa = sum |q_k|), the rounded n . v times |q| is the exact n . q within
 * 4 u S, the rounded n . q within 3 u S, plus a few 2^-1075 (times |q|)
 * where a quotient or product is subnormal; so |n . q| above 2^-47 qa
 * (more than 32 u S) and above 2^-1000 fixes both signs. The range of q
 * keeps |q|^2 finite and normal (and unit3 from its zero-length case). */
static int certain_sign(const double n[3], const double q[3])
{
	double qa = fabs(q[0]) + fabs(q[1]) + fabs(q[2]);
	if (!(qa > 0x1p-400 && qa < 0x1p500))
		return 0;
	double r = dot3(n, q), ar = fabs(r);
	if (!(ar > 0x1p-47 * qa && ar > 0x1p-1000))
		return 0;
	return r < 0 ? -1 : 1;
}

static void to_eye(const double p[3], double v[3])
{
	v[0] = -p[0];
	v[1] = -p[1];
	v[2] = -p[2];
	if (!unit3(v)) {
		v[0] = v[1] = 0;
		v[2] = 1;
	}
}

void t3d_light_vertex(const t3d_light_model *l, const t3d_surface *m,
		      const double p[3], const double n_in[3], double rgb[3])
{
	t3d_light_vertex_cached(l, m, NULL, p, n_in, rgb);
}

void t3d_light_vertex_cached(const t3d_light_model *l, const t3d_surface *m,
			     t3d_light_cache *cache, const double p[3],
			     const double n_in[3], double rgb[3])
{
	double n[3] = { n_in[0], n_in[1], n_in[2] };
	double v[3]; /* to the eye, unit: made only when a term needs it */
	bool have_v = false;
	double c[3];

	T3D_UNROLL
	for (int k = 0; k < 3; k++)
		c[k] = m->emission[k] + l->ambient[k] * m->ambient[k];
	if (!unit3(n)) {
		T3D_UNROLL
		for (int k = 0; k < 3; k++)
			rgb[k] = clamp01(c[k]);
		return;
	}
	if (l->two_side) {
		double q[3] = { -p[0], -p[1], -p[2] };
		int sign = certain_sign(n, q);
		if (!sign) {
			to_eye(p, v);
			have_v = true;
			sign = dot3(n, v) < 0 ? -1 : 1;
		}
		if (sign < 0)
			T3D_UNROLL
			for (int k = 0; k < 3; k++)
				n[k] = -n[k];
	}
	/* pow(nh, s) for 0 <= s <= 128 and nh <= 1 (plus rounding) is
	 * finite and >= 0, and so is the 0 of a missed highlight: then a
	 * zero m_s l_s times it is that zero itself, and the highlight
	 * (half vector, pow) can be skipped without changing a bit */
	bool spec_finite = m->shininess >= 0 && m->shininess <= 128;
	unsigned on = 0;
	T3D_UNROLL
	for (int i = 0; i < T3D_MAX_LIGHTS; i++)
		on |= (unsigned)l->light[i].on << i;
	for (; on; on &= on - 1) {
		int i = __builtin_ctz(on); /* the lights in order, as before */
		const t3d_lightsrc *s = &l->light[i];
		double L[3], att = 1;
		const double *dir = L;
		if (s->point) {
			T3D_UNROLL
			for (int k = 0; k < 3; k++)
				L[k] = s->pos[k] - p[k];
			double d = sqrt(dot3(L, L));
			double q = s->atten[0] + s->atten[1] * d +
				   s->atten[2] * d * d;
			att = q > 0 ? 1 / q : 1;
			if (!unit3(L))
				continue;
		} else if (cache) {
			/* a directional light's unit vector, made again only
			 * when its position's bytes change */
			if (!cache->state[i] ||
			    memcmp(cache->pos[i], s->pos, sizeof(s->pos))) {
				memcpy(cache->pos[i], s->pos, sizeof(s->pos));
				memcpy(cache->dir[i], s->pos, sizeof(s->pos));
				cache->state[i] = unit3(cache->dir[i]) ? 1 : -1;
			}
			if (cache->state[i] < 0)
				continue;
			dir = cache->dir[i];
		} else {
			memcpy(L, s->pos, sizeof(L));
			if (!unit3(L))
				continue;
		}
		double nl = dot3(n, dir);
		if (nl <= 0)
			continue;
		double ks[3];
		T3D_UNROLL
		for (int k = 0; k < 3; k++)
			ks[k] = m->specular[k] * s->specular[k];
		if (spec_finite && ks[0] == 0 && ks[1] == 0 && ks[2] == 0) {
			T3D_UNROLL
			for (int k = 0; k < 3; k++)
				c[k] += att * (m->diffuse[k] * s->diffuse[k] * nl +
					       ks[k]);
			continue;
		}
		if (!have_v) {
			to_eye(p, v);
			have_v = true;
		}
		double h[3] = { dir[0] + v[0], dir[1] + v[1], dir[2] + v[2] };
		double spec = 0;
		if (unit3(h)) {
			double nh = dot3(n, h);
			spec = nh > 0 ? pow(nh, m->shininess) : 0;
		}
		T3D_UNROLL
		for (int k = 0; k < 3; k++)
			c[k] += att * (m->diffuse[k] * s->diffuse[k] * nl +
				       ks[k] * spec);
	}
	T3D_UNROLL
	for (int k = 0; k < 3; k++)
		rgb[k] = clamp01(c[k]);
}

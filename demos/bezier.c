/*
 * Bicubic Bezier patches evaluated in Bernstein form, with normals from
 * the cross product of the partial derivatives; where that vanishes (the
 * lid's knob and the bottom meet their axis in a point) the normal is
 * taken a little way into the patch. Host-side modelling, before §5's
 * pipeline: the demos send the resulting vertices through libtitan3d.
 */
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>

#include "teapot.h"

static void bernstein(double t, double b[4], double d[4])
{
	double s = 1 - t;

	b[0] = s * s * s;
	b[1] = 3 * t * s * s;
	b[2] = 3 * t * t * s;
	b[3] = t * t * t;
	d[0] = -3 * s * s;
	d[1] = 3 * s * s - 6 * t * s;
	d[2] = 6 * t * s - 3 * t * t;
	d[3] = 3 * t * t;
}

void bezier_eval(const teapot_patch *p, double u, double v, double pos[3],
		 double du[3], double dv[3])
{
	double bu[4], du_[4], bv[4], dv_[4];

	bernstein(u, bu, du_);
	bernstein(v, bv, dv_);
	for (int k = 0; k < 3; k++) {
		pos[k] = du[k] = dv[k] = 0;
		for (int i = 0; i < 4; i++)
			for (int j = 0; j < 4; j++) {
				double c = p->p[i][j][k];
				pos[k] += bu[i] * bv[j] * c;
				du[k] += du_[i] * bv[j] * c;
				dv[k] += bu[i] * dv_[j] * c;
			}
	}
}

static double normal_at(const teapot_patch *p, double u, double v,
			double n[3])
{
	double pos[3], du[3], dv[3];

	bezier_eval(p, u, v, pos, du, dv);
	n[0] = du[1] * dv[2] - du[2] * dv[1];
	n[1] = du[2] * dv[0] - du[0] * dv[2];
	n[2] = du[0] * dv[1] - du[1] * dv[0];
	return sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
}

bool bezier_tessellate(const teapot_patch *p, int n, bezier_grid *g)
{
	int m = (n + 1) * (n + 1);

	g->n = n;
	g->pos = malloc((size_t)m * sizeof(*g->pos));
	g->nrm = malloc((size_t)m * sizeof(*g->nrm));
	if (!g->pos || !g->nrm) {
		bezier_free(g);
		return false;
	}
	for (int i = 0; i <= n; i++)
		for (int j = 0; j <= n; j++) {
			double u = (double)i / n, v = (double)j / n, du[3], dv[3];
			double *nv = g->nrm[i * (n + 1) + j];
			bezier_eval(p, u, v, g->pos[i * (n + 1) + j], du, dv);
			double len = normal_at(p, u, v, nv);
			if (len < 1e-9) {
				double e = 1e-3;
				len = normal_at(p, u < 0.5 ? u + e : u - e,
						v < 0.5 ? v + e : v - e, nv);
			}
			for (int k = 0; k < 3 && len > 0; k++)
				nv[k] /= len;
		}
	return true;
}

void bezier_free(bezier_grid *g)
{
	free(g->pos);
	free(g->nrm);
	g->pos = NULL;
	g->nrm = NULL;
}

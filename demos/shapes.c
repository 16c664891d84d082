/*
 * The demos' closed meshes (shapes.h). Not a model of anything in the
 * paper: the application's geometry the multi-pass algorithms take.
 */
#include <math.h>
#include <stdlib.h>

#include "shapes.h"

static mesh *alloc_mesh(int nv, int nt)
{
	mesh *m = calloc(1, sizeof(*m));
	if (!m)
		abort();
	m->nv = nv;
	m->nt = nt;
	m->v = calloc((size_t)nv, sizeof(*m->v));
	m->t = calloc((size_t)nt, sizeof(*m->t));
	if (!m->v || !m->t)
		abort();
	return m;
}

void mesh_free(mesh *m)
{
	if (!m)
		return;
	free(m->v);
	free(m->t);
	free(m);
}

mesh *mesh_box(double x0, double x1, double y0, double y1, double z0,
	       double z1)
{
	static const int tri[12][3] = {
		{ 0, 2, 1 }, { 1, 2, 3 }, { 4, 5, 6 }, { 5, 7, 6 },
		{ 0, 1, 4 }, { 1, 5, 4 }, { 2, 6, 3 }, { 3, 6, 7 },
		{ 0, 4, 2 }, { 2, 4, 6 }, { 1, 3, 5 }, { 3, 7, 5 } };
	mesh *m = alloc_mesh(8, 12);
	for (int i = 0; i < 8; i++) {
		m->v[i][0] = i & 1 ? x1 : x0;
		m->v[i][1] = i & 2 ? y1 : y0;
		m->v[i][2] = i & 4 ? z1 : z0;
	}
	for (int t = 0; t < 12; t++)
		for (int k = 0; k < 3; k++)
			m->t[t][k] = tri[t][k];
	m->centre[0] = (x0 + x1) / 2;
	m->centre[1] = (y0 + y1) / 2;
	m->centre[2] = (z0 + z1) / 2;
	return m;
}

mesh *mesh_sphere(double cx, double cy, double cz, double r, int nlat,
		  int nlon)
{
	/* the poles and nlat - 1 rings of nlon */
	mesh *m = alloc_mesh(2 + (nlat - 1) * nlon, 2 * nlon * (nlat - 1));
	m->v[0][0] = cx, m->v[0][1] = cy, m->v[0][2] = cz + r;
	m->v[1][0] = cx, m->v[1][1] = cy, m->v[1][2] = cz - r;
	for (int i = 1; i < nlat; i++)
		for (int j = 0; j < nlon; j++) {
			double th = M_PI * i / nlat, ph = 2 * M_PI * j / nlon;
			double *p = m->v[2 + (i - 1) * nlon + j];
			p[0] = cx + r * sin(th) * cos(ph);
			p[1] = cy + r * sin(th) * sin(ph);
			p[2] = cz + r * cos(th);
		}
#define RING(i, j) (2 + ((i) - 1) * nlon + ((j) % nlon))
	int t = 0;
	for (int j = 0; j < nlon; j++) {
		m->t[t][0] = 0, m->t[t][1] = RING(1, j), m->t[t][2] = RING(1, j + 1);
		t++;
		m->t[t][0] = 1, m->t[t][1] = RING(nlat - 1, j + 1),
		m->t[t][2] = RING(nlat - 1, j);
		t++;
	}
	for (int i = 1; i + 1 < nlat; i++)
		for (int j = 0; j < nlon; j++) {
			int a = RING(i, j), b = RING(i, j + 1);
			int c = RING(i + 1, j + 1), d = RING(i + 1, j);
			m->t[t][0] = a, m->t[t][1] = d, m->t[t][2] = c;
			t++;
			m->t[t][0] = a, m->t[t][1] = c, m->t[t][2] = b;
			t++;
		}
#undef RING
	m->centre[0] = cx, m->centre[1] = cy, m->centre[2] = cz;
	m->smooth = true;
	return m;
}

mesh *mesh_cylinder(double cx, double cy, double r, double z0, double z1,
		    int n)
{
	/* two rings and the two cap centres */
	mesh *m = alloc_mesh(2 * n + 2, 4 * n);
	for (int j = 0; j < n; j++) {
		double ph = 2 * M_PI * j / n;
		for (int k = 0; k < 2; k++) {
			double *p = m->v[k * n + j];
			p[0] = cx + r * cos(ph);
			p[1] = cy + r * sin(ph);
			p[2] = k ? z1 : z0;
		}
	}
	int bot = 2 * n, top = 2 * n + 1, t = 0;
	m->v[bot][0] = m->v[top][0] = cx;
	m->v[bot][1] = m->v[top][1] = cy;
	m->v[bot][2] = z0;
	m->v[top][2] = z1;
	for (int j = 0; j < n; j++) {
		int a = j, b = (j + 1) % n, c = n + (j + 1) % n, d = n + j;
		m->t[t][0] = a, m->t[t][1] = b, m->t[t][2] = c, t++;
		m->t[t][0] = a, m->t[t][1] = c, m->t[t][2] = d, t++;
		m->t[t][0] = bot, m->t[t][1] = b, m->t[t][2] = a, t++;
		m->t[t][0] = top, m->t[t][1] = d, m->t[t][2] = c, t++;
	}
	m->centre[0] = cx, m->centre[1] = cy, m->centre[2] = (z0 + z1) / 2;
	m->smooth = false;
	return m;
}

void mesh_draw(t3d_context *c, const mesh *m)
{
	t3d_begin(c, T3D_TRIANGLES);
	for (int t = 0; t < m->nt; t++) {
		const double *p[3] = { m->v[m->t[t][0]], m->v[m->t[t][1]],
				       m->v[m->t[t][2]] };
		double u[3], w[3];
		for (int k = 0; k < 3; k++) {
			u[k] = p[1][k] - p[0][k];
			w[k] = p[2][k] - p[0][k];
		}
		double fn[3] = { u[1] * w[2] - u[2] * w[1],
				 u[2] * w[0] - u[0] * w[2],
				 u[0] * w[1] - u[1] * w[0] };
		for (int k = 0; k < 3; k++) {
			if (m->smooth)
				t3d_normal3f(c, p[k][0] - m->centre[0],
					     p[k][1] - m->centre[1],
					     p[k][2] - m->centre[2]);
			else
				t3d_normal3f(c, fn[0], fn[1], fn[2]);
			t3d_vertex3f(c, p[k][0], p[k][1], p[k][2]);
		}
	}
	t3d_end(c);
}

void mesh_shadow(t3d_context *c, const mesh *m, double extent)
{
	t3d_shadow_volume(c, (const double (*)[3])m->v, m->nv,
			  (const int (*)[3])m->t, m->nt, extent);
}

void floor_draw(t3d_context *c, double x0, double x1, double y0, double y1,
		double z, int n, const double a[3], const double b[3])
{
	double dx = (x1 - x0) / n, dy = (y1 - y0) / n;
	t3d_normal3f(c, 0, 0, 1);
	t3d_begin(c, T3D_QUADS);
	for (int j = 0; j < n; j++)
		for (int i = 0; i < n; i++) {
			const double *col = (i + j) & 1 ? a : b;
			t3d_color3f(c, col[0], col[1], col[2]);
			double x = x0 + i * dx, y = y0 + j * dy;
			t3d_vertex3f(c, x, y, z);
			t3d_vertex3f(c, x + dx, y, z);
			t3d_vertex3f(c, x + dx, y + dy, z);
			t3d_vertex3f(c, x, y + dy, z);
		}
	t3d_end(c);
}

void texture_quad(t3d_context *c, const double p[4][3])
{
	static const double st[4][2] = { { 0, 0 }, { 0.999, 0 }, { 0.999, 0.999 },
					 { 0, 0.999 } };
	t3d_begin(c, T3D_QUADS);
	for (int i = 0; i < 4; i++) {
		t3d_texcoord2f(c, st[i][0], st[i][1]);
		t3d_vertex3f(c, p[i][0], p[i][1], p[i][2]);
	}
	t3d_end(c);
}

void pane_quad(t3d_context *c, double x0, double x1, double z0, double z1)
{
	t3d_begin(c, T3D_QUADS);
	t3d_vertex3f(c, x0, 0, z0);
	t3d_vertex3f(c, x1, 0, z0);
	t3d_vertex3f(c, x1, 0, z1);
	t3d_vertex3f(c, x0, 0, z1);
	t3d_end(c);
}

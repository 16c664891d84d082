/*
 * Radiosity (§4.11): hemi-cube form factors against Howell's analytic
 * ones for parallel squares, their sum in a closed box, and the
 * solution's energy balance.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mp_check.h"

/* ---- radiosity (§4.11) ---- */

/* the form factor from a point to a rectangle a x b in a parallel plane
 * at distance c, the point opposite one of its corners (Howell's
 * catalogue, B-3) */
static double ff_corner(double a, double b, double c)
{
	double A = a / c, B = b / c, sa = sqrt(1 + A * A), sb = sqrt(1 + B * B);
	return (A / sa * atan(B / sa) + B / sb * atan(A / sb)) / (2 * M_PI);
}

/* between two directly opposed parallel a x b rectangles at distance c
 * (Howell, C-11) */
static double ff_parallel(double a, double b, double c)
{
	double X = a / c, Y = b / c, x1 = 1 + X * X, y1 = 1 + Y * Y;
	return 2 / (M_PI * X * Y) *
	       (log(sqrt(x1 * y1 / (x1 + Y * Y))) + X * sqrt(y1) * atan(X / sqrt(y1)) +
		Y * sqrt(x1) * atan(Y / sqrt(x1)) - X * atan(X) - Y * atan(Y));
}

static void quad_patch(t3d_patch *p, const double o[3], const double e1[3],
		       const double e2[3], double s0, double t0, double s1,
		       double t1)
{
	const double st[4][2] = { { s0, t0 }, { s1, t0 }, { s1, t1 }, { s0, t1 } };
	memset(p, 0, sizeof(*p));
	for (int k = 0; k < 4; k++)
		for (int a = 0; a < 3; a++)
			p->v[k][a] = o[a] + e1[a] * st[k][0] + e2[a] * st[k][1];
}

/* the unit box's six inner faces, n x n patches each, normals inwards */
static int box_patches(t3d_patch *p, int n, double reflect)
{
	static const double f[6][3][3] = {
		{ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } },
		{ { 0, 0, 1 }, { 0, 1, 0 }, { 1, 0, 0 } },
		{ { 0, 0, 0 }, { 0, 0, 1 }, { 1, 0, 0 } },
		{ { 0, 1, 0 }, { 1, 0, 0 }, { 0, 0, 1 } },
		{ { 0, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } },
		{ { 1, 0, 0 }, { 0, 0, 1 }, { 0, 1, 0 } } };
	int m = 0;
	for (int k = 0; k < 6; k++)
		for (int j = 0; j < n; j++)
			for (int i = 0; i < n; i++) {
				quad_patch(&p[m], f[k][0], f[k][1], f[k][2],
					   (double)i / n, (double)j / n,
					   (double)(i + 1) / n, (double)(j + 1) / n);
				for (int a = 0; a < 3; a++)
					p[m].reflect[a] = reflect;
				m++;
			}
	return m;
}

void check_radiosity(Display *dpy, t3d_conn *conn)
{
	Window w = make_window_sized(dpy, 40, 600, 400, 160);
	t3d_context *c = t3d_context_create(conn, w, T3D_BUFFER_Z);
	if (!c) {
		result(false, "radiosity context: %s", t3d_conn_error(conn));
		return;
	}
	/* two unit squares facing each other at distance d */
	static const double o0[3] = { 0, 0, 0 }, ex[3] = { 1, 0, 0 }, ey[3] = { 0, 1, 0 };
	for (int t = 0; t < 2; t++) {
		double d = t ? 0.5 : 1.0;
		t3d_patch sq[2];
		double o1[3] = { 0, 0, d };
		quad_patch(&sq[0], o0, ex, ey, 0, 0, 1, 1);
		quad_patch(&sq[1], o1, ey, ex, 0, 0, 1, 1); /* facing -z */
		double f0[2], f1[2], *F[2] = { f0, f1 };
		double pt[2][3] = { { 0.5, 0.5, 0 }, { 0.2, 0.3, 0 } };
		const double nz[2][3] = { { 0, 0, 1 }, { 0, 0, 1 } };
		const int self[2] = { 0, 0 };
		int rc = t3d_hemicube_form_factors(c, sq, 2, 2,
						   (const double (*)[3])pt, nz, self,
						   F, NULL);
		/* the corner formula over the four rectangles round the
		 * point's foot */
		double want[2];
		for (int h = 0; h < 2; h++) {
			double x = pt[h][0], y = pt[h][1];
			want[h] = ff_corner(x, y, d) + ff_corner(1 - x, y, d) +
				  ff_corner(x, 1 - y, d) + ff_corner(1 - x, 1 - y, d);
		}
		bool ok = rc == T3D_OK;
		for (int h = 0; h < 2; h++)
			ok = ok && fabs(F[h][1] - want[h]) < 0.01 * want[h] &&
			     F[h][0] == 0;
		result(ok, "hemi-cube form factors, two hemi-cubes in one pass: a "
		       "point to a parallel unit square at distance %.1f, %.4f "
		       "(centre) and %.4f (off centre), analytic %.4f and %.4f "
		       "(within 1%%) (%s)", d, f0[1], f1[1], want[0], want[1],
		       t3d_error_message(c));
		/* area to area: the mean over a 4 x 4 grid of points */
		double sum = 0;
		for (int g = 0; g < 16 && rc == T3D_OK; g += 2) {
			double q[2][3];
			for (int h = 0; h < 2; h++) {
				q[h][0] = ((g + h) % 4 + 0.5) / 4;
				q[h][1] = ((g + h) / 4 + 0.5) / 4;
				q[h][2] = 0;
			}
			rc = t3d_hemicube_form_factors(c, sq, 2, 2,
						       (const double (*)[3])q, nz,
						       self, F, NULL);
			sum += f0[1] + f1[1];
		}
		double area = ff_parallel(1, 1, d);
		result(rc == T3D_OK && fabs(sum / 16 - area) < 0.02 * area,
		       "hemi-cube form factors: parallel unit squares at distance "
		       "%.1f, %.4f from 16 hemi-cubes, analytic (Howell C-11) %.4f "
		       "(within 2%%)", d, sum / 16, area);
	}
	/* a closed box, one emitter in the ceiling */
	enum { N = 4 };
	t3d_patch box[6 * N * N];
	int n = box_patches(box, N, 0.5);
	int emitter = N * N + N + 1; /* ceiling, (1, 1) */
	for (int a = 0; a < 3; a++)
		box[emitter].emit[a] = 1;
	{
		double f0[6 * N * N], f1[6 * N * N], *F[2] = { f0, f1 };
		double pt[2][3], nn[2][3];
		int self[2] = { emitter, 5 };
		for (int h = 0; h < 2; h++) {
			for (int a = 0; a < 3; a++) {
				pt[h][a] = 0;
				for (int k = 0; k < 4; k++)
					pt[h][a] += box[self[h]].v[k][a] / 4;
			}
		}
		nn[0][0] = 0, nn[0][1] = 0, nn[0][2] = -1;
		nn[1][0] = 0, nn[1][1] = 0, nn[1][2] = 1;
		int rc = t3d_hemicube_form_factors(c, box, n, 2,
						   (const double (*)[3])pt,
						   (const double (*)[3])nn, self,
						   F, NULL);
		double s0 = 0, s1 = 0;
		for (int j = 0; j < n; j++)
			s0 += f0[j], s1 += f1[j];
		result(rc == T3D_OK && fabs(s0 - 1) < 0.005 && fabs(s1 - 1) < 0.005,
		       "hemi-cubes in a closed box: the form factors of a ceiling "
		       "and a floor patch sum to %.5f and %.5f (1 within 0.5%%)",
		       s0, s1);
	}
	t3d_radiosity_init(box, n);
	t3d_radiosity_info info;
	int rc = t3d_radiosity_solve(c, box, n, 400, 1e-4, &info);
	/* what the patches absorbed, from their radiosities alone: the
	 * light reaching j is (B - E) A / rho, of which 1 - rho stays */
	double absorbed[3] = { 0, 0, 0 }, worst = 0;
	for (int j = 0; j < n; j++) {
		double c0[3], e1[3], e2[3], nrm[3];
		for (int a = 0; a < 3; a++) {
			e1[a] = box[j].v[2][a] - box[j].v[0][a];
			e2[a] = box[j].v[3][a] - box[j].v[1][a];
		}
		nrm[0] = e1[1] * e2[2] - e1[2] * e2[1];
		nrm[1] = e1[2] * e2[0] - e1[0] * e2[2];
		nrm[2] = e1[0] * e2[1] - e1[1] * e2[0];
		double A = sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]) / 2;
		(void)c0;
		for (int a = 0; a < 3; a++)
			absorbed[a] += (1 - box[j].reflect[a]) / box[j].reflect[a] *
				       (box[j].rad[a] - box[j].emit[a]) * A;
	}
	for (int a = 0; a < 3; a++) {
		double e = fabs(absorbed[a] + info.unshot_power[a] -
				info.emitted_power[a]) / info.emitted_power[a];
		worst = e > worst ? e : worst;
	}
	result(rc == T3D_OK && worst < 0.01 && info.shots > 20 &&
	       info.unshot_power[0] < 0.01 * info.emitted_power[0],
	       "radiosity in a closed box with one emitter: %d shots in %d "
	       "board passes, emitted %.5f = absorbed %.5f + unshot %.5f "
	       "within %.2f%% (1%% allowed); %llu hemi-cube cells read back "
	       "(%s)", info.shots, info.hemicube_passes, info.emitted_power[0],
	       absorbed[0], info.unshot_power[0], 100 * worst,
	       (unsigned long long)info.cells, t3d_error_message(c));
	t3d_context_destroy(c);
	XDestroyWindow(dpy, w);
}

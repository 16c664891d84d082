/*
 * Transformation (§5, "pipeline code includes transformation"): the model,
 * view and projection matrices of the host pipeline and their stacks, in
 * double precision where the Stardent's vector processor used single.
 * Matrices are column-major like OpenGL's, so a later GL 1.x layer can
 * hand them over unchanged (docs/libtitan3d.md).
 */
#include <math.h>
#include <string.h>

#include "t3d_pipe.h"

void t3d_mat_identity(double m[16])
{
	memset(m, 0, 16 * sizeof(double));
	m[0] = m[5] = m[10] = m[15] = 1.0;
}

void t3d_mat_mul(double out[16], const double a[16], const double b[16])
{
	double r[16];

	for (int c = 0; c < 4; c++)
		for (int row = 0; row < 4; row++) {
			double s = 0;
			for (int k = 0; k < 4; k++)
				s += a[k * 4 + row] * b[c * 4 + k];
			r[c * 4 + row] = s;
		}
	memcpy(out, r, sizeof(r));
}

void t3d_mat_translation(double m[16], double x, double y, double z)
{
	t3d_mat_identity(m);
	m[12] = x;
	m[13] = y;
	m[14] = z;
}

bool t3d_mat_rotation(double m[16], double deg, double x, double y, double z)
{
	double len = sqrt(x * x + y * y + z * z);

	t3d_mat_identity(m);
	if (!(len > 0) || !isfinite(deg))
		return false;
	x /= len;
	y /= len;
	z /= len;
	double a = deg * M_PI / 180.0, c = cos(a), s = sin(a), t = 1 - c;
	m[0] = t * x * x + c;
	m[1] = t * x * y + s * z;
	m[2] = t * x * z - s * y;
	m[4] = t * x * y - s * z;
	m[5] = t * y * y + c;
	m[6] = t * y * z + s * x;
	m[8] = t * x * z + s * y;
	m[9] = t * y * z - s * x;
	m[10] = t * z * z + c;
	return true;
}

void t3d_mat_scaling(double m[16], double x, double y, double z)
{
	t3d_mat_identity(m);
	m[0] = x;
	m[5] = y;
	m[10] = z;
}

bool t3d_mat_frustum(double m[16], double l, double r, double b, double t,
		     double n, double f)
{
	t3d_mat_identity(m);
	if (!(n > 0) || !(f > n) || r == l || t == b)
		return false;
	m[0] = 2 * n / (r - l);
	m[5] = 2 * n / (t - b);
	m[8] = (r + l) / (r - l);
	m[9] = (t + b) / (t - b);
	m[10] = -(f + n) / (f - n);
	m[11] = -1;
	m[14] = -2 * f * n / (f - n);
	m[15] = 0;
	return true;
}

bool t3d_mat_perspective(double m[16], double fovy_deg, double aspect,
			 double n, double f)
{
	if (!(fovy_deg > 0 && fovy_deg < 180) || !(aspect > 0)) {
		t3d_mat_identity(m);
		return false;
	}
	double t = n * tan(fovy_deg * M_PI / 360.0), r = t * aspect;
	return t3d_mat_frustum(m, -r, r, -t, t, n, f);
}

bool t3d_mat_ortho(double m[16], double l, double r, double b, double t,
		   double n, double f)
{
	t3d_mat_identity(m);
	if (r == l || t == b || f == n)
		return false;
	m[0] = 2 / (r - l);
	m[5] = 2 / (t - b);
	m[10] = -2 / (f - n);
	m[12] = -(r + l) / (r - l);
	m[13] = -(t + b) / (t - b);
	m[14] = -(f + n) / (f - n);
	return true;
}

static bool normalize3(double v[3])
{
	double len = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);

	if (!(len > 0))
		return false;
	v[0] /= len;
	v[1] /= len;
	v[2] /= len;
	return true;
}

static void cross3(double out[3], const double a[3], const double b[3])
{
	out[0] = a[1] * b[2] - a[2] * b[1];
	out[1] = a[2] * b[0] - a[0] * b[2];
	out[2] = a[0] * b[1] - a[1] * b[0];
}

bool t3d_mat_look_at(double m[16], const double eye[3],
		     const double center[3], const double up[3])
{
	double f[3] = { center[0] - eye[0], center[1] - eye[1],
			center[2] - eye[2] };
	double s[3], u[3], tr[16];

	t3d_mat_identity(m);
	if (!normalize3(f))
		return false;
	cross3(s, f, up);
	if (!normalize3(s))
		return false;
	cross3(u, s, f);
	m[0] = s[0];
	m[4] = s[1];
	m[8] = s[2];
	m[1] = u[0];
	m[5] = u[1];
	m[9] = u[2];
	m[2] = -f[0];
	m[6] = -f[1];
	m[10] = -f[2];
	t3d_mat_translation(tr, -eye[0], -eye[1], -eye[2]);
	t3d_mat_mul(m, m, tr);
	return true;
}

bool t3d_mat_normal_matrix(const double m[16], double n[9])
{
	/* a[i][j] = m[j * 4 + i]; the inverse transpose is the cofactor
	 * matrix over the determinant */
	double a[3][3];

	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			a[i][j] = m[j * 4 + i];
	double cof[3][3];
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++) {
			int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
			int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
			cof[i][j] = a[i1][j1] * a[i2][j2] - a[i1][j2] * a[i2][j1];
		}
	double det = a[0][0] * cof[0][0] + a[0][1] * cof[0][1] +
		     a[0][2] * cof[0][2];
	if (!(fabs(det) > 1e-300)) {
		memset(n, 0, 9 * sizeof(double));
		n[0] = n[4] = n[8] = 1;
		return false;
	}
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			n[i * 3 + j] = cof[i][j] / det;
	return true;
}

void t3d_mstack_init(t3d_mstack *s)
{
	s->top = 0;
	t3d_mat_identity(s->m[0]);
}

bool t3d_mstack_push(t3d_mstack *s)
{
	if (s->top + 1 >= T3D_STACK_DEPTH)
		return false;
	memcpy(s->m[s->top + 1], s->m[s->top], sizeof(s->m[0]));
	s->top++;
	return true;
}

bool t3d_mstack_pop(t3d_mstack *s)
{
	if (s->top == 0)
		return false;
	s->top--;
	return true;
}

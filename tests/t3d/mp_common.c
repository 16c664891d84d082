/*
 * What the multi-pass checks share (mp_check.h) beyond check_common.h:
 * an axis-aligned quad and the closed box mesh of the shadow and CSG
 * checks.
 */
#include "mp_check.h"

void rect(t3d_context *c, double x0, double y0, double x1, double y1,
		 double z)
{
	t3d_begin(c, T3D_QUADS);
	t3d_vertex3f(c, x0, y0, z);
	t3d_vertex3f(c, x1, y0, z);
	t3d_vertex3f(c, x1, y1, z);
	t3d_vertex3f(c, x0, y1, z);
	t3d_end(c);
}


/* a box x0..x1, y0..y1, z0..z1 as a closed mesh, counter-clockwise seen
 * from outside */
const int box_tri[12][3] = {
	{ 0, 2, 1 }, { 1, 2, 3 }, /* z0 (bottom, -z) */
	{ 4, 5, 6 }, { 5, 7, 6 }, /* z1 (+z) */
	{ 0, 1, 4 }, { 1, 5, 4 }, /* y0 (-y) */
	{ 2, 6, 3 }, { 3, 6, 7 }, /* y1 (+y) */
	{ 0, 4, 2 }, { 2, 4, 6 }, /* x0 (-x) */
	{ 1, 3, 5 }, { 3, 7, 5 }, /* x1 (+x) */
};

void box_verts(const double b[6], double v[8][3])
{
	for (int i = 0; i < 8; i++) {
		v[i][0] = b[i & 1 ? 1 : 0];
		v[i][1] = b[i & 2 ? 3 : 2];
		v[i][2] = b[i & 4 ? 5 : 4];
	}
}

void box_draw(t3d_context *c, const double b[6])
{
	double v[8][3];
	box_verts(b, v);
	t3d_begin(c, T3D_TRIANGLES);
	for (int t = 0; t < 12; t++)
		for (int k = 0; k < 3; k++)
			t3d_vertex3f(c, v[box_tri[t][k]][0], v[box_tri[t][k]][1],
				     v[box_tri[t][k]][2]);
	t3d_end(c);
}

/*
 * The teapot's patches (teapot_data.c) and their tessellation into a grid
 * of points and normals (bezier.c), shared by the teapot and wireframe
 * demos.
 */
#ifndef TEAPOT_H
#define TEAPOT_H

#include <stdbool.h>

#define TEAPOT_PATCHES 32

typedef struct teapot_patch {
	double p[4][4][3]; /* control points [row][col][xyz] */
} teapot_patch;

int teapot_patches(teapot_patch out[TEAPOT_PATCHES]);

/* A patch sampled on an (n + 1) x (n + 1) grid: point and unit normal at
 * each (i, j), index i * (n + 1) + j. */
typedef struct bezier_grid {
	int n;
	double (*pos)[3];
	double (*nrm)[3];
} bezier_grid;

/* false when out of memory */
bool bezier_tessellate(const teapot_patch *p, int n, bezier_grid *g);
void bezier_free(bezier_grid *g);
/* the point and the partial derivatives of a patch at (u, v) */
void bezier_eval(const teapot_patch *p, double u, double v, double pos[3],
		 double du[3], double dv[3]);

#endif

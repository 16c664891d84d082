/*
 * The Utah teapot (Newell, 1975) as its 32 bicubic Bezier patches, written
 * from the published control points: the rim, body, lid and bottom are
 * surfaces of revolution, so they are given here as the published profile
 * rows (radius r, the circle's control offset c, height z; each row's
 * quarter circle is (r,0) (r,-c) (c,-r) (0,-r)) and turned through the
 * four quadrants; the handle and spout are the published -y halves,
 * mirrored. The bottom's published quadrant runs the other way round;
 * generated like the others, only its patches' orientation differs, which
 * two-sided lighting hides. z is up; the teapot stands on z = 0.
 */
#include <string.h>

#include "teapot.h"

typedef struct ring { double r, c, z; } ring;

/* four rows of a revolved patch each */
static const ring revolved[6][4] = {
	/* rim */
	{ { 1.4, 0.784, 2.4 }, { 1.3375, 0.749, 2.53125 },
	  { 1.4375, 0.805, 2.53125 }, { 1.5, 0.84, 2.4 } },
	/* body, upper */
	{ { 1.5, 0.84, 2.4 }, { 1.75, 0.98, 1.875 }, { 2.0, 1.12, 1.35 },
	  { 2.0, 1.12, 0.9 } },
	/* body, lower */
	{ { 2.0, 1.12, 0.9 }, { 2.0, 1.12, 0.45 }, { 1.5, 0.84, 0.225 },
	  { 1.5, 0.84, 0.15 } },
	/* lid, knob */
	{ { 0, 0, 3.15 }, { 0.8, 0.45, 3.15 }, { 0, 0, 2.85 },
	  { 0.2, 0.112, 2.7 } },
	/* lid, lower */
	{ { 0.2, 0.112, 2.7 }, { 0.4, 0.224, 2.55 }, { 1.3, 0.728, 2.55 },
	  { 1.3, 0.728, 2.4 } },
	/* bottom */
	{ { 0, 0, 0 }, { 1.5, 0.84, 0.15 }, { 1.5, 0.84, 0.075 },
	  { 1.425, 0.798, 0 } },
};

/* the -y halves of the handle and the spout, 4 x 4 points each */
static const double halves[4][16][3] = {
	{ /* handle, upper */
	  { -1.6, 0, 2.025 }, { -1.6, -0.3, 2.025 }, { -1.5, -0.3, 2.25 },
	  { -1.5, 0, 2.25 },
	  { -2.3, 0, 2.025 }, { -2.3, -0.3, 2.025 }, { -2.5, -0.3, 2.25 },
	  { -2.5, 0, 2.25 },
	  { -2.7, 0, 2.025 }, { -2.7, -0.3, 2.025 }, { -3.0, -0.3, 2.25 },
	  { -3.0, 0, 2.25 },
	  { -2.7, 0, 1.8 }, { -2.7, -0.3, 1.8 }, { -3.0, -0.3, 1.8 },
	  { -3.0, 0, 1.8 } },
	{ /* handle, lower */
	  { -2.7, 0, 1.8 }, { -2.7, -0.3, 1.8 }, { -3.0, -0.3, 1.8 },
	  { -3.0, 0, 1.8 },
	  { -2.7, 0, 1.575 }, { -2.7, -0.3, 1.575 }, { -3.0, -0.3, 1.35 },
	  { -3.0, 0, 1.35 },
	  { -2.5, 0, 1.125 }, { -2.5, -0.3, 1.125 }, { -2.65, -0.3, 0.9375 },
	  { -2.65, 0, 0.9375 },
	  { -2.0, 0, 0.9 }, { -2.0, -0.3, 0.9 }, { -1.9, -0.3, 0.6 },
	  { -1.9, 0, 0.6 } },
	{ /* spout, lower */
	  { 1.7, 0, 1.425 }, { 1.7, -0.66, 1.425 }, { 1.7, -0.66, 0.6 },
	  { 1.7, 0, 0.6 },
	  { 2.6, 0, 1.425 }, { 2.6, -0.66, 1.425 }, { 3.1, -0.66, 0.825 },
	  { 3.1, 0, 0.825 },
	  { 2.3, 0, 2.1 }, { 2.3, -0.25, 2.1 }, { 2.4, -0.25, 2.025 },
	  { 2.4, 0, 2.025 },
	  { 2.7, 0, 2.4 }, { 2.7, -0.25, 2.4 }, { 3.3, -0.25, 2.4 },
	  { 3.3, 0, 2.4 } },
	{ /* spout, tip */
	  { 2.7, 0, 2.4 }, { 2.7, -0.25, 2.4 }, { 3.3, -0.25, 2.4 },
	  { 3.3, 0, 2.4 },
	  { 2.8, 0, 2.475 }, { 2.8, -0.25, 2.475 }, { 3.525, -0.25, 2.49375 },
	  { 3.525, 0, 2.49375 },
	  { 2.9, 0, 2.475 }, { 2.9, -0.15, 2.475 }, { 3.45, -0.15, 2.5125 },
	  { 3.45, 0, 2.5125 },
	  { 2.8, 0, 2.4 }, { 2.8, -0.15, 2.4 }, { 3.2, -0.15, 2.4 },
	  { 3.2, 0, 2.4 } },
};

int teapot_patches(teapot_patch out[TEAPOT_PATCHES])
{
	int n = 0;

	for (int p = 0; p < 6; p++)
		for (int q = 0; q < 4; q++, n++)
			for (int row = 0; row < 4; row++) {
				const ring *r = &revolved[p][row];
				double pt[4][2] = { { r->r, 0 }, { r->r, -r->c },
						    { r->c, -r->r }, { 0, -r->r } };
				for (int col = 0; col < 4; col++) {
					double x = pt[col][0], y = pt[col][1];
					/* a quarter turn clockwise per quadrant */
					for (int k = 0; k < q; k++) {
						double t = x;
						x = y;
						y = -t;
					}
					double *o = out[n].p[row][col];
					o[0] = x;
					o[1] = y;
					o[2] = r->z;
				}
			}
	for (int h = 0; h < 4; h++)
		for (int mirror = 0; mirror < 2; mirror++, n++)
			for (int row = 0; row < 4; row++)
				for (int col = 0; col < 4; col++) {
					/* the mirror half runs its columns backwards
					 * so both halves face the same way */
					int src = mirror ? 3 - col : col;
					const double *s = halves[h][row * 4 + src];
					double *o = out[n].p[row][col];
					o[0] = s[0];
					o[1] = mirror ? -s[1] : s[1];
					o[2] = s[2];
				}
	return n;
}

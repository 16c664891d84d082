/*
 * Table 1's rows (names, units, the paper's figures) and their random
 * scenes in window pixels for bench/t3d_bench (bench/t3d_scene.h). Sizes
 * follow the paper's row headings: 10-pixel vectors, triangles and quads
 * of 100 pixels' area of random shape and orientation ("ten primitives,
 * each with a different primitive to bounding box pixel ratio", §5),
 * spheres of radius 10 pixels as bench/board_bench draws them, and
 * clears of the whole window.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "t3d_scene.h"

/* Table 1 of the paper ("System basic rendering performance"): the
 * standalone graphics column and the 4-processor system column. */
const struct t3d_row_info t3d_rows[ROW_COUNT] = {
	[ROW_POLYLINE] = { "polyline", "depth-cued polyline, 10-pixel",
			   "vectors/s", 490e3, 400e3 },
	[ROW_AALINE] = { "aaline", "depth-cued anti-aliased lines, 10-pixel",
			 "vectors/s", 192e3, 192e3 },
	[ROW_TRIANGLE] = { "triangle", "smoothly shaded triangles, 100-pixel",
			   "triangles/s", 225e3, 225e3 },
	[ROW_QUAD] = { "quad", "smoothly shaded quads, 100-pixel",
		       "quads/s", 210e3, 163e3 },
	[ROW_SPHERE] = { "sphere", "smoothly shaded spheres, 10-pixel",
			 "spheres/s", 66e3, 66e3 },
	[ROW_CLEAR] = { "clear", "clear (color and depth), the window",
			"pixels/s", 150e6, 150e6 },
};

int t3d_row_find(const char *name)
{
	for (int r = 0; r < ROW_COUNT; r++)
		if (!strcmp(t3d_rows[r].name, name))
			return r;
	return -1;
}

static uint32_t seed;

static double urand(void) /* [0, 1) */
{
	seed = seed * 1664525u + 1013904223u;
	return (seed >> 8) / 16777216.0;
}

static double between(double a, double b)
{
	return a + (b - a) * urand();
}

static void colour(double rgb[3], double lo, double hi)
{
	for (int k = 0; k < 3; k++)
		rgb[k] = between(lo, hi);
}

double t3d_scene_depth(double d)
{
	double n = T3D_SCENE_NEAR, f = T3D_SCENE_FAR;
	double zndc = (f + n) / (f - n) - 2 * f * n / ((f - n) * d);
	return (zndc + 1) / 2 * 4294967295.0;
}

void t3d_scene_eye(const struct t3d_scene *s, const struct t3d_bvert *v,
		   double out[3])
{
	double cot = 1 / tan(T3D_SCENE_FOVY * M_PI / 360);
	double aspect = (double)s->w / s->h;
	out[0] = (2 * v->x / s->w - 1) * v->d * aspect / cot;
	out[1] = (1 - 2 * v->y / s->h) * v->d / cot;
	out[2] = -v->d;
}

double t3d_scene_sphere_radius(const struct t3d_scene *s, double d)
{
	double cot = 1 / tan(T3D_SCENE_FOVY * M_PI / 360);
	return s->sphere_r * 2 * d / (s->h * cot);
}

/* a chain of n - 1 10-pixel steps, turned back at the window's edge */
static void make_polyline(struct t3d_scene *s, struct t3d_bvert *v, int n)
{
	double x = between(20, s->w - 20), y = between(20, s->h - 20);
	for (int k = 0; k < n; k++) {
		if (k > 0) {
			double a = between(0, 2 * M_PI);
			double dx = 10 * cos(a), dy = 10 * sin(a);
			if (x + dx < 12 || x + dx > s->w - 12)
				dx = -dx;
			if (y + dy < 12 || y + dy > s->h - 12)
				dy = -dy;
			x += dx;
			y += dy;
		}
		v[k].x = x;
		v[k].y = y;
		v[k].d = between(5.5, 9.5);
		colour(v[k].rgb, 0.3, 1);
	}
}

static void make_triangle(struct t3d_scene *s, struct t3d_bvert *v)
{
	double cx = between(20, s->w - 20), cy = between(20, s->h - 20);
	double a0 = between(0, 2 * M_PI), asp = between(0.5, 1.5);
	double p[3][2], area = 0;
	for (int k = 0; k < 3; k++) {
		double a = a0 + k * 2 * M_PI / 3 + between(-0.4, 0.4);
		p[k][0] = cos(a) * asp;
		p[k][1] = sin(a) / asp;
	}
	for (int k = 0; k < 3; k++)
		area += p[k][0] * p[(k + 1) % 3][1] - p[(k + 1) % 3][0] * p[k][1];
	double sc = sqrt(100 / fabs(area / 2)), d = between(5.5, 9.5);
	for (int k = 0; k < 3; k++) {
		v[k].x = cx + p[k][0] * sc;
		v[k].y = cy + p[k][1] * sc;
		v[k].d = d + between(-0.2, 0.2);
		colour(v[k].rgb, 0.2, 1);
		/* a normal towards the viewer */
		double nx = between(-0.6, 0.6), ny = between(-0.6, 0.6);
		double nz = sqrt(1 - nx * nx / 2 - ny * ny / 2);
		double l = sqrt(nx * nx + ny * ny + nz * nz);
		v[k].n[0] = nx / l;
		v[k].n[1] = ny / l;
		v[k].n[2] = nz / l;
	}
}

/* a parallelogram facing the viewer, colours planar over it (so the
 * library may send it as one QUAD packet) */
static void make_quad(struct t3d_scene *s, struct t3d_bvert *v)
{
	double cx = between(20, s->w - 20), cy = between(20, s->h - 20);
	double a = between(0, 2 * M_PI), b = a + between(0.6, M_PI - 0.6);
	double u[2] = { cos(a), sin(a) }, w[2] = { cos(b), sin(b) };
	double cr = fabs(u[0] * w[1] - u[1] * w[0]); /* |u x w| */
	double len = sqrt(100 / (4 * cr)), asp = between(0.7, 1.4);
	double base[3], gu[3], gw[3], d = between(5.5, 9.5);
	static const int su[4] = { -1, 1, 1, -1 }, sw[4] = { -1, -1, 1, 1 };
	colour(base, 0.35, 0.65);
	colour(gu, -0.12, 0.12);
	colour(gw, -0.12, 0.12);
	for (int k = 0; k < 4; k++) {
		v[k].x = cx + su[k] * u[0] * len * asp + sw[k] * w[0] * len / asp;
		v[k].y = cy + su[k] * u[1] * len * asp + sw[k] * w[1] * len / asp;
		v[k].d = d;
		for (int c = 0; c < 3; c++)
			v[k].rgb[c] = base[c] + su[k] * gu[c] + sw[k] * gw[c];
		v[k].n[0] = v[k].n[1] = 0;
		v[k].n[2] = 1;
	}
}

bool t3d_scene_make(struct t3d_scene *s, enum t3d_row row, int items,
		    int w, int h)
{
	static const int per[ROW_COUNT] = {
		[ROW_POLYLINE] = 11, [ROW_AALINE] = 2, [ROW_TRIANGLE] = 3,
		[ROW_QUAD] = 4, [ROW_SPHERE] = 1, [ROW_CLEAR] = 0,
	};
	memset(s, 0, sizeof(*s));
	s->row = row;
	s->w = w;
	s->h = h;
	s->items = items;
	s->per_item = per[row];
	s->sphere_r = 10;
	seed = 2026u + (uint32_t)row;
	size_t nv = (size_t)items * (size_t)s->per_item;
	if (nv && !(s->v = calloc(nv, sizeof(*s->v))))
		return false;
	for (int i = 0; i < items; i++) {
		struct t3d_bvert *v = s->v + (size_t)i * (size_t)s->per_item;
		switch (row) {
		case ROW_POLYLINE: make_polyline(s, v, 11); break;
		case ROW_AALINE: make_polyline(s, v, 2); break;
		case ROW_TRIANGLE: make_triangle(s, v); break;
		case ROW_QUAD: make_quad(s, v); break;
		case ROW_SPHERE:
			v->x = between(12, w - 12);
			v->y = between(12, h - 12);
			v->d = between(5.5, 9.5);
			colour(v->rgb, 0.3, 1);
			break;
		default: break;
		}
	}
	s->count = row == ROW_POLYLINE ? 10.0 * items
		 : row == ROW_CLEAR ? (double)items * w * h : items;
	return true;
}

void t3d_scene_free(struct t3d_scene *s)
{
	free(s->v);
	s->v = NULL;
}

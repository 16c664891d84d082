/*
 * The rows of the paper's Table 1 as scenes for bench/t3d_bench: random
 * primitives laid out in window pixels (so their size on screen is the
 * paper's), each vertex with an eye distance and a colour, drawn two
 * ways over the same scene: through libtitan3d's whole pipeline
 * (t3d_scene_draw: transform, light, clip, set up; the paper's system
 * columns) and as packets built once (t3d_scene_build: the standalone
 * column's pre-transformed primitives).
 */
#ifndef BENCH_T3D_SCENE_H
#define BENCH_T3D_SCENE_H

#include <stdbool.h>

#include "titan/cmdbuf.h"
#include "titan3d.h"

enum t3d_row {
	ROW_POLYLINE, ROW_AALINE, ROW_TRIANGLE, ROW_QUAD, ROW_SPHERE,
	ROW_CLEAR, ROW_COUNT
};

struct t3d_row_info {
	const char *name;   /* as board_bench --table1 names it */
	const char *what;   /* the row, as Table 1 words it */
	const char *unit;
	double paper;       /* Table 1, standalone graphics column */
	double paper_sys4;  /* Table 1, 4-processor system column */
};
extern const struct t3d_row_info t3d_rows[ROW_COUNT];
/* row by name, or -1 */
int t3d_row_find(const char *name);

struct t3d_bvert {
	double x, y;   /* window pixels, y down */
	double d;      /* eye distance (the view looks down -z) */
	double rgb[3]; /* 0..1 */
	double n[3];   /* eye-space normal (polygons) */
};

/* The projection both ways share: perspective, 'fovy' degrees, near and
 * far planes at 1 and 100, the window w x h. */
#define T3D_SCENE_FOVY 45.0
#define T3D_SCENE_NEAR 1.0
#define T3D_SCENE_FAR 100.0
#define T3D_SCENE_LIGHT_Z 1.0 /* one directional light along +z */

struct t3d_scene {
	enum t3d_row row;
	int w, h;
	int items, per_item; /* items of per_item vertices */
	struct t3d_bvert *v;
	double count;        /* primitives (or pixels) one drawing counts */
	double sphere_r;     /* sphere radius, pixels */
};

/* A scene of 'items' primitives (for clear: frames) for a w x h window;
 * false when out of memory. Random with a fixed seed per row. */
bool t3d_scene_make(struct t3d_scene *s, enum t3d_row row, int items,
		    int w, int h);
void t3d_scene_free(struct t3d_scene *s);

/* Sets up ctx's projection, light and modes for the row (once). */
int t3d_scene_setup(t3d_context *ctx, const struct t3d_scene *s);
/* Draws the scene once through the library (no finish). */
int t3d_scene_draw(t3d_context *ctx, const struct t3d_scene *s);

/* Appends the row's state and tables (once) to pre, and the scene's
 * packets to cb; coordinates are the window's, buffers the context's
 * (TITAN3D_BUFFER_*). */
void t3d_scene_build(const struct t3d_scene *s, tb_cmdbuf *pre,
		     tb_cmdbuf *cb);

/* window depth (0..2^32-1) of eye distance d under the shared projection */
double t3d_scene_depth(double d);

/* eye space (x, y, z) of a window-pixel vertex under that projection */
void t3d_scene_eye(const struct t3d_scene *s, const struct t3d_bvert *v,
		   double out[3]);
/* eye-space radius of a sphere of s->sphere_r pixels at eye distance d */
double t3d_scene_sphere_radius(const struct t3d_scene *s, double d);

#endif

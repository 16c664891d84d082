/*
 * Table 1's rows as board workloads (§5): "full color, depth buffering
 * on, and window clipping", the average of primitives of different
 * primitive to bounding box ratios. Each row gets its own board: an rgba
 * and a z quadrant, the clip mask on against the window's Id, z LEQUAL
 * with z writes, and the tables the row's function reads (the
 * depth-cue/filter table for lines; x^2 + y^2, square root and shading
 * tables for spheres).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "table1.h"

static uint32_t rng_state;

static double urand(void) /* [0, 1) */
{
	rng_state = rng_state * 1103515245u + 12345u;
	return (rng_state >> 8) / 16777216.0;
}

static double now_s(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + ts.tv_nsec * 1e-9;
}

struct t1 {
	tb_board *b;
	int rgba, z, tq, xy;
	tb_cmdbuf cb;
};

static bool flush(struct t1 *t)
{
	tb_status st;
	if (tb_cmdbuf_flush(&t->cb, t->b, &st))
		return true;
	fprintf(stderr, "table1: %s\n", st.message);
	return false;
}

static bool open_board(struct t1 *t)
{
	tb_config cfg;
	char err[160];
	tb_config_defaults(&cfg);
	t->b = tb_board_create(&cfg, err, sizeof(err));
	if (!t->b) {
		fprintf(stderr, "table1: %s\n", err);
		return false;
	}
	t->rgba = tb_quadrant_alloc(t->b, TB_QUAD_RGBA, -1, err, sizeof(err));
	t->z = tb_quadrant_alloc(t->b, TB_QUAD_Z, t->rgba, err, sizeof(err));
	t->tq = tb_quadrant_alloc(t->b, TB_QUAD_TABLE, -1, err, sizeof(err));
	t->xy = tb_quadrant_alloc(t->b, TB_QUAD_TABLE, -1, err, sizeof(err));
	tb_cmdbuf_init(&t->cb);
	tb_cmdbuf *cb = &t->cb;
	tb_emit_reg(cb, TB_REG_DST_QUAD, (uint32_t)t->rgba);
	tb_emit_reg(cb, TB_REG_SRC_QUAD, (uint32_t)t->rgba);
	tb_emit_reg(cb, TB_REG_Z_QUAD, (uint32_t)t->z);
	/* the window: Id 1 over the whole quadrant */
	tb_emit_reg(cb, TB_REG_WRITE_EN, TB_WE_TAG);
	tb_emit_reg(cb, TB_REG_TAG, 1);
	tb_emit_fill_rect(cb, 0, 0, TB_QUAD_W, TB_QUAD_H);
	tb_emit_reg(cb, TB_REG_WINDOW_ID, 1);
	tb_emit_reg(cb, TB_REG_CLIP_MODE, TB_CLIP_DST);
	tb_emit_reg(cb, TB_REG_CLEAR_Z, 0xffffffffu);
	tb_emit_clear(cb, TB_CLEAR_DEPTH, 0, 0, TB_QUAD_W, TB_QUAD_H);
	tb_emit_reg(cb, TB_REG_ZFUNC, TB_Z_LEQUAL);
	tb_emit_reg(cb, TB_REG_WRITE_EN, TB_WE_DATA | TB_WE_Z);
	/* depth-cue and filter: 1 - z / 2^32 times a cone of radius 1.5 */
	uint32_t *d;
	uint32_t off = tb_data_alloc(cb, 65536 * 4, (void **)&d);
	for (uint32_t i = 0; i < 65536; i++) {
		double cue = 1 - (i >> 8) / 256.0, f = 1 - (i & 0xff) / 32.0;
		d[i] = f > 0 ? (uint32_t)(255 * cue * f) : 0;
	}
	tb_emit_table_load(cb, TB_TABLE_DEPTHCUE, 0, t->tq, 0, 0, off);
	off = tb_data_alloc(cb, 4096 * 4, (void **)&d);
	for (uint32_t i = 0; i < 4096; i++)
		d[i] = (uint32_t)lround(65535.0 * sqrt(i / 4096.0));
	tb_emit_table_load(cb, TB_TABLE_SQRT, 0, t->tq, 256, 0, off);
	for (int k = 0; k < 2; k++) {
		off = tb_data_alloc(cb, 4096 * 4, (void **)&d);
		for (uint32_t i = 0; i < 4096; i++)
			d[i] = (uint32_t)lround(65535.0 *
						pow(i / 4095.0, k ? 20 : 1));
		tb_emit_table_load(cb, TB_TABLE_SHADING, (uint32_t)k, t->tq,
				   320 + 64 * k, 0, off);
	}
	tb_emit_table_load(cb, TB_TABLE_XY2, 0, t->xy, 0, 0, 0);
	return flush(t);
}

static void rand_colour(int c[3])
{
	for (int k = 0; k < 3; k++)
		c[k] = (int)(urand() * 256);
}

/* n polylines of ten 10-pixel vectors (or, aa, n / 10 packets of ten
 * separate lines) */
static double build_lines(struct t1 *t, int n, bool aa)
{
	tb_line_seg seg[10];
	double filter = 2.0; /* the table's cone */
	for (int p = 0; p < n; p++) {
		double x = 40 + urand() * 1200, y = 40 + urand() * 944;
		for (int k = 0; k < 10; k++) {
			double a = urand() * 2 * M_PI;
			double x1 = x + 10 * cos(a), y1 = y + 10 * sin(a);
			if (x1 < 20 || x1 > 1260 || y1 < 20 || y1 > 1004) {
				x1 = x - 10 * cos(a);
				y1 = y - 10 * sin(a);
			}
			int c0[3], c1[3];
			rand_colour(c0);
			rand_colour(c1);
			uint32_t z0 = (uint32_t)(urand() * 4e9);
			tb_line_setup(&seg[k], (int)lround(x), (int)lround(y),
				      (int)lround(x1), (int)lround(y1),
				      aa ? 0.5 + filter : 1, c0, c1, z0,
				      z0 + (uint32_t)(urand() * 1e8));
			if (!aa) {
				x = x1;
				y = y1;
			} else {
				x = 40 + urand() * 1200;
				y = 40 + urand() * 944;
			}
		}
		if (aa)
			for (int k = 0; k < 10; k++)
				tb_emit_polyline(&t->cb, TB_POLYLINE_AA |
						 TB_POLYLINE_DEPTHCUE |
						 TB_POLYLINE_COMPACT, 0,
						 (uint32_t)(filter * 65536),
						 &seg[k], 1);
		else
			tb_emit_polyline(&t->cb, TB_POLYLINE_DEPTHCUE |
					 TB_POLYLINE_COMPACT, 0, 0, seg, 10);
	}
	return 10.0 * n;
}

/* convex polygons of about 100 pixels: triangles or quads of random
 * shape and orientation, so their bounding box ratio varies */
static double build_polys(struct t1 *t, int n, int nv)
{
	for (int p = 0; p < n; p++) {
		double cx = 30 + urand() * 1220, cy = 30 + urand() * 964;
		double a0 = urand() * 2 * M_PI, asp = 0.5 + urand();
		double v[4][2];
		for (int k = 0; k < nv; k++) {
			double a = a0 + k * 2 * M_PI / nv;
			v[k][0] = cos(a) * asp;
			v[k][1] = sin(a) / asp;
		}
		/* scale to an area of 100 pixels */
		double area = 0;
		for (int k = 0; k < nv; k++)
			area += v[k][0] * v[(k + 1) % nv][1] -
				v[(k + 1) % nv][0] * v[k][1];
		double s = sqrt(100 / fabs(area / 2));
		int iv[4][2], minx = 1 << 20, miny = 1 << 20, maxx = -1, maxy = -1;
		for (int k = 0; k < nv; k++) {
			iv[k][0] = (int)lround(cx + v[k][0] * s);
			iv[k][1] = (int)lround(cy + v[k][1] * s);
			minx = iv[k][0] < minx ? iv[k][0] : minx;
			maxx = iv[k][0] > maxx ? iv[k][0] : maxx;
			miny = iv[k][1] < miny ? iv[k][1] : miny;
			maxy = iv[k][1] > maxy ? iv[k][1] : maxy;
		}
		tb_linfn e[4];
		for (int k = 0; k < nv; k++)
			e[k] = tb_edge_through(iv[k][0], iv[k][1],
					       iv[(k + 1) % nv][0],
					       iv[(k + 1) % nv][1]);
		if (e[0].a * iv[2][0] + e[0].b * iv[2][1] + e[0].c < 0)
			for (int k = 0; k < nv; k++) {
				e[k].a = -e[k].a;
				e[k].b = -e[k].b;
				e[k].c = -e[k].c;
			}
		int xy[3][2];
		for (int k = 0; k < 3; k++) {
			xy[k][0] = iv[k][0];
			xy[k][1] = iv[k][1];
		}
		tb_linfn f[4];
		for (int c = 0; c < 4; c++) {
			int64_t val[3];
			for (int k = 0; k < 3; k++)
				val[k] = c < 3 ? (int64_t)(urand() * 255) << 16
					       : (int64_t)(urand() * 4e9) << 16;
			f[c] = tb_plane_through((const int (*)[2])xy, val);
		}
		tb_emit_polygon(&t->cb, nv == 3 ? 0x7 : 0xf, minx, miny,
				maxx - minx + 1, maxy - miny + 1, e, nv, &f[0],
				&f[1], &f[2], &f[3]);
	}
	return n;
}

static double build_spheres(struct t1 *t, int n)
{
	double l[3] = { -0.4, -0.5, 0.768 }, h[3] = { -0.2, -0.25, 0.947 };
	for (int p = 0; p < n; p++) {
		tb_sphere sp;
		tb_sphere_setup(&sp, 10 + urand() * 1260, 10 + urand() * 1004,
				10.0, (uint32_t)(urand() * 3e9), 1u << 24, l, h,
				0x806040, 0, 1);
		tb_emit_sphere(&t->cb, TB_SPHERE_SHADED | TB_SPHERE_SPECULAR,
			       &sp);
	}
	return n;
}

static const struct {
	const char *name, *unit;
	double paper;
} rows[T1_ROWS] = {
	[T1_POLYLINE] = { "polyline", "vectors/s", 490e3 },
	[T1_AALINE] = { "aaline", "vectors/s", 192e3 },
	[T1_TRIANGLE] = { "triangle", "triangles/s", 225e3 },
	[T1_QUAD] = { "quad", "quads/s", 210e3 },
	[T1_SPHERE] = { "sphere", "spheres/s", 66e3 },
	[T1_CLEAR] = { "clear", "pixels/s", 150e6 },
	[T1_POSTCOPY] = { "postcopy", "pixels/s", 156e6 },
	[T1_POSTCOPY_CLIP] = { "postcopy_clip", "pixels/s", 100e6 },
};

bool t1_run(enum t1_row row, int n, struct t1_result *r)
{
	struct t1 t;
	rng_state = 12345u + (uint32_t)row;
	if (!open_board(&t))
		return false;
	double count = 0, frame = (double)TB_QUAD_W * TB_QUAD_H;
	switch (row) {
	case T1_POLYLINE: count = build_lines(&t, n / 10 + 1, false); break;
	case T1_AALINE: count = build_lines(&t, n / 10 + 1, true); break;
	case T1_TRIANGLE: count = build_polys(&t, n, 3); break;
	case T1_QUAD: count = build_polys(&t, n, 4); break;
	case T1_SPHERE: count = build_spheres(&t, n); break;
	case T1_CLEAR:
		for (int k = 0; k < n; k++)
			tb_emit_clear(&t.cb, TB_CLEAR_COLOR | TB_CLEAR_DEPTH, 0, 0,
				      TB_QUAD_W, TB_QUAD_H);
		count = n * frame;
		break;
	case T1_POSTCOPY:
		for (int k = 0; k < n; k++)
			tb_emit_post_copy(&t.cb, 0, 0, 0, 0, TB_QUAD_W,
					  TB_QUAD_H);
		count = n * frame;
		break;
	case T1_POSTCOPY_CLIP:
		/* the frame copied under the clip mask (window Id 1) */
		for (int k = 0; k < n; k++)
			tb_emit_copy_area(&t.cb, 0, 0, 0, 0, TB_QUAD_W,
					  TB_QUAD_H);
		count = n * frame;
		break;
	default:
		return false;
	}
	tb_stats_reset(t.b);
	tb_status st;
	double t0 = now_s();
	bool ok = tb_submit(t.b, t.cb.cmd, t.cb.ncmd, t.cb.data, t.cb.ndata,
			    &st);
	double host = now_s() - t0;
	if (!ok)
		fprintf(stderr, "table1 %s: %s\n", rows[row].name, st.message);
	tb_stats s;
	tb_stats_get(t.b, &s);
	r->name = rows[row].name;
	r->unit = rows[row].unit;
	r->paper = rows[row].paper;
	r->count = count;
	r->host_s = host;
	r->model_s = tb_stats_model_seconds(&s);
	tb_cmdbuf_fini(&t.cb);
	tb_board_destroy(t.b);
	return ok;
}

/*
 * A Table 1 scene as packets built once (the paper's standalone column:
 * primitives already transformed, shaded and set up): the POLYLINE,
 * TRIANGLE/QUAD polygon, SPHERE and CLEAR packets of docs/isa.md in the
 * window's coordinates, built with hwemu's packet builders, plus the
 * row's state and tables (the depth-cue/filter table for lines; the
 * x^2 + y^2, square-root and shading tables for spheres) placed in the
 * context's TABLE and TABLE2 buffers where libtitan3d places them.
 */
#include <math.h>
#include <stdlib.h>

#include "t3d_scene.h"
#include "titan3dproto.h"

#define AA_RADIUS 1.5

static void rgb8(const double in[3], int out[3])
{
	for (int k = 0; k < 3; k++) {
		double c = in[k] < 0 ? 0 : in[k] > 1 ? 1 : in[k];
		out[k] = (int)lround(255 * c);
	}
}

/* where the tables go: the x^2 + y^2 table fills the context's second
 * table buffer (TABLE2, indexed by screen address); TABLE holds the line
 * table at its origin and the square-root and two shading tables in a row
 * beside it, as libtitan3d lays them out with T3D_BUFFER_TABLE2 */
struct layout {
	int cue_x, cue_y, sph_x, sph_y, sph_dx, sph_dy;
};

static const struct layout table_layout = { 0, 0, 256, 0, 64, 0 };

/* depth cue falling linearly in window z's high byte, times a cone
 * filter of AA_RADIUS pixels (distance in 1/16 pixel) */
static void line_table(tb_cmdbuf *pre, const struct layout *l)
{
	uint32_t *t;
	uint32_t off = tb_data_alloc(pre, 65536 * 4, (void **)&t);
	for (uint32_t i = 0; i < 65536; i++) {
		double cue = 1 - 0.9 * (i >> 8) / 255.0, d = (i & 0xff) / 16.0;
		double f = d <= 0.5 ? 1 : d >= AA_RADIUS ? 0
			 : 1 - (d - 0.5) / (AA_RADIUS - 0.5);
		t[i] = (uint32_t)lround(255 * cue * f);
	}
	tb_emit_table_load(pre, TB_TABLE_DEPTHCUE, 0, TITAN3D_BUFFER_TABLE,
			   l->cue_x, l->cue_y, off);
}

static void sphere_tables(tb_cmdbuf *pre, const struct layout *l)
{
	uint32_t *t;
	tb_emit_table_load(pre, TB_TABLE_XY2, 0, TITAN3D_BUFFER_TABLE2, 0, 0, 0);
	uint32_t off = tb_data_alloc(pre, 4096 * 4, (void **)&t);
	for (int i = 0; i < 4096; i++)
		t[i] = (uint32_t)lround(65535.0 * sqrt(i / 4096.0));
	tb_emit_table_load(pre, TB_TABLE_SQRT, 0, TITAN3D_BUFFER_TABLE,
			   l->sph_x, l->sph_y, off);
	for (int k = 0; k < 2; k++) {
		off = tb_data_alloc(pre, 4096 * 4, (void **)&t);
		for (int i = 0; i < 4096; i++) {
			double x = i / 4095.0;
			double v = k ? 0.6 * pow(x, 20) : 0.15 + 0.6 * x;
			t[i] = (uint32_t)lround(65535.0 * v);
		}
		tb_emit_table_load(pre, TB_TABLE_SHADING, (uint32_t)k,
				   TITAN3D_BUFFER_TABLE,
				   l->sph_x + (k + 1) * l->sph_dx,
				   l->sph_y + (k + 1) * l->sph_dy, off);
	}
}

static void lines(const struct t3d_scene *s, tb_cmdbuf *cb)
{
	bool aa = s->row == ROW_AALINE;
	uint32_t flags = TB_POLYLINE_DEPTHCUE | TB_POLYLINE_COMPACT |
			 (aa ? TB_POLYLINE_AA : 0);
	uint32_t filter = aa ? (uint32_t)(AA_RADIUS * 65536) : 0;
	double grow = 0.5 + (aa ? AA_RADIUS : 0);
	tb_line_seg seg[10];
	int n = 0;
	int nseg = s->row == ROW_POLYLINE ? 10 : 1;

	for (int i = 0; i < s->items; i++) {
		const struct t3d_bvert *v = s->v + (size_t)i * (size_t)s->per_item;
		for (int k = 0; k < nseg; k++) {
			int c0[3], c1[3];
			rgb8(v[k].rgb, c0);
			rgb8(v[k + 1].rgb, c1);
			tb_line_setup(&seg[n++], (int)lround(v[k].x),
				      (int)lround(v[k].y), (int)lround(v[k + 1].x),
				      (int)lround(v[k + 1].y), grow, c0, c1,
				      (uint32_t)t3d_scene_depth(v[k].d),
				      (uint32_t)t3d_scene_depth(v[k + 1].d));
			/* ten segments a packet: a polyline, or ten lines */
			if (n == 10) {
				tb_emit_polyline(cb, flags, 0, filter, seg, 10);
				n = 0;
			}
		}
	}
	if (n)
		tb_emit_polyline(cb, flags, 0, filter, seg, (uint32_t)n);
}

static void polygons(const struct t3d_scene *s, tb_cmdbuf *cb)
{
	int nv = s->per_item;

	for (int i = 0; i < s->items; i++) {
		const struct t3d_bvert *v = s->v + (size_t)i * (size_t)nv;
		int p[4][2], minx = 1 << 20, miny = 1 << 20, maxx = -1, maxy = -1;
		for (int k = 0; k < nv; k++) {
			p[k][0] = (int)lround(v[k].x);
			p[k][1] = (int)lround(v[k].y);
			minx = p[k][0] < minx ? p[k][0] : minx;
			maxx = p[k][0] > maxx ? p[k][0] : maxx;
			miny = p[k][1] < miny ? p[k][1] : miny;
			maxy = p[k][1] > maxy ? p[k][1] : maxy;
		}
		tb_linfn e[4];
		for (int k = 0; k < nv; k++)
			e[k] = tb_edge_through(p[k][0], p[k][1],
					       p[(k + 1) % nv][0],
					       p[(k + 1) % nv][1]);
		if (e[0].a * p[2][0] + e[0].b * p[2][1] + e[0].c < 0)
			for (int k = 0; k < nv; k++) {
				e[k].a = -e[k].a;
				e[k].b = -e[k].b;
				e[k].c = -e[k].c;
			}
		tb_linfn f[4];
		for (int c = 0; c < 4; c++) {
			int64_t val[3];
			for (int k = 0; k < 3; k++)
				val[k] = c < 3 ? (int64_t)lround(255 * v[k].rgb[c]) << 16
					       : (int64_t)t3d_scene_depth(v[k].d) << 16;
			f[c] = tb_plane_through((const int (*)[2])p, val);
		}
		uint32_t on = nv == 3 ? 0x7u : 0xfu; /* TB_POLY_ON_EDGE(k) */
		tb_emit_polygon(cb, on, minx, miny, maxx - minx + 1,
				maxy - miny + 1, e, nv, &f[0], &f[1], &f[2],
				&f[3]);
	}
}

static void spheres(const struct t3d_scene *s, tb_cmdbuf *cb)
{
	static const double l[3] = { 0, 0, 1 }, hv[3] = { 0, 0, 1 };

	for (int i = 0; i < s->items; i++) {
		const struct t3d_bvert *v = &s->v[i];
		double r_eye = t3d_scene_sphere_radius(s, v->d);
		double zc = t3d_scene_depth(v->d);
		double zr = zc - t3d_scene_depth(v->d - r_eye);
		int c[3];
		rgb8(v->rgb, c);
		tb_sphere sp;
		tb_sphere_setup(&sp, v->x, v->y, s->sphere_r, (uint32_t)zc,
				(uint32_t)zr, l, hv,
				(uint32_t)(c[0] << 16 | c[1] << 8 | c[2]), 0, 1);
		tb_emit_sphere(cb, TB_SPHERE_SHADED | TB_SPHERE_SPECULAR, &sp);
	}
}

void t3d_scene_build(const struct t3d_scene *s, tb_cmdbuf *pre,
		     tb_cmdbuf *cb)
{
	const struct layout l = table_layout;

	tb_emit_reg(pre, TB_REG_DST_QUAD, TITAN3D_BUFFER_WINDOW);
	tb_emit_reg(pre, TB_REG_Z_QUAD, TITAN3D_BUFFER_Z);
	tb_emit_reg(pre, TB_REG_ZFUNC, TB_Z_LEQUAL);
	tb_emit_reg(pre, TB_REG_WRITE_EN, TB_WE_DATA | TB_WE_Z);
	tb_emit_reg(pre, TB_REG_CLEAR_Z, 0xffffffffu);
	switch (s->row) {
	case ROW_POLYLINE:
	case ROW_AALINE:
		line_table(pre, &l);
		lines(s, cb);
		break;
	case ROW_TRIANGLE:
	case ROW_QUAD:
		polygons(s, cb);
		break;
	case ROW_SPHERE:
		sphere_tables(pre, &l);
		spheres(s, cb);
		break;
	case ROW_CLEAR:
		for (int i = 0; i < s->items; i++) {
			tb_emit_reg(cb, TB_REG_BG, 0x203040u + (uint32_t)(i % 4) * 0x100000u);
			tb_emit_clear(cb, TB_CLEAR_COLOR | TB_CLEAR_DEPTH, 0, 0,
				      s->w, s->h);
		}
		break;
	default:
		break;
	}
}

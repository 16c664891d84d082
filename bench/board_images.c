/*
 * Pictures of the board's §4 functions, drawn by the emulated board and
 * written as PNGs for a person to look at (not a test): a smooth-shaded
 * triangle fan (§4.2), stars of aliased, wide and anti-aliased depth-cued
 * lines (§4.1), shaded spheres with specular highlights (§4.3) and a
 * checkerboard-textured quad in perspective (§4.6).
 * `board_images DIR` writes DIR/fan.png, lines.png, spheres.png,
 * texture.png (512 x 384 each, the rgba quadrant's top-left corner).
 */
#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "titan/cmdbuf.h"

#define W 512
#define H 384

struct pic {
	tb_board *b;
	int rgba, z, tq, xy;
	tb_cmdbuf cb;
};

static void flush(struct pic *p)
{
	tb_status st;
	if (!tb_cmdbuf_flush(&p->cb, p->b, &st)) {
		fprintf(stderr, "board_images: %s\n", st.message);
		exit(1);
	}
}

static void open_pic(struct pic *p, uint32_t bg)
{
	tb_config cfg;
	char err[160];
	tb_config_defaults(&cfg);
	p->b = tb_board_create(&cfg, err, sizeof(err));
	if (!p->b) {
		fprintf(stderr, "board_images: %s\n", err);
		exit(1);
	}
	p->rgba = tb_quadrant_alloc(p->b, TB_QUAD_RGBA, -1, err, sizeof(err));
	p->z = tb_quadrant_alloc(p->b, TB_QUAD_Z, p->rgba, err, sizeof(err));
	p->tq = tb_quadrant_alloc(p->b, TB_QUAD_TABLE, -1, err, sizeof(err));
	p->xy = tb_quadrant_alloc(p->b, TB_QUAD_TABLE, -1, err, sizeof(err));
	tb_cmdbuf_init(&p->cb);
	tb_emit_reg(&p->cb, TB_REG_DST_QUAD, (uint32_t)p->rgba);
	tb_emit_reg(&p->cb, TB_REG_Z_QUAD, (uint32_t)p->z);
	tb_emit_reg(&p->cb, TB_REG_BG, bg);
	tb_emit_clear(&p->cb, TB_CLEAR_COLOR | TB_CLEAR_DEPTH, 0, 0, W, H);
	tb_emit_reg(&p->cb, TB_REG_ZFUNC, TB_Z_LEQUAL);
	tb_emit_reg(&p->cb, TB_REG_WRITE_EN, TB_WE_DATA | TB_WE_Z);
	flush(p);
}

static void save(struct pic *p, const char *dir, const char *name)
{
	char path[512];
	snprintf(path, sizeof(path), "%s/%s", dir, name);
	FILE *f = fopen(path, "wb");
	if (!f) {
		perror(path);
		exit(1);
	}
	png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL,
						  NULL, NULL);
	png_infop info = png_create_info_struct(png);
	if (setjmp(png_jmpbuf(png))) {
		fprintf(stderr, "board_images: libpng failed on %s\n", path);
		exit(1);
	}
	png_init_io(png, f);
	png_set_IHDR(png, info, W, H, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
		     PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
	png_write_info(png, info);
	const uint32_t *d = tb_quadrant_data(p->b, p->rgba);
	static uint8_t row[W * 3];
	for (int y = 0; y < H; y++) {
		for (int x = 0; x < W; x++) {
			uint32_t v = d[(size_t)y * TB_QUAD_W + x];
			row[3 * x] = (uint8_t)(v >> 16);
			row[3 * x + 1] = (uint8_t)(v >> 8);
			row[3 * x + 2] = (uint8_t)v;
		}
		png_write_row(png, row);
	}
	png_write_end(png, NULL);
	png_destroy_write_struct(&png, &info);
	fclose(f);
	printf("wrote %s\n", path);
	tb_cmdbuf_fini(&p->cb);
	tb_board_destroy(p->b);
}

static void triangle(struct pic *p, const int v[3][2], const int rgb[3][3],
		     const uint32_t z[3], uint32_t mode)
{
	tb_linfn e[3];
	int minx = W, miny = H, maxx = 0, maxy = 0;
	for (int k = 0; k < 3; k++) {
		e[k] = tb_edge_through(v[k][0], v[k][1], v[(k + 1) % 3][0],
				       v[(k + 1) % 3][1]);
		minx = v[k][0] < minx ? v[k][0] : minx;
		maxx = v[k][0] > maxx ? v[k][0] : maxx;
		miny = v[k][1] < miny ? v[k][1] : miny;
		maxy = v[k][1] > maxy ? v[k][1] : maxy;
	}
	if (e[0].a * v[2][0] + e[0].b * v[2][1] + e[0].c < 0)
		for (int k = 0; k < 3; k++) {
			e[k].a = -e[k].a;
			e[k].b = -e[k].b;
			e[k].c = -e[k].c;
		}
	tb_linfn f[4];
	for (int c = 0; c < 4; c++) {
		int64_t val[3];
		for (int k = 0; k < 3; k++)
			val[k] = c < 3 ? (int64_t)rgb[k][c] << 16
				       : (int64_t)z[k] << 16;
		f[c] = tb_plane_through(v, val);
	}
	tb_emit_polygon_ext(&p->cb, 0x3, mode, minx, miny, maxx - minx + 1,
			    maxy - miny + 1, e, 3, &f[0], &f[1], &f[2], &f[3],
			    NULL);
}

static void fan(const char *dir)
{
	struct pic p;
	open_pic(&p, 0x101018);
	const int cx = 256, cy = 192, n = 12;
	for (int k = 0; k < n; k++) {
		double a0 = 2 * M_PI * k / n, a1 = 2 * M_PI * (k + 1) / n;
		int v[3][2] = { { cx, cy },
				{ cx + (int)(170 * cos(a0)), cy + (int)(170 * sin(a0)) },
				{ cx + (int)(170 * cos(a1)), cy + (int)(170 * sin(a1)) } };
		int rgb[3][3] = { { 255, 255, 255 },
				  { (int)(127 + 127 * cos(a0)), (int)(127 + 127 * sin(a0)), 60 },
				  { (int)(127 + 127 * cos(a1)), (int)(127 + 127 * sin(a1)), 60 } };
		uint32_t z[3] = { 1000, 1000, 1000 };
		triangle(&p, v, rgb, z, 0);
	}
	flush(&p);
	save(&p, dir, "fan.png");
}

static void depthcue_table(struct pic *p)
{
	uint32_t *d;
	uint32_t off = tb_data_alloc(&p->cb, 65536 * 4, (void **)&d);
	for (uint32_t i = 0; i < 65536; i++) {
		double cue = 1 - 0.7 * (i >> 8) / 255.0;
		double dist = (i & 0xff) / 16.0, f = 1 - dist / 1.6;
		d[i] = f > 0 ? (uint32_t)(255 * cue * f) : 0;
	}
	tb_emit_table_load(&p->cb, TB_TABLE_DEPTHCUE, 0, p->tq, 0, 0, off);
}

static void star(struct pic *p, int cx, int cy, uint32_t flags,
		 uint32_t filter, double grow)
{
	for (int k = 0; k < 24; k++) {
		double a = 2 * M_PI * k / 24;
		int c0[3] = { 255, 255, 255 }, c1[3] = { 80, 200, 255 };
		tb_line_seg s;
		tb_line_setup(&s, cx, cy, cx + (int)lround(110 * cos(a)),
			      cy + (int)lround(110 * sin(a)), grow, c0, c1, 0,
			      0xff000000u);
		tb_emit_polyline(&p->cb, flags, 0, filter, &s, 1);
	}
}

static void lines(const char *dir)
{
	struct pic p;
	open_pic(&p, 0);
	depthcue_table(&p);
	tb_emit_reg(&p.cb, TB_REG_ZFUNC, TB_Z_ALWAYS);
	star(&p, 128, 130, TB_POLYLINE_DEPTHCUE, 0, 1);              /* aliased */
	star(&p, 384, 130, TB_POLYLINE_AA | TB_POLYLINE_DEPTHCUE,    /* AA */
	     (uint32_t)(1.6 * 65536), 2.2);
	star(&p, 128, 300, TB_POLYLINE_WIDTH(2), 0, 3);              /* width 4 */
	star(&p, 384, 300, TB_POLYLINE_WIDTH(1) | TB_POLYLINE_DEPTHCUE, 0, 2);
	flush(&p);
	save(&p, dir, "lines.png");
}

static void spheres(const char *dir)
{
	struct pic p;
	open_pic(&p, 0x202830);
	uint32_t *d;
	uint32_t off = tb_data_alloc(&p.cb, 4096 * 4, (void **)&d);
	for (uint32_t i = 0; i < 4096; i++)
		d[i] = (uint32_t)lround(65535.0 * sqrt(i / 4096.0));
	tb_emit_table_load(&p.cb, TB_TABLE_SQRT, 0, p.tq, 0, 0, off);
	for (int k = 0; k < 2; k++) {
		off = tb_data_alloc(&p.cb, 4096 * 4, (void **)&d);
		for (uint32_t i = 0; i < 4096; i++) {
			double x = i / 4095.0;
			d[i] = (uint32_t)lround(65535.0 *
						(k ? pow(x, 30) : 0.15 + 0.85 * x));
		}
		tb_emit_table_load(&p.cb, TB_TABLE_SHADING, (uint32_t)k, p.tq,
				   64 + 64 * k, 0, off);
	}
	tb_emit_table_load(&p.cb, TB_TABLE_XY2, 0, p.xy, 0, 0, 0);
	double l[3] = { -0.45, -0.55, 0.70 }, h[3];
	double hn = sqrt(0.45 * 0.45 + 0.55 * 0.55 + 1.7 * 1.7);
	h[0] = -0.45 / hn;
	h[1] = -0.55 / hn;
	h[2] = 1.7 / hn;
	static const struct { double x, y, r; uint32_t c, z; } s[] = {
		{ 150, 190, 110, 0xc03020, 3000 }, { 330, 150, 80, 0x2080d0, 2000 },
		{ 420, 280, 70, 0x30b050, 1500 }, { 260, 300, 50, 0xd0b020, 800 },
	};
	for (int k = 0; k < 4; k++) {
		tb_sphere sp;
		tb_sphere_setup(&sp, s[k].x, s[k].y, s[k].r, s[k].z << 16,
				(uint32_t)(s[k].r * 65536), l, h, s[k].c, 0, 1);
		tb_emit_sphere(&p.cb, TB_SPHERE_SHADED | TB_SPHERE_SPECULAR, &sp);
	}
	flush(&p);
	save(&p, dir, "spheres.png");
}

static void texture(const char *dir)
{
	struct pic p;
	open_pic(&p, 0x000000);
	char err[160];
	int tex = tb_quadrant_alloc(p.b, TB_QUAD_TEXTURE, -1, err, sizeof(err));
	uint32_t *d;
	uint32_t off = tb_data_alloc(&p.cb, 256 * 256 * 4, (void **)&d);
	for (int v = 0; v < 256; v++)
		for (int u = 0; u < 256; u++)
			d[v * 256 + u] = ((u / 32 + v / 32) & 1)
				? 0xf0f0f0u : (uint32_t)(u << 16 | v << 8 | 0x80);
	tb_emit_table_load(&p.cb, TB_TABLE_TEXTURE, 0, tex, 0, 0, off);
	off = tb_data_alloc(&p.cb, 4096 * 4, (void **)&d);
	for (uint32_t i = 0; i < 4096; i++)
		d[i] = i ? (1u << 24) / i : 0;
	tb_emit_table_load(&p.cb, TB_TABLE_INVERSE, 0, p.tq, 0, 0, off);
	/* a floor square seen in perspective: world x in [-1, 1], depth
	 * w in [1, 4]; screen x = 256 + 200 x / w, y = 100 + 250 / w */
	double wn = 1, wf = 4;
	int v[4][2] = { { (int)(256 - 200 / wn), (int)(100 + 250 / wn) },
			{ (int)(256 + 200 / wn), (int)(100 + 250 / wn) },
			{ (int)(256 + 200 / wf), (int)(100 + 250 / wf) },
			{ (int)(256 - 200 / wf), (int)(100 + 250 / wf) } };
	/* q = 1 / w, u q and v q are linear in screen space; at the corners
	 * (u, v) = (0, 0), (255, 0), (255, 255), (0, 255) */
	double uvq[4][3];
	static const double uv[4][2] = { { 0, 0 }, { 255, 0 }, { 255, 255 },
					 { 0, 255 } };
	double wv[4] = { wn, wn, wf, wf };
	for (int k = 0; k < 4; k++) {
		double q = 4095.0 / wv[k]; /* Q index of 1 / w */
		uvq[k][0] = uv[k][0] * q;
		uvq[k][1] = uv[k][1] * q;
		uvq[k][2] = q;
	}
	tb_linfn e[4];
	int minx = W, miny = H, maxx = 0, maxy = 0;
	for (int k = 0; k < 4; k++) {
		e[k] = tb_edge_through(v[k][0], v[k][1], v[(k + 1) % 4][0],
				       v[(k + 1) % 4][1]);
		minx = v[k][0] < minx ? v[k][0] : minx;
		maxx = v[k][0] > maxx ? v[k][0] : maxx;
		miny = v[k][1] < miny ? v[k][1] : miny;
		maxy = v[k][1] > maxy ? v[k][1] : maxy;
	}
	if (e[0].a * v[2][0] + e[0].b * v[2][1] + e[0].c < 0)
		for (int k = 0; k < 4; k++) {
			e[k].a = -e[k].a;
			e[k].b = -e[k].b;
			e[k].c = -e[k].c;
		}
	int xy[3][2] = { { v[0][0], v[0][1] }, { v[1][0], v[1][1] },
			 { v[2][0], v[2][1] } };
	tb_linfn f[3];
	for (int c = 0; c < 3; c++) {
		int64_t val[3];
		for (int k = 0; k < 3; k++)
			val[k] = (int64_t)llround(uvq[k][c] * 4096);
		f[c] = tb_plane_through(xy, val);
	}
	tb_emit_polygon_ext(&p.cb, 0xf, TB_SHADE_TEXTURE, minx, miny,
			    maxx - minx + 1, maxy - miny + 1, e, 4, &f[0], &f[1],
			    &f[2], NULL, NULL);
	flush(&p);
	save(&p, dir, "texture.png");
}

int main(int argc, char **argv)
{
	const char *dir = argc > 1 ? argv[1] : ".";
	fan(dir);
	lines(dir);
	spheres(dir);
	texture(dir);
	return 0;
}

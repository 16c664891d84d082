/*
 * Board benchmark (§5, Table 1): how fast the emulator runs the rows of
 * Table 1 on this host, beside what the cycle model says the real board
 * would have done (tb_stats_model_seconds, docs/cycle-model.md) and the
 * paper's stand-alone figure. Not a test:
 * `build/bench/board_bench [scale]`; `board_bench --table1 [scale [NAME]]`
 * prints only the Table 1 rows (or only row NAME, for profiling one row),
 * one line each, for scripts:
 *   table1 NAME host=RATE model=RATE paper=RATE
 * TITAN_PATH=reference times the reference path instead.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "table1.h"
#include "titan/cmdbuf.h"

static double now_s(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static uint32_t rng = 12345;

static int rnd(int n)
{
	rng = rng * 1103515245u + 12345u;
	return (int)((rng >> 8) % (uint32_t)n);
}

struct bench {
	tb_board *b;
	int rgba, z;
	tb_cmdbuf cb;
};

static void setup(struct bench *bn)
{
	tb_config cfg;
	char err[160];
	tb_config_defaults(&cfg);
	bn->b = tb_board_create(&cfg, err, sizeof(err));
	if (!bn->b) {
		fprintf(stderr, "board_bench: %s\n", err);
		exit(1);
	}
	bn->rgba = tb_quadrant_alloc(bn->b, TB_QUAD_RGBA, -1, err, sizeof(err));
	bn->z = tb_quadrant_alloc(bn->b, TB_QUAD_Z, bn->rgba, err, sizeof(err));
	tb_cmdbuf_init(&bn->cb);
	tb_emit_reg(&bn->cb, TB_REG_DST_QUAD, (uint32_t)bn->rgba);
	tb_emit_reg(&bn->cb, TB_REG_SRC_QUAD, (uint32_t)bn->rgba);
	tb_emit_reg(&bn->cb, TB_REG_Z_QUAD, (uint32_t)bn->z);
	tb_status st;
	tb_cmdbuf_flush(&bn->cb, bn->b, &st);
}

static void run(struct bench *bn, const char *name, const char *unit,
		double count, double pixels, double paper)
{
	tb_status st;
	tb_stats_reset(bn->b);
	double t0 = now_s();
	if (!tb_submit(bn->b, bn->cb.cmd, bn->cb.ncmd, bn->cb.data,
		       bn->cb.ndata, &st)) {
		fprintf(stderr, "board_bench: %s: %s\n", name, st.message);
		exit(1);
	}
	double host = now_s() - t0;
	tb_cmdbuf_reset(&bn->cb);
	tb_stats s;
	tb_stats_get(bn->b, &s);
	uint64_t ipe = 0, iop = 0, sum = 0;
	for (int i = 0; i < TB_NUM_IPES; i++) {
		ipe = s.ipe_cycles[i] > ipe ? s.ipe_cycles[i] : ipe;
		sum += s.ipe_cycles[i];
	}
	for (int j = 0; j < TB_NUM_IOPS; j++)
		iop = s.iop_cycles[j] > iop ? s.iop_cycles[j] : iop;
	double model = tb_stats_model_seconds(&s);
	char pap[32] = "";
	if (!isnan(paper))
		snprintf(pap, sizeof(pap), " (paper %.3g)", paper);
	printf("%-24s %7.0f %-7s host %9.3g/s %7.1f MPix/s | model %9.3g/s"
	       "%s %6.1f MPix/s | max IPE %llu cycles, mean %llu, max IOP "
	       "%llu\n",
	       name, count, unit, count / host, pixels / host / 1e6,
	       model > 0 ? count / model : 0, pap,
	       model > 0 ? pixels / model / 1e6 : 0,
	       (unsigned long long)ipe,
	       (unsigned long long)(sum / TB_NUM_IPES),
	       (unsigned long long)iop);
}

/* the --table1 NAME of each row (as t1_run reports it) */
static const char *const t1_names[T1_ROWS] = {
	"polyline", "aaline", "triangle", "quad", "sphere", "clear",
	"postcopy", "postcopy_clip"
};

/* Table 1's rows (bench/table1.c); with 'quiet' the script lines only,
 * else those and the §5 animation figures. */
static int table1(double scale, bool quiet, const char *only)
{
	struct t1_result r[T1_ROWS];
	for (int k = 0; k < T1_ROWS; k++) {
		if (only && strcmp(only, t1_names[k]) != 0)
			continue;
		int n = k >= T1_CLEAR ? (int)(10 * scale) + 1
				      : (int)(100000 * scale) + 1;
		if (!t1_run((enum t1_row)k, n, &r[k]))
			return 1;
		printf("table1 %s host=%.4g model=%.4g paper=%.4g\n", r[k].name,
		       r[k].count / r[k].host_s, r[k].count / r[k].model_s,
		       r[k].paper);
	}
	if (quiet || only)
		return 0;
	/* §5: a 1280 x 1024 frame at 15 frames/s is cleared and post-copied
	 * each frame; the rest of the frame time draws */
	double frame = 1.0 / 15, px = (double)TB_QUAD_W * TB_QUAD_H;
	double clear = px / (r[T1_CLEAR].count / r[T1_CLEAR].model_s);
	double copy = px / (r[T1_POSTCOPY].count / r[T1_POSTCOPY].model_s);
	double eff = (frame - (clear + copy)) / frame;
	double tris = r[T1_TRIANGLE].count / r[T1_TRIANGLE].model_s;
	printf("§5 animation (model): clear %.2f ms + post copy %.2f ms of a "
	       "%.1f ms frame: draw efficiency %.0f%% (paper 75%%), %.1fK "
	       "100-pixel triangles per frame (paper about 10K)\n",
	       clear * 1e3, copy * 1e3, frame * 1e3, eff * 100,
	       eff * frame * tris / 1e3);
	return 0;
}

int main(int argc, char **argv)
{
	if (argc > 1 && strcmp(argv[1], "--table1") == 0) {
		double sc = argc > 2 ? atof(argv[2]) : 1.0;
		return table1(sc > 0 ? sc : 1.0, true, argc > 3 ? argv[3] : NULL);
	}
	double scale = argc > 1 ? atof(argv[1]) : 1.0;
	if (!(scale > 0)) {
		fprintf(stderr, "usage: board_bench [--table1] [scale > 0]\n");
		return 2;
	}
	struct bench bn;
	setup(&bn);
	const char *path = getenv("TITAN_PATH");
	printf("hwemu board benchmark, %s path, IPE clock %.0f MHz\n",
	       path && strcmp(path, "reference") == 0 ? "reference" : "fast",
	       TB_IPE_CLOCK_HZ / 1e6);

	/* clear, colour and depth, of the full 1280x1024 quadrant */
	int n = (int)(50 * scale) + 1;
	for (int k = 0; k < n; k++)
		tb_emit_clear(&bn.cb, TB_CLEAR_COLOR | TB_CLEAR_DEPTH, 0, 0,
			      TB_QUAD_W, TB_QUAD_H);
	run(&bn, "clear colour+depth 1M", "clears", n,
	    (double)n * TB_QUAD_W * TB_QUAD_H, 150e6 / (TB_QUAD_W * TB_QUAD_H));

	/* the full-screen clear of X (colour only) beside memset of the same
	 * 5 MiB on this host (issue 10 asks for the two rates side by side) */
	n = (int)(200 * scale) + 1;
	for (int k = 0; k < n; k++)
		tb_emit_clear(&bn.cb, TB_CLEAR_COLOR, 0, 0, TB_QUAD_W,
			      TB_QUAD_H);
	double t0 = now_s();
	run(&bn, "clear colour 1M", "clears", n,
	    (double)n * TB_QUAD_W * TB_QUAD_H, NAN);
	double t_clear = now_s() - t0;
	size_t bytes = (size_t)TB_QUAD_W * TB_QUAD_H * 4;
	uint8_t *buf = malloc(bytes);
	if (!buf)
		return 1;
	memset(buf, 1, bytes); /* its pages faulted in first */
	t0 = now_s();
	for (int k = 0; k < n; k++) {
		memset(buf, k & 0xff, bytes);
		__asm__ volatile("" : : "r"(buf) : "memory");
	}
	double t_memset = now_s() - t0;
	free(buf);
	printf("%-24s %7d %-7s host %9.3g/s (the clears: %.3g/s, %.2f of "
	       "memset's)\n", "memset 5 MiB", n, "fills", n / t_memset,
	       n / t_clear, t_memset / t_clear);

	/* rectangle fill, GXcopy, 100x100 */
	n = (int)(2000 * scale) + 1;
	tb_emit_reg(&bn.cb, TB_REG_FG, 0x336699);
	for (int k = 0; k < n; k++)
		tb_emit_fill_rect(&bn.cb, rnd(1180), rnd(924), 100, 100);
	run(&bn, "fill rect 100x100", "rects", n, n * 1e4, NAN);

	/* the small primitives X draws most (x11perf -rect10, -circle10,
	 * -ftext, -copywinwin10): per-packet cost dominates them */
	n = (int)(300000 * scale) + 1;
	for (int k = 0; k < n; k++)
		tb_emit_fill_rect(&bn.cb, rnd(1270), rnd(1014), 10, 10);
	run(&bn, "fill rect 10x10", "rects", n, n * 100.0, NAN);

	n = (int)(30000 * scale) + 1;
	for (int k = 0; k < n; k++) {
		int32_t xyw[3 * 40];
		int x = rnd(1260), y = rnd(1000);
		for (int i = 0; i < 40; i++) {
			xyw[3 * i] = x + i % 11;
			xyw[3 * i + 1] = y + i / 4;
			xyw[3 * i + 2] = 1;
		}
		tb_emit_spans(&bn.cb, xyw, 40);
	}
	run(&bn, "spans 40 x 1 px", "packets", n, n * 40.0, NAN);

	n = (int)(300000 * scale) + 1;
	{
		uint8_t glyph[13 * 4];
		for (int i = 0; i < 13 * 4; i++)
			glyph[i] = (uint8_t)rnd(256);
		uint32_t off = tb_data_append(&bn.cb, glyph, sizeof(glyph));
		for (int k = 0; k < n; k++)
			tb_emit_bitmap(&bn.cb, 0, rnd(1270), rnd(1010), 6, 13,
				       off, 4, 0);
	}
	run(&bn, "bitmap 6x13", "glyphs", n, n * 78.0, NAN);

	n = (int)(300000 * scale) + 1;
	for (int k = 0; k < n; k++)
		tb_emit_copy_area(&bn.cb, rnd(1260), rnd(1000), rnd(1260),
				  rnd(1000), 10, 10);
	run(&bn, "area copy 10x10", "copies", n, n * 100.0, NAN);

	/* 100-pixel smooth-shaded z-buffered triangles */
	n = (int)(100000 * scale) + 1;
	tb_emit_reg(&bn.cb, TB_REG_ZFUNC, TB_Z_LEQUAL);
	tb_emit_reg(&bn.cb, TB_REG_WRITE_EN, TB_WE_DATA | TB_WE_Z);
	double tri_pixels = 0;
	for (int k = 0; k < n; k++) {
		int x = rnd(1260), y = rnd(1000);
		int v[3][2] = { { x, y }, { x + 14, y + 1 }, { x + 1, y + 14 } };
		tb_linfn e[3];
		for (int i = 0; i < 3; i++)
			e[i] = tb_edge_through(v[i][0], v[i][1],
					       v[(i + 1) % 3][0],
					       v[(i + 1) % 3][1]);
		if (e[0].a * v[2][0] + e[0].b * v[2][1] + e[0].c < 0)
			for (int i = 0; i < 3; i++) {
				e[i].a = -e[i].a;
				e[i].b = -e[i].b;
				e[i].c = -e[i].c;
			}
		int64_t r[3] = { 255ll << 16, 0, 0 }, g[3] = { 0, 255ll << 16, 0 };
		int64_t bl[3] = { 0, 0, 255ll << 16 };
		int64_t z[3] = { (int64_t)rnd(1 << 24) << 24, 5ll << 40, 9ll << 40 };
		tb_linfn fr = tb_plane_through((const int (*)[2])v, r);
		tb_linfn fg = tb_plane_through((const int (*)[2])v, g);
		tb_linfn fb = tb_plane_through((const int (*)[2])v, bl);
		tb_linfn fz = tb_plane_through((const int (*)[2])v, z);
		tb_emit_polygon(&bn.cb, 0x7, x, y, 15, 15, e, 3, &fr, &fg, &fb,
				&fz);
		tri_pixels += 105; /* 14x14 right triangle with its edges */
	}
	run(&bn, "triangle 100px shaded+z", "tris", n, tri_pixels, 225e3);

	/* 10-pixel vectors in every direction */
	n = (int)(200000 * scale) + 1;
	tb_emit_reg(&bn.cb, TB_REG_WRITE_EN, TB_WE_DATA);
	for (int k = 0; k < n; k++) {
		int x = 20 + rnd(1240), y = 20 + rnd(984);
		int dx = rnd(19) - 9, dy = rnd(19) - 9;
		int adx = abs(dx), ady = abs(dy);
		uint32_t fl = TB_LINE_STEP_ON_ZERO | (dx < 0 ? TB_LINE_XNEG : 0) |
			      (dy < 0 ? TB_LINE_YNEG : 0);
		/* ten pixels along the major axis, Bresenham slope */
		if (adx >= ady) {
			int maj = adx ? adx : 1;
			tb_emit_line(&bn.cb, fl, x, y, 10, 2 * ady, -2 * maj, -maj);
		} else {
			tb_emit_line(&bn.cb, fl | TB_LINE_YMAJOR, x, y, 10,
				     -2 * ady, 2 * adx, -ady);
		}
	}
	run(&bn, "line 10px", "vectors", n, n * 10.0, 490e3);

	/* 100-pixel vectors: the staircase walk itself rather than the
	 * per-packet cost */
	n = (int)(50000 * scale) + 1;
	for (int k = 0; k < n; k++) {
		int x = 110 + rnd(1060), y = 110 + rnd(804);
		int dx = rnd(199) - 99, dy = rnd(199) - 99;
		int adx = abs(dx), ady = abs(dy);
		uint32_t fl = TB_LINE_STEP_ON_ZERO | (dx < 0 ? TB_LINE_XNEG : 0) |
			      (dy < 0 ? TB_LINE_YNEG : 0);
		if (adx >= ady) {
			int maj = adx ? adx : 1;
			tb_emit_line(&bn.cb, fl, x, y, 100, 2 * ady, -2 * maj,
				     -maj);
		} else {
			tb_emit_line(&bn.cb, fl | TB_LINE_YMAJOR, x, y, 100,
				     -2 * ady, 2 * adx, -ady);
		}
	}
	run(&bn, "line 100px", "vectors", n, n * 100.0, NAN);

	/* area copy 256x256, overlapping */
	n = (int)(1000 * scale) + 1;
	for (int k = 0; k < n; k++) {
		int sx = 10 + rnd(1000), sy = rnd(760);
		tb_emit_copy_area(&bn.cb, sx, sy, sx + rnd(20) - 10, sy + 3,
				  256, 256);
	}
	run(&bn, "area copy 256x256", "copies", n, n * 65536.0, NAN);
	tb_cmdbuf_fini(&bn.cb);
	tb_board_destroy(bn.b);
	printf("Table 1 (stand-alone column) and §5, rates per second:\n");
	return table1(scale, false, NULL);
}

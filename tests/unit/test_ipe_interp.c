/*
 * The IPE interpolators (§2.1, §3.3, §4.2): triangles and quads as
 * bounding box + edge functions, 'in'/'on'/'out' classification with the
 * per-edge 'on' flags, flat and smooth shading, z from its linear function
 * with the visibility test, bounding-box clipping; 5A / 4B stepping after
 * Id alignment against direct evaluation; the row span against per-pixel
 * classification. Expected values come from the test's own cross products
 * and planes.
 */
#include <stdlib.h>

#include "board_priv.h"
#include "test_util.h"

static int64_t cross(const int p[2], const int q[2], int x, int y)
{
	return (int64_t)(q[0] - p[0]) * (y - p[1]) -
	       (int64_t)(q[1] - p[1]) * (x - p[0]);
}

static bool expect_drawn(int n, const int v[][2], uint32_t flags, int x,
			 int y)
{
	for (int k = 0; k < n; k++) {
		const int *p = v[k], *q = v[(k + 1) % n];
		int64_t s = cross(p, q, v[(k + 2) % n][0], v[(k + 2) % n][1]);
		int64_t g = cross(p, q, x, y) * (s > 0 ? 1 : -1);
		if (g > 0 || (g == 0 && (flags & (1u << k))))
			continue;
		return false;
	}
	return true;
}

static int clamp8(int64_t v)
{
	return v < 0 ? 0 : v > 255 ? 255 : (int)v;
}

static void check_poly(int path, int n, const int v[][2], uint32_t flags)
{
	tu_env t;
	tu_open(&t, (enum tb_path)path, true);
	/* r = 3x + 2y - 500, g = 40 flat, b = 300 - x (clamped); z exact */
	int rgb[3][3];
	uint32_t z[3];
	for (int k = 0; k < 3; k++) {
		rgb[k][0] = 3 * v[k][0] + 2 * v[k][1] - 500;
		rgb[k][1] = 40;
		rgb[k][2] = 300 - v[k][0];
		z[k] = 1000u * (uint32_t)v[k][0] + 7u * (uint32_t)v[k][1] + 12345u;
	}
	tb_emit_reg(&t.cb, TB_REG_WRITE_EN, TB_WE_DATA | TB_WE_Z);
	tb_emit_reg(&t.cb, TB_REG_TAG, 1);
	tu_emit_poly(&t.cb, n, v, flags, (const int (*)[3])rgb, z);
	tu_run(&t);
	int minx = 2000, maxx = -1, miny = 2000, maxy = -1;
	for (int k = 0; k < n; k++) {
		minx = v[k][0] < minx ? v[k][0] : minx;
		maxx = v[k][0] > maxx ? v[k][0] : maxx;
		miny = v[k][1] < miny ? v[k][1] : miny;
		maxy = v[k][1] > maxy ? v[k][1] : maxy;
	}
	int drawn = 0;
	for (int y = miny - 1; y <= maxy + 1; y++)
		for (int x = minx - 1; x <= maxx + 1; x++) {
			bool d = x >= minx && x <= maxx && y >= miny &&
				 y <= maxy && expect_drawn(n, v, flags, x, y);
			uint32_t want = d ? (uint32_t)clamp8(3 * x + 2 * y - 500) << 16 |
					    40u << 8 | (uint32_t)clamp8(300 - x)
					  : 0;
			uint32_t wz = d ? 1000u * (uint32_t)x + 7u * (uint32_t)y + 12345u
					: 0;
			drawn += d;
			if (tu_px(&t, t.rgba, x, y) != want || tu_px(&t, t.z, x, y) != wz)
				fail_msg("path %d %s flags %x: pixel %d,%d is %06x "
					 "z %u, want %06x z %u", path,
					 n == 3 ? "triangle" : "quad", flags, x, y,
					 tu_px(&t, t.rgba, x, y), tu_px(&t, t.z, x, y),
					 want, wz);
		}
	assert_true(drawn > 0);
	tu_close(&t);
}

static void test_triangles_and_quads(void **state)
{
	(void)state;
	const int tri[][3][2] = {
		{ { 100, 100 }, { 140, 110 }, { 110, 150 } },
		{ { 100, 100 }, { 110, 150 }, { 140, 110 } }, /* other winding */
		{ { 200, 50 }, { 260, 50 }, { 230, 90 } },    /* horizontal edge on a row */
		{ { 300, 300 }, { 301, 340 }, { 330, 302 } },
		{ { 50, 60 }, { 53, 61 }, { 51, 64 } },       /* small */
	};
	const int quad[][4][2] = {
		{ { 400, 400 }, { 440, 405 }, { 445, 450 }, { 395, 440 } },
		{ { 500, 100 }, { 500, 130 }, { 540, 130 }, { 540, 100 } },
	};
	for (int path = 0; path < 2; path++) {
		for (size_t k = 0; k < sizeof(tri) / sizeof(tri[0]); k++)
			for (uint32_t f = 0; f < 8; f += 7) /* no / all on-edges */
				check_poly(path, 3, tri[k], f);
		check_poly(path, 3, tri[2], 1); /* only the horizontal edge */
		for (size_t k = 0; k < sizeof(quad) / sizeof(quad[0]); k++) {
			check_poly(path, 4, quad[k], 0);
			check_poly(path, 4, quad[k], 0xf);
			check_poly(path, 4, quad[k], 0x5);
		}
	}
}

static void test_bbox_clips_and_ztest(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		tu_open(&t, (enum tb_path)path, true);
		/* an edge set covering everything, bbox 10x6 */
		tb_linfn all = { 0, 0, 1 }, zero = { 0, 0, 0 };
		tb_linfn e[3] = { all, all, all };
		tb_linfn r = { 0, 0, 200ll << 16 };
		tb_linfn z = { 0, 1ll << 16, 0 }; /* z = y */
		tb_emit_reg(&t.cb, TB_REG_CLEAR_Z, 5);
		tb_emit_clear(&t.cb, TB_CLEAR_DEPTH, 0, 0, 64, 64);
		tb_emit_reg(&t.cb, TB_REG_ZFUNC, TB_Z_LESS);
		tu_run(&t);
		tb_stats_reset(t.b);
		tb_emit_polygon(&t.cb, 0, 20, 2, 10, 6, e, 3, &r, &zero, &zero, &z);
		tu_run(&t);
		for (int y = 0; y < 10; y++)
			for (int x = 18; x < 32; x++) {
				bool d = x >= 20 && x < 30 && y >= 2 && y < 5;
				assert_int_equal(tu_px(&t, t.rgba, x, y),
						 d ? 200u << 16 : 0);
				assert_int_equal(tu_px(&t, t.z, x, y), 5);
			}
		tb_stats st;
		tb_stats_get(t.b, &st);
		uint64_t sum = 0;
		for (int i = 0; i < TB_NUM_IPES; i++)
			sum += st.ipe_pixels[i];
		assert_int_equal(sum, 30);
		tu_close(&t);
	}
}

static void test_interleaved_stepping(void **state)
{
	(void)state;
	srand(3);
	for (int k = 0; k < 2000; k++) {
		tb_linfn f = { (int64_t)(rand() % 200001) - 100000,
			       (int64_t)(rand() % 200001) - 100000,
			       (int64_t)rand() * 1000 - 500000000000ll };
		int x0 = rand() % 1200, y0 = rand() % 1000;
		struct ipe_interp ip;
		interp_start(&ip, &f, x0, y0);
		int x = x0, y = y0;
		for (int s = 0; s < 20; s++) {
			if (rand() % 2) {
				int d = rand() % 2 ? 1 : -1;
				ip.v += d * ip.a5;
				x += 5 * d;
			} else {
				ip.v += ip.b4;
				y += 4;
			}
			assert_true(ip.v == f.a * x + f.b * y + f.c);
		}
	}
}

static void test_row_span_matches_pixels(void **state)
{
	(void)state;
	srand(5);
	for (int k = 0; k < 3000; k++) {
		struct tb_instr in = { .op = TB_OP_TRIANGLE };
		in.flags = (uint32_t)(rand() % 8);
		in.u.poly.nedges = 3;
		for (int e = 0; e < 3; e++) {
			in.u.poly.edge[e].a = rand() % 41 - 20;
			in.u.poly.edge[e].b = rand() % 41 - 20;
			in.u.poly.edge[e].c = rand() % 4001 - 2000;
		}
		int y = rand() % 100, lo = rand() % 100, hi = lo + rand() % 100;
		int x0 = -1, x1 = -2;
		bool any = interp_row_span(&in, y, lo, hi, &x0, &x1);
		for (int x = lo; x <= hi; x++) {
			int64_t ev[3];
			for (int e = 0; e < 3; e++)
				ev[e] = interp_eval(&in.u.poly.edge[e], x, y);
			bool d = interp_drawable(ev, 3, in.flags);
			assert_int_equal(d, any && x >= x0 && x <= x1);
		}
	}
}

static void test_color_and_depth_clamps(void **state)
{
	(void)state;
	assert_int_equal(interp_color(-1), 0);
	assert_int_equal(interp_color(0x7fffff), 127);
	assert_int_equal(interp_color(300ll << 16), 255);
	assert_int_equal(interp_depth(-5), 0);
	assert_int_equal(interp_depth(0x1234567890ll), 0x123456);
	assert_int_equal(interp_depth(1ll << 50), 0xffffffffu);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_triangles_and_quads),
		cmocka_unit_test(test_bbox_clips_and_ztest),
		cmocka_unit_test(test_interleaved_stepping),
		cmocka_unit_test(test_row_span_matches_pixels),
		cmocka_unit_test(test_color_and_depth_clamps),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

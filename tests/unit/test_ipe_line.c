/*
 * POLYLINE (§4.1, §4.4, Figure 10): lines drawn by the normalised edge
 * function. The expected pixels come from the geometry computed here: a
 * width-W line has W pixels on every major-axis step, each within W / 2
 * (plus rounding) of the ideal line; depth cueing scales by the table
 * entry of z's high byte; anti-aliased intensity falls monotonically with
 * the distance to the centre line and, in the endpoint regions, with the
 * distance to the endpoint; the style follows the pattern array's row 0
 * with its offset and repeat count. Both paths; bad packets get their
 * named errors.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"

static const int white[3] = { 255, 255, 255 };

static void line(tu_env *t, uint32_t flags, uint32_t style, uint32_t filter,
		 int x0, int y0, int x1, int y1, uint32_t z0, uint32_t z1)
{
	tb_line_seg s;
	double grow = (1 << TB_POLYLINE_WIDTH(flags)) / 2.0 + 1 +
		      filter / 65536.0;
	tb_line_setup(&s, x0, y0, x1, y1, grow, white, white, z0, z1);
	tb_emit_polyline(&t->cb, flags, style, filter, &s, 1);
}

static void test_widths(void **state)
{
	(void)state;
	/* x-major slope 3/10, y-major slope 10/7, a horizontal line */
	static const int ln[][4] = { { 20, 40, 120, 70 }, { 300, 20, 370, 120 },
				     { 500, 60, 600, 60 } };
	for (int path = 0; path < 2; path++)
		for (uint32_t code = 0; code < 3; code++) {
			tu_env t;
			tu_open(&t, (enum tb_path)path, false);
			for (int k = 0; k < 3; k++)
				line(&t, code, 0, 0, ln[k][0], ln[k][1], ln[k][2],
				     ln[k][3], 0, 0);
			tu_run(&t);
			int W = 1 << code;
			for (int k = 0; k < 3; k++) {
				int x0 = ln[k][0], y0 = ln[k][1];
				int x1 = ln[k][2], y1 = ln[k][3];
				bool ymaj = abs(y1 - y0) > abs(x1 - x0);
				int m0 = ymaj ? y0 : x0, m1 = ymaj ? y1 : x1;
				for (int m = m0; m <= m1; m++) {
					/* the ideal minor coordinate */
					double q = ymaj ? x0 + (double)(m - y0) *
							  (x1 - x0) / (y1 - y0)
							: y0 + (double)(m - x0) *
							  (y1 - y0) / (x1 - x0);
					int n = 0;
					for (int c = (int)q - 8; c <= (int)q + 8;
					     c++) {
						int x = ymaj ? c : m, y = ymaj ? m : c;
						if (tu_px(&t, t.rgba, x, y) == 0)
							continue;
						n++;
						if (fabs(c - q) > W / 2.0 + 0.01)
							fail_msg("width %d line %d "
								 "pixel %d,%d is %.2f "
								 "from the line", W, k,
								 x, y, fabs(c - q));
					}
					/* the ends are cut perpendicular to
					 * the line (the paper's "triangular
					 * notch"): the steps there may have
					 * fewer pixels */
					bool inner = m - m0 > W && m1 - m > W;
					if (inner ? n != W : n < 1 || n > W)
						fail_msg("width %d line %d path %d: "
							 "%d pixels on step %d, "
							 "want %s%d", W, k, path, n,
							 m, inner ? "" : "1..", W);
				}
				/* nothing beyond the endpoints */
				int bx = ymaj ? x1 : x1 + 1, by = ymaj ? y1 + 1 : y1;
				assert_int_equal(tu_px(&t, t.rgba, bx, by), 0);
			}
			tu_close(&t);
		}
}

static int load_depthcue(tu_env *t, uint32_t (*f)(uint32_t hi, uint32_t lo))
{
	char err[160];
	int tq = tb_quadrant_alloc(t->b, TB_QUAD_TABLE, -1, err, sizeof(err));
	assert_true(tq >= 0);
	uint32_t *d;
	uint32_t off = tb_data_alloc(&t->cb, 65536 * 4, (void **)&d);
	for (uint32_t i = 0; i < 65536; i++)
		d[i] = f(i >> 8, i & 0xff);
	tb_emit_table_load(&t->cb, TB_TABLE_DEPTHCUE, 0, tq, 256, 512, off);
	tu_run(t);
	return tq;
}

/* depth cue: 255 - z's high byte; filter: a 1.5-pixel cone (lo in 1/16
 * pixel) */
static uint32_t cue(uint32_t hi, uint32_t lo)
{
	int v = (255 - (int)hi) * (24 - (int)lo) / 24;
	return v < 0 ? 0 : (uint32_t)v;
}

static void test_depth_cue(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		tu_open(&t, (enum tb_path)path, false);
		load_depthcue(&t, cue);
		/* z from 0 (near) to 0xff000000 (far) over 100 pixels */
		line(&t, TB_POLYLINE_DEPTHCUE, 0, 0, 10, 10, 110, 10, 0,
		     0xff000000u);
		tu_run(&t);
		for (int x = 10; x <= 110; x++) {
			/* z here and the entry for its high byte */
			uint32_t z = (uint32_t)((uint64_t)0xff000000u *
						(uint64_t)(x - 10) / 100);
			uint32_t hi = z >> 24, in = cue(hi, 0);
			uint32_t c = (255 * in + 127) / 255;
			uint32_t got = tu_px(&t, t.rgba, x, 10);
			/* z's interpolation may round one step either way */
			uint32_t c1 = hi ? (255 * cue(hi - 1, 0) + 127) / 255 : c;
			uint32_t c2 = hi < 255 ? (255 * cue(hi + 1, 0) + 127) / 255
					       : c;
			uint32_t g = got & 0xff;
			if (got != (g * 0x010101u) || (g != c && g != c1 && g != c2))
				fail_msg("depth-cued pixel %d is %06x, want grey "
					 "%02x (z %08x)", x, got, c, z);
		}
		assert_int_equal(tu_px(&t, t.rgba, 10, 10), 0xffffff);
		assert_int_equal(tu_px(&t, t.rgba, 110, 10), 0);
		tu_close(&t);
	}
}

static void test_antialiased(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		tu_open(&t, (enum tb_path)path, false);
		load_depthcue(&t, cue);
		/* x-major, slope 1/4, filter radius 1.5 pixels */
		const int x0 = 40, y0 = 100, x1 = 120, y1 = 120;
		line(&t, TB_POLYLINE_AA | TB_POLYLINE_AA_ALPHA, 0, 3u << 15, x0,
		     y0, x1, y1, 0, 0);
		tu_run(&t);
		double len = hypot(x1 - x0, y1 - y0);
		double nx = -(y1 - y0) / len, ny = (x1 - x0) / len;
		double ux = (x1 - x0) / len, uy = (y1 - y0) / len;
		/* body: intensity falls with the perpendicular distance */
		for (int x = x0 + 2; x <= x1 - 2; x++) {
			double yc = y0 + (double)(x - x0) * (y1 - y0) / (x1 - x0);
			int prev = 256;
			double pd = -1;
			/* pixels by increasing distance on each side */
			for (int side = -1; side <= 1; side += 2) {
				prev = 256;
				pd = -1;
				for (int k = 0; k < 4; k++) {
					int y = side < 0 ? (int)floor(yc) - k
							 : (int)floor(yc) + 1 + k;
					double dist = fabs((x - x0) * nx +
							   (y - y0) * ny);
					uint32_t px = tu_px(&t, t.rgba, x, y);
					int in = (int)(px >> 24);
					assert_int_equal(px & 0xffffff,
							 (uint32_t)in * 0x010101u);
					assert_true(dist > pd);
					if (in > prev)
						fail_msg("AA pixel %d,%d intensity %d "
							 "above %d nearer the line",
							 x, y, in, prev);
					if (dist >= 1.5 + 0.02 && in != 0)
						fail_msg("AA pixel %d,%d at %.2f is "
							 "lit (%d)", x, y, dist, in);
					if (dist < 1.3 && in == 0)
						fail_msg("AA pixel %d,%d at %.2f is "
							 "dark", x, y, dist);
					prev = in;
					pd = dist;
				}
			}
		}
		/* Figure 10: beyond an endpoint the intensity follows the
		 * radial distance to it, so it falls along the line's
		 * direction and is lit only within the filter radius */
		int prev = 256;
		for (int k = 1; k <= 3; k++) {
			int x = x1 + k, y = y1; /* ahead of the end */
			double along = (x - x1) * ux + (y - y1) * uy;
			double perp = fabs((x - x0) * nx + (y - y0) * ny);
			int in = (int)(tu_px(&t, t.rgba, x, y) >> 24);
			assert_true(in <= prev);
			double rad = hypot(along, perp);
			if (rad > 1.5 * 1.1 && in != 0)
				fail_msg("endpoint pixel %d,%d radial %.2f lit %d",
					 x, y, rad, in);
			prev = in;
		}
		/* the endpoint itself is lit at full intensity */
		assert_int_equal(tu_px(&t, t.rgba, x1, y1) >> 24, 255);
		/* behind the start, same rule */
		assert_true(tu_px(&t, t.rgba, x0 - 1, y0) >> 24 <
			    tu_px(&t, t.rgba, x0, y0) >> 24);
		assert_int_equal(tu_px(&t, t.rgba, x0 - 3, y0), 0);
		tu_close(&t);
	}
}

static void test_style(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		char err[160];
		tu_open(&t, (enum tb_path)path, false);
		int tq = tb_quadrant_alloc(t.b, TB_QUAD_TABLE, -1, err,
					   sizeof(err));
		uint32_t *d;
		uint32_t off = tb_data_alloc(&t.cb, 4096, (void **)&d);
		memset(d, 0, 4096);
		d[0] = d[1] = d[2] = 1; /* row 0: on on on off off */
		tb_emit_table_load(&t.cb, TB_TABLE_PATTERN, 6, tq, 0, 0, off);
		line(&t, TB_POLYLINE_STYLE, TB_POLYLINE_STYLE_WORD(6, 2, 5), 0,
		     30, 50, 90, 50, 0, 0);
		tu_run(&t);
		for (int x = 30; x <= 90; x++) {
			bool on = ((x - 30) + 2) % 5 < 3;
			assert_int_equal(tu_px(&t, t.rgba, x, 50) != 0, on);
		}
		tu_close(&t);
	}
}

/* the COMPACT layout carries the same segment: the same pixels */
static void test_compact_layout(void **state)
{
	(void)state;
	tu_env t[2];
	for (int k = 0; k < 2; k++) {
		tu_open(&t[k], TB_PATH_FAST, false);
		load_depthcue(&t[k], cue);
		for (int i = 0; i < 12; i++) {
			tb_line_seg s;
			int c0[3] = { 255, 20 * i, 0 }, c1[3] = { 0, 90, 255 };
			tb_line_setup(&s, 600 + 37 * i % 50, 300 + 11 * i,
				      640 - 13 * i, 400 - 7 * i, 3.5, c0, c1,
				      77u << 24, 200u << 24);
			tb_emit_polyline(&t[k].cb, TB_POLYLINE_DEPTHCUE |
					 TB_POLYLINE_AA |
					 (k ? TB_POLYLINE_COMPACT : 0), 0,
					 3u << 15, &s, 1);
		}
		tu_run(&t[k]);
	}
	assert_int_equal(t[1].cb.ncmd, 0);
	assert_memory_equal(tb_quadrant_data(t[0].b, t[0].rgba),
			    tb_quadrant_data(t[1].b, t[1].rgba),
			    (size_t)TB_QUAD_W * TB_QUAD_H * 4);
	tb_stats s0, s1;
	tb_stats_get(t[0].b, &s0);
	tb_stats_get(t[1].b, &s1);
	/* 46 - 26 words fewer per segment */
	assert_int_equal(s0.cmd_words - s1.cmd_words, 12 * 20);
	assert_true(s0.ipe_pixels[3] > 0);
	for (int k = 0; k < 2; k++)
		tu_close(&t[k]);
}

/* Figure 11: an AA square outline; near each corner the filter index is
 * the min of the two edges' distances inside, the max outside, so the
 * corners are neither brighter nor cut */
static uint32_t cone2(uint32_t hi, uint32_t lo)
{
	(void)hi;
	return lo >= 32 ? 0 : 255 * (32 - lo) / 32;
}

static void test_outline_corners(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		tu_open(&t, (enum tb_path)path, false);
		load_depthcue(&t, cone2);
		int v[4][2] = { { 20, 20 }, { 20, 60 }, { 60, 60 }, { 60, 20 } };
		tb_line_seg seg[4];
		for (int k = 0; k < 4; k++)
			tb_outline_setup(&seg[k], v[(k + 3) % 4], v[k],
					 v[(k + 1) % 4], v[(k + 2) % 4], 3, white, 0);
		/* the interior is positive for this winding */
		assert_true(seg[0].d.a * 40 + seg[0].d.b * 40 + seg[0].d.c > 0);
		tb_emit_polyline(&t.cb, TB_POLYLINE_AA | TB_POLYLINE_OUTLINE, 0,
				 2u << 16, seg, 4);
		tu_run(&t);
		for (int y = 16; y <= 28; y++)
			for (int x = 16; x <= 28; x++) {
				/* signed distances to the top and left edges */
				int dt = y - 20, dl = x - 20, dist;
				if (dt >= 0 && dl >= 0)
					dist = dt < dl ? dt : dl;
				else if (dt < 0 && dl < 0)
					dist = -dt > -dl ? -dt : -dl;
				else
					dist = dt < 0 ? -dt : -dl;
				uint32_t in = cone2(0, (uint32_t)(16 * dist) > 255
							 ? 255 : (uint32_t)(16 * dist));
				uint32_t c = (255 * in + 127) / 255;
				uint32_t got = tu_px(&t, t.rgba, x, y);
				if (got != c * 0x010101u)
					fail_msg("outline path %d pixel %d,%d is "
						 "%06x, want grey %02x (distance %d)",
						 path, x, y, got, c, dist);
			}
		tu_close(&t);
	}
}

static void test_bad_polylines(void **state)
{
	(void)state;
	tu_env t;
	tu_open(&t, TB_PATH_FAST, false);
	line(&t, 3, 0, 0, 10, 10, 20, 20, 0, 0);
	tb_status st = tu_run_fail(&t, TB_ERR_PARAM);
	assert_string_equal(st.message, "packet 0 (POLYLINE) at offset 0x0: "
			    "line width code 3 (codes 0, 1, 2 are widths 1, 2, 4)");
	line(&t, TB_POLYLINE_DEPTHCUE, 0, 0, 10, 10, 20, 20, 0, 0);
	st = tu_run_fail(&t, TB_ERR_TABLE);
	assert_string_equal(st.message, "packet 0 (POLYLINE) at offset 0x0: "
			    "depth-cue/filter table 0 is not loaded");
	line(&t, TB_POLYLINE_AA, 0, 0, 10, 10, 20, 20, 0, 0);
	st = tu_run_fail(&t, TB_ERR_PARAM);
	assert_string_equal(st.message, "packet 0 (POLYLINE) at offset 0x0: "
			    "AA filter radius 0x0 out of range (0, 4 pixels]");
	line(&t, TB_POLYLINE_STYLE, TB_POLYLINE_STYLE_WORD(2, 0, 0), 0, 10, 10,
	     20, 20, 0, 0);
	st = tu_run_fail(&t, TB_ERR_PARAM);
	assert_string_equal(st.message, "packet 0 (POLYLINE) at offset 0x0: "
			    "line style pattern 2 offset 0 repeat 0 out of range "
			    "(0..7, 0..31, 1..32)");
	tb_line_seg s;
	tb_line_setup(&s, 10, 10, 20, 20, 2, white, white, 0, 0);
	s.d.a *= 2;
	tb_emit_polyline(&t.cb, 0, 0, 0, &s, 1);
	st = tu_run_fail(&t, TB_ERR_PARAM);
	assert_string_equal(st.message, "packet 0 (POLYLINE) at offset 0x0: "
			    "segment 0 distance function not normalised (A "
			    "-92682, B 46341; A^2 + B^2 must be 2^32)");
	tb_line_setup(&s, 10, 10, 20, 20, 2, white, white, 0, 0);
	s.w = 2000;
	tb_emit_polyline(&t.cb, 0, 0, 0, &s, 1);
	st = tu_run_fail(&t, TB_ERR_COORD);
	assert_string_equal(st.message, "packet 0 (POLYLINE) at offset 0x0: "
			    "segment 0 bounding box 8,8 2000x15 beyond quadrant");
	/* the board still draws */
	line(&t, 0, 0, 0, 10, 10, 20, 10, 0, 0);
	tu_run(&t);
	assert_int_equal(tu_px(&t, t.rgba, 15, 10), 0xffffff);
	tu_close(&t);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_widths),
		cmocka_unit_test(test_depth_cue),
		cmocka_unit_test(test_antialiased),
		cmocka_unit_test(test_style),
		cmocka_unit_test(test_compact_layout),
		cmocka_unit_test(test_outline_corners),
		cmocka_unit_test(test_bad_polylines),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

/*
 * The draw_compute shading modes of ISA 2 polygons (§4.2, §4.6, §2.3):
 * 12-bit pseudo colour through a 4096 x 24 table chosen among sixteen in
 * one quadrant, the 2D lookup of two interpolated attributes, and the
 * alpha attribute written to bits 24-31. Expected pixels come from the
 * linear functions evaluated here and the tables the test wrote; both
 * paths are run, and the bad mode words get their named errors.
 */
#include <string.h>

#include "test_util.h"

#define X0 10
#define Y0 12
#define X1 140
#define Y1 90

static void rect_edges(tb_linfn e[4])
{
	e[0] = (tb_linfn){ 1, 0, -X0 };
	e[1] = (tb_linfn){ -1, 0, X1 };
	e[2] = (tb_linfn){ 0, 1, -Y0 };
	e[3] = (tb_linfn){ 0, -1, Y1 };
}

static int64_t eval(const tb_linfn *f, int x, int y)
{
	return f->a * x + f->b * y + f->c;
}

static int64_t fl(int64_t v, int s) /* floor(v / 2^s) */
{
	int64_t d = (int64_t)1 << s;
	return v >= 0 ? v / d : -((-v + d - 1) / d);
}

static uint32_t clampu(int64_t v, int64_t max)
{
	return v < 0 ? 0 : v > max ? (uint32_t)max : (uint32_t)v;
}

static int table_quad(tu_env *t)
{
	char err[160];
	int q = tb_quadrant_alloc(t->b, TB_QUAD_TABLE, -1, err, sizeof(err));
	assert_true(q >= 0);
	return q;
}

static uint32_t colour_of(uint32_t table, uint32_t i)
{
	return tu_hash(table * 65536u + i) & 0xffffffu;
}

static void test_pseudo_colour(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		tu_open(&t, (enum tb_path)path, false);
		int tq = table_quad(&t);
		/* sixteen tables in one quadrant, 64 x 64 words each */
		for (uint32_t k = 0; k < 16; k++) {
			uint32_t *d;
			uint32_t off = tb_data_alloc(&t.cb, 4096 * 4, (void **)&d);
			for (uint32_t i = 0; i < 4096; i++)
				d[i] = colour_of(k, i);
			tb_emit_table_load(&t.cb, TB_TABLE_PSEUDO, k, tq,
					   64 * (int)(k % 8), 64 * (int)(k / 8),
					   off);
		}
		tu_run(&t);
		tb_linfn e[4];
		rect_edges(e);
		/* a 12-bit ramp: index 4095 * (x - X0) / 130 plus a y slope,
		 * below 0 and above 4095 at the ends (clamped) */
		tb_linfn r = { 33 << 12, 7 << 12, -(int64_t)(400 << 12) };
		for (uint32_t k = 3; k < 16; k += 11) {
			tb_emit_polygon_ext(&t.cb, 0xf, TB_SHADE_PSEUDO |
					    TB_POLY_MODE_PSEUDO_TABLE(k), X0, Y0,
					    X1 - X0 + 1, Y1 - Y0 + 1, e, 4, &r,
					    NULL, NULL, NULL, NULL);
			tu_run(&t);
			for (int y = Y0; y <= Y1; y++)
				for (int x = X0; x <= X1; x++) {
					uint32_t i = clampu(fl(eval(&r, x, y), 12),
							    4095);
					uint32_t want = colour_of(k, i);
					uint32_t got = tu_px(&t, t.rgba, x, y);
					if (got != want)
						fail_msg("pseudo table %u path %d "
							 "pixel %d,%d %06x, want "
							 "entry %u = %06x", k, path,
							 x, y, got, i, want);
				}
		}
		tb_stats s;
		tb_stats_get(t.b, &s);
		assert_int_equal(s.pce_runs[TB_PCE_DRAW_PSEUDO], 2);
		tu_close(&t);
	}
}

static void test_lookup2d_and_alpha(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		tu_open(&t, (enum tb_path)path, false);
		int tq = table_quad(&t);
		uint32_t *d;
		uint32_t off = tb_data_alloc(&t.cb, 65536 * 4, (void **)&d);
		for (uint32_t i = 0; i < 65536; i++)
			d[i] = colour_of(99, i);
		tb_emit_table_load(&t.cb, TB_TABLE_LOOKUP2D, 0, tq, 512, 256, off);
		tu_run(&t);
		tb_linfn e[4];
		rect_edges(e);
		/* temperature along x, pressure along y, alpha a diagonal */
		tb_linfn u = { 2 << 16, 0, -(int64_t)(20 << 16) };
		tb_linfn v = { 1 << 15, 3 << 16, -(int64_t)(30 << 16) };
		tb_linfn a = { 1 << 16, 1 << 16, 0 };
		tb_emit_polygon_ext(&t.cb, 0xf, TB_SHADE_LOOKUP2D |
				    TB_POLY_MODE_ALPHA, X0, Y0, X1 - X0 + 1,
				    Y1 - Y0 + 1, e, 4, &u, &v, NULL, NULL, &a);
		tu_run(&t);
		for (int y = Y0; y <= Y1; y++)
			for (int x = X0; x <= X1; x++) {
				uint32_t ui = clampu(fl(eval(&u, x, y), 16), 255);
				uint32_t vi = clampu(fl(eval(&v, x, y), 16), 255);
				uint32_t ai = clampu(fl(eval(&a, x, y), 16), 255);
				uint32_t want = colour_of(99, vi << 8 | ui) |
						ai << 24;
				uint32_t got = tu_px(&t, t.rgba, x, y);
				if (got != want)
					fail_msg("2D lookup path %d pixel %d,%d "
						 "%08x, want %08x", path, x, y,
						 got, want);
			}
		/* RGB shading with alpha: the ISA 1 colours, alpha on top */
		tb_linfn r = { 1 << 16, 0, 0 }, g = { 0, 1 << 16, 0 },
			 b = { 0, 0, 77 << 16 };
		tb_emit_polygon_ext(&t.cb, 0xf, TB_SHADE_RGB | TB_POLY_MODE_ALPHA,
				    X0, Y0, X1 - X0 + 1, Y1 - Y0 + 1, e, 4, &r,
				    &g, &b, NULL, &a);
		tu_run(&t);
		for (int y = Y0; y <= Y1; y += 3)
			for (int x = X0; x <= X1; x += 5) {
				uint32_t want = clampu(x + y, 255) << 24 |
						(uint32_t)x << 16 |
						(uint32_t)y << 8 | 77;
				assert_int_equal(tu_px(&t, t.rgba, x, y), want);
			}
		tu_close(&t);
	}
}

/* §4.2: 'on' pixels in the foreground colour, 'in' pixels shaded */
static void test_on_pixels_fg(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		tu_open(&t, (enum tb_path)path, false);
		tb_emit_reg(&t.cb, TB_REG_FG, 0xff00ff);
		tb_linfn e[4];
		rect_edges(e);
		tb_linfn r = { 1 << 16, 0, 0 }, g = { 0, 1 << 16, 0 };
		tb_emit_polygon_ext(&t.cb, 0xf, TB_SHADE_RGB | TB_POLY_MODE_ON_FG,
				    X0, Y0, X1 - X0 + 1, Y1 - Y0 + 1, e, 4, &r,
				    &g, NULL, NULL, NULL);
		tu_run(&t);
		for (int y = Y0; y <= Y1; y++)
			for (int x = X0; x <= X1; x++) {
				bool on = x == X0 || x == X1 || y == Y0 || y == Y1;
				uint32_t want = on ? 0xff00ffu
						   : (uint32_t)x << 16 |
							     (uint32_t)y << 8;
				if (tu_px(&t, t.rgba, x, y) != want)
					fail_msg("ON_FG path %d pixel %d,%d %06x, "
						 "want %06x", path, x, y,
						 tu_px(&t, t.rgba, x, y), want);
			}
		tu_close(&t);
	}
}

/* §4.5 with an interpolated source: a shaded, alpha-interpolated quad
 * composited OVER the destination under the visibility test */
static void test_over_interpolated(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		tu_open(&t, (enum tb_path)path, true);
		tu_pattern(&t, t.rgba, 9);
		tb_emit_reg(&t.cb, TB_REG_CLEAR_Z, 1000);
		tb_emit_clear(&t.cb, TB_CLEAR_DEPTH, 0, 0, 200, 200);
		tb_emit_reg(&t.cb, TB_REG_ZFUNC, TB_Z_LESS);
		tu_run(&t);
		uint32_t before[Y1 + 1][X1 + 1];
		for (int y = Y0; y <= Y1; y++)
			for (int x = X0; x <= X1; x++)
				before[y][x] = tu_px(&t, t.rgba, x, y);
		/* premultiplied: colour = alpha = 2 (x - X0), green 0; z =
		 * 1000 (x - 99) passes the LESS test against 1000 left of
		 * x 100 only */
		tb_linfn e[4];
		rect_edges(e);
		tb_linfn r = { 2 << 16, 0, -(int64_t)(2 * X0) * 65536 };
		tb_linfn a = r;
		tb_linfn z = { 1000 << 16, 0, -(int64_t)(99 * 1000) * 65536 };
		tb_emit_polygon_ext(&t.cb, 0xf, TB_SHADE_RGB | TB_POLY_MODE_ALPHA |
				    TB_POLY_MODE_OVER, X0, Y0, X1 - X0 + 1,
				    Y1 - Y0 + 1, e, 4, &r, NULL, NULL, &z, &a);
		tu_run(&t);
		for (int y = Y0; y <= Y1; y += 2)
			for (int x = X0; x <= X1; x++) {
				uint32_t d = before[y][x], got = tu_px(&t, t.rgba, x, y);
				if (x >= 100) { /* behind: untouched */
					assert_int_equal(got, d);
					continue;
				}
				uint32_t sa = clampu(2 * (x - X0), 255);
				uint32_t s = sa << 24 | sa << 16;
				uint32_t want = 0;
				for (int k = 0; k < 4; k++) {
					uint32_t sc = s >> (8 * k) & 0xff;
					uint32_t dc = d >> (8 * k) & 0xff;
					uint32_t v = (sc * 255 + dc * (255 - sa) + 127) /
						     255;
					want |= (v > 255 ? 255 : v) << (8 * k);
				}
				if (got != want)
					fail_msg("OVER path %d pixel %d,%d %08x, "
						 "want %08x", path, x, y, got, want);
			}
		tu_close(&t);
	}
}

static void test_bad_modes(void **state)
{
	(void)state;
	tu_env t;
	tu_open(&t, TB_PATH_FAST, false);
	tb_linfn e[4];
	rect_edges(e);
	tb_emit_polygon_ext(&t.cb, 0xf, 0x20000, X0, Y0, 5, 5, e, 4, NULL,
			    NULL, NULL, NULL, NULL);
	tb_status st = tu_run_fail(&t, TB_ERR_PARAM);
	assert_string_equal(st.message, "packet 0 (QUAD) at offset 0x0: "
			    "unknown polygon mode bits 0x20000");
	tb_emit_polygon_ext(&t.cb, 0xf, TB_POLY_MODE_PASS(7), X0, Y0, 5, 5, e,
			    4, NULL, NULL, NULL, NULL, NULL);
	st = tu_run_fail(&t, TB_ERR_PARAM);
	assert_string_equal(st.message, "packet 0 (QUAD) at offset 0x0: "
			    "unknown draw-phase operator 7");
	tb_emit_polygon_ext(&t.cb, 0xf, TB_SHADE_PSEUDO |
			    TB_POLY_MODE_PSEUDO_TABLE(9), X0, Y0, 5, 5, e, 4,
			    NULL, NULL, NULL, NULL, NULL);
	st = tu_run_fail(&t, TB_ERR_TABLE);
	assert_string_equal(st.message, "packet 0 (QUAD) at offset 0x0: "
			    "pseudo-colour table 9 is not loaded");
	tb_emit_polygon_ext(&t.cb, 0x7, TB_SHADE_LOOKUP2D, X0, Y0, 5, 5, e, 3,
			    NULL, NULL, NULL, NULL, NULL);
	st = tu_run_fail(&t, TB_ERR_TABLE);
	assert_string_equal(st.message, "packet 0 (TRIANGLE) at offset 0x0: "
			    "2D lookup table 0 is not loaded");
	/* an ISA 2 packet one word short */
	tb_emit_polygon_ext(&t.cb, 0x7, 0, X0, Y0, 5, 5, e, 3, NULL, NULL,
			    NULL, NULL, NULL);
	t.cb.cmd[0] = TB_HDR(TB_OP_TRIANGLE, 0x87, TB_POLY_EXT_WORDS(3) - 1);
	t.cb.ncmd--;
	st = tu_run_fail(&t, TB_ERR_LENGTH);
	assert_string_equal(st.message, "packet 0 (TRIANGLE) at offset 0x0: "
			    "length 53, TRIANGLE takes 54 words");
	tu_close(&t);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_pseudo_colour),
		cmocka_unit_test(test_lookup2d_and_alpha),
		cmocka_unit_test(test_on_pixels_fg),
		cmocka_unit_test(test_over_interpolated),
		cmocka_unit_test(test_bad_modes),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

/*
 * Tables in pixel memory (§3.2, §4.1-§4.6) and primitive patterning
 * (§4.4): TABLE_LOAD writes a table's entries into its footprint inside a
 * table quadrant (several tables share one), the IPEs generate the
 * x^2 + y^2 quadrant, PATTERN maps a 32 x 32 pattern array onto a
 * rectangle by offset and repeat count, and every bad table packet gets
 * its named error while the board keeps working. Expected values are
 * computed here from the rules of docs/isa.md; both paths are run.
 */
#include <string.h>

#include "test_util.h"

static int alloc_table_quad(tu_env *t)
{
	char err[160];
	int q = tb_quadrant_alloc(t->b, TB_QUAD_TABLE, -1, err, sizeof(err));
	if (q < 0)
		fail_msg("table quadrant: %s", err);
	return q;
}

/* n entries e(i) = f(i) into the data buffer; returns the offset */
static uint32_t put_entries(tb_cmdbuf *cb, uint32_t n,
			    uint32_t (*f)(uint32_t))
{
	uint32_t *d;
	uint32_t off = tb_data_alloc(cb, (size_t)n * 4, (void **)&d);
	for (uint32_t i = 0; i < n; i++)
		d[i] = f(i);
	return off;
}

static uint32_t inverse_entry(uint32_t i)
{
	return i ? (uint32_t)(((uint64_t)1 << 32) - 1) / i : 0xffffffffu;
}

static uint32_t pseudo_entry(uint32_t i)
{
	return tu_hash(i) & 0xffffffu;
}

static uint32_t shading_entry(uint32_t i)
{
	return (i * 37u) & 0xffffu;
}

static void test_load_and_share(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		tu_open(&t, (enum tb_path)path, false);
		int tq = alloc_table_quad(&t);
		/* three tables side by side in one quadrant */
		uint32_t o1 = put_entries(&t.cb, 4096, inverse_entry);
		uint32_t o2 = put_entries(&t.cb, 4096, pseudo_entry);
		uint32_t o3 = put_entries(&t.cb, 4096, shading_entry);
		tb_emit_table_load(&t.cb, TB_TABLE_INVERSE, 0, tq, 0, 0, o1);
		tb_emit_table_load(&t.cb, TB_TABLE_PSEUDO, 3, tq, 64, 0, o2);
		tb_emit_table_load(&t.cb, TB_TABLE_SHADING, 15, tq, 64, 64, o3);
		tu_run(&t);
		for (uint32_t i = 0; i < 4096; i += 7) {
			int x = (int)(i % 64), y = (int)(i / 64);
			assert_int_equal(tu_px(&t, tq, x, y), inverse_entry(i));
			assert_int_equal(tu_px(&t, tq, 64 + x, y),
					 pseudo_entry(i));
			assert_int_equal(tu_px(&t, tq, 64 + x, 64 + y),
					 shading_entry(i));
		}
		assert_int_equal(tu_px(&t, tq, 128, 0), 0); /* untouched */
		tb_stats s;
		tb_stats_get(t.b, &s);
		assert_int_equal(s.instructions[TB_OP_TABLE_LOAD], 3);
		assert_int_equal(s.dma_bytes_in, 3 * 4096 * 4);
		uint64_t px = 0;
		for (int i = 0; i < TB_NUM_IPES; i++)
			px += s.ipe_pixels[i];
		assert_int_equal(px, 3 * 4096);
		/* each IPE owns 64/5 or so columns of 64 rows / 4 */
		assert_true(s.ipe_pixels[0] > 0);
		tu_close(&t);
	}
}

static void test_xy2_generated(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		tu_open(&t, (enum tb_path)path, false);
		int tq = alloc_table_quad(&t);
		tb_emit_table_load(&t.cb, TB_TABLE_XY2, 0, tq, 0, 0, 0);
		tu_run(&t);
		static const int pts[][2] = { { 0, 0 }, { 3, 4 }, { 1279, 1023 },
					      { 640, 17 }, { 1, 1000 } };
		for (size_t k = 0; k < sizeof(pts) / sizeof(pts[0]); k++) {
			uint32_t x = (uint32_t)pts[k][0], y = (uint32_t)pts[k][1];
			assert_int_equal(tu_px(&t, tq, (int)x, (int)y),
					 x * x + y * y);
		}
		tb_stats s;
		tb_stats_get(t.b, &s);
		assert_int_equal(s.pce_runs[TB_PCE_TABLE_GEN], 1);
		/* a 1280 x 1024 quadrant: 256 x 256 pixels per IPE */
		for (int i = 0; i < TB_NUM_IPES; i++)
			assert_int_equal(s.ipe_pixels[i], 256 * 256);
		assert_int_equal(s.dma_bytes_in, 0);
		tu_close(&t);
	}
}

static uint32_t pattern_entry(uint32_t i)
{
	uint32_t x = i % 32, y = i / 32;
	return ((x ^ y) & 3) == 0 ? 0 : 0x010203u * (x + 1) + y;
}

static void test_pattern_styles(void **state)
{
	(void)state;
	const uint32_t fg = 0xabcdef, bg = 0x123456;
	for (int path = 0; path < 2; path++) {
		for (int style = 0; style < TB_PATTERN_STYLE_COUNT; style++) {
			tu_env t;
			tu_open(&t, (enum tb_path)path, false);
			int tq = alloc_table_quad(&t);
			tu_pattern(&t, t.rgba, 5);
			uint32_t o = put_entries(&t.cb, 1024, pattern_entry);
			tb_emit_table_load(&t.cb, TB_TABLE_PATTERN, 2, tq, 320,
					   96, o);
			tb_emit_reg(&t.cb, TB_REG_FG, fg);
			tb_emit_reg(&t.cb, TB_REG_BG, bg);
			const int X = 101, Y = 57, W = 77, H = 45;
			const uint32_t ox = 5, oy = 30, rx = 13, ry = 32;
			/* the destination before, to check transparent pixels */
			static uint32_t before[45][77];
			uint32_t outside = tu_px(&t, t.rgba, X + W, Y);
			for (int y = 0; y < H; y++)
				for (int x = 0; x < W; x++)
					before[y][x] = tu_px(&t, t.rgba, X + x,
							     Y + y);
			tb_emit_pattern(&t.cb, (enum tb_pattern_style)style, X,
					Y, W, H, 2, ox, oy, rx, ry);
			tu_run(&t);
			for (int y = 0; y < H; y++) {
				for (int x = 0; x < W; x++) {
					uint32_t px = ((uint32_t)(X + x) + ox) % rx;
					uint32_t py = ((uint32_t)(Y + y) + oy) % ry;
					uint32_t p = pattern_entry(py * 32 + px);
					uint32_t want =
						style == TB_PATTERN_TILED ? p
						: p ? fg
						: style == TB_PATTERN_STIPPLED
							? before[y][x] : bg;
					uint32_t got = tu_px(&t, t.rgba, X + x,
							     Y + y);
					if (got != want)
						fail_msg("PATTERN style %d path "
							 "%d pixel %d,%d is "
							 "%06x, want %06x",
							 style, path, X + x,
							 Y + y, got, want);
				}
			}
			/* the pixel just outside is untouched */
			assert_int_equal(tu_px(&t, t.rgba, X + W, Y), outside);
			tu_close(&t);
		}
	}
}

static void expect_error(tu_env *t, enum tb_error err, const char *msg)
{
	tb_status st = tu_run_fail(t, err);
	assert_string_equal(st.message, msg);
	/* the board keeps working */
	tb_emit_reg(&t->cb, TB_REG_FG, 0x777777);
	tb_emit_fill_rect(&t->cb, 0, 0, 1, 1);
	tu_run(t);
	assert_int_equal(tu_px(t, t->rgba, 0, 0), 0x777777);
}

static void test_bad_tables(void **state)
{
	(void)state;
	tu_env t;
	tu_open(&t, TB_PATH_FAST, false);
	int tq = alloc_table_quad(&t);
	uint32_t o = put_entries(&t.cb, 4096, pseudo_entry);
	tb_emit_table_load(&t.cb, TB_TABLE_PSEUDO, 16, tq, 0, 0, o);
	expect_error(&t, TB_ERR_TABLE, "packet 0 (TABLE_LOAD) at offset 0x0: "
		     "pseudo-colour table slot 16 out of range 0..15");
	o = put_entries(&t.cb, 4096, pseudo_entry);
	tb_emit_table_load(&t.cb, (enum tb_table_kind)12, 0, tq, 0, 0, o);
	expect_error(&t, TB_ERR_PARAM, "packet 0 (TABLE_LOAD) at offset 0x0: "
		     "unknown table kind 12");
	o = put_entries(&t.cb, 4096, pseudo_entry);
	tb_emit_table_load(&t.cb, TB_TABLE_PSEUDO, 0, t.rgba, 0, 0, o);
	expect_error(&t, TB_ERR_QUADRANT, "packet 0 (TABLE_LOAD) at offset "
		     "0x0: quadrant 0 is not a table quadrant (allocated as "
		     "use 0)");
	o = put_entries(&t.cb, 4096, pseudo_entry);
	tb_emit_table_load(&t.cb, TB_TABLE_PSEUDO, 0, 9, 0, 0, o);
	expect_error(&t, TB_ERR_QUADRANT, "packet 0 (TABLE_LOAD) at offset "
		     "0x0: table quadrant 9 is not an allocated quadrant");
	o = put_entries(&t.cb, 4096, pseudo_entry);
	tb_emit_table_load(&t.cb, TB_TABLE_PSEUDO, 0, tq, 1250, 0, o);
	expect_error(&t, TB_ERR_COORD, "packet 0 (TABLE_LOAD) at offset 0x0: "
		     "table footprint 1250,0 64x64 beyond quadrant");
	o = put_entries(&t.cb, 4096, inverse_entry); /* > 24 bits */
	tb_emit_table_load(&t.cb, TB_TABLE_PSEUDO, 0, tq, 0, 0, o);
	expect_error(&t, TB_ERR_TABLE, "packet 0 (TABLE_LOAD) at offset 0x0: "
		     "pseudo-colour table entry 0 value 0xffffffff exceeds 24 "
		     "bits");
	o = put_entries(&t.cb, 4000, pseudo_entry); /* short data */
	tb_emit_table_load(&t.cb, TB_TABLE_PSEUDO, 0, tq, 0, 0, o);
	expect_error(&t, TB_ERR_DATA_REF, "packet 0 (TABLE_LOAD) at offset "
		     "0x0: table entries bytes 0x0..0x3fff beyond the "
		     "16000-byte data buffer");
	tb_emit_table_load(&t.cb, TB_TABLE_XY2, 0, tq, 0, 0, 64);
	expect_error(&t, TB_ERR_PARAM, "packet 0 (TABLE_LOAD) at offset 0x0: "
		     "the x^2+y^2 table is generated by the IPEs: offset must "
		     "be 0, not 64");
	/* patterns: not loaded, out of range, bad offset / repeat / style */
	tb_emit_pattern(&t.cb, TB_PATTERN_TILED, 0, 0, 8, 8, 5, 0, 0, 8, 8);
	expect_error(&t, TB_ERR_TABLE, "packet 0 (PATTERN) at offset 0x0: "
		     "pattern table 5 is not loaded");
	tb_emit_pattern(&t.cb, TB_PATTERN_TILED, 0, 0, 8, 8, 8, 0, 0, 8, 8);
	expect_error(&t, TB_ERR_TABLE, "packet 0 (PATTERN) at offset 0x0: "
		     "pattern array 8 out of range 0..7");
	tb_emit_pattern(&t.cb, TB_PATTERN_TILED, 0, 0, 8, 8, 0, 32, 0, 8, 8);
	expect_error(&t, TB_ERR_PARAM, "packet 0 (PATTERN) at offset 0x0: "
		     "pattern offset 32,0 out of range 0..31");
	tb_emit_pattern(&t.cb, TB_PATTERN_TILED, 0, 0, 8, 8, 0, 0, 0, 0, 8);
	expect_error(&t, TB_ERR_PARAM, "packet 0 (PATTERN) at offset 0x0: "
		     "pattern repeat count 0x8 out of range 1..32");
	tb_emit_pattern(&t.cb, (enum tb_pattern_style)3, 0, 0, 8, 8, 0, 0, 0,
			8, 8);
	expect_error(&t, TB_ERR_PARAM, "packet 0 (PATTERN) at offset 0x0: "
		     "unknown pattern fill style 3");
	/* a table whose quadrant is freed is no longer loaded */
	o = put_entries(&t.cb, 1024, pattern_entry);
	tb_emit_table_load(&t.cb, TB_TABLE_PATTERN, 1, tq, 0, 0, o);
	tb_emit_pattern(&t.cb, TB_PATTERN_TILED, 0, 0, 8, 8, 1, 0, 0, 8, 8);
	tu_run(&t);
	tb_quadrant_free(t.b, tq);
	tb_emit_pattern(&t.cb, TB_PATTERN_TILED, 0, 0, 8, 8, 1, 0, 0, 8, 8);
	expect_error(&t, TB_ERR_TABLE, "packet 0 (PATTERN) at offset 0x0: "
		     "pattern table 1 is not loaded");
	tb_stats s;
	tb_stats_get(t.b, &s);
	assert_int_equal(s.errors, 14);
	tu_close(&t);
}

/* Eight pattern arrays each in its own table quadrant on the 256K board
 * (4 physical draw quadrants): drawing with them pages table quadrants in
 * and out (§6) and every one still draws its own pattern. */
static void test_tables_page(void **state)
{
	(void)state;
	tu_env t;
	tu_open(&t, TB_PATH_FAST, false);
	int tq[8];
	for (int k = 0; k < 8; k++) {
		tq[k] = alloc_table_quad(&t);
		uint32_t *d;
		uint32_t o = tb_data_alloc(&t.cb, 4096, (void **)&d);
		for (int i = 0; i < 1024; i++)
			d[i] = 0x100000u * (uint32_t)k + (uint32_t)i;
		tb_emit_table_load(&t.cb, TB_TABLE_PATTERN, (uint32_t)k, tq[k],
				   32 * k, 0, o);
	}
	tu_run(&t);
	for (int k = 7; k >= 0; k--)
		tb_emit_pattern(&t.cb, TB_PATTERN_TILED, 40 * k, 10, 32, 32,
				(uint32_t)k, 0, 0, 32, 32);
	tu_run(&t);
	for (int k = 0; k < 8; k++)
		for (int y = 0; y < 32; y += 5)
			for (int x = 0; x < 32; x += 3) {
				int X = 40 * k + x, Y = 10 + y;
				uint32_t i = (uint32_t)((Y % 32) * 32 + X % 32);
				assert_int_equal(tu_px(&t, t.rgba, X, Y),
						 0x100000u * (uint32_t)k + i);
			}
	tb_stats s;
	tb_stats_get(t.b, &s);
	assert_true(s.page_outs >= 8);
	assert_true(s.page_ins >= 8);
	tu_close(&t);
}

/* §6: a sphere with its shading tables in a fifth quadrant needs rgba,
 * z, x^2 + y^2, square root and shading quadrants at once: more than the
 * 256K board's four draw quadrants (a named error, nothing drawn); the
 * 1M board holds them (7 physical quadrants). Alternating with texture,
 * whose tables live elsewhere, pages quadrants in and out between
 * packets, and the statistics count it. */
static void sphere_tables(tu_env *t, int xy, int sq, int sh)
{
	uint32_t *d;
	tb_emit_table_load(&t->cb, TB_TABLE_XY2, 0, xy, 0, 0, 0);
	uint32_t off = tb_data_alloc(&t->cb, 4096 * 4, (void **)&d);
	for (uint32_t i = 0; i < 4096; i++)
		d[i] = i * 16;
	tb_emit_table_load(&t->cb, TB_TABLE_SQRT, 0, sq, 0, 0, off);
	off = tb_data_alloc(&t->cb, 4096 * 4, (void **)&d);
	for (uint32_t i = 0; i < 4096; i++)
		d[i] = i * 16;
	tb_emit_table_load(&t->cb, TB_TABLE_SHADING, 0, sh, 0, 0, off);
	tu_run(t);
}

static void test_quadrant_pressure(void **state)
{
	(void)state;
	double l[3] = { 0, 0, 1 };
	tb_sphere sp;
	tb_sphere_setup(&sp, 100, 100, 20, 1000, 100, l, l, 0xffffff, 0, 0);
	for (int vram = 0; vram < 2; vram++) {
		tb_config cfg;
		char err[160];
		tb_config_defaults(&cfg);
		cfg.vram = vram ? TB_VRAM_1M : TB_VRAM_256K;
		tu_env t;
		t.b = tb_board_create(&cfg, err, sizeof(err));
		assert_non_null(t.b);
		t.rgba = tb_quadrant_alloc(t.b, TB_QUAD_RGBA, -1, err, sizeof(err));
		t.z = tb_quadrant_alloc(t.b, TB_QUAD_Z, t.rgba, err, sizeof(err));
		int xy = alloc_table_quad(&t), sq = alloc_table_quad(&t);
		int sh = alloc_table_quad(&t);
		tb_cmdbuf_init(&t.cb);
		tb_emit_reg(&t.cb, TB_REG_DST_QUAD, (uint32_t)t.rgba);
		tb_emit_reg(&t.cb, TB_REG_Z_QUAD, (uint32_t)t.z);
		tb_emit_clear(&t.cb, TB_CLEAR_DEPTH, 0, 0, 200, 200);
		tb_emit_reg(&t.cb, TB_REG_ZFUNC, TB_Z_LEQUAL);
		tb_emit_reg(&t.cb, TB_REG_WRITE_EN, TB_WE_DATA | TB_WE_Z);
		tu_run(&t);
		sphere_tables(&t, xy, sq, sh);
		tb_stats_reset(t.b);
		tb_emit_sphere(&t.cb, TB_SPHERE_SHADED, &sp);
		if (!vram) {
			tb_status st = tu_run_fail(&t, TB_ERR_QUADRANT);
			assert_non_null(strstr(st.message, "every physical quadrant "
					       "is pinned or in use"));
			assert_int_equal(tu_px(&t, t.rgba, 100, 100), 0);
			/* with the shading table beside the square root the
			 * sphere fits in four */
			uint32_t *d;
			uint32_t off = tb_data_alloc(&t.cb, 4096 * 4, (void **)&d);
			for (uint32_t i = 0; i < 4096; i++)
				d[i] = i * 16;
			tb_emit_table_load(&t.cb, TB_TABLE_SHADING, 0, sq, 64, 0,
					   off);
			tb_emit_sphere(&t.cb, TB_SPHERE_SHADED, &sp);
		}
		tu_run(&t);
		assert_true(tu_px(&t, t.rgba, 100, 100) != 0);
		tb_stats s;
		tb_stats_get(t.b, &s);
		if (vram) /* seven physical quadrants: no paging needed */
			assert_int_equal(s.page_outs, 0);
		else
			assert_true(s.page_ins > 0 && s.page_outs > 0);
		tu_close(&t);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_load_and_share),
		cmocka_unit_test(test_xy2_generated),
		cmocka_unit_test(test_pattern_styles),
		cmocka_unit_test(test_bad_tables),
		cmocka_unit_test(test_tables_page),
		cmocka_unit_test(test_quadrant_pressure),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

/*
 * The pattern arrays (§4.4) as a cache: the board's statistics count each
 * TABLE_LOAD of an array, a load over a loaded array as an eviction, and
 * a use of an array already used since its load as a hit; a PATTERN
 * packet's tiled rows, with any offset and repeat count, are the array's
 * words (both paths); LINE lists' styled lines (line_style.c) read an
 * array as a 1024-word sequence.
 */
#include <string.h>

#include "test_util.h"

static void load(tu_env *t, int tq, uint32_t slot, uint32_t seed)
{
	uint32_t *d;
	uint32_t off = tb_data_alloc(&t->cb, 4096, (void **)&d);
	for (uint32_t i = 0; i < 1024; i++)
		d[i] = (seed * 2654435761u + i * 40503u) & 0xffffff;
	tb_emit_table_load(&t->cb, TB_TABLE_PATTERN, slot, tq,
			   (int)(32 * slot), 0, off);
}

static uint32_t word(uint32_t seed, uint32_t r, uint32_t c)
{
	return (seed * 2654435761u + (r * 32 + c) * 40503u) & 0xffffff;
}

static void test_cache_counts(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		char err[160];
		tb_stats st;
		tu_open(&t, (enum tb_path)path, false);
		int tq = tb_quadrant_alloc(t.b, TB_QUAD_TABLE, -1, err,
					   sizeof(err));
		assert_true(tq >= 0);
		load(&t, tq, 2, 7);
		/* first use: the load was needed; the next two are hits */
		for (int k = 0; k < 3; k++)
			tb_emit_pattern(&t.cb, TB_PATTERN_TILED, 10 + 40 * k, 10,
					17, 9, 2, 3, 5, 7, 6);
		load(&t, tq, 5, 9); /* a new array: no eviction */
		load(&t, tq, 2, 8); /* over array 2: an eviction */
		tb_emit_pattern(&t.cb, TB_PATTERN_TILED, 200, 10, 33, 20, 2,
				31, 0, 32, 32);
		tu_run(&t);
		tb_stats_get(t.b, &st);
		assert_int_equal(st.pattern_loads, 3);
		assert_int_equal(st.pattern_evictions, 1);
		assert_int_equal(st.pattern_hits, 2);
		/* the first packets read array 2 as first loaded */
		for (int y = 10; y < 19; y++)
			for (int x = 10; x < 27; x++)
				assert_int_equal(tu_px(&t, t.rgba, x, y),
						 word(7, (uint32_t)(y + 5) % 6,
						      (uint32_t)(x + 3) % 7));
		/* the last one the reloaded array, a row longer than 32 */
		for (int y = 10; y < 30; y++)
			for (int x = 200; x < 233; x++)
				assert_int_equal(tu_px(&t, t.rgba, x, y),
						 word(8, (uint32_t)y % 32,
						      (uint32_t)(x + 31) % 32));
		tb_stats_reset(t.b);
		tb_stats_get(t.b, &st);
		assert_int_equal(st.pattern_loads + st.pattern_hits +
					 st.pattern_evictions, 0);
		tu_close(&t);
	}
}

/* A styled LINE list line: pixel k of the staircase (an independent
 * Bresenham's) is FG where word (phase + k) % repeat of the array read as
 * 1024 words is not 0, BG there with DOUBLE, else untouched; a list mixes
 * styled and plain lines. Both paths. */
static void test_line_style(void **state)
{
	(void)state;
	static const int ln[][4] = { { 20, 300, 700, 333 },
				     { 600, 40, 580, 900 },
				     { 900, 500, 100, 480 } };
	const uint32_t rep[3] = { 7, 1024, 45 }, ph[3] = { 3, 1000, 0 };
	for (int path = 0; path < 2; path++) {
		tu_env t;
		char err[160];
		tb_stats st;
		tu_open(&t, (enum tb_path)path, false);
		int tq = tb_quadrant_alloc(t.b, TB_QUAD_TABLE, -1, err,
					   sizeof(err));
		load(&t, tq, 4, 11);
		tb_emit_reg(&t.cb, TB_REG_FG, 0x00ff0000);
		tb_emit_reg(&t.cb, TB_REG_BG, 0x000000ff);
		for (int k = 0; k < 3; k++) {
			uint32_t s = TB_LINE_STYLE_BITS(4, ph[k], rep[k]) |
				     (k == 1 ? TB_LINE_STYLE_DOUBLE : 0);
			tu_emit_bres_line_styled(&t.cb, ln[k][0], ln[k][1],
						 ln[k][2], ln[k][3], k == 2,
						 s);
			/* a plain line between them, in the same list */
			tu_emit_bres_line_join(&t.cb, 50 + 3 * k, 950,
					       150 + 3 * k, 1000, false);
		}
		tu_run(&t);
		for (int k = 0; k < 3; k++) {
			static int px[2048][2];
			int n = tu_bres_pixels(ln[k][0], ln[k][1], ln[k][2],
					       ln[k][3], k == 2, px, 2048);
			for (int i = 0; i < n; i++) {
				uint32_t idx = (ph[k] + (uint32_t)i) % rep[k];
				uint32_t on = word(11, idx / 32, idx % 32);
				uint32_t want = on ? 0x00ff0000
					       : k == 1 ? 0x000000ff : 0;
				assert_int_equal(tu_px(&t, t.rgba, px[i][0],
						       px[i][1]), want);
			}
		}
		assert_int_equal(tu_px(&t, t.rgba, 100, 975), 0x00ff0000);
		/* one packet, one use of array 4: a miss, no hit */
		tb_stats_get(t.b, &st);
		assert_int_equal(st.instructions[TB_OP_LINE], 1);
		assert_int_equal(st.pattern_hits, 0);
		tu_close(&t);
	}
}

/* A styled line naming an array not loaded, or a phase not below its
 * repeat count, rejects the packet by name. */
static void test_line_style_errors(void **state)
{
	(void)state;
	tu_env t;
	tb_status s;
	tu_open(&t, TB_PATH_FAST, false);
	tu_emit_bres_line_styled(&t.cb, 10, 10, 50, 20, false,
				 TB_LINE_STYLE_BITS(3, 0, 8));
	s = tu_run_fail(&t, TB_ERR_TABLE);
	assert_non_null(strstr(s.message, "pattern table 3 is not loaded"));
	tu_emit_bres_line_styled(&t.cb, 10, 10, 50, 20, false,
				 TB_LINE_STYLE_BITS(3, 9, 8));
	s = tu_run_fail(&t, TB_ERR_PARAM);
	assert_non_null(strstr(s.message, "style phase 9 not below"));
	tu_emit_bres_line_styled(&t.cb, 10, 10, 50, 20, false,
				 TB_LINE_STYLE_DOUBLE);
	s = tu_run_fail(&t, TB_ERR_PARAM);
	assert_non_null(strstr(s.message, "flags 0x40"));
	tu_close(&t);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_cache_counts),
		cmocka_unit_test(test_line_style),
		cmocka_unit_test(test_line_style_errors),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

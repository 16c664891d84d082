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

/* A PATTERN list (TB_PATTERN_LIST) draws the pixels, statistics and
 * cycles of the same rectangles as single PATTERN packets, in order
 * (overlapping rectangles under XOR apply twice), on both paths; rows
 * outside its rectangles stay as they were. */
static void test_pattern_list(void **state)
{
	(void)state;
	static const int rc[][4] = { { 10, 10, 10, 10 }, { 15, 12, 40, 7 },
				     { 300, 200, 1, 1 }, { 5, 400, 33, 0 },
				     { 600, 90, 70, 31 } };
	for (int path = 0; path < 2; path++) {
		for (int style = 0; style < TB_PATTERN_STYLE_COUNT; style++) {
			tu_env l, s;
			char err[160];
			tu_open(&l, (enum tb_path)path, false);
			tu_open(&s, (enum tb_path)path, false);
			int lq = tb_quadrant_alloc(l.b, TB_QUAD_TABLE, -1, err,
						   sizeof(err));
			int sq = tb_quadrant_alloc(s.b, TB_QUAD_TABLE, -1, err,
						   sizeof(err));
			load(&l, lq, 4, 11);
			load(&s, sq, 4, 11);
			tb_emit_reg(&l.cb, TB_REG_ROP, TB_ROP_XOR);
			tb_emit_reg(&s.cb, TB_REG_ROP, TB_ROP_XOR);
			tb_emit_reg(&l.cb, TB_REG_FG, 0x00ff00ffu);
			tb_emit_reg(&s.cb, TB_REG_FG, 0x00ff00ffu);
			for (size_t k = 0; k < sizeof(rc) / sizeof(rc[0]); k++) {
				tb_emit_pattern_join(&l.cb,
					(enum tb_pattern_style)style, rc[k][0],
					rc[k][1], rc[k][2], rc[k][3], 4, 3, 29,
					13, 9);
				tb_emit_pattern(&s.cb,
					(enum tb_pattern_style)style, rc[k][0],
					rc[k][1], rc[k][2], rc[k][3], 4, 3, 29,
					13, 9);
			}
			/* one list packet after the table load and registers */
			const uint32_t *h = l.cb.cmd + l.cb.ncmd -
					    TB_PATTERN_LIST_WORDS(5);
			assert_int_equal(TB_HDR_OP(h[0]), TB_OP_PATTERN);
			assert_int_equal(TB_HDR_FLAGS(h[0]),
					 (uint32_t)style | TB_PATTERN_LIST);
			assert_int_equal(h[1], 5);
			tu_run(&l);
			tu_run(&s);
			for (int y = 0; y < 480; y++)
				for (int x = 0; x < 700; x++)
					assert_int_equal(
						tu_px(&l, l.rgba, x, y),
						tu_px(&s, s.rgba, x, y));
			tb_stats a, b;
			tb_stats_get(l.b, &a);
			tb_stats_get(s.b, &b);
			assert_memory_equal(a.ipe_pixels, b.ipe_pixels,
					    sizeof(a.ipe_pixels));
			assert_int_equal(a.pattern_loads, b.pattern_loads);
			assert_int_equal(a.packets + 4, b.packets);
			tu_close(&l);
			tu_close(&s);
		}
	}
}

/* Malformed PATTERN lists are rejected by name, nothing drawn. */
static void test_pattern_list_errors(void **state)
{
	(void)state;
	tu_env t;
	tb_status s;
	tu_open(&t, TB_PATH_FAST, false);
	const uint32_t empty[] = { TB_HDR(TB_OP_PATTERN, TB_PATTERN_LIST, 5),
				   0, 0, 0, 0x10001u };
	assert_false(tb_submit(t.b, empty, 5, NULL, 0, &s));
	assert_int_equal(s.error, TB_ERR_LENGTH);
	assert_non_null(strstr(s.message, "PATTERN list of 0"));
	const uint32_t shortl[] = { TB_HDR(TB_OP_PATTERN, TB_PATTERN_LIST, 8),
				    1, 0, 0, 0x10001u, 1, 1, 1 };
	assert_false(tb_submit(t.b, shortl, 8, NULL, 0, &s));
	assert_int_equal(s.error, TB_ERR_LENGTH);
	const uint32_t far[] = { TB_HDR(TB_OP_PATTERN, TB_PATTERN_LIST, 13),
				 2, 0, 0, 0x10001u, 1, 1, 1, 1,
				 TB_QUAD_W - 2, 0, 3, 1 };
	assert_false(tb_submit(t.b, far, 13, NULL, 0, &s));
	assert_int_equal(s.error, TB_ERR_COORD);
	assert_non_null(strstr(s.message, "list rectangle 1"));
	const uint32_t style[] = { TB_HDR(TB_OP_PATTERN, TB_PATTERN_LIST | 3,
					  9), 1, 0, 0, 0x10001u, 1, 1, 1, 1 };
	assert_false(tb_submit(t.b, style, 9, NULL, 0, &s));
	assert_int_equal(s.error, TB_ERR_PARAM);
	assert_non_null(strstr(s.message, "style 3 in a list"));
	const uint32_t rep[] = { TB_HDR(TB_OP_PATTERN, TB_PATTERN_LIST, 9), 1,
				 0, 0, 0x10021u, 1, 1, 1, 1 };
	assert_false(tb_submit(t.b, rep, 9, NULL, 0, &s));
	assert_int_equal(s.error, TB_ERR_PARAM);
	assert_non_null(strstr(s.message, "repeat count 33x1"));
	tb_stats st;
	tb_stats_get(t.b, &st);
	assert_int_equal(st.ipe_pixels[0] + st.ipe_pixels[7], 0);
	tu_close(&t);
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
		cmocka_unit_test(test_pattern_list),
		cmocka_unit_test(test_pattern_list_errors),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

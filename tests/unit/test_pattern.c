/*
 * The pattern arrays (§4.4) as a cache: the board's statistics count each
 * TABLE_LOAD of an array, a load over a loaded array as an eviction, and
 * a use of an array already used since its load as a hit; a PATTERN
 * packet's tiled rows, with any offset and repeat count, are the array's
 * words (both paths).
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

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_cache_counts),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

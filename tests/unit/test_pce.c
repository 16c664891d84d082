/*
 * PCE control and the cycle model (§3.3, Figure 7): the chain each
 * instruction runs (counted PCE runs), and exact per-IPE and per-IOP cycle
 * counts from the per-PCE costs documented in hwemu/pce.c, docs/isa.md and
 * docs/cycle-model.md: every IPE parses every packet word (1 cycle each);
 * adjust_id 12; scan_bidirect 24 + 1/pixel; scan_line 8 + 1;
 * scan_staircase 12 + 4; draw_flat 4 + 1; draw_shaded 8 + 2; draw_copy
 * 4 + 2; memop_write 2 + 2; memop_rmw 2 + 5; memop_ztest 2 + 4;
 * memop_flash 2 + 2; register 2; video_refresh 40.
 */
#include <string.h>

#include "test_util.h"

static tb_stats run(tu_env *t)
{
	tb_stats_reset(t->b);
	tu_run(t);
	tb_stats st;
	tb_stats_get(t->b, &st);
	return st;
}

static void test_fill_chain_and_cycles(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		tu_open(&t, (enum tb_path)path, false);
		/* 10x8 at the origin: every IPE owns 2 x 2 pixels */
		tb_emit_fill_rect(&t.cb, 0, 0, 10, 8);
		tb_stats st = run(&t);
		assert_int_equal(st.pce_runs[TB_PCE_ADJUST_ID], 1);
		assert_int_equal(st.pce_runs[TB_PCE_SCAN_BIDIRECT], 1);
		assert_int_equal(st.pce_runs[TB_PCE_DRAW_FLAT], 1);
		assert_int_equal(st.pce_runs[TB_PCE_MEMOP_WRITE], 1);
		assert_int_equal(st.pce_runs[TB_PCE_MEMOP_RMW], 0);
		for (int i = 0; i < TB_NUM_IPES; i++) {
			assert_int_equal(st.ipe_cycles[i],
					 5 + 12 + 24 + 4 + 2 + 4 * (1 + 1 + 2));
			assert_int_equal(st.ipe_pixels[i], 4);
		}
		for (int j = 0; j < TB_NUM_IOPS; j++)
			assert_int_equal(st.iop_cycles[j], 5);
		/* a raster op that reads the destination: read-modify-write */
		tb_emit_reg(&t.cb, TB_REG_ROP, TB_ROP_XOR);
		tb_emit_fill_rect(&t.cb, 0, 0, 10, 8);
		st = run(&t);
		assert_int_equal(st.pce_runs[TB_PCE_MEMOP_RMW], 1);
		assert_int_equal(st.pce_runs[TB_PCE_REGISTER], 1);
		assert_int_equal(st.ipe_cycles[7],
				 3 + 2 + 5 + 12 + 24 + 4 + 2 +
					 4 * (1 + 1 + 5));
		tu_close(&t);
	}
}

static void test_uneven_rect(void **state)
{
	(void)state;
	tu_env t;
	tu_open(&t, TB_PATH_FAST, false);
	/* 7x5 at 3,1: columns 3..9 give IPE columns 3,4 two pixels, the
	 * others one; rows 1..5 give IPE row 1 two, the others one */
	tb_emit_clear(&t.cb, TB_CLEAR_COLOR, 3, 1, 7, 5);
	tb_stats st = run(&t);
	assert_int_equal(st.pce_runs[TB_PCE_MEMOP_FLASH], 1);
	for (int j = 0; j < 4; j++)
		for (int i = 0; i < 5; i++) {
			int n = (i >= 3 ? 2 : 1) * (j == 1 ? 2 : 1);
			assert_int_equal(st.ipe_cycles[j * 5 + i],
					 5 + 12 + 24 + 2 + n * (1 + 2));
		}
	tu_close(&t);
}

static void test_triangle_chain(void **state)
{
	(void)state;
	tu_env t;
	tu_open(&t, TB_PATH_REFERENCE, true);
	tb_emit_reg(&t.cb, TB_REG_ZFUNC, TB_Z_LESS);
	tu_run(&t);
	/* a right triangle inside a 5x4 box: the bbox gives each IPE one
	 * scanned pixel; the drawn ones pay draw + z test + write too */
	const int v[3][2] = { { 0, 0 }, { 4, 0 }, { 0, 3 } };
	const int rgb[3][3] = { { 0, 0, 0 }, { 255, 0, 0 }, { 0, 0, 255 } };
	const uint32_t z[3] = { 0, 0, 0 };
	tu_emit_poly(&t.cb, 3, v, 0x7, rgb, z);
	tb_stats st = run(&t);
	assert_int_equal(st.pce_runs[TB_PCE_DRAW_SHADED], 1);
	assert_int_equal(st.pce_runs[TB_PCE_MEMOP_ZTEST], 1);
	assert_int_equal(st.instructions[TB_OP_TRIANGLE], 1);
	const int setup = TB_POLY_WORDS(3) + 12 + 24 + 8 + 2 + 2;
	for (int y = 0; y < 4; y++)
		for (int x = 0; x < 5; x++) {
			/* on or in: 3x + 4y <= 12 */
			bool drawn = 3 * x + 4 * y <= 12;
			assert_int_equal(st.ipe_cycles[y * 5 + x],
					 setup + 1 + (drawn ? 2 + 4 + 2 : 0));
		}
	for (int j = 0; j < 4; j++)
		assert_int_equal(st.iop_cycles[j], TB_POLY_WORDS(3));
	tu_close(&t);
}

static void test_line_and_copy_chains(void **state)
{
	(void)state;
	tu_env t;
	tu_open(&t, TB_PATH_FAST, false);
	tu_emit_bres_line(&t.cb, 0, 0, 9, 0, false); /* 10 pixels on row 0 */
	tb_stats st = run(&t);
	assert_int_equal(st.pce_runs[TB_PCE_SCAN_STAIRCASE], 1);
	for (int i = 0; i < 5; i++)
		assert_int_equal(st.ipe_cycles[i],
				 7 + 12 + 12 + 4 + 2 + 2 * (4 + 1 + 2));
	assert_int_equal(st.ipe_cycles[5], 7 + 12 + 12 + 4 + 2);
	tb_emit_copy_area(&t.cb, 0, 0, 100, 0, 5, 4);
	st = run(&t);
	assert_int_equal(st.pce_runs[TB_PCE_SCAN_LINE], 1);
	assert_int_equal(st.pce_runs[TB_PCE_DRAW_COPY], 1);
	for (int i = 0; i < TB_NUM_IPES; i++)
		assert_int_equal(st.ipe_cycles[i],
				 7 + 12 + 8 + 4 + 2 + (1 + 2 + 2));
	/* DMA: the data words move on the IOP of each scan line */
	uint32_t off = tb_data_alloc(&t.cb, 3 * 4 * 6, NULL);
	tb_emit_dma(&t.cb, TB_OP_DMA_WRITE, TB_DMA_2D_UNPACKED, 0, 1, 3, 6, off,
		    12);
	st = run(&t);
	/* rows 1..6: IOPs 1 and 2 serve two rows, 0 and 3 one */
	assert_int_equal(st.iop_cycles[0], 7 + 3);
	assert_int_equal(st.iop_cycles[1], 7 + 6);
	assert_int_equal(st.iop_cycles[2], 7 + 6);
	assert_int_equal(st.iop_cycles[3], 7 + 3);
	tu_close(&t);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_fill_chain_and_cycles),
		cmocka_unit_test(test_uneven_rect),
		cmocka_unit_test(test_triangle_chain),
		cmocka_unit_test(test_line_and_copy_chains),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

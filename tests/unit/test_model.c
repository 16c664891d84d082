/*
 * The cycle model (docs/cycle-model.md): each packet costs the largest of
 * its busiest IPE's cycles at 40 MHz, its busiest pixel bus's words at
 * 64 MBytes/s and its S_bus bytes at 128 MBytes/s, and packets add up;
 * checked here against those formulas on packets bound by each of the
 * three. Then the paper's Table 1 stand-alone rows and the §5 copies,
 * built as in bench/board_bench, must come out within 10% of the paper:
 * cycle counts are deterministic, so this tests the model, not a timing.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "table1.h"
#include "test_util.h"

static tb_stats run(tu_env *t)
{
	tb_stats_reset(t->b);
	tu_run(t);
	tb_stats s;
	tb_stats_get(t->b, &s);
	return s;
}

static uint64_t max_of(const uint64_t *v, int n)
{
	uint64_t m = 0;
	for (int i = 0; i < n; i++)
		m = v[i] > m ? v[i] : m;
	return m;
}

static void test_three_bounds(void **state)
{
	(void)state;
	tu_env t;
	tu_open(&t, TB_PATH_FAST, false);
	/* S_bus bound: 256 x 256 words from system memory */
	uint32_t off = tb_data_alloc(&t.cb, 256 * 256 * 4, NULL);
	tb_emit_dma(&t.cb, TB_OP_DMA_WRITE, TB_DMA_2D_UNPACKED, 0, 0, 256, 256,
		    off, 1024);
	tb_stats s = run(&t);
	uint64_t sbus_ps = (uint64_t)((7 * 4 + 262144) * 1e12 / 128e6 + 0.5);
	assert_true(max_of(s.ipe_cycles, TB_NUM_IPES) * 25000 < sbus_ps);
	assert_true(max_of(s.iop_cycles, TB_NUM_IOPS) * 62500 < sbus_ps);
	assert_int_equal(s.model_ps, sbus_ps);
	/* pixel-bus bound: one long register load (100 pairs), written by
	 * hand into the buffer the 100 single loads made room for */
	for (int k = 0; k < 100; k++)
		tb_emit_reg(&t.cb, TB_REG_FG, (uint32_t)k);
	uint32_t w = 201;
	t.cb.ncmd = 0;
	uint32_t *p = t.cb.cmd;
	p[0] = TB_HDR(TB_OP_LOAD_REG, 0, w);
	for (uint32_t k = 0; k < 100; k++) {
		p[1 + 2 * k] = TB_REG_FG;
		p[2 + 2 * k] = k;
	}
	t.cb.ncmd = w;
	s = run(&t);
	assert_int_equal(s.ipe_cycles[0], 2 + w); /* register + parse */
	assert_int_equal(s.model_ps, (uint64_t)w * 62500);
	/* IPE bound, two packets: their times add */
	tb_emit_fill_rect(&t.cb, 0, 0, 400, 300);
	tb_emit_fill_rect(&t.cb, 0, 0, 200, 100);
	s = run(&t);
	uint64_t e1 = 5 + 12 + 24 + 4 + 2 + (80 * 75) * (1 + 1 + 2);
	uint64_t e2 = 5 + 12 + 24 + 4 + 2 + (40 * 25) * (1 + 1 + 2);
	assert_int_equal(s.model_ps, (e1 + e2) * 25000);
	assert_int_equal(s.cmd_words, 10);
	tu_close(&t);
}

/* Register packets (LOAD_REG, FENCE): the register PCE's 2 cycles plus a
 * cycle a word on every IPE, the words on every IOP, and the largest of
 * the three times; a short one is pixel-bus bound, as the long one above. */
static void test_register_packets(void **state)
{
	(void)state;
	tu_env t;
	tu_open(&t, TB_PATH_FAST, false);
	tb_emit_reg(&t.cb, TB_REG_FG, 7);
	tb_emit_fence(&t.cb, 42);
	tb_stats s = run(&t);
	uint32_t w1 = 3, w2 = TB_FENCE_WORDS;
	for (int i = 0; i < TB_NUM_IPES; i++)
		assert_int_equal(s.ipe_cycles[i], (2 + w1) + (2 + w2));
	for (int j = 0; j < TB_NUM_IOPS; j++)
		assert_int_equal(s.iop_cycles[j], w1 + w2);
	assert_int_equal(s.pce_runs[TB_PCE_REGISTER], 2);
	assert_int_equal(s.instructions[TB_OP_LOAD_REG], 1);
	assert_int_equal(s.instructions[TB_OP_FENCE], 1);
	assert_int_equal(s.packets, 2);
	assert_int_equal(s.cmd_words, w1 + w2);
	/* per packet max(IPE 25 ns a cycle, bus 62.5 ns a word, S_bus
	 * 7.8125 ns a byte) */
	uint64_t t1 = (2 + w1) * 25000 > w1 * 62500 ? (2 + w1) * 25000
						    : w1 * 62500;
	uint64_t t2 = (2 + w2) * 25000 > w2 * 62500 ? (2 + w2) * 25000
						    : w2 * 62500;
	assert_int_equal(s.model_ps, t1 + t2);
	assert_int_equal(tb_fence_value(t.b), 42);
	tu_close(&t);
}

/* §4.11: a 128 x 128 hemi-cube face of packed Id pairs read back over
 * the S_bus: the paper's 64 MCells/s */
static void test_item_buffer_readback(void **state)
{
	(void)state;
	tu_env t;
	tu_open(&t, TB_PATH_FAST, false);
	uint32_t off = tb_data_alloc(&t.cb, 128 * 128 * 4, NULL);
	tb_emit_dma(&t.cb, TB_OP_DMA_READ, TB_DMA_2D_UNPACKED, 0, 0, 128, 128,
		    off, 512);
	tb_stats s = run(&t);
	double cells = 2.0 * 128 * 128, rate = cells / tb_stats_model_seconds(&s);
	print_message("hemi-cube read-back %.4g cells/s (paper 64M)\n", rate);
	assert_true(fabs(rate / 64e6 - 1) < 0.01);
	tu_close(&t);
}

static void test_table1_within_10_percent(void **state)
{
	(void)state;
	for (int k = 0; k < T1_ROWS; k++) {
		struct t1_result r;
		int n = k >= T1_CLEAR ? 2 : 4000;
		assert_true(t1_run((enum t1_row)k, n, &r));
		double rate = r.count / r.model_s;
		print_message("table1 %s model=%.4g paper=%.4g (%+.1f%%)\n",
			      r.name, rate, r.paper,
			      100 * (rate / r.paper - 1));
		if (fabs(rate / r.paper - 1) > 0.10)
			fail_msg("Table 1 row %s: the model gives %.4g %s, the "
				 "paper %.4g (more than 10%% apart)", r.name,
				 rate, r.unit, r.paper);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_three_bounds),
		cmocka_unit_test(test_register_packets),
		cmocka_unit_test(test_item_buffer_readback),
		cmocka_unit_test(test_table1_within_10_percent),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

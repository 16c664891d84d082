/*
 * The board as a whole: configuration defaults and their errors, several
 * independent boards in one process, the TITAN_PATH switch, fences, and
 * statistics reset.
 */
#include <stdlib.h>
#include <string.h>

#include "test_util.h"

static void test_defaults_and_bad_configs(void **state)
{
	(void)state;
	unsetenv("TITAN_PATH");
	tb_config cfg;
	tb_config_defaults(&cfg);
	assert_int_equal(cfg.vram, TB_VRAM_256K);
	assert_int_equal(cfg.width, 1280);
	assert_int_equal(cfg.height, 1024);
	assert_true(cfg.refresh_hz == 60.0);
	assert_int_equal(cfg.path, TB_PATH_FAST);
	char err[160];
	cfg.width = 1600;
	cfg.height = 1200;
	assert_null(tb_board_create(&cfg, err, sizeof(err)));
	assert_string_equal(err, "display 1600x1200 exceeds the board's "
			    "1280x1024 quadrant");
	tb_config_defaults(&cfg);
	cfg.refresh_hz = 0;
	assert_null(tb_board_create(&cfg, err, sizeof(err)));
	assert_non_null(strstr(err, "refresh rate"));
	tb_config_defaults(&cfg);
	cfg.vram = (enum tb_vram)7;
	assert_null(tb_board_create(&cfg, err, sizeof(err)));
	assert_non_null(strstr(err, "VRAM"));
	tb_config_defaults(&cfg);
	cfg.width = 640;
	cfg.height = 480;
	tb_board *b = tb_board_create(&cfg, err, sizeof(err));
	assert_non_null(b);
	assert_int_equal(tb_board_config(b)->width, 640);
	tb_board_destroy(b);
	tb_board_destroy(NULL);
}

static void test_titan_path_env(void **state)
{
	(void)state;
	tb_config cfg;
	setenv("TITAN_PATH", "reference", 1);
	tb_config_defaults(&cfg);
	assert_int_equal(cfg.path, TB_PATH_REFERENCE);
	setenv("TITAN_PATH", "fast", 1);
	tb_config_defaults(&cfg);
	assert_int_equal(cfg.path, TB_PATH_FAST);
	unsetenv("TITAN_PATH");
}

static void test_boards_are_independent(void **state)
{
	(void)state;
	tu_env a, b;
	tu_open(&a, TB_PATH_FAST, false);
	tu_open(&b, TB_PATH_FAST, false);
	tb_emit_reg(&a.cb, TB_REG_FG, 0x123456);
	tb_emit_fill_rect(&a.cb, 0, 0, 8, 8);
	tu_run(&a);
	assert_int_equal(tu_px(&a, a.rgba, 7, 7), 0x123456);
	assert_int_equal(tu_px(&b, b.rgba, 7, 7), 0);
	tb_stats sa, sb;
	tb_stats_get(a.b, &sa);
	tb_stats_get(b.b, &sb);
	assert_int_equal(sa.instructions[TB_OP_FILL_RECT], 1);
	assert_int_equal(sb.instructions[TB_OP_FILL_RECT], 0);
	tu_close(&a);
	tu_close(&b);
}

static void test_fence_and_reset(void **state)
{
	(void)state;
	tu_env t;
	tu_open(&t, TB_PATH_FAST, false);
	assert_int_equal(tb_fence_value(t.b), 0);
	tb_emit_fence(&t.cb, 5);
	tb_emit_fill_rect(&t.cb, 0, 0, 2, 2);
	tb_emit_fence(&t.cb, 9);
	tu_run(&t);
	tb_wait(t.b);
	assert_int_equal(tb_fence_value(t.b), 9);
	tb_stats st;
	tb_stats_get(t.b, &st);
	assert_int_equal(st.packets, 3);
	assert_int_equal(st.instructions[TB_OP_FENCE], 2);
	tb_stats_reset(t.b);
	tb_stats_get(t.b, &st);
	tb_stats zero;
	memset(&zero, 0, sizeof(zero));
	assert_memory_equal(&st, &zero, sizeof(st));
	assert_int_equal(tb_fence_value(t.b), 9); /* not a statistic */
	tu_close(&t);
}

static void test_names(void **state)
{
	(void)state;
	assert_string_equal(tb_opcode_name(TB_OP_TRIANGLE), "TRIANGLE");
	assert_string_equal(tb_opcode_name(TB_OP_DIAG), "DIAG");
	assert_string_equal(tb_opcode_name(0x99), "UNKNOWN");
	assert_string_equal(tb_error_name(TB_ERR_DATA_REF), "DATA_REF");
	assert_string_equal(tb_pce_name(TB_PCE_SCAN_STAIRCASE),
			    "scan_staircase");
	assert_string_equal(tb_pce_name(TB_PCE_MEMOP_FLASH), "memop_flash");
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_defaults_and_bad_configs),
		cmocka_unit_test(test_titan_path_env),
		cmocka_unit_test(test_boards_are_independent),
		cmocka_unit_test(test_fence_and_reset),
		cmocka_unit_test(test_names),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

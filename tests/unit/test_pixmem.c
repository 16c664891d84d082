/*
 * Pixel memory (§3.2): physical quadrant counts of both VRAM
 * configurations, z beside its rgba quadrant, paging of more logical
 * quadrants than physical ones (LRU, pinning, exact page counts), host
 * access with fallback counting, and allocation errors.
 */
#include <string.h>

#include "board_priv.h"
#include "test_util.h"

static tb_board *board(enum tb_vram vram)
{
	tb_config cfg;
	tb_config_defaults(&cfg);
	cfg.vram = vram;
	cfg.path = TB_PATH_FAST;
	tb_board *b = tb_board_create(&cfg, NULL, 0);
	assert_non_null(b);
	return b;
}

static void test_physical_counts(void **state)
{
	(void)state;
	tb_board *b = board(TB_VRAM_256K);
	assert_int_equal(tb_quadrant_count_physical(b), 4);
	tb_board_destroy(b);
	b = board(TB_VRAM_1M);
	assert_int_equal(tb_quadrant_count_physical(b), 7);
	tb_board_destroy(b);
}

static void test_z_beside_rgba(void **state)
{
	(void)state;
	tb_board *b = board(TB_VRAM_256K);
	char err[160];
	int pix = tb_quadrant_alloc(b, TB_QUAD_PIXMAP, -1, err, sizeof(err));
	int rgba = tb_quadrant_alloc(b, TB_QUAD_RGBA, -1, err, sizeof(err));
	int z = tb_quadrant_alloc(b, TB_QUAD_Z, rgba, err, sizeof(err));
	assert_true(pix >= 0 && rgba >= 0 && z >= 0);
	/* horizontally aligned: the two halves of one draw-buffer row */
	assert_int_equal(b->pm.lq[z].slot, b->pm.lq[rgba].slot ^ 1);
	assert_int_equal(tb_quadrant_alloc(b, TB_QUAD_Z, pix, err,
					   sizeof(err)), -1);
	assert_string_equal(err, "z quadrant partner 0 is not an allocated "
			    "rgba quadrant");
	assert_int_equal(tb_quadrant_alloc(b, TB_QUAD_Z, rgba, err,
					   sizeof(err)), -1);
	assert_non_null(strstr(err, "already has a z quadrant"));
	tb_board_destroy(b);
}

static void fill_quad(tb_board *b, int q, uint32_t colour)
{
	tb_cmdbuf cb;
	tb_cmdbuf_init(&cb);
	tb_emit_reg(&cb, TB_REG_DST_QUAD, (uint32_t)q);
	tb_emit_reg(&cb, TB_REG_FG, colour);
	tb_emit_fill_rect(&cb, 10, 10, 3, 3);
	tb_status st;
	if (!tb_cmdbuf_flush(&cb, b, &st))
		fail_msg("%s", st.message);
	tb_cmdbuf_fini(&cb);
}

static void test_paging_lru_counts(void **state)
{
	(void)state;
	tb_board *b = board(TB_VRAM_256K);
	int q[6];
	for (int k = 0; k < 6; k++) {
		q[k] = tb_quadrant_alloc(b, TB_QUAD_PIXMAP, -1, NULL, 0);
		assert_int_equal(q[k], k);
	}
	/* four fit; the two others start in system memory */
	assert_true(b->pm.lq[3].slot >= 0);
	assert_int_equal(b->pm.lq[4].slot, -1);
	assert_int_equal(b->pm.lq[5].slot, -1);
	for (int k = 0; k < 6; k++)
		fill_quad(b, q[k], 0x100u + (uint32_t)k);
	tb_stats st;
	tb_stats_get(b, &st);
	/* q4 evicts q0 (least recently used), q5 evicts q1 */
	assert_int_equal(st.page_ins, 2);
	assert_int_equal(st.page_outs, 2);
	assert_int_equal(b->pm.lq[0].slot, -1);
	assert_int_equal(b->pm.lq[1].slot, -1);
	for (int k = 0; k < 6; k++) {
		const uint32_t *d = tb_quadrant_data(b, q[k]);
		assert_int_equal(d[11 * TB_QUAD_W + 11], 0x100u + (uint32_t)k);
		assert_int_equal(d[9 * TB_QUAD_W + 9], 0);
	}
	/* looking does not page */
	tb_stats_get(b, &st);
	assert_int_equal(st.page_ins, 2);
	fill_quad(b, q[0], 0x200); /* back in, evicting q2 */
	tb_stats_get(b, &st);
	assert_int_equal(st.page_ins, 3);
	assert_int_equal(st.page_outs, 3);
	assert_int_equal(b->pm.lq[2].slot, -1);
	assert_int_equal(tb_quadrant_data(b, q[0])[10 * TB_QUAD_W + 10],
			 0x200);
	assert_int_equal(tb_quadrant_data(b, q[2])[10 * TB_QUAD_W + 10],
			 0x102);
	tb_board_destroy(b);
}

static void test_pinning(void **state)
{
	(void)state;
	tb_board *b = board(TB_VRAM_256K);
	int q[5];
	for (int k = 0; k < 5; k++)
		q[k] = tb_quadrant_alloc(b, TB_QUAD_PIXMAP, -1, NULL, 0);
	assert_true(tb_quadrant_pin(b, q[0], true));
	int slot0 = b->pm.lq[q[0]].slot;
	for (int round = 0; round < 3; round++)
		for (int k = 1; k < 5; k++)
			fill_quad(b, q[k], (uint32_t)k);
	assert_int_equal(b->pm.lq[q[0]].slot, slot0);
	for (int k = 1; k < 4; k++)
		assert_true(tb_quadrant_pin(b, q[k], true));
	tb_cmdbuf cb;
	tb_cmdbuf_init(&cb);
	tb_emit_reg(&cb, TB_REG_DST_QUAD, (uint32_t)q[4]);
	tb_emit_fill_rect(&cb, 0, 0, 1, 1);
	tb_status st;
	assert_false(tb_cmdbuf_flush(&cb, b, &st));
	assert_int_equal(st.error, TB_ERR_QUADRANT);
	assert_string_equal(st.message, "packet 1 (FILL_RECT) at offset 0x3: "
			    "cannot page in quadrant 4: every physical "
			    "quadrant is pinned or in use");
	assert_false(tb_quadrant_pin(b, q[4], true));
	assert_true(tb_quadrant_pin(b, q[3], false));
	fill_quad(b, q[4], 44);
	assert_int_equal(tb_quadrant_data(b, q[4])[10 * TB_QUAD_W + 10], 44);
	tb_cmdbuf_fini(&cb);
	tb_board_destroy(b);
}

static void test_host_access(void **state)
{
	(void)state;
	tu_env t;
	tu_open(&t, TB_PATH_FAST, false);
	uint32_t *p = tb_prepare_access(t.b, t.rgba);
	assert_non_null(p);
	p[5 * TB_QUAD_W + 7] = 0xdeadbeef;
	tb_finish_access(t.b, t.rgba);
	assert_int_equal(tu_px(&t, t.rgba, 7, 5), 0xdeadbeef);
	tb_stats st;
	tb_stats_get(t.b, &st);
	assert_int_equal(st.fallbacks, 1);
	assert_null(tb_prepare_access(t.b, 31));
	tu_close(&t);
}

static void test_alloc_free_errors(void **state)
{
	(void)state;
	tb_board *b = board(TB_VRAM_1M);
	char err[160];
	int last = -1;
	for (int k = 0; k < 32; k++) {
		last = tb_quadrant_alloc(b, TB_QUAD_TABLE, -1, err, sizeof(err));
		assert_int_equal(last, k);
	}
	assert_int_equal(tb_quadrant_alloc(b, TB_QUAD_TABLE, -1, err,
					   sizeof(err)), -1);
	assert_string_equal(err, "all 32 logical quadrants are allocated");
	assert_int_equal(tb_quadrant_alloc(b, (enum tb_quad_use)42, -1, err,
					   sizeof(err)), -1);
	assert_string_equal(err, "unknown quadrant use 42");
	tb_quadrant_free(b, 3);
	assert_null(tb_quadrant_data(b, 3));
	tb_cmdbuf cb;
	tb_cmdbuf_init(&cb);
	tb_emit_reg(&cb, TB_REG_DST_QUAD, 3);
	tb_status st;
	assert_false(tb_cmdbuf_flush(&cb, b, &st));
	assert_int_equal(st.error, TB_ERR_QUADRANT);
	assert_string_equal(st.message, "packet 0 (LOAD_REG) at offset 0x0: "
			    "DST_QUAD value 3 is not an allocated quadrant");
	assert_int_equal(tb_quadrant_alloc(b, TB_QUAD_RGBA, -1, err,
					   sizeof(err)), 3);
	tb_cmdbuf_fini(&cb);
	tb_board_destroy(b);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_physical_counts),
		cmocka_unit_test(test_z_beside_rgba),
		cmocka_unit_test(test_paging_lru_counts),
		cmocka_unit_test(test_pinning),
		cmocka_unit_test(test_host_access),
		cmocka_unit_test(test_alloc_free_errors),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

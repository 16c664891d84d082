/*
 * The three RAMDACs (§3): identity tables by default, per-channel table
 * stores, the per-window-Id table select, and the monitor image looking up
 * each display pixel through the table its tag selects.
 */
#include <stdlib.h>

#include "test_util.h"

static void test_identity_default(void **state)
{
	(void)state;
	tu_env t;
	tu_open(&t, TB_PATH_FAST, false);
	tb_emit_reg(&t.cb, TB_REG_FG, 0xff123456u); /* alpha is not shown */
	tb_emit_fill_rect(&t.cb, 0, 0, 4, 4);
	tb_emit_post_copy(&t.cb, 0, 0, 0, 0, 4, 4);
	tu_run(&t);
	uint32_t *img = calloc((size_t)TB_QUAD_W * TB_QUAD_H, 4);
	tb_video_scanout(t.b, img, TB_QUAD_W);
	assert_int_equal(img[0], 0x123456);
	assert_int_equal(img[3 * TB_QUAD_W + 3], 0x123456);
	assert_int_equal(img[4], 0);
	free(img);
	tu_close(&t);
}

static void test_tables_and_wid_select(void **state)
{
	(void)state;
	tu_env t;
	tu_open(&t, TB_PATH_FAST, false);
	/* table 2: red channel inverted, green x2 (saturating), blue 7 */
	for (int i = 0; i < 256; i++) {
		tb_emit_ramdac_store(&t.cb, 0, 2, i, (uint32_t)(255 - i));
		tb_emit_ramdac_store(&t.cb, 1, 2, i,
				     (uint32_t)(2 * i > 255 ? 255 : 2 * i));
		tb_emit_ramdac_store(&t.cb, 2, 2, i, 7);
	}
	tb_emit_wid_select(&t.cb, 6, 2);
	/* left pixel window 0 (table 0), right pixel window 6 (table 2) */
	tb_emit_reg(&t.cb, TB_REG_FG, 0x105090);
	tb_emit_reg(&t.cb, TB_REG_WRITE_EN, TB_WE_DATA | TB_WE_TAG);
	tb_emit_reg(&t.cb, TB_REG_TAG, 0);
	tb_emit_fill_rect(&t.cb, 0, 0, 1, 1);
	tb_emit_reg(&t.cb, TB_REG_TAG, 6);
	tb_emit_fill_rect(&t.cb, 1, 0, 1, 1);
	tb_emit_post_copy(&t.cb, 0, 0, 0, 0, 2, 1);
	tu_run(&t);
	uint32_t *img = calloc((size_t)TB_QUAD_W * TB_QUAD_H, 4);
	tb_video_scanout(t.b, img, TB_QUAD_W);
	assert_int_equal(img[0], 0x105090);
	assert_int_equal(img[1], (uint32_t)(255 - 0x10) << 16 | 0xa0u << 8 | 7u);
	/* moving window 6 back to table 0 */
	tb_emit_wid_select(&t.cb, 6, 0);
	tu_run(&t);
	tb_video_scanout(t.b, img, TB_QUAD_W);
	assert_int_equal(img[1], 0x105090);
	free(img);
	/* out-of-range selects are named errors */
	tb_emit_wid_select(&t.cb, 16, 0);
	tb_status st = tu_run_fail(&t, TB_ERR_PARAM);
	assert_string_equal(st.message, "packet 0 (VIDEO) at offset 0x0: window "
			    "Id 16 -> table 0 out of range (0..15, 0..4)");
	tb_emit_wid_select(&t.cb, 1, 5);
	tu_run_fail(&t, TB_ERR_PARAM);
	tu_close(&t);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_identity_default),
		cmocka_unit_test(test_tables_and_wid_select),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

/*
 * The three RAMDACs (§3): identity tables by default, per-channel table
 * stores, the per-window-Id table select, and the monitor image looking up
 * each display pixel through the table its tag selects, in the pixel
 * format the window-Id attribute table gives it.
 */
#include <stdlib.h>

#include "test_util.h"
#include "board_priv.h" /* the display buffers' planes, poked directly */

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

/* The window-Id attribute table: an INDEX8 Id shows one byte of the word
 * through all three channels of its table; the byte field picks which. */
static void test_wid_attr_index8(void **state)
{
	(void)state;
	tu_env t;
	tu_open(&t, TB_PATH_FAST, false);
	for (int i = 0; i < 256; i++) {
		tb_emit_ramdac_store(&t.cb, 0, 3, i, (uint32_t)i ^ 0x80u);
		tb_emit_ramdac_store(&t.cb, 1, 3, i, (uint32_t)(255 - i));
		tb_emit_ramdac_store(&t.cb, 2, 3, i, (uint32_t)i / 2);
	}
	tb_emit_wid_attr(&t.cb, 4, 3, TB_PIXFMT_INDEX8, 0, 0);
	tb_emit_wid_attr(&t.cb, 5, 3, TB_PIXFMT_INDEX8, 2, 0);
	tb_emit_wid_attr(&t.cb, 7, 3, TB_PIXFMT_RGB24, 0, 0);
	tb_emit_reg(&t.cb, TB_REG_FG, 0x00a0b0c0u);
	tb_emit_reg(&t.cb, TB_REG_WRITE_EN, TB_WE_DATA | TB_WE_TAG);
	for (int k = 0; k < 4; k++) {
		static const int tag[4] = { 0, 4, 5, 7 };

		tb_emit_reg(&t.cb, TB_REG_TAG, (uint32_t)tag[k]);
		tb_emit_fill_rect(&t.cb, k, 0, 1, 1);
	}
	tb_emit_post_copy(&t.cb, 0, 0, 0, 0, 4, 1);
	tu_run(&t);
	uint32_t *img = calloc((size_t)TB_QUAD_W * TB_QUAD_H, 4);
	tb_video_scanout(t.b, img, TB_QUAD_W);
	assert_int_equal(img[0], 0xa0b0c0);                /* Id 0: RGB, table 0 */
	assert_int_equal(img[1], (0xc0u ^ 0x80u) << 16 | (255u - 0xc0u) << 8 |
			 0xc0u / 2);                    /* byte 0 = 0xc0 */
	assert_int_equal(img[2], (0xa0u ^ 0x80u) << 16 | (255u - 0xa0u) << 8 |
			 0xa0u / 2);                    /* byte 2 = 0xa0 */
	assert_int_equal(img[3], (0xa0u ^ 0x80u) << 16 | (255u - 0xb0u) << 8 |
			 0xc0u / 2);                    /* RGB through table 3 */
	/* WID_SELECT moves only the table, the format stays */
	tb_emit_wid_select(&t.cb, 4, 0);
	tu_run(&t);
	tb_video_scanout(t.b, img, TB_QUAD_W);
	assert_int_equal(img[1], 0xc0c0c0);
	free(img);
	tb_emit_wid_attr(&t.cb, 4, 0, TB_PIXFMT_COUNT, 0, 0);
	tb_status st = tu_run_fail(&t, TB_ERR_PARAM);
	assert_string_equal(st.message, "packet 0 (VIDEO) at offset 0x0: window "
			    "Id 4 attributes table 0 format 2 byte 0 buffer 0 "
			    "out of range (0..15, 0..4, 0..1, 0..3, 0..3)");
	tb_emit_wid_attr(&t.cb, 4, 0, TB_PIXFMT_INDEX8, 4, 0);
	tu_run_fail(&t, TB_ERR_PARAM);
	tb_emit_wid_attr(&t.cb, 4, 0, TB_PIXFMT_INDEX8, 0, 4);
	tu_run_fail(&t, TB_ERR_PARAM);
	tu_close(&t);
}

/* The attribute entry's display buffer: a tag-3 pixel shows the word of
 * the buffer its entry selects (1M VRAM: four display quadrants); with
 * 256K VRAM buffer 1 does not exist and reads as zero. */
static void scan_buffer(enum tb_vram vram, uint32_t want_b1)
{
	tu_env t;
	tb_config cfg;
	char err[160];

	tb_config_defaults(&cfg);
	cfg.vram = vram;
	t.b = tb_board_create(&cfg, err, sizeof(err));
	assert_non_null(t.b);
	t.rgba = tb_quadrant_alloc(t.b, TB_QUAD_RGBA, -1, err, sizeof(err));
	assert_true(t.rgba >= 0);
	t.z = -1;
	tb_cmdbuf_init(&t.cb);
	tb_emit_reg(&t.cb, TB_REG_DST_QUAD, (uint32_t)t.rgba);
	tb_emit_reg(&t.cb, TB_REG_SRC_QUAD, (uint32_t)t.rgba);
	tb_emit_reg(&t.cb, TB_REG_FG, 0x112233u);
	tb_emit_reg(&t.cb, TB_REG_WRITE_EN, TB_WE_DATA | TB_WE_TAG);
	tb_emit_reg(&t.cb, TB_REG_TAG, 3);
	tb_emit_fill_rect(&t.cb, 0, 0, 2, 1);
	tb_emit_reg(&t.cb, TB_REG_TAG, 0);
	tb_emit_fill_rect(&t.cb, 2, 0, 1, 1);
	tb_emit_post_copy(&t.cb, 0, 0, 0, 0, 3, 1);
	tb_emit_wid_attr(&t.cb, 3, 0, TB_PIXFMT_RGB24, 0, 1);
	tu_run(&t);
	if (vram == TB_VRAM_1M) {
		t.b->pm.phys[TB_PHYS_DISPLAY0 + 1].data[0] = 0x445566u;
		t.b->pm.phys[TB_PHYS_DISPLAY0 + 1].data[2] = 0x778899u;
	}
	uint32_t *img = calloc((size_t)TB_QUAD_W * TB_QUAD_H, 4);
	tb_video_scanout(t.b, img, TB_QUAD_W);
	assert_int_equal(img[0], want_b1);
	assert_int_equal(img[1], 0);        /* buffer 1's word there */
	assert_int_equal(img[2], 0x112233); /* tag 0: buffer 0 */
	tb_emit_wid_attr(&t.cb, 3, 0, TB_PIXFMT_RGB24, 0, 0);
	tu_run(&t);
	tb_video_scanout(t.b, img, TB_QUAD_W);
	assert_int_equal(img[0], 0x112233);
	free(img);
	tu_close(&t);
}

static void test_wid_attr_buffer(void **state)
{
	(void)state;
	scan_buffer(TB_VRAM_1M, 0x445566);
	scan_buffer(TB_VRAM_256K, 0);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_identity_default),
		cmocka_unit_test(test_tables_and_wid_select),
		cmocka_unit_test(test_wid_attr_index8),
		cmocka_unit_test(test_wid_attr_buffer),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

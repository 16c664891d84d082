/*
 * The display buffers of a 1M VRAM board (§3.2: four display quadrants)
 * as the window-Id attribute table selects them: a logical quadrant fixed
 * in display buffer 2 (tb_quadrant_alloc_display) that packets draw into
 * and the scanout shows for pixels whose Id selects it; the post copy
 * writing each pixel into its Id's buffer too (the DDX's DBE flip,
 * docs/video.md); the refusals on a 256K board and for a buffer taken;
 * the stereo mode's right eye through the entry's right-eye buffer.
 */
#include <stdio.h>
#include <stdlib.h>

#include "test_util.h"

#define SEC 1000000000ull

/* a 1M board with an rgba quadrant, t->cb drawing into it */
static void open_1m(tu_env *t)
{
	tb_config cfg;
	char err[160];

	tb_config_defaults(&cfg);
	cfg.vram = TB_VRAM_1M;
	t->b = tb_board_create(&cfg, err, sizeof(err));
	if (!t->b)
		fail_msg("tb_board_create: %s", err);
	t->rgba = tb_quadrant_alloc(t->b, TB_QUAD_RGBA, -1, err, sizeof(err));
	assert_true(t->rgba >= 0);
	assert_true(tb_quadrant_pin(t->b, t->rgba, true));
	t->z = -1;
	tb_cmdbuf_init(&t->cb);
	tb_emit_reg(&t->cb, TB_REG_DST_QUAD, (uint32_t)t->rgba);
	tb_emit_reg(&t->cb, TB_REG_SRC_QUAD, (uint32_t)t->rgba);
	tu_run(t);
}

/* fills x, y, w, h of quad with colour, tagging it tag */
static void fill_tagged(tu_env *t, int quad, int x, int y, int w, int h,
			uint32_t colour, int tag)
{
	tb_emit_reg(&t->cb, TB_REG_DST_QUAD, (uint32_t)quad);
	tb_emit_reg(&t->cb, TB_REG_FG, colour);
	tb_emit_reg(&t->cb, TB_REG_TAG, (uint32_t)tag);
	tb_emit_reg(&t->cb, TB_REG_WRITE_EN, TB_WE_DATA | TB_WE_TAG);
	tb_emit_fill_rect(&t->cb, x, y, w, h);
	tb_emit_reg(&t->cb, TB_REG_WRITE_EN, TB_WE_DATA);
	tu_run(t);
}

static uint32_t monitor_px(tu_env *t, int x, int y)
{
	static uint32_t img[TB_QUAD_W * TB_QUAD_H];

	tb_video_scanout(t->b, img, TB_QUAD_W);
	return img[(size_t)y * TB_QUAD_W + x];
}

static void test_fixed_quadrant_scanned(void **state)
{
	(void)state;
	tu_env t;
	char err[160];
	open_1m(&t);
	int q = tb_quadrant_alloc_display(t.b, 2, err, sizeof(err));
	assert_true(q >= 0);
	/* the screen: tag 3 over 10,10 20x20 in red, the rest tag 0 */
	fill_tagged(&t, t.rgba, 10, 10, 20, 20, 0xff0000, 3);
	tb_video_set_auto_post(t.b, t.rgba, true);
	tb_video_advance(t.b, SEC);
	tb_video_advance(t.b, SEC + SEC / 30);
	/* display buffer 2 holds green where Id 3 will look */
	fill_tagged(&t, q, 0, 0, 64, 64, 0x00ff00, 0);
	assert_int_equal(monitor_px(&t, 15, 15), 0xff0000);
	tb_emit_wid_attr(&t.cb, 3, 0, TB_PIXFMT_RGB24, 0, 2);
	tu_run(&t);
	/* Id 3's pixels come from buffer 2, the others' from buffer 0 */
	assert_int_equal(monitor_px(&t, 15, 15), 0x00ff00);
	assert_int_equal(monitor_px(&t, 35, 15), 0x000000);
	assert_int_equal(monitor_px(&t, 9, 9), 0x000000);
	/* the buffer is taken: a second claim is refused with the reason */
	assert_int_equal(tb_quadrant_alloc_display(t.b, 2, err, sizeof(err)),
			 -1);
	assert_string_equal(err, "display buffer 2 holds quadrant 1 (pixmap), "
			    "which is pinned or in use");
	assert_int_equal(tb_quadrant_alloc_display(t.b, 4, err, sizeof(err)),
			 -1);
	assert_string_equal(err, "display buffer 4 does not exist with 1M "
			    "VRAM");
	/* freed, the slot can be claimed again */
	tb_quadrant_free(t.b, q);
	assert_true(tb_quadrant_alloc_display(t.b, 2, err, sizeof(err)) >= 0);
	tu_close(&t);
}

/* The post copy writes a pixel into the buffer its Id selects as well as
 * into buffer 0, so drawing in a flipped window reaches the monitor. */
static void test_post_copy_into_selected_buffer(void **state)
{
	(void)state;
	tu_env t;
	char err[160];
	open_1m(&t);
	int q = tb_quadrant_alloc_display(t.b, 2, err, sizeof(err));
	assert_true(q >= 0);
	fill_tagged(&t, t.rgba, 100, 50, 8, 4, 0x123456, 5);
	tb_emit_wid_attr(&t.cb, 5, 0, TB_PIXFMT_RGB24, 0, 2);
	tu_run(&t);
	tb_video_set_auto_post(t.b, t.rgba, true);
	tb_video_advance(t.b, SEC);
	assert_int_equal(tb_video_advance(t.b, SEC + SEC / 60 + 1), 1);
	const uint32_t *d2 = tb_quadrant_data(t.b, q);
	assert_int_equal(d2[50 * TB_QUAD_W + 100], 0x123456);
	assert_int_equal(d2[53 * TB_QUAD_W + 107], 0x123456);
	/* pixels of other Ids are not written there */
	assert_int_equal(d2[50 * TB_QUAD_W + 108], 0);
	assert_int_equal(monitor_px(&t, 104, 52), 0x123456);
	/* later drawing in the window reaches the monitor at a refresh */
	tb_emit_reg(&t.cb, TB_REG_DST_QUAD, (uint32_t)t.rgba);
	tb_emit_reg(&t.cb, TB_REG_FG, 0xabcdef);
	tb_emit_fill_rect(&t.cb, 102, 51, 2, 2);
	tu_run(&t);
	assert_int_equal(monitor_px(&t, 102, 51), 0x123456);
	assert_int_equal(tb_video_advance(t.b, SEC + 2 * SEC / 60 + 1), 1);
	assert_int_equal(monitor_px(&t, 102, 51), 0xabcdef);
	assert_int_equal(d2[51 * TB_QUAD_W + 103], 0xabcdef);
	tu_close(&t);
}

static void test_refused_on_256k(void **state)
{
	(void)state;
	tu_env t;
	char err[160];
	tu_open(&t, TB_PATH_FAST, false);
	for (int k = 1; k <= 3; k++) {
		assert_int_equal(tb_quadrant_alloc_display(t.b, k, err,
							   sizeof(err)), -1);
		char want[80];
		snprintf(want, sizeof(want), "display buffer %d does not "
			 "exist with 256K VRAM", k);
		assert_string_equal(err, want);
	}
	tu_close(&t);
}

/* A quadrant paging had put in display buffer 3 goes to system memory
 * with its contents when the buffer is fixed. */
static void test_occupant_paged_out(void **state)
{
	(void)state;
	tu_env t;
	char err[160];
	open_1m(&t);
	int qs[8], n = 0;
	/* fill every physical slot (rgba holds one: 6 more on 1M) */
	for (; n < 6; n++) {
		qs[n] = tb_quadrant_alloc(t.b, TB_QUAD_BUILDUP, -1, err,
					  sizeof(err));
		assert_true(qs[n] >= 0);
		fill_tagged(&t, qs[n], 0, 0, 4, 4, 0x100 + (uint32_t)n, 0);
	}
	tb_stats st;
	tb_stats_get(t.b, &st);
	assert_int_equal(st.page_outs, 0);
	int d = tb_quadrant_alloc_display(t.b, 3, err, sizeof(err));
	assert_true(d >= 0);
	tb_stats_get(t.b, &st);
	assert_int_equal(st.page_outs, 1);
	/* every buildup quadrant kept its pixels, paged or not */
	for (int k = 0; k < n; k++)
		assert_int_equal(tu_px(&t, qs[k], 1, 1), 0x100 + (uint32_t)k);
	/* the fixed one is zero and stays put while the others page */
	assert_int_equal(tb_quadrant_data(t.b, d)[0], 0);
	fill_tagged(&t, d, 0, 0, 1, 1, 0x77, 0);
	for (int k = 0; k < n; k++)
		fill_tagged(&t, qs[k], 2, 2, 1, 1, 0x55, 0);
	assert_int_equal(tb_quadrant_data(t.b, d)[0], 0x77);
	tu_close(&t);
}

static uint32_t eye_px(tu_env *t, enum tb_eye eye, int x, int y)
{
	static uint32_t img[TB_QUAD_W * TB_QUAD_H];

	tb_video_scanout_eye(t->b, eye, img, TB_QUAD_W);
	return img[(size_t)y * TB_QUAD_W + x];
}

/* Stereo (§3): Id 6's entry names buffer 1 for the right eye; the left
 * eye and every other Id read buffer 0; out of stereo mode both eyes are
 * the left image; a stereo word with bits above is refused. */
static void test_stereo_eyes(void **state)
{
	(void)state;
	tu_env t;
	char err[160];
	open_1m(&t);
	int right = tb_quadrant_alloc_display(t.b, 1, err, sizeof(err));
	assert_true(right >= 0);
	fill_tagged(&t, t.rgba, 40, 40, 10, 10, 0xaa0000, 6);
	fill_tagged(&t, t.rgba, 60, 40, 10, 10, 0x00aa00, 7);
	tb_video_set_auto_post(t.b, t.rgba, true);
	tb_video_advance(t.b, SEC);
	tb_video_advance(t.b, SEC + SEC / 30);
	fill_tagged(&t, right, 0, 0, 100, 100, 0x0000bb, 0);
	tb_emit_wid_attr(&t.cb, 6, 0, TB_PIXFMT_RGB24, 0,
			 (int)TB_WID_BUFFERS(0, 1));
	tu_run(&t);
	assert_int_equal(eye_px(&t, TB_EYE_RIGHT, 45, 45), 0xaa0000);
	tb_video_set_stereo(t.b, true);
	assert_int_equal(eye_px(&t, TB_EYE_LEFT, 45, 45), 0xaa0000);
	assert_int_equal(eye_px(&t, TB_EYE_RIGHT, 45, 45), 0x0000bb);
	assert_int_equal(eye_px(&t, TB_EYE_RIGHT, 65, 45), 0x00aa00);
	assert_int_equal(eye_px(&t, TB_EYE_RIGHT, 30, 30), 0x000000);
	/* the post copy does not write the right eye's buffer */
	tb_emit_reg(&t.cb, TB_REG_DST_QUAD, (uint32_t)t.rgba);
	tb_emit_reg(&t.cb, TB_REG_FG, 0x112233);
	tb_emit_fill_rect(&t.cb, 41, 41, 2, 2);
	tu_run(&t);
	assert_true(tb_video_advance(t.b, 2 * SEC) > 0);
	assert_int_equal(eye_px(&t, TB_EYE_LEFT, 41, 41), 0x112233);
	assert_int_equal(eye_px(&t, TB_EYE_RIGHT, 41, 41), 0x0000bb);
	tb_emit_wid_attr(&t.cb, 6, 0, TB_PIXFMT_RGB24, 0, 0x20);
	tb_status st = tu_run_fail(&t, TB_ERR_PARAM);
	assert_string_equal(st.message, "packet 0 (VIDEO) at offset 0x0: window "
			    "Id 6 attributes table 0 format 0 byte 0 buffer 32 "
			    "out of range (0..15, 0..4, 0..1, 0..3, 0..3)");
	tu_close(&t);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_fixed_quadrant_scanned),
		cmocka_unit_test(test_post_copy_into_selected_buffer),
		cmocka_unit_test(test_refused_on_256k),
		cmocka_unit_test(test_occupant_paged_out),
		cmocka_unit_test(test_stereo_eyes),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

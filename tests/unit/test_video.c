/*
 * The video timing generator and the post-rendering copy (§3, §3.3, §5):
 * refresh events at the configured rate (and after a rate change), counted
 * and serviced by the refresh PCE, the auto post copy on refresh, the
 * VIDEO post-copy packet with its tags, and a scanout of a smaller display.
 */
#include <stdlib.h>

#include "test_util.h"

#define SEC 1000000000ull

static void test_refresh_events(void **state)
{
	(void)state;
	tu_env t;
	tu_open(&t, TB_PATH_FAST, false);
	const uint64_t t0 = 5 * SEC;
	assert_int_equal(tb_video_advance(t.b, t0), 0); /* sets the phase */
	assert_int_equal(tb_video_advance(t.b, t0 + SEC / 120), 0);
	assert_int_equal(tb_video_advance(t.b, t0 + SEC), 60);
	assert_int_equal(tb_video_advance(t.b, t0 + SEC), 0);
	tb_stats st;
	tb_stats_get(t.b, &st);
	assert_int_equal(st.refresh_events, 60);
	assert_int_equal(st.pce_runs[TB_PCE_VIDEO_REFRESH], 60);
	assert_int_equal(st.ipe_cycles[0], 60 * 40);
	assert_int_equal(tb_video_frame_count(t.b), 60);
	/* 75 Hz by packet */
	tb_emit_fence(&t.cb, 0);
	t.cb.cmd[0] = TB_HDR(TB_OP_VIDEO, TB_VIDEO_REFRESH_RATE, 2);
	t.cb.cmd[1] = 75000;
	tu_run(&t);
	assert_int_equal(tb_video_advance(t.b, t0 + 2 * SEC), 75);
	assert_int_equal(tb_video_frame_count(t.b), 135);
	tb_stats_reset(t.b);
	assert_int_equal(tb_video_frame_count(t.b), 135);
	tb_emit_fence(&t.cb, 0);
	t.cb.cmd[0] = TB_HDR(TB_OP_VIDEO, TB_VIDEO_REFRESH_RATE, 2);
	t.cb.cmd[1] = 500;
	tb_status s = tu_run_fail(&t, TB_ERR_PARAM);
	assert_string_equal(s.message, "packet 0 (VIDEO) at offset 0x0: "
			    "refresh rate 500 mHz outside 1000..240000");
	tu_close(&t);
}

/* issue 12: a host clock jump (52 days) costs one refresh, at once, and
 * the generator counts on from the new phase */
static void test_clock_jump(void **state)
{
	(void)state;
	tu_env t;
	tu_open(&t, TB_PATH_FAST, false);
	tb_video_set_auto_post(t.b, t.rgba, true);
	assert_int_equal(tb_video_advance(t.b, SEC), 0);
	assert_int_equal(tb_video_advance(t.b, 2 * SEC), 60);
	/* ten seconds are caught up in full ... */
	assert_int_equal(tb_video_advance(t.b, 12 * SEC), 600);
	/* ... fifty-two days are one refresh */
	const uint64_t jump = 12 * SEC + 52ull * 86400 * SEC;
	assert_int_equal(tb_video_advance(t.b, jump), 1);
	assert_int_equal(tb_video_advance(t.b, jump + SEC), 60);
	tb_stats st;
	tb_stats_get(t.b, &st);
	assert_int_equal(st.refresh_events, 60 + 600 + 1 + 60);
	assert_int_equal(tb_video_frame_count(t.b), 60 + 600 + 1 + 60);
	tu_close(&t);
}

static void test_auto_post_copy(void **state)
{
	(void)state;
	tu_env t;
	tu_open(&t, TB_PATH_FAST, false);
	tb_emit_reg(&t.cb, TB_REG_FG, 0x00aa00);
	tb_emit_fill_rect(&t.cb, 100, 100, 10, 10);
	tu_run(&t);
	uint32_t *img = calloc((size_t)TB_QUAD_W * TB_QUAD_H, 4);
	tb_video_scanout(t.b, img, TB_QUAD_W);
	assert_int_equal(img[105 * TB_QUAD_W + 105], 0); /* not yet shown */
	tb_video_set_auto_post(t.b, t.rgba, true);
	tb_video_advance(t.b, 0);
	tb_stats_reset(t.b);
	assert_int_equal(tb_video_advance(t.b, SEC / 60 + 1), 1);
	tb_video_scanout(t.b, img, TB_QUAD_W);
	assert_int_equal(img[105 * TB_QUAD_W + 105], 0x00aa00);
	assert_int_equal(img[99 * TB_QUAD_W + 105], 0);
	tb_stats st;
	tb_stats_get(t.b, &st);
	/* the refresh plus one full-screen post copy (256 x 256 pixels per
	 * IPE: scan_line 1 + draw_copy 2 + write 2) */
	assert_int_equal(st.ipe_cycles[0], 40 + (12 + 8 + 4 + 2) +
			 256 * 256 * 5);
	assert_int_equal(st.ipe_pixels[0], 256 * 256);
	/* the post-rendering copy's own count: one full frame per event */
	assert_int_equal(st.post_copy_pixels, (uint64_t)TB_QUAD_W * TB_QUAD_H);
	assert_int_equal(tb_video_advance(t.b, 3 * SEC / 60 + 1), 2);
	tb_stats_get(t.b, &st);
	assert_int_equal(st.post_copy_pixels,
			 3 * (uint64_t)TB_QUAD_W * TB_QUAD_H);
	tb_video_set_auto_post(t.b, t.rgba, false);
	tb_emit_fill_rect(&t.cb, 0, 0, 1, 1);
	tu_run(&t);
	tb_video_advance(t.b, 2 * SEC);
	tb_video_scanout(t.b, img, TB_QUAD_W);
	assert_int_equal(img[0], 0);
	free(img);
	tu_close(&t);
}

/* The host copies only rows written since the last refresh (the board is
 * charged the full frame each time): later drawing, a VIDEO post copy over
 * the display and a host write through tb_prepare_access all show. */
static void test_auto_post_follows_changes(void **state)
{
	(void)state;
	tu_env t;
	tu_open(&t, TB_PATH_FAST, false);
	uint32_t *img = calloc((size_t)TB_QUAD_W * TB_QUAD_H, 4);
	tb_video_set_auto_post(t.b, t.rgba, true);
	tb_video_advance(t.b, 0);
	tb_emit_reg(&t.cb, TB_REG_FG, 0x0000cc);
	tb_emit_fill_rect(&t.cb, 10, 10, 4, 4);
	tu_run(&t);
	assert_int_equal(tb_video_advance(t.b, SEC / 60 + 1), 1);
	tb_video_scanout(t.b, img, TB_QUAD_W);
	assert_int_equal(img[11 * TB_QUAD_W + 11], 0x0000cc);
	/* a second rectangle far below; the first stays */
	tb_emit_fill_rect(&t.cb, 500, 900, 4, 4);
	tu_run(&t);
	tb_stats_reset(t.b);
	assert_int_equal(tb_video_advance(t.b, 2 * SEC / 60 + 1), 1);
	tb_stats st;
	tb_stats_get(t.b, &st);
	assert_int_equal(st.ipe_pixels[0], 256 * 256); /* full frame */
	tb_video_scanout(t.b, img, TB_QUAD_W);
	assert_int_equal(img[901 * TB_QUAD_W + 501], 0x0000cc);
	assert_int_equal(img[11 * TB_QUAD_W + 11], 0x0000cc);
	/* a post-copy packet overwrites display rows; the next refresh
	 * restores them from the rgba quadrant */
	tb_emit_post_copy(&t.cb, 10, 10, 0, 900, 4, 4);
	tu_run(&t);
	tb_video_scanout(t.b, img, TB_QUAD_W);
	assert_int_equal(img[901 * TB_QUAD_W + 1], 0x0000cc);
	tb_emit_fill_rect(&t.cb, 0, 0, 2, 2);
	tu_run(&t);
	assert_int_equal(tb_video_advance(t.b, 3 * SEC / 60 + 1), 1);
	tb_video_scanout(t.b, img, TB_QUAD_W);
	assert_int_equal(img[901 * TB_QUAD_W + 501], 0x0000cc);
	assert_int_equal(img[901 * TB_QUAD_W + 1], 0);
	assert_int_equal(img[0], 0x0000cc);
	/* a host write (a counted fallback) */
	uint32_t *px = tb_prepare_access(t.b, t.rgba);
	assert_non_null(px);
	px[700 * TB_QUAD_W + 700] = 0x00ff00;
	tb_finish_access(t.b, t.rgba);
	assert_int_equal(tb_video_advance(t.b, 4 * SEC / 60 + 1), 1);
	tb_video_scanout(t.b, img, TB_QUAD_W);
	assert_int_equal(img[700 * TB_QUAD_W + 700], 0x00ff00);
	free(img);
	tu_close(&t);
}

static void test_post_copy_packet_and_small_display(void **state)
{
	(void)state;
	tb_config cfg;
	tb_config_defaults(&cfg);
	cfg.width = 64;
	cfg.height = 48;
	tb_board *b = tb_board_create(&cfg, NULL, 0);
	assert_non_null(b);
	int q = tb_quadrant_alloc(b, TB_QUAD_RGBA, -1, NULL, 0);
	tb_cmdbuf cb;
	tb_cmdbuf_init(&cb);
	tb_emit_reg(&cb, TB_REG_DST_QUAD, (uint32_t)q);
	tb_emit_reg(&cb, TB_REG_SRC_QUAD, (uint32_t)q);
	tb_emit_reg(&cb, TB_REG_WRITE_EN, TB_WE_DATA | TB_WE_TAG);
	tb_emit_reg(&cb, TB_REG_TAG, 3);
	tb_emit_reg(&cb, TB_REG_FG, 0x808080);
	tb_emit_fill_rect(&cb, 200, 300, 5, 5);
	tb_emit_wid_select(&cb, 3, 1);
	for (int c = 0; c < 3; c++)
		tb_emit_ramdac_store(&cb, c, 1, 0x80, 0x11 * (uint32_t)(c + 1));
	tb_emit_post_copy(&cb, 200, 300, 10, 20, 5, 5);
	tb_status st;
	assert_true(tb_cmdbuf_flush(&cb, b, &st));
	uint32_t img[64 * 48];
	tb_video_scanout(b, img, 64);
	for (int y = 0; y < 48; y++)
		for (int x = 0; x < 64; x++) {
			bool in = x >= 10 && x < 15 && y >= 20 && y < 25;
			assert_int_equal(img[y * 64 + x], in ? 0x112233u : 0u);
		}
	tb_cmdbuf_fini(&cb);
	tb_board_destroy(b);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_refresh_events),
		cmocka_unit_test(test_clock_jump),
		cmocka_unit_test(test_auto_post_copy),
		cmocka_unit_test(test_auto_post_follows_changes),
		cmocka_unit_test(test_post_copy_packet_and_small_display),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

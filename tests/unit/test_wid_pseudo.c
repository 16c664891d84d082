/*
 * The per-window 12-bit pseudo-colour register of the window-Id attribute
 * table (§4.2: "a single pixel memory quadrant can store up to sixteen
 * unique color tables that are selected on a per window basis"): VIDEO
 * WID_PSEUDO sets an Id's entry, and a PSEUDO_WID polygon drawn for the
 * registered destination Id indexes that entry's table. Two windows (two
 * tagged rectangles) on two tables get the same quad; the expected pixels
 * are the test's own tables at the index the test computes from the r
 * function. Both paths; the named errors and that WID_ATTR leaves the
 * register alone.
 */
#include <string.h>

#include "test_util.h"

#define W 60
#define H 40
#define AX 20 /* window A: tag 3, table 2 */
#define BX 100 /* window B: tag 5, table 11 */
#define Y0 30

static uint32_t entry(uint32_t table, uint32_t i)
{
	return tu_hash(table * 7919u + i * 31u + 1u) & 0xffffffu;
}

static void load_table(tu_env *t, int tq, uint32_t slot)
{
	uint32_t *d;
	uint32_t off = tb_data_alloc(&t->cb, 4096 * 4, (void **)&d);

	for (uint32_t i = 0; i < 4096; i++)
		d[i] = entry(slot, i);
	tb_emit_table_load(&t->cb, TB_TABLE_PSEUDO, slot, tq,
			   64 * (int)(slot % 8), 64 * (int)(slot / 8), off);
}

/* A window: its rectangle tagged with its Id. */
static void tag_window(tu_env *t, int x, uint32_t wid)
{
	tb_emit_reg(&t->cb, TB_REG_WRITE_EN, TB_WE_TAG);
	tb_emit_reg(&t->cb, TB_REG_TAG, wid);
	tb_emit_fill_rect(&t->cb, x, Y0, W, H);
	tb_emit_reg(&t->cb, TB_REG_WRITE_EN, TB_WE_DATA);
}

/* The r function: a ramp in x and y through 12-bit indices, clamped at
 * both ends inside the box. */
static const tb_linfn ramp = { 70 << 12, 9 << 12, -(int64_t)(1500 << 12) };

static uint32_t index_at(int x, int y)
{
	int64_t v = (ramp.a * x + ramp.b * y + ramp.c) >> 12;
	return v < 0 ? 0 : v > 4095 ? 4095 : (uint32_t)v;
}

/* The same quad over both windows, for Id wid under the clip mask. */
static void draw_for(tu_env *t, uint32_t wid, uint32_t mode)
{
	tb_linfn e[4] = {
		{ 1, 0, -AX }, { -1, 0, BX + W - 1 },
		{ 0, 1, -Y0 }, { 0, -1, Y0 + H - 1 },
	};
	tb_emit_reg(&t->cb, TB_REG_CLIP_MODE, TB_CLIP_DST);
	tb_emit_reg(&t->cb, TB_REG_WINDOW_ID, wid);
	tb_emit_polygon_ext(&t->cb, 0xf, mode, AX, Y0, BX + W - AX, H, e, 4,
			    &ramp, NULL, NULL, NULL, NULL);
}

static const uint32_t PSEUDO_WID = TB_SHADE_PSEUDO | TB_POLY_MODE_PSEUDO_WID;

/* Every pixel of window x is table's entry at the ramp's index. */
static void expect_window(tu_env *t, int x0, uint32_t table, const char *what)
{
	for (int y = Y0; y < Y0 + H; y++)
		for (int x = x0; x < x0 + W; x++) {
			uint32_t i = index_at(x, y), want = entry(table, i);
			uint32_t got = tu_px(t, t->rgba, x, y);
			if (got != want)
				fail_msg("%s: pixel %d,%d %06x, want table %u "
					 "entry %u = %06x", what, x, y, got,
					 table, i, want);
		}
}

static int setup(tu_env *t, enum tb_path path)
{
	char err[160];
	tu_open(t, path, false);
	int tq = tb_quadrant_alloc(t->b, TB_QUAD_TABLE, -1, err, sizeof(err));
	assert_true(tq >= 0);
	load_table(t, tq, 2);
	load_table(t, tq, 11);
	tag_window(t, AX, 3);
	tag_window(t, BX, 5);
	tb_emit_wid_pseudo(&t->cb, 3, true, 2);
	tb_emit_wid_pseudo(&t->cb, 5, true, 11);
	tu_run(t);
	return tq;
}

static void test_two_windows_two_tables(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		setup(&t, (enum tb_path)path);
		draw_for(&t, 3, PSEUDO_WID);
		draw_for(&t, 5, PSEUDO_WID);
		tu_run(&t);
		expect_window(&t, AX, 2, path ? "reference, Id 3" : "fast, Id 3");
		expect_window(&t, BX, 11, path ? "reference, Id 5" : "fast, Id 5");
		/* the gap between the windows (tag 0) is never drawn */
		for (int x = AX + W; x < BX; x++)
			assert_int_equal(tu_px(&t, t.rgba, x, Y0 + 5), 0);

		/* WID_ATTR (table, format, byte, buffer) leaves the
		 * register; WID_PSEUDO moves Id 3 onto table 11 */
		tb_emit_wid_attr(&t.cb, 3, 1, TB_PIXFMT_RGB24, 0, 0);
		draw_for(&t, 3, PSEUDO_WID);
		tu_run(&t);
		expect_window(&t, AX, 2, "Id 3 after WID_ATTR");
		tb_emit_wid_pseudo(&t.cb, 3, true, 11);
		draw_for(&t, 3, PSEUDO_WID);
		tu_run(&t);
		expect_window(&t, AX, 11, "Id 3 moved to table 11");
		expect_window(&t, BX, 11, "Id 5 untouched");
		tb_stats s;
		tb_stats_get(t.b, &s);
		assert_int_equal(s.pce_runs[TB_PCE_DRAW_PSEUDO], 4);
		tu_close(&t);
	}
}

static void test_errors(void **state)
{
	(void)state;
	tu_env t;
	setup(&t, TB_PATH_FAST);
	/* an Id whose register is off: power-on state, and switched off */
	draw_for(&t, 4, PSEUDO_WID);
	tb_status st = tu_run_fail(&t, TB_ERR_TABLE);
	assert_string_equal(st.message, "packet 2 (QUAD) at offset 0x6: "
			    "window Id 4 has 12-bit pseudo colour off (VIDEO "
			    "WID_PSEUDO)");
	tb_emit_wid_pseudo(&t.cb, 5, false, 0);
	draw_for(&t, 5, PSEUDO_WID);
	st = tu_run_fail(&t, TB_ERR_TABLE);
	assert_string_equal(st.message, "packet 3 (QUAD) at offset 0xa: "
			    "window Id 5 has 12-bit pseudo colour off (VIDEO "
			    "WID_PSEUDO)");
	/* on, with a table that is not loaded */
	tb_emit_wid_pseudo(&t.cb, 6, true, 7);
	draw_for(&t, 6, PSEUDO_WID);
	st = tu_run_fail(&t, TB_ERR_TABLE);
	assert_string_equal(st.message, "packet 3 (QUAD) at offset 0xa: "
			    "pseudo-colour table 7 (window Id 6's) is not "
			    "loaded");
	/* the flag without the pseudo-colour mode, or with a table too */
	draw_for(&t, 3, TB_SHADE_RGB | TB_POLY_MODE_PSEUDO_WID);
	st = tu_run_fail(&t, TB_ERR_PARAM);
	assert_string_equal(st.message, "packet 2 (QUAD) at offset 0x6: "
			    "PSEUDO_WID needs the PSEUDO shading mode and "
			    "table bits 4-7 clear (mode 0x10000)");
	draw_for(&t, 3, PSEUDO_WID | TB_POLY_MODE_PSEUDO_TABLE(2));
	st = tu_run_fail(&t, TB_ERR_PARAM);
	assert_string_equal(st.message, "packet 2 (QUAD) at offset 0x6: "
			    "PSEUDO_WID needs the PSEUDO shading mode and "
			    "table bits 4-7 clear (mode 0x10021)");
	/* the register's own ranges */
	tb_emit_wid_pseudo(&t.cb, 16, true, 0);
	st = tu_run_fail(&t, TB_ERR_PARAM);
	assert_string_equal(st.message, "packet 0 (VIDEO) at offset 0x0: "
			    "window Id 16 12-bit pseudo colour 1 table 0 out "
			    "of range (0..15, 0..1, 0..15)");
	tb_emit_wid_pseudo(&t.cb, 3, true, 16);
	st = tu_run_fail(&t, TB_ERR_PARAM);
	assert_string_equal(st.message, "packet 0 (VIDEO) at offset 0x0: "
			    "window Id 3 12-bit pseudo colour 1 table 16 out "
			    "of range (0..15, 0..1, 0..15)");
	/* nothing of the refused packets was drawn, and the board goes on */
	for (int x = AX; x < BX + W; x += 7)
		assert_int_equal(tu_px(&t, t.rgba, x, Y0 + 9), 0);
	draw_for(&t, 3, PSEUDO_WID);
	tu_run(&t);
	expect_window(&t, AX, 2, "Id 3 after the errors");
	tu_close(&t);
}

/* POLYLINE (§4.2: outlines and lines "share the same level of
 * functionality"): the style word's pseudo-colour byte. One horizontal
 * line across both windows, drawn for each Id with PSEUDO_WID and once
 * with an explicit table; its r runs 0 .. 4095 << 12 along it. */
static void line_across(tu_env *t, uint32_t wid, uint32_t style, int y)
{
	tb_line_seg seg;
	int c0[3] = { 0, 0, 0 }, c1[3] = { 255, 0, 0 };
	tb_line_setup(&seg, AX, y, BX + W - 1, y, 0.5, c0, c1, 0, 0);
	/* r: 12-bit index 0 at AX to 4095 at the far end (the 8.16 colour
	 * function's own scale gives 255.99 / 16 per index) */
	double span = BX + W - 1 - AX;
	seg.r = (tb_linfn){ (int64_t)(4095.0 * 4096 / span), 0,
			    -(int64_t)(4095.0 * 4096 / span) * AX + 2048 };
	tb_emit_reg(&t->cb, TB_REG_CLIP_MODE, TB_CLIP_DST);
	tb_emit_reg(&t->cb, TB_REG_WINDOW_ID, wid);
	tb_emit_polyline(&t->cb, 0, style, 0, &seg, 1);
}

static void expect_line(tu_env *t, int x0, int y, uint32_t table,
			const char *what)
{
	double span = BX + W - 1 - AX;
	int64_t a = (int64_t)(4095.0 * 4096 / span);
	for (int x = x0; x < x0 + W; x++) {
		int64_t r = a * x - a * AX + 2048;
		uint32_t i = r < 0 ? 0 : r >> 12 > 4095 ? 4095 : (uint32_t)(r >> 12);
		uint32_t want = entry(table, i), got = tu_px(t, t->rgba, x, y);
		if (got != want)
			fail_msg("%s: pixel %d,%d %06x, want table %u entry %u = "
				 "%06x", what, x, y, got, table, i, want);
	}
}

static void test_polyline(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		setup(&t, (enum tb_path)path);
		line_across(&t, 3, TB_POLYLINE_STYLE_PSEUDO_WID, Y0 + 10);
		line_across(&t, 5, TB_POLYLINE_STYLE_PSEUDO_WID, Y0 + 10);
		/* an explicit table, whatever the Id's entry says */
		line_across(&t, 3, TB_POLYLINE_STYLE_PSEUDO |
			    TB_POLYLINE_STYLE_PSEUDO_TABLE(11), Y0 + 20);
		tu_run(&t);
		expect_line(&t, AX, Y0 + 10, 2, "line in Id 3");
		expect_line(&t, BX, Y0 + 10, 11, "line in Id 5");
		expect_line(&t, AX, Y0 + 20, 11, "line with table 11");
		tb_stats s;
		tb_stats_get(t.b, &s);
		assert_int_equal(s.pce_runs[TB_PCE_DRAW_PSEUDO], 3);
		tu_close(&t);
	}
	tu_env t;
	setup(&t, TB_PATH_FAST);
	line_across(&t, 4, TB_POLYLINE_STYLE_PSEUDO_WID, Y0 + 10);
	tb_status st = tu_run_fail(&t, TB_ERR_TABLE);
	assert_string_equal(st.message, "packet 2 (POLYLINE) at offset 0x6: "
			    "window Id 4 has 12-bit pseudo colour off (VIDEO "
			    "WID_PSEUDO)");
	line_across(&t, 3, TB_POLYLINE_STYLE_PSEUDO |
		    TB_POLYLINE_STYLE_PSEUDO_TABLE(7), Y0 + 10);
	st = tu_run_fail(&t, TB_ERR_TABLE);
	assert_string_equal(st.message, "packet 2 (POLYLINE) at offset 0x6: "
			    "pseudo-colour table 7 is not loaded");
	line_across(&t, 3, TB_POLYLINE_STYLE_PSEUDO_WID |
		    TB_POLYLINE_STYLE_PSEUDO_TABLE(2), Y0 + 10);
	st = tu_run_fail(&t, TB_ERR_PARAM);
	assert_string_equal(st.message, "packet 2 (POLYLINE) at offset 0x6: "
			    "line style pseudo-colour byte 0x22 (PSEUDO 0x01 "
			    "with a table in bits 4-7, or PSEUDO_WID 0x02 "
			    "alone)");
	tu_close(&t);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_two_windows_two_tables),
		cmocka_unit_test(test_errors),
		cmocka_unit_test(test_polyline),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

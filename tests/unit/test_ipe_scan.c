/*
 * IPE scanning (§2.2, §3, §3.3): interleave ownership (IPE (i, j) owns
 * x mod 5 == i, y mod 4 == j), Id alignment from every corner, the
 * staircase scan of LINE against an independent Bresenham (both minor-step
 * rules, all octants), spans, overlapped area copies in every direction
 * and between quadrants, and stippled / opaque stippled bitmaps with a
 * non-aligned source. Drawing cases run on both paths.
 */
#include <stdlib.h>
#include <string.h>

#include "board_priv.h"
#include "test_util.h"

static void test_ownership_one_pixel(void **state)
{
	(void)state;
	tu_env t;
	tu_open(&t, TB_PATH_REFERENCE, false);
	const int pts[][2] = { { 0, 0 }, { 4, 3 }, { 5, 4 }, { 1279, 1023 },
			       { 638, 513 }, { 12, 7 } };
	for (size_t k = 0; k < sizeof(pts) / sizeof(pts[0]); k++) {
		tb_stats_reset(t.b);
		tb_emit_fill_rect(&t.cb, pts[k][0], pts[k][1], 1, 1);
		tu_run(&t);
		tb_stats st;
		tb_stats_get(t.b, &st);
		int owner = (pts[k][1] % 4) * 5 + pts[k][0] % 5;
		for (int i = 0; i < TB_NUM_IPES; i++)
			assert_int_equal(st.ipe_pixels[i], i == owner);
	}
	tu_close(&t);
}

static void test_ownership_rect_counts(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		tu_open(&t, (enum tb_path)path, false);
		tb_emit_fill_rect(&t.cb, 2, 3, 13, 7);
		tu_run(&t);
		tb_stats st;
		tb_stats_get(t.b, &st);
		uint64_t want[TB_NUM_IPES] = { 0 };
		for (int y = 3; y < 10; y++)
			for (int x = 2; x < 15; x++)
				want[(y % 4) * 5 + x % 5]++;
		assert_memory_equal(st.ipe_pixels, want, sizeof(want));
		tu_close(&t);
	}
}

static void test_id_alignment(void **state)
{
	(void)state;
	for (int lo = 0; lo < 12; lo++)
		for (int hi = lo; hi < lo + 12; hi++)
			for (int m = 4; m <= 5; m++)
				for (int r = 0; r < m; r++) {
					int f = scan_align(lo, hi, m, r, 1);
					int b = scan_align(lo, hi, m, r, -1);
					int wf = lo, wb = hi;
					while (wf % m != r)
						wf++;
					while (((wb % m) + m) % m != r)
						wb--;
					assert_int_equal(f, wf);
					assert_int_equal(b, wb);
					int n = 0;
					for (int x = lo; x <= hi; x++)
						n += x % m == r;
					assert_int_equal(scan_count_mod(lo, hi - lo + 1,
									m, r), n);
				}
}

static void check_line(tu_env *t, int x0, int y0, int x1, int y1, bool oz)
{
	static int want[2600][2];
	tb_emit_reg(&t->cb, TB_REG_ROP, TB_ROP_XOR); /* a pixel drawn twice shows */
	tb_emit_reg(&t->cb, TB_REG_FG, 1);
	tu_emit_bres_line(&t->cb, x0, y0, x1, y1, oz);
	tu_run(t);
	int n = tu_bres_pixels(x0, y0, x1, y1, oz, want, 2600);
	int minx = x0 < x1 ? x0 : x1, maxx = x0 < x1 ? x1 : x0;
	int miny = y0 < y1 ? y0 : y1, maxy = y0 < y1 ? y1 : y0;
	int drawn = 0;
	for (int y = miny; y <= maxy; y++)
		for (int x = minx; x <= maxx; x++)
			drawn += tu_px(t, t->rgba, x, y) != 0;
	assert_int_equal(drawn, n);
	for (int k = 0; k < n; k++)
		if (tu_px(t, t->rgba, want[k][0], want[k][1]) != 1)
			fail_msg("line %d,%d-%d,%d%s: pixel %d (%d,%d) not drawn",
				 x0, y0, x1, y1, oz ? " (>= 0)" : "", k,
				 want[k][0], want[k][1]);
	/* erase it again for the next line */
	tu_emit_bres_line(&t->cb, x0, y0, x1, y1, oz);
	tu_run(t);
	tb_emit_reg(&t->cb, TB_REG_ROP, TB_ROP_COPY);
	tu_run(t);
}

static void test_staircase_vs_bresenham(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		tu_open(&t, (enum tb_path)path, false);
		srand(7);
		/* every octant and the axis cases around 100,100 */
		for (int dy = -3; dy <= 3; dy++)
			for (int dx = -3; dx <= 3; dx++)
				for (int oz = 0; oz < 2; oz++)
					check_line(&t, 100, 100, 100 + dx * 7,
						   100 + dy * 5, oz);
		for (int k = 0; k < 150; k++) {
			int x0 = rand() % 1280, y0 = rand() % 1024;
			int x1 = rand() % 1280, y1 = rand() % 1024;
			if (k % 2) { /* short ones too */
				x1 = x0 + rand() % 21 - 10;
				y1 = y0 + rand() % 21 - 10;
				x1 = x1 < 0 ? 0 : x1 > 1279 ? 1279 : x1;
				y1 = y1 < 0 ? 0 : y1 > 1023 ? 1023 : y1;
			}
			check_line(&t, x0, y0, x1, y1, k % 3 == 0);
		}
		tu_close(&t);
	}
}

static void test_spans(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		tu_open(&t, (enum tb_path)path, false);
		const int32_t s[] = { 3, 4, 10, 0, 5, 1, 1270, 6, 10, 20, 7, 0 };
		tb_emit_reg(&t.cb, TB_REG_FG, 0x77);
		tb_emit_spans(&t.cb, s, 4);
		tu_run(&t);
		for (int y = 3; y < 8; y++)
			for (int x = 0; x < 1280; x++) {
				bool in = (y == 4 && x >= 3 && x < 13) ||
					  (y == 5 && x == 0) ||
					  (y == 6 && x >= 1270);
				assert_int_equal(tu_px(&t, t.rgba, x, y),
						 in ? 0x77u : 0u);
			}
		tu_close(&t);
	}
}

static uint32_t pat(int x, int y)
{
	return tu_hash(5u * 7919u + (uint32_t)(y * TB_QUAD_W + x));
}

static void test_copy_every_direction(void **state)
{
	(void)state;
	const int w = 23, h = 17, sx = 300, sy = 200;
	for (int path = 0; path < 2; path++) {
		for (int dir = 0; dir < 10; dir++) {
			tu_env t;
			tu_open(&t, (enum tb_path)path, false);
			int other = -1;
			if (dir == 9) {
				other = tb_quadrant_alloc(t.b, TB_QUAD_RGBA, -1,
							  NULL, 0);
			}
			tu_pattern(&t, t.rgba, 5);
			if (other >= 0)
				tb_emit_reg(&t.cb, TB_REG_DST_QUAD,
					    (uint32_t)other);
			/* 8 overlapping directions, no move, and across
			 * quadrants */
			static const int off[10][2] = {
				{ -3, -2 }, { 0, -2 }, { 3, -2 }, { -3, 0 },
				{ 3, 0 }, { -3, 2 }, { 0, 2 }, { 3, 2 },
				{ 0, 0 }, { 1, 1 } };
			int dx = sx + off[dir][0], dy = sy + off[dir][1];
			tb_emit_copy_area(&t.cb, sx, sy, dx, dy, w, h);
			tu_run(&t);
			int q = other >= 0 ? other : t.rgba;
			for (int y = dy - 2; y < dy + h + 2; y++)
				for (int x = dx - 2; x < dx + w + 2; x++) {
					bool in = x >= dx && x < dx + w && y >= dy &&
						  y < dy + h;
					uint32_t want = in ? pat(sx + x - dx, sy + y - dy)
						: other >= 0 ? 0 : pat(x, y);
					if (tu_px(&t, q, x, y) != want)
						fail_msg("path %d copy by %d,%d: pixel "
							 "%d,%d is %08x, want %08x",
							 path, off[dir][0], off[dir][1],
							 x, y, tu_px(&t, q, x, y), want);
				}
			tu_close(&t);
		}
	}
}

static void test_bitmap_stipple_opaque(void **state)
{
	(void)state;
	uint8_t bits[3][6];
	for (int k = 0; k < 18; k++)
		bits[k / 6][k % 6] = (uint8_t)tu_hash((uint32_t)k + 99);
	for (int path = 0; path < 2; path++)
		for (uint32_t flags = 0; flags < 4; flags++) {
			tu_env t;
			tu_open(&t, (enum tb_path)path, false);
			tb_emit_reg(&t.cb, TB_REG_FG, 0xf0f0f0);
			tb_emit_reg(&t.cb, TB_REG_BG, 0x0b0b0b);
			tb_emit_fill_rect(&t.cb, 0, 0, 40, 4);
			tb_emit_reg(&t.cb, TB_REG_FG, 0x123456);
			tb_emit_reg(&t.cb, TB_REG_BG, 0x654321);
			uint32_t o = tb_data_append(&t.cb, bits, sizeof(bits));
			/* 29 pixels from bit 13 of each 6-byte row */
			tb_emit_bitmap(&t.cb, flags, 7, 1, 29, 3, o, 6, 13);
			tu_run(&t);
			for (int y = 0; y < 4; y++)
				for (int x = 0; x < 40; x++) {
					uint32_t want = 0xf0f0f0;
					if (y >= 1 && y < 4 && x >= 7 && x < 36) {
						int b = 13 + x - 7;
						int byte = bits[y - 1][b / 8];
						bool bit = flags & TB_BITMAP_MSB_FIRST
							? (byte >> (7 - b % 8)) & 1
							: (byte >> (b % 8)) & 1;
						if (bit)
							want = 0x123456;
						else if (flags & TB_BITMAP_OPAQUE)
							want = 0x654321;
					}
					assert_int_equal(tu_px(&t, t.rgba, x, y),
							 want);
				}
			tu_close(&t);
		}
}

/* The closed form of the staircase (scan_stair_closed) against the walk,
 * pixel by pixel, over random packets: those in Bresenham form agree at
 * every k; the form is refused for the others. And LINE packets that
 * leave the quadrant at their last pixel are still refused undrawn. */
static void test_staircase_closed_form(void **state)
{
	(void)state;
	uint32_t r = 12345;
	int closed = 0;
	for (int n = 0; n < 20000; n++) {
		r = tu_hash(r + (uint32_t)n);
		struct tb_instr in;
		memset(&in, 0, sizeof(in));
		in.op = TB_OP_LINE;
		in.flags = r & (TB_LINE_XNEG | TB_LINE_YNEG | TB_LINE_YMAJOR |
				TB_LINE_STEP_ON_ZERO);
		int32_t major = (int32_t)(tu_hash(r ^ 1) % 400);
		int32_t minor = (int32_t)(tu_hash(r ^ 2) % 400) + 1;
		if (n % 3 == 0) /* arbitrary functions too */
			major = (int32_t)(tu_hash(r ^ 5) % 801) - 400;
		int32_t c = -(int32_t)(tu_hash(r ^ 3) % (uint32_t)(minor + 2));
		bool ym = (in.flags & TB_LINE_YMAJOR) != 0;
		in.u.line.a = ym ? -minor : major;
		in.u.line.b = ym ? major : -minor;
		in.u.line.c = c;
		in.u.line.x = 640;
		in.u.line.y = 512;
		in.u.line.count = 300;
		struct stair_form sf;
		if (!scan_stair_closed(&in, &sf))
			continue;
		closed++;
		struct scan_stair st;
		scan_stair_init(&st, &in);
		int sx = (in.flags & TB_LINE_XNEG) ? -1 : 1;
		int sy = (in.flags & TB_LINE_YNEG) ? -1 : 1;
		for (int k = 0; k < 300; k++) {
			int64_t m = scan_stair_minor_steps(&sf, k);
			int64_t x = 640 + sx * (ym ? m : k);
			int64_t y = 512 + sy * (ym ? k : m);
			if (x != st.x || y != st.y)
				fail_msg("packet %d (a %d b %d c %d flags 0x%x): "
					 "pixel %d walked at %d,%d, closed form "
					 "%lld,%lld", n, in.u.line.a,
					 in.u.line.b, c, in.flags, k, st.x,
					 st.y, (long long)x, (long long)y);
			scan_stair_step(&st);
		}
	}
	assert_true(closed > 5000);

	tu_env t;
	tu_open(&t, TB_PATH_FAST, false);
	tb_emit_reg(&t.cb, TB_REG_FG, 0xff00ffu);
	tu_emit_bres_line(&t.cb, 1270, 10, 1279, 20, true); /* inside */
	tu_run(&t);
	assert_int_equal(tu_px(&t, t.rgba, 1279, 20), 0xff00ffu);
	/* one pixel more leaves the quadrant at its last pixel */
	tb_emit_line(&t.cb, TB_LINE_STEP_ON_ZERO, 1270, 100, 11, 20, -22, -11);
	tb_status st = tu_run_fail(&t, TB_ERR_COORD);
	assert_non_null(strstr(st.message, "line pixel 10 at 1280"));
	assert_int_equal(tu_px(&t, t.rgba, 1270, 100), 0);
	/* a LINE list: checked whole before any line is drawn */
	tb_emit_line_join(&t.cb, TB_LINE_STEP_ON_ZERO, 10, 200, 5, 0, -8, -4);
	tb_emit_line_join(&t.cb, TB_LINE_STEP_ON_ZERO, 1270, 100, 11, 20,
			  -22, -11);
	st = tu_run_fail(&t, TB_ERR_COORD);
	assert_non_null(strstr(st.message, "list line 1 pixel 10 at 1280"));
	assert_int_equal(tu_px(&t, t.rgba, 10, 200), 0);
	/* 0x20 is STYLE (test_pattern); 0x80 is no flag */
	tb_emit_line_join(&t.cb, 0x80, 10, 200, 5, 0, -8, -4);
	st = tu_run_fail(&t, TB_ERR_PARAM);
	assert_non_null(strstr(st.message, "line 0: flags 0x80"));
	const uint32_t empty[2] = { TB_HDR(TB_OP_LINE, TB_LINE_LIST, 2), 0 };
	assert_false(tb_submit(t.b, empty, 2, NULL, 0, &st));
	assert_int_equal(st.error, TB_ERR_LENGTH);
	tb_emit_line_join(&t.cb, TB_LINE_STEP_ON_ZERO, 10, 200, 5, 0, -8, -4);
	tb_emit_line_join(&t.cb, TB_LINE_STEP_ON_ZERO | TB_LINE_YMAJOR, 20,
			  200, 5, 0, -8, -4);
	tu_run(&t);
	assert_int_equal(tu_px(&t, t.rgba, 14, 200), 0xff00ffu);
	assert_int_equal(tu_px(&t, t.rgba, 20, 204), 0xff00ffu);
	assert_int_equal(tu_px(&t, t.rgba, 15, 200), 0);
	tu_close(&t);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_ownership_one_pixel),
		cmocka_unit_test(test_ownership_rect_counts),
		cmocka_unit_test(test_id_alignment),
		cmocka_unit_test(test_staircase_vs_bresenham),
		cmocka_unit_test(test_staircase_closed_form),
		cmocka_unit_test(test_spans),
		cmocka_unit_test(test_copy_every_direction),
		cmocka_unit_test(test_bitmap_stipple_opaque),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

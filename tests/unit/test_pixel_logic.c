/*
 * Pixel logic (§3.3): the 16 raster ops under plane masks against an
 * independent per-bit truth table, tag clipping of the destination and of
 * an area copy's source (§4.4), the visibility test for every z function,
 * and the write enables. Every case runs on both rendering paths.
 */
#include "test_util.h"

#define SEED 11u

static uint32_t pattern_at(int x, int y)
{
	return tu_hash(SEED * 7919u + (uint32_t)(y * TB_QUAD_W + x));
}

/* X11 function code: result bit = bit (3 - 2s - d) of the code */
static uint32_t rop_truth(unsigned rop, uint32_t s, uint32_t d)
{
	uint32_t r = 0;
	for (int k = 0; k < 32; k++) {
		unsigned sb = (s >> k) & 1, db = (d >> k) & 1;
		r |= (uint32_t)((rop >> (3 - 2 * sb - db)) & 1) << k;
	}
	return r;
}

static void test_rops_planemasks(void **state)
{
	(void)state;
	static const uint32_t pms[] = { 0xffffffffu, 0x00ff00f0u, 0u,
					0x80000001u };
	for (int path = 0; path < 2; path++) {
		tu_env t;
		tu_open(&t, (enum tb_path)path, false);
		tu_pattern(&t, t.rgba, SEED);
		const uint32_t fg = 0x5a3cf00fu;
		int y = 0;
		for (unsigned rop = 0; rop < 16; rop++) {
			for (unsigned p = 0; p < 4; p++, y += 3) {
				tb_emit_reg(&t.cb, TB_REG_FG, fg);
				tb_emit_reg(&t.cb, TB_REG_ROP, rop);
				tb_emit_reg(&t.cb, TB_REG_PLANEMASK, pms[p]);
				tb_emit_fill_rect(&t.cb, 3 + (int)rop, y, 37, 2);
				tu_run(&t);
				for (int yy = y; yy < y + 3; yy++) {
					for (int x = 0; x < 60; x++) {
						uint32_t d = pattern_at(x, yy);
						bool in = yy < y + 2 &&
							  x >= 3 + (int)rop &&
							  x < 40 + (int)rop;
						uint32_t want = in
							? (rop_truth(rop, fg, d) & pms[p]) |
							  (d & ~pms[p])
							: d;
						uint32_t got = tu_px(&t, t.rgba, x, yy);
						if (got != want)
							fail_msg("path %d rop %u pm %08x "
								 "pixel %d,%d: %08x, want %08x",
								 path, rop, pms[p], x, yy,
								 got, want);
					}
				}
			}
		}
		tu_close(&t);
	}
}

static void test_dst_tag_clip(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		tu_open(&t, (enum tb_path)path, false);
		/* window 3 on the left, window 5 on the right: tags only */
		tb_emit_reg(&t.cb, TB_REG_WRITE_EN, TB_WE_TAG);
		tb_emit_reg(&t.cb, TB_REG_TAG, 3);
		tb_emit_fill_rect(&t.cb, 0, 0, 20, 10);
		tb_emit_reg(&t.cb, TB_REG_TAG, 5);
		tb_emit_fill_rect(&t.cb, 20, 0, 20, 10);
		tb_emit_reg(&t.cb, TB_REG_WRITE_EN, TB_WE_DATA);
		tb_emit_reg(&t.cb, TB_REG_CLIP_MODE, TB_CLIP_DST);
		tb_emit_reg(&t.cb, TB_REG_WINDOW_ID, 5);
		tb_emit_reg(&t.cb, TB_REG_FG, 0x00abcdefu);
		tb_stats st;
		tu_run(&t);
		tb_stats_reset(t.b);
		tb_emit_fill_rect(&t.cb, 10, 2, 20, 5); /* straddles both */
		tu_run(&t);
		for (int y = 0; y < 10; y++)
			for (int x = 0; x < 40; x++) {
				bool drawn = x >= 20 && x < 30 && y >= 2 && y < 7;
				assert_int_equal(tu_px(&t, t.rgba, x, y),
						 drawn ? 0x00abcdefu : 0);
				assert_int_equal(tu_tag(&t, t.rgba, x, y),
						 x < 20 ? 3 : 5);
			}
		tb_stats_get(t.b, &st);
		uint64_t sum = 0;
		for (int i = 0; i < TB_NUM_IPES; i++)
			sum += st.ipe_pixels[i];
		assert_int_equal(sum, 50); /* only the written pixels count */
		tu_close(&t);
	}
}

static void test_copy_src_clip(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		for (unsigned mode = TB_CLIP_SRC; mode <= TB_CLIP_BOTH; mode++) {
			tu_env t;
			tu_open(&t, (enum tb_path)path, false);
			tu_pattern(&t, t.rgba, SEED);
			/* source tags: 1 in columns x % 3 == 0, else 2;
			 * destination tags: 7 on rows y even, else 2 */
			tb_emit_reg(&t.cb, TB_REG_WRITE_EN, TB_WE_TAG);
			for (int x = 0; x < 30; x++) {
				tb_emit_reg(&t.cb, TB_REG_TAG, x % 3 ? 2 : 1);
				tb_emit_fill_rect(&t.cb, x, 0, 1, 10);
			}
			for (int y = 100; y < 110; y++) {
				tb_emit_reg(&t.cb, TB_REG_TAG, y % 2 ? 2 : 7);
				tb_emit_fill_rect(&t.cb, 200, y, 30, 1);
			}
			tb_emit_reg(&t.cb, TB_REG_WRITE_EN, TB_WE_DATA);
			tb_emit_reg(&t.cb, TB_REG_CLIP_MODE, mode);
			tb_emit_reg(&t.cb, TB_REG_SRC_ID, 1);
			tb_emit_reg(&t.cb, TB_REG_WINDOW_ID, 7);
			tb_emit_copy_area(&t.cb, 0, 0, 200, 100, 30, 10);
			tu_run(&t);
			for (int y = 0; y < 10; y++)
				for (int x = 0; x < 30; x++) {
					bool src_ok = x % 3 == 0;
					bool dst_ok = (100 + y) % 2 == 0;
					bool copied = src_ok &&
						      (mode == TB_CLIP_SRC || dst_ok);
					uint32_t want = copied ? pattern_at(x, y)
							       : pattern_at(200 + x, 100 + y);
					assert_int_equal(tu_px(&t, t.rgba, 200 + x,
							       100 + y), want);
					/* tags are not copied */
					assert_int_equal(tu_tag(&t, t.rgba, 200 + x,
								100 + y),
							 (100 + y) % 2 ? 2 : 7);
				}
			tu_close(&t);
		}
	}
}

static bool z_ref(unsigned f, uint32_t n, uint32_t o)
{
	switch (f) {
	case TB_Z_ALWAYS: return true;
	case TB_Z_NEVER: return false;
	case TB_Z_LESS: return n < o;
	case TB_Z_LEQUAL: return !(n > o);
	case TB_Z_EQUAL: return !(n < o) && !(n > o);
	case TB_Z_GEQUAL: return !(n < o);
	case TB_Z_GREATER: return n > o;
	default: return n < o || n > o;
	}
}

static void test_visibility_all_zfuncs(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		for (unsigned f = 0; f < TB_Z_COUNT; f++) {
			tu_env t;
			tu_open(&t, (enum tb_path)path, true);
			tu_pattern(&t, t.rgba, SEED);
			tu_pattern(&t, t.z, SEED + 1);
			/* every z equals the stored one somewhere: copy a
			 * constant onto a few pixels */
			const uint32_t zc = 0x80000000u;
			tb_emit_reg(&t.cb, TB_REG_CLEAR_Z, zc);
			tb_emit_clear(&t.cb, TB_CLEAR_DEPTH, 4, 4, 3, 1);
			tb_emit_reg(&t.cb, TB_REG_ZFUNC, f);
			tb_emit_reg(&t.cb, TB_REG_WRITE_EN, TB_WE_DATA | TB_WE_Z);
			tb_linfn in = { 0, 0, 1 }, zero = { 0, 0, 0 };
			tb_linfn edges[3] = { in, in, in };
			tb_linfn r = { 0, 0, 0x12ll << 16 }, z = { 0, 0,
				(int64_t)zc << 16 };
			tb_emit_polygon(&t.cb, 0, 0, 0, 16, 8, edges, 3, &r,
					&zero, &zero, &z);
			tu_run(&t);
			for (int y = 0; y < 9; y++)
				for (int x = 0; x < 17; x++) {
					uint32_t old = (y == 4 && x >= 4 && x < 7)
						? zc : tu_hash((SEED + 1) * 7919u +
							(uint32_t)(y * TB_QUAD_W + x));
					bool inside = x < 16 && y < 8;
					bool pass = inside && z_ref(f, zc, old);
					assert_int_equal(tu_px(&t, t.rgba, x, y),
							 pass ? 0x120000u
							      : pattern_at(x, y));
					assert_int_equal(tu_px(&t, t.z, x, y),
							 pass ? zc : old);
				}
			tu_close(&t);
		}
	}
}

static void test_write_enables(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		tu_open(&t, (enum tb_path)path, false);
		tb_emit_reg(&t.cb, TB_REG_FG, 0x11223344u);
		tb_emit_reg(&t.cb, TB_REG_TAG, 9);
		tb_emit_reg(&t.cb, TB_REG_WRITE_EN, TB_WE_TAG);
		tb_emit_fill_rect(&t.cb, 0, 0, 4, 1);
		tb_emit_reg(&t.cb, TB_REG_WRITE_EN, TB_WE_DATA | TB_WE_TAG);
		tb_emit_reg(&t.cb, TB_REG_TAG, 4);
		tb_emit_fill_rect(&t.cb, 0, 1, 4, 1);
		tb_emit_reg(&t.cb, TB_REG_WRITE_EN, 0);
		tb_emit_fill_rect(&t.cb, 0, 2, 4, 1);
		tu_run(&t);
		for (int x = 0; x < 4; x++) {
			assert_int_equal(tu_px(&t, t.rgba, x, 0), 0);
			assert_int_equal(tu_tag(&t, t.rgba, x, 0), 9);
			assert_int_equal(tu_px(&t, t.rgba, x, 1), 0x11223344u);
			assert_int_equal(tu_tag(&t, t.rgba, x, 1), 4);
			assert_int_equal(tu_px(&t, t.rgba, x, 2), 0);
			assert_int_equal(tu_tag(&t, t.rgba, x, 2), 0);
		}
		tb_stats st;
		tb_stats_get(t.b, &st);
		uint64_t sum = 0;
		for (int i = 0; i < TB_NUM_IPES; i++)
			sum += st.ipe_pixels[i];
		assert_int_equal(sum, 8); /* the WRITE_EN 0 fill wrote none */
		tu_close(&t);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_rops_planemasks),
		cmocka_unit_test(test_dst_tag_clip),
		cmocka_unit_test(test_copy_src_clip),
		cmocka_unit_test(test_visibility_all_zfuncs),
		cmocka_unit_test(test_write_enables),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

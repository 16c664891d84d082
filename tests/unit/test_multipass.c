/*
 * The multi-pass operators (§4.7-§4.11) on known overlaps: the MAC's
 * 16-bit accumulation of filter phases and the final normalisation
 * (§4.8), the two-depth visibility test against the buildup buffer and
 * pixel add (§4.7), shadow depth counts from front and back faces with
 * attenuation where the count is positive and the pixel max (§4.9), CSG
 * flags set by a visibility test and retain / remove (§4.10), and
 * object-Id writes with two hemi-cube cells per word read back by DMA
 * (§4.11). Expected values are computed here. Both paths.
 */
#include <string.h>

#include "test_util.h"

static int alloc(tu_env *t, enum tb_quad_use use)
{
	char err[160];
	int q = tb_quadrant_alloc(t->b, use, -1, err, sizeof(err));
	if (q < 0)
		fail_msg("%s", err);
	return q;
}

static void rect_quad(tu_env *t, uint32_t mode, int x0, int y0, int x1,
		      int y1, uint32_t rgb, uint32_t z)
{
	tb_linfn e[4] = { { 1, 0, -x0 }, { -1, 0, x1 }, { 0, 1, -y0 },
			  { 0, -1, y1 } };
	tb_linfn r = { 0, 0, (int64_t)(rgb >> 16 & 0xff) << 16 };
	tb_linfn g = { 0, 0, (int64_t)(rgb >> 8 & 0xff) << 16 };
	tb_linfn b = { 0, 0, (int64_t)(rgb & 0xff) << 16 };
	tb_linfn zf = { 0, 0, (int64_t)z << 16 };
	tb_emit_polygon_ext(&t->cb, 0xf, mode, x0, y0, x1 - x0 + 1,
			    y1 - y0 + 1, e, 4, &r, &g, &b, &zf, NULL);
}

static void test_mac_accumulate(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		tu_open(&t, (enum tb_path)path, false);
		int b1 = alloc(&t, TB_QUAD_BUILDUP), b2 = alloc(&t, TB_QUAD_BUILDUP);
		tb_emit_reg(&t.cb, TB_REG_BUILDUP_QUAD, (uint32_t)b1);
		tb_emit_reg(&t.cb, TB_REG_BUILDUP2_QUAD, (uint32_t)b2);
		/* four sub-pixel images, weights 0.4, 0.3, 0.2, 0.1 */
		static const uint32_t img[4] = { 0x10ff0000u, 0x2000ff00u,
						 0x300000ffu, 0xff808080u };
		static const double wt[4] = { 0.4, 0.3, 0.2, 0.1 };
		for (int k = 0; k < 4; k++) {
			tb_emit_reg(&t.cb, TB_REG_FG, img[k]);
			tb_emit_compute(&t.cb, TB_COMPUTE_MAC, 10, 10, 30, 20,
					TB_SRC_FG, 0, 0,
					(uint32_t)(wt[k] * 65535 + 0.5));
		}
		tb_emit_compute(&t.cb, TB_COMPUTE_NORMALISE, 10, 10, 30, 20,
				TB_SRC_FG, 0, 0, 0);
		tu_run(&t);
		for (int c = 0; c < 4; c++) {
			double want = 0;
			for (int k = 0; k < 4; k++)
				want += wt[k] * (img[k] >> (8 * c) & 0xff);
			uint32_t got = tu_px(&t, t.rgba, 20, 15) >> (8 * c) & 0xff;
			if (got + 1.01 < want || got > want + 1.01)
				fail_msg("path %d channel %d normalised %u, "
					 "weighted sum %.2f", path, c, got, want);
		}
		assert_int_equal(tu_px(&t, t.rgba, 9, 15), 0); /* outside */
		tb_stats s;
		tb_stats_get(t.b, &s);
		assert_int_equal(s.pce_runs[TB_PCE_COMPUTE_MAC], 5);
		tu_close(&t);
	}
}

/* §4.9: a floor at z 1000; a shadow volume (front face z 500, back face
 * z 2000) over x 20..39; a second volume whose back face is in front of
 * the floor (z 800) over x 30..49: only the first shadows the floor. */
static void test_shadow_counts(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		tu_open(&t, (enum tb_path)path, true);
		tb_emit_reg(&t.cb, TB_REG_ZFUNC, TB_Z_LESS);
		tb_emit_reg(&t.cb, TB_REG_CLEAR_Z, 0xffffffffu);
		tb_emit_clear(&t.cb, TB_CLEAR_DEPTH, 0, 0, 100, 100);
		tb_emit_reg(&t.cb, TB_REG_WRITE_EN, TB_WE_DATA | TB_WE_Z);
		rect_quad(&t, 0, 0, 0, 59, 9, 0xc0a080, 1000); /* the floor */
		tb_emit_reg(&t.cb, TB_REG_WRITE_EN, TB_WE_DATA);
		/* front faces increment, back faces decrement where they
		 * are in front of the floor (z test LESS) */
		rect_quad(&t, TB_POLY_MODE_PASS(TB_PASS_COUNT_INC), 20, 0, 39, 9,
			  0, 500);
		rect_quad(&t, TB_POLY_MODE_PASS(TB_PASS_COUNT_DEC), 20, 0, 39, 9,
			  0, 2000);
		rect_quad(&t, TB_POLY_MODE_PASS(TB_PASS_COUNT_INC), 30, 0, 49, 9,
			  0, 600);
		rect_quad(&t, TB_POLY_MODE_PASS(TB_PASS_COUNT_DEC), 30, 0, 49, 9,
			  0, 800);
		tu_run(&t);
		for (int x = 0; x < 60; x++) {
			int want = x >= 20 && x < 40 ? 1 : 0;
			int8_t got = (int8_t)(tu_px(&t, t.rgba, x, 5) >> 24);
			if (got != want)
				fail_msg("path %d depth count at %d is %d, want %d",
					 path, x, got, want);
			/* the colour and z are untouched by the passes */
			assert_int_equal(tu_px(&t, t.rgba, x, 5) & 0xffffff,
					 0xc0a080);
			assert_int_equal(tu_px(&t, t.z, x, 5), 1000);
		}
		/* compute phase: attenuate to 1/4 where the count is positive,
		 * then an ambient threshold by max */
		tb_emit_compute(&t.cb, TB_COMPUTE_ATTENUATE, 0, 0, 60, 10,
				TB_SRC_FG, 0, 0, 64);
		tb_emit_reg(&t.cb, TB_REG_FG, 0x00404040);
		tb_emit_compute(&t.cb, TB_COMPUTE_MAX, 0, 0, 60, 10, TB_SRC_FG, 0,
				0, 0);
		tu_run(&t);
		uint32_t lit = 0xc0a080, shadow = 0;
		for (int k = 0; k < 3; k++) {
			uint32_t c = lit >> (8 * k) & 0xff;
			uint32_t a = (c * 64 + 127) / 255;
			shadow |= (a > 0x40 ? a : 0x40) << (8 * k);
		}
		assert_int_equal(tu_px(&t, t.rgba, 25, 5) & 0xffffff, shadow);
		assert_int_equal(tu_px(&t, t.rgba, 45, 5) & 0xffffff, lit);
		assert_int_equal(tu_px(&t, t.rgba, 5, 5) & 0xffffff, lit);
		tu_close(&t);
	}
}

/* §4.10: a box (x 10..49, z 100) intersected with an object whose front
 * (z 50) and back (z 150) faces span x 30..69: the flag parity marks the
 * box pixels inside the object; retain keeps them (intersection), remove
 * the others (difference). */
static void test_csg(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++)
		for (int retain = 0; retain < 2; retain++) {
			tu_env t;
			tu_open(&t, (enum tb_path)path, true);
			tb_emit_reg(&t.cb, TB_REG_ZFUNC, TB_Z_LESS);
			tb_emit_clear(&t.cb, TB_CLEAR_DEPTH, 0, 0, 100, 100);
			tb_emit_reg(&t.cb, TB_REG_WRITE_EN, TB_WE_DATA | TB_WE_Z);
			rect_quad(&t, 0, 10, 0, 49, 9, 0x3060c0, 100);
			tb_emit_reg(&t.cb, TB_REG_WRITE_EN, TB_WE_DATA);
			rect_quad(&t, TB_POLY_MODE_PASS(TB_PASS_CSG_TOGGLE), 30, 0,
				  69, 9, 0, 50);
			rect_quad(&t, TB_POLY_MODE_PASS(TB_PASS_CSG_TOGGLE), 30, 0,
				  69, 9, 0, 150);
			tu_run(&t);
			/* in front of the box only the front face passed */
			for (int x = 0; x < 70; x++) {
				bool flag = x >= 30 && x < 50;
				assert_int_equal(tu_px(&t, t.rgba, x, 3) >> 24 & 1,
						 flag);
			}
			tb_emit_reg(&t.cb, TB_REG_BG, 0);
			tb_emit_reg(&t.cb, TB_REG_WRITE_EN, TB_WE_DATA | TB_WE_Z);
			tb_emit_compute(&t.cb, retain ? TB_COMPUTE_CSG_RETAIN
						      : TB_COMPUTE_CSG_REMOVE,
					10, 0, 40, 10, TB_SRC_FG, 0, 0, 0);
			tu_run(&t);
			for (int x = 10; x < 50; x++) {
				bool in = x >= 30;
				bool kept = retain ? in : !in;
				assert_int_equal(tu_px(&t, t.rgba, x, 3),
						 kept ? 0x3060c0u : 0u);
				assert_int_equal(tu_px(&t, t.z, x, 3),
						 kept ? 100u : 0xffffffffu);
			}
			tu_close(&t);
		}
}

/* §4.7: layer peeling: three layers z 300, 200, 100 over one pixel; the
 * buildup holds the depth of the layer found last; the next draw phase
 * finds the nearest layer behind it, and pixel add sums the layers. */
static void test_two_depth_peel(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		tu_open(&t, (enum tb_path)path, true);
		int bu = alloc(&t, TB_QUAD_BUILDUP), acc = alloc(&t, TB_QUAD_RGBA);
		tb_emit_reg(&t.cb, TB_REG_BUILDUP_QUAD, (uint32_t)bu);
		static const uint32_t zs[3] = { 300, 100, 200 };
		static const uint32_t cs[3] = { 0x000030, 0x300000, 0x003000 };
		uint32_t prev = 0; /* depth of the layer found by the last phase */
		for (int phase = 0; phase < 3; phase++) {
			tb_emit_reg(&t.cb, TB_REG_DST_QUAD, (uint32_t)bu);
			tb_emit_reg(&t.cb, TB_REG_FG, prev);
			tb_emit_fill_rect(&t.cb, 0, 0, 8, 8);
			tb_emit_reg(&t.cb, TB_REG_DST_QUAD, (uint32_t)t.rgba);
			tb_emit_reg(&t.cb, TB_REG_BG, 0);
			tb_emit_clear(&t.cb, TB_CLEAR_COLOR | TB_CLEAR_DEPTH, 0, 0, 8,
				      8);
			tb_emit_reg(&t.cb, TB_REG_ZFUNC, TB_Z_LESS);
			tb_emit_reg(&t.cb, TB_REG_WRITE_EN, TB_WE_DATA | TB_WE_Z);
			for (int k = 0; k < 3; k++)
				rect_quad(&t, TB_POLY_MODE_PASS(TB_PASS_PEEL), 0, 0,
					  7, 7, cs[k], zs[k]);
			/* the layer found: its colour added into acc */
			tb_emit_reg(&t.cb, TB_REG_DST_QUAD, (uint32_t)acc);
			tb_emit_compute(&t.cb, TB_COMPUTE_ADD, 0, 0, 8, 8,
					TB_SRC_QUAD, 0, 0, 0);
			tb_emit_reg(&t.cb, TB_REG_SRC_QUAD, (uint32_t)t.rgba);
			tb_emit_reg(&t.cb, TB_REG_DST_QUAD, (uint32_t)t.rgba);
			tu_run(&t);
			uint32_t want_z = phase == 0 ? 100 : phase == 1 ? 200 : 300;
			uint32_t want_c = want_z == 100 ? cs[1] : want_z == 200
						? cs[2] : cs[0];
			assert_int_equal(tu_px(&t, t.z, 4, 4), want_z);
			assert_int_equal(tu_px(&t, t.rgba, 4, 4), want_c);
			prev = want_z;
		}
		assert_int_equal(tu_px(&t, acc, 4, 4), 0x303030);
		tu_close(&t);
	}
}

/* §4.11: two 16-bit object Ids per word (two hemi-cube faces in one
 * quadrant) by the plane mask, read back over the S_bus by DMA. */
static void test_object_ids(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		tu_open(&t, (enum tb_path)path, false);
		tb_emit_reg(&t.cb, TB_REG_PLANEMASK, 0x0000ffffu);
		tb_emit_reg(&t.cb, TB_REG_FG, 0x1234);
		tb_emit_fill_rect(&t.cb, 0, 0, 128, 128);
		tb_emit_reg(&t.cb, TB_REG_PLANEMASK, 0xffff0000u);
		tb_emit_reg(&t.cb, TB_REG_FG, 0xbeefu << 16);
		tb_emit_fill_rect(&t.cb, 64, 0, 64, 128);
		uint32_t off = tb_data_alloc(&t.cb, 128 * 128 * 4, NULL);
		tb_emit_dma(&t.cb, TB_OP_DMA_READ, TB_DMA_2D_UNPACKED, 0, 0, 128,
			    128, off, 128 * 4);
		tb_status st;
		assert_true(tb_submit(t.b, t.cb.cmd, t.cb.ncmd, t.cb.data,
				      t.cb.ndata, &st));
		const uint32_t *ids = (const uint32_t *)(t.cb.data + off);
		assert_int_equal(ids[10 * 128 + 5], 0x00001234u);
		assert_int_equal(ids[10 * 128 + 100], 0xbeef1234u);
		tb_stats s;
		tb_stats_get(t.b, &s);
		assert_int_equal(s.dma_bytes_out, 128 * 128 * 4);
		tu_close(&t);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_mac_accumulate),
		cmocka_unit_test(test_shadow_counts),
		cmocka_unit_test(test_csg),
		cmocka_unit_test(test_two_depth_peel),
		cmocka_unit_test(test_object_ids),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

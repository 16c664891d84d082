/*
 * Point-sampled perspective texture (§4.6): u*q, v*q and q interpolated
 * linearly in screen space, divided through the inverse table in pixel
 * memory, the texel read from a texture table. The texture holds its own
 * coordinates (texel (u, v) = v << 8 | u), so every pixel shows the u, v
 * the board sampled; the test compares them with the exact perspective
 * division U / Q done here in floating point, at the corners, the centre
 * and every other pixel, on both paths.
 */
#include <math.h>
#include <string.h>

#include "test_util.h"

#define X0 20
#define Y0 30
#define X1 219
#define Y1 229

/* index-scale functions (the board shifts the raw values by 12) */
static double q_idx(int x) { return 1024 + 15.0 * (x - X0); }
static double u_idx(int x) { return 5150.0 * (x - X0); }
static double v_idx(int y) { return 1200.0 * (y - Y0); }

static void rect_edges(tb_linfn e[4])
{
	e[0] = (tb_linfn){ 1, 0, -X0 };
	e[1] = (tb_linfn){ -1, 0, X1 };
	e[2] = (tb_linfn){ 0, 1, -Y0 };
	e[3] = (tb_linfn){ 0, -1, Y1 };
}

static int setup(tu_env *t, enum tb_path path, uint32_t slot)
{
	char err[160];
	tu_open(t, path, false);
	int tq = tb_quadrant_alloc(t->b, TB_QUAD_TEXTURE, -1, err, sizeof(err));
	int iq = tb_quadrant_alloc(t->b, TB_QUAD_TABLE, -1, err, sizeof(err));
	assert_true(tq >= 0 && iq >= 0);
	uint32_t size = slot ? 64 : 256, *d;
	uint32_t off = tb_data_alloc(&t->cb, (size_t)size * size * 4,
				     (void **)&d);
	for (uint32_t v = 0; v < size; v++)
		for (uint32_t u = 0; u < size; u++)
			d[v * size + u] = 0x5a000000u | v << 8 | u;
	tb_emit_table_load(&t->cb, TB_TABLE_TEXTURE, slot, tq, 0, 0, off);
	off = tb_data_alloc(&t->cb, 4096 * 4, (void **)&d);
	for (uint32_t i = 0; i < 4096; i++)
		d[i] = i ? (1u << 24) / i : 0;
	tb_emit_table_load(&t->cb, TB_TABLE_INVERSE, 0, iq, 128, 512, off);
	tu_run(t);
	return tq;
}

static void emit_textured(tu_env *t, uint32_t slot)
{
	tb_linfn e[4];
	rect_edges(e);
	tb_linfn u = { 5150 << 12, 0, -(int64_t)X0 * (5150 << 12) };
	tb_linfn v = { 0, 1200 << 12, -(int64_t)Y0 * (1200 << 12) };
	tb_linfn q = { 15 << 12, 0, (int64_t)(1024 - 15 * X0) << 12 };
	tb_emit_polygon_ext(&t->cb, 0xf, TB_SHADE_TEXTURE |
			    TB_POLY_MODE_TEXTURE_SLOT(slot), X0, Y0,
			    X1 - X0 + 1, Y1 - Y0 + 1, e, 4, &u, &v, &q, NULL,
			    NULL);
}

static void test_perspective_uv(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		setup(&t, (enum tb_path)path, 0);
		emit_textured(&t, 0);
		tu_run(&t);
		for (int y = Y0; y <= Y1; y++) {
			for (int x = X0; x <= X1; x++) {
				uint32_t px = tu_px(&t, t.rgba, x, y);
				double ue = u_idx(x) / q_idx(x);
				double ve = v_idx(y) / q_idx(x);
				int ub = (int)(px & 0xff), vb = (int)(px >> 8 & 0xff);
				/* the board floors U * INV[Q] with INV[Q]
				 * = floor(2^24 / Q) (relative error below
				 * Q / 2^24): its value lies in
				 * (exact * (1 - Q / 2^24) - 1, exact] */
				double rel = 1 - q_idx(x) / 16777216.0;
				if (px >> 24 != 0x5a || ub > ue + 1e-9 ||
				    ub <= ue * rel - 1 || vb > ve + 1e-9 ||
				    vb <= ve * rel - 1)
					fail_msg("textured QUAD path %d pixel %d,%d "
						 "sampled u,v %d,%d (pixel %08x), "
						 "perspective %.2f,%.2f", path, x, y,
						 ub, vb, px, ue, ve);
			}
		}
		/* the centre is where perspective differs from an affine
		 * mapping of the corners: the test would catch one */
		int xc = (X0 + X1) / 2;
		double affine = (u_idx(X1) / q_idx(X1)) * (xc - X0) / (X1 - X0);
		assert_true(fabs(affine - u_idx(xc) / q_idx(xc)) > 20);
		tb_stats s;
		tb_stats_get(t.b, &s);
		assert_int_equal(s.pce_runs[TB_PCE_DRAW_TEXTURE], 1);
		tu_close(&t);
	}
}

/* a 64 x 64 texture of the multi-texture set wraps u, v at 64 */
static void test_multi_texture_wraps(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		setup(&t, (enum tb_path)path, 5);
		emit_textured(&t, 5);
		tu_run(&t);
		for (int y = Y0; y <= Y1; y += 7) {
			for (int x = X0; x <= X1; x += 3) {
				uint32_t px = tu_px(&t, t.rgba, x, y);
				double ue = u_idx(x) / q_idx(x);
				double ve = v_idx(y) / q_idx(x);
				int ub = (int)(px & 0xff), vb = (int)(px >> 8 & 0xff);
				/* the board's value is floor(exact) or one
				 * below on an exact integer, mod 64 */
				int uf = (int)floor(ue), vf = (int)floor(ve);
				bool uok = ub == (uf & 63) || ub == ((uf - 1) & 63);
				bool vok = vb == (vf & 63) || vb == ((vf - 1) & 63);
				if (!uok || !vok)
					fail_msg("slot 5 pixel %d,%d u,v %d,%d, "
						 "want %d,%d mod 64", x, y, ub, vb,
						 uf, vf);
			}
		}
		tu_close(&t);
	}
}

/* §4.6 summed-area mode: the board writes the divided u, v for the host */
static void test_uv_out(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		setup(&t, (enum tb_path)path, 0);
		tb_linfn e[4];
		rect_edges(e);
		tb_linfn u = { 5150 << 12, 0, -(int64_t)X0 * (5150 << 12) };
		tb_linfn v = { 0, 1200 << 12, -(int64_t)Y0 * (1200 << 12) };
		tb_linfn q = { 15 << 12, 0, (int64_t)(1024 - 15 * X0) << 12 };
		/* slot 5 is not loaded: the texture of the summed-area
		 * mode is in system memory, only the inverse table is read */
		tb_emit_polygon_ext(&t.cb, 0xf, TB_SHADE_TEXTURE |
				    TB_POLY_MODE_TEXTURE_SLOT(5) |
				    TB_POLY_MODE_UV_OUT, X0, Y0, X1 - X0 + 1,
				    Y1 - Y0 + 1, e, 4, &u, &v, &q, NULL, NULL);
		tu_run(&t);
		for (int y = Y0; y <= Y1; y += 3)
			for (int x = X0; x <= X1; x += 2) {
				uint32_t px = tu_px(&t, t.rgba, x, y);
				double ue = u_idx(x) / q_idx(x);
				double ve = v_idx(y) / q_idx(x);
				double rel = 1 - q_idx(x) / 16777216.0;
				double ub = px & 0xffff, vb = px >> 16;
				if (ub > ue + 1e-9 || ub <= ue * rel - 1 ||
				    vb > ve + 1e-9 || vb <= ve * rel - 1)
					fail_msg("UV_OUT path %d pixel %d,%d is "
						 "%.0f,%.0f, perspective %.2f,%.2f",
						 path, x, y, ub, vb, ue, ve);
			}
		tu_close(&t);
	}
}

static void test_texture_not_loaded(void **state)
{
	(void)state;
	tu_env t;
	setup(&t, TB_PATH_FAST, 0);
	emit_textured(&t, 2); /* slot 2 never loaded */
	tb_status st = tu_run_fail(&t, TB_ERR_TABLE);
	assert_string_equal(st.message, "packet 0 (QUAD) at offset 0x0: "
			    "texture table 2 is not loaded");
	tu_close(&t);
	/* the inverse table missing */
	char err[160];
	tu_open(&t, TB_PATH_FAST, false);
	int tq = tb_quadrant_alloc(t.b, TB_QUAD_TEXTURE, -1, err, sizeof(err));
	uint32_t off = tb_data_alloc(&t.cb, 256 * 256 * 4, NULL);
	tb_emit_table_load(&t.cb, TB_TABLE_TEXTURE, 0, tq, 0, 0, off);
	emit_textured(&t, 0);
	st = tu_run_fail(&t, TB_ERR_TABLE);
	assert_string_equal(st.message, "packet 1 (QUAD) at offset 0x6: "
			    "inverse table 0 is not loaded");
	/* and the board keeps working */
	tb_emit_reg(&t.cb, TB_REG_FG, 0x123);
	tb_emit_fill_rect(&t.cb, 0, 0, 2, 2);
	tu_run(&t);
	assert_int_equal(tu_px(&t, t.rgba, 1, 1), 0x123);
	tu_close(&t);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_perspective_uv),
		cmocka_unit_test(test_multi_texture_wraps),
		cmocka_unit_test(test_uv_out),
		cmocka_unit_test(test_texture_not_loaded),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

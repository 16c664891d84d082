/*
 * t3d_pack.c (§3 command buffers) run on the emulated board: triangles set
 * up by t3d_setup.c and packed here are drawn by hwemu, and the pixels are
 * checked against barycentric colours computed here, depth order against
 * the z test, and the batching (state loaded once per buffer, segments
 * sharing POLYLINE packets).
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "t3d_pipe.h"
#include "titan/board.h"

typedef struct env {
	tb_board *b;
	int rgba, z;
	t3d_packer p;
	t3d_vport vp;
} env;

static void open_env(env *e)
{
	tb_config cfg;
	char err[160];

	tb_config_defaults(&cfg);
	e->b = tb_board_create(&cfg, err, sizeof(err));
	if (!e->b)
		fail_msg("tb_board_create: %s", err);
	e->rgba = tb_quadrant_alloc(e->b, TB_QUAD_RGBA, -1, err, sizeof(err));
	e->z = tb_quadrant_alloc(e->b, TB_QUAD_Z, e->rgba, err, sizeof(err));
	assert_true(e->rgba >= 0 && e->z >= 0);
	t3d_pack_init(&e->p);
	e->p.want.dst_buffer = e->rgba;
	e->p.want.z_buffer = e->z;
	e->p.want.zfunc = TB_Z_LESS;
	e->p.want.write_en = TB_WE_DATA | TB_WE_Z;
	t3d_vport vp = { 0, 0, 320, 240, 320, 240 };
	e->vp = vp;
}

static void run(env *e)
{
	tb_status st;

	t3d_pack_end_segments(&e->p);
	if (!tb_submit(e->b, e->p.cb.cmd, e->p.cb.ncmd, e->p.cb.data,
		       e->p.cb.ndata, &st))
		fail_msg("board refused the buffer: %s", st.message);
	t3d_pack_reset(&e->p);
}

static void close_env(env *e)
{
	t3d_pack_fini(&e->p);
	tb_board_destroy(e->b);
}

static uint32_t px(env *e, int x, int y)
{
	return tb_quadrant_data(e->b, e->rgba)[y * TB_QUAD_W + x] & 0xffffffu;
}

static t3d_svert sv(double x, double y, double z, double r, double g,
		    double b)
{
	t3d_svert v;
	v.x = (int32_t)lround(x * T3D_SUBPIXEL);
	v.y = (int32_t)lround(y * T3D_SUBPIXEL);
	v.z = z;
	v.rgb[0] = r;
	v.rgb[1] = g;
	v.rgb[2] = b;
	return v;
}

static void tri(env *e, const t3d_svert v[3])
{
	t3d_poly_setup s;
	assert_true(t3d_setup_triangle(&e->vp, v, &s));
	t3d_pack_polygon(&e->p, &s);
}

static void test_shaded_triangle_on_board(void **state)
{
	env e;
	t3d_svert v[3] = { sv(30.5, 20.25, 1e9, 255, 0, 0),
			   sv(280, 60.75, 1e9, 0, 255, 0),
			   sv(100.125, 220, 1e9, 0, 0, 255) };

	(void)state;
	open_env(&e);
	t3d_pack_clear(&e.p, true, true, 0, 0, 320, 240);
	tri(&e, v);
	run(&e);
	double x0 = 30.5, y0 = 20.25, x1 = 280, y1 = 60.75, x2 = 100.125, y2 = 220;
	double det = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
	int inside = 0, outside = 0;
	for (int y = 0; y < 240; y += 3)
		for (int x = 0; x < 320; x += 3) {
			double b1 = ((x - x0) * (y2 - y0) - (x2 - x0) * (y - y0)) / det;
			double b2 = ((x1 - x0) * (y - y0) - (x - x0) * (y1 - y0)) / det;
			double b0 = 1 - b1 - b2, m = 1e-3;
			uint32_t got = px(&e, x, y);
			if (b0 > m && b1 > m && b2 > m) {
				int r = (int)lround(255 * b0), g = (int)lround(255 * b1);
				int b = (int)lround(255 * b2);
				int gr = got >> 16, gg = (got >> 8) & 255, gb = got & 255;
				if (abs(gr - r) > 1 || abs(gg - g) > 1 || abs(gb - b) > 1)
					fail_msg("pixel %d,%d is %06x, want %02x%02x%02x",
						 x, y, got, r, g, b);
				inside++;
			} else if (b0 < -m || b1 < -m || b2 < -m) {
				if (got != 0)
					fail_msg("pixel %d,%d outside is %06x", x, y, got);
				outside++;
			}
		}
	assert_true(inside > 1000 && outside > 1000);
	close_env(&e);
}

static void test_depth_order_on_board(void **state)
{
	env e;
	/* red far, green near, overlapping; drawn near first then far:
	 * the z test (LESS) keeps green where both cover */
	t3d_svert g[3] = { sv(60, 40, 1e9, 0, 255, 0), sv(200, 50, 1e9, 0, 255, 0),
			   sv(120, 200, 1e9, 0, 255, 0) };
	t3d_svert r[3] = { sv(100, 30, 2e9, 255, 0, 0), sv(260, 120, 2e9, 255, 0, 0),
			   sv(90, 180, 2e9, 255, 0, 0) };

	(void)state;
	open_env(&e);
	t3d_pack_clear(&e.p, true, true, 0, 0, 320, 240);
	tri(&e, g);
	tri(&e, r);
	run(&e);
	assert_int_equal(px(&e, 130, 100), 0x00ff00); /* in both */
	assert_int_equal(px(&e, 220, 110), 0xff0000); /* red only */
	assert_int_equal(px(&e, 70, 48), 0x00ff00);   /* green only */
	/* the same with the test off: the later (red) wins */
	e.p.want.zfunc = TB_Z_ALWAYS;
	t3d_pack_clear(&e.p, true, true, 0, 0, 320, 240);
	tri(&e, g);
	tri(&e, r);
	run(&e);
	assert_int_equal(px(&e, 130, 100), 0xff0000);
	/* a tilted triangle through the green one's depth: z from
	 * 0.5e9 (left, nearer) to 1.5e9 (right, farther) crosses 1e9 at
	 * x = 130, so the blue shows left of it and green right of it */
	e.p.want.zfunc = TB_Z_LESS;
	t3d_svert b[3] = { sv(80, 60, 0.5e9, 0, 0, 255), sv(180, 60, 1.5e9, 0, 0, 255),
			   sv(80, 160, 0.5e9, 0, 0, 255) };
	t3d_pack_clear(&e.p, true, true, 0, 0, 320, 240);
	tri(&e, g);
	tri(&e, b);
	run(&e);
	assert_int_equal(px(&e, 110, 70), 0x0000ff);
	assert_int_equal(px(&e, 150, 70), 0x00ff00);
	close_env(&e);
}

static int count_op(const t3d_packer *p, uint32_t op, uint32_t reg)
{
	int n = 0;
	for (size_t i = 0; i < p->cb.ncmd; i += TB_HDR_LEN(p->cb.cmd[i])) {
		uint32_t h = p->cb.cmd[i];
		if (TB_HDR_OP(h) != op)
			continue;
		if (op != TB_OP_LOAD_REG)
			n++;
		else
			for (uint32_t k = 1; k + 1 < TB_HDR_LEN(h); k += 2)
				n += p->cb.cmd[i + k] == reg;
	}
	return n;
}

static void test_batching(void **state)
{
	env e;
	t3d_svert v[3] = { sv(10, 10, 1, 9, 9, 9), sv(50, 10, 1, 9, 9, 9),
			   sv(10, 50, 1, 9, 9, 9) };

	(void)state;
	open_env(&e);
	t3d_pack_clear(&e.p, true, true, 0, 0, 320, 240);
	for (int i = 0; i < 5; i++)
		tri(&e, v);
	assert_int_equal(count_op(&e.p, TB_OP_TRIANGLE, 0), 5);
	assert_int_equal(count_op(&e.p, TB_OP_LOAD_REG, TB_REG_ZFUNC), 1);
	assert_int_equal(count_op(&e.p, TB_OP_LOAD_REG, TB_REG_Z_QUAD), 1);
	e.p.want.zfunc = TB_Z_LEQUAL;
	tri(&e, v);
	assert_int_equal(count_op(&e.p, TB_OP_LOAD_REG, TB_REG_ZFUNC), 2);
	/* 300 segments of one kind: two POLYLINE packets */
	for (int i = 0; i < 300; i++) {
		tb_line_seg s;
		t3d_svert a = sv(i % 300, 100, 5, 255, 255, 255);
		t3d_svert b = sv(i % 300, 140, 5, 255, 255, 255);
		t3d_setup_line(&e.vp, &a, &b, 0.5, &s);
		t3d_pack_segment(&e.p, 0, 0, &s);
	}
	t3d_pack_end_segments(&e.p);
	assert_int_equal(count_op(&e.p, TB_OP_POLYLINE, 0), 2);
	run(&e);
	/* a buffer after a submission loads its state again */
	tri(&e, v);
	assert_int_equal(count_op(&e.p, TB_OP_LOAD_REG, TB_REG_ZFUNC), 1);
	run(&e);
	assert_int_equal(px(&e, 7, 120), 0xffffff);
	assert_int_equal(px(&e, 7, 99), 0);
	close_env(&e);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_shaded_triangle_on_board),
		cmocka_unit_test(test_depth_order_on_board),
		cmocka_unit_test(test_batching),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

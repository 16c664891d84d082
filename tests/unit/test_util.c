/* Shared helpers of the hwemu unit tests (see test_util.h). */
#include <stdio.h>
#include <stdlib.h>

#include "test_util.h"

void tu_open(tu_env *t, enum tb_path path, bool with_z)
{
	tb_config cfg;
	char err[160];
	tb_config_defaults(&cfg);
	cfg.path = path;
	t->b = tb_board_create(&cfg, err, sizeof(err));
	if (!t->b)
		fail_msg("tb_board_create: %s", err);
	t->rgba = tb_quadrant_alloc(t->b, TB_QUAD_RGBA, -1, err, sizeof(err));
	assert_true(t->rgba >= 0);
	t->z = -1;
	if (with_z) {
		t->z = tb_quadrant_alloc(t->b, TB_QUAD_Z, t->rgba, err,
					 sizeof(err));
		assert_true(t->z >= 0);
	}
	tb_cmdbuf_init(&t->cb);
	tb_emit_reg(&t->cb, TB_REG_DST_QUAD, (uint32_t)t->rgba);
	tb_emit_reg(&t->cb, TB_REG_SRC_QUAD, (uint32_t)t->rgba);
	if (with_z)
		tb_emit_reg(&t->cb, TB_REG_Z_QUAD, (uint32_t)t->z);
	tu_run(t);
	tb_stats_reset(t->b);
}

void tu_close(tu_env *t)
{
	tb_cmdbuf_fini(&t->cb);
	tb_board_destroy(t->b);
	t->b = NULL;
}

void tu_run(tu_env *t)
{
	tb_status st;
	if (!tb_cmdbuf_flush(&t->cb, t->b, &st))
		fail_msg("submit failed: %s (%s)", st.message,
			 tb_error_name(st.error));
}

tb_status tu_run_fail(tu_env *t, enum tb_error err)
{
	tb_status st;
	bool ok = tb_cmdbuf_flush(&t->cb, t->b, &st);
	if (ok)
		fail_msg("submit succeeded, expected %s", tb_error_name(err));
	if (st.error != err)
		fail_msg("got %s (%s), expected %s", tb_error_name(st.error),
			 st.message, tb_error_name(err));
	return st;
}

uint32_t tu_px(tu_env *t, int quad, int x, int y)
{
	return tb_quadrant_data(t->b, quad)[(size_t)y * TB_QUAD_W + x];
}

uint8_t tu_tag(tu_env *t, int quad, int x, int y)
{
	return tb_quadrant_tags(t->b, quad)[(size_t)y * TB_QUAD_W + x];
}

uint32_t tu_hash(uint32_t x)
{
	x ^= x >> 16;
	x *= 0x7feb352du;
	x ^= x >> 15;
	x *= 0x846ca68bu;
	x ^= x >> 16;
	return x;
}

void tu_pattern(tu_env *t, int quad, uint32_t seed)
{
	tb_cmdbuf cb;
	tb_cmdbuf_init(&cb);
	uint32_t *px;
	uint32_t off = tb_data_alloc(&cb, TB_QUAD_W * 4 * 64, (void **)&px);
	tb_emit_reg(&cb, TB_REG_DST_QUAD, (uint32_t)quad);
	for (int y0 = 0; y0 < TB_QUAD_H; y0 += 64) {
		for (int k = 0; k < TB_QUAD_W * 64; k++)
			px[k] = tu_hash(seed * 7919u +
					(uint32_t)(y0 * TB_QUAD_W + k));
		tb_emit_dma(&cb, TB_OP_DMA_WRITE, TB_DMA_2D_UNPACKED, 0, y0,
			    TB_QUAD_W, 64, off, TB_QUAD_W * 4);
		tb_status st;
		if (!tb_cmdbuf_flush(&cb, t->b, &st))
			fail_msg("pattern: %s", st.message);
		off = tb_data_alloc(&cb, TB_QUAD_W * 4 * 64, (void **)&px);
		tb_emit_reg(&cb, TB_REG_DST_QUAD, (uint32_t)quad);
	}
	tb_cmdbuf_reset(&cb);
	tb_emit_reg(&cb, TB_REG_DST_QUAD, (uint32_t)t->rgba);
	tb_status st;
	if (!tb_cmdbuf_flush(&cb, t->b, &st))
		fail_msg("pattern: %s", st.message);
	tb_cmdbuf_fini(&cb);
}

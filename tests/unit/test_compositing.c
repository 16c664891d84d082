/*
 * Compositing (§4.5): COMPUTE's Porter-Duff operators, pixel multiply,
 * add and max on 8-bit channels with alpha, from each source (SRC_QUAD,
 * the data buffer by DMA, FG), against the formulas evaluated here in
 * floating point; the clip mask still applies. Both paths.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "test_util.h"

static double chan(uint32_t p, int k)
{
	return (p >> (8 * k) & 0xff) / 255.0;
}

/* Porter and Duff's table: F_s, F_d from the alphas */
static void factors(int op, double as, double ad, double *fs, double *fd)
{
	switch (op) {
	case TB_PD_CLEAR: *fs = 0; *fd = 0; break;
	case TB_PD_SRC: *fs = 1; *fd = 0; break;
	case TB_PD_DST: *fs = 0; *fd = 1; break;
	case TB_PD_OVER: *fs = 1; *fd = 1 - as; break;
	case TB_PD_OVER_REVERSE: *fs = 1 - ad; *fd = 1; break;
	case TB_PD_IN: *fs = ad; *fd = 0; break;
	case TB_PD_IN_REVERSE: *fs = 0; *fd = as; break;
	case TB_PD_OUT: *fs = 1 - ad; *fd = 0; break;
	case TB_PD_OUT_REVERSE: *fs = 0; *fd = 1 - as; break;
	case TB_PD_ATOP: *fs = ad; *fd = 1 - as; break;
	case TB_PD_ATOP_REVERSE: *fs = 1 - ad; *fd = as; break;
	case TB_PD_XOR: *fs = 1 - ad; *fd = 1 - as; break;
	default: *fs = 1; *fd = 1; break;
	}
}

/* premultiplied: colour channels no larger than alpha */
static uint32_t premul(uint32_t seed)
{
	uint32_t h = tu_hash(seed), a = h >> 24, out = a << 24;
	for (int k = 0; k < 3; k++)
		out |= (a ? (h >> (8 * k) & 0xff) % (a + 1) : 0) << (8 * k);
	return out;
}

static void check_near(uint32_t got, const double want[4], const char *what,
		       int x, int y)
{
	for (int k = 0; k < 4; k++) {
		double w = fmin(1, want[k]) * 255;
		if (fabs((got >> (8 * k) & 0xff) - w) > 0.51)
			fail_msg("%s pixel %d,%d channel %d is %u, formula %.2f",
				 what, x, y, k, got >> (8 * k) & 0xff, w);
	}
}

enum { W = 24, H = 9, DX = 300, DY = 40, SX = 100, SY = 200 };

static void fill_both(tu_env *t, uint32_t *src_data)
{
	/* one block: a pointer from tb_data_alloc lasts until the next one */
	uint32_t *s;
	uint32_t so = tb_data_alloc(&t->cb, 2 * W * H * 4, (void **)&s);
	uint32_t *d = s + W * H, dof = so + W * H * 4;
	for (int i = 0; i < W * H; i++) {
		s[i] = premul(7 * (uint32_t)i + 1);
		d[i] = premul(7 * (uint32_t)i + 3);
		if (src_data)
			src_data[i] = s[i];
	}
	tb_emit_dma(&t->cb, TB_OP_DMA_WRITE, TB_DMA_2D_UNPACKED, SX, SY, W, H,
		    so, W * 4);
	tb_emit_dma(&t->cb, TB_OP_DMA_WRITE, TB_DMA_2D_UNPACKED, DX, DY, W, H,
		    dof, W * 4);
	tu_run(t);
}

static void emit_compute(tb_cmdbuf *cb, uint32_t op, uint32_t src,
			 uint32_t a0, uint32_t a1, uint32_t arg)
{
	tb_emit_compute(cb, (enum tb_compute_op)op, DX, DY, W, H,
			(enum tb_compute_src)src, a0, a1, arg);
}

static void test_porter_duff(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++)
		for (int op = 0; op < TB_PD_COUNT; op++) {
			tu_env t;
			tu_open(&t, (enum tb_path)path, false);
			fill_both(&t, NULL);
			uint32_t sp[H][W], dp[H][W];
			for (int y = 0; y < H; y++)
				for (int x = 0; x < W; x++) {
					sp[y][x] = tu_px(&t, t.rgba, SX + x, SY + y);
					dp[y][x] = tu_px(&t, t.rgba, DX + x, DY + y);
				}
			emit_compute(&t.cb, TB_COMPUTE_COMPOSITE, TB_SRC_QUAD, SX,
				     SY, (uint32_t)op);
			tu_run(&t);
			for (int y = 0; y < H; y++)
				for (int x = 0; x < W; x++) {
					double fs, fd, want[4];
					factors(op, chan(sp[y][x], 3),
						chan(dp[y][x], 3), &fs, &fd);
					for (int k = 0; k < 4; k++)
						want[k] = chan(sp[y][x], k) * fs +
							  chan(dp[y][x], k) * fd;
					char what[32];
					snprintf(what, sizeof(what), "PD op %d", op);
					check_near(tu_px(&t, t.rgba, DX + x, DY + y),
						   want, what, DX + x, DY + y);
				}
			tu_close(&t);
		}
}

static void test_multiply_add_max_sources(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++)
		for (int op = TB_COMPUTE_MULTIPLY; op <= TB_COMPUTE_MAX; op++)
			for (int src = 0; src < TB_SRC_COUNT; src++) {
				tu_env t;
				tu_open(&t, (enum tb_path)path, false);
				uint32_t sd[W * H];
				fill_both(&t, sd);
				uint32_t dp[H][W];
				for (int y = 0; y < H; y++)
					for (int x = 0; x < W; x++)
						dp[y][x] = tu_px(&t, t.rgba, DX + x,
								 DY + y);
				const uint32_t fg = 0x80ff4020u;
				tb_emit_reg(&t.cb, TB_REG_FG, fg);
				uint32_t a0 = SX, a1 = SY;
				if (src == TB_SRC_DATA) {
					a0 = tb_data_append(&t.cb, sd, sizeof(sd));
					a1 = W * 4;
				}
				emit_compute(&t.cb, (uint32_t)op, (uint32_t)src,
					     a0, a1, 0);
				tu_run(&t);
				for (int y = 0; y < H; y++)
					for (int x = 0; x < W; x++) {
						uint32_t s = src == TB_SRC_FG ? fg
							     : sd[y * W + x];
						double want[4];
						for (int k = 0; k < 4; k++) {
							double a = chan(s, k),
							       b = chan(dp[y][x], k);
							want[k] = op == TB_COMPUTE_MULTIPLY
									  ? a * b
								  : op == TB_COMPUTE_ADD
									  ? a + b
									  : fmax(a, b);
						}
						check_near(tu_px(&t, t.rgba, DX + x,
								 DY + y),
							   want, "multiply/add/max",
							   DX + x, DY + y);
					}
				if (src == TB_SRC_DATA) {
					tb_stats s;
					tb_stats_get(t.b, &s);
					/* the two fills and the source rows */
					assert_int_equal(s.dma_bytes_in,
							 3 * W * H * 4);
				}
				tu_close(&t);
			}
}

static void test_clip_and_errors(void **state)
{
	(void)state;
	tu_env t;
	tu_open(&t, TB_PATH_FAST, false);
	fill_both(&t, NULL);
	uint32_t before = tu_px(&t, t.rgba, DX, DY);
	/* tags 0 everywhere: a clip to window 3 writes nothing */
	tb_emit_reg(&t.cb, TB_REG_CLIP_MODE, TB_CLIP_DST);
	tb_emit_reg(&t.cb, TB_REG_WINDOW_ID, 3);
	emit_compute(&t.cb, TB_COMPUTE_COMPOSITE, TB_SRC_QUAD, SX, SY,
		     TB_PD_CLEAR);
	tu_run(&t);
	assert_int_equal(tu_px(&t, t.rgba, DX, DY), before);
	emit_compute(&t.cb, TB_COMPUTE_COMPOSITE, TB_SRC_QUAD, SX, SY, 13);
	tb_status st = tu_run_fail(&t, TB_ERR_PARAM);
	assert_string_equal(st.message, "packet 0 (COMPUTE) at offset 0x0: "
			    "unknown Porter-Duff operator 13");
	emit_compute(&t.cb, TB_COMPUTE_ADD, TB_SRC_QUAD, 1270, SY, 0);
	st = tu_run_fail(&t, TB_ERR_COORD);
	assert_string_equal(st.message, "packet 0 (COMPUTE) at offset 0x0: "
			    "source 1270,200 24x9 beyond quadrant");
	emit_compute(&t.cb, TB_COMPUTE_ADD, TB_SRC_DATA, 0, W * 4, 0);
	st = tu_run_fail(&t, TB_ERR_DATA_REF);
	assert_string_equal(st.message, "packet 0 (COMPUTE) at offset 0x0: "
			    "source pixels bytes 0x0..0x35f beyond the 0-byte "
			    "data buffer");
	tb_emit_compute(&t.cb, (enum tb_compute_op)9, 0, 0, 1, 1, TB_SRC_FG,
			0, 0, 0);
	st = tu_run_fail(&t, TB_ERR_PARAM);
	assert_string_equal(st.message, "packet 0 (COMPUTE) at offset 0x0: "
			    "unknown COMPUTE operation 9");
	tu_close(&t);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_porter_duff),
		cmocka_unit_test(test_multiply_add_max_sources),
		cmocka_unit_test(test_clip_and_errors),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

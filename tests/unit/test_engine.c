/*
 * The engine thread (hwemu/engine_thread.c): buffers queued with
 * tb_cmdbuf_queue give the same pixel memory and statistics as the same
 * packets run by tb_submit; every host access (pixel reads, statistics,
 * fences, prepare_access, quadrant calls, scanout) waits for what was
 * queued before it; a malformed queued buffer is reported by
 * tb_queue_errors and does not stop later ones; buffers are recycled;
 * tb_cmdbuf_offer hands over only what is worth it, only to an idle board.
 * Run under ThreadSanitizer too (README).
 */
#include <stdlib.h>
#include <string.h>

#include "test_util.h"

#define QW 300
#define QH 200

static uint64_t rs;

static uint32_t rnd(void)
{
	rs ^= rs >> 12;
	rs ^= rs << 25;
	rs ^= rs >> 27;
	return (uint32_t)((rs * 0x2545f4914f6cdd1dull) >> 32);
}

static int rr(int lo, int hi)
{
	return lo + (int)(rnd() % (uint32_t)(hi - lo + 1));
}

/* A few hundred packets of 2D drawing over the QWxQH corner: fills,
 * spans, lines, copies, clears, bitmaps, DMA writes, under random raster
 * ops and plane masks. */
static void emit_batch(tb_cmdbuf *cb, int quad)
{
	tb_emit_reg(cb, TB_REG_DST_QUAD, (uint32_t)quad);
	tb_emit_reg(cb, TB_REG_SRC_QUAD, (uint32_t)quad);
	for (int k = 0; k < 300; k++) {
		tb_emit_reg(cb, TB_REG_FG, rnd());
		tb_emit_reg(cb, TB_REG_BG, rnd());
		tb_emit_reg(cb, TB_REG_ROP, rnd() % 16);
		tb_emit_reg(cb, TB_REG_PLANEMASK,
			    rnd() % 3 ? 0xffffffffu : rnd());
		int x = rr(0, QW - 2), y = rr(0, QH - 2);
		int w = rr(1, QW - x), h = rr(1, QH - y);
		switch (rnd() % 6) {
		case 0: tb_emit_fill_rect(cb, x, y, w, h); break;
		case 1: tu_emit_bres_line(cb, x, y, rr(0, QW - 1),
					  rr(0, QH - 1), rnd() & 1);
			break;
		case 2: tb_emit_copy_area(cb, x, y, rr(0, QW - w),
					  rr(0, QH - h), w, h);
			break;
		case 3: tb_emit_clear(cb, 0, x, y, w, h); break;
		case 4: {
			int32_t sp[3 * 8];
			for (int i = 0; i < 8; i++) {
				sp[3 * i] = rr(0, QW - 20);
				sp[3 * i + 1] = rr(0, QH - 1);
				sp[3 * i + 2] = rr(1, 20);
			}
			tb_emit_spans(cb, sp, 8);
			break;
		}
		default: {
			int dw = w < 32 ? w : 32, dh = h < 16 ? h : 16;
			uint32_t *px;
			uint32_t off = tb_data_alloc(cb, (size_t)dw * dh * 4,
						     (void **)&px);
			for (int i = 0; i < dw * dh; i++)
				px[i] = rnd();
			tb_emit_dma(cb, TB_OP_DMA_WRITE, TB_DMA_2D_UNPACKED,
				    x, y, dw, dh, off, (uint32_t)dw * 4);
			break;
		}
		}
	}
}

/* NOP packets up to more words than the engine runs inline (4096), so
 * that the buffer goes to the engine thread even when the board is idle */
static void pad_for_thread(tb_cmdbuf *cb)
{
	tb_emit_nop(cb, 5000);
}

static uint64_t region_sum(tb_board *b, int quad)
{
	const uint32_t *d = tb_quadrant_data(b, quad);
	uint64_t h = 1469598103934665603ull;
	for (int y = 0; y < QH; y++)
		for (int x = 0; x < QW; x++)
			h = (h ^ d[(size_t)y * TB_QUAD_W + x]) *
			    1099511628211ull;
	return h;
}

/* Queued on the thread, run inline, and submitted: the same words. */
static void test_queue_matches_submit(void **state)
{
	(void)state;
	tu_env q, s;
	tu_open(&q, TB_PATH_FAST, false);
	tu_open(&s, TB_PATH_FAST, false);
	tb_cmdbuf qc, sc;
	tb_cmdbuf_init(&qc);
	tb_cmdbuf_init(&sc);
	for (int batch = 0; batch < 20; batch++) {
		uint64_t seed = 0x9e3779b97f4a7c15ull * (uint64_t)(batch + 1);
		rs = seed;
		emit_batch(&qc, q.rgba);
		rs = seed;
		emit_batch(&sc, s.rgba);
		assert_true(tb_cmdbuf_queue(&qc, q.b));
		assert_int_equal(qc.ncmd, 0); /* the caller got an empty pair */
		tb_status st;
		if (!tb_cmdbuf_flush(&sc, s.b, &st))
			fail_msg("batch %d: %s", batch, st.message);
	}
	/* no tb_wait: the snapshot and the statistics must wait by
	 * themselves */
	assert_int_equal(region_sum(q.b, q.rgba), region_sum(s.b, s.rgba));
	tb_stats a, b;
	tb_stats_get(q.b, &a);
	tb_stats_get(s.b, &b);
	assert_int_equal(a.packets, b.packets);
	assert_memory_equal(a.ipe_pixels, b.ipe_pixels, sizeof(a.ipe_pixels));
	assert_memory_equal(a.ipe_cycles, b.ipe_cycles, sizeof(a.ipe_cycles));
	assert_memory_equal(a.instructions, b.instructions,
			    sizeof(a.instructions));
	assert_int_equal(a.model_ps, b.model_ps);
	uint64_t queued = 0, inl = 0;
	tb_queue_stats(q.b, &queued, &inl, NULL);
	assert_int_equal(queued, 20);
	assert_true(inl < queued); /* the big batches went to the thread */
	assert_int_equal(tb_queue_errors(q.b, NULL), 0);
	tb_cmdbuf_fini(&qc);
	tb_cmdbuf_fini(&sc);
	tu_close(&q);
	tu_close(&s);
}

/* A big fill queued, then each host access at once: each sees it. */
static void test_host_access_waits(void **state)
{
	(void)state;
	tu_env t;
	tu_open(&t, TB_PATH_FAST, false);
	const uint32_t colours[4] = { 0x11223344u, 0x55667788u, 0x99aabbccu,
				      0xddeeff00u };
	for (int k = 0; k < 4; k++) {
		tb_emit_reg(&t.cb, TB_REG_FG, colours[k]);
		tb_emit_fill_rect(&t.cb, 0, 0, TB_QUAD_W, TB_QUAD_H);
		tb_emit_fence(&t.cb, 100u + (uint32_t)k);
		pad_for_thread(&t.cb);
		tb_cmdbuf_queue(&t.cb, t.b);
		switch (k) {
		case 0: {
			uint32_t *p = tb_prepare_access(t.b, t.rgba);
			assert_non_null(p);
			assert_int_equal(p[(size_t)1023 * TB_QUAD_W + 1279],
					 colours[k]);
			tb_finish_access(t.b, t.rgba);
			break;
		}
		case 1:
			assert_int_equal(tb_fence_value(t.b), 101);
			assert_int_equal(tu_px(&t, t.rgba, 1279, 1023),
					 colours[k]);
			break;
		case 2: {
			/* a synchronous DMA read runs after the queue */
			uint32_t px[4];
			uint32_t cmd[3 + TB_DMA_WORDS] = {
				TB_HDR(TB_OP_LOAD_REG, 0, 3), TB_REG_SRC_QUAD,
				(uint32_t)t.rgba,
				TB_HDR(TB_OP_DMA_READ, TB_DMA_2D_UNPACKED,
				       TB_DMA_WORDS),
				1276, 1023, 4, 1, 0, 16 };
			tb_status st;
			assert_true(tb_submit(t.b, cmd, 3 + TB_DMA_WORDS, px,
					      sizeof(px), &st));
			for (int i = 0; i < 4; i++)
				assert_int_equal(px[i], colours[k]);
			break;
		}
		default: {
			tb_stats s;
			tb_stats_get(t.b, &s);
			/* 4 x (LOAD_REG, FILL_RECT, FENCE) + tu_open's and
			 * case 2's register loads and DMA */
			assert_int_equal(s.instructions[TB_OP_FILL_RECT], 4);
			assert_int_equal(s.instructions[TB_OP_FENCE], 4);
			assert_int_equal(s.instructions[TB_OP_DMA_READ], 1);
			assert_int_equal(tb_fence_value(t.b), 103);
			break;
		}
		}
	}
	tu_close(&t);
}

/* A malformed buffer in the queue: reported once, with the packet named;
 * the buffers around it run. */
static void test_queue_errors(void **state)
{
	(void)state;
	tu_env t;
	tu_open(&t, TB_PATH_FAST, false);
	tb_emit_reg(&t.cb, TB_REG_FG, 0xabcdefu);
	tb_emit_fill_rect(&t.cb, 0, 0, 10, 10);
	pad_for_thread(&t.cb);
	tb_cmdbuf_queue(&t.cb, t.b);
	tb_emit_fill_rect(&t.cb, 5, 5, 10, 10);
	tb_emit_fill_rect(&t.cb, TB_QUAD_W - 5, 0, 10, 10); /* beyond */
	tb_emit_fill_rect(&t.cb, 20, 20, 1, 1);             /* never runs */
	pad_for_thread(&t.cb);
	tb_cmdbuf_queue(&t.cb, t.b);
	tb_emit_reg(&t.cb, TB_REG_FG, 0x123456u);
	tb_emit_fill_rect(&t.cb, 30, 30, 1, 1);
	tb_cmdbuf_queue(&t.cb, t.b);
	tb_wait(t.b);
	tb_status st;
	assert_int_equal(tb_queue_errors(t.b, &st), 1);
	assert_int_equal(st.error, TB_ERR_COORD);
	assert_int_equal(st.packet_index, 1);
	assert_non_null(strstr(st.message, "FILL_RECT"));
	assert_int_equal(tb_queue_errors(t.b, NULL), 0);
	assert_int_equal(tu_px(&t, t.rgba, 14, 14), 0xabcdefu);
	assert_int_equal(tu_px(&t, t.rgba, 20, 20), 0);
	assert_int_equal(tu_px(&t, t.rgba, 30, 30), 0x123456u);
	tb_stats s;
	tb_stats_get(t.b, &s);
	assert_int_equal(s.errors, 1);
	tu_close(&t);
}

/* Many small buffers: recycled pairs, nothing lost, destroy with work
 * still queued runs it first (no leak, no race: ASan / TSan builds). */
static void test_many_buffers(void **state)
{
	(void)state;
	tu_env t;
	tu_open(&t, TB_PATH_FAST, false);
	for (int k = 0; k < 2000; k++) {
		tb_emit_reg(&t.cb, TB_REG_FG, (uint32_t)k);
		tb_emit_fill_rect(&t.cb, k % 1000, k / 1000, 1, 1);
		if (k % 2)
			pad_for_thread(&t.cb); /* half of them on the thread */
		tb_cmdbuf_queue(&t.cb, t.b);
	}
	for (int k = 0; k < 2000; k++)
		assert_int_equal(tu_px(&t, t.rgba, k % 1000, k / 1000),
				 (uint32_t)k);
	uint64_t queued = 0, inl = 0, waits = 0;
	tb_queue_stats(t.b, &queued, &inl, &waits);
	assert_int_equal(queued, 2000);
	assert_true(inl <= 1000); /* the padded half never runs inline */
	assert_true(waits <= queued);
	for (int k = 0; k < 50; k++) {
		tb_emit_fill_rect(&t.cb, 0, 0, 500, 500);
		pad_for_thread(&t.cb);
		tb_cmdbuf_queue(&t.cb, t.b);
	}
	tu_close(&t); /* destroys the board with buffers queued */
}

/* tb_cmdbuf_offer: a small buffer stays with the host; a big one goes to
 * an idle board and is not run on the caller's thread; a busy board
 * takes nothing; offered and queued buffers give the pixels and counts of
 * one submission. */
static void test_offer(void **state)
{
	(void)state;
	tu_env o, s;
	tu_open(&o, TB_PATH_FAST, false);
	tu_open(&s, TB_PATH_FAST, false);
	tb_cmdbuf sc;
	tb_cmdbuf_init(&sc);
	tb_emit_reg(&o.cb, TB_REG_FG, 0x12345678u);
	tb_emit_fill_rect(&o.cb, 0, 0, 10, 10);
	tb_emit_reg(&sc, TB_REG_FG, 0x12345678u);
	tb_emit_fill_rect(&sc, 0, 0, 10, 10);
	size_t small = o.cb.ncmd;
	assert_false(tb_cmdbuf_offer(&o.cb, o.b)); /* small: left as it is */
	assert_int_equal(o.cb.ncmd, small);
	uint64_t queued = 0, inl = 0;
	unsigned taken = 0, refused_busy = 0;
	for (int batch = 0; batch < 12; batch++) {
		uint64_t seed = 0x51ed27u * (uint64_t)(batch + 3);
		rs = seed;
		emit_batch(&o.cb, o.rgba);
		rs = seed;
		emit_batch(&sc, s.rgba);
		pad_for_thread(&o.cb);
		pad_for_thread(&sc);
		size_t n = o.cb.ncmd;
		/* the board may or may not be done with the last batch */
		if (tb_cmdbuf_offer(&o.cb, o.b)) {
			assert_int_equal(o.cb.ncmd, 0);
			taken++;
		} else {
			assert_int_equal(o.cb.ncmd, n);
			tb_cmdbuf_queue(&o.cb, o.b);
		}
	}
	/* a busy board refuses. The next buffer is built before the board
	 * is given 64 full-quadrant fills, so the offer follows the queue
	 * at once; only a board that finished all of them in between may
	 * take it (then it is tried again, with the same pixels) */
	tb_cmdbuf next;
	tb_cmdbuf_init(&next);
	for (int attempt = 0; attempt < 8 && refused_busy == 0; attempt++) {
		tb_wait(o.b);
		for (int k = 0; k < 64; k++) {
			uint32_t c = 0x10101u * (uint32_t)(attempt * 64 + k);
			tb_emit_reg(&o.cb, TB_REG_FG, c);
			tb_emit_fill_rect(&o.cb, 0, 0, TB_QUAD_W, TB_QUAD_H);
			tb_emit_reg(&sc, TB_REG_FG, c);
			tb_emit_fill_rect(&sc, 0, 0, TB_QUAD_W, TB_QUAD_H);
		}
		pad_for_thread(&o.cb);
		pad_for_thread(&sc);
		rs = 77u + (uint64_t)attempt;
		emit_batch(&next, o.rgba);
		rs = 77u + (uint64_t)attempt;
		emit_batch(&sc, s.rgba);
		pad_for_thread(&next);
		pad_for_thread(&sc);
		size_t m = next.ncmd;
		assert_true(tb_cmdbuf_queue(&o.cb, o.b));
		if (tb_cmdbuf_offer(&next, o.b)) {
			taken++;
			continue;
		}
		assert_int_equal(next.ncmd, m);
		refused_busy++;
		tb_cmdbuf_queue(&next, o.b);
	}
	tb_cmdbuf_fini(&next);
	tb_cmdbuf_queue(&o.cb, o.b);
	tb_status st;
	if (!tb_cmdbuf_flush(&sc, s.b, &st))
		fail_msg("%s", st.message);
	assert_true(taken > 0);
	assert_true(refused_busy > 0);
	assert_int_equal(region_sum(o.b, o.rgba), region_sum(s.b, s.rgba));
	tb_stats a, b;
	tb_stats_get(o.b, &a);
	tb_stats_get(s.b, &b);
	assert_int_equal(a.packets, b.packets);
	assert_memory_equal(a.ipe_pixels, b.ipe_pixels, sizeof(a.ipe_pixels));
	tb_queue_stats(o.b, &queued, &inl, NULL);
	assert_true(queued >= taken);
	assert_int_equal(tb_queue_errors(o.b, NULL), 0);
	tb_cmdbuf_fini(&sc);
	tu_close(&o);
	tu_close(&s);

	/* without the thread nothing is offered: queue runs it inline */
	setenv("TITAN_ENGINE_THREAD", "0", 1);
	tu_env i;
	tu_open(&i, TB_PATH_FAST, false);
	unsetenv("TITAN_ENGINE_THREAD");
	rs = 9;
	emit_batch(&i.cb, i.rgba);
	pad_for_thread(&i.cb);
	assert_false(tb_cmdbuf_offer(&i.cb, i.b));
	assert_true(i.cb.ncmd > 0);
	tu_close(&i);
}

/* TITAN_ENGINE_THREAD=0: queued buffers run at once, the same result. */
static void test_inline_switch(void **state)
{
	(void)state;
	setenv("TITAN_ENGINE_THREAD", "0", 1);
	tu_env i;
	tu_open(&i, TB_PATH_FAST, false);
	unsetenv("TITAN_ENGINE_THREAD");
	tu_env q;
	tu_open(&q, TB_PATH_FAST, false);
	rs = 7;
	emit_batch(&i.cb, i.rgba);
	rs = 7;
	emit_batch(&q.cb, q.rgba);
	tb_cmdbuf_queue(&i.cb, i.b);
	tb_cmdbuf_queue(&q.cb, q.b);
	assert_int_equal(region_sum(i.b, i.rgba), region_sum(q.b, q.rgba));
	tu_close(&i);
	tu_close(&q);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_queue_matches_submit),
		cmocka_unit_test(test_host_access_waits),
		cmocka_unit_test(test_queue_errors),
		cmocka_unit_test(test_many_buffers),
		cmocka_unit_test(test_inline_switch),
		cmocka_unit_test(test_offer),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

/*
 * The packet builders (titan/cmdbuf.h): exact words of each packet, the
 * data buffer's alignment, long span lists split at the 16-bit length, and
 * the host setup helpers (edge sign convention, exact planes).
 */
#include <stdlib.h>
#include <string.h>

#include "test_util.h"

static void test_packet_words(void **state)
{
	(void)state;
	tb_cmdbuf cb;
	tb_cmdbuf_init(&cb);
	tb_emit_reg(&cb, TB_REG_ROP, 6);
	tb_emit_fill_rect(&cb, 1, 2, 3, 4);
	tb_emit_line(&cb, TB_LINE_YMAJOR, 5, 6, 7, -1, 2, -3);
	const uint32_t want[] = {
		TB_HDR(TB_OP_LOAD_REG, 0, 3), TB_REG_ROP, 6,
		0x00050002u, 1, 2, 3, 4,
		0x00070404u, 5, 6, 7, 0xffffffffu, 2, 0xfffffffdu };
	assert_int_equal(cb.ncmd, sizeof(want) / 4);
	assert_memory_equal(cb.cmd, want, sizeof(want));
	tb_cmdbuf_reset(&cb);
	tb_linfn e[3] = { { 1, 2, 3 }, { -1, 0, 1ll << 40 }, { 0, 0, 0 } };
	tb_linfn r = { 5, 6, -7 };
	tb_emit_polygon(&cb, 0x5, 10, 20, 30, 40, e, 3, &r, NULL, NULL, NULL);
	assert_int_equal(cb.ncmd, 47);
	assert_int_equal(cb.cmd[0], TB_HDR(TB_OP_TRIANGLE, 5, 47));
	assert_int_equal(cb.cmd[5], 1);
	assert_int_equal(cb.cmd[6], 0);
	assert_int_equal(cb.cmd[15], 0);
	assert_int_equal(cb.cmd[16], 0x100); /* 2^40, high word */
	assert_int_equal(cb.cmd[23], 5);     /* r.a */
	assert_int_equal(cb.cmd[27], 0xfffffff9u);
	assert_int_equal(cb.cmd[28], 0xffffffffu);
	tb_cmdbuf_reset(&cb);
	tb_emit_polygon(&cb, 0, 0, 0, 1, 1, e, 4 - 1, NULL, NULL, NULL, NULL);
	assert_int_equal(TB_POLY_WORDS(4), 53);
	tb_cmdbuf_fini(&cb);
}

static void test_data_alignment(void **state)
{
	(void)state;
	tb_cmdbuf cb;
	tb_cmdbuf_init(&cb);
	assert_int_equal(tb_data_append(&cb, "abc", 3), 0);
	assert_int_equal(tb_data_append(&cb, "de", 2), 4);
	void *p;
	assert_int_equal(tb_data_alloc(&cb, 100000, &p), 8);
	assert_int_equal(cb.ndata, 100008);
	assert_memory_equal(cb.data, "abc\0de", 6);
	tb_cmdbuf_fini(&cb);
}

static void test_long_spans_split(void **state)
{
	(void)state;
	tu_env t;
	tu_open(&t, TB_PATH_FAST, false);
	const uint32_t n = 30000;
	int32_t *s = malloc(n * 3 * sizeof(int32_t));
	for (uint32_t k = 0; k < n; k++) {
		s[3 * k] = (int32_t)(k % 1000);
		s[3 * k + 1] = (int32_t)(k / 1000);
		s[3 * k + 2] = 1;
	}
	tb_emit_reg(&t.cb, TB_REG_FG, 9);
	tb_emit_spans(&t.cb, s, n);
	tu_run(&t);
	tb_stats st;
	tb_stats_get(t.b, &st);
	assert_int_equal(st.instructions[TB_OP_SPANS], 2);
	assert_int_equal(tu_px(&t, t.rgba, 999, 29), 9);
	assert_int_equal(tu_px(&t, t.rgba, 0, 30), 0);
	free(s);
	tu_close(&t);
}

/* The joining emitters: spans, columns of spans, register loads and
 * rectangles each grow the buffer's last packet of their kind, word for
 * word as the single-item packets would be listed. */
static void test_joins(void **state)
{
	(void)state;
	tb_cmdbuf a, b;
	tb_cmdbuf_init(&a);
	tb_cmdbuf_init(&b);
	tb_emit_span(&a, 7, 1, 2);
	for (int k = 0; k < 5; k++)
		tb_emit_span(&a, 3, 10 + k, 1);
	tb_emit_span(&b, 7, 1, 2);
	tb_emit_span_column(&b, 3, 10, 5);
	assert_int_equal(a.ncmd, 2 + 3 * 6);
	assert_int_equal(b.ncmd, a.ncmd);
	assert_memory_equal(a.cmd, b.cmd, a.ncmd * sizeof(uint32_t));
	tb_emit_reg_join(&b, TB_REG_FG, 1);
	tb_emit_reg_join(&b, TB_REG_ROP, 3);
	tb_emit_fill_rect_join(&b, 1, 2, 3, 4);
	tb_emit_fill_rect_join(&b, 5, 6, 7, 8);
	const uint32_t want[] = {
		TB_HDR(TB_OP_LOAD_REG, 0, 5), TB_REG_FG, 1, TB_REG_ROP, 3,
		TB_HDR(TB_OP_FILL_RECT, TB_FILL_LIST, TB_FILL_LIST_WORDS(2)),
		2, 1, 2, 3, 4, 5, 6, 7, 8,
	};
	assert_int_equal(b.ncmd, a.ncmd + sizeof(want) / sizeof(want[0]));
	assert_memory_equal(b.cmd + a.ncmd, want, sizeof(want));
	/* a column longer than a packet's room goes on in a new packet */
	tb_cmdbuf_reset(&b);
	tb_emit_span_column(&b, 0, 0, 30000);
	assert_int_equal(b.cmd[1] + b.cmd[TB_HDR_LEN(b.cmd[0]) + 1], 30000);
	tb_cmdbuf_fini(&a);
	tb_cmdbuf_fini(&b);
}

static void test_setup_helpers(void **state)
{
	(void)state;
	/* left of p0 -> p1 as seen on a y-down screen is positive */
	tb_linfn f = tb_edge_through(0, 0, 10, 0);
	assert_true(f.a * 5 + f.b * -3 + f.c > 0); /* above the line */
	assert_true(f.a * 5 + f.b * 3 + f.c < 0);
	assert_true(f.a * 7 + f.c == 0);
	f = tb_edge_through(3, 4, 3, 20); /* pointing down: left is +x */
	assert_true(f.a * 9 + f.b * 10 + f.c > 0);
	const int xy[3][2] = { { 10, 10 }, { 30, 12 }, { 15, 40 } };
	int64_t v[3];
	for (int k = 0; k < 3; k++)
		v[k] = (7ll * xy[k][0] - 3ll * xy[k][1] + 100) << 16;
	tb_linfn p = tb_plane_through(xy, v);
	assert_true(p.a == 7ll << 16);
	assert_true(p.b == -(3ll << 16));
	assert_true(p.c == 100ll << 16);
	const int line[3][2] = { { 0, 0 }, { 1, 1 }, { 2, 2 } };
	p = tb_plane_through(line, v);
	assert_true(p.a == 0 && p.b == 0 && p.c == v[0]);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_packet_words),
		cmocka_unit_test(test_data_alignment),
		cmocka_unit_test(test_long_spans_split),
		cmocka_unit_test(test_joins),
		cmocka_unit_test(test_setup_helpers),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

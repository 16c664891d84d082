/*
 * The IOP's packet checks (§3, §3.1): every kind of malformed packet gets
 * its named error with the packet index, opcode name and offset; packets
 * before it have taken effect, none after it ran, the error is counted,
 * and the board keeps working.
 */
#include <string.h>

#include "test_util.h"

/* Runs: fill (0,0) red, the bad words, fill (1,0) green; checks the error
 * and message, that only the first fill happened, then that the board
 * still draws. */
static void check_bad(const uint32_t *bad, size_t n, enum tb_error err,
		      const char *msg, size_t data_bytes)
{
	tu_env t;
	tu_open(&t, TB_PATH_FAST, true);
	tb_emit_reg(&t.cb, TB_REG_FG, 0xff0000);
	tb_emit_fill_rect(&t.cb, 0, 0, 1, 1);
	size_t off = t.cb.ncmd;
	for (size_t k = 0; k < n; k++) {
		tb_emit_fence(&t.cb, 0); /* reserve, then overwrite */
		t.cb.ncmd -= 2;
		t.cb.cmd[t.cb.ncmd++] = bad[k];
	}
	tb_emit_reg(&t.cb, TB_REG_FG, 0x00ff00);
	tb_emit_fill_rect(&t.cb, 1, 0, 1, 1);
	if (data_bytes)
		tb_data_alloc(&t.cb, data_bytes, NULL);
	tb_status st = tu_run_fail(&t, err);
	assert_int_equal(st.packet_index, 2);
	assert_int_equal(st.offset, off);
	assert_string_equal(st.message, msg);
	assert_int_equal(tu_px(&t, t.rgba, 0, 0), 0xff0000);
	assert_int_equal(tu_px(&t, t.rgba, 1, 0), 0);
	tb_stats s;
	tb_stats_get(t.b, &s);
	assert_int_equal(s.errors, 1);
	assert_int_equal(s.packets, 2);
	/* still usable */
	tb_emit_fill_rect(&t.cb, 2, 0, 1, 1);
	tu_run(&t);
	assert_int_equal(tu_px(&t, t.rgba, 2, 0), 0xff0000);
	tu_close(&t);
}

static void test_bad_opcode(void **state)
{
	(void)state;
	const uint32_t unknown[] = { TB_HDR(0x2a, 0, 1) };
	check_bad(unknown, 1, TB_ERR_OPCODE, "packet 2 (UNKNOWN) at offset "
		  "0x8: unknown opcode 0x2a", 0);
	const uint32_t sphere[] = { TB_HDR(TB_OP_SPHERE, 0, 1) };
	check_bad(sphere, 1, TB_ERR_LENGTH, "packet 2 (SPHERE) at offset 0x8: "
		  "length 1, SPHERE takes 36 words", 0);
	const uint32_t diag[] = { TB_HDR(TB_OP_DIAG, 0, 1) };
	check_bad(diag, 1, TB_ERR_OPCODE, "packet 2 (DIAG) at offset "
		  "0x8: DIAG is not implemented on this board revision", 0);
	/* ISA 2 implements TABLE_LOAD: a short one is a length error */
	const uint32_t table[] = { TB_HDR(TB_OP_TABLE_LOAD, 0, 1) };
	check_bad(table, 1, TB_ERR_LENGTH, "packet 2 (TABLE_LOAD) at offset "
		  "0x8: length 1, TABLE_LOAD takes 6 words", 0);
}

static void test_bad_length(void **state)
{
	(void)state;
	const uint32_t short_fill[] = { TB_HDR(TB_OP_FILL_RECT, 0, 4), 0, 0, 1 };
	check_bad(short_fill, 4, TB_ERR_LENGTH, "packet 2 (FILL_RECT) at "
		  "offset 0x8: length 4, FILL_RECT takes 5 words", 0);
	const uint32_t zero[] = { TB_HDR(TB_OP_NOP, 0, 0) };
	check_bad(zero, 1, TB_ERR_LENGTH, "packet 2 (NOP) at offset 0x8: "
		  "length 0", 0);
	const uint32_t past[] = { TB_HDR(TB_OP_NOP, 0, 100) };
	check_bad(past, 1, TB_ERR_LENGTH, "packet 2 (NOP) at offset 0x8: "
		  "length 100 runs past the end of the 17-word buffer", 0);
	const uint32_t tri[] = { TB_HDR(TB_OP_TRIANGLE, 0, 46) };
	check_bad(tri, 1, TB_ERR_LENGTH, "packet 2 (TRIANGLE) at offset 0x8: "
		  "length 46 runs past the end of the 17-word buffer", 0);
}

static void test_bad_coord(void **state)
{
	(void)state;
	uint32_t tri[TB_POLY_WORDS(3)];
	memset(tri, 0, sizeof(tri));
	tri[0] = TB_HDR(TB_OP_TRIANGLE, 0, TB_POLY_WORDS(3));
	tri[1] = 1200;
	tri[3] = 100;
	tri[4] = 10;
	check_bad(tri, TB_POLY_WORDS(3), TB_ERR_COORD, "packet 2 (TRIANGLE) "
		  "at offset 0x8: bounding box 1200,0 100x10 beyond quadrant",
		  0);
	/* a line that leaves the quadrant draws nothing, not even the
	 * pixels inside it */
	const uint32_t line[] = { TB_HDR(TB_OP_LINE, TB_LINE_XNEG, 7), 3, 0,
				  10, 0, 0, -1 };
	check_bad(line, 7, TB_ERR_COORD, "packet 2 (LINE) at offset 0x8: "
		  "line pixel 4 at -1,0 beyond quadrant", 0);
	const uint32_t span[] = { TB_HDR(TB_OP_SPANS, 0, 8), 2, 0, 0, 1,
				  1279, 5, 2 };
	check_bad(span, 8, TB_ERR_COORD, "packet 2 (SPANS) at offset 0x8: "
		  "span 1 (1279,5 width 2) beyond quadrant", 0);
	/* boxes whose sums overflow 32 bits: the look-ahead prefetch reads
	 * them (unvalidated) while the packet before runs (a UBSan finding
	 * of tests/fuzz in iop_prefetch.c) */
	tri[1] = 1200;
	tri[3] = 0x7fffffff;
	check_bad(tri, TB_POLY_WORDS(3), TB_ERR_COORD, "packet 2 (TRIANGLE) "
		  "at offset 0x8: bounding box 1200,0 2147483647x10 beyond "
		  "quadrant", 0);
	uint32_t sph[36];
	memset(sph, 0, sizeof(sph));
	sph[0] = TB_HDR(TB_OP_SPHERE, 0, 36);
	sph[1] = 5;
	sph[2] = 0x7fffff00;
	sph[3] = 10;
	sph[4] = 0x7fffff00;
	check_bad(sph, 36, TB_ERR_COORD, "packet 2 (SPHERE) at offset 0x8: "
		  "bounding box 5,2147483392 10x2147483392 beyond quadrant", 0);
	const uint32_t neg[] = { TB_HDR(TB_OP_FILL_RECT, 0, 5), 0, 0,
				 (uint32_t)-3, 1 };
	check_bad(neg, 5, TB_ERR_COORD, "packet 2 (FILL_RECT) at offset 0x8: "
		  "rectangle -3x1 has a negative size", 0);
	/* a FILL_RECT list with one rectangle beyond: none of it drawn
	 * (its first rectangle would cover the check's pixel 1,0) */
	const uint32_t list[] = { TB_HDR(TB_OP_FILL_RECT, TB_FILL_LIST, 10), 2,
				  1, 0, 4, 1, 1270, 0, 11, 1 };
	check_bad(list, 10, TB_ERR_COORD, "packet 2 (FILL_RECT) at offset "
		  "0x8: list rectangle 1 1270,0 11x1 beyond quadrant or of "
		  "negative size", 0);
}

/* A FILL_RECT list draws what its rectangles as packets draw and counts
 * as one instruction; malformed lists are refused by name. */
static void test_fill_list(void **state)
{
	(void)state;
	tu_env a, b;
	tu_open(&a, TB_PATH_FAST, false);
	tu_open(&b, TB_PATH_FAST, false);
	const int r[][4] = { { 3, 4, 10, 2 }, { 0, 0, 0, 5 },
			     { 1270, 1020, 10, 4 }, { 5, 5, 1, 1 } };
	for (int k = 0; k < 4; k++) {
		tb_emit_reg(&a.cb, TB_REG_FG, 0xff0000);
		tb_emit_fill_rect(&a.cb, r[k][0], r[k][1], r[k][2], r[k][3]);
	}
	tb_emit_reg(&b.cb, TB_REG_FG, 0xff0000);
	for (int k = 0; k < 4; k++)
		tb_emit_fill_rect_join(&b.cb, r[k][0], r[k][1], r[k][2],
				       r[k][3]);
	assert_int_equal(b.cb.ncmd, 3 + TB_FILL_LIST_WORDS(4));
	tu_run(&a);
	tu_run(&b);
	for (int y = 0; y < TB_QUAD_H; y++)
		for (int x = 0; x < TB_QUAD_W; x++)
			if (tu_px(&a, a.rgba, x, y) != tu_px(&b, b.rgba, x, y))
				fail_msg("pixel %d,%d differs", x, y);
	tb_stats sb;
	tb_stats_get(b.b, &sb);
	assert_int_equal(sb.instructions[TB_OP_FILL_RECT], 1);
	tu_close(&a);
	tu_close(&b);
	/* a list of none, and a length that is not 2 + 4n */
	const uint32_t none[] = { TB_HDR(TB_OP_FILL_RECT, TB_FILL_LIST, 2), 0 };
	check_bad(none, 2, TB_ERR_LENGTH, "packet 2 (FILL_RECT) at offset "
		  "0x8: length 2, a FILL_RECT list of 0 rectangles takes 2 "
		  "words (n >= 1)", 0);
	const uint32_t odd[] = { TB_HDR(TB_OP_FILL_RECT, TB_FILL_LIST, 5), 1,
				 0, 0, 1 };
	check_bad(odd, 5, TB_ERR_LENGTH, "packet 2 (FILL_RECT) at offset "
		  "0x8: length 5, a FILL_RECT list of 1 rectangles takes 6 "
		  "words (n >= 1)", 0);
}

static void test_bad_data_ref(void **state)
{
	(void)state;
	const uint32_t dma[] = { TB_HDR(TB_OP_DMA_WRITE, TB_DMA_2D_UNPACKED,
					7), 0, 0, 4, 4, 0, 16 };
	check_bad(dma, 7, TB_ERR_DATA_REF, "packet 2 (DMA_WRITE) at offset "
		  "0x8: pixel data bytes 0x0..0x3f beyond the 60-byte data "
		  "buffer", 60);
	const uint32_t bm[] = { TB_HDR(TB_OP_BITMAP, 0, 8), 0, 0, 9, 2, 4, 2,
				8 };
	check_bad(bm, 8, TB_ERR_DATA_REF, "packet 2 (BITMAP) at offset 0x8: "
		  "bitmap bytes 0x4..0x8 beyond the 8-byte data buffer", 8);
	const uint32_t rd[] = { TB_HDR(TB_OP_DMA_READ, TB_DMA_3D_VIRTUAL, 7),
				0, 0, 2, 1, 0, 16 };
	check_bad(rd, 7, TB_ERR_DATA_REF, "packet 2 (DMA_READ) at offset 0x8: "
		  "pixel data bytes 0x0..0xf beyond the 0-byte data buffer", 0);
}

static void test_bad_register(void **state)
{
	(void)state;
	const uint32_t unk[] = { TB_HDR(TB_OP_LOAD_REG, 0, 5), TB_REG_FG, 1,
				 20, 0 };
	check_bad(unk, 5, TB_ERR_REGISTER, "packet 2 (LOAD_REG) at offset "
		  "0x8: unknown register 20", 0);
	const uint32_t rop[] = { TB_HDR(TB_OP_LOAD_REG, 0, 3), TB_REG_ROP, 16 };
	check_bad(rop, 3, TB_ERR_REGISTER, "packet 2 (LOAD_REG) at offset "
		  "0x8: ROP value 16 out of range 0..15", 0);
	const uint32_t wid[] = { TB_HDR(TB_OP_LOAD_REG, 0, 3),
				 TB_REG_WINDOW_ID, 16 };
	check_bad(wid, 3, TB_ERR_REGISTER, "packet 2 (LOAD_REG) at offset "
		  "0x8: WINDOW_ID value 16 out of range 0..15", 0);
	const uint32_t we[] = { TB_HDR(TB_OP_LOAD_REG, 0, 3), TB_REG_WRITE_EN,
				8 };
	check_bad(we, 3, TB_ERR_REGISTER, "packet 2 (LOAD_REG) at offset "
		  "0x8: WRITE_EN value 8 out of range 0..7", 0);
	const uint32_t zf[] = { TB_HDR(TB_OP_LOAD_REG, 0, 3), TB_REG_ZFUNC,
				TB_Z_COUNT };
	check_bad(zf, 3, TB_ERR_REGISTER, "packet 2 (LOAD_REG) at offset "
		  "0x8: ZFUNC value 8 out of range 0..7", 0);
}

static void test_bad_quadrant(void **state)
{
	(void)state;
	const uint32_t q[] = { TB_HDR(TB_OP_LOAD_REG, 0, 3), TB_REG_SRC_QUAD,
			       9 };
	check_bad(q, 3, TB_ERR_QUADRANT, "packet 2 (LOAD_REG) at offset 0x8: "
		  "SRC_QUAD value 9 is not an allocated quadrant", 0);
}

static void test_bad_param(void **state)
{
	(void)state;
	const uint32_t fl[] = { TB_HDR(TB_OP_FILL_RECT, 0x10, 5), 0, 0, 1, 1 };
	check_bad(fl, 5, TB_ERR_PARAM, "packet 2 (FILL_RECT) at offset 0x8: "
		  "unknown flags 0x10", 0);
	const uint32_t fmt[] = { TB_HDR(TB_OP_DMA_WRITE, 9, 7), 0, 0, 1, 1, 0,
				 4 };
	check_bad(fmt, 7, TB_ERR_PARAM, "packet 2 (DMA_WRITE) at offset 0x8: "
		  "unknown DMA format 9", 0);
	const uint32_t dac[] = { TB_HDR(TB_OP_VIDEO, TB_VIDEO_RAMDAC_STORE, 5),
				 3, 0, 0, 0 };
	check_bad(dac, 5, TB_ERR_PARAM, "packet 2 (VIDEO) at offset 0x8: "
		  "RAMDAC store channel 3 table 0 index 0 value 0 out of range "
		  "(0..2, 0..4, 0..255, 0..255)", 0);
	uint32_t tri[TB_POLY_WORDS(3)];
	memset(tri, 0, sizeof(tri));
	tri[0] = TB_HDR(TB_OP_TRIANGLE, 0, TB_POLY_WORDS(3));
	tri[3] = tri[4] = 4;
	tri[5 + 6 + 1] = 0x00100000; /* edge 1 A = 2^52 */
	check_bad(tri, TB_POLY_WORDS(3), TB_ERR_PARAM, "packet 2 (TRIANGLE) "
		  "at offset 0x8: edge 1 coefficients out of range (|A|, |B| "
		  "<= 2^50, |C| <= 2^61)", 0);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_bad_opcode),
		cmocka_unit_test(test_bad_length),
		cmocka_unit_test(test_bad_coord),
		cmocka_unit_test(test_fill_list),
		cmocka_unit_test(test_bad_data_ref),
		cmocka_unit_test(test_bad_register),
		cmocka_unit_test(test_bad_quadrant),
		cmocka_unit_test(test_bad_param),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

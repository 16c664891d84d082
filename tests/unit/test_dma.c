/*
 * The IOP's DMA (§3.1) in every format, both directions, on both paths:
 * 2D unpacked rgba, 2D packed 8-bit and 1-bit, 3D virtual z+rgba with the
 * visibility test, 3D physical xy+z+rgba points; bytes counted.
 */
#include <string.h>

#include "test_util.h"

static void test_unpacked_write_read(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		tu_open(&t, (enum tb_path)path, false);
		uint32_t *src;
		const int w = 7, h = 5, stride = 9 * 4;
		uint32_t off = tb_data_alloc(&t.cb, stride * h, (void **)&src);
		for (int k = 0; k < 9 * h; k++)
			src[k] = tu_hash((uint32_t)k);
		tb_emit_dma(&t.cb, TB_OP_DMA_WRITE, TB_DMA_2D_UNPACKED, 101, 33,
			    w, h, off, stride);
		tu_run(&t);
		for (int y = 0; y < h; y++)
			for (int x = 0; x < w; x++)
				assert_int_equal(tu_px(&t, t.rgba, 101 + x, 33 + y),
						 tu_hash((uint32_t)(y * 9 + x)));
		assert_int_equal(tu_px(&t, t.rgba, 108, 33), 0);
		uint32_t *dst;
		off = tb_data_alloc(&t.cb, 8 * 4 * h, (void **)&dst);
		tb_emit_dma(&t.cb, TB_OP_DMA_READ, TB_DMA_2D_UNPACKED, 100, 33,
			    8, h, off, 8 * 4);
		tb_status st;
		uint32_t copy[8 * 5];
		assert_true(tb_submit(t.b, t.cb.cmd, t.cb.ncmd, t.cb.data,
				      t.cb.ndata, &st));
		memcpy(copy, t.cb.data + off, sizeof(copy));
		tb_cmdbuf_reset(&t.cb);
		for (int y = 0; y < h; y++) {
			assert_int_equal(copy[y * 8], 0);
			for (int x = 0; x < w; x++)
				assert_int_equal(copy[y * 8 + 1 + x],
						 tu_hash((uint32_t)(y * 9 + x)));
		}
		tb_stats s;
		tb_stats_get(t.b, &s);
		assert_int_equal(s.dma_bytes_in, 7 * 4 * 5);
		assert_int_equal(s.dma_bytes_out, 8 * 4 * 5);
		tu_close(&t);
	}
}

static void test_packed8_and_planemask(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		tu_open(&t, (enum tb_path)path, false);
		tb_emit_reg(&t.cb, TB_REG_FG, 0xabcdef00u);
		tb_emit_fill_rect(&t.cb, 0, 0, 16, 2);
		uint8_t bytes[2][13];
		for (int k = 0; k < 26; k++)
			bytes[k / 13][k % 13] = (uint8_t)(k * 37 + 5);
		uint32_t off = tb_data_append(&t.cb, bytes, sizeof(bytes));
		tb_emit_reg(&t.cb, TB_REG_PLANEMASK, 0xff);
		tb_emit_dma(&t.cb, TB_OP_DMA_WRITE, TB_DMA_2D_PACKED8, 1, 0, 13,
			    2, off, 13);
		tu_run(&t);
		for (int y = 0; y < 2; y++)
			for (int x = 1; x < 14; x++)
				assert_int_equal(tu_px(&t, t.rgba, x, y),
						 0xabcdef00u | bytes[y][x - 1]);
		uint8_t *out;
		off = tb_data_alloc(&t.cb, 26, (void **)&out);
		tb_emit_dma(&t.cb, TB_OP_DMA_READ, TB_DMA_2D_PACKED8, 1, 0, 13, 2,
			    off, 13);
		tb_status st;
		assert_true(tb_submit(t.b, t.cb.cmd, t.cb.ncmd, t.cb.data,
				      t.cb.ndata, &st));
		assert_memory_equal(t.cb.data + off, bytes, 26);
		tb_cmdbuf_reset(&t.cb);
		tu_close(&t);
	}
}

static void test_packed1(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		tu_open(&t, (enum tb_path)path, false);
		const uint8_t bits[2][2] = { { 0xa5, 0x03 }, { 0x0f, 0x01 } };
		uint32_t off = tb_data_append(&t.cb, bits, sizeof(bits));
		tb_emit_reg(&t.cb, TB_REG_FG, 0x111111);
		tb_emit_reg(&t.cb, TB_REG_BG, 0x222222);
		tb_emit_dma(&t.cb, TB_OP_DMA_WRITE, TB_DMA_2D_PACKED1, 50, 60, 10,
			    2, off, 2);
		tu_run(&t);
		for (int y = 0; y < 2; y++)
			for (int c = 0; c < 10; c++) {
				bool bit = (bits[y][c / 8] >> (c % 8)) & 1;
				assert_int_equal(tu_px(&t, t.rgba, 50 + c, 60 + y),
						 bit ? 0x111111 : 0x222222);
			}
		/* readback: 1 where the pixel has a bit under the plane mask;
		 * the 6 bits past the row's end stay as they were (set) */
		uint8_t *out;
		off = tb_data_alloc(&t.cb, 4, (void **)&out);
		memset(out, 0xff, 4);
		tb_emit_reg(&t.cb, TB_REG_PLANEMASK, 0x010000);
		tb_emit_dma(&t.cb, TB_OP_DMA_READ, TB_DMA_2D_PACKED1, 50, 60, 10,
			    2, off, 2);
		tb_status st;
		assert_true(tb_submit(t.b, t.cb.cmd, t.cb.ncmd, t.cb.data,
				      t.cb.ndata, &st));
		const uint8_t *got = t.cb.data + off;
		assert_int_equal(got[0], 0xa5);
		assert_int_equal(got[1], 0xfc | 0x03);
		assert_int_equal(got[2], 0x0f);
		assert_int_equal(got[3], 0xfd);
		tb_cmdbuf_reset(&t.cb);
		tu_close(&t);
	}
}

static void test_3d_virtual(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		tu_open(&t, (enum tb_path)path, true);
		tb_emit_reg(&t.cb, TB_REG_CLEAR_Z, 1000);
		tb_emit_clear(&t.cb, TB_CLEAR_DEPTH, 0, 0, 8, 1);
		uint32_t zr[8][2];
		for (int k = 0; k < 8; k++) {
			zr[k][0] = 996 + (uint32_t)k; /* z: 4 in front */
			zr[k][1] = 0x10000u * (uint32_t)(k + 1);
		}
		uint32_t off = tb_data_append(&t.cb, zr, sizeof(zr));
		tb_emit_reg(&t.cb, TB_REG_ZFUNC, TB_Z_LESS);
		tb_emit_reg(&t.cb, TB_REG_WRITE_EN, TB_WE_DATA | TB_WE_Z);
		tb_emit_dma(&t.cb, TB_OP_DMA_WRITE, TB_DMA_3D_VIRTUAL, 0, 0, 8, 1,
			    off, 64);
		tu_run(&t);
		for (int k = 0; k < 8; k++) {
			bool pass = 996 + k < 1000;
			assert_int_equal(tu_px(&t, t.rgba, k, 0),
					 pass ? 0x10000u * (uint32_t)(k + 1) : 0);
			assert_int_equal(tu_px(&t, t.z, k, 0),
					 pass ? 996u + (uint32_t)k : 1000u);
		}
		uint32_t (*out)[2];
		off = tb_data_alloc(&t.cb, 64, (void **)&out);
		tb_emit_dma(&t.cb, TB_OP_DMA_READ, TB_DMA_3D_VIRTUAL, 0, 0, 8, 1,
			    off, 64);
		tb_status st;
		assert_true(tb_submit(t.b, t.cb.cmd, t.cb.ncmd, t.cb.data,
				      t.cb.ndata, &st));
		out = (uint32_t (*)[2])(t.cb.data + off);
		for (int k = 0; k < 8; k++) {
			assert_int_equal(out[k][0], tu_px(&t, t.z, k, 0));
			assert_int_equal(out[k][1], tu_px(&t, t.rgba, k, 0));
		}
		tb_cmdbuf_reset(&t.cb);
		tu_close(&t);
	}
}

static void test_3d_physical(void **state)
{
	(void)state;
	for (int path = 0; path < 2; path++) {
		tu_env t;
		tu_open(&t, (enum tb_path)path, true);
		tb_emit_reg(&t.cb, TB_REG_WRITE_EN, TB_WE_DATA | TB_WE_Z);
		const uint32_t pts[3][3] = {
			{ 5u | 7u << 16, 77, 0xaa },
			{ 1279u | 1023u << 16, 88, 0xbb },
			{ 5u | 7u << 16, 99, 0xcc }, /* same pixel: last wins */
		};
		uint32_t off = tb_data_append(&t.cb, pts, sizeof(pts));
		tb_emit_dma(&t.cb, TB_OP_DMA_WRITE, TB_DMA_3D_PHYSICAL, 0, 0, 3, 1,
			    off, 12);
		tu_run(&t);
		assert_int_equal(tu_px(&t, t.rgba, 5, 7), 0xcc);
		assert_int_equal(tu_px(&t, t.z, 5, 7), 99);
		assert_int_equal(tu_px(&t, t.rgba, 1279, 1023), 0xbb);
		assert_int_equal(tu_px(&t, t.z, 1279, 1023), 88);
		/* readback: the host gives xy, the board fills z and rgba */
		uint32_t q[2][4] = { { 1279u | 1023u << 16, 0, 0, 0 },
				     { 5u | 7u << 16, 0, 0, 0 } };
		off = tb_data_append(&t.cb, q, sizeof(q));
		tb_emit_dma(&t.cb, TB_OP_DMA_READ, TB_DMA_3D_PHYSICAL, 0, 0, 2, 1,
			    off, 16);
		tb_status st;
		assert_true(tb_submit(t.b, t.cb.cmd, t.cb.ncmd, t.cb.data,
				      t.cb.ndata, &st));
		memcpy(q, t.cb.data + off, sizeof(q));
		tb_cmdbuf_reset(&t.cb);
		assert_int_equal(q[0][1], 88);
		assert_int_equal(q[0][2], 0xbb);
		assert_int_equal(q[1][1], 99);
		assert_int_equal(q[1][2], 0xcc);
		assert_int_equal(q[1][3], 0); /* padding untouched */
		tb_stats s;
		tb_stats_get(t.b, &s);
		assert_int_equal(s.dma_bytes_in, 3 * 12 + 2 * 4);
		assert_int_equal(s.dma_bytes_out, 2 * 8);
		/* a point outside the quadrant is a COORD error */
		const uint32_t bad[3] = { 1280u, 0, 0 };
		off = tb_data_append(&t.cb, bad, sizeof(bad));
		tb_emit_dma(&t.cb, TB_OP_DMA_WRITE, TB_DMA_3D_PHYSICAL, 0, 0, 1, 1,
			    off, 12);
		st = tu_run_fail(&t, TB_ERR_COORD);
		assert_string_equal(st.message, "packet 0 (DMA_WRITE) at offset "
				    "0x0: point 0 at 1280,0 beyond quadrant");
		tu_close(&t);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_unpacked_write_read),
		cmocka_unit_test(test_packed8_and_planemask),
		cmocka_unit_test(test_packed1),
		cmocka_unit_test(test_3d_virtual),
		cmocka_unit_test(test_3d_physical),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

/*
 * COMPOSITE (ISA 3, §4.5): the board's RENDER compositing against pixman
 * itself (the library under the stock Xvfb's fb), pixel for pixel, over
 * random operators, destination formats (A8R8G8B8, X8R8G8B8), sources
 * (solid, DATA in the four formats, repeat, offsets off the image, SRC_QUAD
 * overlapping the destination), masks (none, solid, DATA a8 / a1 /
 * a8r8g8b8, component alpha) and random destination contents; both paths,
 * and the clip mask; the IOP's checks name the bad field.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <pixman.h>

#include "test_util.h"

#define DW 48
#define DH 40

static uint32_t rnd(uint32_t *s)
{
	*s = *s * 1664525u + 1013904223u;
	return tu_hash(*s);
}

/* premultiplied pixels with extremes often */
static uint32_t rnd_pixel(uint32_t *s)
{
	uint32_t k = rnd(s) % 8;
	if (k == 0)
		return 0;
	if (k == 1)
		return 0xffffffffu;
	uint32_t a = k == 2 ? 0xff : rnd(s) & 0xff, v = a << 24;
	for (int c = 0; c < 3; c++)
		v |= (a ? rnd(s) % (a + 1) : 0) << (8 * c);
	return v;
}

static const pixman_format_code_t pfmt[TB_CFMT_COUNT] = {
	PIXMAN_a8r8g8b8, PIXMAN_x8r8g8b8, PIXMAN_a8, PIXMAN_a1
};

struct img {
	tb_cmp_image o;
	uint8_t *bits; /* stride o.a1 (DATA) */
	uint32_t stride;
	pixman_image_t *pi;
};

static int min_i(int a, int b)
{
	return a < b ? a : b;
}

static void make_solid(uint32_t *s, struct img *im);
static void make_data(uint32_t *s, struct img *im, bool mask, uint32_t fmt);

/* A DATA operand of random size and contents, or a solid one. */
static void make_operand(uint32_t *s, struct img *im, bool mask)
{
	memset(im, 0, sizeof(*im));
	if (rnd(s) % 4 == 0) {
		make_solid(s, im);
		return;
	}
	make_data(s, im, mask, rnd(s) % TB_CFMT_COUNT);
}

/* A solid operand of a random pixel. */
static void make_solid(uint32_t *s, struct img *im)
{
	{
		uint32_t v = rnd_pixel(s);
		pixman_color_t c = {
			.red = (uint16_t)((v >> 16 & 0xff) * 257),
			.green = (uint16_t)((v >> 8 & 0xff) * 257),
			.blue = (uint16_t)((v & 0xff) * 257),
			.alpha = (uint16_t)((v >> 24) * 257),
		};
		im->o = (tb_cmp_image){ .kind = TB_CMP_SOLID,
					.fmt = TB_CFMT_A8R8G8B8, .a0 = v };
		im->pi = pixman_image_create_solid_fill(&c);
	}
}

/* A DATA operand of random size, contents and placement. */
static void make_data(uint32_t *s, struct img *im, bool mask, uint32_t fmt)
{
	if (mask && rnd(s) % 3 == 0)
		fmt = TB_CFMT_A8;
	int w = 1 + (int)(rnd(s) % (rnd(s) % 3 ? 60 : 3));
	int h = 1 + (int)(rnd(s) % (rnd(s) % 3 ? 50 : 3));
	uint32_t stride = ((fmt == TB_CFMT_A1 ? (uint32_t)(w + 7) / 8
			    : fmt == TB_CFMT_A8 ? (uint32_t)w
			    : 4u * (uint32_t)w) + 3) & ~3u;
	im->bits = malloc((size_t)stride * (size_t)h);
	for (size_t i = 0; i < (size_t)stride * (size_t)h; i += 4) {
		uint32_t v = fmt <= TB_CFMT_X8R8G8B8 ? rnd_pixel(s) : rnd(s);
		if (fmt == TB_CFMT_A8 && rnd(s) % 3 == 0)
			v = rnd(s) % 2 ? 0 : 0xffffffffu;
		memcpy(im->bits + i, &v, 4);
	}
	im->stride = stride;
	im->o = (tb_cmp_image){
		.kind = TB_CMP_DATA, .fmt = fmt, .repeat = rnd(s) % 2,
		.a1 = stride, .w = w, .h = h,
		.ox = (int32_t)(rnd(s) % 80) - 20,
		.oy = (int32_t)(rnd(s) % 70) - 20,
	};
	im->pi = pixman_image_create_bits(pfmt[fmt], w, h,
					  (uint32_t *)im->bits, (int)stride);
	pixman_image_set_repeat(im->pi, im->o.repeat ? PIXMAN_REPEAT_NORMAL
						     : PIXMAN_REPEAT_NONE);
}

static void free_img(struct img *im)
{
	if (im->pi)
		pixman_image_unref(im->pi);
	free(im->bits);
}

/* pixman's opacity of an operand over a w x h composite: a solid of
 * alpha 0xff, or a format without alpha whose samples cover it. */
static bool opaque(const tb_cmp_image *o, int w, int h)
{
	if (o->kind == TB_CMP_SOLID)
		return o->a0 >> 24 == 0xff;
	return o->fmt == TB_CFMT_X8R8G8B8 &&
	       (o->repeat || (o->ox >= 0 && o->oy >= 0 && o->ox + w <= o->w &&
			      o->oy + h <= o->h));
}

/* One random composite on the board at (bx, by) and in pixman; returns
 * the number of differing pixels (and prints the first). */
static int one_case(tu_env *tp, enum tb_path path, uint32_t seed)
{
	uint32_t s = seed;
	tu_env t = *tp;
	int bx = 7 + (int)(rnd(&s) % 900), by = 3 + (int)(rnd(&s) % 900);
	uint32_t op = rnd(&s) % TB_RENDER_OP_COUNT;
	uint32_t dfmt = rnd(&s) % 2;
	uint32_t *dst = malloc(DW * DH * 4), *ref = malloc(DW * DH * 4);
	for (int i = 0; i < DW * DH; i++)
		dst[i] = rnd_pixel(&s) | (dfmt ? rnd(&s) << 24 : 0);
	memcpy(ref, dst, DW * DH * 4);
	struct img src, mask;
	int x, y, w, h;
	bool has_mask = true, ca = false;
	if (seed % 6 == 3) {
		/* what the X server sends for trapezoids and text: OVER of
		 * a solid through an A1 or A8 mask that covers the rectangle
		 * (the board's in-place mask paths) */
		op = TB_RENDER_OVER;
		memset(&src, 0, sizeof(src));
		make_solid(&s, &src);
		memset(&mask, 0, sizeof(mask));
		make_data(&s, &mask, true, rnd(&s) % 2 ? TB_CFMT_A1 : TB_CFMT_A8);
		mask.o.repeat = false;
		mask.o.ox = (int32_t)(rnd(&s) % 4);
		mask.o.oy = (int32_t)(rnd(&s) % 4);
		pixman_image_set_repeat(mask.pi, PIXMAN_REPEAT_NONE);
		x = (int)(rnd(&s) % 10);
		y = (int)(rnd(&s) % 10);
		int mw = mask.o.w - mask.o.ox, mh = mask.o.h - mask.o.oy;
		w = mw <= 0 ? 1 : (int)(rnd(&s) % (uint32_t)min_i(mw, DW - x)) + 1;
		h = mh <= 0 ? 1 : (int)(rnd(&s) % (uint32_t)min_i(mh, DH - y)) + 1;
	} else {
		make_operand(&s, &src, false);
		has_mask = rnd(&s) % 3 != 0;
		if (has_mask) {
			make_operand(&s, &mask, true);
			ca = rnd(&s) % 3 == 0;
			pixman_image_set_component_alpha(mask.pi, ca);
		}
		x = (int)(rnd(&s) % 10);
		y = (int)(rnd(&s) % 10);
		w = (int)(rnd(&s) % (DW - x)) + 1;
		h = (int)(rnd(&s) % (DH - y)) + 1;
	}

	/* the board: destination by DMA, operands in the data buffer */
	tb_emit_dma(&t.cb, TB_OP_DMA_WRITE, TB_DMA_2D_UNPACKED, bx, by, DW, DH,
		    tb_data_append(&t.cb, dst, DW * DH * 4), DW * 4);
	if (src.bits)
		src.o.a0 = tb_data_append(&t.cb, src.bits,
					  (size_t)src.stride * src.o.h);
	if (has_mask && mask.bits)
		mask.o.a0 = tb_data_append(&t.cb, mask.bits,
					   (size_t)mask.stride * mask.o.h);
	/* the host reduces the operator as pixman does (what matters for
	 * Saturate); pixman gets the operator as requested */
	bool sop = opaque(&src.o, w, h);
	bool mop = !has_mask || (!ca && opaque(&mask.o, w, h));
	uint32_t bop = tb_composite_reduce(op, sop && mop, dfmt != 0);
	tb_emit_composite(&t.cb, bop, bx + x, by + y, w, h, dfmt, &src.o,
			  has_mask ? &mask.o : NULL, ca);
	tu_run(&t);

	/* pixman */
	pixman_image_t *pd = pixman_image_create_bits(
		dfmt ? PIXMAN_x8r8g8b8 : PIXMAN_a8r8g8b8, DW, DH, ref, DW * 4);
	pixman_image_composite32(op, src.pi, has_mask ? mask.pi : NULL, pd,
				 src.o.ox, src.o.oy,
				 has_mask ? mask.o.ox : 0,
				 has_mask ? mask.o.oy : 0, x, y, w, h);
	pixman_image_unref(pd);
	int bad = 0;
	for (int yy = 0; yy < DH; yy++)
		for (int xx = 0; xx < DW; xx++) {
			uint32_t got = tu_px(&t, t.rgba, bx + xx, by + yy);
			uint32_t want = ref[yy * DW + xx];
			uint32_t keep = dfmt ? 0xffffffu : 0xffffffffu;
			/* an X8R8G8B8 destination's bits 24-31 are
			 * undefined (pixman's paths differ there) */
			if ((got & keep) != (want & keep)) {
				if (!bad++)
					printf("seed %u (%s): op %u dfmt %u src "
					       "%u/%u mask %s%u/%u%s at %d,%d: "
					       "got 0x%08x want 0x%08x "
					       "(dst 0x%08x)\n", seed,
					       path ? "ref" : "fast", op, dfmt,
					       src.o.kind, src.o.fmt,
					       has_mask ? "" : "-",
					       has_mask ? mask.o.kind : 0,
					       has_mask ? mask.o.fmt : 0,
					       ca ? " ca" : "", xx, yy, got,
					       want, dst[yy * DW + xx]);
			}
		}
	free_img(&src);
	if (has_mask)
		free_img(&mask);
	free(dst);
	free(ref);
	*tp = t;
	return bad;
}

static void test_against_pixman(void **state)
{
	(void)state;
	int failed = 0;
	tu_env t[2];
	tu_open(&t[0], TB_PATH_FAST, false);
	tu_open(&t[1], TB_PATH_REFERENCE, false);
	for (uint32_t seed = 1; seed <= 3000; seed++) {
		int p = seed % 5 == 0;
		failed += one_case(&t[p], p ? TB_PATH_REFERENCE : TB_PATH_FAST,
				   seed) != 0;
	}
	tu_close(&t[0]);
	tu_close(&t[1]);
	assert_int_equal(failed, 0);
}

/* Both paths give the same pixels and statistics for the same packets. */
static void test_paths_agree(void **state)
{
	(void)state;
	tu_env env[2];
	tu_open(&env[0], TB_PATH_FAST, false);
	tu_open(&env[1], TB_PATH_REFERENCE, false);
	for (uint32_t seed = 1; seed <= 200; seed++) {
		tb_stats st[2];
		uint64_t sum[2] = { 0, 0 };
		for (int p = 0; p < 2; p++) {
			uint32_t s = seed;
			tu_env t = env[p];
			if (seed == 1 || seed % 50 == 0)
				tu_pattern(&t, t.rgba, seed);
			tb_stats_reset(t.b);
			struct img src, mask;
			make_operand(&s, &src, false);
			make_operand(&s, &mask, true);
			if (src.bits)
				src.o.a0 = tb_data_append(&t.cb, src.bits,
					(size_t)src.stride * src.o.h);
			if (mask.bits)
				mask.o.a0 = tb_data_append(&t.cb, mask.bits,
					(size_t)mask.stride * mask.o.h);
			/* a QUAD source overlapping the destination (read
			 * first) or apart from it (read in place) */
			tb_cmp_image q = { .kind = TB_CMP_QUAD,
					   .fmt = rnd(&s) % 2,
					   .a0 = rnd(&s) % 2 ? 100 : 300,
					   .a1 = 90, .w = 70, .h = 60,
					   .repeat = rnd(&s) % 2,
					   .ox = (int32_t)(rnd(&s) % 20) - 5,
					   .oy = (int32_t)(rnd(&s) % 20) - 5 };
			tb_emit_reg(&t.cb, TB_REG_WINDOW_ID, 3);
			tb_emit_reg(&t.cb, TB_REG_CLIP_MODE, rnd(&s) % 2);
			tb_emit_composite(&t.cb, rnd(&s) % TB_RENDER_OP_COUNT,
					  110, 95, 64, 50, rnd(&s) % 2,
					  rnd(&s) % 2 ? &q : &src.o, &mask.o,
					  rnd(&s) % 2);
			tu_run(&t);
			tb_stats_get(t.b, &st[p]);
			/* the packet's neighbourhood (it writes 110..173,
			 * 95..144 and reads around it) */
			const uint32_t *d = tb_quadrant_data(t.b, t.rgba);
			for (int y = 80; y < 170; y++)
				for (int x = 90; x < 200; x++)
					sum[p] = sum[p] * 31 +
						 d[(size_t)y * TB_QUAD_W + x];
			free_img(&src);
			free_img(&mask);
			env[p] = t;
		}
		assert_true(sum[0] == sum[1]);
		assert_memory_equal(st[0].ipe_pixels, st[1].ipe_pixels,
				    sizeof(st[0].ipe_pixels));
		assert_memory_equal(st[0].ipe_cycles, st[1].ipe_cycles,
				    sizeof(st[0].ipe_cycles));
		assert_memory_equal(st[0].pce_runs, st[1].pce_runs,
				    sizeof(st[0].pce_runs));
		assert_true(st[0].dma_bytes_in == st[1].dma_bytes_in);
	}
	tu_close(&env[0]);
	tu_close(&env[1]);
}

static void expect_error(tu_env *t, enum tb_error err, const char *needle)
{
	tb_status st = tu_run_fail(t, err);
	if (!strstr(st.message, needle) || !strstr(st.message, "COMPOSITE"))
		fail_msg("message '%s' lacks '%s'", st.message, needle);
}

static void test_checks(void **state)
{
	(void)state;
	tu_env t;
	tu_open(&t, TB_PATH_FAST, false);
	tb_cmp_image solid = { .kind = TB_CMP_SOLID, .a0 = 0x80402010u };
	tb_cmp_image data = { .kind = TB_CMP_DATA, .fmt = TB_CFMT_A8, .w = 8,
			      .h = 8, .a1 = 8 };
	tb_emit_composite(&t.cb, TB_RENDER_SATURATE + 1, 0, 0, 4, 4,
			  TB_CFMT_A8R8G8B8, &solid, NULL, false);
	expect_error(&t, TB_ERR_PARAM, "unknown RENDER operator 14");
	tb_emit_composite(&t.cb, TB_RENDER_OVER, 1270, 0, 20, 4,
			  TB_CFMT_A8R8G8B8, &solid, NULL, false);
	expect_error(&t, TB_ERR_COORD, "beyond quadrant");
	tb_emit_composite(&t.cb, TB_RENDER_OVER, 0, 0, 4, 4, TB_CFMT_A8,
			  &solid, NULL, false);
	expect_error(&t, TB_ERR_PARAM, "destination format 2");
	tb_emit_composite(&t.cb, TB_RENDER_OVER, 0, 0, 4, 4,
			  TB_CFMT_A8R8G8B8, &solid, &data, false);
	expect_error(&t, TB_ERR_DATA_REF, "mask bytes");
	tb_emit_composite(&t.cb, TB_RENDER_OVER, 0, 0, 4, 4,
			  TB_CFMT_A8R8G8B8, &solid, NULL, true);
	expect_error(&t, TB_ERR_PARAM, "component alpha without a mask");
	tb_cmp_image q = { .kind = TB_CMP_QUAD, .fmt = TB_CFMT_A8, .w = 4,
			   .h = 4 };
	tb_emit_composite(&t.cb, TB_RENDER_OVER, 0, 0, 4, 4,
			  TB_CFMT_A8R8G8B8, &q, NULL, false);
	expect_error(&t, TB_ERR_PARAM, "source in pixel memory");
	q.fmt = TB_CFMT_A8R8G8B8;
	q.a0 = 1279;
	tb_emit_composite(&t.cb, TB_RENDER_OVER, 0, 0, 4, 4,
			  TB_CFMT_A8R8G8B8, &q, NULL, false);
	expect_error(&t, TB_ERR_COORD, "source 1279,0 4x4 beyond quadrant");
	data.a1 = 2;
	uint8_t buf[64] = { 0 };
	data.a0 = tb_data_append(&t.cb, buf, sizeof(buf));
	tb_emit_composite(&t.cb, TB_RENDER_OVER, 0, 0, 4, 4,
			  TB_CFMT_A8R8G8B8, &data, NULL, false);
	expect_error(&t, TB_ERR_PARAM, "stride 2 below");
	/* the board stays usable, and nothing was drawn by the refused ones */
	tb_emit_composite(&t.cb, TB_RENDER_SRC, 0, 0, 4, 4, TB_CFMT_A8R8G8B8,
			  &solid, NULL, false);
	tu_run(&t);
	assert_int_equal(tu_px(&t, t.rgba, 3, 3), 0x80402010u);
	assert_int_equal(tu_px(&t, t.rgba, 4, 4), 0);
	tb_stats st;
	tb_stats_get(t.b, &st);
	assert_int_equal(st.instructions[TB_OP_COMPOSITE], 1);
	assert_string_equal(tb_opcode_name(TB_OP_COMPOSITE), "COMPOSITE");
	tu_close(&t);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_against_pixman),
		cmocka_unit_test(test_paths_agree),
		cmocka_unit_test(test_checks),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}

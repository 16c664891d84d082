/*
 * The ISA 1 polygon's shaded, z-buffered pixels (§2.1, §3.3: the Table 1
 * state) eight at a time with the host's AVX2, when the host has it: what
 * the board's IPEs do side by side (§3.2: each of the twenty works on its
 * own pixels at once), the host does in the lanes of one vector. One call
 * draws all the runs of a packet (render_fast_poly.c finds them from the
 * edge functions), so the per-row work is a few products and broadcasts.
 * The same results as pl_span.c's scalar loops, word for word
 * (tests/unit/test_paths.c runs both; TITAN_SIMD=0 selects the scalar ones,
 * host_simd.c):
 *
 * - colours in 32-bit lanes: the caller has checked that each colour
 *   function lies in int32 at the box's corners, so at every pixel of the
 *   box, and clamping the 16.16 value to [0, 2^24) is clamping its
 *   integer part to [0, 255];
 * - depth in 64-bit lanes, clamped as depth32 does unless the caller found
 *   the function in [0, 2^48) at the corners;
 * - the pixel logic of a chunk of eight is pl_chunk_avx2.h's (read and
 *   written whole inside the plane, masked at its end).
 */
#include <stdint.h>
#include <string.h>

#include "board_priv.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include "pl_chunk_avx2.h"

enum zt { ZT_LESS, ZT_LEQUAL };

/* f.a x + f.b y + f.c in 64 bits (the caller's box check bounds it) */
static inline int64_t at(const tb_linfn *f, int x, int y)
{
	return f->a * x + f->b * y + f->c;
}

static inline AVX2 __m256i clamp24(__m256i v)
{
	return _mm256_min_epi32(_mm256_max_epi32(v, _mm256_setzero_si256()),
				_mm256_set1_epi32(0xffffff));
}

/* depth32 of four 64-bit lanes, in their low halves */
static inline AVX2 __m256i depth4(__m256i z, bool zclamp)
{
	if (zclamp) {
		const __m256i top = _mm256_set1_epi64x(0xffffffffffffll);
		z = _mm256_andnot_si256(
			_mm256_cmpgt_epi64(_mm256_setzero_si256(), z), z);
		z = _mm256_blendv_epi8(z, top, _mm256_cmpgt_epi64(z, top));
	}
	return _mm256_srli_epi64(z, TB_Z_FRAC);
}

static inline AVX2 void
poly8_body(const struct tb_pl *pl, const tb_linfn f[4],
	   const struct pl_run *runs, int nruns, bool zclamp,
	   unsigned *drawn, unsigned *written, bool clip, enum zt zt,
	   bool we_z)
{
	const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
	/* lane k's offset from the run's first pixel, and the step to the
	 * next chunk (32-bit sums are exact mod 2^32) */
	__m256i off[3], step[3];
	for (int c = 0; c < 3; c++) {
		off[c] = _mm256_mullo_epi32(lane,
					    _mm256_set1_epi32((int)f[c].a));
		step[c] = _mm256_set1_epi32((int)((uint32_t)f[c].a * 8u));
	}
	/* depth: the even pixels in one vector, the odd in the other, so
	 * that the halves interleave back into pixel order */
	uint64_t za = (uint64_t)f[3].a;
	const __m256i zoff_e = _mm256_setr_epi64x(0, (long long)(2 * za),
						  (long long)(4 * za),
						  (long long)(6 * za));
	const __m256i zoff_o = _mm256_add_epi64(
		zoff_e, _mm256_set1_epi64x((long long)za));
	const __m256i zstep = _mm256_set1_epi64x((long long)(8 * za));
	const __m256i rmask = _mm256_set1_epi32(0xff0000);
	const __m256i gmask = _mm256_set1_epi32(0xff00);
	const size_t plane = (size_t)TB_QUAD_W * TB_QUAD_H;
	uint64_t acc[TB_IPE_ROWS] = { 0 }, dacc[TB_IPE_ROWS] = { 0 };
	unsigned chunks = 0;
	for (int i = 0; i < nruns; i++) {
		int y = runs[i].y, x0 = runs[i].x0, n = runs[i].n;
		size_t base = (size_t)y * TB_QUAD_W + (size_t)x0;
		uint32_t *dp = pl->dst + base, *zp = pl->z + base;
		const uint8_t *tp = pl->dtag + base;
		__m256i r = _mm256_add_epi32(
			_mm256_set1_epi32((int)at(&f[0], x0, y)), off[0]);
		__m256i g = _mm256_add_epi32(
			_mm256_set1_epi32((int)at(&f[1], x0, y)), off[1]);
		__m256i b = _mm256_add_epi32(
			_mm256_set1_epi32((int)at(&f[2], x0, y)), off[2]);
		__m256i z0 = _mm256_set1_epi64x((long long)at(&f[3], x0, y));
		__m256i ze = _mm256_add_epi64(z0, zoff_e);
		__m256i zo = _mm256_add_epi64(z0, zoff_o);
		int c = x0 % TB_IPE_COLS;
		uint64_t *a = &acc[y & 3], *da = &dacc[y & 3];
		size_t room = plane - base;
		for (int k = 0; k < n; k += 8) {
			__m256i valid = _mm256_cmpgt_epi32(
				_mm256_set1_epi32(n - k), lane);
			__m256i sv = _mm256_or_si256(
				_mm256_or_si256(
					_mm256_and_si256(clamp24(r), rmask),
					_mm256_and_si256(
						_mm256_srli_epi32(clamp24(g), 8),
						gmask)),
				_mm256_srli_epi32(clamp24(b), 16));
			__m256i zv = _mm256_blend_epi32(
				depth4(ze, zclamp),
				_mm256_slli_epi64(depth4(zo, zclamp), 32), 0xaa);
			unsigned m = pl_chunk8(pl, dp + k, zp + k, tp + k,
					       room - (size_t)k, valid, valid,
					       sv, zv, clip, zt == ZT_LEQUAL,
					       we_z);
			*a += host_col_bits[c][m];
			/* every pixel of a run is drawn (the run is the
			 * drawable part of its row) */
			*da += host_col_bits[c][_mm256_movemask_ps(
				_mm256_castsi256_ps(valid))];
			c = pl_chunk8_next_col(c);
			if (++chunks == HOST_COL_CHUNKS_MAX) {
				host_col_flush(acc, written);
				host_col_flush(dacc, drawn);
				chunks = 0;
			}
			r = _mm256_add_epi32(r, step[0]);
			g = _mm256_add_epi32(g, step[1]);
			b = _mm256_add_epi32(b, step[2]);
			ze = _mm256_add_epi64(ze, zstep);
			zo = _mm256_add_epi64(zo, zstep);
		}
	}
	host_col_flush(acc, written);
	host_col_flush(dacc, drawn);
}

#define POLY8_FN(name, clip, zt, we_z, zclamp)                               \
	static AVX2 void name(const struct tb_pl *pl, const tb_linfn f[4],   \
			      const struct pl_run *runs, int nruns,          \
			      unsigned *drawn, unsigned *written)            \
	{                                                                    \
		poly8_body(pl, f, runs, nruns, zclamp, drawn, written, clip, \
			   zt, we_z);                                        \
	}
#define POLY8_Z(c, zt, zn)                                                   \
	POLY8_FN(poly8_##c##_##zn##_w0_c0, c, zt, false, false)              \
	POLY8_FN(poly8_##c##_##zn##_w1_c0, c, zt, true, false)               \
	POLY8_FN(poly8_##c##_##zn##_w0_c1, c, zt, false, true)               \
	POLY8_FN(poly8_##c##_##zn##_w1_c1, c, zt, true, true)
POLY8_Z(0, ZT_LESS, less)
POLY8_Z(1, ZT_LESS, less)
POLY8_Z(0, ZT_LEQUAL, lequal)
POLY8_Z(1, ZT_LEQUAL, lequal)

/* [clip][LEQUAL][we_z][zclamp] */
static const pl_poly_lin_fn poly8[2][2][2][2] = {
	{ { { poly8_0_less_w0_c0, poly8_0_less_w0_c1 },
	    { poly8_0_less_w1_c0, poly8_0_less_w1_c1 } },
	  { { poly8_0_lequal_w0_c0, poly8_0_lequal_w0_c1 },
	    { poly8_0_lequal_w1_c0, poly8_0_lequal_w1_c1 } } },
	{ { { poly8_1_less_w0_c0, poly8_1_less_w0_c1 },
	    { poly8_1_less_w1_c0, poly8_1_less_w1_c1 } },
	  { { poly8_1_lequal_w0_c0, poly8_1_lequal_w0_c1 },
	    { poly8_1_lequal_w1_c0, poly8_1_lequal_w1_c1 } } },
};

pl_poly_lin_fn pl_poly_lin_simd(const struct tb_pl *pl, bool zclamp)
{
	if (!host_avx2())
		return NULL;
	return poly8[pl->clip_dst][pl->zfunc != TB_Z_LESS][pl->we_z][zclamp];
}

#else /* not x86-64 with GCC or Clang: the scalar loops */

pl_poly_lin_fn pl_poly_lin_simd(const struct tb_pl *pl, bool zclamp)
{
	(void)pl;
	(void)zclamp;
	return NULL;
}

#endif

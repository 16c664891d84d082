/*
 * The fast path's SPHERE (§4.3) eight pixels at a time with the host's
 * AVX2 (host_simd.c), under the visibility-tested states of the Table 1
 * sphere row: the in/out test h^2 = s - k Q from the x^2 + y^2 quadrant,
 * the square-root and shading tables read by gathers, depth and colour as
 * sphere_shade (ipe_sphere.c) computes them, then the pixel logic of
 * pl_span.c's z-tested loops on the inside pixels, all without leaving
 * the registers (the scalar path made colour and depth arrays for a span
 * call per run). The same words and statistics as render_fast_sphere.c's
 * rows (tests/unit/test_paths.c; TITAN_SIMD=0 selects those):
 *
 * - the 64-bit values (s, zc, N.L, N.H and their sums) in two vectors of
 *   four lanes, the even pixels in one and the odd in the other, so that
 *   their low halves interleave back into pixel order;
 * - k Q as the scalar code's unsigned 64-bit product, wrapping alike:
 *   k < 2^41 (the decoder's bound) is split into 32-bit halves;
 * - table indices are clamped before the gathers for every lane, so a
 *   lane outside the sphere or the run never reads outside a table;
 * - the pixel logic of a chunk is pl_chunk_avx2.h's, as pl_span_avx2.c's.
 */
#include <stdint.h>
#include <string.h>

#include "board_priv.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include "pl_chunk_avx2.h"

enum shade8 { SH_FLAT, SH_DIFFUSE, SH_SPECULAR };

/* f at (x0 + lane offsets, y) for the even and the odd lanes */
static inline AVX2 void lanes64(const tb_linfn *f, int x0, int y,
				__m256i *even, __m256i *odd)
{
	int64_t v = f->a * x0 + f->b * y + f->c, a = f->a;
	*even = _mm256_setr_epi64x(v, v + 2 * a, v + 4 * a, v + 6 * a);
	*odd = _mm256_setr_epi64x(v + a, v + 3 * a, v + 5 * a, v + 7 * a);
}

/* The low halves of the even and odd 64-bit lanes, in pixel order. */
static inline AVX2 __m256i pack_lo(__m256i even, __m256i odd)
{
	return _mm256_blend_epi32(even, _mm256_slli_epi64(odd, 32), 0xaa);
}

/* The 32-bit elements 0, 2, 4, 6 and 1, 3, 5, 7 of v, zero-extended. */
static inline AVX2 void split32(__m256i v, __m256i *even, __m256i *odd)
{
	*even = _mm256_and_si256(v, _mm256_set1_epi64x(0xffffffffll));
	*odd = _mm256_srli_epi64(v, 32);
}

/* k q mod 2^64 of four lanes, k = khi 2^32 + klo (the scalar code's
 * unsigned 64-bit product) */
static inline AVX2 __m256i kq(__m256i q, __m256i klo, __m256i khi)
{
	return _mm256_add_epi64(
		_mm256_mul_epu32(q, klo),
		_mm256_slli_epi64(_mm256_mul_epu32(q, khi), 32));
}

/* min(v, 4095) for v >= 0 (in 64-bit lanes) */
static inline AVX2 __m256i min4095(__m256i v)
{
	const __m256i top = _mm256_set1_epi64x(4095);
	return _mm256_blendv_epi8(v, top, _mm256_cmpgt_epi64(v, top));
}

/* A 64-wide table's words at entries i (< 4096): (i / 64, i mod 64). */
static inline AVX2 __m256i tab64x8(const uint32_t *base, __m256i i)
{
	__m256i row = _mm256_srli_epi32(i, 6);
	__m256i at = _mm256_add_epi32(
		_mm256_add_epi32(_mm256_slli_epi32(row, 10),
				 _mm256_slli_epi32(row, 8)), /* * 1280 */
		_mm256_and_si256(i, _mm256_set1_epi32(63)));
	return _mm256_i32gather_epi32((const int *)base, at, 4);
}

/* A shading table's index: clamp4095(asr16(t)), t = n + m nz (64-bit),
 * for the even or odd lanes; asr16 of a negative t is negative, 0. */
static inline AVX2 __m256i shade_index(__m256i n, __m256i m, __m256i nz)
{
	__m256i t = _mm256_add_epi64(n, _mm256_mul_epi32(nz, m));
	__m256i neg = _mm256_cmpgt_epi64(_mm256_setzero_si256(), t);
	return _mm256_andnot_si256(neg, min4095(_mm256_srli_epi64(t, 16)));
}

/* interp_depth(zc - nz zr) of four lanes: 0 below 0, all ones from
 * 2^48, else >> 16 */
static inline AVX2 __m256i depth4(__m256i zc, __m256i nz, __m256i zr)
{
	__m256i v = _mm256_sub_epi64(zc, _mm256_mul_epu32(nz, zr));
	const __m256i top = _mm256_set1_epi64x(0xffffffffffffll);
	v = _mm256_andnot_si256(_mm256_cmpgt_epi64(_mm256_setzero_si256(), v),
				v);
	v = _mm256_blendv_epi8(v, top, _mm256_cmpgt_epi64(v, top));
	return _mm256_srli_epi64(v, 16);
}

static inline AVX2 __m256i channel(__m256i id, __m256i hl, uint32_t c)
{
	__m256i v = _mm256_add_epi32(
		_mm256_srli_epi32(_mm256_mullo_epi32(id, _mm256_set1_epi32(
							     (int)c)), 16),
		hl);
	return _mm256_min_epu32(v, _mm256_set1_epi32(255));
}

/* A shading table's 16-bit entries at shade_index of the even and odd
 * lanes. */
static inline AVX2 __m256i table_at8(const uint32_t *base, __m256i ne,
				     __m256i no, __m256i m, __m256i nze,
				     __m256i nzo)
{
	__m256i i = pack_lo(shade_index(ne, m, nze), shade_index(no, m, nzo));
	return _mm256_and_si256(tab64x8(base, i), _mm256_set1_epi32(0xffff));
}

/* sphere_shade's colour: each channel of c scaled by I_d, plus the
 * highlight, at most 255 */
static inline AVX2 __m256i shaded_colour(__m256i id, __m256i hl, uint32_t c)
{
	__m256i r = channel(id, hl, c >> 16 & 0xff);
	__m256i g = channel(id, hl, c >> 8 & 0xff);
	__m256i b = channel(id, hl, c & 0xff);
	return _mm256_or_si256(_mm256_or_si256(_mm256_slli_epi32(r, 16),
					       _mm256_slli_epi32(g, 8)),
			       b);
}

static inline AVX2 void sphere8_body(struct tb_exec *e, struct pce_acc *acc,
				     enum shade8 sh)
{
	const struct tb_instr *in = e->in;
	const struct tb_pl *pl = &e->pl;
	const tb_rect *bb = &in->u.sphere.bbox;
	const uint32_t *xy = e->tab[0].base, *sq = e->tab[1].base;
	const uint32_t *dif = e->tab[2].base, *spe = e->tab[3].base;
	uint64_t k = in->u.sphere.k;
	const __m256i klo = _mm256_set1_epi64x((long long)(k & 0xffffffffu));
	const __m256i khi = _mm256_set1_epi64x((long long)(k >> 32));
	const __m256i zr = _mm256_set1_epi64x(in->u.sphere.zr);
	const __m256i nlz = _mm256_set1_epi64x(in->u.sphere.nlz);
	const __m256i nhz = _mm256_set1_epi64x(in->u.sphere.nhz);
	const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
	const __m256i ffff = _mm256_set1_epi32(0xffff);
	uint32_t c = in->u.sphere.colour;
	const __m256i flat = _mm256_set1_epi32((int)c);
	bool lequal = pl->zfunc != TB_Z_LESS, clip = pl->clip_dst;
	bool we_z = pl->we_z;
	const size_t plane = (size_t)TB_QUAD_W * TB_QUAD_H;
	uint64_t drawn[TB_IPE_ROWS] = { 0 }, written[TB_IPE_ROWS] = { 0 };
	unsigned chunks = 0;
	int64_t sa8 = in->u.sphere.s.a * 8, za8 = in->u.sphere.zc.a * 8;
	int64_t la8 = in->u.sphere.nl.a * 8, ha8 = in->u.sphere.nh.a * 8;
	for (int y = bb->y; y < bb->y + bb->h; y++) {
		int x0 = bb->x, n = bb->w;
		size_t base = (size_t)y * TB_QUAD_W + (size_t)x0;
		size_t room = plane - base;
		uint32_t *dp = pl->dst + base, *zp = pl->z + base;
		const uint8_t *tp = pl->dtag + base;
		const uint32_t *qp = xy + base;
		__m256i se, so, ze, zo, le, lo, he, ho;
		lanes64(&in->u.sphere.s, x0, y, &se, &so);
		lanes64(&in->u.sphere.zc, x0, y, &ze, &zo);
		if (sh != SH_FLAT)
			lanes64(&in->u.sphere.nl, x0, y, &le, &lo);
		if (sh == SH_SPECULAR)
			lanes64(&in->u.sphere.nh, x0, y, &he, &ho);
		int col = x0 % TB_IPE_COLS;
		for (int kx = 0; kx < n; kx += 8) {
			__m256i valid = _mm256_cmpgt_epi32(
				_mm256_set1_epi32(n - kx), lane);
			bool whole = (size_t)kx + 8 <= room;
			__m256i q = whole
				? _mm256_loadu_si256((const __m256i *)(qp + kx))
				: _mm256_maskload_epi32((const int *)(qp + kx),
							valid);
			__m256i qe, qo;
			split32(q, &qe, &qo);
			/* h^2 = s - (k Q mod 2^64 >> 16) */
			__m256i he2 = _mm256_sub_epi64(
				se, _mm256_srli_epi64(kq(qe, klo, khi), 16));
			__m256i ho2 = _mm256_sub_epi64(
				so, _mm256_srli_epi64(kq(qo, klo, khi), 16));
			__m256i m1 = _mm256_set1_epi64x(-1);
			__m256i inside = pack_lo(_mm256_cmpgt_epi64(he2, m1),
						 _mm256_cmpgt_epi64(ho2, m1));
			inside = _mm256_and_si256(inside, valid);
			unsigned im = (unsigned)_mm256_movemask_ps(
				_mm256_castsi256_ps(inside));
			if (im != 0) {
			/* N_z from the square root at min(h^2 >> 12, 4095)
			 * (a lane outside has a huge index, clamped) */
			__m256i nz = _mm256_and_si256(
				tab64x8(sq, pack_lo(
					min4095(_mm256_srli_epi64(he2, 12)),
					min4095(_mm256_srli_epi64(ho2, 12)))),
				ffff);
			__m256i nze, nzo;
			split32(nz, &nze, &nzo);
			__m256i zv = pack_lo(depth4(ze, nze, zr),
					     depth4(zo, nzo, zr));
			__m256i sv = flat;
			if (sh != SH_FLAT) {
				__m256i id = table_at8(dif, le, lo, nlz, nze,
						       nzo);
				/* 255 I_s >> 16, the highlight */
				__m256i hl = _mm256_setzero_si256();
				if (sh == SH_SPECULAR)
					hl = _mm256_srli_epi32(
						_mm256_mullo_epi32(
							table_at8(spe, he, ho,
								  nhz, nze,
								  nzo),
							_mm256_set1_epi32(255)),
						16);
				sv = shaded_colour(id, hl, c);
			}
			unsigned wm = pl_chunk8(pl, dp + kx, zp + kx, tp + kx,
						room - (size_t)kx, valid,
						inside, sv, zv, clip, lequal,
						we_z);
			drawn[y & 3] += host_col_bits[col][im];
			written[y & 3] += host_col_bits[col][wm];
			if (++chunks == HOST_COL_CHUNKS_MAX) {
				host_col_flush(drawn, acc->drawn);
				host_col_flush(written, acc->written);
				chunks = 0;
			}
			}
			col = pl_chunk8_next_col(col);
			const __m256i s8 = _mm256_set1_epi64x(sa8);
			se = _mm256_add_epi64(se, s8);
			so = _mm256_add_epi64(so, s8);
			const __m256i z8 = _mm256_set1_epi64x(za8);
			ze = _mm256_add_epi64(ze, z8);
			zo = _mm256_add_epi64(zo, z8);
			if (sh != SH_FLAT) {
				const __m256i l8 = _mm256_set1_epi64x(la8);
				le = _mm256_add_epi64(le, l8);
				lo = _mm256_add_epi64(lo, l8);
			}
			if (sh == SH_SPECULAR) {
				const __m256i h8 = _mm256_set1_epi64x(ha8);
				he = _mm256_add_epi64(he, h8);
				ho = _mm256_add_epi64(ho, h8);
			}
		}
	}
	host_col_flush(drawn, acc->drawn);
	host_col_flush(written, acc->written);
}

static AVX2 void sphere8_flat(struct tb_exec *e, struct pce_acc *acc)
{
	sphere8_body(e, acc, SH_FLAT);
}

static AVX2 void sphere8_diffuse(struct tb_exec *e, struct pce_acc *acc)
{
	sphere8_body(e, acc, SH_DIFFUSE);
}

static AVX2 void sphere8_specular(struct tb_exec *e, struct pce_acc *acc)
{
	sphere8_body(e, acc, SH_SPECULAR);
}

fast_sphere_fn fast_sphere_simd(const struct tb_exec *e)
{
	const struct tb_instr *in = e->in;
	if (!host_avx2() || !pl_span_lin_choose(&e->pl))
		return NULL; /* the z-tested states of pl_span.c's loops */
	/* the x^2 + y^2 footprint as wide as the quadrant, from its
	 * origin, and the 64-wide square-root and shading tables */
	if (!e->tab[0].base || e->tab[0].w != TB_QUAD_W || !e->tab[1].base)
		return NULL;
	for (int t = 1; t <= 3; t++)
		if (e->tab[t].base && e->tab[t].w != 64)
			return NULL;
	bool shaded = (in->flags & TB_SPHERE_SHADED) != 0;
	bool spec = shaded && (in->flags & TB_SPHERE_SPECULAR);
	if (!shaded)
		return sphere8_flat;
	if (!e->tab[2].base || (spec && !e->tab[3].base))
		return NULL;
	return spec ? sphere8_specular : sphere8_diffuse;
}

#else /* not x86-64 with GCC or Clang: render_fast_sphere.c's rows */

fast_sphere_fn fast_sphere_simd(const struct tb_exec *e)
{
	(void)e;
	return NULL;
}

#endif

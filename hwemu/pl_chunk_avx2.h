/*
 * The pixel logic of pl_span.c's z-tested loops (§3.3: GXcopy under a full
 * plane mask, the clip mask against the window Id or not, LESS or LEQUAL,
 * z written or not) on a chunk of eight pixels in the host's AVX2 lanes,
 * shared by the vector loops (pl_span_avx2.c, render_fast_sphere_avx2.c).
 * A chunk is read and written whole while it lies inside the plane: lanes
 * that are not drawn are written back with the value just read (the
 * engine owns pixel memory while it runs, engine_thread.c); at the plane's
 * end the loads and stores are masked to the valid lanes.
 */
#ifndef HWEMU_PL_CHUNK_AVX2_H
#define HWEMU_PL_CHUNK_AVX2_H

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#include <string.h>

#include "board_priv.h"

#define AVX2 __attribute__((target("avx2")))

/* The chunk at dp, zp, tp: colour sv and depth zv where cand (valid, and
 * drawn by the instruction) passes the tests; room is the words left in
 * the plane from dp, valid the lanes of the run. Returns the written
 * lanes as a bit mask. */
static inline AVX2 __attribute__((always_inline)) unsigned
pl_chunk8(const struct tb_pl *pl, uint32_t *dp, uint32_t *zp,
	  const uint8_t *tp, size_t room, __m256i valid, __m256i cand,
	  __m256i sv, __m256i zv, bool clip, bool lequal, bool we_z)
{
	bool whole = room >= 8;
	__m256i d, zold, ok = cand;
	uint64_t t8 = 0;
	if (whole) {
		d = _mm256_loadu_si256((const __m256i *)dp);
		zold = _mm256_loadu_si256((const __m256i *)zp);
		if (clip)
			memcpy(&t8, tp, 8);
	} else {
		d = _mm256_maskload_epi32((const int *)dp, valid);
		zold = _mm256_maskload_epi32((const int *)zp, valid);
		for (size_t j = 0; clip && j < room; j++)
			t8 |= (uint64_t)tp[j] << (8 * j);
	}
	if (clip)
		ok = _mm256_and_si256(
			ok, _mm256_cmpeq_epi32(
				    _mm256_cvtepu8_epi32(
					    _mm_cvtsi64_si128((long long)t8)),
				    _mm256_set1_epi32(pl->wid)));
	/* unsigned compares: zv <= zold is max(zv, zold) == zold; zv < zold
	 * is not zold <= zv */
	__m256i mx = _mm256_max_epu32(zv, zold);
	ok = lequal ? _mm256_and_si256(ok, _mm256_cmpeq_epi32(mx, zold))
		    : _mm256_andnot_si256(_mm256_cmpeq_epi32(mx, zv), ok);
	__m256i dn = _mm256_blendv_epi8(d, sv, ok);
	__m256i zn = _mm256_blendv_epi8(zold, zv, ok);
	if (whole) {
		_mm256_storeu_si256((__m256i *)dp, dn);
		if (we_z)
			_mm256_storeu_si256((__m256i *)zp, zn);
	} else {
		_mm256_maskstore_epi32((int *)dp, valid, dn);
		if (we_z)
			_mm256_maskstore_epi32((int *)zp, valid, zn);
	}
	return (unsigned)_mm256_movemask_ps(_mm256_castsi256_ps(ok));
}

/* The next chunk's first IPE column, eight pixels on. */
static inline int pl_chunk8_next_col(int c)
{
	c += 8 % TB_IPE_COLS;
	return c >= TB_IPE_COLS ? c - TB_IPE_COLS : c;
}

#endif
#endif

/*
 * Pixel logic (§3.3) over a run of one scan line, specialised for the
 * register states the Table 1 workloads and the X server run under: GXcopy
 * under a full plane mask into the data plane, with or without the clip
 * mask against the window Id, with or without the visibility test LESS or
 * LEQUAL, with or without z writes. Each combination is its own loop with
 * the tests fixed at compile time, chosen once per packet (pl_span_choose)
 * instead of re-deciding every register flag per pixel as pl_pixel does.
 * Exactly pl_pixel's result for those states (tests/unit/test_paths.c
 * compares the paths); any other state gets NULL and goes through pl_pixel.
 * The written pixels are counted per IPE column as the run goes.
 */
#include <stdint.h>
#include <string.h>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "board_priv.h"

enum zt { ZT_NONE, ZT_LESS, ZT_LEQUAL };

/* spread[v]: the five bits of v as five 6-bit counters */
static const uint32_t spread[32] = {
#define S(v) (((v) & 1) | ((v) >> 1 & 1) << 6 | ((v) >> 2 & 1) << 12 | \
	      ((v) >> 3 & 1) << 18 | ((v) >> 4 & 1) << 24)
#define S4(v) S(v), S(v + 1), S(v + 2), S(v + 3)
	S4(0), S4(4), S4(8), S4(12), S4(16), S4(20), S4(24), S4(28)
#undef S4
#undef S
};

/* cnt + rot[col + i]: the counter of the IPE column i pixels after
 * column col */
static const uint8_t rot[2 * TB_IPE_COLS - 1] = { 0, 1, 2, 3, 4, 0, 1, 2, 3 };

/* Adds to cnt[] the set bits k of wr by the IPE column of pixel k,
 * (col + k) mod 5: five bits at a time into packed counters (at most 13
 * groups of five in 64 bits, so a 6-bit counter cannot overflow). */
static inline void count_cols(uint64_t wr, int col, unsigned cnt[TB_IPE_COLS])
{
	uint32_t acc = 0;
	for (; wr; wr >>= 5)
		acc += spread[wr & 31];
	const uint8_t *r = rot + col;
	cnt[r[0]] += acc & 63;
	cnt[r[1]] += acc >> 6 & 63;
	cnt[r[2]] += acc >> 12 & 63;
	cnt[r[3]] += acc >> 18 & 63;
	cnt[r[4]] += acc >> 24 & 63;
}


/* One pixel under the visibility test, branch-free: the depth test of
 * random geometry is a coin toss the host's branch predictor loses; the
 * words are rewritten with their own value where the test fails (the
 * same memory afterwards). */
static inline __attribute__((always_inline)) bool
pixel_z(uint32_t *dp, const uint8_t *tp, uint32_t *zp, uint8_t wid,
	uint32_t sv, uint32_t zv, bool clip, enum zt zt, bool we_z)
{
	uint32_t d = *dp, zo = *zp;
	bool ok = true;
	if (clip)
		ok = *tp == wid;
	if (zt == ZT_LESS)
		ok = ok & (zv < zo);
	else if (zt == ZT_LEQUAL)
		ok = ok & (zv <= zo);
	/* a mask, not ?: (which GCC compiled as a branch around the
	 * source's computation) */
	uint32_t m = -(uint32_t)ok;
	*dp = (sv & m) | (d & ~m);
	if (we_z)
		*zp = (zv & m) | (zo & ~m);
	return ok;
}

/* Whether the m (<= 64) tags from tp are all wid, eight at a time. */
static inline bool all_inside(const uint8_t *tp, int m, uint8_t wid)
{
	uint64_t wid8 = wid * 0x0101010101010101ull;
	int k = 0;
	for (; k + 8 <= m; k += 8) {
		uint64_t t8;
		memcpy(&t8, tp + k, 8);
		if (t8 != wid8)
			return false;
	}
	for (; k < m; k++)
		if (tp[k] != wid)
			return false;
	return true;
}

/* 64 words of one value: streamed past the cache when aligned (a clear
 * of a whole quadrant writes 10 MB that nothing reads soon; streaming
 * saves the cache reading each line before overwriting it). */
static inline void fill64(uint32_t *p, uint32_t v)
{
#ifdef __SSE2__
	if (((uintptr_t)p & 15) == 0) {
		__m128i x = _mm_set1_epi32((int)v);
		for (int k = 0; k < 64; k += 4)
			_mm_stream_si128((__m128i *)(p + k), x);
		return;
	}
#endif
	for (int k = 0; k < 64; k++)
		p[k] = v;
}

static inline __attribute__((always_inline)) void
span_body(const struct tb_pl *pl, size_t base, int col, int n,
	  const uint32_t *s, uint32_t sconst, const uint32_t *z,
	  unsigned cnt[TB_IPE_COLS], bool clip, enum zt zt, bool we_z,
	  bool s_arr, bool z_arr)
{
	uint32_t *dp = pl->dst + base;
	const uint8_t *tp = pl->dtag + base;
	uint32_t *zp = pl->z ? pl->z + base : NULL;
	uint8_t wid = pl->wid;
	uint32_t zc = pl->zconst;
	bool streamed = false;
	/* the written pixels as a bit mask, 64 at a time, counted per
	 * column from the mask: a counter per pixel in memory made a
	 * store-forwarding chain */
	for (int k0 = 0; k0 < n; k0 += 64) {
		int m = n - k0 < 64 ? n - k0 : 64;
		uint64_t wr = 0;
		if (zt == ZT_NONE && clip && all_inside(tp + k0, m, wid)) {
			/* a chunk wholly inside the window (the usual case
			 * for a clear or a copy, and for a short row of one):
			 * the stores alone, a whole chunk's fill streamed past
			 * the cache */
			if (!s_arr && m == 64) {
				streamed = true;
				fill64(dp + k0, sconst);
			} else if (!s_arr) {
				pl_fill_words(dp + k0, (size_t)m, sconst);
			} else {
				memmove(dp + k0, s + k0,
					(size_t)m * sizeof(*dp));
			}
			if (we_z && !z_arr && m == 64) {
				streamed = true;
				fill64(zp + k0, zc);
			} else if (we_z && !z_arr) {
				pl_fill_words(zp + k0, (size_t)m, zc);
			} else if (we_z) {
				memcpy(zp + k0, z + k0, (size_t)m * sizeof(*zp));
			}
			unsigned cx[TB_IPE_COLS];
			scan_counts_cols(col + k0, m, cx); /* all written */
			for (int i = 0; i < TB_IPE_COLS; i++)
				cnt[i] += cx[i];
			continue;
		}
		for (int k = k0; k < k0 + m; k++) {
			uint32_t zv = z_arr ? z[k] : zc;
			if (zt == ZT_NONE) {
				/* the clip test alone is predictable (a
				 * window's pixels run together): plain
				 * stores, no reads of what they replace */
				if (!clip || tp[k] == wid) {
					dp[k] = s_arr ? s[k] : sconst;
					if (we_z)
						zp[k] = zv;
					wr |= (uint64_t)1 << (k - k0);
				}
				continue;
			}
			bool ok = pixel_z(dp + k, tp + k, zp + k, wid,
					  s_arr ? s[k] : sconst, zv, clip, zt,
					  we_z);
			wr |= (uint64_t)ok << (k - k0);
		}
		count_cols(wr, (col + k0) % TB_IPE_COLS, cnt);
	}
#ifdef __SSE2__
	if (streamed)
		_mm_sfence(); /* streamed stores ordered before what follows */
#else
	(void)streamed;
#endif
}

#define SPAN_FN(name, clip, zt, we_z, s_arr, z_arr)                         \
	static void name(const struct tb_pl *pl, size_t base, int col, int n, \
			 const uint32_t *s, uint32_t sconst,                 \
			 const uint32_t *z, unsigned cnt[TB_IPE_COLS])       \
	{                                                                    \
		span_body(pl, base, col, n, s, sconst, z, cnt, clip, zt,     \
			  we_z, s_arr, z_arr);                               \
	}

/* the visibility-tested ones: polygons, lines and spheres give a depth
 * per pixel */
#define SPAN_Z(c, zt, zn)                                                    \
	SPAN_FN(span_##c##_##zn##_w0_s1, c, zt, false, true, true)           \
	SPAN_FN(span_##c##_##zn##_w1_s1, c, zt, true, true, true)            \
	SPAN_FN(span_##c##_##zn##_w0_s0, c, zt, false, false, true)          \
	SPAN_FN(span_##c##_##zn##_w1_s0, c, zt, true, false, true)
SPAN_Z(0, ZT_LESS, less)
SPAN_Z(1, ZT_LESS, less)
SPAN_Z(0, ZT_LEQUAL, lequal)
SPAN_Z(1, ZT_LEQUAL, lequal)
/* the clip mask alone: fills and clears (z from zconst or an array),
 * copies under the clip mask */
SPAN_FN(span_clip_w0_s1, true, ZT_NONE, false, true, false)
SPAN_FN(span_clip_w0_s0, true, ZT_NONE, false, false, false)
SPAN_FN(span_clip_w1_s1_z1, true, ZT_NONE, true, true, true)
SPAN_FN(span_clip_w1_s0_z1, true, ZT_NONE, true, false, true)
SPAN_FN(span_clip_w1_s1_z0, true, ZT_NONE, true, true, false)
SPAN_FN(span_clip_w1_s0_z0, true, ZT_NONE, true, false, false)

/* [clip][zt - 1][we_z][s_arr] */
static const pl_span_fn span_z[2][2][2][2] = {
	{ { { span_0_less_w0_s0, span_0_less_w0_s1 },
	    { span_0_less_w1_s0, span_0_less_w1_s1 } },
	  { { span_0_lequal_w0_s0, span_0_lequal_w0_s1 },
	    { span_0_lequal_w1_s0, span_0_lequal_w1_s1 } } },
	{ { { span_1_less_w0_s0, span_1_less_w0_s1 },
	    { span_1_less_w1_s0, span_1_less_w1_s1 } },
	  { { span_1_lequal_w0_s0, span_1_lequal_w0_s1 },
	    { span_1_lequal_w1_s0, span_1_lequal_w1_s1 } } },
};

pl_span_fn pl_span_choose(const struct tb_pl *pl, bool s_arr, bool z_arr)
{
	/* the states whose pixel logic is a tag compare, a depth compare
	 * and plain stores of the data (and z) word */
	if (pl->clip_src || pl->pass || pl->over || !pl->we_data ||
	    pl->we_tag || pl->rop != TB_ROP_COPY || pl->pm != 0xffffffffu)
		return NULL;
	if (pl->ztest) {
		if (!z_arr ||
		    (pl->zfunc != TB_Z_LESS && pl->zfunc != TB_Z_LEQUAL))
			return NULL;
		int zi = pl->zfunc == TB_Z_LESS ? 0 : 1;
		return span_z[pl->clip_dst][zi][pl->we_z][s_arr];
	}
	if (!pl->clip_dst)
		return NULL; /* no per-pixel test: pl_row's store loops */
	if (!pl->we_z)
		return s_arr ? span_clip_w0_s1 : span_clip_w0_s0;
	if (z_arr)
		return s_arr ? span_clip_w1_s1_z1 : span_clip_w1_s0_z1;
	return s_arr ? span_clip_w1_s1_z0 : span_clip_w1_s0_z0;
}

/* Scattered pixels: the span loops' pixel logic, one pixel at a time. */
static inline __attribute__((always_inline)) void
scatter_body(const struct tb_pl *pl, const uint32_t *idx, const uint8_t *ipe,
	     int n, const uint32_t *s, const uint32_t *z,
	     unsigned written[TB_NUM_IPES], bool clip, enum zt zt, bool we_z)
{
	uint32_t *dst = pl->dst, *zpl = pl->z;
	const uint8_t *tags = pl->dtag;
	uint8_t wid = pl->wid;
	for (int k = 0; k < n; k++) {
		uint32_t i = idx[k];
		bool ok;
		if (zt == ZT_NONE) {
			ok = !clip || tags[i] == wid;
			if (ok) {
				dst[i] = s[k];
				if (we_z)
					zpl[i] = z[k];
			}
		} else {
			ok = pixel_z(dst + i, tags + i, zpl + i, wid, s[k], z[k],
				     clip, zt, we_z);
		}
		written[ipe[k]] += ok;
	}
}

#define SCATTER_FN(name, clip, zt, we_z)                                     \
	static void name(const struct tb_pl *pl, const uint32_t *idx,        \
			 const uint8_t *ipe, int n, const uint32_t *s,       \
			 const uint32_t *z, unsigned written[TB_NUM_IPES])   \
	{                                                                    \
		scatter_body(pl, idx, ipe, n, s, z, written, clip, zt, we_z); \
	}
SCATTER_FN(scatter_0_less_w0, false, ZT_LESS, false)
SCATTER_FN(scatter_0_less_w1, false, ZT_LESS, true)
SCATTER_FN(scatter_1_less_w0, true, ZT_LESS, false)
SCATTER_FN(scatter_1_less_w1, true, ZT_LESS, true)
SCATTER_FN(scatter_0_lequal_w0, false, ZT_LEQUAL, false)
SCATTER_FN(scatter_0_lequal_w1, false, ZT_LEQUAL, true)
SCATTER_FN(scatter_1_lequal_w0, true, ZT_LEQUAL, false)
SCATTER_FN(scatter_1_lequal_w1, true, ZT_LEQUAL, true)
SCATTER_FN(scatter_clip_w0, true, ZT_NONE, false)
SCATTER_FN(scatter_clip_w1, true, ZT_NONE, true)

/* [clip][LEQUAL][we_z] */
static const pl_scatter_fn scatter_z[2][2][2] = {
	{ { scatter_0_less_w0, scatter_0_less_w1 },
	  { scatter_0_lequal_w0, scatter_0_lequal_w1 } },
	{ { scatter_1_less_w0, scatter_1_less_w1 },
	  { scatter_1_lequal_w0, scatter_1_lequal_w1 } },
};

pl_scatter_fn pl_scatter_choose(const struct tb_pl *pl)
{
	if (!pl_span_choose(pl, true, true))
		return NULL;
	if (pl->ztest)
		return scatter_z[pl->clip_dst][pl->zfunc != TB_Z_LESS]
				[pl->we_z];
	/* no visibility test: pl_span_choose took it for the clip mask */
	return pl->we_z ? scatter_clip_w1 : scatter_clip_w0;
}

/* Linear sources (pl_lin_src): the ISA 1 polygon's colour and depth made
 * pixel by pixel inside the pixel-logic loop, with no arrays between
 * them: for the Table 1 state (shaded, z-buffered, clipped) the run's
 * arrays were written and read back once per pixel each. */
static inline __attribute__((always_inline)) void
lin_body(const struct tb_pl *pl, size_t base, int col, int n,
	 const struct pl_lin_src *src, unsigned cnt[TB_IPE_COLS], bool clip,
	 enum zt zt, bool we_z)
{
	uint32_t *dp = pl->dst + base, *zp = pl->z + base;
	const uint8_t *tp = pl->dtag + base;
	uint8_t wid = pl->wid;
	/* locals: through src, every step was reloaded (src may alias the
	 * planes as far as the compiler knows) */
	uint32_t r = src->r, g = src->g, b = src->b;
	uint32_t ra = src->ra, ga = src->ga, ba = src->ba;
	uint64_t z = (uint64_t)src->z, za = (uint64_t)src->za;
	for (int k0 = 0; k0 < n; k0 += 64) {
		int m = n - k0 < 64 ? n - k0 : 64;
		uint64_t wr = 0;
		for (int k = k0; k < k0 + m; k++) {
			uint32_t sv = (r & 0xff0000u) | (g >> 8 & 0xff00u) |
				      b >> 16;
			bool ok = pixel_z(dp + k, tp + k, zp + k, wid, sv,
					  (uint32_t)(z >> TB_Z_FRAC), clip, zt,
					  we_z);
			wr |= (uint64_t)ok << (k - k0);
			r += ra;
			g += ga;
			b += ba;
			z += za;
		}
		count_cols(wr, (col + k0) % TB_IPE_COLS, cnt);
	}
}

#define LIN_FN(name, clip, zt, we_z)                                         \
	static void name(const struct tb_pl *pl, size_t base, int col, int n, \
			 const struct pl_lin_src *src,                       \
			 unsigned cnt[TB_IPE_COLS])                          \
	{                                                                    \
		lin_body(pl, base, col, n, src, cnt, clip, zt, we_z);        \
	}
LIN_FN(lin_0_less_w0, false, ZT_LESS, false)
LIN_FN(lin_0_less_w1, false, ZT_LESS, true)
LIN_FN(lin_1_less_w0, true, ZT_LESS, false)
LIN_FN(lin_1_less_w1, true, ZT_LESS, true)
LIN_FN(lin_0_lequal_w0, false, ZT_LEQUAL, false)
LIN_FN(lin_0_lequal_w1, false, ZT_LEQUAL, true)
LIN_FN(lin_1_lequal_w0, true, ZT_LEQUAL, false)
LIN_FN(lin_1_lequal_w1, true, ZT_LEQUAL, true)

/* [clip][zt - 1][we_z] */
static const pl_span_lin_fn span_lin[2][2][2] = {
	{ { lin_0_less_w0, lin_0_less_w1 },
	  { lin_0_lequal_w0, lin_0_lequal_w1 } },
	{ { lin_1_less_w0, lin_1_less_w1 },
	  { lin_1_lequal_w0, lin_1_lequal_w1 } },
};

pl_span_lin_fn pl_span_lin_choose(const struct tb_pl *pl)
{
	if (!pl_span_choose(pl, true, true) || !pl->ztest)
		return NULL; /* the same states as the array loops' z ones */
	return span_lin[pl->clip_dst][pl->zfunc == TB_Z_LESS ? 0 : 1]
		       [pl->we_z];
}

/*
 * Pixel logic (§3.3, "the final processing stage before pixel data is
 * presented at the memory data bus"): clip mask (tag against the registered
 * window Id, §4.4), visibility test, plane mask and the 16 boolean raster
 * ops, in that order. pl_pixel is the one-pixel definition the reference
 * path uses; pl_row is the same logic for a run of pixels, with loops
 * specialised per raster op for the fast path. ISA 2 adds the draw-phase
 * operators of the multi-pass algorithms (§4.7 two-depth visibility,
 * §4.9 depth-count increment / decrement, §4.10 CSG flags); the
 * arithmetic of the compute phases is in compositing.c and ipe_mac.c.
 */
#include <string.h>

#include "board_priv.h"

/* X11 GX functions; s = the primitive's colour or source pixel, d = pixel
 * memory. */
#define TB_ROP_TABLE(OP)                                              \
	OP(TB_ROP_CLEAR, 0u) OP(TB_ROP_AND, s & d)                    \
	OP(TB_ROP_AND_REVERSE, s & ~d) OP(TB_ROP_COPY, s)             \
	OP(TB_ROP_AND_INVERTED, ~s & d) OP(TB_ROP_NOOP, d)            \
	OP(TB_ROP_XOR, s ^ d) OP(TB_ROP_OR, s | d)                    \
	OP(TB_ROP_NOR, ~(s | d)) OP(TB_ROP_EQUIV, ~s ^ d)             \
	OP(TB_ROP_INVERT, ~d) OP(TB_ROP_OR_REVERSE, s | ~d)           \
	OP(TB_ROP_COPY_INVERTED, ~s) OP(TB_ROP_OR_INVERTED, ~s | d)   \
	OP(TB_ROP_NAND, ~(s & d)) OP(TB_ROP_SET, 0xffffffffu)

uint32_t pl_rop(unsigned rop, uint32_t s, uint32_t d)
{
	switch (rop) {
#define ROP_ONE(n, e) case n: return (e);
	TB_ROP_TABLE(ROP_ONE)
#undef ROP_ONE
	}
	return d;
}

bool pl_zpass(unsigned zfunc, uint32_t znew, uint32_t zold)
{
	switch (zfunc) {
	case TB_Z_ALWAYS: return true;
	case TB_Z_NEVER: return false;
	case TB_Z_LESS: return znew < zold;
	case TB_Z_LEQUAL: return znew <= zold;
	case TB_Z_EQUAL: return znew == zold;
	case TB_Z_GEQUAL: return znew >= zold;
	case TB_Z_GREATER: return znew > zold;
	case TB_Z_NOTEQUAL: return znew != zold;
	}
	return false;
}

/* The multi-pass draw-phase operators (§4.7, §4.9, §4.10) on a pixel
 * that passed the clip mask and the visibility test. */
static bool pl_pass(const struct tb_pl *pl, size_t i)
{
	uint32_t d = pl->dst[i];
	switch (pl->pass) {
	case TB_PASS_COUNT_INC:
		pl->dst[i] = (d & 0xffffffu) | ((d + 0x1000000u) & 0xff000000u);
		return true;
	case TB_PASS_COUNT_DEC:
		pl->dst[i] = (d & 0xffffffu) | ((d - 0x1000000u) & 0xff000000u);
		return true;
	case TB_PASS_CSG_TOGGLE:
		pl->dst[i] = d ^ 0x1000000u;
		return true;
	default: /* TB_PASS_PEEL: behind the previous layer, then a write */
		return false;
	}
}

bool pl_pixel(const struct tb_pl *pl, int x, int y, uint32_t s, uint8_t stag,
	      uint32_t z)
{
	size_t i = (size_t)y * TB_QUAD_W + (size_t)x;
	if (pl->clip_src && stag != pl->srcid)
		return false;
	if (pl->clip_dst && pl->dtag[i] != pl->wid)
		return false;
	if (pl->ztest && !pl_zpass(pl->zfunc, z, pl->z[i]))
		return false;
	if (pl->pass == TB_PASS_PEEL) {
		if (!(z > pl->zpeel[i]))
			return false;
	} else if (pl->pass) {
		return pl_pass(pl, i);
	}
	if (!pl->any_write)
		return false;
	if (pl->we_data) {
		uint32_t d = pl->dst[i];
		if (pl->over) /* compositing stage (§4.5) */
			s = pd_composite(TB_PD_OVER, s, d);
		pl->dst[i] = (pl_rop(pl->rop, s, d) & pl->pm) | (d & ~pl->pm);
	}
	if (pl->we_tag)
		pl->dtag[i] = pl->tag;
	if (pl->we_z)
		pl->z[i] = z;
	return true;
}

/* Data plane of a run with no per-pixel test: one loop per raster op,
 * a store loop for GXcopy (and the constant ops) under a full plane
 * mask. */
static void rop_run_const(uint32_t *dp, int n, unsigned rop, uint32_t s,
			  uint32_t pm)
{
	if (pm == 0xffffffffu && (rop == TB_ROP_COPY || rop == TB_ROP_CLEAR ||
				  rop == TB_ROP_SET ||
				  rop == TB_ROP_COPY_INVERTED)) {
		pl_fill_words(dp, (size_t)n, rop == TB_ROP_COPY ? s
				  : rop == TB_ROP_CLEAR ? 0u
				  : rop == TB_ROP_SET ? 0xffffffffu : ~s);
		return;
	}
	if (pm == 0xffffffffu) {
		switch (rop) {
#define ROP_RUN(r, e)                                    \
	case r:                                          \
		for (int k = 0; k < n; k++) {            \
			uint32_t d = dp[k];              \
			(void)d;                         \
			dp[k] = (e);                     \
		}                                        \
		return;
		TB_ROP_TABLE(ROP_RUN)
#undef ROP_RUN
		}
	}
	switch (rop) {
#define ROP_RUN(r, e)                                          \
	case r:                                                \
		for (int k = 0; k < n; k++) {                  \
			uint32_t d = dp[k];                    \
			dp[k] = ((e) & pm) | (d & ~pm);        \
		}                                              \
		return;
	TB_ROP_TABLE(ROP_RUN)
#undef ROP_RUN
	}
}

static void rop_run_src(uint32_t *dp, int n, unsigned rop,
			const uint32_t *sp, uint32_t pm)
{
	if (pm == 0xffffffffu && rop == TB_ROP_COPY) {
		memmove(dp, sp, (size_t)n * 4);
		return;
	}
	switch (rop) {
#define ROP_RUN(r, e)                                          \
	case r:                                                \
		for (int k = 0; k < n; k++) {                  \
			uint32_t s = sp[k], d = dp[k];         \
			(void)s;                               \
			dp[k] = ((e) & pm) | (d & ~pm);        \
		}                                              \
		return;
	TB_ROP_TABLE(ROP_RUN)
#undef ROP_RUN
	}
}

void pl_row(const struct tb_pl *pl, int x, int y, int n, const uint32_t *s,
	    uint32_t sconst, const uint8_t *stags, const uint32_t *z,
	    unsigned cnt[TB_IPE_COLS])
{
	if (n <= 0)
		return;
	size_t base = (size_t)y * TB_QUAD_W + (size_t)x;
	if (pl->clip_dst || pl->clip_src || pl->ztest || pl->pass ||
	    pl->over) {
		int col = x % TB_IPE_COLS;
		pl_span_fn fn = pl_span_choose(pl, s != NULL, z != NULL);
		if (fn) {
			unsigned dummy[TB_IPE_COLS] = { 0 };
			fn(pl, base, col, n, s, sconst, z, cnt ? cnt : dummy);
			return;
		}
		for (int k = 0; k < n; k++) {
			uint32_t sv = s ? s[k] : sconst;
			uint8_t st = stags ? stags[k] : 0;
			uint32_t zv = z ? z[k] : pl->zconst;
			if (pl_pixel(pl, x + k, y, sv, st, zv) && cnt)
				cnt[col]++;
			if (++col == TB_IPE_COLS)
				col = 0;
		}
		return;
	}
	if (!pl->any_write)
		return;
	if (pl->we_data) {
		if (s)
			rop_run_src(pl->dst + base, n, pl->rop, s, pl->pm);
		else
			rop_run_const(pl->dst + base, n, pl->rop, sconst,
				      pl->pm);
	}
	if (pl->we_tag)
		memset(pl->dtag + base, pl->tag, (size_t)n);
	if (pl->we_z) {
		uint32_t *zp = pl->z + base;
		if (z) {
			memcpy(zp, z, (size_t)n * 4);
		} else {
			pl_fill_words(zp, (size_t)n, pl->zconst);
		}
	}
	if (!cnt)
		return;
	unsigned cx[TB_IPE_COLS];
	scan_counts_cols(x, n, cx);
	for (int i = 0; i < TB_IPE_COLS; i++)
		cnt[i] += cx[i];
}

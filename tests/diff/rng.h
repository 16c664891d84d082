/*
 * rng: the deterministic random source of the differential test.
 * Not a model of the board (no paper section): splitmix64, chosen because
 * one 64-bit state is trivially copied, so the same stream can be replayed
 * on both servers, and each op of a seed gets its own independent stream
 * (seed, op index), which is what lets -only and -minimize drop ops without
 * changing the ones that remain.
 */
#ifndef XDIFF_RNG_H
#define XDIFF_RNG_H

#include <stdbool.h>
#include <stdint.h>

typedef struct xd_rng {
	uint64_t s;
} xd_rng;

static inline uint64_t xd_next(xd_rng *r)
{
	uint64_t z = (r->s += 0x9e3779b97f4a7c15ULL);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
	return z ^ (z >> 31);
}

/* Stream for (seed, stream id): op i uses id i, scene setup uses a high id. */
static inline xd_rng xd_rng_for(uint64_t seed, uint64_t id)
{
	xd_rng r = { seed * 0xd1342543de82ef95ULL + id * 0x2545f4914f6cdd1dULL + 1 };
	xd_next(&r);
	return r;
}

/* Uniform integer in [lo, hi] (inclusive). */
static inline int xd_range(xd_rng *r, int lo, int hi)
{
	if (hi <= lo)
		return lo;
	return lo + (int)(xd_next(r) % (uint64_t)(hi - lo + 1));
}

static inline uint32_t xd_u32(xd_rng *r)
{
	return (uint32_t)(xd_next(r) >> 32);
}

/* True with probability pct/100. */
static inline bool xd_chance(xd_rng *r, int pct)
{
	return xd_range(r, 0, 99) < pct;
}

#endif

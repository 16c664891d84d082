/*
 * The IPE's multiplier-accumulator (§3.3: a 16 x 16 bit multiplier
 * followed by a 16-bit adder; 8, 12 and 16-bit operand modes) in its
 * 16-bit mode for general anti-aliasing and transparency integration
 * (§4.8, §4.7): each filter phase adds coef x pixel to 16-bit colour
 * channels of the buildup buffer (r:g in one quadrant word, b:a in a
 * second quadrant, since four 16-bit channels do not fit a 36-bit word),
 * and a final normalisation phase takes them back to 8 bits. Exact:
 * the product coef (0.16) x channel (8 bits) is kept to 16 bits as
 * (coef x c) >> 8 and the sums saturate at 65535; normalisation rounds.
 */
#include "board_priv.h"

static uint32_t acc16(uint32_t a, uint32_t coef, uint32_t c)
{
	uint32_t v = a + (uint32_t)(((uint64_t)coef * c) >> 8);
	return v > 65535 ? 65535 : v;
}

void mac_accumulate(uint32_t *rg, uint32_t *ba, uint32_t coef, uint32_t s)
{
	uint32_t r = acc16(*rg >> 16, coef, s >> 16 & 0xff);
	uint32_t g = acc16(*rg & 0xffff, coef, s >> 8 & 0xff);
	uint32_t b = acc16(*ba >> 16, coef, s & 0xff);
	uint32_t a = acc16(*ba & 0xffff, coef, s >> 24);
	*rg = r << 16 | g;
	*ba = b << 16 | a;
}

static uint32_t to8(uint32_t v)
{
	uint32_t c = (v + 128) >> 8;
	return c > 255 ? 255 : c;
}

uint32_t mac_normalise(uint32_t rg, uint32_t ba)
{
	return to8(ba & 0xffff) << 24 | to8(rg >> 16) << 16 |
	       to8(rg & 0xffff) << 8 | to8(ba >> 16);
}

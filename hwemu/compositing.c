/*
 * Compositing (§4.5, §3.3 "compositing covers all binary and unary
 * blending operations as described in [11]", Porter and Duff): the twelve
 * Porter-Duff operators on premultiplied 8-bit channels with the alpha in
 * bits 24-31, the pixel multiply c_src x c_dst (shaded texture), the
 * saturating pixel add (the buildup buffer of §4.7) and the per-channel
 * max (the ambient threshold of §4.9). Exact for these formulas: every
 * channel result is min(255, (s Fs + d Fd + 127) / 255) with the
 * operator's factors Fs, Fd in 0..255, rounded like the 8-bit MAC.
 */
#include "board_priv.h"

static uint32_t ch(uint32_t p, int k)
{
	return p >> (8 * k) & 0xff;
}

uint32_t pd_composite(unsigned op, uint32_t s, uint32_t d)
{
	uint32_t as = ch(s, 3), ad = ch(d, 3), fs, fd;
	switch (op) {
	case TB_PD_CLEAR: fs = 0; fd = 0; break;
	case TB_PD_SRC: fs = 255; fd = 0; break;
	case TB_PD_DST: fs = 0; fd = 255; break;
	case TB_PD_OVER: fs = 255; fd = 255 - as; break;
	case TB_PD_OVER_REVERSE: fs = 255 - ad; fd = 255; break;
	case TB_PD_IN: fs = ad; fd = 0; break;
	case TB_PD_IN_REVERSE: fs = 0; fd = as; break;
	case TB_PD_OUT: fs = 255 - ad; fd = 0; break;
	case TB_PD_OUT_REVERSE: fs = 0; fd = 255 - as; break;
	case TB_PD_ATOP: fs = ad; fd = 255 - as; break;
	case TB_PD_ATOP_REVERSE: fs = 255 - ad; fd = as; break;
	case TB_PD_XOR: fs = 255 - ad; fd = 255 - as; break;
	default: fs = 255; fd = 255; break; /* TB_PD_PLUS */
	}
	uint32_t out = 0;
	for (int k = 0; k < 4; k++) {
		uint32_t v = (ch(s, k) * fs + ch(d, k) * fd + 127) / 255;
		out |= (v > 255 ? 255 : v) << (8 * k);
	}
	return out;
}

uint32_t px_multiply(uint32_t s, uint32_t d)
{
	uint32_t out = 0;
	for (int k = 0; k < 4; k++)
		out |= ((ch(s, k) * ch(d, k) + 127) / 255) << (8 * k);
	return out;
}

uint32_t px_add(uint32_t s, uint32_t d)
{
	uint32_t out = 0;
	for (int k = 0; k < 4; k++) {
		uint32_t v = ch(s, k) + ch(d, k);
		out |= (v > 255 ? 255 : v) << (8 * k);
	}
	return out;
}

uint32_t px_max(uint32_t s, uint32_t d)
{
	uint32_t out = 0;
	for (int k = 0; k < 4; k++) {
		uint32_t a = ch(s, k), b = ch(d, k);
		out |= (a > b ? a : b) << (8 * k);
	}
	return out;
}

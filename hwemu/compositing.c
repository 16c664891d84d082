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
#include <float.h>

#include "render_composite.h"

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

/* ---- RENDER compositing with pixman's arithmetic (COMPOSITE, ISA 3) ----
 *
 * X RENDER's operators as pixman (the stock Xvfb) computes them, for the
 * 8-bit multiply of the compositing stage to give its results bit for
 * bit: each product is rounded on its own, t = a * b + 0x80, (t + (t >>
 * 8)) >> 8, and sums saturate at 255; the source is first taken IN the
 * mask (its alpha, or with component alpha each channel); Saturate goes
 * through pixman's single-precision path (saturate_float). */

/* x * a + y * b, a and b per channel (four factors each) */
static uint32_t mul_add_4(uint32_t x, uint32_t a, uint32_t y, uint32_t b)
{
	return add_sat(mul_4(x, a), mul_4(y, b));
}

static inline uint32_t rep(uint32_t a) /* one factor in all four lanes */
{
	return a * 0x01010101u;
}

/* Saturate: pixman takes it through its floating-point combiners (an
 * operator that divides), so it is computed here as pixman does, in
 * single precision: channels c / 255, the source factor min(1, (1 - da) /
 * sa) (1 when sa is 0), result min(1, s f + d), back to 8 bits as
 * floor(256 v) less its carry. Per channel k: sa[k] is the alpha the
 * channel is scaled by (the mask's channel with component alpha). */
static float unorm8(uint32_t v)
{
	return (float)(v & 0xff) * (1.f / 255.f);
}

static uint32_t to_unorm8(float f)
{
	if (f > 1.0f)
		f = 1.0f;
	if (f < 0.0f)
		f = 0.0f;
	uint32_t u = (uint32_t)(f * 256.0f);
	return u - (u >> 8);
}

static float sat_channel(float sa, float s, float da, float d)
{
	float fa = (sa > -FLT_MIN && sa < FLT_MIN) ? 1.0f : (1.0f - da) / sa;
	if (fa < 0.0f)
		fa = 0.0f;
	if (fa > 1.0f)
		fa = 1.0f;
	float v = s * fa + d;
	return v < 1.0f ? v : 1.0f;
}

/* s, m and d as pixman's float fetchers give them; mask NULL-like when
 * !has_mask. */
static uint32_t saturate_float(uint32_t s, uint32_t m, bool has_mask,
			       bool ca, uint32_t d)
{
	float sc[4], mc[4], sa = unorm8(s >> 24), da = unorm8(d >> 24);
	for (int k = 0; k < 4; k++) {
		sc[k] = unorm8(s >> (8 * k));
		mc[k] = unorm8(m >> (8 * k));
	}
	float ach[4]; /* per-channel alpha (index 3: alpha itself) */
	if (has_mask && ca) {
		for (int k = 0; k < 3; k++)
			sc[k] *= mc[k];
		for (int k = 0; k < 4; k++)
			ach[k] = mc[k] * sa;
		sc[3] = ach[3];
	} else {
		if (has_mask)
			for (int k = 0; k < 4; k++)
				sc[k] *= mc[3];
		for (int k = 0; k < 4; k++)
			ach[k] = sc[3];
	}
	uint32_t out = 0;
	for (int k = 0; k < 4; k++) {
		float dk = k == 3 ? da : unorm8(d >> (8 * k));
		out |= to_unorm8(sat_channel(ach[k], sc[k], da, dk)) << (8 * k);
	}
	return out;
}

/* Unified alpha: s already IN the mask. */
static uint32_t combine_u(unsigned op, uint32_t s, uint32_t d)
{
	uint32_t sa = s >> 24, da = d >> 24;
	switch (op) {
	case TB_RENDER_CLEAR: return 0;
	case TB_RENDER_SRC: return s;
	case TB_RENDER_DST: return d;
	case TB_RENDER_OVER: return add_sat(mul_1(d, 255 - sa), s);
	case TB_RENDER_OVER_REVERSE: return add_sat(mul_1(s, 255 - da), d);
	case TB_RENDER_IN: return mul_1(s, da);
	case TB_RENDER_IN_REVERSE: return mul_1(d, sa);
	case TB_RENDER_OUT: return mul_1(s, 255 - da);
	case TB_RENDER_OUT_REVERSE: return mul_1(d, 255 - sa);
	case TB_RENDER_ATOP:
		return mul_add_4(s, rep(da), d, rep(255 - sa));
	case TB_RENDER_ATOP_REVERSE:
		return mul_add_4(s, rep(255 - da), d, rep(sa));
	case TB_RENDER_XOR:
		return mul_add_4(s, rep(255 - da), d, rep(255 - sa));
	case TB_RENDER_ADD: return add_sat(s, d);
	default: return d; /* Saturate: saturate_float */
	}
}

/* Component alpha: s the source, m the mask's four channels. The source
 * becomes s * m per channel and the mask m * sa, the per-channel alpha
 * the operators use. */
static uint32_t combine_ca(unsigned op, uint32_t s, uint32_t m, uint32_t d)
{
	uint32_t sa = s >> 24, da = d >> 24;
	uint32_t sv = mul_4(s, m); /* s IN m */
	uint32_t ma = mul_1(m, sa); /* per-channel source alpha */
	switch (op) {
	case TB_RENDER_CLEAR: return 0;
	case TB_RENDER_SRC: return sv;
	case TB_RENDER_DST: return d;
	case TB_RENDER_OVER: return add_sat(mul_4(d, ~ma), sv);
	case TB_RENDER_OVER_REVERSE: return add_sat(mul_1(sv, 255 - da), d);
	case TB_RENDER_IN: return mul_1(sv, da);
	case TB_RENDER_IN_REVERSE: return mul_4(d, ma);
	case TB_RENDER_OUT: return mul_1(sv, 255 - da);
	case TB_RENDER_OUT_REVERSE: return mul_4(d, ~ma);
	case TB_RENDER_ATOP: return mul_add_4(d, ~ma, sv, rep(da));
	case TB_RENDER_ATOP_REVERSE: return mul_add_4(d, ma, sv, rep(255 - da));
	case TB_RENDER_XOR: return mul_add_4(d, ~ma, sv, rep(255 - da));
	case TB_RENDER_ADD: return add_sat(sv, d);
	default: return d; /* Saturate: saturate_float */
	}
}

uint32_t render_combine(unsigned op, uint32_t s, uint32_t m, bool has_mask,
			bool ca, uint32_t d)
{
	if (op == TB_RENDER_SATURATE)
		return saturate_float(s, m, has_mask, ca, d);
	if (ca)
		return combine_ca(op, s, m, d);
	if (has_mask)
		s = mul_1(s, m >> 24);
	return combine_u(op, s, d);
}

/*
 * COMPOSITE (ISA 3; §4.5, §2.3): X RENDER's compositing on the board with
 * pixman's arithmetic. The IOP's decoder (iop_composite.c), the
 * compositing stage's combiners (compositing.c) and the kernel over the
 * destination rectangle on both rendering paths (render_composite.c).
 */
#ifndef HWEMU_RENDER_COMPOSITE_H
#define HWEMU_RENDER_COMPOSITE_H

#include "iop_priv.h"

bool iop_decode_composite(struct iop *c);
/* Runs a decoded COMPOSITE (fast or reference path, as the board's). */
void composite_run(struct tb_exec *e);
/* One pixel: op on source s, mask m (has_mask; ca: its four channels)
 * and destination d, all a8r8g8b8, as pixman computes it. */
uint32_t render_combine(unsigned op, uint32_t s, uint32_t m, bool has_mask,
			bool ca, uint32_t d);
/* pixman's 8-bit arithmetic, two channels at a time as pixman does it
 * (each lane's t = c * a + 0x80 stays below 2^16, so the lanes never
 * carry into each other and the result is MUL_UN8 per channel). */
static inline uint32_t mul8(uint32_t a, uint32_t b)
{
	uint32_t t = a * b + 0x80;
	return (t + (t >> 8)) >> 8;
}

/* x * a per channel, a one 8-bit factor */
static inline uint32_t mul_1(uint32_t x, uint32_t a)
{
	uint32_t rb = (x & 0xff00ffu) * a + 0x800080u;
	uint32_t ag = ((x >> 8) & 0xff00ffu) * a + 0x800080u;
	rb = ((rb + ((rb >> 8) & 0xff00ffu)) >> 8) & 0xff00ffu;
	ag = (ag + ((ag >> 8) & 0xff00ffu)) & 0xff00ff00u;
	return rb | ag;
}

/* x * a per channel, a four factors */
static inline uint32_t mul_4(uint32_t x, uint32_t a)
{
	uint32_t rb = ((x & 0xffu) * (a & 0xffu)) |
		      ((x & 0xff0000u) * ((a >> 16) & 0xffu));
	uint32_t ag = (((x >> 8) & 0xffu) * ((a >> 8) & 0xffu)) |
		      (((x >> 8) & 0xff0000u) * (a >> 24));
	rb += 0x800080u;
	ag += 0x800080u;
	rb = ((rb + ((rb >> 8) & 0xff00ffu)) >> 8) & 0xff00ffu;
	ag = (ag + ((ag >> 8) & 0xff00ffu)) & 0xff00ff00u;
	return rb | ag;
}

/* x + y per channel, saturated at 255 */
static inline uint32_t add_sat(uint32_t x, uint32_t y)
{
	uint32_t rb = (x & 0xff00ffu) + (y & 0xff00ffu);
	uint32_t ag = ((x >> 8) & 0xff00ffu) + ((y >> 8) & 0xff00ffu);
	rb = (rb | (0x1000100u - ((rb >> 8) & 0xff00ffu))) & 0xff00ffu;
	ag = (ag | (0x1000100u - ((ag >> 8) & 0xff00ffu))) & 0xff00ffu;
	return rb | ag << 8;
}

/* Bytes of a row of w pixels of an operand format. */
uint64_t composite_row_bytes(uint32_t fmt, int w);

#endif

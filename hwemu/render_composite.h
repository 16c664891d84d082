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
/* Bytes of a row of w pixels of an operand format. */
uint64_t composite_row_bytes(uint32_t fmt, int w);

#endif

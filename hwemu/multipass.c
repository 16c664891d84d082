/*
 * The compute-phase operators of the multi-pass algorithms (§2.4): shadow
 * attenuation where the depth count (§4.9; kept in the generalised alpha
 * of §2.3 as a signed 8-bit count the draw phase incremented and
 * decremented) is positive, and the CSG boolean phase (§4.10) that
 * retains or removes pixels by the flag the draw phase toggled. The
 * draw-phase halves are pixel-logic operators (pixel_logic.c). Exact.
 */
#include "board_priv.h"

uint32_t pass_attenuate(uint32_t d, uint32_t factor)
{
	if ((int8_t)(d >> 24) <= 0)
		return d;
	uint32_t out = d & 0xff000000u;
	for (int k = 0; k < 3; k++) {
		uint32_t c = d >> (8 * k) & 0xff;
		out |= ((c * factor + 127) / 255) << (8 * k);
	}
	return out;
}

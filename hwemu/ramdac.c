/*
 * The video-out RAMDACs (§3: "three RAMDACs - one per color channel, each
 * having five colormap tables - that are controlled by the IOPs"). Each
 * pixel's window Id (its tag) selects one of the five tables, so up to five
 * colormaps are installed at once. Tables reset to identity ramps, which
 * makes the default visual TrueColor. Approximates: the DAC's analogue
 * output is the 8-bit table value per channel.
 */
#include "board_priv.h"

void ramdac_init(struct tb_ramdac *dac)
{
	for (int c = 0; c < 3; c++)
		for (int t = 0; t < TB_NUM_CMAPS; t++)
			for (int i = 0; i < 256; i++)
				dac->lut[c][t][i] = (uint8_t)i;
	for (int w = 0; w < TB_NUM_WIDS; w++)
		dac->wid_table[w] = 0;
}

/* pixel is x8r8g8b8; returns the monitor's 0x00RRGGBB */
uint32_t ramdac_lookup(const struct tb_ramdac *dac, uint32_t pixel,
		       uint8_t wid)
{
	unsigned t = dac->wid_table[wid & TB_TAG_MASK];
	uint32_t r = dac->lut[0][t][(pixel >> 16) & 0xff];
	uint32_t g = dac->lut[1][t][(pixel >> 8) & 0xff];
	uint32_t b = dac->lut[2][t][pixel & 0xff];
	return r << 16 | g << 8 | b;
}

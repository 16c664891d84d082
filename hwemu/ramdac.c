/*
 * The video-out RAMDACs (§3: "three RAMDACs - one per color channel, each
 * having five colormap tables - that are controlled by the IOPs"). Each
 * pixel's window Id (its tag) selects, through the window-Id attribute
 * table (wid_attr.c), one of the five tables and the pixel format: a
 * 24-bit word sends each channel's byte to its own RAMDAC (TrueColor and
 * DirectColor); an 8-bit pseudo-colour pixel sends the same byte to all
 * three (PseudoColor, GrayScale, StaticColor, StaticGray). Tables reset to
 * identity ramps, which makes the default visual TrueColor. Approximates:
 * the DAC's analogue output is the 8-bit table value per channel.
 */
#include "board_priv.h"

void ramdac_init(struct tb_ramdac *dac)
{
	for (int c = 0; c < 3; c++)
		for (int t = 0; t < TB_NUM_CMAPS; t++)
			for (int i = 0; i < 256; i++)
				dac->lut[c][t][i] = (uint8_t)i;
	wid_attr_init(dac);
}

/* pixel is the display word; returns the monitor's 0x00RRGGBB */
uint32_t ramdac_lookup(const struct tb_ramdac *dac, uint32_t pixel,
		       uint8_t wid)
{
	unsigned w = wid & TB_TAG_MASK;
	unsigned t = dac->wid_table[w];
	unsigned ri, gi, bi;

	if (dac->wid_format[w] == TB_PIXFMT_INDEX8) {
		ri = gi = bi = (pixel >> (8 * dac->wid_byte[w])) & 0xff;
	} else {
		ri = (pixel >> 16) & 0xff;
		gi = (pixel >> 8) & 0xff;
		bi = pixel & 0xff;
	}
	return (uint32_t)dac->lut[0][t][ri] << 16 |
	       (uint32_t)dac->lut[1][t][gi] << 8 | dac->lut[2][t][bi];
}

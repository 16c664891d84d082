/*
 * The window-Id attribute table (§3 video-out, §4.4 window Ids): for each
 * of the sixteen tag values, how the video section shows a display word
 * carrying it — which of the RAMDACs' five colormap tables, which pixel
 * format (24-bit RGB or an 8-bit pseudo-colour index, and then which byte
 * of the 32-bit word holds it) and which display buffer the word is read
 * from. The table select is the older WID_SELECT's field; WID_ATTR loads a
 * whole entry. The entry's 12-bit pseudo-colour register (§4.2: "sixteen
 * unique color tables that are selected on a per window basis") is a
 * drawing attribute, not a scanout one: WID_PSEUDO loads it, WID_ATTR
 * leaves it, and PSEUDO_WID polygons read it (iop_tables.c). Approximates: an entry takes effect at once (the next
 * scanout), not at the next vertical blank.
 */
#include "board_priv.h"

void wid_attr_init(struct tb_ramdac *dac)
{
	for (int w = 0; w < TB_NUM_WIDS; w++) {
		dac->wid_table[w] = 0;
		dac->wid_format[w] = TB_PIXFMT_RGB24;
		dac->wid_byte[w] = 0;
		dac->wid_buffer[w] = 0;
		dac->wid_right[w] = 0;
		dac->wid_pseudo[w] = 0;
	}
}

void wid_attr_load(struct tb_ramdac *dac, const uint32_t *w)
{
	dac->wid_table[w[0]] = (uint8_t)w[1];
	dac->wid_format[w[0]] = (uint8_t)w[2];
	dac->wid_byte[w[0]] = (uint8_t)w[3];
	dac->wid_buffer[w[0]] = (uint8_t)(w[4] & 3u);
	dac->wid_right[w[0]] = (uint8_t)(w[4] & TB_WID_STEREO
					 ? (w[4] >> 2) & 3u : w[4] & 3u);
}

void wid_attr_load_pseudo(struct tb_ramdac *dac, const uint32_t *w)
{
	dac->wid_pseudo[w[0]] = w[1] ? (uint8_t)(0x10u | w[2]) : 0;
}

int wid_attr_pseudo_table(const struct tb_ramdac *dac, unsigned wid)
{
	uint8_t v = dac->wid_pseudo[wid & (TB_NUM_WIDS - 1)];

	return v ? (int)(v & 15u) : -1;
}

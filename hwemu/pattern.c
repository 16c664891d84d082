/*
 * Primitive patterning (§2.2 attribute scan, §4.4): the attribute-domain
 * scan maps a pattern array onto a primitive with the pattern offset and
 * the repeat count as its clip boundaries, so pixel (x, y) reads word
 * P[(y + oy) mod ry][(x + ox) mod rx] of one of the eight 32 x 32 arrays
 * in pixel memory. The fill styles are Xlib's: tiled (the word is the
 * pixel), stippled (FG where the word is not 0) and opaque stippled (FG
 * or BG); solid is FILL_RECT. Exact for these rules; the paper does not
 * give the arrays' word layout (here one pattern pixel per word).
 * The statistics count the arrays as the host uses them, a cache: loads,
 * loads over a loaded array (evictions) and reuses (hits).
 */
#include <string.h>

#include "board_priv.h"

bool pattern_pixel(const struct tb_exec *e, int x, int y, uint32_t *colour)
{
	const struct tb_instr *in = e->in;
	uint32_t px = ((uint32_t)x + in->u.pattern.ox) % in->u.pattern.rx;
	uint32_t py = ((uint32_t)y + in->u.pattern.oy) % in->u.pattern.ry;
	uint32_t p = table_at(&e->tab[0], py * 32 + px);
	switch (in->flags) {
	case TB_PATTERN_TILED:
		*colour = p;
		return true;
	case TB_PATTERN_STIPPLED:
		*colour = e->b->reg[TB_REG_FG];
		return p != 0;
	default:
		*colour = e->b->reg[p ? TB_REG_FG : TB_REG_BG];
		return true;
	}
}

/* One period of the row copied, then the copy doubled: no divide per
 * pixel (the attribute scan steps its index and wraps it at rx). */
void pattern_row(const struct tb_exec *e, uint32_t px, uint32_t py, int w,
		 uint32_t *p)
{
	uint32_t rx = e->in->u.pattern.rx;
	const uint32_t *row = e->tab[0].base + (size_t)py * TB_QUAD_W;
	int n = (int)rx < w ? (int)rx : w;
	for (int k = 0; k < n; k++) {
		p[k] = row[px];
		if (++px == rx)
			px = 0;
	}
	while (n < w) {
		int c = n < w - n ? n : w - n;
		memcpy(p + n, p, (size_t)c * 4);
		n += c;
	}
}

void pattern_note_load(tb_board *b, uint32_t slot)
{
	b->stats.pattern_loads++;
	if (b->tables.ent[TB_TABLE_PATTERN][slot].loaded)
		b->stats.pattern_evictions++;
	b->pattern_used[slot] = false;
}

void pattern_note_use(tb_board *b, uint32_t slot)
{
	if (b->pattern_used[slot])
		b->stats.pattern_hits++;
	b->pattern_used[slot] = true;
}

/*
 * Line style (§4.4: "line style, tiles, and stipples are table oriented
 * operations"): a styled line of a LINE list reads one of the eight 32 x
 * 32 pattern arrays as a sequence of 1024 words, the offset (phase) and
 * repeat count in the pattern domain giving word (phase + k) % repeat for
 * its k-th pixel along the staircase. The X server's dash patterns are
 * such sequences (1 on, 0 off; double dashes draw the 0 words in BG).
 * Exact for that rule; the paper does not say how a line's position maps
 * to the array, this model walks it row by row.
 */
#include "board_priv.h"

enum tb_error line_style_bind(tb_board *b, const struct tb_instr *in,
			      char *err, size_t errlen)
{
	for (uint32_t s = 0; s < TB_PATTERN_SLOTS; s++) {
		if (!(in->u.line.style_slots & (1u << s)))
			continue;
		const struct tb_table_ent *t = &b->tables.ent[TB_TABLE_PATTERN][s];
		if (!t->loaded) {
			tb_errorf(err, errlen, "line style: pattern table %u "
				  "is not loaded", s);
			return TB_ERR_TABLE;
		}
		char why[96];
		if (!pixmem_page_in(b, t->quad, why, sizeof(why))) {
			tb_errorf(err, errlen, "line style: pattern table %u: "
				  "%s", s, why);
			return TB_ERR_QUADRANT;
		}
	}
	for (uint32_t s = 0; s < TB_PATTERN_SLOTS; s++)
		if (in->u.line.style_slots & (1u << s))
			pattern_note_use(b, s);
	return TB_OK;
}

const uint32_t *line_style_base(tb_board *b, uint32_t flags)
{
	const struct tb_table_ent *t =
		&b->tables.ent[TB_TABLE_PATTERN][TB_LINE_STYLE_SLOT(flags)];
	return pixmem_plane(&b->pm, t->quad).data + (size_t)t->y * TB_QUAD_W +
	       (size_t)t->x;
}

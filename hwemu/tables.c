/*
 * Tables in pixel memory (§3.2 "complex math at the pixel level", "table
 * locality"; §4.1-§4.6): the geometry of every table kind (inverse,
 * square root, x^2 + y^2, power, the depth-cue/filter table, shading,
 * pseudo-colour, 2D lookup, pattern arrays, texture), the board's
 * directory of loaded tables (kind and slot -> quadrant and origin), and
 * the entries of a TABLE_LOAD packet. A table is a footprint of words in
 * a quadrant, so several share one; the IPEs read it like any pixel
 * memory word. Approximates: the paper gives entry counts and widths
 * (4K x 16 shading tables, 4096 x 24 colour tables, 64K x 24 lookup,
 * 32 x 32 x 32 patterns, 256 x 256 or 64 x 64 texture); the footprints
 * (64 x 64 for a 4K table, 256 x 256 for a 64K one) are this model's
 * choice, and an entry takes a whole 32-bit word whatever its width.
 */
#include "board_priv.h"

static const struct tb_table_geom geoms[TB_TABLE_KIND_COUNT] = {
	[TB_TABLE_INVERSE] = { 1, 64, 64, 32, "inverse" },
	[TB_TABLE_SQRT] = { 1, 64, 64, 16, "square root" },
	[TB_TABLE_XY2] = { 1, TB_QUAD_W, TB_QUAD_H, 32, "x^2+y^2" },
	[TB_TABLE_POWER] = { 1, 64, 64, 16, "power" },
	[TB_TABLE_DEPTHCUE] = { 1, 256, 256, 8, "depth-cue/filter" },
	[TB_TABLE_SHADING] = { 16, 64, 64, 16, "shading" },
	[TB_TABLE_PSEUDO] = { 16, 64, 64, 24, "pseudo-colour" },
	[TB_TABLE_LOOKUP2D] = { 1, 256, 256, 24, "2D lookup" },
	[TB_TABLE_PATTERN] = { 8, 32, 32, 32, "pattern" },
	[TB_TABLE_TEXTURE] = { 8, 256, 256, 32, "texture" },
};

static const struct tb_table_geom multi_texture = { 8, 64, 64, 32,
						    "texture" };

const struct tb_table_geom *table_geom(uint32_t kind, uint32_t slot)
{
	if (kind >= TB_TABLE_KIND_COUNT)
		return NULL;
	if (kind == TB_TABLE_TEXTURE && slot > 0)
		return &multi_texture; /* §4.6: up to seven 64 x 64 tables */
	return &geoms[kind];
}

void tables_forget_quad(tb_board *b, int quad)
{
	for (int k = 0; k < TB_TABLE_KIND_COUNT; k++)
		for (int s = 0; s < TB_TABLE_SLOTS_MAX; s++)
			if (b->tables.ent[k][s].quad == quad)
				b->tables.ent[k][s].loaded = false;
}

void tables_register(tb_board *b, const struct tb_instr *in)
{
	struct tb_table_ent *t = &b->tables.ent[in->u.table.kind]
					       [in->u.table.slot];
	t->loaded = true;
	t->quad = in->u.table.quad;
	t->x = in->u.table.fp.x;
	t->y = in->u.table.fp.y;
}

uint32_t tables_load_entry(const struct tb_exec *e, uint32_t i)
{
	return dma_load32(e->data + e->in->u.table.offset + (size_t)i * 4);
}

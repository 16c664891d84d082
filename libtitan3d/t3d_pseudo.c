/*
 * 12-bit pseudo colour (§4.2: "single channel, twelve bit pseudo color
 * rendering, where the interpolated shading value is used to index a
 * table holding 4096 full color (24 bits) entries. A single pixel memory
 * quadrant can store up to sixteen unique color tables that are selected
 * on a per window basis"). The application's tables go into the context's
 * TABLE buffer, sixteen 64 x 64 footprints in one 256 x 256 block
 * (t3d_table_layout places it); t3d_pseudocolor_window picks the window's
 * table through the server (TITAN-3D 1.1's PseudoColorWindow, kept in the
 * window's Id attribute entry); polygons in pseudo-colour mode carry each
 * vertex's index (t3d_index1f) as the r function, 12 fraction bits below
 * it, and the PSEUDO_WID mode bit, so the board looks the colour up in the
 * window's table; lines do the same through the POLYLINE style byte
 * (t3d_prim.c). Approximates nothing beyond the board's 12-bit index.
 */
#include <stdlib.h>
#include <string.h>

#include "t3d_ctx.h"
#include "titan3dproto.h"

#define ENTRIES 4096

static void pack_one(t3d_context *ctx, int slot)
{
	t3d_pack_table(&ctx->pk, TB_TABLE_PSEUDO, (uint32_t)slot,
		       TITAN3D_BUFFER_TABLE, ctx->pseudo_x + 64 * (slot % 4),
		       ctx->pseudo_y + 64 * (slot / 4), ctx->pseudo_tab[slot],
		       ENTRIES);
	ctx->pseudo_loaded |= 1u << slot;
}

int t3d_pseudocolor_table(t3d_context *ctx, int slot, const uint32_t *rgb)
{
	if (!(ctx->buffers & T3D_BUFFER_TABLE))
		return t3d_fail(ctx, T3D_ESTATE, "pseudo-colour tables need a "
				"context with T3D_BUFFER_TABLE");
	if (slot < 0 || slot >= TB_TABLE_SLOTS_MAX || !rgb)
		return t3d_fail(ctx, T3D_EARG, "pseudo-colour table %d (0..15)",
				slot);
	if (ctx->in_begin)
		return t3d_fail(ctx, T3D_ESTATE, "t3d_pseudocolor_table inside "
				"t3d_begin");
	for (int i = 0; i < ENTRIES; i++)
		if (rgb[i] > 0xffffffu)
			return t3d_fail(ctx, T3D_EARG, "pseudo-colour table %d "
					"entry %d is 0x%x: 24 bits", slot, i,
					rgb[i]);
	if (!ctx->pseudo_tab[slot] &&
	    !(ctx->pseudo_tab[slot] = malloc(ENTRIES * sizeof(uint32_t))))
		return t3d_fail(ctx, T3D_ENOMEM, "out of memory (pseudo-colour "
				"table)");
	memcpy(ctx->pseudo_tab[slot], rgb, ENTRIES * sizeof(uint32_t));
	pack_one(ctx, slot);
	return t3d_maybe_flush(ctx);
}

int t3d_pseudo_ready(t3d_context *ctx)
{
	for (int s = 0; s < TB_TABLE_SLOTS_MAX; s++)
		if (ctx->pseudo_tab[s] && !(ctx->pseudo_loaded & 1u << s))
			pack_one(ctx, s);
	return T3D_OK;
}

void t3d_pseudo_free(t3d_context *ctx)
{
	for (int s = 0; s < TB_TABLE_SLOTS_MAX; s++) {
		free(ctx->pseudo_tab[s]);
		ctx->pseudo_tab[s] = NULL;
	}
}

int t3d_pseudocolor_window(t3d_context *ctx, int slot)
{
	if (slot < -1 || slot >= TB_TABLE_SLOTS_MAX)
		return t3d_fail(ctx, T3D_EARG, "pseudo-colour table %d (0..15, "
				"-1: off)", slot);
	if (ctx->in_begin)
		return t3d_fail(ctx, T3D_ESTATE, "t3d_pseudocolor_window inside "
				"t3d_begin");
	/* drawing already batched goes out under the window's old table */
	int rc = t3d_flush(ctx);
	if (rc)
		return rc;
	t3d_wire *w = &ctx->conn->w;
	rc = t3d_wire_pseudocolor_window(w, ctx->xid, slot >= 0, slot);
	if (rc)
		return t3d_fail(ctx, rc, "%s", w->msg);
	return T3D_OK;
}

int t3d_pseudocolor(t3d_context *ctx, bool on)
{
	if (on && !(ctx->buffers & T3D_BUFFER_TABLE))
		return t3d_fail(ctx, T3D_ESTATE, "pseudo colour needs a context "
				"with T3D_BUFFER_TABLE (its tables)");
	ctx->pseudo = on;
	return T3D_OK;
}

void t3d_index1f(t3d_context *ctx, double index)
{
	ctx->index = index < 0 ? 0 : index > ENTRIES - 1 ? ENTRIES - 1 : index;
}

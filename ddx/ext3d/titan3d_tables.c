/*
 * The board's table directory across TITAN-3D contexts (§3.2, §6). The
 * directory (which quadrant and origin holds each kind and slot of table)
 * is one per board, while each context's tables lie in its own TABLE and
 * TEXTURE quadrants. So the server remembers every table a context loaded
 * (its TABLE_LOAD packet and entries), and when another context has loaded
 * tables since, reloads them before the context's next buffer: the
 * context-switch cost the paper warns of ("prone to context switching
 * overhead"), visible in the context's packet and DMA counts.
 *
 * Approximates: the real board could have reloaded only the directory; this
 * one reloads the entries too, since the ISA has no directory-only load.
 */
#ifdef HAVE_DIX_CONFIG_H
#include <dix-config.h>
#endif

#include <stdlib.h>
#include <string.h>

#include "titan3d_ctx.h"

/* The context whose tables the directory holds, per screen (by XID),
 * and how many pattern arrays core drawing (xlib_ops) had loaded then:
 * its loads replace directory entries too. */
static XID table_owner[MAXSCREENS];
static uint64_t owner_xo_loads[MAXSCREENS];

static int
screen_of(const t3d_context *ctx)
{
	return ctx->win->drawable.pScreen->myNum;
}

void
t3d_tables_free(t3d_context *ctx)
{
	for (int k = 0; k < TB_TABLE_KIND_COUNT; k++)
		for (int s = 0; s < TB_TABLE_SLOTS_MAX; s++) {
			free(ctx->table[k][s].data);
			ctx->table[k][s].data = NULL;
			ctx->table[k][s].loaded = false;
		}
	if (table_owner[screen_of(ctx)] == ctx->id)
		table_owner[screen_of(ctx)] = 0;
}

bool
t3d_tables_restore(t3d_context *ctx)
{
	tb_cmdbuf cb;
	tb_status st;
	bool any = false, ok = true;

	if (!ctx->has_tables ||
	    (table_owner[screen_of(ctx)] == ctx->id &&
	     owner_xo_loads[screen_of(ctx)] == ctx->ts->eng.xo_pattern_loads))
		return true;
	tb_cmdbuf_init(&cb);
	for (int k = 0; k < TB_TABLE_KIND_COUNT; k++)
		for (int s = 0; s < TB_TABLE_SLOTS_MAX; s++) {
			t3d_table *t = &ctx->table[k][s];
			uint32_t off = 0;

			if (!t->loaded)
				continue;
			if (t->bytes)
				off = tb_data_append(&cb, t->data, t->bytes);
			tb_emit_table_load(&cb, (enum tb_table_kind)k,
					   (uint32_t)s, (int)t->quad, t->x, t->y,
					   off);
			any = true;
		}
	if (any)
		ok = tb_cmdbuf_flush(&cb, ctx->ts->board, &st);
	if (!ok)
		ErrorF("Xtitan: TITAN-3D: reloading the tables of context 0x%lx: %s\n",
		       (unsigned long)ctx->id, st.message);
	tb_cmdbuf_fini(&cb);
	table_owner[screen_of(ctx)] = ctx->id;
	owner_xo_loads[screen_of(ctx)] = ctx->ts->eng.xo_pattern_loads;
	return ok;
}

void
t3d_tables_record(t3d_context *ctx, const tb_cmdbuf *out, uint32_t nrun)
{
	size_t at = 0;

	for (uint32_t i = 0; i < nrun && at < out->ncmd; i++) {
		const uint32_t *p = out->cmd + at;
		uint32_t len = TB_HDR_LEN(p[0]);

		at += len ? len : 1;
		if (TB_HDR_OP(p[0]) != TB_OP_TABLE_LOAD ||
		    len != TB_TABLE_LOAD_WORDS)
			continue;
		uint32_t kind = TB_HDR_FLAGS(p[0]), slot = p[1];
		size_t bytes = t3d_table_bytes(kind, slot);
		t3d_table *t;

		if (kind >= TB_TABLE_KIND_COUNT || slot >= TB_TABLE_SLOTS_MAX ||
		    (size_t)p[5] + bytes > out->ndata)
			continue;
		t = &ctx->table[kind][slot];
		free(t->data);
		t->data = bytes ? malloc(bytes) : NULL;
		if (bytes && !t->data) {
			t->loaded = false;
			continue;
		}
		if (bytes)
			memcpy(t->data, out->data + p[5], bytes);
		t->bytes = bytes;
		t->quad = p[2];
		t->x = (int)p[3];
		t->y = (int)p[4];
		t->loaded = true;
		ctx->has_tables = true;
		table_owner[screen_of(ctx)] = ctx->id;
		owner_xo_loads[screen_of(ctx)] = ctx->ts->eng.xo_pattern_loads;
	}
}

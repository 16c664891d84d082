/*
 * TITAN-3D contexts (issue 8): CreateContext and DestroyContext. A context
 * is an X resource of its client, so it goes when the client goes; it is
 * also destroyed with its window (a DestroyWindow hook, called through the
 * screen's pointer like every wrapped hook). The Z buffer is the screen's
 * one z quadrant beside the rgba quadrant, shared as a workstation's
 * depth buffer is: a context's depth writes pass its window's clip like
 * its colour writes, so contexts never touch each other's visible depth.
 * Every other buffer it asks for is a logical quadrant of its own (§3.2);
 * when the board has more logical quadrants than physical ones it pages
 * the least recently used to system memory (§6, "prone to context
 * switching overhead"), which the statistics count.
 * Fair sharing: one client holds at most T3D_QUADS_PER_CLIENT quadrants,
 * so one client cannot take the board's 32 logical quadrants from the
 * others.
 */
#ifdef HAVE_DIX_CONFIG_H
#include <dix-config.h>
#endif

#include <stdlib.h>
#include <string.h>

#include <X11/X.h>
#include <X11/Xproto.h>

#include "dixstruct.h"
#include "extnsionst.h"
#include "resource.h"
#include "scrnintstr.h"
#include "windowstr.h"

#include "titan3d_ctx.h"

#define T3D_QUADS_PER_CLIENT 8

RESTYPE t3d_context_type;

static t3d_context *contexts[MAXSCREENS];
static DestroyWindowProcPtr wrapped_destroy_window[MAXSCREENS];

static void
free_quads(t3d_context *ctx)
{
	for (int b = TITAN3D_BUFFER_Z + 1; b < TITAN3D_BUFFER_COUNT; b++)
		if (ctx->quad[b] >= 0) {
			tb_quadrant_free(ctx->ts->board, ctx->quad[b]);
			ctx->quad[b] = -1;
		}
}

static int
context_delete(void *value, XID id)
{
	t3d_context *ctx = value;
	int s = ctx->win->drawable.pScreen->myNum;

	for (t3d_context **p = &contexts[s]; *p; p = &(*p)->next)
		if (*p == ctx) {
			*p = ctx->next;
			break;
		}
	/* packets of this context still queued would name freed quadrants */
	titan_engine_flush(ctx->ts);
	t3d_tables_free(ctx);
	free_quads(ctx);
	free(ctx);
	return Success;
}

static Bool
t3d_destroy_window(WindowPtr win)
{
	ScreenPtr screen = win->drawable.pScreen;
	int s = screen->myNum;
	Bool ok;

	for (t3d_context *c = contexts[s]; c;) {
		if (c->win == win) {
			FreeResource(c->id, RT_NONE); /* unlinks c */
			c = contexts[s];
		} else {
			c = c->next;
		}
	}
	t3d_window_pseudo_forget(win);
	screen->DestroyWindow = wrapped_destroy_window[s];
	ok = (*screen->DestroyWindow)(win);
	wrapped_destroy_window[s] = screen->DestroyWindow;
	screen->DestroyWindow = t3d_destroy_window;
	return ok;
}

Bool
t3d_contexts_init(void)
{
	t3d_context_type = CreateNewResourceType(context_delete,
						 "Titan3DContext");
	if (!t3d_context_type)
		return FALSE;
	SetResourceTypeErrorValue(t3d_context_type,
				  t3d_error_base + Titan3DBadContext);
	for (int s = 0; s < screenInfo.numScreens; s++) {
		ScreenPtr screen = screenInfo.screens[s];

		contexts[s] = NULL;
		wrapped_destroy_window[s] = screen->DestroyWindow;
		screen->DestroyWindow = t3d_destroy_window;
	}
	return TRUE;
}

int
t3d_context_lookup(ClientPtr client, XID id, t3d_context **out)
{
	void *v = NULL;
	int rc = dixLookupResourceByType(&v, id, t3d_context_type, client,
					 DixUseAccess);

	if (rc != Success) {
		client->errorValue = id;
		return rc;
	}
	*out = v;
	return Success;
}

static int
quads_of_client(int client_index)
{
	int n = 0;

	for (int s = 0; s < screenInfo.numScreens; s++)
		for (t3d_context *c = contexts[s]; c; c = c->next)
			if (CLIENT_ID(c->id) == client_index)
				for (int b = TITAN3D_BUFFER_Z + 1;
				     b < TITAN3D_BUFFER_COUNT; b++)
					n += c->quad[b] >= 0;
	return n;
}

static const enum tb_quad_use buffer_use[TITAN3D_BUFFER_COUNT] = {
	[TITAN3D_BUFFER_WINDOW] = TB_QUAD_RGBA, /* the screen's, not allocated */
	[TITAN3D_BUFFER_Z] = TB_QUAD_Z,         /* the screen's, shared */
	[TITAN3D_BUFFER_BUILDUP] = TB_QUAD_BUILDUP,
	[TITAN3D_BUFFER_TABLE] = TB_QUAD_TABLE,
	[TITAN3D_BUFFER_TEXTURE] = TB_QUAD_TEXTURE,
	[TITAN3D_BUFFER_BUILDUP2] = TB_QUAD_BUILDUP,
	[TITAN3D_BUFFER_TABLE2] = TB_QUAD_TABLE,
};

int
ProcTitan3DCreateContext(ClientPtr client)
{
	REQUEST(xTitan3DCreateContextReq);
	const uint32_t valid = (1u << TITAN3D_BUFFER_COUNT) - 1;
	t3d_context *ctx;
	WindowPtr win;
	int rc, want = 0;
	char err[128];

	REQUEST_SIZE_MATCH(xTitan3DCreateContextReq);
	LEGAL_NEW_RESOURCE(stuff->context, client);
	rc = dixLookupWindow(&win, stuff->window, client, DixWriteAccess);
	if (rc != Success)
		return rc;
	if (win->drawable.class != InputOutput ||
	    win->drawable.depth != TITAN_DEPTH) {
		client->errorValue = stuff->window;
		return BadMatch;
	}
	if (stuff->buffers & ~valid) {
		client->errorValue = stuff->buffers;
		return BadValue;
	}
	for (int b = TITAN3D_BUFFER_Z + 1; b < TITAN3D_BUFFER_COUNT; b++)
		want += (stuff->buffers >> b) & 1;
	if (quads_of_client(client->index) + want > T3D_QUADS_PER_CLIENT)
		return BadAlloc;

	ctx = calloc(1, sizeof(*ctx));
	if (!ctx)
		return BadAlloc;
	ctx->id = stuff->context;
	ctx->win = win;
	ctx->ts = titan_screen_get(win->drawable.pScreen);
	ctx->buffers = stuff->buffers | TITAN3D_BUFFER_BIT(TITAN3D_BUFFER_WINDOW);
	for (int b = 0; b < TITAN3D_BUFFER_COUNT; b++)
		ctx->quad[b] = -1; /* before any can fail: free_quads reads them */
	ctx->quad[TITAN3D_BUFFER_WINDOW] = ctx->ts->rgba_quad;
	if (stuff->buffers & TITAN3D_BUFFER_BIT(TITAN3D_BUFFER_Z))
		ctx->quad[TITAN3D_BUFFER_Z] = ctx->ts->z_quad;
	for (int b = TITAN3D_BUFFER_Z + 1; b < TITAN3D_BUFFER_COUNT; b++) {
		if (!(stuff->buffers & TITAN3D_BUFFER_BIT(b)))
			continue;
		ctx->quad[b] = tb_quadrant_alloc(ctx->ts->board, buffer_use[b],
						 ctx->ts->rgba_quad, err,
						 sizeof(err));
		if (ctx->quad[b] < 0) {
			ErrorF("Xtitan: TITAN-3D context 0x%lx: %s\n",
			       (unsigned long)ctx->id, err);
			free_quads(ctx);
			free(ctx);
			return BadAlloc;
		}
	}
	t3d_regs_init(&ctx->regs);
	ctx->next = contexts[win->drawable.pScreen->myNum];
	contexts[win->drawable.pScreen->myNum] = ctx;
	if (!AddResource(ctx->id, t3d_context_type, ctx))
		return BadAlloc; /* AddResource freed it through context_delete */
	return Success;
}

int
ProcTitan3DDestroyContext(ClientPtr client)
{
	REQUEST(xTitan3DDestroyContextReq);
	t3d_context *ctx;
	int rc;

	REQUEST_SIZE_MATCH(xTitan3DDestroyContextReq);
	rc = t3d_context_lookup(client, stuff->context, &ctx);
	if (rc != Success)
		return rc;
	FreeResource(ctx->id, RT_NONE);
	return Success;
}

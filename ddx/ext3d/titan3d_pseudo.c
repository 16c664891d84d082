/*
 * TITAN-3D 1.1's PseudoColorWindow: the 12-bit pseudo-colour mode of §4.2
 * ("a single pixel memory quadrant can store up to sixteen unique color
 * tables that are selected on a per window basis") for a context's
 * window. The setting belongs to the window and lives in the server, not
 * on the board, since window Ids come and go (xlib_ops hands the fifteen
 * out by priority): before each buffer a context submits, the server
 * loads the register of the Id the window holds then (VIDEO WID_PSEUDO,
 * titan3d_reloc.c), and a window without an Id gets its table written
 * into the packets instead (the host doing what its entry would). Kept
 * per window, whatever contexts come and go on it, until it is destroyed
 * (the contexts' DestroyWindow hook, titan3d_context.c).
 */
#ifdef HAVE_DIX_CONFIG_H
#include <dix-config.h>
#endif

#include <stdlib.h>

#include <X11/X.h>
#include <X11/Xproto.h>

#include "dixstruct.h"
#include "misc.h"
#include "scrnintstr.h"

#include "titan3d_ctx.h"

/* The windows whose mode is on, per screen: few (those with 3D
 * contexts that asked). */
typedef struct win_pseudo {
	WindowPtr win;
	int table;
	struct win_pseudo *next;
} win_pseudo;

static win_pseudo *windows[MAXSCREENS];

static win_pseudo **
find(WindowPtr win)
{
	win_pseudo **p = &windows[win->drawable.pScreen->myNum];

	while (*p && (*p)->win != win)
		p = &(*p)->next;
	return p;
}

int
t3d_window_pseudo(WindowPtr win)
{
	win_pseudo *e = *find(win);

	return e ? e->table : -1;
}

void
t3d_window_pseudo_forget(WindowPtr win)
{
	win_pseudo **p = find(win), *e = *p;

	if (e) {
		*p = e->next;
		free(e);
	}
}

int
ProcTitan3DPseudoColorWindow(ClientPtr client)
{
	REQUEST(xTitan3DPseudoColorWindowReq);
	t3d_context *ctx;
	win_pseudo **p, *e;
	int rc;

	REQUEST_SIZE_MATCH(xTitan3DPseudoColorWindowReq);
	rc = t3d_context_lookup(client, stuff->context, &ctx);
	if (rc != Success)
		return rc;
	if (stuff->enable > 1) {
		client->errorValue = stuff->enable;
		return BadValue;
	}
	if (stuff->table >= TB_TABLE_SLOTS_MAX ||
	    (!stuff->enable && stuff->table)) {
		client->errorValue = stuff->table;
		return BadValue;
	}
	if (!stuff->enable) {
		t3d_window_pseudo_forget(ctx->win);
		return Success;
	}
	p = find(ctx->win);
	if (!*p) {
		e = calloc(1, sizeof(*e));
		if (!e)
			return BadAlloc;
		e->win = ctx->win;
		*p = e;
	}
	(*p)->table = stuff->table;
	return Success;
}

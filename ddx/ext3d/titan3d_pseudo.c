/*
 * TITAN-3D 1.1's PseudoColorWindow: the 12-bit pseudo-colour mode of §4.2
 * ("a single pixel memory quadrant can store up to sixteen unique color
 * tables that are selected on a per window basis") for a context's
 * window. The setting belongs to the window and lives in the server, not
 * on the board, since window Ids come and go (xlib_ops hands the fifteen
 * out by priority): before each buffer a context submits, the server
 * loads the register of the Id the window holds then (VIDEO WID_PSEUDO,
 * titan3d_reloc.c), and a window without an Id gets its table written
 * into the packets instead (the host doing what its entry would).
 */
#ifdef HAVE_DIX_CONFIG_H
#include <dix-config.h>
#endif

#include <X11/X.h>
#include <X11/Xproto.h>

#include "dixstruct.h"
#include "misc.h"

#include "titan3d_ctx.h"

int
ProcTitan3DPseudoColorWindow(ClientPtr client)
{
	REQUEST(xTitan3DPseudoColorWindowReq);
	t3d_context *ctx;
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
	t3d_window_pseudo_set(ctx, stuff->enable ? 0x10 | stuff->table : 0);
	return Success;
}

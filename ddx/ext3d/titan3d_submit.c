/*
 * TITAN-3D submission (issue 8): Submit (the command and data buffers in
 * the request) and SubmitShm (in an MIT-SHM segment, the paper's command
 * and data buffers in system memory, §3). Either way the buffers are
 * copied, checked and relocated for the context's window
 * (titan3d_reloc.c), and run on the board after the core drawing queued
 * before them, with the context's registers restored first (other clients
 * share the board). A refused packet ends the buffer with a BadPacket
 * error naming its byte offset; the packets before it have taken effect.
 * The window's damage is reported so that damage-based clients (and the
 * monitor output) see 3D drawing like any other.
 */
#ifdef HAVE_DIX_CONFIG_H
#include <dix-config.h>
#endif

#include <stdlib.h>
#include <string.h>

#include <X11/X.h>
#include <X11/Xproto.h>

#include "dixstruct.h"
#include "misc.h"
#include "regionstr.h"
#include "scrnintstr.h"
#include "windowstr.h"
#include "damage.h"
#include "shmint.h"

#include "titan3d_ctx.h"

/* The window as the checker sees it: origin, extent on the quadrant, its
 * window Id (or 0 when it cannot have one) and its clip boxes. */
static bool
window_target(t3d_context *ctx, t3d_target *t, t3d_rect **boxes_out)
{
	WindowPtr win = ctx->win;
	t3d_rect *boxes;

	memset(t, 0, sizeof(*t));
	memcpy(t->quad, ctx->quad, sizeof(t->quad));
	t->ox = win->drawable.x;
	t->oy = win->drawable.y;
	t->extent.x1 = t->ox < 0 ? 0 : t->ox;
	t->extent.y1 = t->oy < 0 ? 0 : t->oy;
	t->extent.x2 = t->ox + win->drawable.width;
	t->extent.y2 = t->oy + win->drawable.height;
	if (t->extent.x2 > TB_QUAD_W)
		t->extent.x2 = TB_QUAD_W;
	if (t->extent.y2 > TB_QUAD_H)
		t->extent.y2 = TB_QUAD_H;
	t->wid = xo_wid_acquire(win);
	t->pseudo = t3d_window_pseudo(win);
	/* the clip list, also with an Id: Z writes into the shared Z buffer
	 * from another destination are clipped by box (titan3d_reloc.c) */
	{
		int n = RegionNumRects(&win->clipList);
		BoxPtr b = RegionRects(&win->clipList);

		boxes = calloc(n ? (size_t)n : 1, sizeof(*boxes));
		if (!boxes)
			return false;
		for (int i = 0; i < n; i++)
			boxes[i] = (t3d_rect){ b[i].x1, b[i].y1, b[i].x2,
					       b[i].y2 };
		t->boxes = boxes;
		t->nboxes = n;
		*boxes_out = boxes;
	}
	return true;
}

/* The last FENCE among the first n packets of buf. */
static bool
last_fence(const uint32_t *cmd, size_t ncmd, uint32_t n, uint32_t *value)
{
	bool found = false;
	size_t at = 0;

	for (uint32_t i = 0; i < n && at < ncmd; i++) {
		uint32_t len = TB_HDR_LEN(cmd[at]);

		if (TB_HDR_OP(cmd[at]) == TB_OP_FENCE && len >= 2) {
			*value = cmd[at + 1];
			found = true;
		}
		at += len ? len : 1;
	}
	return found;
}

static uint32_t
count_packets(const uint32_t *cmd, size_t ncmd)
{
	uint32_t n = 0;

	for (size_t at = 0; at < ncmd; n++) {
		uint32_t len = TB_HDR_LEN(cmd[at]);

		at += len ? len : 1;
	}
	return n;
}

static void
account(t3d_context *ctx, const tb_stats *a, const tb_stats *b, bool shm)
{
	uint64_t pixels = 0, cycles = 0;

	for (int i = 0; i < TB_NUM_IPES; i++) {
		uint64_t c = b->ipe_cycles[i] - a->ipe_cycles[i];

		pixels += b->ipe_pixels[i] - a->ipe_pixels[i];
		if (c > cycles)
			cycles = c;
	}
	ctx->stat[TITAN3D_CTX_SUBMITS]++;
	ctx->stat[TITAN3D_CTX_SHM_SUBMITS] += shm;
	ctx->stat[TITAN3D_CTX_PACKETS] += b->packets - a->packets;
	ctx->stat[TITAN3D_CTX_PIXELS] += pixels;
	ctx->stat[TITAN3D_CTX_CYCLES] += cycles;
	ctx->stat[TITAN3D_CTX_PAGE_INS] += b->page_ins - a->page_ins;
	ctx->stat[TITAN3D_CTX_PAGE_OUTS] += b->page_outs - a->page_outs;
}

static int
refused(ClientPtr client, t3d_context *ctx, uint32_t offset, const char *msg)
{
	ctx->stat[TITAN3D_CTX_ERRORS]++;
	ctx->last_error_offset = offset;
	snprintf(ctx->last_error, sizeof(ctx->last_error), "%s", msg);
	client->errorValue = offset;
	return t3d_error_base + Titan3DBadPacket;
}

int
t3d_submit(ClientPtr client, t3d_context *ctx, const uint32_t *cmd,
	   size_t ncmd, const void *data, size_t ndata, void *readback,
	   bool shm)
{
	tb_board *board = ctx->ts->board;
	ScreenPtr screen = ctx->win->drawable.pScreen;
	t3d_target t;
	t3d_reloc r;
	t3d_rect *boxes = NULL;
	tb_stats before, after;
	tb_status st = { 0 };
	bool checked, ran;
	uint32_t fence, nrun;
	int rc = Success;

	/* a window Composite redirected to a pixmap is not in pixel memory */
	if ((*screen->GetWindowPixmap)(ctx->win) !=
	    (*screen->GetScreenPixmap)(screen)) {
		client->errorValue = ctx->win->drawable.id;
		return BadMatch;
	}
	if (!window_target(ctx, &t, &boxes))
		return BadAlloc;
	t.swapped = client->swapped;
	t.allow_dma_read = readback != NULL;
	t3d_reloc_init(&r);
	checked = t3d_reloc_run(&r, &t, &ctx->regs, cmd, ncmd, data, ndata);

	/* core drawing queued before this request (and the Id's tag
	 * writes) runs first */
	titan_engine_flush(ctx->ts);
	tb_stats_get(board, &before);
	t3d_tables_restore(ctx);
	ran = tb_submit(board, r.out.cmd, r.out.ncmd, r.out.data, r.out.ndata,
			&st);
	tb_stats_get(board, &after);
	xo_invalidate_regs(&ctx->ts->eng);
	account(ctx, &before, &after, shm);

	nrun = ran ? count_packets(r.out.cmd, r.out.ncmd) : st.packet_index;
	if (r.tables_loaded)
		t3d_tables_record(ctx, &r.out, nrun);
	if (last_fence(r.out.cmd, r.out.ncmd, nrun, &fence))
		ctx->last_fence = fence;
	if (readback) /* the checker kept every read inside ndata */
		for (size_t i = 0; i < r.nreads; i++)
			if ((size_t)r.reads[i].offset + r.reads[i].bytes <= ndata)
				memcpy((uint8_t *)readback + r.reads[i].offset,
				       r.out.data + r.reads[i].offset,
				       r.reads[i].bytes);
	if (ctx->win->viewable && RegionNotEmpty(&ctx->win->clipList))
		DamageDamageRegion(&ctx->win->drawable, &ctx->win->clipList);

	if (!ran)
		rc = refused(client, ctx,
			     t3d_reloc_client_offset(&r, st.packet_index),
			     st.message);
	else if (!checked)
		rc = refused(client, ctx, r.err_offset, r.err);
	t3d_reloc_fini(&r);
	free(boxes);
	return rc;
}

int
ProcTitan3DSubmit(ClientPtr client)
{
	REQUEST(xTitan3DSubmitReq);
	t3d_context *ctx;
	uint64_t words;
	uint32_t *cmd;
	int rc;

	REQUEST_AT_LEAST_SIZE(xTitan3DSubmitReq);
	rc = t3d_context_lookup(client, stuff->context, &ctx);
	if (rc != Success)
		return rc;
	words = bytes_to_int32(sizeof(xTitan3DSubmitReq)) +
		(uint64_t)stuff->numWords + ((uint64_t)stuff->numBytes + 3) / 4;
	if (words != client->req_len)
		return BadLength;
	cmd = (uint32_t *)&stuff[1];
	if (client->swapped)
		SwapLongs((CARD32 *)cmd, stuff->numWords);
	return t3d_submit(client, ctx, cmd, stuff->numWords,
			  cmd + stuff->numWords, stuff->numBytes, NULL, false);
}

int
ProcTitan3DSubmitShm(ClientPtr client)
{
	REQUEST(xTitan3DSubmitShmReq);
	ShmDescPtr shm;
	t3d_context *ctx;
	uint32_t *cmd;
	void *data = NULL, *readback;
	int rc;

	REQUEST_SIZE_MATCH(xTitan3DSubmitShmReq);
	rc = t3d_context_lookup(client, stuff->context, &ctx);
	if (rc != Success)
		return rc;
	rc = dixLookupResourceByType((void **)&shm, stuff->shmseg, ShmSegType,
				     client, DixReadAccess);
	if (rc != Success) {
		client->errorValue = stuff->shmseg;
		return rc;
	}
	if (stuff->cmdOffset % 4 != 0 ||
	    (uint64_t)stuff->cmdOffset + (uint64_t)stuff->numWords * 4 >
	    shm->size) {
		client->errorValue = stuff->cmdOffset;
		return BadValue;
	}
	if ((uint64_t)stuff->dataOffset + stuff->numBytes > shm->size) {
		client->errorValue = stuff->dataOffset;
		return BadValue;
	}
	/* copied first: the client may change the segment meanwhile */
	cmd = malloc(((size_t)stuff->numWords + 1) * 4);
	if (stuff->numBytes)
		data = malloc(stuff->numBytes);
	if (!cmd || (stuff->numBytes && !data)) {
		free(cmd);
		free(data);
		return BadAlloc;
	}
	memcpy(cmd, shm->addr + stuff->cmdOffset, (size_t)stuff->numWords * 4);
	if (stuff->numBytes)
		memcpy(data, shm->addr + stuff->dataOffset, stuff->numBytes);
	if (client->swapped)
		SwapLongs((CARD32 *)cmd, stuff->numWords);
	readback = shm->writable ? shm->addr + stuff->dataOffset : NULL;
	rc = t3d_submit(client, ctx, cmd, stuff->numWords, data,
			stuff->numBytes, readback, true);
	free(cmd);
	free(data);
	return rc;
}

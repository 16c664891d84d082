/*
 * TITAN-3D queries on a context (issue 8): QueryFence (the last FENCE
 * packet of the context that ran), ReadPixels (a rectangle of one of the
 * context's buffers, read back by IOP DMA over the S_bus as the summed-
 * area and radiosity passes of §4.6 and §4.11 need), and
 * GetContextStatistics (its submissions, packets, pixels, board cycles,
 * the page-ins its buffers caused, and the last refused packet's message);
 * and on a screen GetRequestStatistics (the X requests that drew, by type
 * and path, with the RENDER fallbacks' reasons: xlib_ops/xo_reqstats.c).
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
#include "windowstr.h"

#include "titan/cmdbuf.h"
#include "titan3d_ctx.h"
#include "titan3d_ext.h"

int
ProcTitan3DQueryFence(ClientPtr client)
{
	REQUEST(xTitan3DQueryFenceReq);
	xTitan3DQueryFenceReply rep = { .type = X_Reply };
	t3d_context *ctx;
	int rc;

	REQUEST_SIZE_MATCH(xTitan3DQueryFenceReq);
	rc = t3d_context_lookup(client, stuff->context, &ctx);
	if (rc != Success)
		return rc;
	tb_wait(ctx->ts->board); /* the fence is passed once the board ran */
	rep.sequenceNumber = client->sequence;
	rep.lastFence = ctx->last_fence;
	if (client->swapped) {
		swaps(&rep.sequenceNumber);
		swapl(&rep.lastFence);
	}
	WriteToClient(client, sizeof(rep), &rep);
	return Success;
}

/* Reads w x h words of quadrant quad at screen x, y by DMA. */
static bool
dma_read(titan_screen *ts, int quad, int x, int y, int w, int h,
	 uint32_t *out)
{
	tb_cmdbuf cb;
	tb_status st;
	bool ok;

	tb_cmdbuf_init(&cb);
	tb_emit_reg(&cb, TB_REG_SRC_QUAD, (uint32_t)quad);
	tb_emit_dma(&cb, TB_OP_DMA_READ, TB_DMA_2D_UNPACKED, x, y, w, h, 0,
		    (uint32_t)w * 4);
	ok = tb_submit(ts->board, cb.cmd, cb.ncmd, out, (size_t)w * h * 4,
		       &st);
	if (!ok)
		ErrorF("Xtitan: TITAN-3D ReadPixels: %s\n", st.message);
	tb_cmdbuf_fini(&cb);
	xo_invalidate_regs(&ts->eng);
	return ok;
}

int
ProcTitan3DReadPixels(ClientPtr client)
{
	REQUEST(xTitan3DReadPixelsReq);
	xTitan3DReadPixelsReply rep = { .type = X_Reply };
	t3d_context *ctx;
	WindowPtr win;
	uint32_t *px;
	size_t n;
	int rc, x, y, w = stuff->width, h = stuff->height;

	REQUEST_SIZE_MATCH(xTitan3DReadPixelsReq);
	rc = t3d_context_lookup(client, stuff->context, &ctx);
	if (rc != Success)
		return rc;
	if (stuff->buffer >= TITAN3D_BUFFER_COUNT ||
	    ctx->quad[stuff->buffer] < 0) {
		client->errorValue = stuff->buffer;
		return BadValue;
	}
	win = ctx->win;
	x = win->drawable.x + stuff->x;
	y = win->drawable.y + stuff->y;
	/* inside the window and inside the quadrant, as GetImage asks */
	if (stuff->x < 0 || stuff->y < 0 || w < 1 || h < 1 ||
	    stuff->x + w > win->drawable.width ||
	    stuff->y + h > win->drawable.height ||
	    x < 0 || y < 0 || x + w > TB_QUAD_W || y + h > TB_QUAD_H)
		return BadMatch;
	n = (size_t)w * h;
	if (n > TITAN3D_MAX_READ_PIXELS) {
		client->errorValue = (CARD32)n;
		return BadValue;
	}
	px = malloc(n * sizeof(*px));
	if (!px)
		return BadAlloc;
	titan_engine_flush(ctx->ts); /* the pixels drawn before this request */
	if (!dma_read(ctx->ts, ctx->quad[stuff->buffer], x, y, w, h, px)) {
		free(px);
		return BadImplementation;
	}
	rep.sequenceNumber = client->sequence;
	rep.length = (CARD32)n;
	rep.width = (CARD16)w;
	rep.height = (CARD16)h;
	if (client->swapped) {
		swaps(&rep.sequenceNumber);
		swapl(&rep.length);
		swaps(&rep.width);
		swaps(&rep.height);
		SwapLongs(px, n);
	}
	WriteToClient(client, sizeof(rep), &rep);
	WriteToClient(client, (int)(n * sizeof(*px)), px);
	free(px);
	return Success;
}

int
ProcTitan3DGetContextStatistics(ClientPtr client)
{
	REQUEST(xTitan3DGetContextStatisticsReq);
	xTitan3DGetContextStatisticsReply rep = { .type = X_Reply };
	CARD32 words[2 * TITAN3D_CTX_STAT_COUNT + 48];
	size_t msg, nwords;
	t3d_context *ctx;
	int rc;

	REQUEST_SIZE_MATCH(xTitan3DGetContextStatisticsReq);
	rc = t3d_context_lookup(client, stuff->context, &ctx);
	if (rc != Success)
		return rc;
	for (int i = 0; i < TITAN3D_CTX_STAT_COUNT; i++) {
		words[2 * i] = (CARD32)(ctx->stat[i] >> 32);
		words[2 * i + 1] = (CARD32)ctx->stat[i];
	}
	msg = strlen(ctx->last_error);
	nwords = 2 * TITAN3D_CTX_STAT_COUNT + (msg + 3) / 4;
	memset(words + 2 * TITAN3D_CTX_STAT_COUNT, 0,
	       sizeof(words) - 2 * TITAN3D_CTX_STAT_COUNT * sizeof(CARD32));
	memcpy(words + 2 * TITAN3D_CTX_STAT_COUNT, ctx->last_error, msg);

	rep.sequenceNumber = client->sequence;
	rep.length = (CARD32)nwords;
	rep.numCounters = TITAN3D_CTX_STAT_COUNT;
	rep.messageLength = (CARD16)msg;
	rep.lastErrorOffset = ctx->last_error_offset;
	rep.buffers = ctx->buffers;
	if (client->swapped) {
		swaps(&rep.sequenceNumber);
		swapl(&rep.length);
		swaps(&rep.numCounters);
		swaps(&rep.messageLength);
		swapl(&rep.lastErrorOffset);
		swapl(&rep.buffers);
		SwapLongs(words, 2 * TITAN3D_CTX_STAT_COUNT);
	}
	WriteToClient(client, sizeof(rep), &rep);
	WriteToClient(client, (int)(nwords * 4), words);
	return Success;
}

/* Names and reasons are short; a longer one is cut (the reply says how
 * long each is). */
#define TEXT_MAX 255
_Static_assert((int)XO_PATH_COUNT == (int)TITAN3D_PATH_COUNT,
	       "xlib_ops' paths are the protocol's");

static size_t pad4(size_t n)
{
	return (n + 3) & ~(size_t)3;
}

static size_t text_len(const char *t)
{
	size_t n = strlen(t);

	return n > TEXT_MAX ? TEXT_MAX : n;
}

static uint8_t *put_text(uint8_t *p, const char *t, size_t n)
{
	memcpy(p, t, n);
	return p + pad4(n); /* the buffer is zeroed */
}

int
ProcTitan3DGetRequestStatistics(ClientPtr client)
{
	REQUEST(xTitan3DGetRequestStatisticsReq);
	xTitan3DGetRequestStatisticsReply rep = { .type = X_Reply };
	xo_reqreason why[XO_REQSTAT_MAX_REASONS];
	xo_reqstat *rows;
	ScreenPtr screen;
	uint8_t *buf, *p;
	size_t bytes = 0;
	int nrows, nwhy;

	REQUEST_SIZE_MATCH(xTitan3DGetRequestStatisticsReq);
	if (stuff->screen >= screenInfo.numScreens ||
	    !titan_screen_by_index(stuff->screen)) {
		client->errorValue = stuff->screen;
		return BadValue;
	}
	screen = screenInfo.screens[stuff->screen];
	rows = malloc(XO_REQSTAT_MAX_ROWS * sizeof(*rows));
	if (!rows)
		return BadAlloc;
	nrows = xo_reqstats_rows(screen, rows, XO_REQSTAT_MAX_ROWS);
	nwhy = xo_reqstats_reasons(screen, why, XO_REQSTAT_MAX_REASONS);
	for (int k = 0; k < nrows; k++)
		bytes += sz_xTitan3DRequestCount + 8 * XO_PATH_COUNT +
			 pad4(text_len(rows[k].name));
	for (int k = 0; k < nwhy; k++)
		bytes += sz_xTitan3DFallbackReason + pad4(text_len(why[k].why));
	buf = calloc(1, bytes ? bytes : 4);
	if (!buf) {
		free(rows);
		return BadAlloc;
	}
	p = buf;
	for (int k = 0; k < nrows; k++) {
		xTitan3DRequestCount rc = {
			.majorOpcode = rows[k].major,
			.minorOpcode = rows[k].minor,
			.nameLength = (CARD16)text_len(rows[k].name),
		};
		CARD32 *w = (CARD32 *)(p + sz_xTitan3DRequestCount);

		for (int c = 0; c < XO_PATH_COUNT; c++) {
			w[2 * c] = (CARD32)(rows[k].count[c] >> 32);
			w[2 * c + 1] = (CARD32)rows[k].count[c];
		}
		if (client->swapped) {
			SwapLongs(w, 2 * XO_PATH_COUNT);
			swaps(&rc.minorOpcode);
			swaps(&rc.nameLength);
		}
		memcpy(p, &rc, sz_xTitan3DRequestCount);
		p = put_text(p + sz_xTitan3DRequestCount + 8 * XO_PATH_COUNT,
			     rows[k].name, text_len(rows[k].name));
	}
	for (int k = 0; k < nwhy; k++) {
		xTitan3DFallbackReason fr = {
			.majorOpcode = why[k].major,
			.minorOpcode = why[k].minor,
			.textLength = (CARD16)text_len(why[k].why),
			.countHigh = (CARD32)(why[k].count >> 32),
			.countLow = (CARD32)why[k].count,
		};

		if (client->swapped) {
			swaps(&fr.minorOpcode);
			swaps(&fr.textLength);
			swapl(&fr.countHigh);
			swapl(&fr.countLow);
		}
		memcpy(p, &fr, sz_xTitan3DFallbackReason);
		p = put_text(p + sz_xTitan3DFallbackReason, why[k].why,
			     text_len(why[k].why));
	}
	free(rows);

	rep.sequenceNumber = client->sequence;
	rep.length = (CARD32)(bytes / 4);
	rep.numRequests = (CARD16)nrows;
	rep.numPaths = XO_PATH_COUNT;
	rep.numReasons = (CARD16)nwhy;
	if (client->swapped) {
		swaps(&rep.sequenceNumber);
		swapl(&rep.length);
		swaps(&rep.numRequests);
		swaps(&rep.numPaths);
		swaps(&rep.numReasons);
	}
	WriteToClient(client, sizeof(rep), &rep);
	if (bytes)
		WriteToClient(client, (int)bytes, buf);
	free(buf);
	return Success;
}

/*
 * The TITAN-3D extension, first version: QueryVersion, the board's
 * statistics (instructions by opcode, PCE runs, per-IPE pixels and cycles,
 * per-IOP cycles, DMA bytes, quadrant paging, refresh events, fallbacks;
 * §3, §3.3, §6) and the monitor image after the RAMDACs (§3). Every request
 * is checked for its exact length (BadLength) and its screen and rows
 * (BadValue) before anything is read, so a malformed request gets an error
 * and the server goes on serving the others.
 */
#ifdef HAVE_DIX_CONFIG_H
#include <dix-config.h>
#endif

#include <stdlib.h>
#include <string.h>

#include <X11/X.h>
#include <X11/Xproto.h>

#include "dixstruct.h"
#include "extension.h"
#include "extnsionst.h"
#include "misc.h"
#include "os.h"
#include "scrnintstr.h"

#include "titan3dproto.h"
#include "titan3d_ext.h"
#include "titan3d_ctx.h"
#include "../titan.h"

int t3d_error_base;

#define STAT_WORDS (2 * (TITAN3D_STAT_COUNT + TB_OP_COUNT + TB_PCE_COUNT + \
			 2 * TB_NUM_IPES + TB_NUM_IOPS))

static int
lookup_board(ClientPtr client, unsigned screen, titan_screen **out)
{
	titan_screen *ts = NULL;

	if ((int)screen < screenInfo.numScreens)
		ts = titan_screen_by_index((int)screen);
	if (!ts) {
		client->errorValue = screen;
		return BadValue;
	}
	*out = ts;
	return Success;
}

int
ProcTitan3DQueryVersion(ClientPtr client)
{
	xTitan3DQueryVersionReply rep = {
		.type = X_Reply,
		.sequenceNumber = client->sequence,
		.length = 0,
		.majorVersion = TITAN3D_MAJOR_VERSION,
		.minorVersion = TITAN3D_MINOR_VERSION,
	};

	REQUEST_SIZE_MATCH(xTitan3DQueryVersionReq);
	if (client->swapped) {
		swaps(&rep.sequenceNumber);
		swaps(&rep.majorVersion);
		swaps(&rep.minorVersion);
	}
	WriteToClient(client, sizeof(rep), &rep);
	return Success;
}

static CARD32 *
put64(CARD32 *w, uint64_t v)
{
	w[0] = (CARD32)(v >> 32);
	w[1] = (CARD32)v;
	return w + 2;
}

static CARD32 *
put64s(CARD32 *w, const uint64_t *v, int n)
{
	for (int i = 0; i < n; i++)
		w = put64(w, v[i]);
	return w;
}

int
ProcTitan3DGetStatistics(ClientPtr client)
{
	REQUEST(xTitan3DGetStatisticsReq);
	xTitan3DGetStatisticsReply rep = {
		.type = X_Reply,
		.numScalars = TITAN3D_STAT_COUNT,
		.numOpcodes = TB_OP_COUNT,
		.numPces = TB_PCE_COUNT,
		.numIpes = TB_NUM_IPES,
		.numIops = TB_NUM_IOPS,
		.ipeCols = TB_IPE_COLS,
		.ipeRows = TB_IPE_ROWS,
	};
	uint64_t scalar[TITAN3D_STAT_COUNT];
	CARD32 words[STAT_WORDS], *w = words;
	titan_screen *ts;
	tb_stats st;
	int rc;

	REQUEST_SIZE_MATCH(xTitan3DGetStatisticsReq);
	rc = lookup_board(client, stuff->screen, &ts);
	if (rc != Success)
		return rc;

	titan_engine_flush(ts); /* count what is still in the buffer */
	tb_stats_get(ts->board, &st);
	scalar[TITAN3D_STAT_PACKETS] = st.packets;
	scalar[TITAN3D_STAT_ERRORS] = st.errors;
	scalar[TITAN3D_STAT_DMA_BYTES_IN] = st.dma_bytes_in;
	scalar[TITAN3D_STAT_DMA_BYTES_OUT] = st.dma_bytes_out;
	scalar[TITAN3D_STAT_PAGE_INS] = st.page_ins;
	scalar[TITAN3D_STAT_PAGE_OUTS] = st.page_outs;
	scalar[TITAN3D_STAT_REFRESH_EVENTS] = st.refresh_events;
	scalar[TITAN3D_STAT_FALLBACKS] = st.fallbacks;
	scalar[TITAN3D_STAT_SUBMIT_ERRORS] = ts->eng.submit_errors;
	scalar[TITAN3D_STAT_FRAMES] = tb_video_frame_count(ts->board);
	scalar[TITAN3D_STAT_DBE_SWAPS_COPY] = ts->dbe_swaps_copy;
	scalar[TITAN3D_STAT_POST_COPY_PIXELS] = st.post_copy_pixels;
	scalar[TITAN3D_STAT_DBE_SWAPS_SELECT] = ts->dbe_swaps_select;
	scalar[TITAN3D_STAT_PATTERN_LOADS] = st.pattern_loads;
	scalar[TITAN3D_STAT_PATTERN_EVICTIONS] = st.pattern_evictions;
	scalar[TITAN3D_STAT_PATTERN_HITS] = st.pattern_hits;
	w = put64s(w, scalar, TITAN3D_STAT_COUNT);
	w = put64s(w, st.instructions, TB_OP_COUNT);
	w = put64s(w, st.pce_runs, TB_PCE_COUNT);
	w = put64s(w, st.ipe_pixels, TB_NUM_IPES);
	w = put64s(w, st.ipe_cycles, TB_NUM_IPES);
	w = put64s(w, st.iop_cycles, TB_NUM_IOPS);

	rep.sequenceNumber = client->sequence;
	rep.length = STAT_WORDS;
	if (client->swapped) {
		swaps(&rep.sequenceNumber);
		swapl(&rep.length);
		swaps(&rep.numScalars);
		swaps(&rep.numOpcodes);
		swaps(&rep.numPces);
		swaps(&rep.numIpes);
		swaps(&rep.numIops);
		SwapLongs(words, STAT_WORDS);
	}
	WriteToClient(client, sizeof(rep), &rep);
	WriteToClient(client, sizeof(words), words);
	return Success;
}

int
ProcTitan3DResetStatistics(ClientPtr client)
{
	REQUEST(xTitan3DResetStatisticsReq);
	titan_screen *ts;
	int rc;

	REQUEST_SIZE_MATCH(xTitan3DResetStatisticsReq);
	rc = lookup_board(client, stuff->screen, &ts);
	if (rc != Success)
		return rc;
	titan_engine_flush(ts); /* pending work belongs to the old count */
	tb_stats_reset(ts->board);
	xo_reqstats_reset(screenInfo.screens[stuff->screen]);
	ts->eng.submit_errors = 0;
	ts->dbe_swaps_copy = 0;
	ts->dbe_swaps_select = 0;
	return Success;
}

int
ProcTitan3DGetMonitorImage(ClientPtr client)
{
	REQUEST(xTitan3DGetMonitorImageReq);
	xTitan3DGetMonitorImageReply rep = { .type = X_Reply };
	const uint32_t *image;
	titan_screen *ts;
	CARD32 *rows;
	size_t n;
	int rc, width, height;

	REQUEST_SIZE_MATCH(xTitan3DGetMonitorImageReq);
	rc = lookup_board(client, stuff->screen, &ts);
	if (rc != Success)
		return rc;
	width = titan_monitor_width(ts);
	height = ts->args.height;
	if (stuff->numRows < 1 || stuff->numRows > TITAN3D_MAX_IMAGE_ROWS) {
		client->errorValue = stuff->numRows;
		return BadValue;
	}
	if (stuff->firstRow >= height ||
	    stuff->numRows > height - stuff->firstRow) {
		client->errorValue = stuff->firstRow;
		return BadValue;
	}
	image = titan_video_snapshot(ts);
	n = (size_t)stuff->numRows * width;
	rows = image ? malloc(n * sizeof(*rows)) : NULL;
	if (!rows)
		return BadAlloc;
	memcpy(rows, image + (size_t)stuff->firstRow * width,
	       n * sizeof(*rows));

	rep.sequenceNumber = client->sequence;
	rep.length = n;
	rep.width = width;
	rep.height = height;
	rep.firstRow = stuff->firstRow;
	rep.numRows = stuff->numRows;
	if (client->swapped) {
		swaps(&rep.sequenceNumber);
		swapl(&rep.length);
		swaps(&rep.width);
		swaps(&rep.height);
		swaps(&rep.firstRow);
		swaps(&rep.numRows);
		SwapLongs(rows, n);
	}
	WriteToClient(client, sizeof(rep), &rep);
	WriteToClient(client, n * sizeof(*rows), rows);
	free(rows);
	return Success;
}

int
ProcTitan3DDispatch(ClientPtr client)
{
	REQUEST(xReq);

	switch (stuff->data) {
	case X_Titan3DQueryVersion:
		return ProcTitan3DQueryVersion(client);
	case X_Titan3DGetStatistics:
		return ProcTitan3DGetStatistics(client);
	case X_Titan3DResetStatistics:
		return ProcTitan3DResetStatistics(client);
	case X_Titan3DGetMonitorImage:
		return ProcTitan3DGetMonitorImage(client);
	case X_Titan3DGetRequestStatistics:
		return ProcTitan3DGetRequestStatistics(client);
	case X_Titan3DCreateContext:
		return ProcTitan3DCreateContext(client);
	case X_Titan3DDestroyContext:
		return ProcTitan3DDestroyContext(client);
	case X_Titan3DSubmit:
		return ProcTitan3DSubmit(client);
	case X_Titan3DSubmitShm:
		return ProcTitan3DSubmitShm(client);
	case X_Titan3DQueryFence:
		return ProcTitan3DQueryFence(client);
	case X_Titan3DReadPixels:
		return ProcTitan3DReadPixels(client);
	case X_Titan3DGetContextStatistics:
		return ProcTitan3DGetContextStatistics(client);
	case X_Titan3DPseudoColorWindow:
		return ProcTitan3DPseudoColorWindow(client);
	default:
		return BadRequest;
	}
}

static void
titan3d_add_extension(void)
{
	ExtensionEntry *ext = AddExtension(TITAN3D_NAME, 0, TITAN3D_NUM_ERRORS,
					   ProcTitan3DDispatch,
					   SProcTitan3DDispatch, NULL,
					   StandardMinorOpcode);

	if (!ext) {
		ErrorF("Xtitan: cannot add the %s extension\n", TITAN3D_NAME);
		return;
	}
	t3d_error_base = ext->errorBase;
	if (!t3d_contexts_init())
		ErrorF("Xtitan: %s: cannot create the context resource type\n",
		       TITAN3D_NAME);
}

/* Puts TITAN-3D on the server's extension list, once: the list outlives
 * server resets, and InitExtensions runs it every generation. */
void
titan3d_extension_init(void)
{
	static const ExtensionModule module = {
		titan3d_add_extension, TITAN3D_NAME, NULL
	};
	static bool listed;

	if (!listed)
		LoadExtensionList(&module, 1, TRUE);
	listed = true;
}

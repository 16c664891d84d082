/*
 * TITAN-3D for clients of the other byte order: each request's fields are
 * swapped in place, after its length has been checked, then the native
 * handler runs; replies are swapped there, on client->swapped.
 */
#ifdef HAVE_DIX_CONFIG_H
#include <dix-config.h>
#endif

#include <X11/X.h>
#include <X11/Xproto.h>

#include "dixstruct.h"
#include "misc.h"

#include "titan3dproto.h"
#include "titan3d_ext.h"
#include "titan3d_ctx.h"

static int
SProcTitan3DQueryVersion(ClientPtr client)
{
	REQUEST(xTitan3DQueryVersionReq);

	swaps(&stuff->length);
	REQUEST_SIZE_MATCH(xTitan3DQueryVersionReq);
	swaps(&stuff->majorVersion);
	swaps(&stuff->minorVersion);
	return ProcTitan3DQueryVersion(client);
}

static int
SProcTitan3DGetStatistics(ClientPtr client)
{
	REQUEST(xTitan3DGetStatisticsReq);

	swaps(&stuff->length);
	REQUEST_SIZE_MATCH(xTitan3DGetStatisticsReq);
	swaps(&stuff->screen);
	return ProcTitan3DGetStatistics(client);
}

static int
SProcTitan3DResetStatistics(ClientPtr client)
{
	REQUEST(xTitan3DResetStatisticsReq);

	swaps(&stuff->length);
	REQUEST_SIZE_MATCH(xTitan3DResetStatisticsReq);
	swaps(&stuff->screen);
	return ProcTitan3DResetStatistics(client);
}

static int
SProcTitan3DGetRequestStatistics(ClientPtr client)
{
	REQUEST(xTitan3DGetRequestStatisticsReq);

	swaps(&stuff->length);
	REQUEST_SIZE_MATCH(xTitan3DGetRequestStatisticsReq);
	swaps(&stuff->screen);
	return ProcTitan3DGetRequestStatistics(client);
}

static int
SProcTitan3DGetMonitorImage(ClientPtr client)
{
	REQUEST(xTitan3DGetMonitorImageReq);

	swaps(&stuff->length);
	REQUEST_SIZE_MATCH(xTitan3DGetMonitorImageReq);
	swaps(&stuff->screen);
	swaps(&stuff->firstRow);
	swaps(&stuff->numRows);
	return ProcTitan3DGetMonitorImage(client);
}

static int
SProcTitan3DCreateContext(ClientPtr client)
{
	REQUEST(xTitan3DCreateContextReq);

	swaps(&stuff->length);
	REQUEST_SIZE_MATCH(xTitan3DCreateContextReq);
	swapl(&stuff->context);
	swapl(&stuff->window);
	swapl(&stuff->buffers);
	return ProcTitan3DCreateContext(client);
}

static int
SProcTitan3DDestroyContext(ClientPtr client)
{
	REQUEST(xTitan3DDestroyContextReq);

	swaps(&stuff->length);
	REQUEST_SIZE_MATCH(xTitan3DDestroyContextReq);
	swapl(&stuff->context);
	return ProcTitan3DDestroyContext(client);
}

/* The command words are swapped by ProcTitan3DSubmit (on
 * client->swapped) once their count is checked against the length. */
static int
SProcTitan3DSubmit(ClientPtr client)
{
	REQUEST(xTitan3DSubmitReq);

	swaps(&stuff->length);
	REQUEST_AT_LEAST_SIZE(xTitan3DSubmitReq);
	swapl(&stuff->context);
	swapl(&stuff->numWords);
	swapl(&stuff->numBytes);
	return ProcTitan3DSubmit(client);
}

static int
SProcTitan3DSubmitShm(ClientPtr client)
{
	REQUEST(xTitan3DSubmitShmReq);

	swaps(&stuff->length);
	REQUEST_SIZE_MATCH(xTitan3DSubmitShmReq);
	swapl(&stuff->context);
	swapl(&stuff->shmseg);
	swapl(&stuff->cmdOffset);
	swapl(&stuff->numWords);
	swapl(&stuff->dataOffset);
	swapl(&stuff->numBytes);
	return ProcTitan3DSubmitShm(client);
}

static int
SProcTitan3DQueryFence(ClientPtr client)
{
	REQUEST(xTitan3DQueryFenceReq);

	swaps(&stuff->length);
	REQUEST_SIZE_MATCH(xTitan3DQueryFenceReq);
	swapl(&stuff->context);
	return ProcTitan3DQueryFence(client);
}

static int
SProcTitan3DReadPixels(ClientPtr client)
{
	REQUEST(xTitan3DReadPixelsReq);

	swaps(&stuff->length);
	REQUEST_SIZE_MATCH(xTitan3DReadPixelsReq);
	swapl(&stuff->context);
	swaps(&stuff->buffer);
	swaps(&stuff->x);
	swaps(&stuff->y);
	swaps(&stuff->width);
	swaps(&stuff->height);
	return ProcTitan3DReadPixels(client);
}

static int
SProcTitan3DGetContextStatistics(ClientPtr client)
{
	REQUEST(xTitan3DGetContextStatisticsReq);

	swaps(&stuff->length);
	REQUEST_SIZE_MATCH(xTitan3DGetContextStatisticsReq);
	swapl(&stuff->context);
	return ProcTitan3DGetContextStatistics(client);
}

static int
SProcTitan3DPseudoColorWindow(ClientPtr client)
{
	REQUEST(xTitan3DPseudoColorWindowReq);

	swaps(&stuff->length);
	REQUEST_SIZE_MATCH(xTitan3DPseudoColorWindowReq);
	swapl(&stuff->context);
	return ProcTitan3DPseudoColorWindow(client);
}

int
SProcTitan3DDispatch(ClientPtr client)
{
	REQUEST(xReq);

	switch (stuff->data) {
	case X_Titan3DQueryVersion:
		return SProcTitan3DQueryVersion(client);
	case X_Titan3DGetStatistics:
		return SProcTitan3DGetStatistics(client);
	case X_Titan3DResetStatistics:
		return SProcTitan3DResetStatistics(client);
	case X_Titan3DGetMonitorImage:
		return SProcTitan3DGetMonitorImage(client);
	case X_Titan3DGetRequestStatistics:
		return SProcTitan3DGetRequestStatistics(client);
	case X_Titan3DCreateContext:
		return SProcTitan3DCreateContext(client);
	case X_Titan3DDestroyContext:
		return SProcTitan3DDestroyContext(client);
	case X_Titan3DSubmit:
		return SProcTitan3DSubmit(client);
	case X_Titan3DSubmitShm:
		return SProcTitan3DSubmitShm(client);
	case X_Titan3DQueryFence:
		return SProcTitan3DQueryFence(client);
	case X_Titan3DReadPixels:
		return SProcTitan3DReadPixels(client);
	case X_Titan3DGetContextStatistics:
		return SProcTitan3DGetContextStatistics(client);
	case X_Titan3DPseudoColorWindow:
		return SProcTitan3DPseudoColorWindow(client);
	default:
		return BadRequest;
	}
}

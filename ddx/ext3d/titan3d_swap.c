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
	default:
		return BadRequest;
	}
}

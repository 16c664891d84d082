/*
 * The TITAN-STEREO extension's requests (proto/titanstereoproto.h): how a
 * client draws each eye of the stereo video mode (§3). The left eye is a
 * window itself; CreateEyeBuffer names its right eye, a drawable taking
 * core drawing and GetImage like DBE's back buffers (titan_stereo.c keeps
 * it and shows it). Byte-swapped clients are served.
 */
#ifdef HAVE_DIX_CONFIG_H
#include <dix-config.h>
#endif

#include "dixstruct.h"
#include "extnsionst.h"
#include "resource.h"
#include "windowstr.h"

#include "titanstereoproto.h"
#include "titan.h"

static int
proc_query_version(ClientPtr client)
{
	xTitanStereoQueryVersionReply rep = {
		.type = X_Reply,
		.sequenceNumber = client->sequence,
		.majorVersion = TITANSTEREO_MAJOR_VERSION,
		.minorVersion = TITANSTEREO_MINOR_VERSION,
		.stereo = titan_opts.stereo,
		.view = (CARD8)titan_opts.stereo_view,
	};

	REQUEST_SIZE_MATCH(xTitanStereoQueryVersionReq);
	if (client->swapped) {
		swaps(&rep.sequenceNumber);
		swaps(&rep.majorVersion);
		swaps(&rep.minorVersion);
	}
	WriteToClient(client, sizeof(rep), &rep);
	return Success;
}

static int
proc_create_eye_buffer(ClientPtr client)
{
	REQUEST(xTitanStereoCreateEyeBufferReq);
	WindowPtr win;
	int rc;

	REQUEST_SIZE_MATCH(xTitanStereoCreateEyeBufferReq);
	rc = dixLookupWindow(&win, stuff->window, client, DixWriteAccess);
	if (rc != Success)
		return rc;
	LEGAL_NEW_RESOURCE(stuff->buffer, client);
	return titan_stereo_create(client, win, stuff->buffer);
}

static int
proc_destroy_eye_buffer(ClientPtr client)
{
	REQUEST(xTitanStereoDestroyEyeBufferReq);
	void *eye;
	int rc;

	REQUEST_SIZE_MATCH(xTitanStereoDestroyEyeBufferReq);
	rc = dixLookupResourceByType(&eye, stuff->buffer,
				     titan_stereo_eye_type, client,
				     DixDestroyAccess);
	if (rc != Success) {
		client->errorValue = stuff->buffer;
		return rc == BadValue ? BadDrawable : rc;
	}
	FreeResource(stuff->buffer, RT_NONE);
	return Success;
}

static int
proc_dispatch(ClientPtr client)
{
	REQUEST(xReq);

	switch (stuff->data) {
	case X_TitanStereoQueryVersion:
		return proc_query_version(client);
	case X_TitanStereoCreateEyeBuffer:
		return proc_create_eye_buffer(client);
	case X_TitanStereoDestroyEyeBuffer:
		return proc_destroy_eye_buffer(client);
	default:
		return BadRequest;
	}
}

/* The requests' fields in the server's byte order, then as above. */
static int
sproc_query_version(ClientPtr client)
{
	REQUEST(xTitanStereoQueryVersionReq);

	REQUEST_SIZE_MATCH(xTitanStereoQueryVersionReq);
	swaps(&stuff->majorVersion);
	swaps(&stuff->minorVersion);
	return proc_query_version(client);
}

static int
sproc_create_eye_buffer(ClientPtr client)
{
	REQUEST(xTitanStereoCreateEyeBufferReq);

	REQUEST_SIZE_MATCH(xTitanStereoCreateEyeBufferReq);
	swapl(&stuff->window);
	swapl(&stuff->buffer);
	return proc_create_eye_buffer(client);
}

static int
sproc_destroy_eye_buffer(ClientPtr client)
{
	REQUEST(xTitanStereoDestroyEyeBufferReq);

	REQUEST_SIZE_MATCH(xTitanStereoDestroyEyeBufferReq);
	swapl(&stuff->buffer);
	return proc_destroy_eye_buffer(client);
}

static int
sproc_dispatch(ClientPtr client)
{
	REQUEST(xReq);

	swaps(&stuff->length);
	switch (stuff->data) {
	case X_TitanStereoQueryVersion:
		return sproc_query_version(client);
	case X_TitanStereoCreateEyeBuffer:
		return sproc_create_eye_buffer(client);
	case X_TitanStereoDestroyEyeBuffer:
		return sproc_destroy_eye_buffer(client);
	default:
		return BadRequest;
	}
}

static void
add_extension(void)
{
	/* a drawable class, as DBE's back buffer names, so core requests
	 * and GetImage take the eye buffer's id */
	titan_stereo_eye_type = CreateNewResourceType(titan_stereo_eye_delete,
						      "TitanStereoEyeBuffer");
	if (!titan_stereo_eye_type) {
		ErrorF("Xtitan: %s: cannot create the eye buffer resource "
		       "type\n", TITANSTEREO_NAME);
		return;
	}
	titan_stereo_eye_type |= RC_DRAWABLE;
	if (!AddExtension(TITANSTEREO_NAME, 0, 0, proc_dispatch,
			  sproc_dispatch, NULL, StandardMinorOpcode))
		ErrorF("Xtitan: cannot add the %s extension\n",
		       TITANSTEREO_NAME);
}

/* On the extension list once; InitExtensions runs it every generation. */
void
titan_stereo_extension_init(void)
{
	static const ExtensionModule module = {
		add_extension, TITANSTEREO_NAME, NULL
	};
	static bool listed;

	if (!listed)
		LoadExtensionList(&module, 1, TRUE);
	listed = true;
}

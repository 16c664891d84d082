/*
 * RandR: one output ("screen") on one CRTC showing the one mode the board's
 * video timing generator runs (§3). The display quadrant has a fixed size,
 * so unlike Xvfb the screen cannot be resized; clients that query RandR see
 * the same single mode and gamma size they see on Xvfb.
 */
#ifdef HAVE_DIX_CONFIG_H
#include <dix-config.h>
#endif

#include <stdio.h>
#include <string.h>

#include "randrstr.h"
#include "scrnintstr.h"

#include "titan.h"

static Bool
titan_rr_get_info(ScreenPtr screen, Rotation *rotations)
{
	*rotations = RR_Rotate_0;
	return TRUE;
}

static Bool
titan_rr_crtc_set(ScreenPtr screen, RRCrtcPtr crtc, RRModePtr mode, int x,
		  int y, Rotation rotation, int noutputs, RROutputPtr *outputs)
{
	if (mode && (mode->mode.width != screen->width ||
		     mode->mode.height != screen->height))
		return FALSE; /* the timing generator has one mode */
	return RRCrtcNotify(crtc, mode, x, y, rotation, NULL, noutputs,
			    outputs);
}

static Bool
titan_rr_validate_mode(ScreenPtr screen, RROutputPtr output, RRModePtr mode)
{
	return mode->mode.width == screen->width &&
	       mode->mode.height == screen->height;
}

Bool
titan_randr_init(ScreenPtr screen)
{
	rrScrPrivPtr rp;
	xRRModeInfo info;
	char name[32];
	RRModePtr mode;
	RRCrtcPtr crtc;
	RROutputPtr output;

	if (!RRScreenInit(screen))
		return FALSE;
	rp = rrGetScrPriv(screen);
	rp->rrGetInfo = titan_rr_get_info;
	rp->rrCrtcSet = titan_rr_crtc_set;
	rp->rrOutputValidateMode = titan_rr_validate_mode;
	RRScreenSetSizeRange(screen, screen->width, screen->height,
			     screen->width, screen->height);

	snprintf(name, sizeof(name), "%dx%d", screen->width, screen->height);
	memset(&info, 0, sizeof(info));
	info.width = screen->width;
	info.height = screen->height;
	info.nameLength = strlen(name);
	mode = RRModeGet(&info, name);
	if (!mode)
		return FALSE;
	crtc = RRCrtcCreate(screen, NULL);
	if (!crtc)
		return FALSE;
	RRCrtcGammaSetSize(crtc, 256);
	output = RROutputCreate(screen, "screen", 6, NULL);
	if (!output || !RROutputSetClones(output, NULL, 0) ||
	    !RROutputSetModes(output, &mode, 1, 0) ||
	    !RROutputSetCrtcs(output, &crtc, 1) ||
	    !RROutputSetConnection(output, RR_Connected))
		return FALSE;
	return RRCrtcNotify(crtc, mode, 0, 0, RR_Rotate_0, NULL, 1, &output);
}

/*
 * Window Ids (§4.4 "clip mask"): the 4-bit tag a window holds in the tag
 * plane. Not assigned yet: every window reports -1 and is clipped by one
 * packet per clip box (always correct); the RAMDAC table select then uses
 * the default table for all windows.
 */
#include "xo_priv.h"

Bool xo_wid_init(ScreenPtr screen)
{
	xo_scr(screen)->use_wids = FALSE;
	return TRUE;
}

int xo_window_id(WindowPtr win)
{
	int *wid = dixLookupPrivate(&win->devPrivates, &xo_window_key_rec);

	/* window privates start zeroed: 0 is "no Id" (tag 0) */
	return *wid > 0 ? *wid : -1;
}

int xo_gc_wid(GCPtr gc, DrawablePtr d)
{
	return 0;
}

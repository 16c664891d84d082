/*
 * Window Ids (§4.4 "clip mask"): the 4-bit tag a window holds in the tag
 * plane. Not assigned yet: no window holds an Id (the window private stays
 * 0, "no Id"), so every window is clipped by one packet per clip box,
 * which is always correct, and the RAMDACs use the default table select.
 */
#include "xo_priv.h"

int xo_window_id(WindowPtr win)
{
	int *wid = dixLookupPrivate(&win->devPrivates, &xo_window_key_rec);

	return *wid > 0 ? *wid : -1;
}

/*
 * The DOUBLE-BUFFER extension (§3.2 draw and display buffers, §5): the
 * xorg-server's DBE with mi's back buffers, which live in system memory
 * (as pixmaps) and reach the window at each swap as an IOP DMA copy
 * (xlib_ops' pixmap-to-window copy); the video refresh's post-rendering
 * copy then moves the new front to the display buffer, so the monitor
 * never shows a half-drawn frame (tests/video/dbeanim.c). This file counts
 * the windows swapped (the statistics' "DBE swaps by copy"), wrapping the
 * per-screen SwapBuffers that DbeExtensionInit set up after the screens.
 *
 * Approximates: swaps are always copies, with 1M VRAM too; the board's
 * display-buffer select per window Id (the attribute table, hwemu/video.c)
 * is not used by DBE yet.
 */
#ifdef HAVE_DIX_CONFIG_H
#include <dix-config.h>
#endif

#include "scrnintstr.h"
#include "dbestruct.h"
#include "midbe.h"

#include "titan.h"

static int
titan_dbe_swap(ClientPtr client, int *nwin, DbeSwapInfoPtr info)
{
	ScreenPtr screen = info[0].pWindow->drawable.pScreen;
	titan_screen *ts = titan_screen_get(screen);
	int before = *nwin, rc;

	rc = (*ts->dbe_swap)(client, nwin, info);
	if (rc == Success && *nwin < before)
		ts->dbe_swaps_copy += (uint64_t)(before - *nwin);
	return rc;
}

void
titan_dbe_hook(ScreenPtr screen)
{
	titan_screen *ts = titan_screen_get(screen);
	DbeScreenPrivPtr dsp;

	if (ts->dbe_hooked)
		return;
	ts->dbe_hooked = true;
	if (!dixPrivateKeyRegistered(dbeScreenPrivKey))
		return; /* no DOUBLE-BUFFER extension in this server */
	dsp = DBE_SCREEN_PRIV(screen);
	if (!dsp || !dsp->SwapBuffers)
		return;
	ts->dbe_swap = dsp->SwapBuffers;
	dsp->SwapBuffers = titan_dbe_swap;
}

void
titan_dbe_unhook(ScreenPtr screen)
{
	titan_screen *ts = titan_screen_get(screen);

	/* DBE's per-screen state is freed with the screen generation */
	ts->dbe_hooked = false;
	ts->dbe_swap = NULL;
}

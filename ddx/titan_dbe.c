/*
 * The DOUBLE-BUFFER extension (§3.2 draw and display buffers, §5): the
 * xorg-server's DBE with mi's back buffers, which live in system memory
 * (as pixmaps, drawn by fb like every pixmap) and reach the window at each
 * swap as an IOP DMA copy (xlib_ops' pixmap-to-window copy), so the
 * window's contents in the draw buffer are always the X front buffer, and
 * the swap actions are mi's, exactly as on the stock Xvfb.
 *
 * What the monitor shows (docs/video.md):
 * - 256K VRAM (one display quadrant): the refresh's post-rendering copy
 *   moves the new front to the display buffer: a swap by copy.
 * - 1M VRAM (four display quadrants): a swap by select. The window's Id
 *   shows display buffer 0 or 2 (the flip buffer, a logical quadrant fixed
 *   there) and the swap flips it: after mi's copy into the draw buffer,
 *   an area copy of the window's box (or a VIDEO post copy for buffer
 *   0) moves the new frame into the buffer the Id does not
 *   show, and a WID_ATTR packet selects that buffer. The refresh's post
 *   copy keeps writing each pixel into the buffer its Id selects too
 *   (hwemu/video.c), so later drawing in the window, a move or a resize
 *   reach the monitor; a window that loses its Id shows buffer 0 again.
 *   Windows without an Id (none free), unviewable or stereo windows, and
 *   a flip buffer that cannot be had, swap by copy.
 * Both kinds are counted (the statistics' DBE swaps by copy / by select).
 */
#ifdef HAVE_DIX_CONFIG_H
#include <dix-config.h>
#endif

#include <string.h>

#include "scrnintstr.h"
#include "windowstr.h"
#include "dbestruct.h"
#include "midbe.h"

#include "titan/cmdbuf.h"
#include "titan.h"

#define FLIP_BUFFER 2 /* the display quadrant a flipped Id shows */

/* The window's pixels (border included, as its Id's tags) on the screen. */
static bool
window_box(titan_screen *ts, WindowPtr win, BoxRec *box)
{
	BoxPtr e = RegionExtents(&win->borderClip);

	box->x1 = max(e->x1, 0);
	box->y1 = max(e->y1, 0);
	box->x2 = min(e->x2, ts->args.width);
	box->y2 = min(e->y2, ts->args.height);
	return box->x1 < box->x2 && box->y1 < box->y2;
}

/* The frame mi just copied into the draw buffer goes into the display
 * buffer win's Id does not show, and the Id's entry selects it (§3.2). */
static bool
swap_by_select(titan_screen *ts, WindowPtr win)
{
	tb_cmdbuf *cb = &ts->eng.cb;
	int wid, hidden, quad = -1;
	BoxRec b;

	if (titan_opts.vram != TB_VRAM_1M || !win->viewable ||
	    titan_stereo_window(ts, win) || !window_box(ts, win, &b))
		return false;
	wid = xo_wid_acquire(win);
	if (wid < 0)
		return false;
	hidden = titan_video_wid_buffer(ts, wid, win) == FLIP_BUFFER
		? 0 : FLIP_BUFFER;
	if (hidden == FLIP_BUFFER) {
		quad = titan_video_display_quad(ts, FLIP_BUFFER);
		if (quad < 0)
			return false;
	}
	tb_emit_reg(cb, TB_REG_SRC_QUAD, (uint32_t)ts->rgba_quad);
	if (hidden == FLIP_BUFFER) {
		/* the post-rendering copy of the window's box (§5), data
		 * only. Not under the Id's clip mask: the other pixels of
		 * the box get the draw buffer's words, which is what the
		 * next refresh writes into the buffer their Ids show (and
		 * the unclipped copy costs the board and the host half) */
		tb_emit_reg(cb, TB_REG_DST_QUAD, (uint32_t)quad);
		tb_emit_reg(cb, TB_REG_CLIP_MODE, TB_CLIP_NONE);
		tb_emit_reg(cb, TB_REG_WRITE_EN, TB_WE_DATA);
		tb_emit_reg(cb, TB_REG_ROP, 3 /* GXcopy */);
		tb_emit_reg(cb, TB_REG_PLANEMASK, 0xffffffffu);
		tb_emit_copy_area(cb, b.x1, b.y1, b.x1, b.y1, b.x2 - b.x1,
				  b.y2 - b.y1);
	} else {
		/* buffer 0 holds every pixel's word as the draw buffer has
		 * it (the post copy's default target) */
		tb_emit_post_copy(cb, b.x1, b.y1, b.x1, b.y1, b.x2 - b.x1,
				  b.y2 - b.y1);
	}
	xo_invalidate_regs(&ts->eng);
	ts->wid_display[wid] = (uint8_t)hidden;
	ts->wid_display_window[wid] = win;
	titan_cmap_reload_wid(win->drawable.pScreen, wid);
	return true;
}

static int
titan_dbe_swap(ClientPtr client, int *nwin, DbeSwapInfoPtr info)
{
	WindowPtr win = info[0].pWindow;
	titan_screen *ts = titan_screen_get(win->drawable.pScreen);
	int before = *nwin, rc;

	/* mi swaps info[0] (the X front in the draw buffer, the swap
	 * action on the back buffer) and takes it off the list */
	rc = (*ts->dbe_swap)(client, nwin, info);
	if (rc != Success || *nwin >= before)
		return rc;
	if (swap_by_select(ts, win))
		ts->dbe_swaps_select++;
	else
		ts->dbe_swaps_copy++;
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
	/* the next generation's windows start on buffer 0 (titan_cmap.c
	 * reloads every Id's entry at screen init) */
	memset(ts->wid_display, 0, sizeof(ts->wid_display));
	memset(ts->wid_right_on, 0, sizeof(ts->wid_right_on));
	memset(ts->wid_display_window, 0, sizeof(ts->wid_display_window));
}

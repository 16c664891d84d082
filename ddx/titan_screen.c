/*
 * The screen is the board (§3): the root window and every window live in
 * the board's rgba quadrant, pinned in pixel memory so that its 32-bit data
 * plane doubles as fb's screen pixmap (1280 words a row, 32 bpp, depth 24).
 * A z quadrant is allocated horizontally aligned with it (§3.2) for the 3D
 * requests. xlib_ops then routes every core drawing request on a window
 * through engine packets; fb touches the quadrant only inside xlib_ops'
 * counted fallbacks. The block handler submits the pending packets.
 */
#ifdef HAVE_DIX_CONFIG_H
#include <dix-config.h>
#endif

#include <stdlib.h>
#include <string.h>

#include "fb.h"
#include "mi.h"
#include "micmap.h"
#include "miline.h"
#include "mipointer.h"
#include "picturestr.h"
#include "scrnintstr.h"

#include "titan/cmdbuf.h"
#include "titan.h"

static titan_screen screens[TITAN_MAX_SCREENS];

titan_screen *
titan_screen_by_index(int index)
{
	if (index < 0 || index >= TITAN_MAX_SCREENS || !screens[index].board)
		return NULL;
	return &screens[index];
}

titan_screen *
titan_screen_get(ScreenPtr screen)
{
	return &screens[screen->myNum];
}

#ifdef TITAN_PLANTED_OVERREAD
/* meson -Dplanted_overread=true, test only: one byte read past a heap
 * block at every flush, which the sanitized tests must report. */
static void
planted_overread(void)
{
	char *p = malloc(16);
	volatile char c;

	if (!p)
		return;
	memset(p, 0, 16);
	c = p[16];
	(void)c;
	free(p);
}
#endif

void
titan_engine_flush(titan_screen *ts)
{
#ifdef TITAN_PLANTED_OVERREAD
	planted_overread();
#endif
	xo_flush(&ts->eng);
}

/* Creates the board and its screen quadrants once; they outlive resets. */
static bool
board_open(titan_screen *ts)
{
	tb_config cfg;
	char err[256];

	tb_config_defaults(&cfg);
	cfg.vram = titan_opts.vram;
	cfg.width = ts->args.width;
	cfg.height = ts->args.height;
	cfg.refresh_hz = titan_opts.refresh_hz;
	if (titan_opts.path_given)
		cfg.path = titan_opts.path;

	ts->board = tb_board_create(&cfg, err, sizeof(err));
	if (!ts->board) {
		ErrorF("Xtitan: screen %d: cannot create the board: %s\n",
		       ts->index, err);
		return false;
	}
	ts->rgba_quad = tb_quadrant_alloc(ts->board, TB_QUAD_RGBA, -1, err,
					  sizeof(err));
	if (ts->rgba_quad < 0 || !tb_quadrant_pin(ts->board, ts->rgba_quad,
						  true)) {
		ErrorF("Xtitan: screen %d: cannot place the screen in an "
		       "rgba quadrant: %s\n", ts->index,
		       ts->rgba_quad < 0 ? err : "no quadrant can be pinned");
		return false;
	}
	ts->z_quad = tb_quadrant_alloc(ts->board, TB_QUAD_Z, ts->rgba_quad,
				       err, sizeof(err));
	if (ts->z_quad < 0) {
		ErrorF("Xtitan: screen %d: cannot allocate the z quadrant: "
		       "%s\n", ts->index, err);
		return false;
	}
	tb_cmdbuf_init(&ts->eng.cb);
	ts->eng.board = ts->board;
	ts->eng.rgba_quad = ts->rgba_quad;
	ts->eng.wid_changed = titan_cmap_wid_changed;
	ts->t0_ns = titan_host_ns();
	tb_video_set_auto_post(ts->board, ts->rgba_quad, true);

	if (titan_opts.monitor != TITAN_MONITOR_NONE &&
	    !titan_monitor_open(&ts->monitor, titan_opts.monitor,
				titan_opts.fbdir, ts->index, ts->args.width,
				ts->args.height))
		return false;
	return true;
}

void
titan_screens_give_up(void)
{
	for (int i = 0; i < TITAN_MAX_SCREENS; i++) {
		titan_screen *ts = &screens[i];

		titan_monitor_close(&ts->monitor);
		if (ts->board) {
			tb_cmdbuf_fini(&ts->eng.cb);
			tb_board_destroy(ts->board);
			ts->board = NULL;
		}
		free(ts->scan);
		ts->scan = NULL;
	}
}

static void
titan_block_handler(ScreenPtr screen, void *timeout)
{
	titan_screen *ts = titan_screen_get(screen);

	screen->BlockHandler = ts->block_handler;
	(*screen->BlockHandler)(screen, timeout);
	ts->block_handler = screen->BlockHandler;
	screen->BlockHandler = titan_block_handler;
	/* after the wrapped handlers: the sprite redraws the cursor there */
	titan_engine_flush(ts);
	titan_dbe_hook(screen); /* once: DBE initialises after the screens */
}

static Bool
titan_close_screen(ScreenPtr screen)
{
	titan_screen *ts = titan_screen_get(screen);

	titan_video_stop(ts);
	titan_engine_flush(ts);
	titan_cmap_screen_fini(screen);
	titan_stereo_screen_fini(screen);
	titan_window_bpp_fini(screen);
	titan_render_guard_fini(screen);
	titan_dbe_unhook(screen);
	screen->BlockHandler = ts->block_handler;
	screen->CloseScreen = ts->close_screen;
	/* fb's CloseScreen does not free the screen pixmap it created */
	if (screen->devPrivate)
		(*screen->DestroyPixmap)(screen->devPrivate);
	screen->devPrivate = NULL;
	return (*screen->CloseScreen)(screen);
}

static Bool
titan_cursor_off_screen(ScreenPtr *screen, int *x, int *y)
{
	return FALSE;
}

static void
titan_cross_screen(ScreenPtr screen, Bool entering)
{
}

static miPointerScreenFuncRec titan_pointer_funcs = {
	titan_cursor_off_screen,
	titan_cross_screen,
	miPointerWarpCursor,
};

Bool
titan_screen_init(ScreenPtr screen, int argc, char **argv)
{
	titan_screen *ts = &screens[screen->myNum];
	int dpi = monitorResolution ? monitorResolution : 100;
	uint32_t *bits;
	int cc;
	Bool ok;

	ts->index = screen->myNum;
	ts->args = titan_opts.screen[screen->myNum];
	if (!ts->board && !board_open(ts))
		return FALSE;

	/* Pinned: the pointer stays valid; fb writes through it only in
	 * xlib_ops' counted fallbacks (tb_prepare_access). */
	bits = (uint32_t *)tb_quadrant_data(ts->board, ts->rgba_quad);

	if (!titan_visuals_init())
		return FALSE;
	if (!miSetPixmapDepths())
		return FALSE;
	cc = titan_visuals_hide_cc();
	ok = fbScreenInit(screen, bits, ts->args.width, ts->args.height,
			  dpi, dpi, TB_QUAD_W, 32);
	titan_visuals_restore_cc(cc);
	if (!ok)
		return FALSE;
	if (titan_opts.render && !fbPictureInit(screen, NULL, 0))
		return FALSE;
	titan_window_bpp_init(screen);
	titan_render_guard_init(screen);
	if (!xo_screen_init(screen, &ts->eng))
		return FALSE;
	if (!titan_randr_init(screen))
		return FALSE;
	if (!titan_cmap_screen_init(screen))
		return FALSE;
	if (!titan_stereo_screen_init(screen))
		return FALSE;
	if (!miDCInitialize(screen, &titan_pointer_funcs))
		return FALSE;

	screen->blackPixel = ts->args.black_pixel;
	screen->whitePixel = ts->args.white_pixel;
	if (!fbCreateDefColormap(screen))
		return FALSE;
	miSetZeroLineBias(screen, ts->args.line_bias);

	ts->close_screen = screen->CloseScreen;
	screen->CloseScreen = titan_close_screen;
	ts->block_handler = screen->BlockHandler;
	screen->BlockHandler = titan_block_handler;

	titan_video_start(ts);
	return TRUE;
}

/*
 * The screen's visuals (§3 video-out, §4.4): 24-bit TrueColor (the
 * default) and DirectColor, and 8-bit PseudoColor, GrayScale, StaticColor
 * and StaticGray, all on the one rgba quadrant. The RAMDACs tell them
 * apart per pixel through the window-Id attribute table (titan_cmap.c
 * loads each Id's entry): a 24-bit window's word goes to the three
 * RAMDACs channel by channel, an 8-bit window's pixel is the low byte of
 * its words and indexes all three.
 *
 * Depth 8 keeps the pixmap format of every X server (8 bits per pixel),
 * which RENDER's a8 masks and clients' images rely on; only windows of
 * depth 8 drawn in the quadrant are 32-bit drawables, as the board sees
 * them, so fb's reduced pixel values and xlib_ops' packets address one
 * word per pixel. A window's bitsPerPixel follows the pixmap it is drawn
 * in (a redirected window's own pixmap has its depth's format); its
 * pixels cross between the two by titan_redirect8.c.
 *
 * RENDER has no picture format for such a window: its indexed formats are
 * 8 bits a pixel, and fb would give pixman the drawable's 32-bit words.
 * So the operations on a picture of a depth-8 window in the quadrant run
 * on the host through an 8 bpp view of its pixels (titan_render8.c), as
 * the stock Xvfb at depth 8 draws them; a redirected 8-bit window (its
 * own 8 bpp pixmap) takes pictures as usual.
 */
#ifdef HAVE_DIX_CONFIG_H
#include <dix-config.h>
#endif

#include "globals.h"
#include "micmap.h"
#include "scrnintstr.h"
#include "windowstr.h"

#include "titan.h"
#include "titan_border8.h"
#include "titan_redirect8.h"
#include "titan_render8.h"

#define DEPTH8_CLASSES ((1 << PseudoColor) | (1 << GrayScale) | \
			(1 << StaticColor) | (1 << StaticGray))

Bool
titan_visuals_init(void)
{
	/* depth 24 first with its preferred class: it is the root depth */
	return miSetVisualTypesAndMasks(TITAN_DEPTH,
					(1 << TrueColor) | (1 << DirectColor),
					8, TrueColor, 0xff0000, 0x00ff00,
					0x0000ff) &&
	       miSetVisualTypesAndMasks(8, DEPTH8_CLASSES, 8, -1, 0, 0, 0);
}

/* -cc CLASS picks the default visual among the root depth's, as on Xvfb
 * at depth 24, which has no 8-bit class to pick: it must not make an
 * 8-bit visual the root's. Returns the option, to be put back after
 * fbScreenInit. */
int
titan_visuals_hide_cc(void)
{
	int cc = defaultColorVisualClass;

	if (cc >= 0 && cc != TrueColor && cc != DirectColor)
		defaultColorVisualClass = -1;
	return cc;
}

void
titan_visuals_restore_cc(int cc)
{
	defaultColorVisualClass = cc;
}

static void
follow_pixmap(WindowPtr win)
{
	ScreenPtr screen = win->drawable.pScreen;
	PixmapPtr pix = (*screen->GetWindowPixmap)(win);

	if (pix && win->drawable.class == InputOutput)
		win->drawable.bitsPerPixel = pix->drawable.bitsPerPixel;
}

static Bool
titan_create_window(WindowPtr win)
{
	ScreenPtr screen = win->drawable.pScreen;
	titan_screen *ts = titan_screen_get(screen);
	Bool ok;

	screen->CreateWindow = ts->create_window;
	ok = (*screen->CreateWindow)(win);
	ts->create_window = screen->CreateWindow;
	screen->CreateWindow = titan_create_window;
	if (ok)
		follow_pixmap(win);
	return ok;
}

static void
titan_set_window_pixmap(WindowPtr win, PixmapPtr pix)
{
	ScreenPtr screen = win->drawable.pScreen;
	titan_screen *ts = titan_screen_get(screen);

	titan_redirect8_switch(win, (*screen->GetWindowPixmap)(win), pix);
	screen->SetWindowPixmap = ts->set_window_pixmap;
	(*screen->SetWindowPixmap)(win, pix);
	ts->set_window_pixmap = screen->SetWindowPixmap;
	screen->SetWindowPixmap = titan_set_window_pixmap;
	follow_pixmap(win);
}

void
titan_window_bpp_init(ScreenPtr screen)
{
	titan_screen *ts = titan_screen_get(screen);

	ts->create_window = screen->CreateWindow;
	screen->CreateWindow = titan_create_window;
	ts->set_window_pixmap = screen->SetWindowPixmap;
	screen->SetWindowPixmap = titan_set_window_pixmap;
	if (!titan_redirect8_init(screen))
		ErrorF("Xtitan: no memory for the 8-bit redirect state: 8-bit "
		       "windows will not keep their pixels under Composite\n");
	if (!titan_border8_init(screen))
		ErrorF("Xtitan: no memory for 8-bit border tiles: 8-bit "
		       "windows' pixmap borders will show pixel 0\n");
}

void
titan_window_bpp_fini(ScreenPtr screen)
{
	titan_screen *ts = titan_screen_get(screen);

	if (screen->CreateWindow == titan_create_window)
		screen->CreateWindow = ts->create_window;
	if (screen->SetWindowPixmap == titan_set_window_pixmap)
		screen->SetWindowPixmap = ts->set_window_pixmap;
	titan_redirect8_fini(screen);
	titan_border8_fini(screen);
}

enum tb_pixel_format
titan_window_format(WindowPtr win)
{
	return win && win->drawable.depth == 8 ? TB_PIXFMT_INDEX8
					       : TB_PIXFMT_RGB24;
}

/* RENDER's operations on 8-bit windows in the quadrant get their 8 bpp
 * views here (titan_render8.c), inside xlib_ops' RENDER wrappers */
void
titan_render_guard_init(ScreenPtr screen)
{
	if (!titan_render8_init(screen))
		ErrorF("Xtitan: no memory for the 8-bit RENDER state: RENDER "
		       "on 8-bit windows reads their words as bytes\n");
}

void
titan_render_guard_fini(ScreenPtr screen)
{
	titan_render8_fini(screen);
}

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
 * 8 bits a pixel, and CreatePicture gives a window's picture the
 * drawable's 32 (pixman then has no way to read or write it). So a
 * picture on a depth-8 window in the quadrant is refused with BadMatch,
 * and the server says why once in its log; a redirected 8-bit window
 * (its own 8 bpp pixmap) takes pictures as usual.
 */
#ifdef HAVE_DIX_CONFIG_H
#include <dix-config.h>
#endif

#include "globals.h"
#include "micmap.h"
#include "picturestr.h"
#include "scrnintstr.h"
#include "windowstr.h"

#include "titan.h"
#include "titan_border8.h"
#include "titan_redirect8.h"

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


static Bool
index_window_in_quadrant(DrawablePtr d)
{
	ScreenPtr screen = d->pScreen;

	return d->type == DRAWABLE_WINDOW && d->depth == 8 &&
	       d->bitsPerPixel == 32 &&
	       (*screen->GetWindowPixmap)((WindowPtr)d) ==
	       (*screen->GetScreenPixmap)(screen);
}

static int
titan_create_picture(PicturePtr pict)
{
	ScreenPtr screen = pict->pDrawable ? pict->pDrawable->pScreen : NULL;
	PictureScreenPtr ps = screen ? GetPictureScreen(screen) : NULL;
	titan_screen *ts = screen ? titan_screen_get(screen) : NULL;
	int err;

	if (!ps)
		return BadImplementation;
	if (index_window_in_quadrant(pict->pDrawable)) {
		if (!ts->render8_warned)
			ErrorF("Xtitan: RENDER CreatePicture on 8-bit window "
			       "0x%lx refused (BadMatch): the board holds its "
			       "pixels one byte per 32-bit word, which no "
			       "RENDER format describes\n",
			       (unsigned long)pict->pDrawable->id);
		ts->render8_warned = true;
		return BadMatch;
	}
	ps->CreatePicture = ts->create_picture;
	err = (*ps->CreatePicture)(pict);
	ts->create_picture = ps->CreatePicture;
	ps->CreatePicture = titan_create_picture;
	return err;
}

void
titan_render_guard_init(ScreenPtr screen)
{
	PictureScreenPtr ps = GetPictureScreenIfSet(screen);
	titan_screen *ts = titan_screen_get(screen);

	ts->create_picture = NULL;
	if (!ps)
		return;
	ts->create_picture = ps->CreatePicture;
	ps->CreatePicture = titan_create_picture;
}

void
titan_render_guard_fini(ScreenPtr screen)
{
	PictureScreenPtr ps = GetPictureScreenIfSet(screen);
	titan_screen *ts = titan_screen_get(screen);

	if (ps && ps->CreatePicture == titan_create_picture)
		ps->CreatePicture = ts->create_picture;
}

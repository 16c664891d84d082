/*
 * Border tiles of 8-bit windows in the rgba quadrant (§3: the 8-bit
 * visuals beside the 24-bit root). mi paints a window's border into the
 * window's pixmap with a GC of that pixmap's depth; for an 8-bit window
 * drawn in the quadrant that is the 24-bit screen pixmap, and the
 * border's depth-8 tile is refused by that GC (BadMatch inside
 * ChangeGC), so such borders came out as pixel 0. On the stock Xvfb at
 * depth 8 the screen pixmap has depth 8. Here the border is painted with
 * a copy of the tile of the screen's depth whose words hold the tile's
 * bytes (the quadrant's format for an 8-bit window's pixels), made for
 * the one paint. A redirected 8-bit window (an 8 bpp pixmap of its own)
 * keeps its tile as it is.
 */
#ifdef HAVE_DIX_CONFIG_H
#include <dix-config.h>
#endif

#include "pixmapstr.h"
#include "privates.h"
#include "scrnintstr.h"
#include "windowstr.h"

#include "titan_border8.h"

typedef struct border8 {
	PaintWindowProcPtr paint_window;
} border8;

static DevPrivateKeyRec border8_key;

static border8 *
b8_get(ScreenPtr screen)
{
	return dixLookupPrivate(&screen->devPrivates, &border8_key);
}

/* The 8 bpp tile as a 32 bpp pixmap of depth 'depth', a byte a word. */
static PixmapPtr
widen(ScreenPtr screen, PixmapPtr tile, int depth)
{
	int w = tile->drawable.width, h = tile->drawable.height;
	PixmapPtr wide = (*screen->CreatePixmap)(screen, w, h, depth, 0);

	if (!wide)
		return NULL;
	if (wide->drawable.bitsPerPixel != 32 || !wide->devPrivate.ptr) {
		(*screen->DestroyPixmap)(wide);
		return NULL;
	}
	for (int y = 0; y < h; y++) {
		const uint8_t *s = (const uint8_t *)tile->devPrivate.ptr +
				   (size_t)y * (size_t)tile->devKind;
		uint32_t *d = (uint32_t *)((uint8_t *)wide->devPrivate.ptr +
					   (size_t)y * (size_t)wide->devKind);

		for (int x = 0; x < w; x++)
			d[x] = s[x];
	}
	return wide;
}

static void
titan_paint_window(WindowPtr win, RegionPtr region, int what)
{
	ScreenPtr screen = win->drawable.pScreen;
	border8 *b = b8_get(screen);
	PixmapPtr orig = NULL, wide = NULL;

	if (what == PW_BORDER && !win->borderIsPixel &&
	    win->drawable.depth == 8 && win->border.pixmap &&
	    win->border.pixmap->drawable.bitsPerPixel == 8) {
		PixmapPtr wp = (*screen->GetWindowPixmap)(win);

		if (wp && wp->drawable.depth != 8 &&
		    wp->drawable.bitsPerPixel == 32)
			wide = widen(screen, win->border.pixmap,
				     wp->drawable.depth);
		if (wide) {
			orig = win->border.pixmap;
			win->border.pixmap = wide;
		}
	}
	screen->PaintWindow = b->paint_window;
	(*screen->PaintWindow)(win, region, what);
	b->paint_window = screen->PaintWindow;
	screen->PaintWindow = titan_paint_window;
	if (orig) {
		win->border.pixmap = orig;
		(*screen->DestroyPixmap)(wide);
	}
}

Bool
titan_border8_init(ScreenPtr screen)
{
	border8 *b;

	if (!dixRegisterPrivateKey(&border8_key, PRIVATE_SCREEN,
				   sizeof(border8)))
		return FALSE;
	b = b8_get(screen);
	b->paint_window = screen->PaintWindow;
	screen->PaintWindow = titan_paint_window;
	return TRUE;
}

void
titan_border8_fini(ScreenPtr screen)
{
	if (!dixPrivateKeyRegistered(&border8_key))
		return;
	if (screen->PaintWindow == titan_paint_window)
		screen->PaintWindow = b8_get(screen)->paint_window;
}

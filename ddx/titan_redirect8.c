/*
 * Composite redirection of 8-bit windows under a 24-bit parent (§3: the
 * 8-bit visuals sit beside the 24-bit root in the rgba quadrant).
 * Composite carries a window's pixels between the screen and its
 * redirect pixmap only when the parent has the window's depth
 * (compNewPixmap copies them in, compRestoreWindow copies them back);
 * for another parent it converts the parent's RGB through RENDER on the
 * way in and drops the pixels on the way out. On the stock Xvfb at depth
 * 8 every 8-bit window's parent has its depth; here the root is 24-bit,
 * so an 8-bit window showed other pixel values once redirected and lost
 * its contents when unredirected. This carries them as Composite does for
 * equal depths: in, the window's border box as the quadrant holds it (one
 * byte per word), when the redirect pixmap becomes the window's; out, the
 * pixmap copied back by CopyArea with IncludeInferiors when Composite
 * destroys it, right after its own restore (so the window's clip is the
 * unredirected one, as compRestoreWindow sees it).
 * Not handled: an 8-bit window under a redirected 24-bit parent (its
 * pixmap is not the screen's; the pixels stay as Composite leaves them).
 */
#ifdef HAVE_DIX_CONFIG_H
#include <dix-config.h>
#endif

#include <stdlib.h>
#include <string.h>

#include "gcstruct.h"
#include "pixmapstr.h"
#include "scrnintstr.h"
#include "servermd.h"
#include "windowstr.h"

#include "privates.h"

#include "titan_redirect8.h"

/* per screen: the wrapped DestroyPixmap and the pixmap to copy back */
typedef struct redirect8 {
	DestroyPixmapProcPtr destroy_pixmap;
	WindowPtr restore_win;
	PixmapPtr restore_pix;
} redirect8;

static DevPrivateKeyRec redirect8_key;

static redirect8 *
r8_get(ScreenPtr screen)
{
	return dixLookupPrivate(&screen->devPrivates, &redirect8_key);
}

static Bool
is_pixmap8(PixmapPtr pix)
{
	return pix && pix->drawable.depth == 8 &&
	       pix->drawable.bitsPerPixel == 8;
}

/* pix is win's own redirect pixmap (Composite sizes it to the border box
 * and places it there), not the one its redirected ancestor shares. */
static Bool
own_pixmap(WindowPtr win, PixmapPtr pix)
{
	int bw = wBorderWidth(win);

	return pix->screen_x == win->drawable.x - bw &&
	       pix->screen_y == win->drawable.y - bw &&
	       pix->drawable.width == win->drawable.width + 2 * bw &&
	       pix->drawable.height == win->drawable.height + 2 * bw;
}

/* The window's border box as the quadrant shows it, into its new pixmap
 * (the part on the screen; the rest is left as Composite filled it). */
static void
carry_in(WindowPtr win, PixmapPtr pix)
{
	ScreenPtr screen = win->drawable.pScreen;
	int x0 = pix->screen_x, y0 = pix->screen_y;
	int sx = max(x0, 0), sy = max(y0, 0);
	int ex = min(x0 + pix->drawable.width, screen->width);
	int ey = min(y0 + pix->drawable.height, screen->height);
	int w = ex - sx, h = ey - sy, stride;
	uint8_t *buf, *dst = pix->devPrivate.ptr;

	if (w <= 0 || h <= 0 || !dst)
		return;
	stride = PixmapBytePad(w, 8);
	buf = malloc((size_t)stride * (size_t)h);
	if (!buf)
		return;
	(*screen->GetImage)(&win->drawable, sx - win->drawable.x,
			    sy - win->drawable.y, w, h, ZPixmap, ~0UL,
			    (char *)buf);
	for (int r = 0; r < h; r++)
		memcpy(dst + (size_t)(sy - y0 + r) * (size_t)pix->devKind +
		       (sx - x0), buf + (size_t)r * (size_t)stride, (size_t)w);
	free(buf);
}

/* compRestoreWindow's copy, for the depth it skips. */
static void
carry_out(WindowPtr win, PixmapPtr pix)
{
	ScreenPtr screen = win->drawable.pScreen;
	GCPtr gc = GetScratchGC(win->drawable.depth, screen);
	int bw = wBorderWidth(win);
	ChangeGCVal val;

	if (!gc)
		return;
	val.val = IncludeInferiors;
	ChangeGC(NullClient, gc, GCSubwindowMode, &val);
	ValidateGC(&win->drawable, gc);
	(*gc->ops->CopyArea)(&pix->drawable, &win->drawable, gc, bw, bw,
			     win->drawable.width, win->drawable.height, 0, 0);
	FreeScratchGC(gc);
}

void
titan_redirect8_switch(WindowPtr win, PixmapPtr old, PixmapPtr new)
{
	ScreenPtr screen = win->drawable.pScreen;
	redirect8 *ts;
	PixmapPtr scr = (*screen->GetScreenPixmap)(screen);

	if (!dixPrivateKeyRegistered(&redirect8_key))
		return;
	ts = r8_get(screen);
	if (win->drawable.depth != 8 || !win->parent ||
	    win->parent->drawable.depth == 8 || !old || !new || old == new)
		return;
	if (old == scr && is_pixmap8(new) && own_pixmap(win, new)) {
		carry_in(win, new);
	} else if (new == scr && is_pixmap8(old) && own_pixmap(win, old)) {
		ts->restore_win = win;
		ts->restore_pix = old;
	}
}

static Bool
titan_destroy_pixmap(PixmapPtr pix)
{
	ScreenPtr screen = pix->drawable.pScreen;
	redirect8 *ts = r8_get(screen);
	Bool ok;

	if (pix == ts->restore_pix) {
		WindowPtr win = ts->restore_win;

		ts->restore_pix = NULL;
		ts->restore_win = NULL;
		if ((*screen->GetWindowPixmap)(win) ==
		    (*screen->GetScreenPixmap)(screen))
			carry_out(win, pix);
	}
	screen->DestroyPixmap = ts->destroy_pixmap;
	ok = (*screen->DestroyPixmap)(pix);
	ts->destroy_pixmap = screen->DestroyPixmap;
	screen->DestroyPixmap = titan_destroy_pixmap;
	return ok;
}

Bool
titan_redirect8_init(ScreenPtr screen)
{
	redirect8 *ts;

	if (!dixRegisterPrivateKey(&redirect8_key, PRIVATE_SCREEN,
				   sizeof(redirect8)))
		return FALSE;
	ts = r8_get(screen);
	ts->restore_win = NULL;
	ts->restore_pix = NULL;
	ts->destroy_pixmap = screen->DestroyPixmap;
	screen->DestroyPixmap = titan_destroy_pixmap;
	return TRUE;
}

void
titan_redirect8_fini(ScreenPtr screen)
{
	redirect8 *ts;

	if (!dixPrivateKeyRegistered(&redirect8_key))
		return;
	ts = r8_get(screen);
	if (screen->DestroyPixmap == titan_destroy_pixmap)
		screen->DestroyPixmap = ts->destroy_pixmap;
}

/*
 * xo_screen_init: the screen hooks that route every core drawing request
 * on a window through the engine (§3: the board draws, the host only
 * builds packets). Wraps CreateGC (GC validation, xo_gc.c), GetImage and
 * GetSpans (DMA reads), CopyWindow (area copy) and the RENDER entry points
 * (counted fallbacks), and the window hooks that keep window Ids
 * (xo_wid.c).
 */
#include "xo_priv.h"

#include <stdlib.h>

DevPrivateKeyRec xo_screen_key_rec;
DevPrivateKeyRec xo_gc_key_rec;
DevPrivateKeyRec xo_window_key_rec;

Bool xo_in_engine(DrawablePtr d)
{
	ScreenPtr screen = d->pScreen;
	PixmapPtr spix = (*screen->GetScreenPixmap)(screen);

	if (d->type == DRAWABLE_WINDOW)
		return d->bitsPerPixel == 32 &&
			(*screen->GetWindowPixmap)((WindowPtr)d) == spix;
	/* miPaintWindow draws borders on the window's pixmap itself */
	return spix && d == &spix->drawable;
}

xo_engine *xo_screen_engine(ScreenPtr screen)
{
	xo_screen *s = xo_scr(screen);

	return s ? s->eng : NULL;
}

static Bool xo_CloseScreen(ScreenPtr screen)
{
	xo_screen *s = xo_scr(screen);

	xo_flush(s->eng);
	xo_pattern_fini(s->eng);
	xo_reqstats_fini(screen);
	xo_render_fini(screen);
	xo_wid_fini(screen);
	screen->CloseScreen = s->CloseScreen;
	screen->CreateGC = s->CreateGC;
	screen->GetImage = s->GetImage;
	screen->GetSpans = s->GetSpans;
	screen->CopyWindow = s->CopyWindow;
	dixSetPrivate(&screen->devPrivates, &xo_screen_key_rec, NULL);
	free(s);
	return (*screen->CloseScreen)(screen);
}

Bool xo_screen_init(ScreenPtr screen, xo_engine *eng)
{
	xo_screen *s;

	if (!dixRegisterPrivateKey(&xo_screen_key_rec, PRIVATE_SCREEN, 0) ||
	    !dixRegisterPrivateKey(&xo_gc_key_rec, PRIVATE_GC, sizeof(xo_gc)) ||
	    !dixRegisterPrivateKey(&xo_window_key_rec, PRIVATE_WINDOW,
				   sizeof(int)))
		return FALSE;
	s = calloc(1, sizeof(*s));
	if (!s)
		return FALSE;
	s->eng = eng;
	xo_flush_always = getenv("XO_FLUSH_ALWAYS") != NULL;
	eng->xo_regs_valid = 0;
	eng->xo_access_depth = 0;
	dixSetPrivate(&screen->devPrivates, &xo_screen_key_rec, s);
	xo_ops_init();

	s->CloseScreen = screen->CloseScreen;
	screen->CloseScreen = xo_CloseScreen;
	s->CreateGC = screen->CreateGC;
	screen->CreateGC = xo_CreateGC;
	s->GetImage = screen->GetImage;
	screen->GetImage = xo_GetImage;
	s->GetSpans = screen->GetSpans;
	screen->GetSpans = xo_GetSpans;
	s->CopyWindow = screen->CopyWindow;
	screen->CopyWindow = xo_CopyWindow;
	return xo_wid_init(screen) && xo_render_init(screen) &&
	       xo_reqstats_init(screen);
}

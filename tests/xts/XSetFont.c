/* XSetFont: the GC font used by text requests (X11 protocol §CreateGC
 * font). */
#include "xts.h"

static void uses_font(xts_ctx *t)
{
    XFontStruct *big = xts_font(t, "10x20"), *small = xts_font(t, "fixed");
    XSetFont(t->dpy, t->gc, small->fid);
    XDrawString(t->dpy, t->win, t->gc, 10, 40, "MMMM", 4);
    xts_img *a = xts_changed(t, XTS_WINBG);
    XClearWindow(t->dpy, t->win);
    XSetFont(t->dpy, t->gc, big->fid);
    XDrawString(t->dpy, t->win, t->gc, 10, 40, "MMMM", 4);
    xts_img *b = xts_changed(t, XTS_WINBG);
    int ra = 0, rb = 0;
    for (int y = 0; y < XTS_H; y++)
        for (int x = 0; x < XTS_W; x++) {
            if (xts_px(a, x, y) && x > ra)
                ra = x;
            if (xts_px(b, x, y) && x > rb)
                rb = x;
        }
    int wa = xts_text_width(small, "MMMM", 4), wb = xts_text_width(big, "MMMM", 4);
    xts_check(t, ra < 10 + wa && rb < 10 + wb && rb >= 10 + wa, "ink extents %d and %d do not follow the font widths %d and %d",
              ra, rb, wa, wb);
}

static void getvalues(xts_ctx *t)
{
    XFontStruct *f = xts_font(t, "fixed");
    XSetFont(t->dpy, t->gc, f->fid);
    XGCValues v;
    XGetGCValues(t->dpy, t->gc, GCFont, &v);
    xts_check(t, v.font == f->fid, "font reads back 0x%lx, want 0x%lx", v.font, f->fid);
}

static void bad_font(xts_ctx *t)
{
    xts_expect_error_begin(t);
    XSetFont(t->dpy, t->gc, t->win); /* a window, not a font */
    int e = xts_expect_error_end(t);
    xts_check(t, e == BadFont, "XSetFont with a window id gave error %d, want BadFont (%d)", e, BadFont);
}

static void freed_font(xts_ctx *t)
{
    XFontStruct *f = xts_font(t, "fixed");
    XSetFont(t->dpy, t->gc, f->fid);
    XDrawString(t->dpy, t->win, t->gc, 10, 30, "kept", 4);
    xts_img *a = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    XClearWindow(t->dpy, t->win);
    XUnloadFont(t->dpy, f->fid);
    XDrawString(t->dpy, t->win, t->gc, 10, 30, "kept", 4);
    xts_expect_win(t, a, "font unloaded after XSetFont is still used by the GC");
}

static const xts_assertion tests[] = {
    {1, "Text is drawn with the GC's font: ink extents follow the chosen font's widths", uses_font, 0},
    {2, "XGetGCValues returns the font set", getvalues, 0},
    {3, "XSetFont with an id that is not a font gives BadFont", bad_font, 0},
    {4, "A font closed after XSetFont stays usable through the GC", freed_font, 0},
};

XTS_SCRIPT("XSetFont", "text", tests)

/* XSetStipple: the GC stipple (X11 protocol §CreateGC: depth 1, repeated
 * with the tile/stipple origin). */
#include "xts.h"

static void ones(xts_ctx *t)
{
    XSetStipple(t->dpy, t->gc, xts_bitmap(t, 1, 1, "#"));
    XSetFillStyle(t->dpy, t->gc, FillStippled);
    XFillRectangle(t->dpy, t->win, t->gc, 5, 5, 20, 20);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 5, 5, 20, 20, XTS_FG);
    xts_expect_win(t, e, "all-ones stipple");
}

static void zeros(xts_ctx *t)
{
    XSetStipple(t->dpy, t->gc, xts_bitmap(t, 1, 1, "."));
    XSetFillStyle(t->dpy, t->gc, FillStippled);
    XFillRectangle(t->dpy, t->win, t->gc, 5, 5, 20, 20);
    xts_expect_win(t, xts_winimg(), "all-zeros stipple");
}

static void big(xts_ctx *t)
{
    int w = t->param, h = t->param - 1;
    XSetStipple(t->dpy, t->gc, xts_stipple(t, w, h));
    XSetFillStyle(t->dpy, t->gc, FillStippled);
    XFillRectangle(t->dpy, t->win, t->gc, 0, 0, 100, 80);
    xts_img *e = xts_winimg();
    for (int y = 0; y < 80; y++)
        for (int x = 0; x < 100; x++)
            if (xts_stipple_bit(x % w, y % h))
                xts_img_set(e, x, y, XTS_FG);
    xts_expect_win(t, e, "stipple repeated");
}

static void bad_depth(xts_ctx *t)
{
    Pixmap p = xts_pixmap(t, 4, 4, t->depth, 0);
    xts_expect_error_begin(t);
    XSetStipple(t->dpy, t->gc, p);
    int e = xts_expect_error_end(t);
    xts_check(t, e == BadMatch, "a depth-%d stipple gave error %d, want BadMatch", t->depth, e);
}

static void freed(xts_ctx *t)
{
    Pixmap p = xts_bitmap(t, 2, 1, "#.");
    XSetStipple(t->dpy, t->gc, p);
    XFreePixmap(t->dpy, p);
    XSetFillStyle(t->dpy, t->gc, FillStippled);
    XFillRectangle(t->dpy, t->win, t->gc, 0, 0, 4, 1);
    xts_img *e = xts_img_new(4, 1, XTS_WINBG);
    xts_img_set(e, 0, 0, XTS_FG);
    xts_img_set(e, 2, 0, XTS_FG);
    xts_expect_region(t, t->win, 0, 0, e, "stipple freed after XSetStipple");
}

static void stippled_arc(xts_ctx *t)
{
    XSetStipple(t->dpy, t->gc, xts_bitmap(t, 2, 1, "#."));
    XSetFillStyle(t->dpy, t->gc, FillStippled);
    XFillArc(t->dpy, t->win, t->gc, 20, 20, 80, 80, 0, 360 * 64);
    xts_img *g = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    for (int y = 40; y < 80; y++)
        for (int x = 40; x < 80; x++) {
            uint32_t want = x % 2 == 0 ? XTS_FG : XTS_WINBG;
            xts_check(t, xts_px(g, x, y) == want, "pixel (%d,%d) inside the stippled disc is 0x%06x, want 0x%06x",
                      x, y, xts_px(g, x, y), want);
        }
}

static const xts_assertion tests[] = {
    {1, "An all-ones 1x1 stipple fills like FillSolid", ones, 0},
    {2, "An all-zeros stipple with FillStippled changes nothing", zeros, 0},
    {3, "A 9x8 stipple repeats across the fill", big, 9},
    {4, "A 33x32 stipple (wider than 32 bits) repeats across the fill", big, 33},
    {5, "A stipple of depth other than 1 gives BadMatch", bad_depth, 0},
    {6, "A stipple pixmap freed after XSetStipple is still used", freed, 0},
    {7, "The stipple applies to filled arcs", stippled_arc, 0},
};

XTS_SCRIPT("XSetStipple", "gc", tests)

/* XSetClipMask: a depth-1 pixmap clip mask (X11 protocol §CreateGC
 * clip-mask: only pixels where the mask has a 1 are drawn; outside the
 * mask's extent nothing is drawn). */
#include "xts.h"

static void mask_bits(xts_ctx *t)
{
    Pixmap m = xts_stipple(t, 12, 9);
    XSetClipMask(t->dpy, t->gc, m);
    XFillRectangle(t->dpy, t->win, t->gc, 0, 0, 40, 40);
    xts_img *e = xts_winimg();
    for (int y = 0; y < 9; y++)
        for (int x = 0; x < 12; x++)
            if (xts_stipple_bit(x, y))
                xts_img_set(e, x, y, XTS_FG);
    xts_expect_win(t, e, "clip mask: only the 1 bits, nothing beyond the mask");
}

static void with_origin(xts_ctx *t)
{
    Pixmap m = xts_stipple(t, 12, 9);
    XSetClipMask(t->dpy, t->gc, m);
    XSetClipOrigin(t->dpy, t->gc, 50, 60);
    XFillRectangle(t->dpy, t->win, t->gc, 0, 0, XTS_W, XTS_H);
    xts_img *e = xts_winimg();
    for (int y = 0; y < 9; y++)
        for (int x = 0; x < 12; x++)
            if (xts_stipple_bit(x, y))
                xts_img_set(e, 50 + x, 60 + y, XTS_FG);
    xts_expect_win(t, e, "clip mask at origin (50,60)");
}

static void none(xts_ctx *t)
{
    XSetClipMask(t->dpy, t->gc, xts_bitmap(t, 1, 1, "."));
    XSetClipMask(t->dpy, t->gc, None);
    XFillRectangle(t->dpy, t->win, t->gc, 0, 0, XTS_W, XTS_H);
    xts_expect_win(t, xts_img_new(XTS_W, XTS_H, XTS_FG), "clip mask None");
}

static void bad_depth(xts_ctx *t)
{
    Pixmap p = xts_pixmap(t, 4, 4, t->depth, 0);
    xts_expect_error_begin(t);
    XSetClipMask(t->dpy, t->gc, p);
    int e = xts_expect_error_end(t);
    xts_check(t, e == BadMatch, "a depth-%d clip mask gave error %d, want BadMatch", t->depth, e);
}

static void lines_masked(xts_ctx *t)
{
    XSetClipMask(t->dpy, t->gc, xts_bitmap(t, 8, 1, "#.#.#.#."));
    XDrawLine(t->dpy, t->win, t->gc, 0, 0, 20, 0);
    xts_img *e = xts_img_new(21, 1, XTS_WINBG);
    for (int x = 0; x < 8; x += 2)
        xts_img_set(e, x, 0, XTS_FG);
    xts_expect_region(t, t->win, 0, 0, e, "line through a clip mask");
}

static void freed(xts_ctx *t)
{
    Pixmap m = xts_bitmap(t, 2, 2, "#..#");
    XSetClipMask(t->dpy, t->gc, m);
    XFreePixmap(t->dpy, m);
    XFillRectangle(t->dpy, t->win, t->gc, 0, 0, 4, 4);
    xts_img *e = xts_img_new(4, 4, XTS_WINBG);
    xts_img_set(e, 0, 0, XTS_FG);
    xts_img_set(e, 1, 1, XTS_FG);
    xts_expect_region(t, t->win, 0, 0, e, "freed clip mask still used");
}

static const xts_assertion tests[] = {
    {1, "With a clip mask only pixels where the mask bit is 1 are drawn; nothing beyond the mask's extent", mask_bits, 0},
    {2, "The clip mask is placed at the clip origin", with_origin, 0},
    {3, "XSetClipMask None removes the clip mask", none, 0},
    {4, "A clip mask of depth other than 1 gives BadMatch", bad_depth, 0},
    {5, "Lines are clipped by the clip mask", lines_masked, 0},
    {6, "A clip mask pixmap freed after XSetClipMask is still used", freed, 0},
};

XTS_SCRIPT("XSetClipMask", "gc", tests)

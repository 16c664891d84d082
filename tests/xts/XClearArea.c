/* XClearArea: ClearArea (X11 protocol §ClearArea: the rectangle is tiled
 * with the window background, as if with plane-mask all ones and function
 * Copy; width 0 means to the right edge, height 0 to the bottom; with
 * exposures True an Expose event covers the cleared area; a window with
 * background None is left unchanged). */
#include "xts.h"

static void dirty(xts_ctx *t) { xts_fill(t, t->win, 0, 0, XTS_W, XTS_H, 0x999999); }

static void rect(xts_ctx *t)
{
    dirty(t);
    XClearArea(t->dpy, t->win, 10, 20, 30, 40, False);
    xts_img *e = xts_img_new(XTS_W, XTS_H, 0x999999);
    xts_img_rect(e, 10, 20, 30, 40, XTS_WINBG);
    xts_expect_win(t, e, "cleared 30x40+10+20");
}

static void zero_w(xts_ctx *t)
{
    dirty(t);
    XClearArea(t->dpy, t->win, 50, 20, 0, 10, False);
    xts_img *e = xts_img_new(XTS_W, XTS_H, 0x999999);
    xts_img_rect(e, 50, 20, XTS_W - 50, 10, XTS_WINBG);
    xts_expect_win(t, e, "width 0: to the right edge");
}

static void zero_h(xts_ctx *t)
{
    dirty(t);
    XClearArea(t->dpy, t->win, 50, 20, 10, 0, False);
    xts_img *e = xts_img_new(XTS_W, XTS_H, 0x999999);
    xts_img_rect(e, 50, 20, 10, XTS_H - 20, XTS_WINBG);
    xts_expect_win(t, e, "height 0: to the bottom edge");
}

static void zero_both(xts_ctx *t)
{
    dirty(t);
    XClearArea(t->dpy, t->win, 0, 0, 0, 0, False);
    xts_expect_win(t, xts_winimg(), "0,0,0,0 clears the whole window");
}

static void exposures(xts_ctx *t)
{
    XSelectInput(t->dpy, t->win, ExposureMask);
    dirty(t);
    XClearArea(t->dpy, t->win, 10, 20, 30, 40, True);
    Region r = XCreateRegion();
    int n = xts_collect_exposures(t, t->win, Expose, r, 2000);
    xts_check(t, n > 0, "no Expose event after XClearArea with exposures True");
    xts_check(t, xts_region_is_rect(r, 10, 20, 30, 40), "Expose region is not the cleared 30x40+10+20");
}

static void no_exposures(xts_ctx *t)
{
    XSelectInput(t->dpy, t->win, ExposureMask);
    XClearArea(t->dpy, t->win, 10, 20, 30, 40, False);
    XEvent ev;
    xts_check(t, !xts_wait_event(t, t->win, Expose, &ev, 300), "Expose event with exposures False");
}

static void bg_none(xts_ctx *t)
{
    dirty(t);
    XSetWindowBackgroundPixmap(t->dpy, t->win, None);
    XClearArea(t->dpy, t->win, 0, 0, 50, 50, False);
    xts_expect_win(t, xts_img_new(XTS_W, XTS_H, 0x999999), "background None leaves the window unchanged");
}

static void bg_pixmap(xts_ctx *t)
{
    XSetWindowBackgroundPixmap(t->dpy, t->win, xts_tile(t, 7, 5));
    dirty(t);
    XClearArea(t->dpy, t->win, 3, 4, 30, 20, False);
    xts_img *e = xts_img_new(XTS_W, XTS_H, 0x999999);
    for (int y = 4; y < 24; y++)
        for (int x = 3; x < 33; x++)
            xts_img_set(e, x, y, xts_tile_value(x % 7, y % 5));
    xts_expect_win(t, e, "background pixmap tiled from the window origin");
}

static void child_kept(xts_ctx *t)
{
    Window c = xts_window(t, t->win, 10, 10, 20, 20, 0x00ff00);
    XClearArea(t->dpy, t->win, 0, 0, 0, 0, False);
    xts_expect_region(t, c, 0, 0, xts_img_new(20, 20, 0x00ff00), "child unchanged by clearing the parent");
}

static void gc_irrelevant(xts_ctx *t)
{
    /* ClearArea has no GC: plane mask all ones, function Copy. */
    dirty(t);
    XClearArea(t->dpy, t->win, 0, 0, 10, 10, False);
    xts_expect_pixel(t, t->win, 5, 5, XTS_WINBG, "cleared pixel");
}

static const xts_assertion tests[] = {
    {1, "XClearArea tiles exactly the rectangle with the window background", rect, 0},
    {2, "A width of 0 clears from x to the right edge of the window", zero_w, 0},
    {3, "A height of 0 clears from y to the bottom edge of the window", zero_h, 0},
    {4, "XClearArea(0,0,0,0) clears the whole window", zero_both, 0},
    {5, "With exposures True, Expose events covering exactly the cleared area are generated", exposures, 0},
    {6, "With exposures False no Expose event is generated", no_exposures, 0},
    {7, "A window with background None is not changed", bg_none, 0},
    {8, "A background pixmap is tiled with its origin at the window origin", bg_pixmap, 0},
    {9, "Clearing a parent leaves its mapped children unchanged", child_kept, 0},
    {10, "The cleared pixels are the background in all planes (function Copy, all planes)", gc_irrelevant, 0},
};

XTS_SCRIPT("XClearArea", "window", tests)

/* XClearWindow: ClearArea of the whole window with exposures False (Xlib
 * §8.1). */
#include "xts.h"

static void whole(xts_ctx *t)
{
    xts_fill(t, t->win, 0, 0, XTS_W, XTS_H, 0x123123);
    XClearWindow(t->dpy, t->win);
    xts_expect_win(t, xts_winimg(), "cleared window");
}

static void no_expose(xts_ctx *t)
{
    XSelectInput(t->dpy, t->win, ExposureMask);
    XClearWindow(t->dpy, t->win);
    XEvent ev;
    xts_check(t, !xts_wait_event(t, t->win, Expose, &ev, 300), "Expose event after XClearWindow");
}

static void new_bg(xts_ctx *t)
{
    XSetWindowBackground(t->dpy, t->win, 0x445566);
    xts_expect_pixel(t, t->win, 5, 5, XTS_WINBG, "changing the background does not repaint");
    XClearWindow(t->dpy, t->win);
    xts_expect_win(t, xts_img_new(XTS_W, XTS_H, 0x445566), "cleared to the new background");
}

static void parent_relative(xts_ctx *t)
{
    XSetWindowBackgroundPixmap(t->dpy, t->win, xts_tile(t, 6, 4));
    XClearWindow(t->dpy, t->win);
    Window c = xts_window(t, t->win, 13, 11, 30, 30, 0);
    XSetWindowBackgroundPixmap(t->dpy, c, ParentRelative);
    xts_fill(t, c, 0, 0, 30, 30, 0x999999);
    XClearWindow(t->dpy, c);
    xts_img *e = xts_img_new(30, 30, 0);
    for (int y = 0; y < 30; y++)
        for (int x = 0; x < 30; x++)
            xts_img_set(e, x, y, xts_tile_value((x + 13) % 6, (y + 11) % 4));
    xts_expect_region(t, c, 0, 0, e, "ParentRelative background aligned with the parent's tile origin");
}

static void pixmap_bg(xts_ctx *t)
{
    XSetWindowBackgroundPixmap(t->dpy, t->win, xts_tile(t, 9, 9));
    XClearWindow(t->dpy, t->win);
    xts_img *e = xts_winimg();
    for (int y = 0; y < XTS_H; y++)
        for (int x = 0; x < XTS_W; x++)
            xts_img_set(e, x, y, xts_tile_value(x % 9, y % 9));
    xts_expect_win(t, e, "background pixmap over the whole window");
}

static const xts_assertion tests[] = {
    {1, "XClearWindow tiles the entire window with its background", whole, 0},
    {2, "XClearWindow generates no Expose events", no_expose, 0},
    {3, "Changing the background does not repaint; XClearWindow then uses the new background", new_bg, 0},
    {4, "A ParentRelative background uses the parent's background with the parent's tile origin", parent_relative, 0},
    {5, "A background pixmap is tiled over the whole window from its origin", pixmap_bg, 0},
};

XTS_SCRIPT("XClearWindow", "window", tests)

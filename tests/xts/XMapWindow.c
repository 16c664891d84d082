/* XMapWindow: MapWindow (X11 protocol §MapWindow: a mapped window with
 * no backing store gets Expose events for its whole area; its background
 * is painted first -- background None leaves the parent's pixels -- and its
 * border is drawn with the border pixel). */
#include "xts.h"

static void paints_bg(xts_ctx *t)
{
    Window c = xts_window(t, t->win, 30, 40, 50, 60, 0x335577);
    (void)c;
    xts_img *e = xts_winimg();
    xts_img_rect(e, 30, 40, 50, 60, 0x335577);
    xts_expect_win(t, e, "mapped child painted with its background");
}

static void expose_all(xts_ctx *t)
{
    Window c = xts_window_unmapped(t, t->win, 30, 40, 50, 60, 0x335577);
    XMapWindow(t->dpy, c);
    Region r = XCreateRegion();
    int n = xts_collect_exposures(t, c, Expose, r, 2000);
    xts_check(t, n > 0, "no Expose after XMapWindow");
    xts_check(t, xts_region_is_rect(r, 0, 0, 50, 60), "Expose events do not cover exactly the window");
}

static void map_notify(xts_ctx *t)
{
    Window c = xts_window_unmapped(t, t->win, 30, 40, 50, 60, 0x335577);
    XSelectInput(t->dpy, t->win, SubstructureNotifyMask);
    XMapWindow(t->dpy, c);
    XEvent ev;
    xts_check(t, xts_wait_event(t, c, MapNotify, &ev, 2000), "no MapNotify on the window");
    xts_check(t, xts_wait_event(t, t->win, MapNotify, &ev, 2000) && ev.xmap.window == c, "no MapNotify to the parent");
}

static void bg_none(xts_ctx *t)
{
    Pixmap p = xts_tile(t, 11, 7);
    XSetWindowBackgroundPixmap(t->dpy, t->win, p);
    XClearWindow(t->dpy, t->win);
    XSetWindowAttributes a;
    a.background_pixmap = None;
    a.event_mask = ExposureMask;
    Window c = XCreateWindow(t->dpy, t->win, 20, 20, 40, 40, 0, CopyFromParent, InputOutput, CopyFromParent,
                             CWBackPixmap | CWEventMask, &a);
    xts_map_wait(t, c);
    xts_img *e = xts_winimg();
    for (int y = 0; y < XTS_H; y++)
        for (int x = 0; x < XTS_W; x++)
            xts_img_set(e, x, y, xts_tile_value(x % 11, y % 7));
    xts_expect_win(t, e, "background None child leaves the parent's pixels");
}

static void unviewable(xts_ctx *t)
{
    Window p = xts_window_unmapped(t, t->win, 10, 10, 60, 60, 0x111111);
    Window c = xts_window_unmapped(t, p, 5, 5, 20, 20, 0x222222);
    XMapWindow(t->dpy, c);
    XEvent ev;
    xts_check(t, !xts_wait_event(t, c, Expose, &ev, 300), "Expose for a child of an unmapped parent");
    XWindowAttributes wa;
    XGetWindowAttributes(t->dpy, c, &wa);
    xts_check(t, wa.map_state == IsUnviewable, "map_state %d, want IsUnviewable", wa.map_state);
    xts_expect_pixel(t, t->win, 20, 20, XTS_WINBG, "nothing painted");
}

static void already_mapped(xts_ctx *t)
{
    Window c = xts_window(t, t->win, 10, 10, 20, 20, 0x222222);
    xts_fill(t, c, 0, 0, 20, 20, 0x777777);
    XMapWindow(t->dpy, c);
    XEvent ev;
    xts_check(t, !xts_wait_event(t, c, Expose, &ev, 300), "Expose after mapping a mapped window");
    xts_expect_region(t, c, 0, 0, xts_img_new(20, 20, 0x777777), "contents kept");
}

static void border(xts_ctx *t)
{
    XSetWindowAttributes a;
    a.background_pixel = 0x222222;
    a.border_pixel = 0xff00ff;
    a.event_mask = ExposureMask;
    Window c = XCreateWindow(t->dpy, t->win, 20, 30, 40, 20, 3, CopyFromParent, InputOutput, CopyFromParent,
                             CWBackPixel | CWBorderPixel | CWEventMask, &a);
    xts_map_wait(t, c);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 20, 30, 46, 26, 0xff00ff);
    xts_img_rect(e, 23, 33, 40, 20, 0x222222);
    xts_expect_win(t, e, "border of width 3 outside the 40x20 window at (20,30)");
}

static void bg_tile(xts_ctx *t)
{
    XSetWindowAttributes a;
    a.background_pixmap = xts_tile(t, 5, 4);
    a.event_mask = ExposureMask;
    Window c = XCreateWindow(t->dpy, t->win, 21, 17, 30, 30, 0, CopyFromParent, InputOutput, CopyFromParent,
                             CWBackPixmap | CWEventMask, &a);
    xts_map_wait(t, c);
    xts_img *e = xts_img_new(30, 30, 0);
    for (int y = 0; y < 30; y++)
        for (int x = 0; x < 30; x++)
            xts_img_set(e, x, y, xts_tile_value(x % 5, y % 4));
    xts_expect_region(t, c, 0, 0, e, "background pixmap tiled from the window's origin");
}

static const xts_assertion tests[] = {
    {1, "Mapping a window paints it with its background pixel", paints_bg, 0},
    {2, "Mapping a window without backing store generates Expose events covering exactly the window", expose_all, 0},
    {3, "MapNotify is sent to the window (StructureNotify) and to its parent (SubstructureNotify)", map_notify, 0},
    {4, "A window with background None mapped over its parent shows the parent's pixels", bg_none, 0},
    {5, "Mapping a child of an unmapped window makes it unviewable: no Expose, nothing painted", unviewable, 0},
    {6, "Mapping an already mapped window has no effect", already_mapped, 0},
    {7, "The border of a mapped window is drawn with its border pixel around the window", border, 0},
    {8, "A background pixmap is tiled with its origin at the window origin", bg_tile, 0},
};

XTS_SCRIPT("XMapWindow", "window", tests)

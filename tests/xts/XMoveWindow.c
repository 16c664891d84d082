/* XMoveWindow: moving a mapped window (Xlib §3.7: contents may be lost, in
 * which case Expose events are generated; the vacated area is exposed on
 * what lies beneath -- here the parent, painted with its background). */
#include "xts.h"

#define CW 50
#define CH 40

static Window content_child(xts_ctx *t)
{
    Window c = xts_window(t, t->win, 20, 20, CW, CH, 0x101010);
    XCopyArea(t->dpy, xts_tile(t, CW, CH), c, t->gc, 0, 0, CW, CH, 0, 0);
    xts_sync(t);
    return c;
}

static void geometry(xts_ctx *t)
{
    Window c = content_child(t);
    XMoveWindow(t->dpy, c, 77, 61);
    Window r;
    int x, y;
    unsigned w, h, b, d;
    XGetGeometry(t->dpy, c, &r, &x, &y, &w, &h, &b, &d);
    xts_check(t, x == 77 && y == 61 && w == CW && h == CH, "geometry %ux%u+%d+%d after the move", w, h, x, y);
}

static void vacated(xts_ctx *t)
{
    Window c = content_child(t);
    XMoveWindow(t->dpy, c, 120, 100);
    xts_sync(t);
    xts_img *e = xts_img_new(CW, CH, XTS_WINBG);
    xts_expect_region(t, t->win, 20, 20, e, "vacated area shows the parent's background");
}

static void contents(xts_ctx *t)
{
    Window c = content_child(t);
    xts_drain(t);
    XMoveWindow(t->dpy, c, 120 - t->param * 90, 100 - t->param * 70);
    Region r = xts_queued_exposures(t, c);
    xts_img *g = xts_read(t, c, 0, 0, CW, CH);
    for (int y = 0; y < CH; y++)
        for (int x = 0; x < CW; x++) {
            uint32_t want = XPointInRegion(r, x, y) ? 0x101010 : xts_tile_value(x, y);
            xts_check(t, xts_px(g, x, y) == want,
                      "pixel (%d,%d) is 0x%06x: neither kept contents nor an exposed background (want 0x%06x)", x, y,
                      xts_px(g, x, y), want);
        }
}

static void configure_notify(xts_ctx *t)
{
    Window c = content_child(t);
    xts_drain(t);
    XMoveWindow(t->dpy, c, 33, 44);
    XEvent ev;
    xts_check(t, xts_wait_event(t, c, ConfigureNotify, &ev, 2000), "no ConfigureNotify");
    xts_check(t, ev.xconfigure.x == 33 && ev.xconfigure.y == 44 && ev.xconfigure.width == CW,
              "ConfigureNotify reports %dx%d+%d+%d", ev.xconfigure.width, ev.xconfigure.height, ev.xconfigure.x,
              ev.xconfigure.y);
}

static void partly_off(xts_ctx *t)
{
    Window c = content_child(t);
    xts_drain(t);
    XMoveWindow(t->dpy, c, XTS_W - 20, XTS_H - 10);
    xts_sync(t);
    XMoveWindow(t->dpy, c, 20, 20);
    Region r = xts_queued_exposures(t, c);
    /* The part that was outside the parent was not visible: it must have
     * been exposed (contents lost) when it came back. */
    xts_check(t, XRectInRegion(r, 20, 10, CW - 20, CH - 10) == RectangleIn,
              "the part of the window that was clipped by its parent was not exposed when it came back");
    xts_img *g = xts_read(t, c, 0, 0, CW, CH);
    for (int y = 0; y < CH; y++)
        for (int x = 0; x < CW; x++) {
            uint32_t want = XPointInRegion(r, x, y) ? 0x101010 : xts_tile_value(x, y);
            xts_check(t, xts_px(g, x, y) == want, "pixel (%d,%d) is 0x%06x, want 0x%06x", x, y, xts_px(g, x, y), want);
        }
}

static const xts_assertion tests[] = {
    {1, "After XMoveWindow XGetGeometry reports the new position and unchanged size", geometry, 0},
    {2, "The area vacated by a moved window shows the parent's background", vacated, 0},
    {3, "After a move each pixel of the window holds its old contents, or lies in an Expose event and shows the background", contents, 0},
    {4, "A move to an overlapping position keeps contents or exposes them", contents, 1},
    {5, "ConfigureNotify reports the new position", configure_notify, 0},
    {6, "Window parts that were clipped by the parent are exposed when moved back into view", partly_off, 0},
};

XTS_SCRIPT("XMoveWindow", "window", tests)

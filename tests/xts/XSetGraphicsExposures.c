/* XSetGraphicsExposures: GraphicsExpose/NoExpose events from XCopyArea and
 * XCopyPlane (X11 protocol §CopyArea: regions of the source outside the
 * drawable or obscured without backing store are reported). */
#include "xts.h"

static void noexpose_visible(xts_ctx *t)
{
    XSetGraphicsExposures(t->dpy, t->gc, True);
    XCopyArea(t->dpy, t->win, t->win, t->gc, 0, 0, 20, 20, 50, 50);
    Region r = XCreateRegion();
    int n = xts_collect_exposures(t, t->win, GraphicsExpose, r, 2000);
    xts_check(t, n == -1, "a copy of a fully visible area gave %d GraphicsExpose events, want NoExpose", n);
}

static void off_source(xts_ctx *t)
{
    XSetGraphicsExposures(t->dpy, t->gc, True);
    /* source x -10..19: the strip x < 0 lies outside the window */
    XCopyArea(t->dpy, t->win, t->win, t->gc, -10, 0, 30, 20, 100, 50);
    Region r = XCreateRegion();
    int n = xts_collect_exposures(t, t->win, GraphicsExpose, r, 2000);
    xts_check(t, n > 0, "no GraphicsExpose for a source partly outside the window (got %d)", n);
    xts_check(t, xts_region_is_rect(r, 100, 50, 10, 20), "GraphicsExpose region is not the 10x20+100+50 destination strip");
}

static void off_false(xts_ctx *t)
{
    XSetGraphicsExposures(t->dpy, t->gc, False);
    XCopyArea(t->dpy, t->win, t->win, t->gc, -10, 0, 30, 20, 100, 50);
    XEvent ev;
    xts_check(t, !xts_wait_event(t, t->win, GraphicsExpose, &ev, 500), "event type %d with graphics_exposures False", ev.type);
}

static void default_true(xts_ctx *t)
{
    GC g = XCreateGC(t->dpy, t->win, 0, NULL);
    XGCValues v;
    XGetGCValues(t->dpy, g, GCGraphicsExposures, &v);
    xts_check(t, v.graphics_exposures == True, "default graphics_exposures %d", v.graphics_exposures);
    XCopyArea(t->dpy, t->win, t->win, g, 0, 0, 10, 10, 30, 30);
    XEvent ev;
    xts_check(t, xts_wait_event(t, t->win, GraphicsExpose, &ev, 2000) && ev.type == NoExpose,
              "no NoExpose with the default GC");
}

static void copyplane_events(xts_ctx *t)
{
    XSetGraphicsExposures(t->dpy, t->gc, True);
    Window src = xts_window(t, t->win, 0, 0, 40, 40, 0x000001);
    XCopyPlane(t->dpy, src, t->win, t->gc, 30, 30, 20, 20, 100, 100, 1);
    Region r = XCreateRegion();
    int n = xts_collect_exposures(t, t->win, GraphicsExpose, r, 2000);
    xts_check(t, n > 0, "no GraphicsExpose from XCopyPlane with a source partly outside (got %d)", n);
    Region want = XCreateRegion();
    XRectangle a = {110, 100, 10, 20}, b = {100, 110, 10, 10};
    XUnionRectWithRegion(&a, want, want);
    XUnionRectWithRegion(&b, want, want);
    xts_check(t, XEqualRegion(r, want), "GraphicsExpose region is not the L-shaped destination of the outside part");
}

static void pixmap_noexpose(xts_ctx *t)
{
    XSetGraphicsExposures(t->dpy, t->gc, True);
    Pixmap p = xts_pixmap(t, 20, 20, t->depth, 0);
    XCopyArea(t->dpy, p, t->win, t->gc, 0, 0, 20, 20, 0, 0);
    XEvent ev;
    xts_check(t, xts_wait_event(t, t->win, GraphicsExpose, &ev, 2000) && ev.type == NoExpose,
              "copy from inside a pixmap did not give NoExpose");
    xts_check(t, ev.xnoexpose.major_code == 62, "NoExpose major_code %d, want 62 (CopyArea)", ev.xnoexpose.major_code);
}

static void obscured_source(xts_ctx *t)
{
    XSetGraphicsExposures(t->dpy, t->gc, True);
    Window src = xts_window(t, t->root, XTS_X + XTS_W + 20, XTS_Y, 60, 60, 0x00ff00);
    Window cover = xts_window(t, t->root, XTS_X + XTS_W + 20, XTS_Y, 30, 60, 0x0000ff);
    (void)cover;
    XCopyArea(t->dpy, src, t->win, t->gc, 0, 0, 60, 60, 10, 10);
    Region r = XCreateRegion();
    int n = xts_collect_exposures(t, t->win, GraphicsExpose, r, 2000);
    xts_check(t, n > 0, "no GraphicsExpose for an obscured source (got %d)", n);
    xts_check(t, xts_region_is_rect(r, 10, 10, 30, 60), "GraphicsExpose region is not the obscured 30x60+10+10 part");
    xts_expect_pixel(t, t->win, 50, 30, 0x00ff00, "visible part copied");
}

static const xts_assertion tests[] = {
    {1, "With graphics_exposures True a copy of a fully visible source generates one NoExpose", noexpose_visible, 0},
    {2, "A source region outside the source window generates GraphicsExpose covering exactly the corresponding destination", off_source, 0},
    {3, "With graphics_exposures False no GraphicsExpose or NoExpose is generated", off_false, 0},
    {4, "A new GC has graphics_exposures True", default_true, 0},
    {5, "XCopyPlane from a partly outside source generates GraphicsExpose for the corresponding destination", copyplane_events, 0},
    {6, "A copy from a pixmap within its bounds generates NoExpose with major code CopyArea", pixmap_noexpose, 0},
    {7, "XCopyArea from a source region obscured by a sibling generates GraphicsExpose covering that region's destination", obscured_source, 0},
};

XTS_SCRIPT("XSetGraphicsExposures", "gc", tests)

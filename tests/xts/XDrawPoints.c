/* XDrawPoints: assertions on PolyPoint with several points and both
 * coordinate modes (X11 protocol §PolyPoint). */
#include "xts.h"

static void origin(xts_ctx *t)
{
    XPoint p[4] = {{1, 2}, {100, 50}, {199, 159}, {0, 159}};
    XDrawPoints(t->dpy, t->win, t->gc, p, 4, CoordModeOrigin);
    xts_img *e = xts_winimg();
    for (int i = 0; i < 4; i++)
        xts_img_set(e, p[i].x, p[i].y, XTS_FG);
    xts_expect_win(t, e, "CoordModeOrigin points");
}

static void previous(xts_ctx *t)
{
    XPoint p[4] = {{10, 10}, {5, 0}, {0, 7}, {-12, -3}};
    XDrawPoints(t->dpy, t->win, t->gc, p, 4, CoordModePrevious);
    xts_img *e = xts_winimg();
    xts_img_set(e, 10, 10, XTS_FG);
    xts_img_set(e, 15, 10, XTS_FG);
    xts_img_set(e, 15, 17, XTS_FG);
    xts_img_set(e, 3, 14, XTS_FG);
    xts_expect_win(t, e, "CoordModePrevious points");
}

static void partly_outside(xts_ctx *t)
{
    XPoint p[4] = {{-5, 10}, {20, 20}, {250, 20}, {30, 200}};
    XDrawPoints(t->dpy, t->win, t->gc, p, 4, CoordModeOrigin);
    xts_img *e = xts_winimg();
    xts_img_set(e, 20, 20, XTS_FG);
    xts_expect_win(t, e, "only the point inside the window");
}

static void prev_from_outside(xts_ctx *t)
{
    XPoint p[2] = {{-20, -20}, {30, 25}};
    XDrawPoints(t->dpy, t->win, t->gc, p, 2, CoordModePrevious);
    xts_img *e = xts_winimg();
    xts_img_set(e, 10, 5, XTS_FG);
    xts_expect_win(t, e, "relative point after one outside");
}

static void many(xts_ctx *t)
{
    enum { N = 5000 };
    static XPoint p[N];
    for (int i = 0; i < N; i++) {
        p[i].x = (short)(i % XTS_W);
        p[i].y = (short)((i / XTS_W) * 2);
    }
    XDrawPoints(t->dpy, t->win, t->gc, p, N, CoordModeOrigin);
    xts_img *e = xts_winimg();
    for (int i = 0; i < N; i++)
        xts_img_set(e, p[i].x, p[i].y, XTS_FG);
    xts_expect_win(t, e, "5000 points (more than one request)");
}

static void on_pixmap(xts_ctx *t)
{
    Pixmap pm = xts_pixmap(t, 16, 16, t->depth, 0x111111);
    XPoint p[3] = {{0, 0}, {15, 15}, {7, 8}};
    XDrawPoints(t->dpy, pm, t->gc, p, 3, CoordModeOrigin);
    xts_img *e = xts_img_new(16, 16, 0x111111);
    for (int i = 0; i < 3; i++)
        xts_img_set(e, p[i].x, p[i].y, XTS_FG);
    xts_expect_region(t, pm, 0, 0, e, "pixmap points");
}

static void function_and(xts_ctx *t)
{
    XSetFunction(t->dpy, t->gc, GXand);
    XSetForeground(t->dpy, t->gc, 0x0f0f0f);
    XPoint p[2] = {{4, 4}, {5, 5}};
    XDrawPoints(t->dpy, t->win, t->gc, p, 2, CoordModeOrigin);
    xts_expect_pixel(t, t->win, 4, 4, XTS_WINBG & 0x0f0f0f, "GXand point");
    xts_expect_pixel(t, t->win, 5, 5, XTS_WINBG & 0x0f0f0f, "GXand point");
}

static void origin_in_clip(xts_ctx *t)
{
    XRectangle r = {0, 0, 5, 5};
    XSetClipRectangles(t->dpy, t->gc, 50, 60, &r, 1, Unsorted);
    XPoint p[3] = {{52, 62}, {49, 62}, {55, 64}};
    XDrawPoints(t->dpy, t->win, t->gc, p, 3, CoordModeOrigin);
    xts_img *e = xts_winimg();
    xts_img_set(e, 52, 62, XTS_FG);
    xts_expect_win(t, e, "clip rectangles relative to clip origin (50,60)");
}

static const xts_assertion tests[] = {
    {1, "With CoordModeOrigin every point is drawn at its coordinates and no other pixel changes", origin, 0},
    {2, "With CoordModePrevious each point after the first is relative to the previous point", previous, 0},
    {3, "Points outside the drawable are clipped; those inside are drawn", partly_outside, 0},
    {4, "With CoordModePrevious a point outside the drawable still sets the origin for the next", prev_from_outside, 0},
    {5, "5000 points in one call (split over requests by Xlib) are all drawn", many, 0},
    {6, "Points drawn on a pixmap are read back at their coordinates", on_pixmap, 0},
    {7, "Points are combined with the destination by the GC function (GXand)", function_and, 0},
    {8, "Clip rectangles are interpreted relative to the clip origin", origin_in_clip, 0},
};

XTS_SCRIPT("XDrawPoints", "drawing", tests)

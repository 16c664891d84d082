/* XSetClipRectangles: the clip list, relative to the clip origin (X11
 * protocol §SetClipRectangles). */
#include "xts.h"

static void single(xts_ctx *t)
{
    XRectangle r = {20, 30, 40, 25};
    XSetClipRectangles(t->dpy, t->gc, 0, 0, &r, 1, Unsorted);
    XFillRectangle(t->dpy, t->win, t->gc, 0, 0, XTS_W, XTS_H);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 20, 30, 40, 25, XTS_FG);
    xts_expect_win(t, e, "one clip rectangle");
}

static void origin(xts_ctx *t)
{
    XRectangle r = {0, 0, 10, 10};
    XSetClipRectangles(t->dpy, t->gc, 33, 44, &r, 1, Unsorted);
    XFillRectangle(t->dpy, t->win, t->gc, 0, 0, XTS_W, XTS_H);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 33, 44, 10, 10, XTS_FG);
    xts_expect_win(t, e, "clip rectangle relative to the clip origin");
}

static void several(xts_ctx *t)
{
    XRectangle r[3] = {{0, 0, 10, 10}, {50, 0, 10, 10}, {0, 100, 100, 5}};
    XSetClipRectangles(t->dpy, t->gc, 0, 0, r, 3, Unsorted);
    XFillRectangle(t->dpy, t->win, t->gc, 0, 0, XTS_W, XTS_H);
    xts_img *e = xts_winimg();
    for (int i = 0; i < 3; i++)
        xts_img_rect(e, r[i].x, r[i].y, r[i].width, r[i].height, XTS_FG);
    xts_expect_win(t, e, "union of three clip rectangles");
}

static void empty(xts_ctx *t)
{
    XSetClipRectangles(t->dpy, t->gc, 0, 0, NULL, 0, Unsorted);
    XFillRectangle(t->dpy, t->win, t->gc, 0, 0, XTS_W, XTS_H);
    XDrawLine(t->dpy, t->win, t->gc, 0, 0, 100, 100);
    xts_expect_win(t, xts_winimg(), "empty clip list");
}

static void banded_ok(xts_ctx *t)
{
    XRectangle r[3] = {{0, 0, 10, 10}, {20, 0, 10, 10}, {0, 20, 30, 5}};
    XSetClipRectangles(t->dpy, t->gc, 0, 0, r, 3, YXBanded);
    XFillRectangle(t->dpy, t->win, t->gc, 0, 0, XTS_W, XTS_H);
    xts_img *e = xts_winimg();
    for (int i = 0; i < 3; i++)
        xts_img_rect(e, r[i].x, r[i].y, r[i].width, r[i].height, XTS_FG);
    xts_expect_win(t, e, "YXBanded clip list");
}

static void clip_none(xts_ctx *t)
{
    XRectangle r = {0, 0, 10, 10};
    XSetClipRectangles(t->dpy, t->gc, 0, 0, &r, 1, Unsorted);
    XSetClipMask(t->dpy, t->gc, None);
    XFillRectangle(t->dpy, t->win, t->gc, 0, 0, XTS_W, XTS_H);
    xts_expect_win(t, xts_img_new(XTS_W, XTS_H, XTS_FG), "clip mask None after clip rectangles");
}

static void copy_clipped(xts_ctx *t)
{
    Pixmap p = xts_pixmap(t, 50, 50, t->depth, 0x123123);
    XRectangle r = {10, 10, 5, 5};
    XSetClipRectangles(t->dpy, t->gc, 0, 0, &r, 1, Unsorted);
    XCopyArea(t->dpy, p, t->win, t->gc, 0, 0, 50, 50, 0, 0);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 10, 10, 5, 5, 0x123123);
    xts_expect_win(t, e, "XCopyArea through a clip rectangle");
}

static const xts_assertion tests[] = {
    {1, "Drawing is restricted to the clip rectangle", single, 0},
    {2, "Clip rectangles are relative to the clip origin given", origin, 0},
    {3, "Drawing is restricted to the union of several clip rectangles", several, 0},
    {4, "An empty clip rectangle list disables all drawing", empty, 0},
    {5, "Correctly YXBanded clip rectangles are accepted and clip to their union", banded_ok, 0},
    {6, "XSetClipMask None after clip rectangles removes the clip", clip_none, 0},
    {7, "XCopyArea is clipped by the clip rectangles", copy_clipped, 0},
};

XTS_SCRIPT("XSetClipRectangles", "gc", tests)

/* XDrawPoint: assertions on drawing a single point (PolyPoint request,
 * X11 protocol §PolyPoint; Xlib §8.3.1). */
#include "xts.h"

static xts_img *bg_img(void) { return xts_img_new(XTS_W, XTS_H, XTS_WINBG); }

static void only_that_pixel(xts_ctx *t)
{
    XDrawPoint(t->dpy, t->win, t->gc, 37, 21);
    xts_img *e = bg_img();
    xts_img_set(e, 37, 21, XTS_FG);
    xts_expect_region(t, t->win, 0, 0, e, "point (37,21)");
}

static void corner(xts_ctx *t)
{
    int x = t->param ? XTS_W - 1 : 0, y = t->param ? XTS_H - 1 : 0;
    XDrawPoint(t->dpy, t->win, t->gc, x, y);
    xts_img *e = bg_img();
    xts_img_set(e, x, y, XTS_FG);
    xts_expect_region(t, t->win, 0, 0, e, "corner point");
}

static void outside(xts_ctx *t)
{
    XDrawPoint(t->dpy, t->win, t->gc, -1, 5);
    XDrawPoint(t->dpy, t->win, t->gc, 5, -1);
    XDrawPoint(t->dpy, t->win, t->gc, XTS_W, 5);
    XDrawPoint(t->dpy, t->win, t->gc, 5, XTS_H);
    xts_expect_region(t, t->win, 0, 0, bg_img(), "points outside the window");
    /* Nor may they reach the root just outside the window. */
    xts_img *r = xts_read(t, t->root, XTS_X - 1, XTS_Y - 1, 1, 1);
    xts_check(t, xts_px(r, 0, 0) != XTS_FG, "point at (-1,-1) reached the root");
}

static void xor_twice(xts_ctx *t)
{
    XSetFunction(t->dpy, t->gc, GXxor);
    XDrawPoint(t->dpy, t->win, t->gc, 50, 50);
    xts_expect_pixel(t, t->win, 50, 50, (XTS_FG ^ XTS_WINBG), "after one xor");
    XDrawPoint(t->dpy, t->win, t->gc, 50, 50);
    xts_expect_region(t, t->win, 0, 0, bg_img(), "after two xors");
}

static void uses_foreground(xts_ctx *t)
{
    XSetForeground(t->dpy, t->gc, 0x123456);
    XSetBackground(t->dpy, t->gc, 0x654321);
    XDrawPoint(t->dpy, t->win, t->gc, 10, 10);
    xts_expect_pixel(t, t->win, 10, 10, 0x123456, "foreground 0x123456");
}

static void on_pixmap(xts_ctx *t)
{
    Pixmap p = xts_pixmap(t, 40, 30, t->depth, 0x000000);
    XDrawPoint(t->dpy, p, t->gc, 39, 29);
    XDrawPoint(t->dpy, p, t->gc, 3, 4);
    xts_img *e = xts_img_new(40, 30, 0);
    xts_img_set(e, 39, 29, XTS_FG);
    xts_img_set(e, 3, 4, XTS_FG);
    xts_expect_region(t, p, 0, 0, e, "pixmap points");
}

static void line_attrs_ignored(xts_ctx *t)
{
    XSetLineAttributes(t->dpy, t->gc, 9, LineOnOffDash, CapProjecting,
                       JoinRound);
    XDrawPoint(t->dpy, t->win, t->gc, 60, 60);
    xts_img *e = bg_img();
    xts_img_set(e, 60, 60, XTS_FG);
    xts_expect_region(t, t->win, 0, 0, e, "wide-line GC point");
}

static void clipped(xts_ctx *t)
{
    XRectangle r = {20, 20, 10, 10};
    XSetClipRectangles(t->dpy, t->gc, 0, 0, &r, 1, Unsorted);
    XDrawPoint(t->dpy, t->win, t->gc, 25, 25);
    XDrawPoint(t->dpy, t->win, t->gc, 35, 25);
    xts_img *e = bg_img();
    xts_img_set(e, 25, 25, XTS_FG);
    xts_expect_region(t, t->win, 0, 0, e, "clipped points");
}

static void plane_mask(xts_ctx *t)
{
    XSetPlaneMask(t->dpy, t->gc, 0x00ff00);
    XSetForeground(t->dpy, t->gc, 0xffffff);
    XDrawPoint(t->dpy, t->win, t->gc, 70, 7);
    xts_expect_pixel(t, t->win, 70, 7, (XTS_WINBG & ~0x00ff00UL) | 0x00ff00,
                     "plane mask 0x00ff00");
}

static void child_clips(xts_ctx *t)
{
    Window c = xts_window(t, t->win, 10, 10, 20, 20, 0x00ff00);
    XDrawPoint(t->dpy, t->win, t->gc, 15, 15);
    xts_expect_pixel(t, c, 5, 5, 0x00ff00, "child pixel under the point");
}

static const xts_assertion tests[] = {
    {1, "A point drawn at (x,y) sets exactly pixel (x,y) to the foreground and changes no other pixel", only_that_pixel, 0},
    {2, "A point at the drawable's origin (0,0) is drawn", corner, 0},
    {3, "A point at (width-1,height-1) is drawn", corner, 1},
    {4, "Points outside the drawable's bounds are clipped and change no pixel", outside, 0},
    {5, "The point is combined with the destination by the GC function: GXxor twice restores the pixel", xor_twice, 0},
    {6, "The point is drawn in the GC foreground, not the background", uses_foreground, 0},
    {7, "Points drawn on a pixmap are read back by XGetImage at their coordinates", on_pixmap, 0},
    {8, "line_width, line_style, cap_style and join_style do not affect a point: one pixel only", line_attrs_ignored, 0},
    {9, "A point outside the GC clip rectangles is not drawn, one inside is", clipped, 0},
    {10, "Only the planes in plane_mask are modified by the point", plane_mask, 0},
    {11, "With subwindow_mode ClipByChildren a point over an inferior does not change it", child_clips, 0},
};

XTS_SCRIPT("XDrawPoint", "drawing", tests)

/* XSetClipOrigin: the clip origin moves the clip mask or rectangles,
 * relative to the origin of the drawable (X11 protocol §CreateGC). */
#include "xts.h"

static void move_rects(xts_ctx *t)
{
    XRectangle r = {5, 5, 10, 10};
    XSetClipRectangles(t->dpy, t->gc, 0, 0, &r, 1, Unsorted);
    XSetClipOrigin(t->dpy, t->gc, t->param, t->param + 3);
    XFillRectangle(t->dpy, t->win, t->gc, 0, 0, XTS_W, XTS_H);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 5 + t->param, 8 + t->param, 10, 10, XTS_FG);
    xts_expect_win(t, e, "clip rectangles moved by the clip origin");
}

static void negative(xts_ctx *t)
{
    XSetClipMask(t->dpy, t->gc, xts_bitmap(t, 4, 4, "################"));
    XSetClipOrigin(t->dpy, t->gc, -2, -1);
    XFillRectangle(t->dpy, t->win, t->gc, 0, 0, 20, 20);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 0, 0, 2, 3, XTS_FG);
    xts_expect_win(t, e, "clip mask at (-2,-1)");
}

static void child_relative(xts_ctx *t)
{
    Window c = xts_window(t, t->win, 30, 30, 50, 50, 0);
    XRectangle r = {0, 0, 10, 10};
    XSetClipRectangles(t->dpy, t->gc, 20, 20, &r, 1, Unsorted);
    XFillRectangle(t->dpy, c, t->gc, 0, 0, 50, 50);
    xts_img *e = xts_img_new(50, 50, 0);
    xts_img_rect(e, 20, 20, 10, 10, XTS_FG);
    xts_expect_region(t, c, 0, 0, e, "clip origin relative to the child drawable");
}

static void getvalues(xts_ctx *t)
{
    XSetClipOrigin(t->dpy, t->gc, 17, -4);
    XGCValues v;
    XGetGCValues(t->dpy, t->gc, GCClipXOrigin | GCClipYOrigin, &v);
    xts_check(t, v.clip_x_origin == 17 && v.clip_y_origin == -4, "clip origin reads back (%d,%d)", v.clip_x_origin,
              v.clip_y_origin);
}

static const xts_assertion tests[] = {
    {1, "XSetClipOrigin (20,23) moves clip rectangles by (20,23)", move_rects, 20},
    {2, "XSetClipOrigin (100,103) moves clip rectangles by (100,103)", move_rects, 100},
    {3, "A negative clip origin moves the clip mask up and left; the part off the drawable is lost", negative, 0},
    {4, "The clip origin is relative to the destination drawable used in the request", child_relative, 0},
    {5, "XGetGCValues returns the clip origin set", getvalues, 0},
};

XTS_SCRIPT("XSetClipOrigin", "gc", tests)

/* XDrawRectangles: assertions on several outlines in one PolyRectangle
 * request (X11 protocol §PolyRectangle: intersecting rectangles draw the
 * intersecting pixels multiple times). */
#include "xts.h"

static void outline(xts_img *e, int x, int y, int w, int h, uint32_t v)
{
    xts_img_rect(e, x, y, w + 1, 1, v);
    xts_img_rect(e, x, y + h, w + 1, 1, v);
    xts_img_rect(e, x, y, 1, h + 1, v);
    xts_img_rect(e, x + w, y, 1, h + 1, v);
}

static void each(xts_ctx *t)
{
    XRectangle r[3] = {{5, 5, 20, 20}, {50, 10, 30, 5}, {100, 100, 60, 40}};
    XDrawRectangles(t->dpy, t->win, t->gc, r, 3);
    xts_img *e = xts_winimg();
    for (int i = 0; i < 3; i++)
        outline(e, r[i].x, r[i].y, r[i].width, r[i].height, XTS_FG);
    xts_expect_win(t, e, "three outlines");
}

static void xor_twice(xts_ctx *t)
{
    XSetFunction(t->dpy, t->gc, GXxor);
    XRectangle r[2] = {{10, 10, 40, 40}, {30, 30, 40, 40}};
    XDrawRectangles(t->dpy, t->win, t->gc, r, 2);
    /* (50,30) lies on the right edge of the first and top edge of the second */
    xts_expect_pixel(t, t->win, 50, 30, XTS_WINBG, "intersection drawn twice");
    xts_expect_pixel(t, t->win, 50, 20, XTS_FG ^ XTS_WINBG, "edge pixel drawn once");
}

static void none(xts_ctx *t)
{
    XRectangle r[1] = {{5, 5, 20, 20}};
    XDrawRectangles(t->dpy, t->win, t->gc, r, 0);
    xts_expect_win(t, xts_winimg(), "nrectangles 0");
}

static void many(xts_ctx *t)
{
    XRectangle r[70];
    for (int i = 0; i < 70; i++)
        r[i] = (XRectangle){(short)(i % 10 * 19), (short)(i / 10 * 21), 10, 12};
    XDrawRectangles(t->dpy, t->win, t->gc, r, 70);
    xts_img *e = xts_winimg();
    for (int i = 0; i < 70; i++)
        outline(e, r[i].x, r[i].y, r[i].width, r[i].height, XTS_FG);
    xts_expect_win(t, e, "70 outlines");
}

static void wide(xts_ctx *t)
{
    XSetLineAttributes(t->dpy, t->gc, 2, LineSolid, CapButt, JoinMiter);
    XRectangle r[2] = {{10, 10, 30, 30}, {80, 10, 30, 30}};
    XDrawRectangles(t->dpy, t->win, t->gc, r, 2);
    xts_img *e = xts_winimg();
    for (int i = 0; i < 2; i++) {
        xts_img_rect(e, r[i].x - 1, 9, 32, 32, XTS_FG);
        xts_img_rect(e, r[i].x + 1, 11, 28, 28, XTS_WINBG);
    }
    xts_expect_win(t, e, "two wide outlines");
}

static const xts_assertion tests[] = {
    {1, "Each rectangle in the list is outlined", each, 0},
    {2, "If rectangles intersect, the intersecting pixels are drawn multiple times (GXxor restores them)", xor_twice, 0},
    {3, "With nrectangles 0 nothing is drawn", none, 0},
    {4, "70 rectangles in one call are all outlined", many, 0},
    {5, "Wide outlines use line_width and join_style for each rectangle", wide, 0},
};

XTS_SCRIPT("XDrawRectangles", "drawing", tests)

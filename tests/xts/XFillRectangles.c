/* XFillRectangles: assertions on PolyFillRectangle with several
 * rectangles ("if rectangles intersect, the intersecting pixels are drawn
 * multiple times"; X11 protocol §PolyFillRectangle). */
#include "xts.h"

static void each(xts_ctx *t)
{
    XRectangle r[3] = {{0, 0, 5, 5}, {20, 30, 40, 10}, {195, 155, 5, 5}};
    XFillRectangles(t->dpy, t->win, t->gc, r, 3);
    xts_img *e = xts_winimg();
    for (int i = 0; i < 3; i++)
        xts_img_rect(e, r[i].x, r[i].y, r[i].width, r[i].height, XTS_FG);
    xts_expect_win(t, e, "three rectangles");
}

static void xor_overlap(xts_ctx *t)
{
    XSetFunction(t->dpy, t->gc, GXxor);
    XRectangle r[2] = {{10, 10, 40, 40}, {30, 30, 40, 40}};
    XFillRectangles(t->dpy, t->win, t->gc, r, 2);
    xts_img *e = xts_winimg();
    uint32_t v = XTS_FG ^ XTS_WINBG;
    xts_img_rect(e, 10, 10, 40, 40, v);
    xts_img_rect(e, 30, 30, 40, 40, v);
    xts_img_rect(e, 30, 30, 20, 20, XTS_WINBG);
    xts_expect_win(t, e, "overlap drawn twice");
}

static void none(xts_ctx *t)
{
    XRectangle r[1] = {{0, 0, 50, 50}};
    XFillRectangles(t->dpy, t->win, t->gc, r, 0);
    xts_expect_win(t, xts_winimg(), "nrectangles 0");
}

static void many(xts_ctx *t)
{
    enum { N = 800 };
    static XRectangle r[N];
    for (int i = 0; i < N; i++)
        r[i] = (XRectangle){(short)(i % 40 * 5), (short)(i / 40 * 8), 3, 5};
    XFillRectangles(t->dpy, t->win, t->gc, r, N);
    xts_img *e = xts_winimg();
    for (int i = 0; i < N; i++)
        xts_img_rect(e, r[i].x, r[i].y, r[i].width, r[i].height, XTS_FG);
    xts_expect_win(t, e, "800 rectangles (several requests)");
}

static void zero_size(xts_ctx *t)
{
    XRectangle r[2] = {{10, 10, 0, 20}, {30, 10, 20, 0}};
    XFillRectangles(t->dpy, t->win, t->gc, r, 2);
    xts_expect_win(t, xts_winimg(), "zero-width and zero-height rectangles");
}

static void clip_rects(xts_ctx *t)
{
    XRectangle c[2] = {{0, 0, 30, 160}, {100, 0, 30, 160}};
    XSetClipRectangles(t->dpy, t->gc, 0, 0, c, 2, YXBanded);
    XRectangle r[1] = {{10, 20, 150, 30}};
    XFillRectangles(t->dpy, t->win, t->gc, r, 1);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 10, 20, 20, 30, XTS_FG);
    xts_img_rect(e, 100, 20, 30, 30, XTS_FG);
    xts_expect_win(t, e, "fill through two clip rectangles");
}

static const xts_assertion tests[] = {
    {1, "Each rectangle in the list is filled exactly", each, 0},
    {2, "If rectangles intersect, the intersecting pixels are drawn multiple times (GXxor)", xor_overlap, 0},
    {3, "With nrectangles 0 nothing is drawn", none, 0},
    {4, "800 rectangles in one call are all filled", many, 0},
    {5, "Rectangles of zero width or zero height fill no pixel", zero_size, 0},
    {6, "Rectangles are clipped to the union of the GC clip rectangles", clip_rects, 0},
};

XTS_SCRIPT("XFillRectangles", "drawing", tests)

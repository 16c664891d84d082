/* XFillArcs: assertions on PolyFillArc with several arcs ("if regions
 * intersect, the intersecting pixels are drawn multiple times"; X11
 * protocol §PolyFillArc). */
#include "xts.h"

static xts_img *got(xts_ctx *t) { return xts_read(t, t->win, 0, 0, XTS_W, XTS_H); }

static void each(xts_ctx *t)
{
    XArc a[3] = {{0, 0, 50, 50, 0, 360 * 64}, {60, 0, 50, 80, 0, 360 * 64}, {120, 80, 70, 70, 90 * 64, 90 * 64}};
    XFillArcs(t->dpy, t->win, t->gc, a, 3);
    xts_img *g = got(t);
    for (int i = 0; i < 3; i++) {
        xts_arc c = {a[i].x, a[i].y, a[i].width, a[i].height, a[i].angle1 / 64.0, a[i].angle2 / 64.0, 0, true, false, 1.5};
        for (int y = 0; y < XTS_H; y++)
            for (int x = 0; x < XTS_W; x++)
                if (xts_arc_classify(x, y, &c) > 0 && xts_px(g, x, y) != XTS_FG)
                    xts_fail(t, "arc %d: pixel (%d,%d) well inside not filled", i, x, y);
    }
    xts_expect_pixel(t, t->win, 180, 100, XTS_WINBG, "outside the quarter pie of arc 3");
}

static void xor_overlap(xts_ctx *t)
{
    XSetFunction(t->dpy, t->gc, GXxor);
    XArc a[2] = {{20, 20, 100, 100, 0, 360 * 64}, {60, 20, 100, 100, 0, 360 * 64}};
    XFillArcs(t->dpy, t->win, t->gc, a, 2);
    xts_expect_pixel(t, t->win, 90, 70, XTS_WINBG, "inside both discs: drawn twice");
    xts_expect_pixel(t, t->win, 30, 70, XTS_FG ^ XTS_WINBG, "inside the first only");
    xts_expect_pixel(t, t->win, 150, 70, XTS_FG ^ XTS_WINBG, "inside the second only");
}

static void none(xts_ctx *t)
{
    XArc a[1] = {{0, 0, 50, 50, 0, 360 * 64}};
    XFillArcs(t->dpy, t->win, t->gc, a, 0);
    xts_expect_win(t, xts_winimg(), "narcs 0");
}

static void chords(xts_ctx *t)
{
    XSetArcMode(t->dpy, t->gc, ArcChord);
    XArc a[2] = {{10, 10, 80, 80, 0, 90 * 64}, {100, 10, 80, 80, 180 * 64, 90 * 64}};
    XFillArcs(t->dpy, t->win, t->gc, a, 2);
    xts_expect_pixel(t, t->win, 55, 45, XTS_WINBG, "arc 1: centre side of its chord");
    xts_expect_pixel(t, t->win, 135, 55, XTS_WINBG, "arc 2: centre side of its chord");
    xts_expect_pixel(t, t->win, 75, 30, XTS_FG, "arc 1: between chord and arc");
    xts_expect_pixel(t, t->win, 115, 70, XTS_FG, "arc 2: between chord and arc");
}

static void many(xts_ctx *t)
{
    XArc a[60];
    for (int i = 0; i < 60; i++)
        a[i] = (XArc){(short)(i % 10 * 20), (short)(i / 10 * 25), 16, 16, 0, 360 * 64};
    XFillArcs(t->dpy, t->win, t->gc, a, 60);
    xts_img *g = got(t);
    for (int i = 0; i < 60; i++)
        xts_check(t, xts_px(g, a[i].x + 8, a[i].y + 8) == XTS_FG, "disc %d centre not filled", i);
    xts_check(t, xts_px(g, 18, 0) == XTS_WINBG, "gap between discs filled");
}

static const xts_assertion tests[] = {
    {1, "Each arc in the list is filled", each, 0},
    {2, "If filled arcs intersect, the intersecting pixels are drawn multiple times (GXxor)", xor_overlap, 0},
    {3, "With narcs 0 nothing is drawn", none, 0},
    {4, "arc_mode ArcChord applies to every arc in the list", chords, 0},
    {5, "60 filled arcs in one call are all drawn", many, 0},
};

XTS_SCRIPT("XFillArcs", "drawing", tests)

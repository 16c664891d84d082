/* XDrawArcs: assertions on PolyArc with several arcs ("if two arcs do
 * not join and intersect, the intersecting pixels are drawn multiple
 * times"; X11 protocol §PolyArc). */
#include "xts.h"

#include <math.h>

static xts_img *got(xts_ctx *t) { return xts_read(t, t->win, 0, 0, XTS_W, XTS_H); }

static void each(xts_ctx *t)
{
    XSetLineAttributes(t->dpy, t->gc, 6, LineSolid, CapButt, JoinMiter);
    XArc a[2] = {{10, 10, 60, 60, 0, 360 * 64}, {110, 60, 80, 80, 0, 360 * 64}};
    XDrawArcs(t->dpy, t->win, t->gc, a, 2);
    xts_img *g = got(t);
    for (int i = 0; i < 2; i++) {
        xts_arc c = {a[i].x, a[i].y, a[i].width, a[i].height, 0, 360, 6, false, false, 1.0};
        for (int y = 0; y < XTS_H; y++)
            for (int x = 0; x < XTS_W; x++)
                if (xts_arc_classify(x, y, &c) > 0 && xts_px(g, x, y) != XTS_FG)
                    xts_fail(t, "arc %d: pixel (%d,%d) well inside not drawn", i, x, y);
    }
    xts_expect_pixel(t, t->win, 90, 40, XTS_WINBG, "between the arcs");
}

static void xor_intersect(xts_ctx *t)
{
    XSetFunction(t->dpy, t->gc, GXxor);
    XSetLineAttributes(t->dpy, t->gc, 10, LineSolid, CapButt, JoinMiter);
    XArc a[2] = {{20, 20, 100, 100, 0, 360 * 64}, {80, 20, 100, 100, 0, 360 * 64}};
    XDrawArcs(t->dpy, t->win, t->gc, a, 2);
    /* The circles (70,70) r50 and (130,70) r50 cross at (100, 70 +- 40). */
    xts_expect_pixel(t, t->win, 100, 30, XTS_WINBG, "crossing point drawn twice");
    xts_expect_pixel(t, t->win, 70, 20, XTS_FG ^ XTS_WINBG, "top of the first circle drawn once");
}

static void none(xts_ctx *t)
{
    XArc a[1] = {{10, 10, 60, 60, 0, 360 * 64}};
    XDrawArcs(t->dpy, t->win, t->gc, a, 0);
    xts_expect_win(t, xts_winimg(), "narcs 0");
}

static void many(xts_ctx *t)
{
    XSetLineAttributes(t->dpy, t->gc, 4, LineSolid, CapButt, JoinMiter);
    XArc a[40];
    for (int i = 0; i < 40; i++)
        a[i] = (XArc){(short)(i % 8 * 25), (short)(i / 8 * 32), 20, 20, 0, 360 * 64};
    XDrawArcs(t->dpy, t->win, t->gc, a, 40);
    xts_img *g = got(t);
    for (int i = 0; i < 40; i++) {
        /* the rightmost point of each circle's path: (x+20, y+10) */
        int x = a[i].x + 19, y = a[i].y + 10;
        xts_check(t, xts_px(g, x, y) == XTS_FG, "arc %d: (%d,%d) not drawn", i, x, y);
        xts_check(t, xts_px(g, a[i].x + 10, a[i].y + 10) == XTS_WINBG, "arc %d: centre drawn", i);
    }
}

static void thin_each(xts_ctx *t)
{
    XArc a[2] = {{10, 10, 40, 40, 0, 180 * 64}, {10, 90, 40, 40, 180 * 64, 180 * 64}};
    XDrawArcs(t->dpy, t->win, t->gc, a, 2);
    xts_img *g = got(t);
    for (int y = 0; y < XTS_H; y++)
        for (int x = 0; x < XTS_W; x++)
            if (xts_px(g, x, y) == XTS_FG) {
                bool top = y <= 32 && fabs(hypot(x - 30, y - 30) - 20) <= 1.5;
                bool bot = y >= 108 && fabs(hypot(x - 30, y - 110) - 20) <= 1.5;
                xts_check(t, top || bot, "pixel (%d,%d) drawn off both half circles", x, y);
            }
    xts_check(t, xts_px(g, 30, 10) == XTS_FG || xts_px(g, 30, 11) == XTS_FG, "top of the upper half circle");
    xts_check(t, xts_px(g, 30, 130) == XTS_FG || xts_px(g, 30, 129) == XTS_FG, "bottom of the lower half circle");
}

static const xts_assertion tests[] = {
    {1, "Each arc in the list is drawn", each, 0},
    {2, "Two wide arcs that intersect without joining draw the intersecting pixels twice (GXxor)", xor_intersect, 0},
    {3, "With narcs 0 nothing is drawn", none, 0},
    {4, "40 arcs in one call are all drawn", many, 0},
    {5, "Thin half-circle arcs draw only along their own halves", thin_each, 0},
};

XTS_SCRIPT("XDrawArcs", "drawing", tests)

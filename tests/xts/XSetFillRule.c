/* XSetFillRule: EvenOddRule and WindingRule for FillPolygon (X11 protocol
 * §CreateGC fill-rule). */
#include "xts.h"

/* Two overlapping squares traced in the same direction: winding 2 inside
 * the overlap, opposite directions: winding 0. */
static XPoint same_dir[10] = {{10, 10}, {90, 10}, {90, 90}, {10, 90}, {10, 10},
                              {50, 50}, {130, 50}, {130, 130}, {50, 130}, {50, 50}};
static XPoint opp_dir[10] = {{10, 10}, {90, 10}, {90, 90}, {10, 90}, {10, 10},
                             {50, 50}, {50, 130}, {130, 130}, {130, 50}, {50, 50}};

static void run(xts_ctx *t, XPoint *p, int rule, bool overlap_filled)
{
    if (rule >= 0)
        XSetFillRule(t->dpy, t->gc, rule);
    XFillPolygon(t->dpy, t->win, t->gc, p, 10, Complex, CoordModeOrigin);
    xts_img *e = xts_winimg();
    xts_img_poly(e, p, 10, rule < 0 ? EvenOddRule : rule, XTS_FG);
    xts_expect_win(t, e, "overlapping squares");
    xts_expect_pixel(t, t->win, 70, 70, overlap_filled ? XTS_FG : XTS_WINBG, "overlap");
}

static void evenodd(xts_ctx *t) { run(t, same_dir, EvenOddRule, false); }
static void winding_same(xts_ctx *t) { run(t, same_dir, WindingRule, true); }
static void winding_opp(xts_ctx *t) { run(t, opp_dir, WindingRule, false); }
static void deflt(xts_ctx *t)
{
    GC g = XCreateGC(t->dpy, t->win, 0, NULL);
    XGCValues v;
    XGetGCValues(t->dpy, g, GCFillRule, &v);
    xts_check(t, v.fill_rule == EvenOddRule, "default fill_rule %d", v.fill_rule);
    run(t, same_dir, -1, false);
}
static void convex_same(xts_ctx *t)
{
    XPoint p[4] = {{20, 20}, {120, 30}, {110, 120}, {30, 100}};
    XSetFillRule(t->dpy, t->gc, WindingRule);
    XFillPolygon(t->dpy, t->win, t->gc, p, 4, Convex, CoordModeOrigin);
    xts_img *a = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    XClearWindow(t->dpy, t->win);
    XSetFillRule(t->dpy, t->gc, EvenOddRule);
    XFillPolygon(t->dpy, t->win, t->gc, p, 4, Convex, CoordModeOrigin);
    xts_img *b = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    xts_expect_img(t, a, b, "convex polygon: both rules");
}

static const xts_assertion tests[] = {
    {1, "EvenOddRule: a point crossed by an even number of edges (the overlap of two squares) is outside", evenodd, 0},
    {2, "WindingRule: the overlap of two squares traced the same way (winding 2) is inside", winding_same, 0},
    {3, "WindingRule: the overlap of two squares traced in opposite directions (winding 0) is outside", winding_opp, 0},
    {4, "The default fill_rule of a new GC is EvenOddRule", deflt, 0},
    {5, "For a simple convex polygon both rules fill the same pixels", convex_same, 0},
};

XTS_SCRIPT("XSetFillRule", "gc", tests)

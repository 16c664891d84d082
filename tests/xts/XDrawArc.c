/* XDrawArc: assertions on PolyArc with one arc (X11 protocol §PolyArc).
 * Thin arcs are device dependent and wide arc outlines may be approximated,
 * so only what the protocol fixes is asserted: pixels well inside the
 * line's outline are drawn, pixels well outside are not. */
#include "xts.h"

#include <math.h>

static xts_img *got(xts_ctx *t) { return xts_read(t, t->win, 0, 0, XTS_W, XTS_H); }

static void thin_circle(xts_ctx *t)
{
    XDrawArc(t->dpy, t->win, t->gc, 40, 20, 100, 100, 0, 360 * 64);
    xts_img *g = got(t);
    /* No pixel farther than 1.5 from the circle of radius 50 at (90,70). */
    for (int y = 0; y < XTS_H; y++)
        for (int x = 0; x < XTS_W; x++)
            if (xts_px(g, x, y) == XTS_FG && fabs(hypot(x - 90, y - 70) - 50) > 1.5)
                xts_fail(t, "pixel (%d,%d) drawn %.2f from the circle", x, y,
                         fabs(hypot(x - 90, y - 70) - 50));
    /* Every point of the path has a drawn pixel within 1.5. */
    for (int a = 0; a < 360; a += 3) {
        double px = 90 + 50 * cos(a * M_PI / 180), py = 70 - 50 * sin(a * M_PI / 180);
        bool near = false;
        for (int y = (int)py - 2; y <= (int)py + 2; y++)
            for (int x = (int)px - 2; x <= (int)px + 2; x++)
                if (x >= 0 && y >= 0 && x < XTS_W && y < XTS_H && xts_px(g, x, y) == XTS_FG &&
                    hypot(x - px, y - py) <= 1.5)
                    near = true;
        xts_check(t, near, "no pixel drawn near the path at %d degrees (%.1f,%.1f)", a, px, py);
    }
    xts_expect_pixel(t, t->win, 90, 70, XTS_WINBG, "centre of the thin circle");
}

static void wide(xts_ctx *t, int x, int y, int w, int h, int a1, int a2, int lw, double m)
{
    XSetLineAttributes(t->dpy, t->gc, (unsigned)lw, LineSolid, CapButt, JoinMiter);
    XDrawArc(t->dpy, t->win, t->gc, x, y, (unsigned)w, (unsigned)h, a1 * 64, a2 * 64);
    xts_arc c = {x, y, w, h, a1, a2, lw, false, false, m};
    xts_expect_classified(t, got(t), xts_arc_classify, &c, XTS_FG, "wide arc");
}

static void wide_full(xts_ctx *t) { wide(t, 40, 20, 120, 120, 0, 360, 10, 1.0); }
static void wide_q1(xts_ctx *t) { wide(t, 40, 20, 120, 120, 0, 90, 10, 1.0); }
static void wide_cw(xts_ctx *t) { wide(t, 40, 20, 120, 120, 0, -90, 10, 1.0); }
static void wide_left(xts_ctx *t) { wide(t, 40, 20, 120, 120, 90, 180, 8, 1.0); }
static void wide_over(xts_ctx *t) { wide(t, 40, 20, 120, 120, 45, 500, 8, 1.0); }
static void wide_ellipse(xts_ctx *t) { wide(t, 10, 30, 180, 90, 0, 360, 8, 2.5); }
static void wide_neg_start(xts_ctx *t) { wide(t, 40, 20, 120, 120, -45, 90, 8, 1.0); }

static void quadrant_thin(xts_ctx *t)
{
    XDrawArc(t->dpy, t->win, t->gc, 40, 20, 100, 100, 0, 90 * 64);
    xts_img *g = got(t);
    for (int y = 0; y < XTS_H; y++)
        for (int x = 0; x < XTS_W; x++)
            if (xts_px(g, x, y) == XTS_FG && (x < 88 || y > 72))
                xts_fail(t, "pixel (%d,%d) drawn outside the first quadrant arc", x, y);
    xts_expect_pixel(t, t->win, 90, 70, XTS_WINBG, "centre");
    xts_check(t, xts_count(g, XTS_FG) >= 60, "only %d pixels drawn for a quarter circle of radius 50",
              xts_count(g, XTS_FG));
}

static void xor_once(xts_ctx *t)
{
    XSetFunction(t->dpy, t->gc, GXxor);
    XSetLineAttributes(t->dpy, t->gc, 12, LineSolid, CapButt, JoinMiter);
    XDrawArc(t->dpy, t->win, t->gc, 40, 20, 120, 120, 0, 360 * 64);
    xts_arc c = {40, 20, 120, 120, 0, 360, 12, false, false, 1.0};
    xts_expect_classified(t, got(t), xts_arc_classify, &c, XTS_FG ^ XTS_WINBG, "GXxor wide circle");
}

static void clipped(xts_ctx *t)
{
    XRectangle r = {0, 0, 100, 160};
    XSetClipRectangles(t->dpy, t->gc, 0, 0, &r, 1, Unsorted);
    XSetLineAttributes(t->dpy, t->gc, 10, LineSolid, CapButt, JoinMiter);
    XDrawArc(t->dpy, t->win, t->gc, 40, 20, 120, 120, 0, 360 * 64);
    xts_img *g = got(t);
    for (int y = 0; y < XTS_H; y++)
        for (int x = 100; x < XTS_W; x++)
            xts_check(t, xts_px(g, x, y) == XTS_WINBG, "pixel (%d,%d) right of the clip drawn", x, y);
    xts_expect_pixel(t, t->win, 40 + 2, 80, XTS_FG, "left of the circle inside the clip");
}

static void zero_extent(xts_ctx *t)
{
    XSetLineAttributes(t->dpy, t->gc, 10, LineSolid, CapButt, JoinMiter);
    XDrawArc(t->dpy, t->win, t->gc, 40, 20, 120, 120, 0, 0);
    xts_expect_win(t, xts_winimg(), "wide arc with angle2 0 and CapButt");
}

static const xts_assertion tests[] = {
    {1, "A thin full circle: every drawn pixel lies within 1.5 pixels of the path, every point of the path has a drawn pixel within 1.5, the centre is not drawn", thin_circle, 0},
    {2, "A wide full circle sets the pixels well inside its annulus (radius r +- lw/2) and none well outside", wide_full, 0},
    {3, "Angles are counter-clockwise from three o'clock: a wide arc 0..90 degrees covers only the upper right quadrant", wide_q1, 0},
    {4, "A negative angle2 is clockwise: 0..-90 degrees covers only the lower right quadrant", wide_cw, 0},
    {5, "An arc from 90 degrees extending 180 covers the left half", wide_left, 0},
    {6, "An angle2 larger than 360 degrees is truncated to 360: a full annulus", wide_over, 0},
    {7, "A wide ellipse (w != h) sets pixels well inside its outline and none well outside", wide_ellipse, 0},
    {8, "A negative angle1 is measured clockwise from three o'clock", wide_neg_start, 0},
    {9, "A thin quarter arc draws only in its quadrant, along the whole quarter", quadrant_thin, 0},
    {10, "No pixel of a wide arc is drawn more than once (GXxor)", xor_once, 0},
    {11, "An arc is clipped by the GC clip rectangles", clipped, 0},
    {12, "A wide arc of zero extent with CapButt draws nothing", zero_extent, 0},
};

XTS_SCRIPT("XDrawArc", "drawing", tests)

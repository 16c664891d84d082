/* XFillPolygon: assertions on FillPolygon (X11 protocol §FillPolygon and
 * the fill-rule / pixel-centre rules of §CreateGC): the expected picture is
 * computed by xts_img_poly from the protocol's inclusion rule. */
#include "xts.h"

#include <math.h>

static void fill_and_check(xts_ctx *t, XPoint *p, int n, int shape, int rule,
                           const char *what)
{
    XSetFillRule(t->dpy, t->gc, rule);
    XFillPolygon(t->dpy, t->win, t->gc, p, n, shape, CoordModeOrigin);
    xts_img *e = xts_winimg();
    xts_img_poly(e, p, n, rule, XTS_FG);
    xts_expect_win(t, e, what);
}

static void triangle(xts_ctx *t)
{
    XPoint p[3] = {{20, 10}, {150, 60}, {40, 140}};
    fill_and_check(t, p, 3, Complex, EvenOddRule, "triangle");
}

static void as_rectangle(xts_ctx *t)
{
    XPoint p[4] = {{10, 20}, {60, 20}, {60, 50}, {10, 50}};
    XFillPolygon(t->dpy, t->win, t->gc, p, 4, Convex, CoordModeOrigin);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 10, 20, 50, 30, XTS_FG);
    xts_expect_win(t, e, "rectangular polygon = pixels [x1,x2) x [y1,y2)");
}

static void concave(xts_ctx *t)
{
    XPoint p[6] = {{10, 10}, {120, 10}, {120, 120}, {70, 40}, {30, 130}, {10, 60}};
    fill_and_check(t, p, 6, Nonconvex, EvenOddRule, "concave polygon");
}

static void star(xts_ctx *t)
{
    XPoint p[5];
    for (int i = 0; i < 5; i++) {
        double a = -M_PI / 2 + i * 4 * M_PI / 5;
        p[i].x = (short)lround(100 + 70 * cos(a));
        p[i].y = (short)lround(80 + 70 * sin(a));
    }
    fill_and_check(t, p, 5, Complex, t->param, t->param == EvenOddRule ? "EvenOdd star" : "Winding star");
    if (t->param == EvenOddRule)
        xts_expect_pixel(t, t->win, 100, 80, XTS_WINBG, "centre of the EvenOdd star");
    else
        xts_expect_pixel(t, t->win, 100, 80, XTS_FG, "centre of the Winding star");
}

static void previous(xts_ctx *t)
{
    XPoint p[4] = {{30, 30}, {80, 0}, {0, 60}, {-80, 0}};
    XFillPolygon(t->dpy, t->win, t->gc, p, 4, Convex, CoordModePrevious);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 30, 30, 80, 60, XTS_FG);
    xts_expect_win(t, e, "CoordModePrevious polygon");
}

static void auto_close(xts_ctx *t)
{
    XPoint open[3] = {{20, 20}, {120, 30}, {50, 100}};
    XPoint closed[4] = {{20, 20}, {120, 30}, {50, 100}, {20, 20}};
    XFillPolygon(t->dpy, t->win, t->gc, open, 3, Convex, CoordModeOrigin);
    xts_img *a = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    XClearWindow(t->dpy, t->win);
    XFillPolygon(t->dpy, t->win, t->gc, closed, 4, Convex, CoordModeOrigin);
    xts_img *b = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    xts_expect_img(t, a, b, "explicitly closed vs implicitly closed");
    xts_img *e = xts_winimg();
    xts_img_poly(e, open, 3, EvenOddRule, XTS_FG);
    xts_expect_img(t, e, a, "implicitly closed triangle");
}

static void convex_hint(xts_ctx *t)
{
    XPoint p[5] = {{50, 10}, {110, 40}, {100, 110}, {30, 120}, {10, 50}};
    fill_and_check(t, p, 5, Convex, EvenOddRule, "convex pentagon with the Convex hint");
}

static void degenerate(xts_ctx *t)
{
    XPoint p[3] = {{10, 10}, {50, 50}, {90, 90}};
    XFillPolygon(t->dpy, t->win, t->gc, p, 3, Complex, CoordModeOrigin);
    xts_expect_win(t, xts_winimg(), "collinear polygon has no interior");
}

static void outside_parts(xts_ctx *t)
{
    XPoint p[3] = {{-60, -40}, {260, 80}, {20, 300}};
    fill_and_check(t, p, 3, Convex, EvenOddRule, "triangle beyond the window edges");
}

static void xor_once(xts_ctx *t)
{
    XSetFunction(t->dpy, t->gc, GXxor);
    XPoint p[8] = {{10, 10}, {100, 10}, {100, 100}, {40, 100}, {40, 40}, {140, 40}, {140, 130}, {10, 130}};
    XSetFillRule(t->dpy, t->gc, WindingRule);
    XFillPolygon(t->dpy, t->win, t->gc, p, 8, Complex, CoordModeOrigin);
    xts_img *e = xts_winimg();
    xts_img_poly(e, p, 8, WindingRule, XTS_FG ^ XTS_WINBG);
    xts_expect_win(t, e, "self-overlapping polygon drawn once per pixel");
}

static void shared_edge(xts_ctx *t)
{
    /* Two triangles sharing a diagonal edge: the inclusion rule assigns
     * each centre to exactly one, so GXxor leaves no pixel drawn twice. */
    XSetFunction(t->dpy, t->gc, GXxor);
    XPoint a[3] = {{10, 10}, {130, 10}, {10, 110}};
    XPoint b[3] = {{130, 10}, {130, 110}, {10, 110}};
    XFillPolygon(t->dpy, t->win, t->gc, a, 3, Convex, CoordModeOrigin);
    XFillPolygon(t->dpy, t->win, t->gc, b, 3, Convex, CoordModeOrigin);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 10, 10, 120, 100, XTS_FG ^ XTS_WINBG);
    xts_expect_win(t, e, "two triangles tiling a rectangle");
}

static void many_vertices(xts_ctx *t)
{
    XPoint p[64];
    for (int i = 0; i < 64; i++) {
        double a = i * 2 * M_PI / 64;
        p[i].x = (short)lround(100 + 70 * cos(a));
        p[i].y = (short)lround(80 + 60 * sin(a));
    }
    fill_and_check(t, p, 64, Complex, EvenOddRule, "64-gon");
}

static void on_pixmap(xts_ctx *t)
{
    Pixmap pm = xts_pixmap(t, 60, 60, t->depth, 0);
    XPoint p[4] = {{5, 30}, {30, 5}, {55, 30}, {30, 55}};
    XFillPolygon(t->dpy, pm, t->gc, p, 4, Convex, CoordModeOrigin);
    xts_img *e = xts_img_new(60, 60, 0);
    xts_img_poly(e, p, 4, EvenOddRule, XTS_FG);
    xts_expect_region(t, pm, 0, 0, e, "diamond on a pixmap");
}

static void thin_sliver(xts_ctx *t)
{
    XPoint p[3] = {{10, 10}, {190, 13}, {10, 12}};
    fill_and_check(t, p, 3, Convex, EvenOddRule, "thin sliver");
}

static const xts_assertion tests[] = {
    {1, "A triangle fills exactly the pixels whose centres are inside it (boundary centres: interior to the right/below)", triangle, 0},
    {2, "A rectangular polygon [x1,y1]..[x2,y2] fills x1..x2-1, y1..y2-1", as_rectangle, 0},
    {3, "A concave polygon (Nonconvex) fills exactly its interior", concave, 0},
    {4, "With EvenOddRule a pentagram's centre (crossed twice) is not filled; the rest is exact", star, EvenOddRule},
    {5, "With WindingRule a pentagram's centre (winding 2) is filled; the rest is exact", star, WindingRule},
    {6, "With CoordModePrevious each vertex after the first is relative to the previous", previous, 0},
    {7, "The polygon is closed automatically when the last point does not equal the first", auto_close, 0},
    {8, "The Convex shape hint with a convex polygon gives the exact fill", convex_hint, 0},
    {9, "A polygon whose vertices are collinear fills no pixel", degenerate, 0},
    {10, "A polygon extending beyond the drawable is clipped: the visible part is exact", outside_parts, 0},
    {11, "Each pixel of a self-overlapping polygon is drawn once (GXxor)", xor_once, 0},
    {12, "Two polygons sharing an edge draw each pixel of the edge in exactly one of them", shared_edge, 0},
    {13, "A 64-vertex polygon fills exactly its interior", many_vertices, 0},
    {14, "A polygon filled on a pixmap is read back exactly", on_pixmap, 0},
    {15, "A thin sliver polygon fills exactly the centres inside it", thin_sliver, 0},
};

XTS_SCRIPT("XFillPolygon", "drawing", tests)

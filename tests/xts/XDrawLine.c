/* XDrawLine: assertions on single lines (PolyLine with two points; X11
 * protocol §PolyLine and the line-width, cap-style rules of §CreateGC). */
#include "xts.h"

#include <stdlib.h>

/* Pixels differing from the window background in the test window. */
static xts_img *touched(xts_ctx *t)
{
    xts_img *g = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    for (int i = 0; i < g->w * g->h; i++)
        g->px[i] = g->px[i] != XTS_WINBG;
    return g;
}

static void line_gc(xts_ctx *t, int lw, int cap)
{
    XSetLineAttributes(t->dpy, t->gc, (unsigned)lw, LineSolid, cap, JoinMiter);
}

static void horizontal(xts_ctx *t)
{
    line_gc(t, 0, t->param ? CapNotLast : CapButt);
    XDrawLine(t->dpy, t->win, t->gc, 10, 20, 60, 20);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 10, 20, t->param ? 50 : 51, 1, XTS_FG);
    xts_expect_win(t, e, "thin horizontal line (10,20)-(60,20)");
}

static void vertical(xts_ctx *t)
{
    line_gc(t, 0, t->param ? CapNotLast : CapButt);
    XDrawLine(t->dpy, t->win, t->gc, 30, 100, 30, 40);
    xts_img *e = xts_winimg();
    if (t->param)
        xts_img_rect(e, 30, 41, 1, 60, XTS_FG); /* final point (30,40) not drawn */
    else
        xts_img_rect(e, 30, 40, 1, 61, XTS_FG);
    xts_expect_win(t, e, "thin vertical line (30,100)-(30,40)");
}

static void endpoints(xts_ctx *t)
{
    static const int L[4][4] = {{5, 5, 77, 31}, {90, 10, 20, 70}, {150, 150, 100, 3}, {12, 140, 190, 120}};
    line_gc(t, 0, CapButt);
    for (int i = 0; i < 4; i++)
        XDrawLine(t->dpy, t->win, t->gc, L[i][0], L[i][1], L[i][2], L[i][3]);
    for (int i = 0; i < 4; i++) {
        xts_expect_pixel(t, t->win, L[i][0], L[i][1], XTS_FG, "first end point");
        xts_expect_pixel(t, t->win, L[i][2], L[i][3], XTS_FG, "last end point");
    }
}

static void notlast(xts_ctx *t)
{
    line_gc(t, 0, CapNotLast);
    XDrawLine(t->dpy, t->win, t->gc, 20, 20, 90, 51);
    xts_expect_pixel(t, t->win, 20, 20, XTS_FG, "first end point");
    xts_expect_pixel(t, t->win, 90, 51, XTS_WINBG, "final end point (CapNotLast)");
}

static void one_per_column(xts_ctx *t)
{
    line_gc(t, 0, CapButt);
    XDrawLine(t->dpy, t->win, t->gc, 10, 10, 110, 47);
    xts_img *g = touched(t);
    for (int x = 0; x < XTS_W; x++) {
        int n = 0, y0 = -1;
        for (int y = 0; y < XTS_H; y++)
            if (xts_px(g, x, y)) {
                n++;
                y0 = y;
            }
        int want = x >= 10 && x <= 110;
        if (n != want)
            xts_fail(t, "column %d has %d pixels set, want %d", x, n, want);
        if (want) {
            double ideal = 10 + (x - 10) * 37.0 / 100.0;
            if (y0 < ideal - 1 || y0 > ideal + 1)
                xts_fail(t, "column %d: pixel at y=%d, ideal line at %.2f", x, y0, ideal);
        }
    }
}

static void translation(xts_ctx *t)
{
    line_gc(t, 0, CapButt);
    XDrawLine(t->dpy, t->win, t->gc, 3, 7, 61, 29);
    XDrawLine(t->dpy, t->win, t->gc, 3 + 101, 7 + 93, 61 + 101, 29 + 93);
    xts_img *g = touched(t);
    for (int y = 0; y < 60; y++)
        for (int x = 0; x < 90; x++)
            if (xts_px(g, x, y) != xts_px(g, x + 101, y + 93))
                xts_fail(t, "pixel (%d,%d)=%u but translated (%d,%d)=%u", x, y,
                         xts_px(g, x, y), x + 101, y + 93, xts_px(g, x + 101, y + 93));
}

static void clip_invariance(xts_ctx *t)
{
    line_gc(t, 0, CapButt);
    XDrawLine(t->dpy, t->win, t->gc, 7, 13, 180, 97);
    xts_img *full = touched(t);
    XClearWindow(t->dpy, t->win);
    XRectangle r = {40, 0, 53, XTS_H};
    XSetClipRectangles(t->dpy, t->gc, 0, 0, &r, 1, Unsorted);
    XDrawLine(t->dpy, t->win, t->gc, 7, 13, 180, 97);
    xts_img *clip = touched(t);
    for (int y = 0; y < XTS_H; y++)
        for (int x = 0; x < XTS_W; x++) {
            int want = (x >= 40 && x < 93) ? (int)xts_px(full, x, y) : 0;
            if ((int)xts_px(clip, x, y) != want)
                xts_fail(t, "pixel (%d,%d): clipped line %u, unclipped line %u", x, y,
                         xts_px(clip, x, y), xts_px(full, x, y));
        }
}

static void wide_h(xts_ctx *t)
{
    /* param: line width; CapButt.  Rectangle x in [10,70], y in
     * [40-w/2, 40+w/2]; centres on the top edge are in, on the bottom out. */
    int w = t->param;
    line_gc(t, w, CapButt);
    XDrawLine(t->dpy, t->win, t->gc, 10, 40, 70, 40);
    xts_img *e = xts_winimg();
    int y0 = 40 - w / 2; /* ceil(40 - w/2) */
    xts_img_rect(e, 10, y0, 60, w, XTS_FG);
    xts_expect_win(t, e, "wide horizontal line");
}

static void wide_v_reverse(xts_ctx *t)
{
    line_gc(t, 6, CapButt);
    XDrawLine(t->dpy, t->win, t->gc, 50, 120, 50, 20);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 47, 20, 6, 100, XTS_FG);
    xts_expect_win(t, e, "wide vertical line drawn bottom to top");
}

static void projecting(xts_ctx *t)
{
    line_gc(t, 6, CapProjecting);
    XDrawLine(t->dpy, t->win, t->gc, 20, 50, 80, 50);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 17, 47, 66, 6, XTS_FG);
    xts_expect_win(t, e, "projecting caps extend by half the width");
}

static void width_one(xts_ctx *t)
{
    line_gc(t, 1, CapButt);
    XDrawLine(t->dpy, t->win, t->gc, 10, 30, 40, 30);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 10, 30, 30, 1, XTS_FG);
    xts_expect_win(t, e, "width-1 line follows the wide-line rules");
}

static void zero_length(xts_ctx *t)
{
    int cap = t->param;
    line_gc(t, 8, cap);
    XDrawLine(t->dpy, t->win, t->gc, 60, 60, 60, 60);
    xts_img *e = xts_winimg();
    if (cap == CapProjecting)
        xts_img_rect(e, 56, 56, 8, 8, XTS_FG);
    xts_expect_win(t, e, cap == CapButt ? "wide zero-length CapButt line draws nothing"
                                        : "wide zero-length CapProjecting line is a square");
}

static void round_cap(xts_ctx *t)
{
    line_gc(t, 12, CapRound);
    XDrawLine(t->dpy, t->win, t->gc, 60, 60, 120, 60);
    xts_img *g = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    xts_arc c1 = {54, 54, 12, 12, 0, 360, 0, true, false, 1.0};
    xts_arc c2 = {114, 54, 12, 12, 0, 360, 0, true, false, 1.0};
    /* inside either cap circle must be set; beyond the caps and band not. */
    for (int y = 0; y < XTS_H; y++)
        for (int x = 0; x < XTS_W; x++) {
            int a = xts_arc_classify(x, y, &c1), b = xts_arc_classify(x, y, &c2);
            bool set = xts_px(g, x, y) == XTS_FG;
            bool band = x >= 60 && x < 120 && y >= 54 && y < 66;
            if ((a > 0 || b > 0) && !set)
                xts_fail(t, "pixel (%d,%d) inside a round cap is not drawn", x, y);
            if (a < 0 && b < 0 && !band && set)
                xts_fail(t, "pixel (%d,%d) outside caps and line is drawn", x, y);
        }
}

static void wide_diag(xts_ctx *t)
{
    line_gc(t, 10, CapButt);
    XDrawLine(t->dpy, t->win, t->gc, 20, 20, 120, 120);
    xts_img *g = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    for (int y = 0; y < XTS_H; y++)
        for (int x = 0; x < XTS_W; x++) {
            /* distance across and along the line direction (1,1)/sqrt2 */
            double across = ((x - 20) - (y - 20)) / 1.41421356;
            double along = ((x - 20) + (y - 20)) / 1.41421356;
            bool set = xts_px(g, x, y) == XTS_FG;
            bool in = across > -4 && across < 4 && along > 1 && along < 140.4;
            bool out = across < -6 || across > 6 || along < -1 || along > 142.4;
            if (in && !set)
                xts_fail(t, "pixel (%d,%d) well inside the wide line is not drawn", x, y);
            if (out && set)
                xts_fail(t, "pixel (%d,%d) well outside the wide line is drawn", x, y);
        }
}

static void gc_function(xts_ctx *t)
{
    xts_fill(t, t->win, 0, 0, XTS_W, XTS_H, 0x5a5a5a);
    XSetFunction(t->dpy, t->gc, GXxor);
    XSetForeground(t->dpy, t->gc, 0xffffff);
    XDrawLine(t->dpy, t->win, t->gc, 10, 10, 50, 10);
    xts_img *e = xts_img_new(XTS_W, XTS_H, 0x5a5a5a);
    xts_img_rect(e, 10, 10, 41, 1, 0xa5a5a5);
    xts_expect_win(t, e, "GXxor line");
}

static void offscreen_parts(xts_ctx *t)
{
    line_gc(t, 0, CapButt);
    XDrawLine(t->dpy, t->win, t->gc, -50, 30, 300, 30);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 0, 30, XTS_W, 1, XTS_FG);
    xts_expect_win(t, e, "line extending beyond both window edges");
}

static const xts_assertion tests[] = {
    {1, "A thin (line_width 0) horizontal line with CapButt sets every pixel from x1 to x2 on row y, both end points included, and no other", horizontal, 0},
    {2, "A thin horizontal line with CapNotLast does not draw its final end point", horizontal, 1},
    {3, "A thin vertical line with CapButt sets every pixel from y1 to y2 in column x and no other", vertical, 0},
    {4, "A thin vertical line with CapNotLast does not draw its final end point (drawn bottom to top)", vertical, 1},
    {5, "For thin lines with CapButt both end points (x1,y1) and (x2,y2) are drawn, in any direction", endpoints, 0},
    {6, "For thin lines with CapNotLast the first point is drawn and the final point is not", notlast, 0},
    {7, "A thin x-major line is one pixel wide: exactly one pixel per column from x1 to x2, within a pixel of the ideal line", one_per_column, 0},
    {8, "A thin line translated by (dx,dy) touches exactly the translated pixels", translation, 0},
    {9, "The pixels of a thin line are not affected by clipping: a clipped line draws the unclipped line's pixels inside the clip", clip_invariance, 0},
    {10, "A wide horizontal line of even width 4 with CapButt fills the rectangle [x1,x2) x [y-2,y+2)", wide_h, 4},
    {11, "A wide horizontal line of odd width 5 with CapButt fills rows y-2..y+2 from x1 to x2-1", wide_h, 5},
    {12, "A wide horizontal line of width 2 fills rows y-1..y from x1 to x2-1", wide_h, 2},
    {13, "A wide line drawn from (x2,y2) to (x1,y1) draws the same pixels as from (x1,y1) to (x2,y2): a vertical line of width 6", wide_v_reverse, 0},
    {14, "CapProjecting extends a wide line by half its width beyond each end point", projecting, 0},
    {15, "A line_width of 1 is drawn by the wide-line rules (not as a thin line): a horizontal line sets x1..x2-1", width_one, 0},
    {16, "A wide line with coincident end points and CapButt draws nothing", zero_length, CapButt},
    {17, "A wide line with coincident end points and CapProjecting draws a square of side line_width centred on the point", zero_length, CapProjecting},
    {18, "CapRound ends a wide line with a circle of diameter line_width centred on each end point", round_cap, 0},
    {19, "A wide diagonal line sets pixels well inside its outline and no pixel well outside", wide_diag, 0},
    {20, "A line is combined with the destination by the GC function (GXxor with all ones inverts)", gc_function, 0},
    {21, "A line extending beyond the drawable is clipped to it: the visible part is drawn", offscreen_parts, 0},
};

XTS_SCRIPT("XDrawLine", "drawing", tests)

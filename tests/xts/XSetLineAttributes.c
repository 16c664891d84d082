/* XSetLineAttributes: line_width, line_style, cap_style, join_style (X11
 * protocol §CreateGC: wide lines exactly by the pixel-centre rule, dashes
 * exact for horizontal and vertical lines, JoinMiter becomes JoinBevel
 * below 11 degrees). */
#include "xts.h"

static void la(xts_ctx *t, int w, int style, int cap, int join)
{
    XSetLineAttributes(t->dpy, t->gc, (unsigned)w, style, cap, join);
}

static void getvalues(xts_ctx *t)
{
    la(t, 7, LineDoubleDash, CapRound, JoinBevel);
    XGCValues v;
    XGetGCValues(t->dpy, t->gc, GCLineWidth | GCLineStyle | GCCapStyle | GCJoinStyle, &v);
    xts_check(t, v.line_width == 7 && v.line_style == LineDoubleDash && v.cap_style == CapRound &&
                     v.join_style == JoinBevel,
              "read back width %d style %d cap %d join %d", v.line_width, v.line_style, v.cap_style, v.join_style);
}

static void defaults(xts_ctx *t)
{
    GC g = XCreateGC(t->dpy, t->win, 0, NULL);
    XGCValues v;
    XGetGCValues(t->dpy, g, GCLineWidth | GCLineStyle | GCCapStyle | GCJoinStyle, &v);
    xts_check(t, v.line_width == 0 && v.line_style == LineSolid && v.cap_style == CapButt && v.join_style == JoinMiter,
              "defaults width %d style %d cap %d join %d", v.line_width, v.line_style, v.cap_style, v.join_style);
}

static void onoff_wide(xts_ctx *t)
{
    la(t, 4, LineOnOffDash, CapButt, JoinMiter);
    char d[2] = {6, 4};
    XSetDashes(t->dpy, t->gc, 0, d, 2);
    XDrawLine(t->dpy, t->win, t->gc, 10, 40, 60, 40);
    xts_img *e = xts_winimg();
    for (int x = 10; x < 60; x += 10)
        xts_img_rect(e, x, 38, 6, 4, XTS_FG);
    xts_expect_win(t, e, "wide on-off dashes");
}

static void double_wide(xts_ctx *t)
{
    la(t, 4, LineDoubleDash, CapButt, JoinMiter);
    char d[2] = {6, 4};
    XSetDashes(t->dpy, t->gc, 0, d, 2);
    XDrawLine(t->dpy, t->win, t->gc, 10, 40, 60, 40);
    xts_img *e = xts_winimg();
    for (int x = 10; x < 60; x += 10) {
        xts_img_rect(e, x, 38, 6, 4, XTS_FG);
        xts_img_rect(e, x + 6, 38, 4, 4, XTS_BG);
    }
    xts_expect_win(t, e, "wide double dashes");
}

static void projecting_dashes(xts_ctx *t)
{
    /* each dash is capped: CapProjecting extends every dash by lw/2 */
    la(t, 2, LineOnOffDash, CapProjecting, JoinMiter);
    char d[2] = {4, 6};
    XSetDashes(t->dpy, t->gc, 0, d, 2);
    XDrawLine(t->dpy, t->win, t->gc, 10, 40, 50, 40);
    xts_img *e = xts_winimg();
    for (int x = 10; x < 50; x += 10)
        xts_img_rect(e, x - 1, 39, 6, 2, XTS_FG);
    xts_expect_win(t, e, "projecting caps on each dash");
}

static void notlast_wide(xts_ctx *t)
{
    la(t, 6, LineSolid, CapNotLast, JoinMiter);
    XDrawLine(t->dpy, t->win, t->gc, 10, 40, 60, 40);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 10, 37, 50, 6, XTS_FG);
    xts_expect_win(t, e, "CapNotLast on a wide line equals CapButt");
}

static void miter_limit(xts_ctx *t)
{
    /* A 4-degree angle: a true miter would reach ~140 pixels beyond the
     * vertex; below 11 degrees it must be a bevel. */
    la(t, 10, LineSolid, CapButt, JoinMiter);
    XPoint p[3] = {{10, 80}, {150, 80}, {10, 90}};
    XDrawLines(t->dpy, t->win, t->gc, p, 3, CoordModeOrigin);
    xts_img *g = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    for (int x = 162; x < XTS_W; x++)
        for (int y = 70; y < 100; y++)
            xts_check(t, xts_px(g, x, y) == XTS_WINBG, "pixel (%d,%d) beyond the vertex drawn: miter not beveled", x, y);
    xts_check(t, xts_px(g, 148, 81) == XTS_FG, "the vertex region is not drawn");
}

static void miter_ok(xts_ctx *t)
{
    /* A 90-degree corner keeps its miter (tested point: outer corner). */
    la(t, 10, LineSolid, CapButt, JoinMiter);
    XPoint p[3] = {{20, 100}, {100, 100}, {100, 20}};
    XDrawLines(t->dpy, t->win, t->gc, p, 3, CoordModeOrigin);
    xts_expect_pixel(t, t->win, 104, 104, XTS_FG, "outer corner of the miter");
}

static void thin_doubledash(xts_ctx *t)
{
    la(t, 0, LineDoubleDash, CapButt, JoinMiter);
    char d[2] = {2, 5};
    XSetDashes(t->dpy, t->gc, 1, d, 2);
    XDrawLine(t->dpy, t->win, t->gc, 10, 10, 40, 10);
    xts_img *e = xts_img_new(31, 1, 0);
    for (int i = 0; i <= 30; i++)
        xts_img_set(e, i, 0, ((i + 1) % 7) < 2 ? XTS_FG : XTS_BG);
    xts_expect_region(t, t->win, 10, 10, e, "thin double dash with offset 1");
}

static void width_wide_vertical(xts_ctx *t)
{
    la(t, 3, LineSolid, CapButt, JoinMiter);
    XDrawLine(t->dpy, t->win, t->gc, 50, 10, 50, 60);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 49, 10, 3, 50, XTS_FG);
    xts_expect_win(t, e, "odd-width vertical line");
}

static void round_dash(xts_ctx *t)
{
    la(t, 8, LineOnOffDash, CapRound, JoinMiter);
    char d[2] = {10, 20};
    XSetDashes(t->dpy, t->gc, 0, d, 2);
    XDrawLine(t->dpy, t->win, t->gc, 20, 50, 140, 50);
    /* dash 1 covers [20,30]; round caps add circles r4 at x=20 and x=30 */
    xts_expect_pixel(t, t->win, 17, 50, XTS_FG, "round cap before the first dash");
    xts_expect_pixel(t, t->win, 25, 47, XTS_FG, "inside the first dash");
    xts_expect_pixel(t, t->win, 40, 50, XTS_WINBG, "middle of the gap");
    xts_expect_pixel(t, t->win, 55, 50, XTS_FG, "inside the second dash [50,60]");
}

static const xts_assertion tests[] = {
    {1, "XGetGCValues returns the line_width, line_style, cap_style and join_style set", getvalues, 0},
    {2, "A new GC has line_width 0, LineSolid, CapButt, JoinMiter", defaults, 0},
    {3, "LineOnOffDash on a wide horizontal line draws each even dash as a butt-capped rectangle", onoff_wide, 0},
    {4, "LineDoubleDash draws the odd dashes of a wide line in the background", double_wide, 0},
    {5, "Each dash of a dashed wide line is capped by cap_style (CapProjecting extends each dash)", projecting_dashes, 0},
    {6, "CapNotLast on a wide line is equivalent to CapButt", notlast_wide, 0},
    {7, "JoinMiter between lines meeting at less than 11 degrees is drawn as JoinBevel", miter_limit, 0},
    {8, "JoinMiter at a right angle extends the outer edges to meet", miter_ok, 0},
    {9, "LineDoubleDash on a thin line draws even dashes in foreground, odd in background, with dash_offset", thin_doubledash, 0},
    {10, "An odd line_width 3 vertical line covers columns x-1..x+1 from y1 to y2-1", width_wide_vertical, 0},
    {11, "CapRound dashes each end in a circle of diameter line_width", round_dash, 0},
};

XTS_SCRIPT("XSetLineAttributes", "gc", tests)

/* XDrawLines: assertions on connected lines (PolyLine request; joins,
 * coordinate modes, the "no pixel drawn twice" rule; X11 protocol
 * §PolyLine). */
#include "xts.h"

static void lw(xts_ctx *t, int w, int cap, int join)
{
    XSetLineAttributes(t->dpy, t->gc, (unsigned)w, LineSolid, cap, join);
}

static void thin_rect_path(xts_ctx *t)
{
    XPoint p[5] = {{20, 20}, {80, 20}, {80, 60}, {20, 60}, {20, 20}};
    XDrawLines(t->dpy, t->win, t->gc, p, 5, CoordModeOrigin);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 20, 20, 61, 1, XTS_FG);
    xts_img_rect(e, 20, 60, 61, 1, XTS_FG);
    xts_img_rect(e, 20, 20, 1, 41, XTS_FG);
    xts_img_rect(e, 80, 20, 1, 41, XTS_FG);
    xts_expect_win(t, e, "closed thin axis-aligned path");
}

static void previous_mode(xts_ctx *t)
{
    XPoint p[3] = {{30, 30}, {40, 0}, {0, 50}};
    XDrawLines(t->dpy, t->win, t->gc, p, 3, CoordModePrevious);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 30, 30, 41, 1, XTS_FG);
    xts_img_rect(e, 70, 30, 1, 51, XTS_FG);
    xts_expect_win(t, e, "CoordModePrevious path (30,30)->(70,30)->(70,80)");
}

static void xor_crossing(xts_ctx *t)
{
    /* "If thin lines intersect, the intersecting pixels are drawn multiple
     * times": the path crosses itself at (30,30). */
    XSetFunction(t->dpy, t->gc, GXxor);
    XPoint p[5] = {{10, 30}, {50, 30}, {50, 10}, {30, 10}, {30, 50}};
    XDrawLines(t->dpy, t->win, t->gc, p, 5, CoordModeOrigin);
    uint32_t v = XTS_FG ^ XTS_WINBG;
    xts_expect_pixel(t, t->win, 30, 30, XTS_WINBG, "crossing pixel (xored twice)");
    xts_expect_pixel(t, t->win, 20, 30, v, "pixel of the first line");
    xts_expect_pixel(t, t->win, 30, 40, v, "pixel of the last line");
}

static void wide_l(xts_ctx *t, int join, xts_img *e)
{
    lw(t, 6, CapButt, join);
    XPoint p[3] = {{20, 50}, {80, 50}, {80, 110}};
    XDrawLines(t->dpy, t->win, t->gc, p, 3, CoordModeOrigin);
    /* The two butt-ended rectangles meeting at (80,50). */
    xts_img_rect(e, 20, 47, 63, 6, XTS_FG);
    xts_img_rect(e, 77, 47, 6, 63, XTS_FG);
}

static void miter(xts_ctx *t)
{
    xts_img *e = xts_winimg();
    wide_l(t, JoinMiter, e);
    xts_expect_win(t, e, "JoinMiter right-angle corner");
}

static void bevel(xts_ctx *t)
{
    xts_img *e = xts_winimg();
    wide_l(t, JoinBevel, e);
    /* remove the outer corner square, add the bevel triangle back */
    xts_img_rect(e, 80, 47, 3, 3, XTS_WINBG);
    XPoint tri[3] = {{80, 47}, {83, 50}, {80, 50}};
    xts_img_poly(e, tri, 3, EvenOddRule, XTS_FG);
    xts_expect_win(t, e, "JoinBevel right-angle corner");
}

static void round_join(xts_ctx *t)
{
    lw(t, 6, CapButt, JoinRound);
    XPoint p[3] = {{20, 50}, {80, 50}, {80, 110}};
    XDrawLines(t->dpy, t->win, t->gc, p, 3, CoordModeOrigin);
    xts_expect_pixel(t, t->win, 82, 47, XTS_WINBG, "outer corner (82,47) outside the round join");
    xts_expect_pixel(t, t->win, 81, 48, XTS_FG, "(81,48) inside the round join");
    xts_expect_pixel(t, t->win, 78, 52, XTS_FG, "inner corner");
}

static void closed_joined(xts_ctx *t)
{
    /* A closed path (first point == last) is joined there, not capped: with
     * CapProjecting and JoinMiter the square outline is exact. */
    lw(t, 4, CapButt, JoinMiter);
    XPoint p[5] = {{40, 40}, {100, 40}, {100, 100}, {40, 100}, {40, 40}};
    XDrawLines(t->dpy, t->win, t->gc, p, 5, CoordModeOrigin);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 38, 38, 64, 64, XTS_FG);
    xts_img_rect(e, 42, 42, 56, 56, XTS_WINBG);
    xts_expect_win(t, e, "closed wide square path, mitred at every corner");
}

static void single_segment(xts_ctx *t)
{
    XPoint p[2] = {{15, 90}, {95, 90}};
    XDrawLines(t->dpy, t->win, t->gc, p, 2, CoordModeOrigin);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 15, 90, 81, 1, XTS_FG);
    xts_expect_win(t, e, "two-point XDrawLines");
}

static void wide_xor_once(xts_ctx *t)
{
    lw(t, 5, CapButt, JoinMiter);
    XSetFunction(t->dpy, t->gc, GXxor);
    XPoint p[3] = {{20, 50}, {80, 50}, {80, 110}};
    XDrawLines(t->dpy, t->win, t->gc, p, 3, CoordModeOrigin);
    xts_img *g = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    uint32_t v = XTS_FG ^ XTS_WINBG;
    for (int y = 48; y <= 52; y++)
        for (int x = 75; x <= 82; x++)
            xts_check(t, xts_px(g, x, y) == v,
                      "pixel (%d,%d) of the wide joint is 0x%06x, want 0x%06x (drawn once)",
                      x, y, xts_px(g, x, y), v);
}

static void many_points(xts_ctx *t)
{
    XPoint p[301];
    for (int i = 0; i <= 300; i++) {
        p[i].x = (short)(10 + (i % 2) * 100);
        p[i].y = (short)(5 + i / 2);
    }
    XDrawLines(t->dpy, t->win, t->gc, p, 301, CoordModeOrigin);
    xts_img *g = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    for (int i = 0; i <= 300; i++)
        xts_check(t, xts_px(g, p[i].x, p[i].y) == XTS_FG, "vertex %d (%d,%d) not drawn", i, p[i].x, p[i].y);
}

static void dash_continuous(xts_ctx *t)
{
    /* Dashing is continuous through joined lines: 4 on 4 off along an L of
     * horizontal 10 pixels then vertical. */
    XSetLineAttributes(t->dpy, t->gc, 0, LineOnOffDash, CapButt, JoinMiter);
    char d[2] = {4, 4};
    XSetDashes(t->dpy, t->gc, 0, d, 2);
    XPoint p[3] = {{10, 20}, {20, 20}, {20, 40}};
    XDrawLines(t->dpy, t->win, t->gc, p, 3, CoordModeOrigin);
    /* phase 10 at the corner: pixels 8..11 of the path are "on" */
    xts_expect_pixel(t, t->win, 10, 20, XTS_FG, "path pixel 0");
    xts_expect_pixel(t, t->win, 14, 20, XTS_WINBG, "path pixel 4 (off)");
    xts_expect_pixel(t, t->win, 18, 20, XTS_FG, "path pixel 8 (on)");
    xts_expect_pixel(t, t->win, 20, 22, XTS_WINBG, "path pixel 12 (off): the dash continued around the join");
    xts_expect_pixel(t, t->win, 20, 26, XTS_FG, "path pixel 16 (on)");
}

static const xts_assertion tests[] = {
    {1, "A closed thin path of axis-aligned lines sets exactly the pixels of its four edges", thin_rect_path, 0},
    {2, "With CoordModePrevious each point after the first is relative to the previous point", previous_mode, 0},
    {3, "If thin lines of one XDrawLines intersect, the intersecting pixel is drawn multiple times (GXxor restores it)", xor_crossing, 0},
    {4, "JoinMiter joins two wide lines at a right angle with a square outer corner", miter, 0},
    {5, "JoinBevel joins two wide lines with the triangle between their outer corners (CapButt at the joint)", bevel, 0},
    {6, "JoinRound joins two wide lines with a circle of diameter line_width at the joint", round_join, 0},
    {7, "When the first and last points coincide the path is closed with a join, not caps", closed_joined, 0},
    {8, "XDrawLines with two points draws one line from the first to the second", single_segment, 0},
    {9, "No pixel of a wide polyline is drawn more than once: GXxor at a mitred joint inverts once", wide_xor_once, 0},
    {10, "A polyline of 301 points draws every vertex", many_points, 0},
    {11, "Dashing is continuous through the joined lines of one XDrawLines", dash_continuous, 0},
};

XTS_SCRIPT("XDrawLines", "drawing", tests)

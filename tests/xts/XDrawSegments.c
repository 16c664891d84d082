/* XDrawSegments: assertions on unconnected lines (PolySegment request, X11
 * protocol §PolySegment: each segment drawn as its own line, caps at both
 * ends, no joins; dashing restarts per segment). */
#include "xts.h"

static void each_drawn(xts_ctx *t)
{
    XSegment s[3] = {{10, 10, 50, 10}, {60, 20, 60, 70}, {100, 100, 140, 100}};
    XDrawSegments(t->dpy, t->win, t->gc, s, 3);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 10, 10, 41, 1, XTS_FG);
    xts_img_rect(e, 60, 20, 1, 51, XTS_FG);
    xts_img_rect(e, 100, 100, 41, 1, XTS_FG);
    xts_expect_win(t, e, "three thin segments");
}

static void capped_not_joined(xts_ctx *t)
{
    /* Segments sharing an end point are capped (CapProjecting), not joined. */
    XSetLineAttributes(t->dpy, t->gc, 6, LineSolid, CapProjecting, JoinBevel);
    XSegment s[2] = {{20, 50, 80, 50}, {80, 50, 80, 110}};
    XDrawSegments(t->dpy, t->win, t->gc, s, 2);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 17, 47, 66, 6, XTS_FG);
    xts_img_rect(e, 77, 47, 6, 66, XTS_FG);
    xts_expect_win(t, e, "projecting caps at the shared point (no bevel)");
}

static void xor_overlap(xts_ctx *t)
{
    /* Unlike PolyLine, crossing segments are separate lines: GXxor at the
     * crossing pixel combines twice. */
    XSetFunction(t->dpy, t->gc, GXxor);
    XSegment s[2] = {{10, 30, 50, 30}, {30, 10, 30, 50}};
    XDrawSegments(t->dpy, t->win, t->gc, s, 2);
    xts_expect_pixel(t, t->win, 30, 30, XTS_WINBG, "crossing pixel xored twice");
    xts_expect_pixel(t, t->win, 29, 30, XTS_FG ^ XTS_WINBG, "neighbour xored once");
}

static void dash_restart(xts_ctx *t)
{
    XSetLineAttributes(t->dpy, t->gc, 0, LineOnOffDash, CapButt, JoinMiter);
    char d[2] = {3, 5};
    XSetDashes(t->dpy, t->gc, 0, d, 2);
    XSegment s[2] = {{10, 10, 30, 10}, {10, 20, 30, 20}};
    XDrawSegments(t->dpy, t->win, t->gc, s, 2);
    xts_img *g = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    for (int x = 10; x <= 30; x++) {
        uint32_t want = ((x - 10) % 8) < 3 ? XTS_FG : XTS_WINBG;
        xts_check(t, xts_px(g, x, 10) == want, "segment 1 pixel x=%d is 0x%06x, want 0x%06x", x, xts_px(g, x, 10), want);
        xts_check(t, xts_px(g, x, 20) == want, "segment 2 pixel x=%d is 0x%06x, want 0x%06x (dash restarted)", x, xts_px(g, x, 20), want);
    }
}

static void wide_each(xts_ctx *t)
{
    XSetLineAttributes(t->dpy, t->gc, 4, LineSolid, CapButt, JoinMiter);
    XSegment s[2] = {{10, 10, 90, 10}, {10, 40, 90, 40}};
    XDrawSegments(t->dpy, t->win, t->gc, s, 2);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 10, 8, 80, 4, XTS_FG);
    xts_img_rect(e, 10, 38, 80, 4, XTS_FG);
    xts_expect_win(t, e, "wide segments");
}

static void zero_segments(xts_ctx *t)
{
    XSegment s[1] = {{10, 10, 90, 10}};
    XDrawSegments(t->dpy, t->win, t->gc, s, 0);
    xts_expect_win(t, xts_winimg(), "nsegments 0 draws nothing");
}

static void notlast_each(xts_ctx *t)
{
    XSetLineAttributes(t->dpy, t->gc, 0, LineSolid, CapNotLast, JoinMiter);
    XSegment s[2] = {{10, 10, 20, 10}, {10, 30, 20, 30}};
    XDrawSegments(t->dpy, t->win, t->gc, s, 2);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 10, 10, 10, 1, XTS_FG);
    xts_img_rect(e, 10, 30, 10, 1, XTS_FG);
    xts_expect_win(t, e, "CapNotLast applies to every segment");
}

static void many(xts_ctx *t)
{
    XSegment s[150];
    for (int i = 0; i < 150; i++)
        s[i] = (XSegment){5, (short)(5 + i), (short)(5 + i), (short)(5 + i)};
    XDrawSegments(t->dpy, t->win, t->gc, s, 150);
    xts_img *e = xts_winimg();
    for (int i = 0; i < 150; i++)
        xts_img_rect(e, 5, 5 + i, i + 1, 1, XTS_FG);
    xts_expect_win(t, e, "150 segments");
}

static const xts_assertion tests[] = {
    {1, "Each segment is drawn as a line from (x1,y1) to (x2,y2)", each_drawn, 0},
    {2, "Segments sharing an end point are not joined: each end is capped by cap_style", capped_not_joined, 0},
    {3, "Segments are separate lines: with GXxor a pixel where two cross is combined twice", xor_overlap, 0},
    {4, "Dashing restarts at dash_offset for each segment", dash_restart, 0},
    {5, "Wide segments each fill their own rectangle", wide_each, 0},
    {6, "With nsegments 0 nothing is drawn", zero_segments, 0},
    {7, "CapNotLast omits the final point of every thin segment", notlast_each, 0},
    {8, "150 segments in one call are all drawn", many, 0},
};

XTS_SCRIPT("XDrawSegments", "drawing", tests)

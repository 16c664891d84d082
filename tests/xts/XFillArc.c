/* XFillArc: assertions on PolyFillArc with one arc (X11 protocol
 * §PolyFillArc; arc_mode ArcPieSlice / ArcChord).  Boundary pixels within a
 * margin of the ideal outline are left open. */
#include "xts.h"

static void fill(xts_ctx *t, int x, int y, int w, int h, int a1, int a2, int mode, double m)
{
    XSetArcMode(t->dpy, t->gc, mode);
    XFillArc(t->dpy, t->win, t->gc, x, y, (unsigned)w, (unsigned)h, a1 * 64, a2 * 64);
    xts_arc c = {x, y, w, h, a1, a2, 0, true, mode == ArcChord, m};
    xts_img *g = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    xts_expect_classified(t, g, xts_arc_classify, &c, XTS_FG, "filled arc");
}

static void full_circle(xts_ctx *t) { fill(t, 40, 20, 120, 120, 0, 360, ArcPieSlice, 1.0); }
static void ellipse(xts_ctx *t) { fill(t, 10, 30, 180, 90, 0, 360, ArcPieSlice, 2.0); }
static void pie_q1(xts_ctx *t) { fill(t, 40, 20, 120, 120, 0, 90, ArcPieSlice, 1.0); }
static void chord_q1(xts_ctx *t) { fill(t, 40, 20, 120, 120, 0, 90, ArcChord, 1.0); }
static void pie_cw(xts_ctx *t) { fill(t, 40, 20, 120, 120, 30, -120, ArcPieSlice, 1.0); }
static void chord_big(xts_ctx *t) { fill(t, 40, 20, 120, 120, 60, 270, ArcChord, 1.0); }
static void over360(xts_ctx *t) { fill(t, 40, 20, 120, 120, 10, 400, ArcPieSlice, 1.0); }

static void default_pie(xts_ctx *t)
{
    GC g = XCreateGC(t->dpy, t->win, 0, NULL);
    XSetForeground(t->dpy, g, XTS_FG);
    XFillArc(t->dpy, t->win, g, 40, 20, 120, 120, 0, 90 * 64);
    /* (110,70) is inside the pie slice but on the centre side of the chord */
    xts_expect_pixel(t, t->win, 105, 65, XTS_FG, "pixel near the centre (pie slice)");
}

static void chord_centre(xts_ctx *t)
{
    XSetArcMode(t->dpy, t->gc, ArcChord);
    XFillArc(t->dpy, t->win, t->gc, 40, 20, 120, 120, 0, 90 * 64);
    xts_expect_pixel(t, t->win, 105, 65, XTS_WINBG, "pixel on the centre side of the chord");
    xts_expect_pixel(t, t->win, 140, 45, XTS_FG, "pixel between chord and arc");
}

static void xor_once(xts_ctx *t)
{
    XSetFunction(t->dpy, t->gc, GXxor);
    XFillArc(t->dpy, t->win, t->gc, 40, 20, 120, 120, 0, 360 * 64);
    xts_arc c = {40, 20, 120, 120, 0, 360, 0, true, false, 1.0};
    xts_img *g = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    xts_expect_classified(t, g, xts_arc_classify, &c, XTS_FG ^ XTS_WINBG, "GXxor filled circle");
}

static void outside_parts(xts_ctx *t) { fill(t, -60, -60, 200, 200, 0, 360, ArcPieSlice, 1.0); }

static void on_pixmap(xts_ctx *t)
{
    Pixmap p = xts_pixmap(t, 80, 80, t->depth, 0);
    XFillArc(t->dpy, p, t->gc, 10, 10, 60, 60, 0, 360 * 64);
    xts_arc c = {10, 10, 60, 60, 0, 360, 0, true, false, 1.0};
    xts_img *g = xts_read(t, p, 0, 0, 80, 80);
    xts_expect_classified(t, g, xts_arc_classify, &c, XTS_FG, "filled circle on a pixmap");
}

static void tiny(xts_ctx *t)
{
    XFillArc(t->dpy, t->win, t->gc, 50, 50, 0, 0, 0, 360 * 64);
    xts_img *g = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    xts_check(t, xts_count(g, XTS_FG) == 0, "a 0x0 filled arc drew %d pixels", xts_count(g, XTS_FG));
}

static const xts_assertion tests[] = {
    {1, "A filled full circle sets every pixel well inside and none well outside", full_circle, 0},
    {2, "A filled ellipse (w != h) sets every pixel well inside and none well outside", ellipse, 0},
    {3, "ArcPieSlice fills the sector between the two radii: 0..90 degrees is the upper right quadrant", pie_q1, 0},
    {4, "ArcChord fills the region between the arc and the chord joining its end points", chord_q1, 0},
    {5, "A negative angle2 fills clockwise from angle1", pie_cw, 0},
    {6, "ArcChord with an arc over 180 degrees includes the centre side", chord_big, 0},
    {7, "angle2 beyond 360 degrees is truncated to a full ellipse", over360, 0},
    {8, "The default arc_mode of a new GC is ArcPieSlice", default_pie, 0},
    {9, "With ArcChord the centre side of the chord of a quarter arc is not filled", chord_centre, 0},
    {10, "No pixel of a filled arc is drawn more than once (GXxor)", xor_once, 0},
    {11, "A filled arc extending beyond the drawable is clipped to it", outside_parts, 0},
    {12, "A filled arc on a pixmap sets the pixels well inside it", on_pixmap, 0},
    {13, "A filled arc of width and height 0 draws nothing", tiny, 0},
};

XTS_SCRIPT("XFillArc", "drawing", tests)

/* XSetArcMode: ArcPieSlice and ArcChord for PolyFillArc (X11 protocol
 * §CreateGC arc-mode). */
#include "xts.h"

static void mode(xts_ctx *t)
{
    XSetArcMode(t->dpy, t->gc, t->param);
    XFillArc(t->dpy, t->win, t->gc, 20, 20, 120, 120, 45 * 64, 180 * 64);
    xts_arc c = {20, 20, 120, 120, 45, 180, 0, true, t->param == ArcChord, 1.0};
    xts_img *g = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    xts_expect_classified(t, g, xts_arc_classify, &c, XTS_FG, t->param == ArcChord ? "chord" : "pie slice");
}

static void getvalues(xts_ctx *t)
{
    XSetArcMode(t->dpy, t->gc, ArcChord);
    XGCValues v;
    XGetGCValues(t->dpy, t->gc, GCArcMode, &v);
    xts_check(t, v.arc_mode == ArcChord, "arc_mode reads back %d", v.arc_mode);
}

static void pie_vs_chord(xts_ctx *t)
{
    /* 0..90 degrees of a circle at (80,80) r60: (95,65) is inside the pie
     * but on the centre side of the chord. */
    XSetArcMode(t->dpy, t->gc, ArcPieSlice);
    XFillArc(t->dpy, t->win, t->gc, 20, 20, 120, 120, 0, 90 * 64);
    xts_expect_pixel(t, t->win, 95, 65, XTS_FG, "pie slice near the centre");
    XClearWindow(t->dpy, t->win);
    XSetArcMode(t->dpy, t->gc, ArcChord);
    XFillArc(t->dpy, t->win, t->gc, 20, 20, 120, 120, 0, 90 * 64);
    xts_expect_pixel(t, t->win, 95, 65, XTS_WINBG, "chord near the centre");
}

static void full_same(xts_ctx *t)
{
    XSetArcMode(t->dpy, t->gc, ArcChord);
    XFillArc(t->dpy, t->win, t->gc, 20, 20, 100, 80, 0, 360 * 64);
    xts_img *a = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    XClearWindow(t->dpy, t->win);
    XSetArcMode(t->dpy, t->gc, ArcPieSlice);
    XFillArc(t->dpy, t->win, t->gc, 20, 20, 100, 80, 0, 360 * 64);
    xts_img *b = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    xts_expect_img(t, a, b, "full ellipse: chord and pie slice");
}

static const xts_assertion tests[] = {
    {1, "ArcPieSlice fills the region bounded by the arc and the two radii to its end points", mode, ArcPieSlice},
    {2, "ArcChord fills the region bounded by the arc and the chord between its end points", mode, ArcChord},
    {3, "XGetGCValues returns the arc_mode set", getvalues, 0},
    {4, "Changing arc_mode from ArcPieSlice to ArcChord removes the triangle at the centre of a quarter arc", pie_vs_chord, 0},
    {5, "For a full ellipse ArcChord and ArcPieSlice fill the same pixels", full_same, 0},
};

XTS_SCRIPT("XSetArcMode", "gc", tests)

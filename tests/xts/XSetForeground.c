/* XSetForeground: the GC foreground is the source of solid drawing (X11
 * protocol §CreateGC, §ChangeGC). */
#include "xts.h"

static void used_by_fill(xts_ctx *t)
{
    XSetForeground(t->dpy, t->gc, 0x0badf0);
    XFillRectangle(t->dpy, t->win, t->gc, 5, 5, 10, 10);
    xts_expect_pixel(t, t->win, 9, 9, 0x0badf0, "fill after XSetForeground");
}

static void earlier_unchanged(xts_ctx *t)
{
    XSetForeground(t->dpy, t->gc, 0x111111);
    XFillRectangle(t->dpy, t->win, t->gc, 5, 5, 10, 10);
    XSetForeground(t->dpy, t->gc, 0x222222);
    XFillRectangle(t->dpy, t->win, t->gc, 25, 5, 10, 10);
    xts_expect_pixel(t, t->win, 9, 9, 0x111111, "first fill");
    xts_expect_pixel(t, t->win, 29, 9, 0x222222, "second fill");
}

static void getvalues(xts_ctx *t)
{
    XSetForeground(t->dpy, t->gc, 0x456789);
    XGCValues v;
    xts_check(t, XGetGCValues(t->dpy, t->gc, GCForeground, &v), "XGetGCValues failed");
    xts_check(t, v.foreground == 0x456789, "foreground reads back 0x%lx", v.foreground);
}

static void default_zero(xts_ctx *t)
{
    GC g = XCreateGC(t->dpy, t->win, 0, NULL);
    XGCValues v;
    XGetGCValues(t->dpy, g, GCForeground | GCBackground, &v);
    xts_check(t, v.foreground == 0 && v.background == 1, "defaults foreground %lu background %lu, want 0 and 1",
              v.foreground, v.background);
    XFillRectangle(t->dpy, t->win, g, 0, 0, 5, 5);
    xts_expect_pixel(t, t->win, 2, 2, 0, "default foreground 0");
}

static void all_ops(xts_ctx *t)
{
    XSetForeground(t->dpy, t->gc, 0x00aa00);
    XDrawPoint(t->dpy, t->win, t->gc, 1, 1);
    XDrawLine(t->dpy, t->win, t->gc, 10, 3, 20, 3);
    XPoint p[3] = {{30, 30}, {50, 30}, {40, 50}};
    XFillPolygon(t->dpy, t->win, t->gc, p, 3, Convex, CoordModeOrigin);
    XFillArc(t->dpy, t->win, t->gc, 60, 60, 20, 20, 0, 360 * 64);
    xts_expect_pixel(t, t->win, 1, 1, 0x00aa00, "point");
    xts_expect_pixel(t, t->win, 15, 3, 0x00aa00, "line");
    xts_expect_pixel(t, t->win, 40, 35, 0x00aa00, "polygon");
    xts_expect_pixel(t, t->win, 70, 70, 0x00aa00, "arc");
}

static const xts_assertion tests[] = {
    {1, "After XSetForeground a solid fill stores the new foreground", used_by_fill, 0},
    {2, "Changing the foreground does not change what was drawn before", earlier_unchanged, 0},
    {3, "XGetGCValues returns the foreground set by XSetForeground", getvalues, 0},
    {4, "A new GC has foreground 0 and background 1", default_zero, 0},
    {5, "Points, lines, polygons and arcs all draw in the foreground", all_ops, 0},
};

XTS_SCRIPT("XSetForeground", "gc", tests)

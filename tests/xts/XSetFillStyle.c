/* XSetFillStyle: FillSolid, FillTiled, FillStippled, FillOpaqueStippled as
 * the source of fills and lines (X11 protocol §CreateGC fill-style). */
#include "xts.h"

enum { TW = 5, TH = 3, SW = 7, SH = 6 };

static void tiled_expect(xts_img *e, int x, int y, int w, int h, int ox, int oy)
{
    for (int j = y; j < y + h; j++)
        for (int i = x; i < x + w; i++)
            xts_img_set(e, i, j, xts_tile_value(xts_mod(i - ox, TW), xts_mod(j - oy, TH)));
}

static void solid_default(xts_ctx *t)
{
    XGCValues v;
    GC g = XCreateGC(t->dpy, t->win, 0, NULL);
    XGetGCValues(t->dpy, g, GCFillStyle, &v);
    xts_check(t, v.fill_style == FillSolid, "default fill_style %d", v.fill_style);
    XSetFillStyle(t->dpy, t->gc, FillSolid);
    XFillRectangle(t->dpy, t->win, t->gc, 10, 10, 20, 20);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 10, 10, 20, 20, XTS_FG);
    xts_expect_win(t, e, "FillSolid");
}

static void tiled_rect(xts_ctx *t)
{
    XSetTile(t->dpy, t->gc, xts_tile(t, TW, TH));
    XSetFillStyle(t->dpy, t->gc, FillTiled);
    XFillRectangle(t->dpy, t->win, t->gc, 7, 9, 33, 21);
    xts_img *e = xts_winimg();
    tiled_expect(e, 7, 9, 33, 21, 0, 0);
    xts_expect_win(t, e, "FillTiled rectangle");
}

static void stippled(xts_ctx *t, bool opaque)
{
    XSetStipple(t->dpy, t->gc, xts_stipple(t, SW, SH));
    XSetFillStyle(t->dpy, t->gc, opaque ? FillOpaqueStippled : FillStippled);
    XFillRectangle(t->dpy, t->win, t->gc, 3, 4, 40, 30);
    xts_img *e = xts_winimg();
    for (int y = 4; y < 34; y++)
        for (int x = 3; x < 43; x++) {
            bool b = xts_stipple_bit(x % SW, y % SH);
            if (b)
                xts_img_set(e, x, y, XTS_FG);
            else if (opaque)
                xts_img_set(e, x, y, XTS_BG);
        }
    xts_expect_win(t, e, opaque ? "FillOpaqueStippled" : "FillStippled");
}
static void stippled_rect(xts_ctx *t) { stippled(t, false); }
static void opaque_rect(xts_ctx *t) { stippled(t, true); }

static void tiled_wide_line(xts_ctx *t)
{
    XSetTile(t->dpy, t->gc, xts_tile(t, TW, TH));
    XSetFillStyle(t->dpy, t->gc, FillTiled);
    XSetLineAttributes(t->dpy, t->gc, 6, LineSolid, CapButt, JoinMiter);
    XDrawLine(t->dpy, t->win, t->gc, 10, 50, 80, 50);
    xts_img *e = xts_winimg();
    tiled_expect(e, 10, 47, 70, 6, 0, 0);
    xts_expect_win(t, e, "tiled wide line");
}

static void tiled_thin_line(xts_ctx *t)
{
    XSetTile(t->dpy, t->gc, xts_tile(t, TW, TH));
    XSetFillStyle(t->dpy, t->gc, FillTiled);
    XDrawLine(t->dpy, t->win, t->gc, 10, 50, 80, 50);
    xts_img *e = xts_winimg();
    tiled_expect(e, 10, 50, 71, 1, 0, 0);
    xts_expect_win(t, e, "tiled thin line");
}

static void stipple_xor(xts_ctx *t)
{
    XSetStipple(t->dpy, t->gc, xts_stipple(t, SW, SH));
    XSetFillStyle(t->dpy, t->gc, FillStippled);
    XSetFunction(t->dpy, t->gc, GXxor);
    XFillRectangle(t->dpy, t->win, t->gc, 0, 0, 30, 30);
    xts_img *e = xts_winimg();
    for (int y = 0; y < 30; y++)
        for (int x = 0; x < 30; x++)
            if (xts_stipple_bit(x % SW, y % SH))
                xts_img_set(e, x, y, XTS_FG ^ XTS_WINBG);
    xts_expect_win(t, e, "stippled GXxor");
}

static void tile_ignores_fg(xts_ctx *t)
{
    XSetTile(t->dpy, t->gc, xts_tile(t, TW, TH));
    XSetFillStyle(t->dpy, t->gc, FillTiled);
    XSetForeground(t->dpy, t->gc, 0x000001);
    XFillRectangle(t->dpy, t->win, t->gc, 0, 0, 10, 6);
    xts_img *e = xts_winimg();
    tiled_expect(e, 0, 0, 10, 6, 0, 0);
    xts_expect_win(t, e, "tile with an unrelated foreground");
}

static void opaque_line(xts_ctx *t)
{
    XSetStipple(t->dpy, t->gc, xts_stipple(t, SW, SH));
    XSetFillStyle(t->dpy, t->gc, FillOpaqueStippled);
    XDrawLine(t->dpy, t->win, t->gc, 0, 20, 40, 20);
    xts_img *e = xts_winimg();
    for (int x = 0; x <= 40; x++)
        xts_img_set(e, x, 20, xts_stipple_bit(x % SW, 20 % SH) ? XTS_FG : XTS_BG);
    xts_expect_win(t, e, "opaque-stippled thin line");
}

static void tiled_polygon(xts_ctx *t)
{
    XSetTile(t->dpy, t->gc, xts_tile(t, TW, TH));
    XSetFillStyle(t->dpy, t->gc, FillTiled);
    XPoint p[3] = {{10, 10}, {100, 20}, {30, 90}};
    XFillPolygon(t->dpy, t->win, t->gc, p, 3, Convex, CoordModeOrigin);
    xts_img *e = xts_winimg();
    for (int y = 0; y < XTS_H; y++)
        for (int x = 0; x < XTS_W; x++)
            if (xts_poly_contains(p, 3, EvenOddRule, x, y))
                xts_img_set(e, x, y, xts_tile_value(x % TW, y % TH));
    xts_expect_win(t, e, "tiled triangle");
}

static void stippled_on_pixmap(xts_ctx *t)
{
    Pixmap pm = xts_pixmap(t, 20, 20, t->depth, 0);
    GC g = xts_gc(t, pm);
    XSetStipple(t->dpy, g, xts_stipple(t, SW, SH));
    XSetFillStyle(t->dpy, g, FillStippled);
    XFillRectangle(t->dpy, pm, g, 0, 0, 20, 20);
    xts_img *e = xts_img_new(20, 20, 0);
    for (int y = 0; y < 20; y++)
        for (int x = 0; x < 20; x++)
            if (xts_stipple_bit(x % SW, y % SH))
                xts_img_set(e, x, y, XTS_FG);
    xts_expect_region(t, pm, 0, 0, e, "stippled pixmap");
}

static const xts_assertion tests[] = {
    {1, "fill_style defaults to FillSolid, which fills with the foreground", solid_default, 0},
    {2, "FillTiled fills each pixel (x,y) with tile pixel ((x-tsx) mod w, (y-tsy) mod h)", tiled_rect, 0},
    {3, "FillStippled draws the foreground where the stipple bit is 1 and leaves 0 bits unchanged", stippled_rect, 0},
    {4, "FillOpaqueStippled draws foreground for 1 bits and background for 0 bits", opaque_rect, 0},
    {5, "The fill style applies to wide lines: a tiled wide line shows the tile", tiled_wide_line, 0},
    {6, "The fill style applies to thin lines: a tiled thin horizontal line shows the tile", tiled_thin_line, 0},
    {7, "With FillStippled only the 1 bits are combined by the function (GXxor)", stipple_xor, 0},
    {8, "FillTiled ignores the foreground", tile_ignores_fg, 0},
    {9, "FillOpaqueStippled applies to thin lines", opaque_line, 0},
    {10, "FillTiled applies to polygon fills", tiled_polygon, 0},
    {11, "FillStippled works on a pixmap destination", stippled_on_pixmap, 0},
};

XTS_SCRIPT("XSetFillStyle", "gc", tests)

/* XSetTSOrigin: the tile/stipple origin, relative to the origin of the
 * drawable used in each request (X11 protocol §CreateGC). */
#include "xts.h"

enum { TW = 6, TH = 4 };

static void tile_origin(xts_ctx *t)
{
    int ox = t->param, oy = t->param / 2 - 7;
    XSetTile(t->dpy, t->gc, xts_tile(t, TW, TH));
    XSetFillStyle(t->dpy, t->gc, FillTiled);
    XSetTSOrigin(t->dpy, t->gc, ox, oy);
    XFillRectangle(t->dpy, t->win, t->gc, 10, 10, 40, 30);
    xts_img *e = xts_winimg();
    for (int y = 10; y < 40; y++)
        for (int x = 10; x < 50; x++)
            xts_img_set(e, x, y, xts_tile_value(xts_mod(x - ox, TW), xts_mod(y - oy, TH)));
    xts_expect_win(t, e, "tile with origin");
}

static void stipple_origin(xts_ctx *t)
{
    XSetStipple(t->dpy, t->gc, xts_stipple(t, 5, 7));
    XSetFillStyle(t->dpy, t->gc, FillStippled);
    XSetTSOrigin(t->dpy, t->gc, 3, 2);
    XFillRectangle(t->dpy, t->win, t->gc, 0, 0, 40, 30);
    xts_img *e = xts_winimg();
    for (int y = 0; y < 30; y++)
        for (int x = 0; x < 40; x++)
            if (xts_stipple_bit(xts_mod(x - 3, 5), xts_mod(y - 2, 7)))
                xts_img_set(e, x, y, XTS_FG);
    xts_expect_win(t, e, "stipple with origin (3,2)");
}

static void relative_to_drawable(xts_ctx *t)
{
    /* The same GC on a child window: the origin is relative to the child. */
    Window c = xts_window(t, t->win, 13, 17, 40, 40, 0);
    XSetTile(t->dpy, t->gc, xts_tile(t, TW, TH));
    XSetFillStyle(t->dpy, t->gc, FillTiled);
    XSetTSOrigin(t->dpy, t->gc, 1, 1);
    XFillRectangle(t->dpy, c, t->gc, 0, 0, 40, 40);
    xts_img *e = xts_img_new(40, 40, 0);
    for (int y = 0; y < 40; y++)
        for (int x = 0; x < 40; x++)
            xts_img_set(e, x, y, xts_tile_value(xts_mod(x - 1, TW), xts_mod(y - 1, TH)));
    xts_expect_region(t, c, 0, 0, e, "tile origin relative to the child window");
}

static void origin_lines(xts_ctx *t)
{
    XSetTile(t->dpy, t->gc, xts_tile(t, TW, TH));
    XSetFillStyle(t->dpy, t->gc, FillTiled);
    XSetTSOrigin(t->dpy, t->gc, 2, 3);
    XDrawLine(t->dpy, t->win, t->gc, 0, 10, 30, 10);
    xts_img *e = xts_img_new(31, 1, 0);
    for (int x = 0; x <= 30; x++)
        xts_img_set(e, x, 0, xts_tile_value(xts_mod(x - 2, TW), xts_mod(10 - 3, TH)));
    xts_expect_region(t, t->win, 0, 10, e, "tiled line with origin");
}

static void pixmap_dest(xts_ctx *t)
{
    Pixmap pm = xts_pixmap(t, 30, 30, t->depth, 0);
    GC g = xts_gc(t, pm);
    XSetTile(t->dpy, g, xts_tile(t, TW, TH));
    XSetFillStyle(t->dpy, g, FillTiled);
    XSetTSOrigin(t->dpy, g, -4, 9);
    XFillRectangle(t->dpy, pm, g, 0, 0, 30, 30);
    xts_img *e = xts_img_new(30, 30, 0);
    for (int y = 0; y < 30; y++)
        for (int x = 0; x < 30; x++)
            xts_img_set(e, x, y, xts_tile_value(xts_mod(x + 4, TW), xts_mod(y - 9, TH)));
    xts_expect_region(t, pm, 0, 0, e, "tile origin on a pixmap");
}

static const xts_assertion tests[] = {
    {1, "With ts origin (5,-5) a tiled fill places tile pixel ((x-5) mod w, (y+5) mod h) at (x,y)", tile_origin, 5},
    {2, "A negative ts origin (-9,-11) places tile pixel ((x+9) mod w, (y+11) mod h) at (x,y)", tile_origin, -9},
    {3, "A ts origin larger than the tile (23,4) is taken modulo the tile size", tile_origin, 23},
    {4, "The ts origin positions the stipple the same way", stipple_origin, 0},
    {5, "The ts origin is relative to the origin of the destination drawable (a child window)", relative_to_drawable, 0},
    {6, "The ts origin applies to tiled lines", origin_lines, 0},
    {7, "The ts origin applies to pixmap destinations", pixmap_dest, 0},
};

XTS_SCRIPT("XSetTSOrigin", "gc", tests)

/* XSetTile: the GC tile (X11 protocol §CreateGC: tile must have the
 * drawable's depth and root; the GC keeps its own reference). */
#include "xts.h"

static void solid_1x1(xts_ctx *t)
{
    Pixmap p = xts_pixmap(t, 1, 1, t->depth, 0x7f1e9c);
    XSetTile(t->dpy, t->gc, p);
    XSetFillStyle(t->dpy, t->gc, FillTiled);
    XFillRectangle(t->dpy, t->win, t->gc, 10, 10, 30, 30);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 10, 10, 30, 30, 0x7f1e9c);
    xts_expect_win(t, e, "1x1 tile");
}

static void wraps(xts_ctx *t)
{
    int w = t->param, h = t->param + 2;
    XSetTile(t->dpy, t->gc, xts_tile(t, w, h));
    XSetFillStyle(t->dpy, t->gc, FillTiled);
    XFillRectangle(t->dpy, t->win, t->gc, 0, 0, 70, 50);
    xts_img *e = xts_winimg();
    for (int y = 0; y < 50; y++)
        for (int x = 0; x < 70; x++)
            xts_img_set(e, x, y, xts_tile_value(x % w, y % h));
    xts_expect_win(t, e, "tile repeated");
}

static void freed(xts_ctx *t)
{
    Pixmap p = xts_tile(t, 4, 4);
    XSetTile(t->dpy, t->gc, p);
    XFreePixmap(t->dpy, p);
    XSetFillStyle(t->dpy, t->gc, FillTiled);
    XFillRectangle(t->dpy, t->win, t->gc, 0, 0, 8, 8);
    xts_img *e = xts_winimg();
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++)
            xts_img_set(e, x, y, xts_tile_value(x % 4, y % 4));
    xts_expect_win(t, e, "tile freed after XSetTile");
}

static void bad_depth(xts_ctx *t)
{
    Pixmap p = xts_pixmap(t, 4, 4, 1, 1);
    xts_expect_error_begin(t);
    XSetTile(t->dpy, t->gc, p);
    int e = xts_expect_error_end(t);
    xts_check(t, e == BadMatch, "a depth-1 tile on a depth-%d GC gave error %d, want BadMatch", t->depth, e);
}

static void replaced(xts_ctx *t)
{
    XSetTile(t->dpy, t->gc, xts_pixmap(t, 2, 2, t->depth, 0x111111));
    XSetFillStyle(t->dpy, t->gc, FillTiled);
    XFillRectangle(t->dpy, t->win, t->gc, 0, 0, 10, 10);
    XSetTile(t->dpy, t->gc, xts_pixmap(t, 2, 2, t->depth, 0x222222));
    XFillRectangle(t->dpy, t->win, t->gc, 20, 0, 10, 10);
    xts_expect_pixel(t, t->win, 5, 5, 0x111111, "fill with the first tile");
    xts_expect_pixel(t, t->win, 25, 5, 0x222222, "fill with the second tile");
}

static void tile_unused_solid(xts_ctx *t)
{
    XSetTile(t->dpy, t->gc, xts_tile(t, 3, 3));
    XFillRectangle(t->dpy, t->win, t->gc, 0, 0, 10, 10);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 0, 0, 10, 10, XTS_FG);
    xts_expect_win(t, e, "FillSolid with a tile set");
}

static const xts_assertion tests[] = {
    {1, "A 1x1 tile fills like a solid colour", solid_1x1, 0},
    {2, "A 3x5 tile repeats across the fill", wraps, 3},
    {3, "A 16x18 tile repeats across the fill", wraps, 16},
    {4, "A tile pixmap freed after XSetTile is still used by the GC", freed, 0},
    {5, "A tile whose depth differs from the GC's gives BadMatch", bad_depth, 0},
    {6, "XSetTile replaces the tile for later requests only", replaced, 0},
    {7, "The tile is not used while fill_style is FillSolid", tile_unused_solid, 0},
};

XTS_SCRIPT("XSetTile", "gc", tests)

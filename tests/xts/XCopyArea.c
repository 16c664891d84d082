/* XCopyArea: assertions on CopyArea (X11 protocol §CopyArea: the
 * destination is combined with the source rectangle; overlapping copies
 * behave as if the source were read first; destination regions whose
 * source is outside the source drawable are tiled with the window
 * background). */
#include "xts.h"

static Pixmap pattern(xts_ctx *t, int w, int h)
{
    return xts_tile(t, w, h);
}

static void pix_to_win(xts_ctx *t)
{
    Pixmap p = pattern(t, 30, 20);
    XCopyArea(t->dpy, p, t->win, t->gc, 0, 0, 30, 20, 40, 50);
    xts_img *e = xts_winimg();
    for (int y = 0; y < 20; y++)
        for (int x = 0; x < 30; x++)
            xts_img_set(e, 40 + x, 50 + y, xts_tile_value(x, y));
    xts_expect_win(t, e, "pixmap copied to (40,50)");
}

static void sub_rect(xts_ctx *t)
{
    Pixmap p = pattern(t, 30, 20);
    XCopyArea(t->dpy, p, t->win, t->gc, 7, 5, 10, 9, 0, 0);
    xts_img *e = xts_winimg();
    for (int y = 0; y < 9; y++)
        for (int x = 0; x < 10; x++)
            xts_img_set(e, x, y, xts_tile_value(7 + x, 5 + y));
    xts_expect_win(t, e, "sub-rectangle 10x9+7+5 copied to (0,0)");
}

static void win_to_win(xts_ctx *t)
{
    Window w2 = xts_window(t, t->root, XTS_X, XTS_Y + XTS_H + 10, 60, 60, 0);
    xts_fill(t, w2, 0, 0, 60, 60, 0x445566);
    xts_fill(t, w2, 10, 10, 5, 5, 0xaabbcc);
    XCopyArea(t->dpy, w2, t->win, t->gc, 0, 0, 60, 60, 100, 20);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 100, 20, 60, 60, 0x445566);
    xts_img_rect(e, 110, 30, 5, 5, 0xaabbcc);
    xts_expect_win(t, e, "window to window copy");
}

static void overlap(xts_ctx *t)
{
    int dx = t->param == 0 ? 7 : t->param == 1 ? -7 : 0;
    int dy = t->param == 2 ? 5 : t->param == 3 ? -5 : 0;
    Pixmap p = pattern(t, 40, 40);
    XCopyArea(t->dpy, p, t->win, t->gc, 0, 0, 40, 40, 50, 50);
    XCopyArea(t->dpy, t->win, t->win, t->gc, 50, 50, 40, 40, 50 + dx, 50 + dy);
    xts_img *e = xts_winimg();
    for (int y = 0; y < 40; y++)
        for (int x = 0; x < 40; x++)
            xts_img_set(e, 50 + x, 50 + y, xts_tile_value(x, y));
    for (int y = 0; y < 40; y++)
        for (int x = 0; x < 40; x++)
            xts_img_set(e, 50 + dx + x, 50 + dy + y, xts_tile_value(x, y));
    xts_expect_win(t, e, "overlapping copy within a window");
}

static void out_of_source(xts_ctx *t)
{
    /* source window of 40x40 at (0,0) in the test window; copying 60x40
     * from it leaves a 20x40 strip whose source is outside: the test
     * window's background (XTS_WINBG) is tiled there. */
    Window s = xts_window(t, t->win, 0, 0, 40, 40, 0x00ff00);
    xts_fill(t, t->win, 100, 0, 100, 100, 0x333333);
    XCopyArea(t->dpy, s, t->win, t->gc, 0, 0, 60, 40, 100, 50);
    xts_img *e = xts_img_new(60, 40, 0x00ff00);
    xts_img_rect(e, 40, 0, 20, 40, XTS_WINBG);
    xts_expect_region(t, t->win, 100, 50, e, "strip with source outside tiled with background");
}

static void pixmap_to_pixmap(xts_ctx *t)
{
    Pixmap a = pattern(t, 20, 20);
    Pixmap b = xts_pixmap(t, 20, 20, t->depth, 0);
    GC g = xts_gc(t, b);
    XCopyArea(t->dpy, a, b, g, 5, 5, 15, 15, 0, 0);
    xts_img *e = xts_img_new(20, 20, 0);
    for (int y = 0; y < 15; y++)
        for (int x = 0; x < 15; x++)
            xts_img_set(e, x, y, xts_tile_value(5 + x, 5 + y));
    xts_expect_region(t, b, 0, 0, e, "pixmap to pixmap");
}

static void depth_mismatch(xts_ctx *t)
{
    Pixmap b = xts_pixmap(t, 10, 10, 1, 0);
    xts_expect_error_begin(t);
    XCopyArea(t->dpy, b, t->win, t->gc, 0, 0, 10, 10, 0, 0);
    int e = xts_expect_error_end(t);
    xts_check(t, e == BadMatch, "copy from depth 1 to depth %d gave error %d, want BadMatch", t->depth, e);
}

static void clipped_dst(xts_ctx *t)
{
    Pixmap p = pattern(t, 30, 30);
    XCopyArea(t->dpy, p, t->win, t->gc, 0, 0, 30, 30, XTS_W - 10, XTS_H - 10);
    xts_img *e = xts_img_new(10, 10, 0);
    for (int y = 0; y < 10; y++)
        for (int x = 0; x < 10; x++)
            xts_img_set(e, x, y, xts_tile_value(x, y));
    xts_expect_region(t, t->win, XTS_W - 10, XTS_H - 10, e, "copy clipped at the destination edge");
}

static void obscured_bg(xts_ctx *t)
{
    /* A sibling covers part of the source window: with no backing store the
     * covered part is not copied; the destination there gets the
     * destination window's background. */
    Window src = xts_window(t, t->root, XTS_X + XTS_W + 20, XTS_Y, 60, 60, 0x00ff00);
    Window cover = xts_window(t, t->root, XTS_X + XTS_W + 20, XTS_Y, 30, 60, 0x0000ff);
    (void)cover;
    xts_fill(t, t->win, 0, 0, XTS_W, XTS_H, 0x777777);
    XCopyArea(t->dpy, src, t->win, t->gc, 0, 0, 60, 60, 10, 10);
    xts_img *e = xts_img_new(60, 60, 0x00ff00);
    xts_img_rect(e, 0, 0, 30, 60, XTS_WINBG);
    xts_expect_region(t, t->win, 10, 10, e, "obscured source region tiled with the destination background");
}

static void zero_size(xts_ctx *t)
{
    Pixmap p = pattern(t, 10, 10);
    XCopyArea(t->dpy, p, t->win, t->gc, 0, 0, 0, 10, 0, 0);
    XCopyArea(t->dpy, p, t->win, t->gc, 0, 0, 10, 0, 0, 0);
    xts_expect_win(t, xts_winimg(), "zero-size copies");
}

/* 8-bit: between two 8-bit windows of different classes (same depth),
 * and overlapping within one. */
static void windows8(xts_ctx *t)
{
    Window a = xts_window8(t, PseudoColor, 0, 0, 40, 30, 0);
    Window b = xts_window8(t, t->param, 50, 0, 40, 30, 7);
    GC gc = XCreateGC(t->dpy, a, 0, NULL);
    for (int y = 0; y < 30; y += 5) {
        XSetForeground(t->dpy, gc, (unsigned long)(y * 8 + 1));
        XFillRectangle(t->dpy, a, gc, 0, y, 40, 5);
    }
    XCopyArea(t->dpy, a, b, gc, 5, 5, 20, 20, 10, 3);
    XCopyArea(t->dpy, a, a, gc, 0, 0, 30, 20, 6, 4);
    xts_img *e = xts_img_new(40, 30, 7);
    for (int y = 3; y < 23; y++)
        xts_img_rect(e, 10, y, 20, 1, (uint32_t)((y - 3 + 5) / 5 * 5 * 8 + 1));
    xts_expect_region(t, b, 0, 0, e, "the second window");
    xts_img_free(e);
    e = xts_img_new(40, 30, 0);
    for (int y = 0; y < 30; y++)
        xts_img_rect(e, 0, y, 40, 1, (uint32_t)(y / 5 * 5 * 8 + 1));
    for (int y = 4; y < 24; y++)
        xts_img_rect(e, 6, y, 30, 1, (uint32_t)((y - 4) / 5 * 5 * 8 + 1));
    xts_expect_region(t, a, 0, 0, e, "the overlapping copy");
    xts_img_free(e);
}

static const xts_assertion tests[] = {
    {1, "XCopyArea from a pixmap to a window stores the source pixels at dest_x, dest_y", pix_to_win, 0},
    {2, "Only the width x height rectangle at src_x, src_y is copied", sub_rect, 0},
    {3, "XCopyArea between two windows copies the visible source pixels", win_to_win, 0},
    {4, "An overlapping copy within a window moving right gives the result of reading the source first", overlap, 0},
    {5, "An overlapping copy moving left gives the result of reading the source first", overlap, 1},
    {6, "An overlapping copy moving down gives the result of reading the source first", overlap, 2},
    {7, "An overlapping copy moving up gives the result of reading the source first", overlap, 3},
    {8, "Destination regions whose source lies outside the source window are tiled with the destination window's background", out_of_source, 0},
    {9, "XCopyArea between pixmaps copies exactly", pixmap_to_pixmap, 0},
    {10, "Source and destination of different depths give BadMatch", depth_mismatch, 0},
    {11, "The copy is clipped by the destination drawable's bounds", clipped_dst, 0},
    {12, "Destination regions whose source is obscured (no backing store) are tiled with the destination window's background", obscured_bg, 0},
    {13, "A copy with width or height 0 changes nothing", zero_size, 0},
    {14, "XCopyArea from an 8-bit PseudoColor window to another copies pixel values, and overlapping within one", windows8, PseudoColor, XTS_ANY_DEPTH},
    {15, "XCopyArea from an 8-bit PseudoColor window to an 8-bit GrayScale window copies pixel values", windows8, GrayScale, XTS_ANY_DEPTH},
    {16, "XCopyArea from an 8-bit PseudoColor window to an 8-bit StaticGray window copies pixel values", windows8, StaticGray, XTS_ANY_DEPTH},
};

XTS_SCRIPT("XCopyArea", "copy", tests)

/* XFillRectangle: assertions on PolyFillRectangle with one rectangle
 * ("as if a four-point FillPolygon [x,y] [x+w,y] [x+w,y+h] [x,y+h]": the
 * pixels x..x+w-1, y..y+h-1; X11 protocol §PolyFillRectangle). */
#include "xts.h"

static void exact(xts_ctx *t)
{
    XFillRectangle(t->dpy, t->win, t->gc, 13, 17, 41, 23);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 13, 17, 41, 23, XTS_FG);
    xts_expect_win(t, e, "41x23+13+17");
}

static void one_pixel(xts_ctx *t)
{
    XFillRectangle(t->dpy, t->win, t->gc, 99, 77, 1, 1);
    xts_img *e = xts_winimg();
    xts_img_set(e, 99, 77, XTS_FG);
    xts_expect_win(t, e, "1x1 rectangle");
}

static void partly_outside(xts_ctx *t)
{
    XFillRectangle(t->dpy, t->win, t->gc, -20, 150, 50, 50);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 0, 150, 30, 10, XTS_FG);
    xts_expect_win(t, e, "rectangle clipped by the window");
}

static void huge(xts_ctx *t)
{
    XFillRectangle(t->dpy, t->win, t->gc, -3000, -3000, 30000, 30000);
    xts_expect_win(t, xts_img_new(XTS_W, XTS_H, XTS_FG), "huge rectangle");
}

static void line_attrs(xts_ctx *t)
{
    XSetLineAttributes(t->dpy, t->gc, 15, LineDoubleDash, CapRound, JoinRound);
    XFillRectangle(t->dpy, t->win, t->gc, 20, 20, 10, 10);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 20, 20, 10, 10, XTS_FG);
    xts_expect_win(t, e, "line attributes ignored by fills");
}

static void on_pixmap(xts_ctx *t)
{
    Pixmap p = xts_pixmap(t, 64, 48, t->depth, 0x102030);
    XFillRectangle(t->dpy, p, t->gc, 60, 40, 10, 10);
    xts_img *e = xts_img_new(64, 48, 0x102030);
    xts_img_rect(e, 60, 40, 4, 8, XTS_FG);
    xts_expect_region(t, p, 0, 0, e, "fill clipped to the pixmap");
}

static void invert(xts_ctx *t)
{
    XSetFunction(t->dpy, t->gc, GXinvert);
    XFillRectangle(t->dpy, t->win, t->gc, 0, 0, 10, 10);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 0, 0, 10, 10, ~XTS_WINBG & 0xffffff);
    xts_expect_win(t, e, "GXinvert fill");
}

static void whole(xts_ctx *t)
{
    XFillRectangle(t->dpy, t->win, t->gc, 0, 0, XTS_W, XTS_H);
    xts_expect_win(t, xts_img_new(XTS_W, XTS_H, XTS_FG), "window-sized fill");
    xts_img *r = xts_read(t, t->root, XTS_X - 1, XTS_Y - 1, XTS_W + 2, 1);
    xts_check(t, xts_px(r, 0, 0) != XTS_FG, "fill leaked outside the window");
}

static void child_unchanged(xts_ctx *t)
{
    Window c = xts_window(t, t->win, 50, 50, 30, 30, 0x00ff00);
    XFillRectangle(t->dpy, t->win, t->gc, 40, 40, 60, 60);
    xts_expect_region(t, c, 0, 0, xts_img_new(30, 30, 0x00ff00), "child window");
    xts_expect_pixel(t, t->win, 45, 45, XTS_FG, "parent around the child");
}

static void repeat_same(xts_ctx *t)
{
    XSetFunction(t->dpy, t->gc, GXxor);
    XFillRectangle(t->dpy, t->win, t->gc, 5, 5, 100, 100);
    XFillRectangle(t->dpy, t->win, t->gc, 5, 5, 100, 100);
    xts_expect_win(t, xts_winimg(), "two GXxor fills");
}

/* 8-bit: one GC on an 8-bit window and then on a depth-8 pixmap (the two
 * hold pixels differently on some servers): every pixel of the pixmap's
 * rectangle is filled. */
static void window_then_pixmap8(xts_ctx *t)
{
    Window w = xts_window8(t, PseudoColor, 0, 0, 20, 20, 0x11);
    Pixmap p = XCreatePixmap(t->dpy, w, 24, 8, 8);
    GC gc = XCreateGC(t->dpy, p, 0, NULL);
    XSetForeground(t->dpy, gc, 0x55);
    XFillRectangle(t->dpy, p, gc, 0, 0, 24, 8);
    XSetForeground(t->dpy, gc, 0x66);
    XFillRectangle(t->dpy, w, gc, 0, 0, 20, 20);
    XSetForeground(t->dpy, gc, 0);
    XFillRectangle(t->dpy, p, gc, 3, 2, 17, 4);
    xts_img *e = xts_img_new(24, 8, 0x55);
    xts_img_rect(e, 3, 2, 17, 4, 0);
    xts_expect_region(t, p, 0, 0, e, "pixmap filled after the window");
    xts_img_free(e);
    xts_expect_pixel(t, w, 19, 19, 0x66, "the window");
}

/* 8-bit: a depth-8 tile repeats its pixel values from the tile origin. */
static void tiled8(xts_ctx *t)
{
    Window w = xts_window8(t, t->param, 0, 0, 30, 20, 0);
    Pixmap tile = XCreatePixmap(t->dpy, w, 3, 2, 8);
    GC tg = XCreateGC(t->dpy, tile, 0, NULL);
    for (int y = 0; y < 2; y++)
        for (int x = 0; x < 3; x++) {
            XSetForeground(t->dpy, tg, (unsigned long)(0x20 + 0x31 * (y * 3 + x)));
            XDrawPoint(t->dpy, tile, tg, x, y);
        }
    GC gc = XCreateGC(t->dpy, w, 0, NULL);
    XSetTile(t->dpy, gc, tile);
    XSetFillStyle(t->dpy, gc, FillTiled);
    XSetTSOrigin(t->dpy, gc, 1, 1);
    XFillRectangle(t->dpy, w, gc, 2, 3, 25, 15);
    xts_img *e = xts_img_new(30, 20, 0);
    for (int y = 3; y < 18; y++)
        for (int x = 2; x < 27; x++)
            xts_img_set(e, x, y, (uint32_t)(0x20 + 0x31 * (xts_mod(y - 1, 2) * 3 + xts_mod(x - 1, 3))) & 0xff);
    xts_expect_region(t, w, 0, 0, e, "tiled fill");
    xts_img_free(e);
}

static const xts_assertion tests[] = {
    {1, "XFillRectangle fills exactly the pixels x..x+width-1, y..y+height-1 with the foreground", exact, 0},
    {2, "A 1x1 rectangle fills a single pixel", one_pixel, 0},
    {3, "A rectangle partly outside the drawable fills only its visible part", partly_outside, 0},
    {4, "A rectangle far larger than the drawable fills all of it", huge, 0},
    {5, "line_width, line_style, cap_style and join_style do not affect fills", line_attrs, 0},
    {6, "A fill on a pixmap is clipped to the pixmap's bounds", on_pixmap, 0},
    {7, "The fill is combined by the GC function (GXinvert inverts the destination)", invert, 0},
    {8, "A window-sized fill covers the whole window and nothing outside it", whole, 0},
    {9, "With ClipByChildren a fill over a mapped child leaves the child unchanged", child_unchanged, 0},
    {10, "Filling the same rectangle twice with GXxor restores the destination", repeat_same, 0},
    {11, "In 8 bits, a GC used on an 8-bit window and then on a depth-8 pixmap fills every pixel of the pixmap's rectangle", window_then_pixmap8, 0, XTS_ANY_DEPTH},
    {12, "In an 8-bit PseudoColor window a FillTiled rectangle repeats a depth-8 tile's pixel values from the tile origin", tiled8, PseudoColor, XTS_ANY_DEPTH},
    {13, "In an 8-bit GrayScale window a FillTiled rectangle repeats a depth-8 tile's pixel values from the tile origin", tiled8, GrayScale, XTS_ANY_DEPTH},
};

XTS_SCRIPT("XFillRectangle", "drawing", tests)

/* XPutImage: assertions on PutImage (X11 protocol §PutImage; Xlib §8.7:
 * ZPixmap and XYPixmap images of the drawable's depth; XYBitmap images
 * drawn with foreground for 1 and background for 0). */
#include "xts.h"

#include <stdlib.h>

static XImage *zimage(xts_ctx *t, int w, int h)
{
    XImage *im = XCreateImage(t->dpy, t->vis, (unsigned)t->depth, ZPixmap, 0, NULL, (unsigned)w, (unsigned)h, 32, 0);
    im->data = calloc((size_t)im->bytes_per_line, (size_t)h);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            XPutPixel(im, x, y, xts_tile_value(x, y));
    return im;
}

static void zpixmap(xts_ctx *t)
{
    XImage *im = zimage(t, 23, 17);
    XPutImage(t->dpy, t->win, t->gc, im, 0, 0, 31, 29, 23, 17);
    xts_img *e = xts_winimg();
    for (int y = 0; y < 17; y++)
        for (int x = 0; x < 23; x++)
            xts_img_set(e, 31 + x, 29 + y, xts_tile_value(x, y));
    xts_expect_win(t, e, "ZPixmap image at (31,29)");
}

static void sub(xts_ctx *t)
{
    XImage *im = zimage(t, 23, 17);
    XPutImage(t->dpy, t->win, t->gc, im, 5, 3, 0, 0, 10, 8);
    xts_img *e = xts_winimg();
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 10; x++)
            xts_img_set(e, x, y, xts_tile_value(5 + x, 3 + y));
    xts_expect_win(t, e, "sub-image src (5,3) 10x8");
}

static void xybitmap(xts_ctx *t)
{
    int w = 19, h = 7;
    XImage *im = XCreateImage(t->dpy, t->vis, 1, XYBitmap, 0, NULL, (unsigned)w, (unsigned)h, 8, 0);
    im->data = calloc((size_t)im->bytes_per_line, (size_t)h);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            XPutPixel(im, x, y, xts_stipple_bit(x, y));
    XPutImage(t->dpy, t->win, t->gc, im, 0, 0, 10, 10, (unsigned)w, (unsigned)h);
    xts_img *e = xts_winimg();
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            xts_img_set(e, 10 + x, 10 + y, xts_stipple_bit(x, y) ? XTS_FG : XTS_BG);
    xts_expect_win(t, e, "XYBitmap image");
}

static void xypixmap(xts_ctx *t)
{
    int w = 12, h = 6;
    XImage *im = XCreateImage(t->dpy, t->vis, (unsigned)t->depth, XYPixmap, 0, NULL, (unsigned)w, (unsigned)h, 8, 0);
    im->data = calloc((size_t)im->bytes_per_line * (size_t)h, (size_t)t->depth);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            XPutPixel(im, x, y, xts_tile_value(x, y));
    XPutImage(t->dpy, t->win, t->gc, im, 0, 0, 50, 50, (unsigned)w, (unsigned)h);
    xts_img *e = xts_img_new(w, h, 0);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            xts_img_set(e, x, y, xts_tile_value(x, y));
    xts_expect_region(t, t->win, 50, 50, e, "XYPixmap image");
}

static void function(xts_ctx *t)
{
    XImage *im = zimage(t, 8, 8);
    XSetFunction(t->dpy, t->gc, GXxor);
    XPutImage(t->dpy, t->win, t->gc, im, 0, 0, 0, 0, 8, 8);
    xts_img *e = xts_winimg();
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++)
            xts_img_set(e, x, y, xts_tile_value(x, y) ^ XTS_WINBG);
    xts_expect_win(t, e, "GXxor image");
}

static void clipped(xts_ctx *t)
{
    XImage *im = zimage(t, 30, 30);
    XPutImage(t->dpy, t->win, t->gc, im, 0, 0, -10, -20, 30, 30);
    xts_img *e = xts_winimg();
    for (int y = 0; y < 10; y++)
        for (int x = 0; x < 20; x++)
            xts_img_set(e, x, y, xts_tile_value(x + 10, y + 20));
    xts_expect_win(t, e, "image partly outside the window");
}

static void to_pixmap(xts_ctx *t)
{
    Pixmap p = xts_pixmap(t, 30, 30, t->depth, 0);
    XImage *im = zimage(t, 30, 30);
    XPutImage(t->dpy, p, t->gc, im, 0, 0, 0, 0, 30, 30);
    xts_img *e = xts_img_new(30, 30, 0);
    for (int y = 0; y < 30; y++)
        for (int x = 0; x < 30; x++)
            xts_img_set(e, x, y, xts_tile_value(x, y));
    xts_expect_region(t, p, 0, 0, e, "image on a pixmap");
}

static void bad_depth(xts_ctx *t)
{
    XImage *im = XCreateImage(t->dpy, t->vis, 8, ZPixmap, 0, NULL, 4, 4, 8, 0);
    im->data = calloc((size_t)im->bytes_per_line, 4);
    xts_expect_error_begin(t);
    XPutImage(t->dpy, t->win, t->gc, im, 0, 0, 0, 0, 4, 4);
    int e = xts_expect_error_end(t);
    xts_check(t, e == BadMatch, "a depth-8 ZPixmap on a depth-%d window gave error %d, want BadMatch", t->depth, e);
}

static void stipple_ignored(xts_ctx *t)
{
    /* PutImage uses function, plane-mask, subwindow-mode and clipping
     * only: fill_style does not apply. */
    XSetStipple(t->dpy, t->gc, xts_bitmap(t, 2, 1, "#."));
    XSetFillStyle(t->dpy, t->gc, FillStippled);
    XImage *im = zimage(t, 8, 8);
    XPutImage(t->dpy, t->win, t->gc, im, 0, 0, 0, 0, 8, 8);
    xts_img *e = xts_winimg();
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++)
            xts_img_set(e, x, y, xts_tile_value(x, y));
    xts_expect_win(t, e, "image with a stipple fill style");
}

static void large(xts_ctx *t)
{
    XImage *im = zimage(t, XTS_W, XTS_H);
    XPutImage(t->dpy, t->win, t->gc, im, 0, 0, 0, 0, XTS_W, XTS_H);
    xts_img *e = xts_winimg();
    for (int y = 0; y < XTS_H; y++)
        for (int x = 0; x < XTS_W; x++)
            xts_img_set(e, x, y, xts_tile_value(x, y));
    xts_expect_win(t, e, "window-sized image");
}

static void bitmap_opaque_xor(xts_ctx *t)
{
    XImage *im = XCreateImage(t->dpy, t->vis, 1, XYBitmap, 0, NULL, 2, 1, 8, 0);
    im->data = calloc((size_t)im->bytes_per_line, 1);
    XPutPixel(im, 0, 0, 1);
    XSetFunction(t->dpy, t->gc, GXxor);
    XPutImage(t->dpy, t->win, t->gc, im, 0, 0, 0, 0, 2, 1);
    xts_expect_pixel(t, t->win, 0, 0, XTS_FG ^ XTS_WINBG, "1 bit: foreground xored");
    xts_expect_pixel(t, t->win, 1, 0, XTS_BG ^ XTS_WINBG, "0 bit: background xored");
}

static const xts_assertion tests[] = {
    {1, "A ZPixmap image is stored at dst_x, dst_y pixel for pixel", zpixmap, 0},
    {2, "Only the width x height part at src_x, src_y of the image is stored", sub, 0},
    {3, "An XYBitmap image is drawn with the foreground for 1 bits and the background for 0 bits", xybitmap, 0},
    {4, "An XYPixmap image of the drawable's depth is stored pixel for pixel", xypixmap, 0},
    {5, "The image is combined by the GC function (GXxor)", function, 0},
    {6, "An image partly outside the drawable is clipped to it", clipped, 0},
    {7, "XPutImage to a pixmap stores the image exactly", to_pixmap, 0},
    {8, "A ZPixmap image whose depth differs from the drawable's gives BadMatch", bad_depth, 0},
    {9, "fill_style does not apply to XPutImage", stipple_ignored, 0},
    {10, "A window-sized image (several requests) is stored exactly", large, 0},
    {11, "XYBitmap 1 and 0 bits are combined as foreground and background by the function", bitmap_opaque_xor, 0},
};

XTS_SCRIPT("XPutImage", "image", tests)

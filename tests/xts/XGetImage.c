/* XGetImage: assertions on GetImage (X11 protocol §GetImage: ZPixmap bits
 * of planes not in plane_mask are zero; XYPixmap returns only the chosen
 * planes; the contents of visible inferiors of the same depth are
 * included). */
#include "xts.h"

static void of_fill(xts_ctx *t)
{
    XFillRectangle(t->dpy, t->win, t->gc, 10, 20, 30, 40);
    XImage *im = XGetImage(t->dpy, t->win, 0, 0, XTS_W, XTS_H, AllPlanes, ZPixmap);
    xts_check(t, im != NULL, "XGetImage returned NULL");
    xts_check(t, im->width == XTS_W && im->height == XTS_H && im->depth == t->depth,
              "image is %dx%d depth %d", im->width, im->height, im->depth);
    for (int y = 0; y < XTS_H; y++)
        for (int x = 0; x < XTS_W; x++) {
            unsigned long want = (x >= 10 && x < 40 && y >= 20 && y < 60) ? XTS_FG : XTS_WINBG;
            unsigned long got = XGetPixel(im, x, y) & 0xffffff;
            xts_check(t, got == want, "pixel (%d,%d) is 0x%06lx, want 0x%06lx", x, y, got, want);
        }
}

static void zmask(xts_ctx *t)
{
    xts_fill(t, t->win, 0, 0, 10, 10, 0xabcdef);
    XImage *im = XGetImage(t->dpy, t->win, 0, 0, 10, 10, 0x00ff0f, ZPixmap);
    xts_check(t, im != NULL, "XGetImage returned NULL");
    unsigned long got = XGetPixel(im, 5, 5);
    xts_check(t, got == (0xabcdefUL & 0x00ff0f), "masked ZPixmap pixel 0x%lx, want 0x%lx", got, 0xabcdefUL & 0x00ff0f);
}

static void xyplanes(xts_ctx *t)
{
    xts_fill(t, t->win, 0, 0, 8, 8, 0x00f0f0);
    xts_fill(t, t->win, 0, 0, 4, 8, 0x0f0f0f);
    XImage *im = XGetImage(t->dpy, t->win, 0, 0, 8, 8, 0x000101, XYPixmap);
    xts_check(t, im != NULL, "XGetImage returned NULL");
    xts_check(t, im->format == XYPixmap, "format %d", im->format);
    unsigned long a = XGetPixel(im, 1, 1), b = XGetPixel(im, 6, 1);
    xts_check(t, im->depth == 2, "an XYPixmap image of 2 planes has depth %d", im->depth);
    xts_check(t, a == 0x3 && b == 0, "XYPixmap planes 0x000101 of 0x0f0f0f / 0x00f0f0: got 0x%lx and 0x%lx, want 0x3 and 0", a, b);
}

static void subregion(xts_ctx *t)
{
    Pixmap p = xts_tile(t, 40, 40);
    XCopyArea(t->dpy, p, t->win, t->gc, 0, 0, 40, 40, 0, 0);
    xts_img *e = xts_img_new(7, 9, 0);
    for (int y = 0; y < 9; y++)
        for (int x = 0; x < 7; x++)
            xts_img_set(e, x, y, xts_tile_value(13 + x, 21 + y));
    xts_expect_region(t, t->win, 13, 21, e, "7x9+13+21 region");
}

static void inferiors(xts_ctx *t)
{
    xts_window(t, t->win, 20, 20, 30, 30, 0x00ff00);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 20, 20, 30, 30, 0x00ff00);
    xts_expect_win(t, e, "parent image including a child of the same depth");
}

static void outside_badmatch(xts_ctx *t)
{
    xts_expect_error_begin(t);
    XImage *im = XGetImage(t->dpy, t->win, XTS_W - 5, 0, 10, 10, AllPlanes, ZPixmap);
    int e = xts_expect_error_end(t);
    xts_check(t, im == NULL && e == BadMatch, "a region beyond the window gave image %p error %d, want BadMatch",
              (void *)im, e);
}

static void unmapped_badmatch(xts_ctx *t)
{
    Window w = xts_window_unmapped(t, t->root, 300, 300, 20, 20, 0);
    xts_expect_error_begin(t);
    XImage *im = XGetImage(t->dpy, w, 0, 0, 10, 10, AllPlanes, ZPixmap);
    int e = xts_expect_error_end(t);
    xts_check(t, im == NULL && e == BadMatch, "an unmapped window gave image %p error %d, want BadMatch", (void *)im, e);
}

static void pixmap(xts_ctx *t)
{
    Pixmap p = xts_tile(t, 16, 16);
    xts_img *e = xts_img_new(16, 16, 0);
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 16; x++)
            xts_img_set(e, x, y, xts_tile_value(x, y));
    xts_expect_region(t, p, 0, 0, e, "pixmap contents");
}

static void bitmap(xts_ctx *t)
{
    Pixmap b = xts_stipple(t, 13, 5);
    XImage *im = XGetImage(t->dpy, b, 0, 0, 13, 5, 1, XYPixmap);
    xts_check(t, im && im->depth == 1, "image of a bitmap: %p depth %d", (void *)im, im ? im->depth : -1);
    for (int y = 0; y < 5; y++)
        for (int x = 0; x < 13; x++)
            xts_check(t, XGetPixel(im, x, y) == (unsigned long)xts_stipple_bit(x, y), "bit (%d,%d)", x, y);
}

static void root_region(xts_ctx *t)
{
    xts_fill(t, t->win, 0, 0, 5, 5, 0x0f1e2d);
    xts_expect_pixel(t, t->root, XTS_X + 2, XTS_Y + 2, 0x0f1e2d, "root image at the window's position");
}

static void visual_depth(xts_ctx *t)
{
    XImage *im = XGetImage(t->dpy, t->win, 0, 0, 4, 4, AllPlanes, ZPixmap);
    xts_check(t, im && im->depth == t->depth && im->red_mask == t->vis->red_mask, "image depth %d red_mask 0x%lx",
              im ? im->depth : -1, im ? im->red_mask : 0);
}

/* 8-bit: XYPixmap gives the window's 8 planes; a plane mask zeroes the
 * others in ZPixmap. */
static void planes8(xts_ctx *t)
{
    Window w = xts_window8(t, t->param, 0, 0, 16, 4, 0);
    GC gc = XCreateGC(t->dpy, w, 0, NULL);
    for (int x = 0; x < 16; x++) {
        XSetForeground(t->dpy, gc, (unsigned long)(x * 17));
        XFillRectangle(t->dpy, w, gc, x, 0, 1, 4);
    }
    XImage *xy = XGetImage(t->dpy, w, 0, 0, 16, 4, AllPlanes, XYPixmap);
    XImage *z = XGetImage(t->dpy, w, 0, 0, 16, 4, 0x3c, ZPixmap);
    xts_check(t, xy && z, "XGetImage returned NULL");
    xts_check(t, xy->depth == 8 && z->depth == 8, "image depths %d and %d, want 8", xy->depth, z->depth);
    for (int x = 0; x < 16; x++) {
        unsigned long a = XGetPixel(xy, x, 2), b = XGetPixel(z, x, 2);
        xts_check(t, a == (unsigned long)(x * 17), "XYPixmap pixel %d is 0x%lx, want 0x%x", x, a, x * 17);
        xts_check(t, b == (unsigned long)(x * 17 & 0x3c), "ZPixmap under 0x3c pixel %d is 0x%lx, want 0x%x", x, b,
                  x * 17 & 0x3c);
    }
    XDestroyImage(xy);
    XDestroyImage(z);
}

static const xts_assertion tests[] = {
    {1, "XGetImage of a window region returns the pixels drawn by XFillRectangle, with the window's depth", of_fill, 0},
    {2, "A ZPixmap image with a plane_mask has the bits of the other planes zero", zmask, 0},
    {3, "An XYPixmap image with a plane_mask holds only those planes (depth = number of planes) of the pixels", xyplanes, 0},
    {4, "A subregion x,y,width,height returns exactly those pixels", subregion, 0},
    {5, "The image of a window includes the contents of its mapped inferiors of the same depth", inferiors, 0},
    {6, "A region extending beyond the window gives BadMatch", outside_badmatch, 0},
    {7, "An unmapped (not viewable) window gives BadMatch", unmapped_badmatch, 0},
    {8, "XGetImage of a pixmap returns its contents", pixmap, 0},
    {9, "XGetImage of a bitmap returns its bits with depth 1", bitmap, 0},
    {10, "XGetImage of the root returns what is on the screen at the window's position", root_region, 0},
    {11, "A window image has the window's depth and its visual's masks", visual_depth, 0},
    {12, "XGetImage of an 8-bit PseudoColor window in XYPixmap gives its 8 planes, in ZPixmap a plane mask zeroes the others", planes8, PseudoColor, XTS_ANY_DEPTH},
    {13, "XGetImage of an 8-bit StaticColor window in XYPixmap gives its 8 planes, in ZPixmap a plane mask zeroes the others", planes8, StaticColor, XTS_ANY_DEPTH},
};

XTS_SCRIPT("XGetImage", "image", tests)

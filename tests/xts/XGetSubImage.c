/* XGetSubImage: GetImage into an existing XImage at dest_x, dest_y (Xlib
 * §8.7). */
#include "xts.h"

#include <stdlib.h>

static XImage *canvas(xts_ctx *t, int w, int h, unsigned long v)
{
    XImage *im = XCreateImage(t->dpy, t->vis, (unsigned)t->depth, ZPixmap, 0, NULL, (unsigned)w, (unsigned)h, 32, 0);
    im->data = calloc((size_t)im->bytes_per_line, (size_t)h);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            XPutPixel(im, x, y, v);
    return im;
}

static void placed(xts_ctx *t)
{
    XFillRectangle(t->dpy, t->win, t->gc, 0, 0, 10, 10);
    XImage *im = canvas(t, 30, 30, 0x010101);
    XImage *r = XGetSubImage(t->dpy, t->win, 0, 0, 10, 10, AllPlanes, ZPixmap, im, 5, 7);
    xts_check(t, r == im, "XGetSubImage did not return dest_image");
    for (int y = 0; y < 30; y++)
        for (int x = 0; x < 30; x++) {
            unsigned long want = (x >= 5 && x < 15 && y >= 7 && y < 17) ? XTS_FG : 0x010101;
            xts_check(t, (XGetPixel(im, x, y) & 0xffffff) == want, "dest pixel (%d,%d) 0x%lx want 0x%lx", x, y,
                      XGetPixel(im, x, y), want);
        }
}

static void region(xts_ctx *t)
{
    Pixmap p = xts_tile(t, 20, 20);
    XImage *im = canvas(t, 10, 10, 0);
    XGetSubImage(t->dpy, p, 4, 6, 8, 3, AllPlanes, ZPixmap, im, 0, 0);
    for (int y = 0; y < 3; y++)
        for (int x = 0; x < 8; x++)
            xts_check(t, (XGetPixel(im, x, y) & 0xffffff) == xts_tile_value(4 + x, 6 + y), "pixel (%d,%d)", x, y);
    xts_check(t, XGetPixel(im, 8, 0) == 0 && XGetPixel(im, 0, 3) == 0, "pixels outside the sub-image changed");
}

static void masked(xts_ctx *t)
{
    xts_fill(t, t->win, 0, 0, 4, 4, 0xffffff);
    XImage *im = canvas(t, 4, 4, 0x123456);
    XGetSubImage(t->dpy, t->win, 0, 0, 4, 4, 0x0000ff, ZPixmap, im, 0, 0);
    xts_check(t, (XGetPixel(im, 1, 1) & 0xffffff) == 0x0000ff, "masked sub-image pixel 0x%lx, want 0x0000ff",
              XGetPixel(im, 1, 1));
}

static void twice(xts_ctx *t)
{
    xts_fill(t, t->win, 0, 0, 5, 5, 0x111111);
    xts_fill(t, t->win, 5, 0, 5, 5, 0x222222);
    XImage *im = canvas(t, 10, 5, 0);
    XGetSubImage(t->dpy, t->win, 5, 0, 5, 5, AllPlanes, ZPixmap, im, 0, 0);
    XGetSubImage(t->dpy, t->win, 0, 0, 5, 5, AllPlanes, ZPixmap, im, 5, 0);
    xts_check(t, (XGetPixel(im, 0, 0) & 0xffffff) == 0x222222 && (XGetPixel(im, 9, 4) & 0xffffff) == 0x111111,
              "two sub-images swapped halves wrongly: 0x%lx 0x%lx", XGetPixel(im, 0, 0), XGetPixel(im, 9, 4));
}

static void bad_region(xts_ctx *t)
{
    XImage *im = canvas(t, 10, 10, 0);
    xts_expect_error_begin(t);
    XImage *r = XGetSubImage(t->dpy, t->win, XTS_W - 2, 0, 5, 5, AllPlanes, ZPixmap, im, 0, 0);
    int e = xts_expect_error_end(t);
    xts_check(t, r == NULL && e == BadMatch, "region outside the window: result %p error %d, want NULL/BadMatch",
              (void *)r, e);
}

static const xts_assertion tests[] = {
    {1, "XGetSubImage stores the region at dest_x, dest_y of dest_image and leaves the rest unchanged", placed, 0},
    {2, "XGetSubImage of a pixmap region returns exactly that region", region, 0},
    {3, "XGetSubImage with a plane_mask (ZPixmap) stores zero in the other planes", masked, 0},
    {4, "Two XGetSubImage calls into one image place each region where asked", twice, 0},
    {5, "A region outside the drawable gives BadMatch and a NULL result", bad_region, 0},
};

XTS_SCRIPT("XGetSubImage", "image", tests)

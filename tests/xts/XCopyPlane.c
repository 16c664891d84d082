/* XCopyPlane: assertions on CopyPlane (X11 protocol §CopyPlane: the bit
 * plane of the source is used as a stencil: 1 bits become foreground, 0
 * bits background, as if FillOpaqueStippled). */
#include "xts.h"

static void bitmap(xts_ctx *t)
{
    Pixmap b = xts_stipple(t, 20, 15);
    XCopyPlane(t->dpy, b, t->win, t->gc, 0, 0, 20, 15, 30, 40, 1);
    xts_img *e = xts_winimg();
    for (int y = 0; y < 15; y++)
        for (int x = 0; x < 20; x++)
            xts_img_set(e, 30 + x, 40 + y, xts_stipple_bit(x, y) ? XTS_FG : XTS_BG);
    xts_expect_win(t, e, "bitmap plane 1");
}

static void plane_of_deep(xts_ctx *t)
{
    int bit = t->param;
    Pixmap p = xts_tile(t, 16, 16);
    XCopyPlane(t->dpy, p, t->win, t->gc, 0, 0, 16, 16, 10, 10, 1UL << bit);
    xts_img *e = xts_img_new(16, 16, 0);
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 16; x++)
            xts_img_set(e, x, y, (xts_tile_value(x, y) >> bit) & 1 ? XTS_FG : XTS_BG);
    xts_expect_region(t, t->win, 10, 10, e, "plane of a deep pixmap");
}

static void bad_plane(xts_ctx *t)
{
    Pixmap p = xts_tile(t, 4, 4);
    xts_expect_error_begin(t);
    XCopyPlane(t->dpy, p, t->win, t->gc, 0, 0, 4, 4, 0, 0, 3);
    int e = xts_expect_error_end(t);
    xts_check(t, e == BadValue, "a plane with two bits set gave error %d, want BadValue", e);
}

static void function(xts_ctx *t)
{
    Pixmap b = xts_bitmap(t, 2, 1, "#.");
    XSetFunction(t->dpy, t->gc, GXxor);
    XCopyPlane(t->dpy, b, t->win, t->gc, 0, 0, 2, 1, 0, 0, 1);
    xts_expect_pixel(t, t->win, 0, 0, XTS_FG ^ XTS_WINBG, "1 bit xored with fg");
    xts_expect_pixel(t, t->win, 1, 0, XTS_BG ^ XTS_WINBG, "0 bit xored with bg");
}

static void bitmap_to_bitmap(xts_ctx *t)
{
    Pixmap a = xts_bitmap(t, 4, 1, "#.#.");
    Pixmap b = xts_pixmap(t, 4, 1, 1, 0);
    GC g = XCreateGC(t->dpy, b, 0, NULL);
    XSetForeground(t->dpy, g, 0);
    XSetBackground(t->dpy, g, 1);
    XCopyPlane(t->dpy, a, b, g, 0, 0, 4, 1, 0, 0, 1);
    xts_img *got = xts_read(t, b, 0, 0, 4, 1);
    for (int x = 0; x < 4; x++)
        xts_check(t, xts_px(got, x, 0) == (uint32_t)(x % 2), "bit %d is %u: fg 0 / bg 1 not applied", x, xts_px(got, x, 0));
}

static void clipped(xts_ctx *t)
{
    Pixmap b = xts_bitmap(t, 4, 4, "################");
    XRectangle r = {1, 1, 2, 2};
    XSetClipRectangles(t->dpy, t->gc, 0, 0, &r, 1, Unsorted);
    XCopyPlane(t->dpy, b, t->win, t->gc, 0, 0, 4, 4, 0, 0, 1);
    xts_img *e = xts_img_new(4, 4, XTS_WINBG);
    xts_img_rect(e, 1, 1, 2, 2, XTS_FG);
    xts_expect_region(t, t->win, 0, 0, e, "clipped XCopyPlane");
}

static void from_window(xts_ctx *t)
{
    xts_fill(t, t->win, 0, 0, 10, 10, 0x000100);
    xts_fill(t, t->win, 5, 0, 5, 10, 0x000000);
    XCopyPlane(t->dpy, t->win, t->win, t->gc, 0, 0, 10, 10, 50, 50, 0x100);
    xts_img *e = xts_img_new(10, 10, XTS_FG);
    xts_img_rect(e, 5, 0, 5, 10, XTS_BG);
    xts_expect_region(t, t->win, 50, 50, e, "plane 8 of a window region");
}

static const xts_assertion tests[] = {
    {1, "XCopyPlane from a bitmap draws 1 bits in the foreground and 0 bits in the background", bitmap, 0},
    {2, "XCopyPlane of plane 0x1 of a deep pixmap uses that plane's bits", plane_of_deep, 0},
    {3, "XCopyPlane of plane 0x800 of a deep pixmap uses that plane's bits", plane_of_deep, 11},
    {4, "XCopyPlane of plane 0x800000 of a deep pixmap uses that plane's bits", plane_of_deep, 23},
    {5, "A plane argument without exactly one bit set gives BadValue", bad_plane, 0},
    {6, "The stencilled foreground/background are combined by the GC function", function, 0},
    {7, "XCopyPlane between bitmaps with foreground 0 and background 1 inverts", bitmap_to_bitmap, 0},
    {8, "XCopyPlane is clipped by the GC clip rectangles", clipped, 0},
    {9, "XCopyPlane from a window region uses the chosen plane of its pixels", from_window, 0},
};

XTS_SCRIPT("XCopyPlane", "copy", tests)

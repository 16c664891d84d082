/* XAllocColor: AllocColor (X11 protocol §AllocColor: a read-only entry
 * with the closest RGB the hardware supports; the value actually used is
 * returned). */
#include "xts.h"

static void exact(xts_ctx *t)
{
    Colormap c = DefaultColormap(t->dpy, t->scr);
    XColor col = {.red = xts_hw16(0xa1), .green = xts_hw16(0xb2), .blue = xts_hw16(0xc3)};
    xts_check(t, XAllocColor(t->dpy, c, &col), "XAllocColor failed");
    xts_check(t, col.pixel == 0xa1b2c3, "pixel 0x%lx, want 0xa1b2c3", col.pixel);
    xts_check(t, col.red == xts_hw16(0xa1) && col.green == xts_hw16(0xb2) && col.blue == xts_hw16(0xc3),
              "returned %04x %04x %04x", col.red, col.green, col.blue);
}

static void matches_query(xts_ctx *t)
{
    Colormap c = DefaultColormap(t->dpy, t->scr);
    XColor col = {.red = 0x1234, .green = 0x8001, .blue = 0xfedc};
    xts_check(t, XAllocColor(t->dpy, c, &col), "XAllocColor failed");
    XColor q = {.pixel = col.pixel};
    XQueryColor(t->dpy, c, &q);
    xts_check(t, q.red == col.red && q.green == col.green && q.blue == col.blue,
              "XAllocColor returned %04x %04x %04x but the entry holds %04x %04x %04x", col.red, col.green, col.blue,
              q.red, q.green, q.blue);
}

static void black_white(xts_ctx *t)
{
    Colormap c = DefaultColormap(t->dpy, t->scr);
    XColor b = {.red = 0, .green = 0, .blue = 0}, w = {.red = 65535, .green = 65535, .blue = 65535};
    xts_check(t, XAllocColor(t->dpy, c, &b) && XAllocColor(t->dpy, c, &w), "XAllocColor failed");
    xts_check(t, b.pixel == BlackPixel(t->dpy, t->scr) && w.pixel == WhitePixel(t->dpy, t->scr),
              "black 0x%lx white 0x%lx, want BlackPixel 0x%lx WhitePixel 0x%lx", b.pixel, w.pixel,
              BlackPixel(t->dpy, t->scr), WhitePixel(t->dpy, t->scr));
}

static void readonly_direct(xts_ctx *t)
{
    Colormap c = xts_colormap(t, DirectColor, AllocNone);
    XColor col = {.red = xts_hw16(0x40), .green = xts_hw16(0x50), .blue = xts_hw16(0x60)};
    xts_check(t, XAllocColor(t->dpy, c, &col), "XAllocColor failed on DirectColor");
    col.flags = DoRed;
    col.red = 0;
    xts_expect_error_begin(t);
    XStoreColor(t->dpy, c, &col);
    int e = xts_expect_error_end(t);
    xts_check(t, e == BadAccess, "storing into an XAllocColor entry gave error %d, want BadAccess", e);
}

static void direct_value(xts_ctx *t)
{
    Colormap c = xts_colormap(t, DirectColor, AllocNone);
    XColor col = {.red = xts_hw16(0x40), .green = xts_hw16(0x50), .blue = xts_hw16(0x60)};
    xts_check(t, XAllocColor(t->dpy, c, &col), "XAllocColor failed on DirectColor");
    XColor q = {.pixel = col.pixel};
    XQueryColor(t->dpy, c, &q);
    xts_check(t, q.red == xts_hw16(0x40) && q.green == xts_hw16(0x50) && q.blue == xts_hw16(0x60),
              "the allocated DirectColor entry holds %04x %04x %04x", q.red, q.green, q.blue);
}

static void same_pixel(xts_ctx *t)
{
    Colormap c = DefaultColormap(t->dpy, t->scr);
    XColor a = {.red = 0x7000, .green = 0x7100, .blue = 0x7200}, b = a;
    xts_check(t, XAllocColor(t->dpy, c, &a) && XAllocColor(t->dpy, c, &b), "XAllocColor failed");
    xts_check(t, a.pixel == b.pixel, "the same RGB on a TrueColor map gave pixels 0x%lx and 0x%lx", a.pixel, b.pixel);
}

static void bad_cmap(xts_ctx *t)
{
    XColor col = {.red = 1};
    xts_expect_error_begin(t);
    Status s = XAllocColor(t->dpy, (Colormap)t->win, &col);
    int e = xts_expect_error_end(t);
    xts_check(t, s == 0 && e == BadColor, "XAllocColor on a window id: status %d error %d, want 0 and BadColor", s, e);
}

static const xts_assertion tests[] = {
    {1, "On a 24-bit TrueColor map an exactly representable RGB gives the pixel built from the visual's masks and is returned unchanged", exact, 0},
    {2, "The RGB returned by XAllocColor is the value XQueryColor reports for the pixel", matches_query, 0},
    {3, "Black and white allocate BlackPixel and WhitePixel of the default colormap", black_white, 0},
    {4, "An entry allocated by XAllocColor is read-only: XStoreColor into it gives BadAccess", readonly_direct, 0},
    {5, "On a DirectColor map the allocated entry holds the representable RGB asked for", direct_value, 0},
    {6, "On a TrueColor map the same RGB always gives the same pixel", same_pixel, 0},
    {7, "XAllocColor on an id that is not a colormap returns 0 and gives BadColor", bad_cmap, 0},
};

XTS_SCRIPT("XAllocColor", "colormap", tests)

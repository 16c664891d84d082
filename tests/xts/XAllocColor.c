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

/* 8-bit: XAllocColor's answer is the cell's colour; a static class's cell
 * is read-only and shared; a dynamic class shares a read-only cell for
 * the same colour. */
static void cell8(xts_ctx *t)
{
    Colormap c = XCreateColormap(t->dpy, t->root, xts_visual8(t, t->param), AllocNone);
    XColor a = {.red = 0x1234, .green = 0x8765, .blue = 0xfedc}, b = a, q;
    xts_check(t, XAllocColor(t->dpy, c, &a), "XAllocColor failed");
    xts_check(t, XAllocColor(t->dpy, c, &b), "the second XAllocColor failed");
    xts_check(t, a.pixel == b.pixel, "the same colour gave pixels %lu and %lu", a.pixel, b.pixel);
    xts_check(t, a.pixel < 256, "pixel %lu past the 8-bit map", a.pixel);
    q.pixel = a.pixel;
    XQueryColor(t->dpy, c, &q);
    xts_check(t, q.red == a.red && q.green == a.green && q.blue == a.blue,
              "XQueryColor gives (%04x,%04x,%04x), XAllocColor said (%04x,%04x,%04x)", q.red, q.green, q.blue, a.red,
              a.green, a.blue);
    if (t->param == StaticGray || t->param == GrayScale)
        xts_check(t, q.red == q.green && q.green == q.blue, "a gray map gave (%04x,%04x,%04x)", q.red, q.green,
                  q.blue);
    XColor s = q;
    s.flags = DoRed;
    s.red ^= 0xff00;
    xts_expect_error_begin(t);
    XStoreColor(t->dpy, c, &s);
    int e = xts_expect_error_end(t);
    xts_check(t, e == BadAccess, "storing into the allocated cell gave error %d, want BadAccess", e);
}

static const xts_assertion tests[] = {
    {1, "On a 24-bit TrueColor map an exactly representable RGB gives the pixel built from the visual's masks and is returned unchanged", exact, 0},
    {2, "The RGB returned by XAllocColor is the value XQueryColor reports for the pixel", matches_query, 0},
    {3, "Black and white allocate BlackPixel and WhitePixel of the default colormap", black_white, 0},
    {4, "An entry allocated by XAllocColor is read-only: XStoreColor into it gives BadAccess", readonly_direct, 0},
    {5, "On a DirectColor map the allocated entry holds the representable RGB asked for", direct_value, 0},
    {6, "On a TrueColor map the same RGB always gives the same pixel", same_pixel, 0},
    {7, "XAllocColor on an id that is not a colormap returns 0 and gives BadColor", bad_cmap, 0},
    {8, "On an 8-bit PseudoColor map XAllocColor gives a shared read-only cell holding the colour it returns", cell8, PseudoColor, XTS_ANY_DEPTH},
    {9, "On an 8-bit GrayScale map XAllocColor gives a shared read-only gray cell holding the colour it returns", cell8, GrayScale, XTS_ANY_DEPTH},
    {10, "On an 8-bit StaticColor map XAllocColor gives a shared read-only cell holding the colour it returns", cell8, StaticColor, XTS_ANY_DEPTH},
    {11, "On an 8-bit StaticGray map XAllocColor gives a shared read-only gray cell holding the colour it returns", cell8, StaticGray, XTS_ANY_DEPTH},
};

XTS_SCRIPT("XAllocColor", "colormap", tests)

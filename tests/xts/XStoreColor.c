/* XStoreColor: StoreColors with one entry (X11 protocol §StoreColors:
 * do-red/green/blue select the components changed; unallocated or
 * read-only entries give Access; an invalid pixel gives Value). */
#include "xts.h"

static Colormap writable(xts_ctx *t, unsigned long *pix)
{
    Colormap c = xts_colormap(t, DirectColor, AllocNone);
    xts_check(t, XAllocColorCells(t->dpy, c, False, NULL, 0, pix, 1), "XAllocColorCells failed");
    return c;
}

static void stored(xts_ctx *t)
{
    unsigned long p;
    Colormap c = writable(t, &p);
    XColor col = {.pixel = p, .red = xts_hw16(0xde), .green = xts_hw16(0xad), .blue = xts_hw16(0x42),
                  .flags = DoRed | DoGreen | DoBlue};
    XStoreColor(t->dpy, c, &col);
    XColor q = {.pixel = p};
    XQueryColor(t->dpy, c, &q);
    xts_check(t, q.red == xts_hw16(0xde) && q.green == xts_hw16(0xad) && q.blue == xts_hw16(0x42),
              "reads back %04x %04x %04x", q.red, q.green, q.blue);
}

static void flags(xts_ctx *t)
{
    unsigned long p;
    Colormap c = writable(t, &p);
    XColor col = {.pixel = p, .red = xts_hw16(1), .green = xts_hw16(2), .blue = xts_hw16(3), .flags = DoRed | DoGreen | DoBlue};
    XStoreColor(t->dpy, c, &col);
    col = (XColor){.pixel = p, .red = xts_hw16(0x90), .green = xts_hw16(0x91), .blue = xts_hw16(0x92), .flags = (char)t->param};
    XStoreColor(t->dpy, c, &col);
    XColor q = {.pixel = p};
    XQueryColor(t->dpy, c, &q);
    unsigned short r = t->param & DoRed ? xts_hw16(0x90) : xts_hw16(1);
    unsigned short g = t->param & DoGreen ? xts_hw16(0x91) : xts_hw16(2);
    unsigned short b = t->param & DoBlue ? xts_hw16(0x92) : xts_hw16(3);
    xts_check(t, q.red == r && q.green == g && q.blue == b, "reads back %04x %04x %04x, want %04x %04x %04x", q.red,
              q.green, q.blue, r, g, b);
}

static void readonly(xts_ctx *t)
{
    XColor col = {.pixel = 0x010203, .red = 5, .flags = DoRed};
    xts_expect_error_begin(t);
    XStoreColor(t->dpy, DefaultColormap(t->dpy, t->scr), &col);
    int e = xts_expect_error_end(t);
    xts_check(t, e == BadAccess, "storing into the TrueColor default map gave error %d, want BadAccess", e);
}

static void bad_pixel(xts_ctx *t)
{
    unsigned long p;
    Colormap c = writable(t, &p);
    XColor col = {.pixel = 0x1000000, .red = 5, .flags = DoRed};
    xts_expect_error_begin(t);
    XStoreColor(t->dpy, c, &col);
    int e = xts_expect_error_end(t);
    xts_check(t, e == BadValue, "pixel 0x1000000 gave error %d, want BadValue", e);
}

static const xts_assertion tests[] = {
    {1, "The RGB stored into a writable entry is read back by XQueryColor", stored, 0},
    {2, "With flags DoRed only the red component changes", flags, DoRed},
    {3, "With flags DoGreen|DoBlue red is unchanged", flags, DoGreen | DoBlue},
    {4, "With flags 0 no component changes", flags, 0},
    {5, "Storing into an entry of a static (TrueColor) map gives BadAccess", readonly, 0},
    {6, "A pixel outside the colormap gives BadValue", bad_pixel, 0},
};

XTS_SCRIPT("XStoreColor", "colormap", tests)

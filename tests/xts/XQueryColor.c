/* XQueryColor: QueryColors with one pixel (X11 protocol §QueryColors:
 * hardware values scaled so that full intensity is 65535). */
#include "xts.h"

static void truecolor(xts_ctx *t)
{
    XColor q = {.pixel = (unsigned long)t->param};
    XQueryColor(t->dpy, DefaultColormap(t->dpy, t->scr), &q);
    unsigned r = (unsigned)t->param >> 16 & 0xff, g = (unsigned)t->param >> 8 & 0xff, b = (unsigned)t->param & 0xff;
    xts_check(t, q.red == xts_hw16(r) && q.green == xts_hw16(g) && q.blue == xts_hw16(b),
              "pixel 0x%06x reads %04x %04x %04x, want %04x %04x %04x", t->param, q.red, q.green, q.blue, xts_hw16(r),
              xts_hw16(g), xts_hw16(b));
}

static void bad_pixel(xts_ctx *t)
{
    XColor q = {.pixel = 0x1000000};
    xts_expect_error_begin(t);
    XQueryColor(t->dpy, DefaultColormap(t->dpy, t->scr), &q);
    int e = xts_expect_error_end(t);
    xts_check(t, e == BadValue, "pixel 0x1000000 gave error %d, want BadValue", e);
}

static void bad_cmap(xts_ctx *t)
{
    XColor q = {.pixel = 0};
    xts_expect_error_begin(t);
    XQueryColor(t->dpy, (Colormap)t->win, &q);
    int e = xts_expect_error_end(t);
    xts_check(t, e == BadColor, "a window id as colormap gave error %d, want BadColor", e);
}

static void flags_set(xts_ctx *t)
{
    XColor q = {.pixel = 0x102030, .flags = 0};
    XQueryColor(t->dpy, DefaultColormap(t->dpy, t->scr), &q);
    xts_check(t, (q.flags & (DoRed | DoGreen | DoBlue)) == (DoRed | DoGreen | DoBlue), "flags 0x%x after XQueryColor", q.flags);
}

static const xts_assertion tests[] = {
    {1, "TrueColor pixel 0x123456 reads back 0x1212, 0x3434, 0x5656", truecolor, 0x123456},
    {2, "TrueColor pixel 0 reads back black", truecolor, 0},
    {3, "TrueColor pixel 0xffffff reads back 65535 in every component", truecolor, 0xffffff},
    {4, "A pixel outside the colormap gives BadValue", bad_pixel, 0},
    {5, "An id that is not a colormap gives BadColor", bad_cmap, 0},
    {6, "XQueryColor sets DoRed, DoGreen and DoBlue in flags", flags_set, 0},
};

XTS_SCRIPT("XQueryColor", "colormap", tests)

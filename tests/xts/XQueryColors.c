/* XQueryColors: QueryColors with several pixels, answered in order (X11
 * protocol §QueryColors). */
#include "xts.h"

static void order(xts_ctx *t)
{
    static const unsigned long p[5] = {0xff0000, 0x00ff00, 0x0000ff, 0x808080, 0x010203};
    XColor q[5];
    for (int i = 0; i < 5; i++)
        q[i] = (XColor){.pixel = p[i]};
    XQueryColors(t->dpy, DefaultColormap(t->dpy, t->scr), q, 5);
    for (int i = 0; i < 5; i++)
        xts_check(t, q[i].pixel == p[i] && q[i].red == xts_hw16(p[i] >> 16 & 0xff) &&
                         q[i].green == xts_hw16(p[i] >> 8 & 0xff) && q[i].blue == xts_hw16(p[i] & 0xff),
                  "entry %d (pixel 0x%06lx) reads %04x %04x %04x", i, p[i], q[i].red, q[i].green, q[i].blue);
}

static void many(xts_ctx *t)
{
    enum { N = 1000 };
    static XColor q[N];
    for (int i = 0; i < N; i++)
        q[i] = (XColor){.pixel = (unsigned long)i * 16411 % 0x1000000};
    XQueryColors(t->dpy, DefaultColormap(t->dpy, t->scr), q, N);
    for (int i = 0; i < N; i++)
        xts_check(t, q[i].red == xts_hw16(q[i].pixel >> 16 & 0xff) && q[i].blue == xts_hw16(q[i].pixel & 0xff),
                  "entry %d wrong", i);
}

static void direct(xts_ctx *t)
{
    Colormap c = xts_colormap(t, DirectColor, AllocAll);
    XColor s[2] = {{.pixel = 0x0a0a0a, .red = xts_hw16(1), .green = xts_hw16(2), .blue = xts_hw16(3), .flags = DoRed | DoGreen | DoBlue},
                   {.pixel = 0x0b0b0b, .red = xts_hw16(4), .green = xts_hw16(5), .blue = xts_hw16(6), .flags = DoRed | DoGreen | DoBlue}};
    XStoreColors(t->dpy, c, s, 2);
    XColor q[2] = {{.pixel = 0x0b0b0b}, {.pixel = 0x0a0a0a}};
    XQueryColors(t->dpy, c, q, 2);
    xts_check(t, q[0].red == xts_hw16(4) && q[1].red == xts_hw16(1) && q[0].blue == xts_hw16(6) && q[1].blue == xts_hw16(3),
              "DirectColor entries answered out of order or wrong");
}

static void bad_one(xts_ctx *t)
{
    XColor q[3] = {{.pixel = 0}, {.pixel = 0x2000000}, {.pixel = 5}};
    xts_expect_error_begin(t);
    XQueryColors(t->dpy, DefaultColormap(t->dpy, t->scr), q, 3);
    int e = xts_expect_error_end(t);
    xts_check(t, e == BadValue, "a list with an invalid pixel gave error %d, want BadValue", e);
}

static const xts_assertion tests[] = {
    {1, "XQueryColors answers every pixel of the list in order", order, 0},
    {2, "XQueryColors answers 1000 pixels", many, 0},
    {3, "XQueryColors on a DirectColor map returns the stored entries in the order asked", direct, 0},
    {4, "A list containing an invalid pixel gives BadValue", bad_one, 0},
};

XTS_SCRIPT("XQueryColors", "colormap", tests)

/* XStoreColors: StoreColors with several entries (X11 protocol
 * §StoreColors). */
#include "xts.h"

#include <stdlib.h>

static void several(xts_ctx *t)
{
    Colormap c = xts_colormap(t, DirectColor, AllocNone);
    unsigned long pix[8];
    xts_check(t, XAllocColorCells(t->dpy, c, False, NULL, 0, pix, 8), "XAllocColorCells failed");
    XColor col[8];
    for (int i = 0; i < 8; i++)
        col[i] = (XColor){.pixel = pix[i], .red = xts_hw16((unsigned)(i * 30)), .green = xts_hw16((unsigned)(255 - i)),
                          .blue = xts_hw16((unsigned)(i * i)), .flags = DoRed | DoGreen | DoBlue};
    XStoreColors(t->dpy, c, col, 8);
    for (int i = 0; i < 8; i++) {
        XColor q = {.pixel = pix[i]};
        XQueryColor(t->dpy, c, &q);
        xts_check(t, q.red == col[i].red && q.green == col[i].green && q.blue == col[i].blue, "entry %d reads back wrong", i);
    }
}

static void mixed_flags(xts_ctx *t)
{
    Colormap c = xts_colormap(t, DirectColor, AllocAll);
    XColor a[2] = {{.pixel = 0x010101, .red = xts_hw16(7), .green = xts_hw16(7), .blue = xts_hw16(7), .flags = DoRed | DoGreen | DoBlue},
                   {.pixel = 0x020202, .red = xts_hw16(7), .green = xts_hw16(7), .blue = xts_hw16(7), .flags = DoRed | DoGreen | DoBlue}};
    XStoreColors(t->dpy, c, a, 2);
    XColor b[2] = {{.pixel = 0x010101, .red = xts_hw16(99), .flags = DoRed},
                   {.pixel = 0x020202, .blue = xts_hw16(98), .flags = DoBlue}};
    XStoreColors(t->dpy, c, b, 2);
    XColor q[2] = {{.pixel = 0x010101}, {.pixel = 0x020202}};
    XQueryColors(t->dpy, c, q, 2);
    xts_check(t, q[0].red == xts_hw16(99) && q[0].green == xts_hw16(7) && q[0].blue == xts_hw16(7), "entry 1 wrong");
    xts_check(t, q[1].red == xts_hw16(7) && q[1].green == xts_hw16(7) && q[1].blue == xts_hw16(98), "entry 2 wrong");
}

static void none(xts_ctx *t)
{
    Colormap c = xts_colormap(t, DirectColor, AllocAll);
    XColor a = {.pixel = 0x030303, .red = xts_hw16(5), .green = xts_hw16(6), .blue = xts_hw16(7), .flags = DoRed | DoGreen | DoBlue};
    XStoreColor(t->dpy, c, &a);
    XStoreColors(t->dpy, c, &a, 0);
    XColor q = {.pixel = 0x030303};
    XQueryColor(t->dpy, c, &q);
    xts_check(t, q.red == xts_hw16(5), "an empty XStoreColors changed an entry");
}

static void all_entries(xts_ctx *t)
{
    Visual *v = xts_visual(t, DirectColor);
    Colormap c = xts_colormap(t, DirectColor, AllocAll);
    int n = v->map_entries;
    XColor *col = calloc((size_t)n, sizeof *col);
    for (int i = 0; i < n; i++)
        col[i] = (XColor){.pixel = (unsigned long)i * 0x010101, .red = xts_hw16((unsigned)(255 - i) & 0xff),
                          .green = xts_hw16((unsigned)i & 0xff), .blue = xts_hw16((unsigned)(i * 7) & 0xff),
                          .flags = DoRed | DoGreen | DoBlue};
    XStoreColors(t->dpy, c, col, n);
    XColor q[3] = {{.pixel = 0}, {.pixel = 0x808080}, {.pixel = 0xffffff}};
    XQueryColors(t->dpy, c, q, 3);
    for (int k = 0; k < 3; k++) {
        unsigned i = (unsigned)(q[k].pixel & 0xff);
        xts_check(t, q[k].red == xts_hw16((255 - i) & 0xff) && q[k].green == xts_hw16(i) && q[k].blue == xts_hw16((i * 7) & 0xff),
                  "entry %u reads back %04x %04x %04x", i, q[k].red, q[k].green, q[k].blue);
    }
}

/* 8-bit: stored entries read back at the visual's 8 bits per channel
 * (a GrayScale map is given equal components, as the protocol advises). */
static void stored8(xts_ctx *t)
{
    Colormap c = XCreateColormap(t->dpy, t->root, xts_visual8(t, t->param), AllocAll);
    XColor in[4], out[4];
    for (int i = 0; i < 4; i++) {
        unsigned v = (unsigned)(0x13 + 0x3d * i);
        in[i].pixel = (unsigned long)(i * 85);
        in[i].red = xts_hw16(v);
        in[i].green = xts_hw16(t->param == GrayScale ? v : v ^ 0xff);
        in[i].blue = xts_hw16(t->param == GrayScale ? v : (v * 3) & 0xff);
        in[i].flags = DoRed | DoGreen | DoBlue;
        out[i].pixel = in[i].pixel;
    }
    XStoreColors(t->dpy, c, in, 4);
    XQueryColors(t->dpy, c, out, 4);
    xts_sync(t);
    for (int i = 0; i < 4; i++)
        xts_check(t, out[i].red == in[i].red && out[i].green == in[i].green && out[i].blue == in[i].blue,
                  "pixel %lu reads (%04x,%04x,%04x), stored (%04x,%04x,%04x)", in[i].pixel, out[i].red,
                  out[i].green, out[i].blue, in[i].red, in[i].green, in[i].blue);
}

static void static_access8(xts_ctx *t)
{
    Colormap c = XCreateColormap(t->dpy, t->root, xts_visual8(t, t->param), AllocNone);
    XColor x = {.pixel = 5, .red = 1, .green = 2, .blue = 3, .flags = DoRed | DoGreen | DoBlue};
    xts_expect_error_begin(t);
    XStoreColors(t->dpy, c, &x, 1);
    int e = xts_expect_error_end(t);
    xts_check(t, e == BadAccess, "error %d, want BadAccess (%d)", e, BadAccess);
}

static const xts_assertion tests[] = {
    {1, "Each of several stored entries reads back its RGB", several, 0},
    {2, "Each entry's own flags select the components changed", mixed_flags, 0},
    {3, "XStoreColors with ncolors 0 changes nothing", none, 0},
    {4, "Storing every entry of an AllocAll DirectColor map in one call sets each", all_entries, 0},
    {5, "XStoreColors into an 8-bit PseudoColor map (AllocAll): XQueryColors returns the stored values at 8 bits a channel", stored8, PseudoColor, XTS_ANY_DEPTH},
    {6, "XStoreColors into an 8-bit GrayScale map (AllocAll) with equal components: XQueryColors returns them", stored8, GrayScale, XTS_ANY_DEPTH},
    {7, "XStoreColors into an 8-bit StaticGray map is an Access error", static_access8, StaticGray, XTS_ANY_DEPTH},
    {8, "XStoreColors into an 8-bit StaticColor map is an Access error", static_access8, StaticColor, XTS_ANY_DEPTH},
};

XTS_SCRIPT("XStoreColors", "colormap", tests)

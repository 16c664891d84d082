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

static const xts_assertion tests[] = {
    {1, "Each of several stored entries reads back its RGB", several, 0},
    {2, "Each entry's own flags select the components changed", mixed_flags, 0},
    {3, "XStoreColors with ncolors 0 changes nothing", none, 0},
    {4, "Storing every entry of an AllocAll DirectColor map in one call sets each", all_entries, 0},
};

XTS_SCRIPT("XStoreColors", "colormap", tests)

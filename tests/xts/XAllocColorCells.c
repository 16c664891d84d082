/* XAllocColorCells: AllocColorCells on a DirectColor map (X11 protocol
 * §AllocColorCells: for DirectColor each mask has exactly three bits set,
 * one in each subfield; no mask has bits in common with another mask or
 * with the pixels; with contiguous the ORed masks form one contiguous set
 * of bits within each subfield). */
#include "xts.h"

#include <stdlib.h>

static int bits(unsigned long v)
{
    int n = 0;
    for (; v; v &= v - 1)
        n++;
    return n;
}

static bool contiguous(unsigned long v)
{
    if (!v)
        return true;
    while (!(v & 1))
        v >>= 1;
    return (v & (v + 1)) == 0;
}

static void pixels_writable(xts_ctx *t)
{
    Colormap c = xts_colormap(t, DirectColor, AllocNone);
    unsigned long pix[4];
    xts_check(t, XAllocColorCells(t->dpy, c, False, NULL, 0, pix, 4), "XAllocColorCells(4 colours) failed");
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < i; j++)
            xts_check(t, pix[i] != pix[j], "pixels %d and %d are both 0x%lx", i, j, pix[i]);
    for (int i = 0; i < 4; i++) {
        XColor col = {.pixel = pix[i], .red = xts_hw16((unsigned)(10 * i)), .green = xts_hw16(200),
                      .blue = xts_hw16((unsigned)(255 - i)), .flags = DoRed | DoGreen | DoBlue};
        XStoreColor(t->dpy, c, &col);
    }
    xts_sync(t);
    for (int i = 0; i < 4; i++) {
        XColor q = {.pixel = pix[i]};
        XQueryColor(t->dpy, c, &q);
        xts_check(t, q.red == xts_hw16((unsigned)(10 * i)) && q.green == xts_hw16(200) &&
                         q.blue == xts_hw16((unsigned)(255 - i)),
                  "cell 0x%lx reads back %04x %04x %04x", pix[i], q.red, q.green, q.blue);
    }
}

static void masks(xts_ctx *t)
{
    Visual *v = xts_visual(t, DirectColor);
    Colormap c = xts_colormap(t, DirectColor, AllocNone);
    unsigned long pm[2], pix[2];
    xts_check(t, XAllocColorCells(t->dpy, c, t->param, pm, 2, pix, 2), "XAllocColorCells(2 colours, 2 planes) failed");
    unsigned long all = pm[0] | pm[1];
    for (int i = 0; i < 2; i++) {
        xts_check(t, bits(pm[i]) == 3 && bits(pm[i] & v->red_mask) == 1 && bits(pm[i] & v->green_mask) == 1 &&
                         bits(pm[i] & v->blue_mask) == 1,
                  "mask %d 0x%lx does not have one bit in each of red, green and blue", i, pm[i]);
        xts_check(t, (pix[i] & all) == 0, "pixel 0x%lx shares bits with the masks 0x%lx", pix[i], all);
    }
    xts_check(t, (pm[0] & pm[1]) == 0, "masks 0x%lx and 0x%lx share bits", pm[0], pm[1]);
    if (t->param)
        xts_check(t, contiguous(all & v->red_mask) && contiguous(all & v->green_mask) && contiguous(all & v->blue_mask),
                  "contiguous masks 0x%lx are not contiguous within each subfield", all);
}

static void too_many(xts_ctx *t)
{
    Colormap c = xts_colormap(t, DirectColor, AllocNone);
    Visual *v = xts_visual(t, DirectColor);
    unsigned n = (unsigned)v->map_entries + 1;
    unsigned long *pix = calloc(n, sizeof *pix);
    xts_expect_error_begin(t);
    Status s = XAllocColorCells(t->dpy, c, False, NULL, 0, pix, n);
    xts_expect_error_end(t);
    xts_check(t, s == 0, "allocating %u cells of a %d-entry map succeeded", n, v->map_entries);
}

static void free_realloc(xts_ctx *t)
{
    Colormap c = xts_colormap(t, DirectColor, AllocNone);
    Visual *v = xts_visual(t, DirectColor);
    unsigned n = (unsigned)v->map_entries;
    unsigned long *pix = calloc(n, sizeof *pix);
    xts_check(t, XAllocColorCells(t->dpy, c, False, NULL, 0, pix, n), "allocating all %u cells failed", n);
    XFreeColors(t->dpy, c, pix, 1, 0);
    unsigned long again;
    xts_check(t, XAllocColorCells(t->dpy, c, False, NULL, 0, &again, 1), "a freed cell could not be allocated again");
}

static void plane_combos(xts_ctx *t)
{
    Colormap c = xts_colormap(t, DirectColor, AllocNone);
    unsigned long pm[1], pix[1];
    xts_check(t, XAllocColorCells(t->dpy, c, False, pm, 1, pix, 1), "XAllocColorCells(1 colour, 1 plane) failed");
    XColor col = {.pixel = pix[0] | pm[0], .red = xts_hw16(9), .green = xts_hw16(8), .blue = xts_hw16(7),
                  .flags = DoRed | DoGreen | DoBlue};
    XStoreColor(t->dpy, c, &col);
    xts_sync(t);
    XColor q = {.pixel = pix[0] | pm[0]};
    XQueryColor(t->dpy, c, &q);
    xts_check(t, q.red == xts_hw16(9) && q.green == xts_hw16(8) && q.blue == xts_hw16(7),
              "pixel | mask cell reads back %04x %04x %04x", q.red, q.green, q.blue);
}

/* 8-bit: a new map of a dynamic 8-bit class has 256 free cells. */
static void all256(xts_ctx *t)
{
    Colormap c = XCreateColormap(t->dpy, t->root, xts_visual8(t, t->param), AllocNone);
    unsigned long px[257];
    xts_check(t, XAllocColorCells(t->dpy, c, False, NULL, 0, px, 256), "256 cells were not allocated");
    bool seen[256] = {false};
    for (int i = 0; i < 256; i++) {
        xts_check(t, px[i] < 256 && !seen[px[i]], "cell %d is pixel %lu (repeated or past 255)", i, px[i]);
        seen[px[i]] = true;
    }
    xts_check(t, !XAllocColorCells(t->dpy, c, False, NULL, 0, px + 256, 1), "a 257th cell was allocated");
}

static const xts_assertion tests[] = {
    {1, "XAllocColorCells returns distinct writable pixels whose stored colours read back", pixels_writable, 0},
    {2, "For DirectColor each plane mask has exactly one bit in each of red, green and blue, disjoint from the other masks and the pixels", masks, False},
    {3, "With contiguous True the ORed masks are contiguous within each subfield", masks, True},
    {4, "Allocating more cells than the map has fails (returns 0)", too_many, 0},
    {5, "A cell freed with XFreeColors can be allocated again", free_realloc, 0},
    {6, "The pixel ORed with a returned plane mask is also a writable cell", plane_combos, 0},
    {7, "A new 8-bit PseudoColor colormap (AllocNone) has 256 free cells: XAllocColorCells gets 256 distinct ones, a 257th fails", all256, PseudoColor, XTS_ANY_DEPTH},
    {8, "A new 8-bit GrayScale colormap (AllocNone) has 256 free cells: XAllocColorCells gets 256 distinct ones, a 257th fails", all256, GrayScale, XTS_ANY_DEPTH},
};

XTS_SCRIPT("XAllocColorCells", "colormap", tests)

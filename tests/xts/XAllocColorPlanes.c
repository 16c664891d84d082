/* XAllocColorPlanes: AllocColorPlanes on a DirectColor map (X11 protocol
 * §AllocColorPlanes: red-mask has nreds bits set, all within the visual's
 * red mask, likewise green and blue; with contiguous the bits of each are
 * contiguous; no mask bit is set in any pixel). */
#include "xts.h"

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

static void counts(xts_ctx *t)
{
    int nr = t->param / 100, ng = t->param / 10 % 10, nb = t->param % 10;
    Visual *v = xts_visual(t, DirectColor);
    Colormap c = xts_colormap(t, DirectColor, AllocNone);
    unsigned long pix[2], rm, gm, bm;
    xts_check(t, XAllocColorPlanes(t->dpy, c, True, pix, 2, nr, ng, nb, &rm, &gm, &bm), "XAllocColorPlanes failed");
    xts_check(t, bits(rm) == nr && bits(gm) == ng && bits(bm) == nb, "masks 0x%lx 0x%lx 0x%lx do not have %d/%d/%d bits",
              rm, gm, bm, nr, ng, nb);
    xts_check(t, (rm & ~v->red_mask) == 0 && (gm & ~v->green_mask) == 0 && (bm & ~v->blue_mask) == 0,
              "masks 0x%lx 0x%lx 0x%lx lie outside the visual's subfields", rm, gm, bm);
    xts_check(t, contiguous(rm) && contiguous(gm) && contiguous(bm), "contiguous masks are not contiguous");
    for (int i = 0; i < 2; i++)
        xts_check(t, (pix[i] & (rm | gm | bm)) == 0, "pixel 0x%lx has mask bits", pix[i]);
}

static void writable(xts_ctx *t)
{
    Colormap c = xts_colormap(t, DirectColor, AllocNone);
    unsigned long pix[1], rm, gm, bm;
    xts_check(t, XAllocColorPlanes(t->dpy, c, False, pix, 1, 1, 1, 1, &rm, &gm, &bm), "XAllocColorPlanes failed");
    XColor col = {.pixel = pix[0] | rm | bm, .red = xts_hw16(0x11), .green = xts_hw16(0x22), .blue = xts_hw16(0x33),
                  .flags = DoRed | DoGreen | DoBlue};
    XStoreColor(t->dpy, c, &col);
    xts_sync(t);
    XColor q = {.pixel = pix[0] | rm | bm};
    XQueryColor(t->dpy, c, &q);
    xts_check(t, q.red == xts_hw16(0x11) && q.green == xts_hw16(0x22) && q.blue == xts_hw16(0x33),
              "pixel|rmask|bmask reads back %04x %04x %04x", q.red, q.green, q.blue);
}

static void zero_planes(xts_ctx *t)
{
    Colormap c = xts_colormap(t, DirectColor, AllocNone);
    unsigned long pix[3], rm, gm, bm;
    xts_check(t, XAllocColorPlanes(t->dpy, c, False, pix, 3, 0, 0, 0, &rm, &gm, &bm), "XAllocColorPlanes(3,0,0,0) failed");
    xts_check(t, rm == 0 && gm == 0 && bm == 0, "zero planes gave masks 0x%lx 0x%lx 0x%lx", rm, gm, bm);
    xts_check(t, pix[0] != pix[1] && pix[1] != pix[2] && pix[0] != pix[2], "pixels not distinct");
}

static const xts_assertion tests[] = {
    {1, "XAllocColorPlanes(1,1,1) returns one-bit masks within the red, green and blue subfields, disjoint from the pixels", counts, 111},
    {2, "XAllocColorPlanes(2,1,3) returns masks of 2, 1 and 3 contiguous bits within the subfields", counts, 213},
    {3, "XAllocColorPlanes(0,2,0) returns a zero red and blue mask and a 2-bit green mask", counts, 20},
    {4, "The pixel ORed with any subset of the masks is a writable entry", writable, 0},
    {5, "With no planes requested, the masks are zero and the pixels distinct", zero_planes, 0},
};

XTS_SCRIPT("XAllocColorPlanes", "colormap", tests)

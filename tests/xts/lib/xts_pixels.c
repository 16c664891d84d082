/* xts_pixels.c: reading pixels back with XGetImage and comparing them
 * against an expected picture built from the specification's rules.
 * Models xts's "checkarea"/"verifyimage" idea: every check names the
 * pixel, the value expected and the value found.
 */
#include "xts.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

xts_img *xts_img_new(int w, int h, uint32_t fill)
{
    xts_img *im = malloc(sizeof *im);
    im->w = w;
    im->h = h;
    im->px = malloc(sizeof(uint32_t) * (size_t)(w > 0 ? w : 1) *
                    (size_t)(h > 0 ? h : 1));
    for (int i = 0; i < w * h; i++)
        im->px[i] = fill;
    return im;
}

void xts_img_free(xts_img *im)
{
    if (im) {
        free(im->px);
        free(im);
    }
}

void xts_img_set(xts_img *im, int x, int y, uint32_t v)
{
    if (x >= 0 && y >= 0 && x < im->w && y < im->h)
        im->px[y * im->w + x] = v;
}

void xts_img_rect(xts_img *im, int x, int y, int w, int h, uint32_t v)
{
    for (int j = y; j < y + h; j++)
        for (int i = x; i < x + w; i++)
            xts_img_set(im, i, j, v);
}

xts_img *xts_read(xts_ctx *t, Drawable d, int x, int y, int w, int h)
{
    XImage *xi = XGetImage(t->dpy, d, x, y, (unsigned)w, (unsigned)h,
                           AllPlanes, ZPixmap);
    if (!xi)
        xts_fail(t, "XGetImage of %dx%d+%d+%d on 0x%lx returned NULL", w, h,
                 x, y, d);
    unsigned long mask = xi->depth >= 32 ? 0xffffffffUL
                                         : (1UL << xi->depth) - 1;
    xts_img *im = xts_img_new(w, h, 0);
    for (int j = 0; j < h; j++)
        for (int i = 0; i < w; i++)
            im->px[j * w + i] = (uint32_t)(XGetPixel(xi, i, j) & mask);
    XDestroyImage(xi);
    return im;
}

uint32_t xts_pixel(xts_ctx *t, Drawable d, int x, int y)
{
    xts_img *im = xts_read(t, d, x, y, 1, 1);
    uint32_t v = im->px[0];
    xts_img_free(im);
    return v;
}

void xts_expect_img(xts_ctx *t, const xts_img *exp, const xts_img *got,
                    const char *what)
{
    int bad = 0, fx = 0, fy = 0;
    for (int y = 0; y < exp->h; y++)
        for (int x = 0; x < exp->w; x++)
            if (xts_px(exp, x, y) != xts_px(got, x, y)) {
                if (!bad) {
                    fx = x;
                    fy = y;
                }
                bad++;
            }
    if (bad)
        xts_fail(t,
                 "%s: pixel (%d,%d) expected 0x%06x, got 0x%06x "
                 "(%d of %d pixels differ)",
                 what, fx, fy, xts_px(exp, fx, fy), xts_px(got, fx, fy), bad,
                 exp->w * exp->h);
}

void xts_expect_region(xts_ctx *t, Drawable d, int x, int y,
                       const xts_img *exp, const char *what)
{
    xts_img *got = xts_read(t, d, x, y, exp->w, exp->h);
    xts_expect_img(t, exp, got, what);
    xts_img_free(got);
}

void xts_expect_pixel(xts_ctx *t, Drawable d, int x, int y, uint32_t v,
                      const char *what)
{
    uint32_t got = xts_pixel(t, d, x, y);
    if (got != v)
        xts_fail(t, "%s: pixel (%d,%d) expected 0x%06x, got 0x%06x", what, x,
                 y, v, got);
}

int xts_count(const xts_img *im, uint32_t v)
{
    int n = 0;
    for (int i = 0; i < im->w * im->h; i++)
        n += im->px[i] == v;
    return n;
}

uint32_t xts_rop(int f, uint32_t s, uint32_t d)
{
    switch (f) {
    case GXclear: return 0;
    case GXand: return s & d;
    case GXandReverse: return s & ~d;
    case GXcopy: return s;
    case GXandInverted: return ~s & d;
    case GXnoop: return d;
    case GXxor: return s ^ d;
    case GXor: return s | d;
    case GXnor: return ~(s | d);
    case GXequiv: return ~s ^ d;
    case GXinvert: return ~d;
    case GXorReverse: return s | ~d;
    case GXcopyInverted: return ~s;
    case GXorInverted: return ~s | d;
    case GXnand: return ~(s & d);
    case GXset: return ~0u;
    }
    return 0;
}

const char *xts_rop_name(int f)
{
    static const char *const n[16] = {
        "GXclear", "GXand",        "GXandReverse", "GXcopy",
        "GXandInverted", "GXnoop", "GXxor",        "GXor",
        "GXnor",   "GXequiv",      "GXinvert",     "GXorReverse",
        "GXcopyInverted", "GXorInverted", "GXnand", "GXset"};
    return f >= 0 && f < 16 ? n[f] : "?";
}

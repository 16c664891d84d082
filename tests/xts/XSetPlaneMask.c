/* XSetPlaneMask: the GC plane_mask restricts every drawing operation to
 * the planes whose bits are set (X11 protocol §CreateGC). */
#include "xts.h"

#define DST 0x123456u

static void prep(xts_ctx *t) { xts_fill(t, t->win, 0, 0, XTS_W, XTS_H, DST); }

static void xor_low_byte(xts_ctx *t)
{
    prep(t);
    XSetFunction(t->dpy, t->gc, GXxor);
    XSetForeground(t->dpy, t->gc, 0xffffff);
    XSetPlaneMask(t->dpy, t->gc, 0x0000ff);
    XFillRectangle(t->dpy, t->win, t->gc, 0, 0, 50, 50);
    xts_img *e = xts_img_new(XTS_W, XTS_H, DST);
    xts_img_rect(e, 0, 0, 50, 50, DST ^ 0xff);
    xts_expect_win(t, e, "GXxor, plane_mask 0x0000ff");
}

static void copy_masked(xts_ctx *t)
{
    prep(t);
    XSetForeground(t->dpy, t->gc, 0xabcdef);
    XSetPlaneMask(t->dpy, t->gc, (unsigned long)t->param);
    XFillRectangle(t->dpy, t->win, t->gc, 20, 20, 10, 10);
    uint32_t pm = (uint32_t)t->param;
    xts_expect_pixel(t, t->win, 25, 25, (0xabcdef & pm) | (DST & ~pm), "masked copy");
    xts_expect_pixel(t, t->win, 5, 5, DST, "outside the fill");
}

static void zero_mask(xts_ctx *t)
{
    prep(t);
    XSetPlaneMask(t->dpy, t->gc, 0);
    XSetFunction(t->dpy, t->gc, GXset);
    XFillRectangle(t->dpy, t->win, t->gc, 0, 0, XTS_W, XTS_H);
    XDrawLine(t->dpy, t->win, t->gc, 0, 0, 100, 100);
    xts_expect_win(t, xts_img_new(XTS_W, XTS_H, DST), "plane_mask 0");
}

static void copyarea_masked(xts_ctx *t)
{
    prep(t);
    Pixmap s = xts_pixmap(t, 20, 20, t->depth, 0xffffff);
    XSetPlaneMask(t->dpy, t->gc, 0xff0000);
    XCopyArea(t->dpy, s, t->win, t->gc, 0, 0, 20, 20, 10, 10);
    xts_expect_pixel(t, t->win, 15, 15, 0xff3456, "XCopyArea with plane_mask 0xff0000");
}

static void line_masked(xts_ctx *t)
{
    prep(t);
    XSetForeground(t->dpy, t->gc, 0);
    XSetPlaneMask(t->dpy, t->gc, 0x00ff00);
    XDrawLine(t->dpy, t->win, t->gc, 10, 10, 60, 10);
    xts_expect_pixel(t, t->win, 30, 10, 0x120056, "line with plane_mask 0x00ff00");
}

static void putimage_masked(xts_ctx *t)
{
    prep(t);
    XImage *im = XGetImage(t->dpy, t->win, 0, 0, 8, 8, AllPlanes, ZPixmap);
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++)
            XPutPixel(im, x, y, 0xedcba9);
    XSetPlaneMask(t->dpy, t->gc, 0x0f0f0f);
    XPutImage(t->dpy, t->win, t->gc, im, 0, 0, 40, 40, 8, 8);
    XDestroyImage(im);
    xts_expect_pixel(t, t->win, 43, 43, (0xedcba9 & 0x0f0f0f) | (DST & 0xf0f0f0), "XPutImage with plane_mask");
}

static void default_all(xts_ctx *t)
{
    XGCValues v;
    GC g = XCreateGC(t->dpy, t->win, 0, NULL);
    XGetGCValues(t->dpy, g, GCPlaneMask, &v);
    xts_check(t, (v.plane_mask & 0xffffff) == 0xffffff, "default plane_mask is 0x%lx, want all ones", v.plane_mask);
    prep(t);
    XSetForeground(t->dpy, g, 0x010203);
    XFillRectangle(t->dpy, t->win, g, 0, 0, 4, 4);
    xts_expect_pixel(t, t->win, 1, 1, 0x010203, "default GC fill");
}

/* 8-bit: only the planes in the mask change, with copy and with xor; mask
 * bits above the depth are ignored. */
static void planes8(xts_ctx *t)
{
    Window w = xts_window8(t, t->param, 0, 0, 32, 8, 0xa5);
    GC gc = XCreateGC(t->dpy, w, 0, NULL);
    XSetPlaneMask(t->dpy, gc, 0xf0f);
    XSetForeground(t->dpy, gc, 0x3c);
    XFillRectangle(t->dpy, w, gc, 0, 0, 16, 8);
    XSetFunction(t->dpy, gc, GXxor);
    XSetPlaneMask(t->dpy, gc, 0x81);
    XSetForeground(t->dpy, gc, 0xff);
    XFillRectangle(t->dpy, w, gc, 16, 0, 16, 8);
    xts_img *e = xts_img_new(32, 8, 0);
    xts_img_rect(e, 0, 0, 16, 8, (0xa5 & ~0x0fu) | (0x3c & 0x0f));
    xts_img_rect(e, 16, 0, 16, 8, 0xa5 ^ 0x81);
    xts_expect_region(t, w, 0, 0, e, "copy under 0xf0f, xor under 0x81");
    xts_img_free(e);
}

static const xts_assertion tests[] = {
    {1, "GXxor with all-ones foreground and plane_mask 0x0000ff changes only the low byte", xor_low_byte, 0},
    {2, "GXcopy with plane_mask 0xff00ff stores the foreground only in the planes of the mask", copy_masked, 0xff00ff},
    {3, "GXcopy with plane_mask 0x000001 changes only the lowest plane", copy_masked, 0x000001},
    {4, "GXcopy with plane_mask 0x808080 changes only the top plane of each byte", copy_masked, 0x808080},
    {5, "With plane_mask 0 no drawing operation changes any pixel", zero_mask, 0},
    {6, "XCopyArea honours plane_mask", copyarea_masked, 0},
    {7, "Lines honour plane_mask", line_masked, 0},
    {8, "XPutImage honours plane_mask", putimage_masked, 0},
    {9, "A new GC's plane_mask is all ones", default_all, 0},
    {10, "In an 8-bit PseudoColor window only the planes in the plane mask change, bits above the depth ignored", planes8, PseudoColor, XTS_ANY_DEPTH},
    {11, "In an 8-bit StaticGray window only the planes in the plane mask change, bits above the depth ignored", planes8, StaticGray, XTS_ANY_DEPTH},
};

XTS_SCRIPT("XSetPlaneMask", "gc", tests)

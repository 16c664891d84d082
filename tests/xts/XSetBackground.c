/* XSetBackground: where the GC background is used -- odd dashes of
 * LineDoubleDash, 0 bits of FillOpaqueStippled, image-text boxes and the 0
 * bits of XCopyPlane -- and where it is not (X11 protocol §CreateGC). */
#include "xts.h"

#define BGV 0x00ffaau

static void double_dash(xts_ctx *t)
{
    XSetBackground(t->dpy, t->gc, BGV);
    XSetLineAttributes(t->dpy, t->gc, 0, LineDoubleDash, CapButt, JoinMiter);
    char d[2] = {3, 3};
    XSetDashes(t->dpy, t->gc, 0, d, 2);
    XDrawLine(t->dpy, t->win, t->gc, 10, 10, 21, 10);
    xts_img *e = xts_img_new(12, 1, 0);
    for (int i = 0; i < 12; i++)
        xts_img_set(e, i, 0, (i / 3) % 2 ? BGV : XTS_FG);
    xts_expect_region(t, t->win, 10, 10, e, "LineDoubleDash odd dashes in background");
}

static void opaque_stipple(xts_ctx *t)
{
    Pixmap s = xts_bitmap(t, 2, 2, "#..#");
    XSetStipple(t->dpy, t->gc, s);
    XSetFillStyle(t->dpy, t->gc, FillOpaqueStippled);
    XSetBackground(t->dpy, t->gc, BGV);
    XFillRectangle(t->dpy, t->win, t->gc, 0, 0, 4, 4);
    xts_img *e = xts_img_new(4, 4, 0);
    for (int y = 0; y < 4; y++)
        for (int x = 0; x < 4; x++)
            xts_img_set(e, x, y, (x % 2) == (y % 2) ? XTS_FG : BGV);
    xts_expect_region(t, t->win, 0, 0, e, "opaque stipple");
}

static void image_text(xts_ctx *t)
{
    XFontStruct *f = xts_font(t, "fixed");
    XSetFont(t->dpy, t->gc, f->fid);
    XSetBackground(t->dpy, t->gc, BGV);
    XDrawImageString(t->dpy, t->win, t->gc, 10, 30, "  ", 2);
    xts_expect_pixel(t, t->win, 11, 30 - f->ascent, BGV, "image text box (spaces)");
}

static void copy_plane(xts_ctx *t)
{
    Pixmap b = xts_bitmap(t, 2, 1, "#.");
    XSetBackground(t->dpy, t->gc, BGV);
    XCopyPlane(t->dpy, b, t->win, t->gc, 0, 0, 2, 1, 50, 50, 1);
    xts_expect_pixel(t, t->win, 50, 50, XTS_FG, "1 bit");
    xts_expect_pixel(t, t->win, 51, 50, BGV, "0 bit");
}

static void solid_ignores(xts_ctx *t)
{
    XSetBackground(t->dpy, t->gc, BGV);
    XSetLineAttributes(t->dpy, t->gc, 0, LineOnOffDash, CapButt, JoinMiter);
    XDrawLine(t->dpy, t->win, t->gc, 10, 10, 30, 10);
    XSetLineAttributes(t->dpy, t->gc, 0, LineSolid, CapButt, JoinMiter);
    XFillRectangle(t->dpy, t->win, t->gc, 10, 20, 10, 10);
    xts_img *g = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    xts_check(t, xts_count(g, BGV) == 0, "%d pixels in the background colour after OnOffDash line and solid fill",
              xts_count(g, BGV));
}

static const xts_assertion tests[] = {
    {1, "With LineDoubleDash the odd dashes are drawn in the background", double_dash, 0},
    {2, "With FillOpaqueStippled the 0 bits of the stipple are drawn in the background", opaque_stipple, 0},
    {3, "XDrawImageString fills its box with the background", image_text, 0},
    {4, "XCopyPlane draws 0 bits in the background and 1 bits in the foreground", copy_plane, 0},
    {5, "LineOnOffDash lines and FillSolid fills never use the background", solid_ignores, 0},
};

XTS_SCRIPT("XSetBackground", "gc", tests)

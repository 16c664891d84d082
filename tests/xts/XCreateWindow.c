/* XCreateWindow with the 8-bit visuals (X11 protocol §CreateWindow: the
 * window takes the depth and visual given, which must be among the
 * screen's allowed depths and visuals; the colormap must have the
 * window's visual; pixel values of a depth-8 drawable are its low 8 bits,
 * read back by GetImage in the depth's pixmap format). Where the screen
 * offers no 8-bit visual of a class (the stock Xvfb at depth 24), those
 * assertions are UNSUPPORTED. */
#include "xts.h"

/* xts_visual8 and xts_window8 (lib/xts_visual8.c): the window at 10,10
 * in the test window. */
static Visual *visual8(xts_ctx *t, int class)
{
    return xts_visual8(t, class);
}

static Window window8(xts_ctx *t, int class, int w, int h, unsigned long bg)
{
    return xts_window8(t, class, 10, 10, w, h, bg);
}

static void depth_and_visual(xts_ctx *t)
{
    Window w = window8(t, t->param, 40, 30, 3);
    XWindowAttributes wa;
    XGetWindowAttributes(t->dpy, w, &wa);
    xts_check(t, wa.depth == 8 && wa.visual == visual8(t, t->param) && wa.class == InputOutput,
              "window depth %d visual 0x%lx, want 8 and 0x%lx", wa.depth, XVisualIDFromVisual(wa.visual),
              XVisualIDFromVisual(visual8(t, t->param)));
}

/* Pixel values drawn read back as drawn, in the depth-8 format. */
static void values(xts_ctx *t)
{
    Window w = window8(t, PseudoColor, 64, 16, 0);
    GC gc = XCreateGC(t->dpy, w, 0, NULL);
    for (int p = 0; p < 256; p++) {
        XSetForeground(t->dpy, gc, (unsigned long)p);
        XFillRectangle(t->dpy, w, gc, p % 64, (p / 64) * 4, 1, 4);
    }
    XImage *im = XGetImage(t->dpy, w, 0, 0, 64, 16, AllPlanes, ZPixmap);
    xts_check(t, im != NULL, "GetImage of the 8-bit window failed");
    int n;
    XPixmapFormatValues *f = XListPixmapFormats(t->dpy, &n), *f8 = NULL;
    for (int i = 0; i < n; i++)
        if (f[i].depth == 8)
            f8 = &f[i];
    xts_check(t, f8 && im->depth == 8 && im->bits_per_pixel == f8->bits_per_pixel,
              "GetImage depth %d, %d bits per pixel; the depth-8 format has %d", im->depth,
              im->bits_per_pixel, f8 ? f8->bits_per_pixel : -1);
    for (int p = 0; p < 256; p++) {
        unsigned long got = XGetPixel(im, p % 64, (p / 64) * 4 + 2);
        xts_check(t, got == (unsigned long)p, "pixel of value %d reads back %lu", p, got);
    }
}

/* Foreground bits above the depth do not matter; a plane mask limits
 * the write to its planes. */
static void planes(xts_ctx *t)
{
    Window w = window8(t, PseudoColor, 20, 20, 0xa5);
    GC gc = XCreateGC(t->dpy, w, 0, NULL);
    XSetForeground(t->dpy, gc, 0xffffff3cUL);
    XSetPlaneMask(t->dpy, gc, 0x0f);
    XFillRectangle(t->dpy, w, gc, 0, 0, 10, 20);
    XSetPlaneMask(t->dpy, gc, AllPlanes);
    XSetFunction(t->dpy, gc, GXxor);
    XFillRectangle(t->dpy, w, gc, 10, 0, 10, 20);
    uint32_t a = xts_pixel(t, w, 5, 5), b = xts_pixel(t, w, 15, 5);
    xts_check(t, a == 0xac, "GXcopy of 0x3c under plane mask 0x0f over 0xa5 gave 0x%x, want 0xac", a);
    xts_check(t, b == (0xa5 ^ 0x3c), "GXxor of 0x..3c over 0xa5 gave 0x%x, want 0x%x", b, 0xa5 ^ 0x3c);
}

/* CopyArea between a depth-8 pixmap and an 8-bit window, both ways. */
static void copies(xts_ctx *t)
{
    Window w = window8(t, PseudoColor, 40, 40, 9);
    Pixmap p = XCreatePixmap(t->dpy, w, 16, 16, 8), q = XCreatePixmap(t->dpy, w, 16, 16, 8);
    GC gc = XCreateGC(t->dpy, p, 0, NULL);
    for (int i = 0; i < 16; i++) {
        XSetForeground(t->dpy, gc, (unsigned long)(i * 16 + 3));
        XFillRectangle(t->dpy, p, gc, i, 0, 1, 16);
    }
    XCopyArea(t->dpy, p, w, gc, 0, 0, 16, 16, 5, 7);
    XSetForeground(t->dpy, gc, 0);
    XFillRectangle(t->dpy, q, gc, 0, 0, 16, 16);
    XCopyArea(t->dpy, w, q, gc, 5, 7, 16, 16, 0, 0);
    for (int i = 0; i < 16; i++) {
        uint32_t a = xts_pixel(t, w, 5 + i, 10), b = xts_pixel(t, q, i, 3);
        xts_check(t, a == (uint32_t)(i * 16 + 3), "pixmap -> window column %d: %u, want %d", i, a, i * 16 + 3);
        xts_check(t, b == (uint32_t)(i * 16 + 3), "window -> pixmap column %d: %u, want %d", i, b, i * 16 + 3);
    }
}

/* CreateWindow with a colormap of another visual is a Match error. */
static void wrong_colormap(xts_ctx *t)
{
    Visual *v = visual8(t, PseudoColor);
    XSetWindowAttributes a;
    a.colormap = DefaultColormap(t->dpy, t->scr);
    a.border_pixel = 0;
    if (v == DefaultVisual(t->dpy, t->scr))
        xts_unsupported(t, "the 8-bit PseudoColor visual is the default one");
    xts_expect_error_begin(t);
    XCreateWindow(t->dpy, t->win, 0, 0, 10, 10, 0, 8, InputOutput, v, CWColormap | CWBorderPixel, &a);
    int e = xts_expect_error_end(t);
    xts_check(t, e == BadMatch, "error %d, want BadMatch (%d)", e, BadMatch);
}

/* 8-bit: a border pixmap of depth 8 paints the border with its pixel
 * values (read by GetImage over the border, inside the outside edges). */
static void border_pixmap8(xts_ctx *t)
{
    Visual *v = xts_visual8(t, t->param);
    XSetWindowAttributes a;
    a.colormap = XCreateColormap(t->dpy, t->root, v, AllocNone);
    a.background_pixel = 0x40;
    a.border_pixel = 0x41;
    a.override_redirect = True;
    a.event_mask = ExposureMask;
    Window w = XCreateWindow(t->dpy, t->win, 10, 10, 20, 20, 4, 8, InputOutput, v,
                             CWColormap | CWBackPixel | CWBorderPixel | CWOverrideRedirect | CWEventMask, &a);
    xts_map_wait(t, w);
    xts_expect_pixel(t, w, -2, 5, 0x41, "the solid border");
    Pixmap p = XCreatePixmap(t->dpy, w, 2, 1, 8);
    GC gc = XCreateGC(t->dpy, p, 0, NULL);
    XSetForeground(t->dpy, gc, 0xe4);
    XDrawPoint(t->dpy, p, gc, 0, 0);
    XSetForeground(t->dpy, gc, 0x31);
    XDrawPoint(t->dpy, p, gc, 1, 0);
    XSetWindowBorderPixmap(t->dpy, w, p);
    xts_sync(t);
    xts_img *got = xts_read(t, w, -4, -4, 28, 28);
    int bad = 0;
    for (int y = 0; y < 28; y++)
        for (int x = 0; x < 28; x++) {
            bool border = x < 4 || y < 4 || x >= 24 || y >= 24;
            uint32_t v8 = xts_px(got, x, y);
            if (border ? v8 != 0xe4 && v8 != 0x31 : v8 != 0x40)
                bad++;
        }
    uint32_t corner = xts_px(got, 0, 0), inside = xts_px(got, 10, 10);
    xts_img_free(got);
    xts_check(t, bad == 0, "%d pixels are neither the tile's (border) nor the background (inside); (0,0) is 0x%x, (10,10) 0x%x",
              bad, corner, inside);
}

static const xts_assertion tests[] = {
    {1, "A window created with the 8-bit PseudoColor visual has depth 8 and that visual", depth_and_visual, PseudoColor, XTS_ANY_DEPTH},
    {2, "A window created with the 8-bit GrayScale visual has depth 8 and that visual", depth_and_visual, GrayScale, XTS_ANY_DEPTH},
    {3, "A window created with the 8-bit StaticColor visual has depth 8 and that visual", depth_and_visual, StaticColor, XTS_ANY_DEPTH},
    {4, "A window created with the 8-bit StaticGray visual has depth 8 and that visual", depth_and_visual, StaticGray, XTS_ANY_DEPTH},
    {5, "Pixel values 0..255 drawn in an 8-bit window read back by GetImage in the depth-8 pixmap format", values, 0, XTS_ANY_DEPTH},
    {6, "In an 8-bit window foreground bits above the depth are ignored and the plane mask limits writes", planes, 0, XTS_ANY_DEPTH},
    {7, "CopyArea between a depth-8 pixmap and an 8-bit window copies pixel values both ways", copies, 0, XTS_ANY_DEPTH},
    {8, "CreateWindow with a colormap whose visual is not the window's is a Match error", wrong_colormap, 0, XTS_ANY_DEPTH},
    {9, "An 8-bit PseudoColor window's border pixmap of depth 8 paints the border with the pixmap's pixel values", border_pixmap8, PseudoColor, XTS_ANY_DEPTH},
    {10, "An 8-bit StaticGray window's border pixmap of depth 8 paints the border with the pixmap's pixel values", border_pixmap8, StaticGray, XTS_ANY_DEPTH},
};

XTS_SCRIPT("XCreateWindow", "window", tests)

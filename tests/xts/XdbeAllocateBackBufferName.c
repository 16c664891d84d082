/* XdbeAllocateBackBufferName (DOUBLE-BUFFER 1.0: the back buffer is a
 * drawable of the window's size, depth and visual, drawn like any
 * drawable; a second name for a window that has a back buffer names the
 * same buffer; the window must be InputOutput and of a double-buffered
 * visual, else Match). Pixel values are cut to the depth, so the
 * assertions run on the stock Xvfb at depth 8 too; the 8-bit ones are
 * UNSUPPORTED where no 8-bit visual of the class is double-buffered. */
#include "xts.h"

#include <X11/extensions/Xdbe.h>
#include <stdlib.h>

#define DW 40
#define DH 30

static void geometry_on(xts_ctx *t, Visual *v, int depth)
{
    Window w = xts_dbe_window(t, v, depth, DW, DH, 0);
    XdbeBackBuffer b = XdbeAllocateBackBufferName(t->dpy, w, XdbeUndefined);
    Window root;
    int x, y;
    unsigned bw, bh, border, d;
    xts_check(t, XGetGeometry(t->dpy, b, &root, &x, &y, &bw, &bh, &border, &d), "XGetGeometry of the back buffer failed");
    xts_check(t, bw == DW && bh == DH && (int)d == depth && root == t->root,
              "back buffer %ux%u depth %u, want %dx%d depth %d", bw, bh, d, DW, DH, depth);
    XdbeBackBufferAttributes *a = XdbeGetBackBufferAttributes(t->dpy, b);
    xts_check(t, a && a->window == w, "the back buffer's window is 0x%lx, want 0x%lx", a ? a->window : 0, w);
    XFree(a);
}

static void geometry(xts_ctx *t)
{
    xts_need_dbe(t);
    geometry_on(t, t->vis, t->depth);
}

static Visual *visual8(xts_ctx *t, int class)
{
    Visual *v = xts_visual8(t, class);
    if (!xts_dbe_visual(t, XVisualIDFromVisual(v)))
        xts_unsupported(t, "the 8-bit visual of class %d is not double-buffered", class);
    return v;
}

static void geometry8(xts_ctx *t)
{
    xts_need_dbe(t);
    geometry_on(t, visual8(t, t->param), 8);
}

/* Every pixel value written by PutImage into an 8-bit back buffer reads
 * back, and shows after the swap. */
static void values8(xts_ctx *t)
{
    xts_need_dbe(t);
    Window w = xts_dbe_window(t, visual8(t, PseudoColor), 8, 32, 8, 0);
    XdbeBackBuffer b = XdbeAllocateBackBufferName(t->dpy, w, XdbeUndefined);
    XImage *im = XCreateImage(t->dpy, NULL, 8, ZPixmap, 0, NULL, 32, 8, 32, 0);
    im->data = calloc((size_t)im->bytes_per_line * 8, 1);
    xts_img *e = xts_img_new(32, 8, 0);
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 32; x++) {
            XPutPixel(im, x, y, (unsigned long)(y * 32 + x));
            xts_img_set(e, x, y, (uint32_t)(y * 32 + x));
        }
    GC gc = XCreateGC(t->dpy, b, 0, NULL);
    XPutImage(t->dpy, b, gc, im, 0, 0, 0, 0, 32, 8);
    XDestroyImage(im);
    xts_expect_region(t, b, 0, 0, e, "the back buffer");
    XdbeSwapInfo si = {w, XdbeUndefined};
    XdbeSwapBuffers(t->dpy, &si, 1);
    xts_expect_region(t, w, 0, 0, e, "the window after the swap");
    xts_img_free(e);
}

static void alias(xts_ctx *t)
{
    xts_need_dbe(t);
    uint32_t v = 0x5b6c7d & t->allplanes;
    Window w = xts_dbe_window(t, t->vis, t->depth, DW, DH, 0);
    XdbeBackBuffer a = XdbeAllocateBackBufferName(t->dpy, w, XdbeUndefined);
    XdbeBackBuffer b = XdbeAllocateBackBufferName(t->dpy, w, XdbeCopied);
    xts_check(t, a != b, "the two names are the same id");
    GC gc = XCreateGC(t->dpy, a, 0, NULL);
    XSetForeground(t->dpy, gc, v);
    XFillRectangle(t->dpy, a, gc, 3, 4, 5, 6);
    xts_expect_pixel(t, b, 5, 6, v, "drawn through the first name, read through the second");
}

static void input_only(xts_ctx *t)
{
    xts_need_dbe(t);
    XSetWindowAttributes at;
    at.override_redirect = True;
    Window w = XCreateWindow(t->dpy, t->win, 0, 0, 10, 10, 0, 0, InputOnly, CopyFromParent, CWOverrideRedirect, &at);
    xts_expect_error_begin(t);
    XdbeAllocateBackBufferName(t->dpy, w, XdbeUndefined);
    int e = xts_expect_error_end(t);
    xts_check(t, e == BadMatch, "error %d, want BadMatch (%d)", e, BadMatch);
}

static const xts_assertion tests[] = {
    {1, "The back buffer of a window of the default visual has the window's size and depth and names its window",
     geometry, 0, XTS_ANY_DEPTH},
    {2, "The back buffer of an 8-bit PseudoColor window has the window's size and depth 8", geometry8, PseudoColor,
     XTS_ANY_DEPTH},
    {3, "The back buffer of an 8-bit GrayScale window has the window's size and depth 8", geometry8, GrayScale,
     XTS_ANY_DEPTH},
    {4, "The back buffer of an 8-bit StaticColor window has the window's size and depth 8", geometry8, StaticColor,
     XTS_ANY_DEPTH},
    {5, "The back buffer of an 8-bit StaticGray window has the window's size and depth 8", geometry8, StaticGray,
     XTS_ANY_DEPTH},
    {6, "Pixel values 0..255 put into an 8-bit back buffer read back, and are the window's after the swap", values8, 0,
     XTS_ANY_DEPTH},
    {7, "A second name for a window's back buffer names the same buffer", alias, 0, XTS_ANY_DEPTH},
    {8, "Allocating a back buffer for an InputOnly window is a Match error", input_only, 0, XTS_ANY_DEPTH},
};

XTS_SCRIPT("XdbeAllocateBackBufferName", "window", tests)

/* XdbeDeallocateBackBufferName (DOUBLE-BUFFER 1.0: the name is freed; the
 * buffer goes when its last name does; the window's contents stay; a
 * name that is not a back buffer is a Buffer error). Runs on a 24-bit
 * default visual and on the stock Xvfb at depth 8 alike. */
#include "xts.h"

#include <X11/extensions/Xdbe.h>

#define DW 40
#define DH 30

static int buffer_error(xts_ctx *t)
{
    int op, ev, err;
    if (!XQueryExtension(t->dpy, "DOUBLE-BUFFER", &op, &ev, &err))
        xts_unsupported(t, "no DOUBLE-BUFFER extension");
    return err; /* XdbeBadBuffer is the first error */
}

static void freed(xts_ctx *t)
{
    xts_need_dbe(t);
    uint32_t bg = 0x203040 & t->allplanes, fg = 0x708090 & t->allplanes;
    Window w = xts_dbe_window(t, t->vis, t->depth, DW, DH, bg);
    XdbeBackBuffer b = XdbeAllocateBackBufferName(t->dpy, w, XdbeUndefined);
    GC gc = XCreateGC(t->dpy, w, 0, NULL);
    XSetForeground(t->dpy, gc, fg);
    XFillRectangle(t->dpy, b, gc, 0, 0, DW, DH);
    xts_sync(t);
    xts_check(t, XdbeDeallocateBackBufferName(t->dpy, b), "XdbeDeallocateBackBufferName failed");
    Window root;
    int x, y;
    unsigned bw, bh, border, d;
    xts_expect_error_begin(t);
    XGetGeometry(t->dpy, b, &root, &x, &y, &bw, &bh, &border, &d);
    int e = xts_expect_error_end(t);
    xts_check(t, e == BadDrawable, "XGetGeometry of the freed name: error %d, want BadDrawable (%d)", e, BadDrawable);
    xts_expect_pixel(t, w, 5, 5, bg, "the window keeps its front contents");
}

static void one_alias(xts_ctx *t)
{
    xts_need_dbe(t);
    uint32_t v = 0x1f2f3f & t->allplanes;
    Window w = xts_dbe_window(t, t->vis, t->depth, DW, DH, 0);
    XdbeBackBuffer a = XdbeAllocateBackBufferName(t->dpy, w, XdbeUndefined);
    XdbeBackBuffer b = XdbeAllocateBackBufferName(t->dpy, w, XdbeUndefined);
    XdbeDeallocateBackBufferName(t->dpy, a);
    GC gc = XCreateGC(t->dpy, w, 0, NULL);
    XSetForeground(t->dpy, gc, v);
    XFillRectangle(t->dpy, b, gc, 0, 0, DW, DH);
    XdbeSwapInfo si = {w, XdbeUndefined};
    XdbeSwapBuffers(t->dpy, &si, 1);
    xts_expect_pixel(t, w, 7, 7, v, "the other name's drawing after the swap");
}

static void not_a_buffer(xts_ctx *t)
{
    xts_need_dbe(t);
    int base = buffer_error(t);
    xts_expect_error_begin(t);
    XdbeDeallocateBackBufferName(t->dpy, t->win);
    int e = xts_expect_error_end(t);
    xts_check(t, e == base, "error %d, want Buffer (%d)", e, base);
}

static const xts_assertion tests[] = {
    {1, "After XdbeDeallocateBackBufferName the name is no drawable and the window keeps its contents", freed, 0,
     XTS_ANY_DEPTH},
    {2, "Deallocating one of two names of a back buffer leaves the other drawing into it", one_alias, 0,
     XTS_ANY_DEPTH},
    {3, "Deallocating an id that is not a back buffer is a Buffer error", not_a_buffer, 0, XTS_ANY_DEPTH},
};

XTS_SCRIPT("XdbeDeallocateBackBufferName", "window", tests)

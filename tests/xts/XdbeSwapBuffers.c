/* XdbeSwapBuffers (the DOUBLE-BUFFER extension, protocol version 1.0: a
 * window's back buffer is drawn like any drawable; DbeSwapBuffers makes
 * its contents the window's visible ones, and the swap action says what
 * the new back buffer holds: Undefined, Background (the window's
 * background), Untouched (the old front), Copied (the old back)). The
 * 8-bit assertions are UNSUPPORTED where the screen double-buffers no
 * 8-bit visual (the stock Xvfb at depth 24). */
#include "xts.h"

#include <X11/extensions/Xdbe.h>

#define DW 60
#define DH 40

static void need_dbe(xts_ctx *t)
{
    int major, minor;
    if (!XdbeQueryExtension(t->dpy, &major, &minor))
        xts_unsupported(t, "no DOUBLE-BUFFER extension");
}

static Window plain(xts_ctx *t, Visual *v, int depth, unsigned long bg)
{
    XSetWindowAttributes a;
    a.background_pixel = bg;
    a.border_pixel = 0;
    a.override_redirect = True;
    a.event_mask = ExposureMask | StructureNotifyMask;
    a.colormap = v == t->vis ? DefaultColormap(t->dpy, t->scr) : XCreateColormap(t->dpy, t->root, v, AllocNone);
    Window w = XCreateWindow(t->dpy, t->win, 20, 20, DW, DH, 0, depth, InputOutput, v,
                             CWBackPixel | CWBorderPixel | CWOverrideRedirect | CWEventMask | CWColormap, &a);
    xts_map_wait(t, w);
    return w;
}

/* Every pixel of d's DW x DH is v. */
static void expect_all(xts_ctx *t, Drawable d, uint32_t v, const char *what)
{
    xts_img *im = xts_read(t, d, 0, 0, DW, DH);
    int n = xts_count(im, v);
    xts_check(t, n == DW * DH, "%s: %d of %d pixels are 0x%x (0x%x at 0,0)", what, n, DW * DH, v, xts_px(im, 0, 0));
    xts_img_free(im);
}

static void version(xts_ctx *t)
{
    int major = 0, minor = 0;
    xts_check(t, XdbeQueryExtension(t->dpy, &major, &minor), "XdbeQueryExtension failed");
    xts_check(t, major == 1 && minor >= 0, "DOUBLE-BUFFER version %d.%d, want 1.x", major, minor);
}

static bool dbe_visual(xts_ctx *t, VisualID id)
{
    int n = 1;
    Drawable scr = t->root;
    XdbeScreenVisualInfo *s = XdbeGetVisualInfo(t->dpy, &scr, &n);
    bool hit = false;
    for (int i = 0; s && i < s->count; i++)
        hit |= s->visinfo[i].visual == id;
    if (s)
        XdbeFreeVisualInfo(s);
    return hit;
}

static void default_listed(xts_ctx *t)
{
    need_dbe(t);
    xts_check(t, dbe_visual(t, XVisualIDFromVisual(t->vis)), "the default visual is not double-buffered");
}

/* Drawing into the back buffer leaves the front alone until the swap,
 * which shows it. */
static void swap_shows_back(xts_ctx *t)
{
    need_dbe(t);
    Window w = plain(t, t->vis, t->depth, 0x102030);
    XdbeBackBuffer b = XdbeAllocateBackBufferName(t->dpy, w, XdbeUndefined);
    GC gc = XCreateGC(t->dpy, b, 0, NULL);
    XSetForeground(t->dpy, gc, 0x405060);
    XFillRectangle(t->dpy, b, gc, 0, 0, DW, DH);
    expect_all(t, w, 0x102030, "front before the swap");
    XdbeSwapInfo si = { w, XdbeUndefined };
    xts_check(t, XdbeSwapBuffers(t->dpy, &si, 1), "XdbeSwapBuffers failed");
    expect_all(t, w, 0x405060, "front after the swap");
}

/* The swap actions' new back buffers. */
static void actions(xts_ctx *t)
{
    need_dbe(t);
    Window w = plain(t, t->vis, t->depth, 0x102030);
    XdbeBackBuffer b = XdbeAllocateBackBufferName(t->dpy, w, (XdbeSwapAction)t->param);
    GC gc = XCreateGC(t->dpy, b, 0, NULL);
    XSetForeground(t->dpy, gc, 0x405060);
    XFillRectangle(t->dpy, b, gc, 0, 0, DW, DH);
    XdbeSwapInfo si = { w, (XdbeSwapAction)t->param };
    XdbeSwapBuffers(t->dpy, &si, 1);
    uint32_t want = t->param == XdbeBackground ? 0x102030 : t->param == XdbeUntouched ? 0x102030 : 0x405060;
    expect_all(t, b, want, "back buffer after the swap");
}

/* The same on an 8-bit PseudoColor window: values of depth 8. */
static void swap8(xts_ctx *t)
{
    XVisualInfo vi;
    need_dbe(t);
    if (!XMatchVisualInfo(t->dpy, t->scr, 8, PseudoColor, &vi) || !dbe_visual(t, vi.visualid))
        xts_unsupported(t, "no double-buffered 8-bit PseudoColor visual");
    Window w = plain(t, vi.visual, 8, 17);
    XdbeBackBuffer b = XdbeAllocateBackBufferName(t->dpy, w, XdbeBackground);
    GC gc = XCreateGC(t->dpy, b, 0, NULL);
    XSetForeground(t->dpy, gc, 201);
    XFillRectangle(t->dpy, b, gc, 0, 0, DW, DH);
    expect_all(t, w, 17, "8-bit front before the swap");
    XdbeSwapInfo si = { w, XdbeBackground };
    XdbeSwapBuffers(t->dpy, &si, 1);
    expect_all(t, w, 201, "8-bit front after the swap");
    expect_all(t, b, 17, "8-bit back buffer after a Background swap");
}

static const xts_assertion tests[] = {
    {1, "The DOUBLE-BUFFER extension answers version 1.x", version, 0},
    {2, "The default visual is among the double-buffered visuals of the screen", default_listed, 0},
    {3, "Drawing into a back buffer leaves the window unchanged until XdbeSwapBuffers shows it", swap_shows_back, 0},
    {4, "After a swap with action Background the back buffer holds the window's background", actions, XdbeBackground},
    {5, "After a swap with action Untouched the back buffer holds the old front", actions, XdbeUntouched},
    {6, "After a swap with action Copied the back buffer keeps its contents", actions, XdbeCopied},
    {7, "An 8-bit PseudoColor window double-buffers its pixel values like any other", swap8, 0},
};

XTS_SCRIPT("XdbeSwapBuffers", "window", tests)

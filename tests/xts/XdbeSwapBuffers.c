/* XdbeSwapBuffers (the DOUBLE-BUFFER extension, protocol version 1.0: a
 * window's back buffer is drawn like any drawable; DbeSwapBuffers makes
 * its contents the window's visible ones, and the swap action says what
 * the new back buffer holds: Undefined, Background (the window's
 * background), Untouched (the old front), Copied (the old back)). The
 * pixel values are cut to the depth, so the assertions run on a 24-bit
 * default visual and on the stock Xvfb at depth 8 alike; the 8-bit ones
 * are UNSUPPORTED where the screen double-buffers no 8-bit visual of the
 * class (the stock Xvfb at depth 24). */
#include "xts.h"

#include <X11/extensions/Xdbe.h>

#define DW 60
#define DH 40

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

static void default_listed(xts_ctx *t)
{
    xts_need_dbe(t);
    xts_check(t, xts_dbe_visual(t, XVisualIDFromVisual(t->vis)), "the default visual is not double-buffered");
}

/* Drawing into the back buffer leaves the front alone until the swap,
 * which shows it. */
static void swap_shows_back(xts_ctx *t)
{
    xts_need_dbe(t);
    uint32_t bg = 0x102030 & t->allplanes, fg = 0x405060 & t->allplanes;
    Window w = plain(t, t->vis, t->depth, bg);
    XdbeBackBuffer b = XdbeAllocateBackBufferName(t->dpy, w, XdbeUndefined);
    GC gc = XCreateGC(t->dpy, b, 0, NULL);
    XSetForeground(t->dpy, gc, fg);
    XFillRectangle(t->dpy, b, gc, 0, 0, DW, DH);
    expect_all(t, w, bg, "front before the swap");
    XdbeSwapInfo si = { w, XdbeUndefined };
    xts_check(t, XdbeSwapBuffers(t->dpy, &si, 1), "XdbeSwapBuffers failed");
    expect_all(t, w, fg, "front after the swap");
}

/* The swap actions' new back buffers, in a window of visual v. */
static void actions_on(xts_ctx *t, Visual *v, int depth, int action)
{
    unsigned long planes = (1UL << depth) - 1;
    uint32_t bg = 0x102030 & planes, fg = 0x405060 & planes, front = 0x778899 & planes;
    Window w = plain(t, v, depth, bg);
    XdbeBackBuffer b = XdbeAllocateBackBufferName(t->dpy, w, (XdbeSwapAction)action);
    GC gc = XCreateGC(t->dpy, b, 0, NULL);
    XSetForeground(t->dpy, gc, front); /* the front unlike the background, so Untouched is told apart */
    XFillRectangle(t->dpy, w, gc, 0, 0, DW, DH);
    XSetForeground(t->dpy, gc, fg);
    XFillRectangle(t->dpy, b, gc, 0, 0, DW, DH);
    XdbeSwapInfo si = { w, (XdbeSwapAction)action };
    XdbeSwapBuffers(t->dpy, &si, 1);
    expect_all(t, w, fg, "front after the swap");
    uint32_t want = action == XdbeCopied ? fg : action == XdbeUntouched ? front : bg;
    expect_all(t, b, want, "back buffer after the swap");
}

static void actions(xts_ctx *t)
{
    xts_need_dbe(t);
    actions_on(t, t->vis, t->depth, t->param);
}

/* A double-buffered 8-bit visual of the class, or UNSUPPORTED. */
static Visual *dbe_visual8(xts_ctx *t, int class)
{
    Visual *v = xts_visual8(t, class);
    if (!xts_dbe_visual(t, XVisualIDFromVisual(v)))
        xts_unsupported(t, "the 8-bit visual of class %d is not double-buffered", class);
    return v;
}

/* Every swap action on a window of each 8-bit class. */
static void actions8(xts_ctx *t)
{
    xts_need_dbe(t);
    Visual *v = dbe_visual8(t, t->param);
    actions_on(t, v, 8, XdbeBackground);
    actions_on(t, v, 8, XdbeUntouched);
    actions_on(t, v, 8, XdbeCopied);
}

/* One request swaps several windows, each with its own action. */
static void several(xts_ctx *t)
{
    xts_need_dbe(t);
    uint32_t bg = 0x0a0b0c & t->allplanes, fg[2] = {0x6a6b6c & t->allplanes, 0x3a3b3c & t->allplanes};
    Window w[2];
    XdbeBackBuffer b[2];
    XdbeSwapInfo si[2];
    for (int i = 0; i < 2; i++) {
        w[i] = plain(t, t->vis, t->depth, bg);
        XMoveWindow(t->dpy, w[i], 20 + i * (DW + 10), 20); /* side by side, not one over the other */
        b[i] = XdbeAllocateBackBufferName(t->dpy, w[i], XdbeUndefined);
        GC gc = XCreateGC(t->dpy, b[i], 0, NULL);
        XSetForeground(t->dpy, gc, fg[i]);
        XFillRectangle(t->dpy, b[i], gc, 0, 0, DW, DH);
        si[i].swap_window = w[i];
        si[i].swap_action = i ? XdbeCopied : XdbeBackground;
    }
    xts_check(t, XdbeSwapBuffers(t->dpy, si, 2), "XdbeSwapBuffers of two windows failed");
    expect_all(t, w[0], fg[0], "first window after the swap");
    expect_all(t, w[1], fg[1], "second window after the swap");
    expect_all(t, b[0], bg, "first back buffer (Background)");
    expect_all(t, b[1], fg[1], "second back buffer (Copied)");
}

/* Swapping a window without a back buffer is a Match error. */
static void no_buffer(xts_ctx *t)
{
    xts_need_dbe(t);
    Window w = plain(t, t->vis, t->depth, 0);
    XdbeSwapInfo si = { w, XdbeUndefined };
    xts_expect_error_begin(t);
    XdbeSwapBuffers(t->dpy, &si, 1);
    int e = xts_expect_error_end(t);
    xts_check(t, e == BadMatch, "error %d, want BadMatch (%d)", e, BadMatch);
}

/* The same on an 8-bit PseudoColor window: values of depth 8. */
static void swap8(xts_ctx *t)
{
    XVisualInfo vi;
    xts_need_dbe(t);
    if (!XMatchVisualInfo(t->dpy, t->scr, 8, PseudoColor, &vi) || !xts_dbe_visual(t, vi.visualid))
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
    {1, "The DOUBLE-BUFFER extension answers version 1.x", version, 0, XTS_ANY_DEPTH},
    {2, "The default visual is among the double-buffered visuals of the screen", default_listed, 0, XTS_ANY_DEPTH},
    {3, "Drawing into a back buffer leaves the window unchanged until XdbeSwapBuffers shows it", swap_shows_back, 0,
     XTS_ANY_DEPTH},
    {4, "After a swap with action Background the back buffer holds the window's background", actions, XdbeBackground,
     XTS_ANY_DEPTH},
    {5, "After a swap with action Untouched the back buffer holds the old front", actions, XdbeUntouched,
     XTS_ANY_DEPTH},
    {6, "After a swap with action Copied the back buffer keeps its contents", actions, XdbeCopied, XTS_ANY_DEPTH},
    {7, "An 8-bit PseudoColor window double-buffers its pixel values like any other", swap8, 0, XTS_ANY_DEPTH},
    {8, "On an 8-bit PseudoColor window the swap actions Background, Untouched and Copied give their back buffers",
     actions8, PseudoColor, XTS_ANY_DEPTH},
    {9, "On an 8-bit GrayScale window the swap actions Background, Untouched and Copied give their back buffers",
     actions8, GrayScale, XTS_ANY_DEPTH},
    {10, "On an 8-bit StaticColor window the swap actions Background, Untouched and Copied give their back buffers",
     actions8, StaticColor, XTS_ANY_DEPTH},
    {11, "On an 8-bit StaticGray window the swap actions Background, Untouched and Copied give their back buffers",
     actions8, StaticGray, XTS_ANY_DEPTH},
    {12, "One XdbeSwapBuffers swaps several windows, each with its own swap action", several, 0, XTS_ANY_DEPTH},
    {13, "XdbeSwapBuffers of a window without a back buffer is a Match error", no_buffer, 0, XTS_ANY_DEPTH},
};

XTS_SCRIPT("XdbeSwapBuffers", "window", tests)

/* XdbeBeginIdiom / XdbeEndIdiom (DOUBLE-BUFFER 1.0: they bracket a
 * sequence of requests the server may treat as one, typically a swap
 * followed by drawing; they change no state themselves). Runs on a
 * 24-bit default visual and on the stock Xvfb at depth 8 alike. */
#include "xts.h"

#include <X11/extensions/Xdbe.h>

static void bracket(xts_ctx *t)
{
    xts_need_dbe(t);
    uint32_t bg = 0x0c0d0e & t->allplanes, f1 = 0x9a8b7c & t->allplanes, f2 = 0x453627 & t->allplanes;
    Window w = xts_dbe_window(t, t->vis, t->depth, 30, 20, bg);
    XdbeBackBuffer b = XdbeAllocateBackBufferName(t->dpy, w, XdbeBackground);
    GC gc = XCreateGC(t->dpy, w, 0, NULL);
    XSetForeground(t->dpy, gc, f1);
    XFillRectangle(t->dpy, b, gc, 0, 0, 30, 20);
    xts_check(t, XdbeBeginIdiom(t->dpy), "XdbeBeginIdiom failed");
    XdbeSwapInfo si = {w, XdbeBackground};
    XdbeSwapBuffers(t->dpy, &si, 1);
    XSetForeground(t->dpy, gc, f2);
    XFillRectangle(t->dpy, b, gc, 0, 0, 10, 10);
    xts_check(t, XdbeEndIdiom(t->dpy), "XdbeEndIdiom failed");
    xts_expect_pixel(t, w, 5, 5, f1, "the window after the swap inside the idiom");
    xts_expect_pixel(t, b, 5, 5, f2, "the back buffer drawn after the swap");
    xts_expect_pixel(t, b, 20, 15, bg, "the back buffer's background (action Background)");
}

static void empty(xts_ctx *t)
{
    xts_need_dbe(t);
    xts_check(t, XdbeBeginIdiom(t->dpy) && XdbeEndIdiom(t->dpy), "an empty idiom failed");
    xts_expect_pixel(t, t->win, 3, 3, XTS_WINBG & t->allplanes, "the test window");
}

static const xts_assertion tests[] = {
    {1, "A swap and drawing between XdbeBeginIdiom and XdbeEndIdiom take effect in order", bracket, 0, XTS_ANY_DEPTH},
    {2, "An empty XdbeBeginIdiom / XdbeEndIdiom pair succeeds and changes nothing", empty, 0, XTS_ANY_DEPTH},
};

XTS_SCRIPT("XdbeBeginIdiom", "window", tests)

/* XRaiseWindow: raising a window to the top of its siblings (X11
 * protocol §ConfigureWindow stack-mode Above: regions of the window that
 * become visible are exposed and painted with its background). */
#include "xts.h"

static void setup(xts_ctx *t, Window *a, Window *b)
{
    *a = xts_window(t, t->win, 10, 10, 60, 60, 0x0000aa);
    *b = xts_window(t, t->win, 40, 40, 60, 60, 0x00aa00);
    xts_drain(t);
}

static void pixels(xts_ctx *t)
{
    Window a, b;
    setup(t, &a, &b);
    XRaiseWindow(t->dpy, a);
    xts_sync(t);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 40, 40, 60, 60, 0x00aa00);
    xts_img_rect(e, 10, 10, 60, 60, 0x0000aa);
    xts_expect_win(t, e, "raised window on top");
}

static void expose(xts_ctx *t)
{
    Window a, b;
    setup(t, &a, &b);
    XRaiseWindow(t->dpy, a);
    Region r = xts_queued_exposures(t, a);
    xts_check(t, xts_region_is_rect(r, 30, 30, 30, 30), "Expose region of the raised window is not its newly visible 30x30+30+30");
}

static void order(xts_ctx *t)
{
    Window a, b;
    setup(t, &a, &b);
    XRaiseWindow(t->dpy, a);
    Window root, parent, *kids;
    unsigned n;
    XQueryTree(t->dpy, t->win, &root, &parent, &kids, &n);
    xts_check(t, n == 2 && kids[1] == a && kids[0] == b, "stacking order after raise is wrong (top should be 0x%lx)", a);
    XFree(kids);
}

static void top_noop(xts_ctx *t)
{
    Window a, b;
    setup(t, &a, &b);
    XRaiseWindow(t->dpy, b);
    XEvent ev;
    xts_check(t, !xts_wait_event(t, b, Expose, &ev, 300), "Expose after raising the top window");
    xts_check(t, !xts_wait_event(t, a, Expose, &ev, 100), "Expose of the lower window after raising the top one");
}

static void lower_covered(xts_ctx *t)
{
    Window a, b;
    setup(t, &a, &b);
    xts_fill(t, b, 0, 0, 60, 60, 0x654321);
    XRaiseWindow(t->dpy, a);
    xts_sync(t);
    xts_expect_pixel(t, t->win, 50, 50, 0x0000aa, "overlap shows the raised window");
    xts_expect_pixel(t, t->win, 90, 90, 0x654321, "the lowered window keeps its visible contents");
}

static const xts_assertion tests[] = {
    {1, "After XRaiseWindow the overlap with a sibling shows the raised window's background", pixels, 0},
    {2, "The raised window gets Expose events covering exactly its newly visible region", expose, 0},
    {3, "XQueryTree lists the raised window last (top of the stack)", order, 0},
    {4, "Raising the topmost window generates no Expose events", top_noop, 0},
    {5, "The sibling's still-visible contents are unchanged by the raise", lower_covered, 0},
};

XTS_SCRIPT("XRaiseWindow", "window", tests)

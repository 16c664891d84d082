/* xts_display.c: the client side of one assertion -- opening the display,
 * the fresh test window and GC, X error bookkeeping, pixmaps and fonts.
 * Models xts's per-test setup (a new window and GC for every test purpose)
 * so no assertion sees another's state.
 */
#include "xts.h"
#include "xts_internal.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static xts_ctx *current;
static bool expecting;
static int expected_code;
static char unexpected[512];

static int on_error(Display *dpy, XErrorEvent *e)
{
    if (expecting) {
        if (!expected_code)
            expected_code = e->error_code;
        return 0;
    }
    if (!unexpected[0]) {
        char txt[200];
        XGetErrorText(dpy, e->error_code, txt, sizeof txt);
        snprintf(unexpected, sizeof unexpected,
                 "unexpected X error %s (code %d) on request %d.%d, "
                 "resource 0x%lx",
                 txt, e->error_code, e->request_code, e->minor_code,
                 e->resourceid);
    }
    return 0;
}

static int on_io_error(Display *dpy)
{
    (void)dpy;
    xts_report(1, "connection to the X server lost (server crashed?)");
    _exit(0);
}

void xts_sync(xts_ctx *t)
{
    XSync(t->dpy, False);
    if (unexpected[0])
        xts_fail(t, "%s", unexpected);
}

void xts_expect_error_begin(xts_ctx *t)
{
    xts_sync(t);
    expecting = true;
    expected_code = 0;
}

int xts_expect_error_end(xts_ctx *t)
{
    XSync(t->dpy, False);
    expecting = false;
    return expected_code;
}

Window xts_window_unmapped(xts_ctx *t, Window parent, int x, int y, int w,
                           int h, unsigned long bg)
{
    XSetWindowAttributes a;
    a.background_pixel = bg;
    a.override_redirect = True;
    a.event_mask = ExposureMask | StructureNotifyMask;
    a.backing_store = NotUseful;
    return XCreateWindow(t->dpy, parent, x, y, (unsigned)w, (unsigned)h, 0,
                         CopyFromParent, InputOutput, CopyFromParent,
                         CWBackPixel | CWOverrideRedirect | CWEventMask |
                             CWBackingStore,
                         &a);
}

void xts_map_wait(xts_ctx *t, Window w)
{
    XEvent ev;
    XMapWindow(t->dpy, w);
    if (!xts_wait_event(t, w, Expose, &ev, 3000))
        xts_unresolved(t, "window 0x%lx was mapped but never exposed", w);
    XSync(t->dpy, False);
    while (XCheckTypedWindowEvent(t->dpy, w, Expose, &ev))
        ;
    while (XCheckTypedWindowEvent(t->dpy, w, MapNotify, &ev))
        ;
}

Window xts_window(xts_ctx *t, Window parent, int x, int y, int w, int h,
                  unsigned long bg)
{
    Window win = xts_window_unmapped(t, parent, x, y, w, h, bg);
    xts_map_wait(t, win);
    return win;
}

Pixmap xts_pixmap(xts_ctx *t, int w, int h, int depth, unsigned long fill)
{
    Pixmap p = XCreatePixmap(t->dpy, t->root, (unsigned)w, (unsigned)h,
                             (unsigned)depth);
    xts_fill(t, p, 0, 0, w, h, fill);
    return p;
}

Pixmap xts_bitmap(xts_ctx *t, int w, int h, const char *rows)
{
    Pixmap p = xts_pixmap(t, w, h, 1, 0);
    GC g = XCreateGC(t->dpy, p, 0, NULL);
    XSetForeground(t->dpy, g, 1);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            if (rows[y * w + x] == '#')
                XDrawPoint(t->dpy, p, g, x, y);
    XFreeGC(t->dpy, g);
    return p;
}

GC xts_gc(xts_ctx *t, Drawable d)
{
    XGCValues v;
    v.foreground = XTS_FG;
    v.background = XTS_BG;
    v.graphics_exposures = False;
    return XCreateGC(t->dpy, d, GCForeground | GCBackground |
                                    GCGraphicsExposures, &v);
}

void xts_fill(xts_ctx *t, Drawable d, int x, int y, int w, int h,
              unsigned long pixel)
{
    XGCValues v;
    v.foreground = pixel;
    v.graphics_exposures = False;
    GC g = XCreateGC(t->dpy, d, GCForeground | GCGraphicsExposures, &v);
    XFillRectangle(t->dpy, d, g, x, y, (unsigned)w, (unsigned)h);
    XFreeGC(t->dpy, g);
}

XFontStruct *xts_font(xts_ctx *t, const char *name)
{
    XFontStruct *f = XLoadQueryFont(t->dpy, name);
    if (!f)
        xts_unresolved(t, "font \"%s\" is not available", name);
    return f;
}

bool xts_setup(xts_ctx *t, const char *display, bool any_depth)
{
    current = t;
    /* A loaded server may refuse a connection for a moment; only a server
     * that stays unreachable counts as gone. */
    for (int i = 0; i < 20 && !t->dpy; i++) {
        t->dpy = XOpenDisplay(display);
        if (!t->dpy)
            usleep(100000);
    }
    if (!t->dpy)
        return false;
    XSetErrorHandler(on_error);
    XSetIOErrorHandler(on_io_error);
    t->scr = DefaultScreen(t->dpy);
    t->root = RootWindow(t->dpy, t->scr);
    t->vis = DefaultVisual(t->dpy, t->scr);
    t->depth = DefaultDepth(t->dpy, t->scr);
    bool rgb24 = t->depth == 24 && t->vis->class == TrueColor &&
                 t->vis->red_mask == 0xff0000 &&
                 t->vis->green_mask == 0xff00 && t->vis->blue_mask == 0xff;
    bool index8 = t->depth == 8 && t->vis->class == PseudoColor;
    if (!rgb24 && !(any_depth && index8))
        xts_unsupported(t, "the suite's pixel values need a 24-bit "
                           "0xRRGGBB TrueColor default visual (got depth %d "
                           "class %d)",
                        t->depth, t->vis->class);
    t->allplanes = (1UL << t->depth) - 1;
    t->win = xts_window(t, t->root, XTS_X, XTS_Y, XTS_W, XTS_H, XTS_WINBG);
    t->gc = xts_gc(t, t->win);
    xts_sync(t);
    return true;
}

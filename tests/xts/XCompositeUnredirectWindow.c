/* XCompositeUnredirectWindow (the Composite extension, protocol 0.4:
 * while a window is redirected its contents live in an off-screen
 * pixmap; when the last redirection ends "the window's contents are
 * restored": what was drawn into it while redirected is what the window
 * then holds).  Asserted for windows of the default visual and for the
 * 8-bit visuals, whose parent on Xtitan is a 24-bit window (on the stock
 * Xvfb at depth 8, one of the same depth); UNSUPPORTED without Composite
 * or without the visual. */
#include "xts.h"

#include <X11/extensions/Xcomposite.h>
#include <stdlib.h>

#define CW 48
#define CH 36

static void need_composite(xts_ctx *t)
{
    int ev, err, major = 0, minor = 4;
    if (!XCompositeQueryExtension(t->dpy, &ev, &err) || !XCompositeQueryVersion(t->dpy, &major, &minor))
        xts_unsupported(t, "no Composite extension");
}

/* The pixel drawn at (x,y): every value of the depth's range appears. */
static uint32_t pattern(int x, int y, unsigned long planes)
{
    return (uint32_t)((x * 37 + y * 11 + (x ^ y) * 0x010203) & planes);
}

static void draw_pattern(xts_ctx *t, Window w, int depth, unsigned long planes)
{
    XImage *im = XCreateImage(t->dpy, NULL, (unsigned)depth, ZPixmap, 0, NULL, CW, CH, 32, 0);
    if (!im)
        xts_unresolved(t, "XCreateImage of depth %d failed", depth);
    im->data = malloc((size_t)im->bytes_per_line * CH);
    for (int y = 0; y < CH; y++)
        for (int x = 0; x < CW; x++)
            XPutPixel(im, x, y, pattern(x, y, planes));
    GC gc = XCreateGC(t->dpy, w, 0, NULL);
    XPutImage(t->dpy, w, gc, im, 0, 0, 0, 0, CW, CH);
    XSetForeground(t->dpy, gc, planes & 0x5a5a5a);
    XFillRectangle(t->dpy, w, gc, 5, 7, 9, 4);
    XFreeGC(t->dpy, gc);
    XDestroyImage(im);
}

static void expect_pattern(xts_ctx *t, Window w, unsigned long planes, const char *what)
{
    xts_img *e = xts_img_new(CW, CH, 0);
    for (int y = 0; y < CH; y++)
        for (int x = 0; x < CW; x++)
            xts_img_set(e, x, y, pattern(x, y, planes));
    xts_img_rect(e, 5, 7, 9, 4, (uint32_t)(planes & 0x5a5a5a));
    xts_expect_region(t, w, 0, 0, e, what);
    xts_img_free(e);
}

/* Redirect (mode), draw, unredirect, read: the drawing must be there. */
static void keep(xts_ctx *t, Window w, int depth, int mode)
{
    unsigned long planes = depth >= 32 ? 0xffffffffUL : (1UL << depth) - 1;
    XCompositeRedirectWindow(t->dpy, w, mode);
    xts_sync(t);
    draw_pattern(t, w, depth, planes);
    expect_pattern(t, w, planes, "while redirected");
    XCompositeUnredirectWindow(t->dpy, w, mode);
    xts_sync(t);
    expect_pattern(t, w, planes, "after XCompositeUnredirectWindow");
}

static void default_visual(xts_ctx *t)
{
    need_composite(t);
    Window w = xts_window(t, t->win, 20, 20, CW, CH, XTS_WINBG);
    keep(t, w, t->depth, t->param);
}

static void visual8(xts_ctx *t)
{
    need_composite(t);
    Window w = xts_window8(t, t->param, 20, 20, CW, CH, 3);
    keep(t, w, 8, CompositeRedirectManual);
}

/* Automatic redirection composites the 8-bit pixmap into the 24-bit
 * parent by RENDER meanwhile; the window's own values must survive. */
static void automatic8(xts_ctx *t)
{
    need_composite(t);
    Window w = xts_window8(t, PseudoColor, 20, 20, CW, CH, 3);
    keep(t, w, 8, CompositeRedirectAutomatic);
}

/* The child of a redirected 8-bit window shares its pixmap; its
 * contents come back too (the restore copies the inferiors). */
static void child8(xts_ctx *t)
{
    need_composite(t);
    Window w = xts_window8(t, PseudoColor, 20, 20, CW + 20, CH + 20, 3);
    XSetWindowAttributes a;
    a.background_pixel = 9;
    a.event_mask = ExposureMask;
    Window c = XCreateWindow(t->dpy, w, 10, 10, CW, CH, 0, CopyFromParent, InputOutput, CopyFromParent,
                             CWBackPixel | CWEventMask, &a);
    xts_map_wait(t, c);
    XCompositeRedirectWindow(t->dpy, w, CompositeRedirectManual);
    xts_sync(t);
    draw_pattern(t, c, 8, 0xff);
    XCompositeUnredirectWindow(t->dpy, w, CompositeRedirectManual);
    xts_sync(t);
    expect_pattern(t, c, 0xff, "the child after XCompositeUnredirectWindow of its parent");
    xts_expect_pixel(t, w, 3, 3, 3, "the parent's own pixel after XCompositeUnredirectWindow");
}

/* Redirection itself starts the pixmap with the window's contents
 * (compositing must not change what the window shows). */
static void redirect_keeps8(xts_ctx *t)
{
    need_composite(t);
    Window w = xts_window8(t, t->param, 20, 20, CW, CH, 3);
    draw_pattern(t, w, 8, 0xff);
    XCompositeRedirectWindow(t->dpy, w, CompositeRedirectManual);
    xts_sync(t);
    expect_pattern(t, w, 0xff, "after XCompositeRedirectWindow");
    XCompositeUnredirectWindow(t->dpy, w, CompositeRedirectManual);
    xts_sync(t);
    expect_pattern(t, w, 0xff, "after XCompositeUnredirectWindow");
}

static const xts_assertion tests[] = {
    {1, "A window of the default visual drawn while Manual-redirected keeps its contents when unredirected",
     default_visual, CompositeRedirectManual},
    {2, "A window of the default visual drawn while Automatic-redirected keeps its contents when unredirected",
     default_visual, CompositeRedirectAutomatic},
    {3, "An 8-bit PseudoColor window drawn while redirected keeps its pixel values when unredirected", visual8,
     PseudoColor, XTS_ANY_DEPTH},
    {4, "An 8-bit GrayScale window drawn while redirected keeps its pixel values when unredirected", visual8,
     GrayScale, XTS_ANY_DEPTH},
    {5, "An 8-bit StaticColor window drawn while redirected keeps its pixel values when unredirected", visual8,
     StaticColor, XTS_ANY_DEPTH},
    {6, "An 8-bit StaticGray window drawn while redirected keeps its pixel values when unredirected", visual8,
     StaticGray, XTS_ANY_DEPTH},
    {7, "The child of a redirected 8-bit window keeps its pixel values when the parent is unredirected", child8, 0,
     XTS_ANY_DEPTH},
    {8, "An 8-bit PseudoColor window's pixel values are its redirected pixmap's when XCompositeRedirectWindow returns",
     redirect_keeps8, PseudoColor, XTS_ANY_DEPTH},
    {9, "An 8-bit StaticGray window's pixel values are its redirected pixmap's when XCompositeRedirectWindow returns",
     redirect_keeps8, StaticGray, XTS_ANY_DEPTH},
    {10, "An 8-bit PseudoColor window drawn while Automatic-redirected keeps its pixel values when unredirected",
     automatic8, 0, XTS_ANY_DEPTH},
};

XTS_SCRIPT("XCompositeUnredirectWindow", "window", tests)

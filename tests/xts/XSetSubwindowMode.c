/* XSetSubwindowMode: ClipByChildren and IncludeInferiors (X11 protocol
 * §CreateGC subwindow-mode). */
#include "xts.h"

#define CHILD 0x00ff00u

static void clip_default(xts_ctx *t)
{
    Window c = xts_window(t, t->win, 20, 20, 40, 40, CHILD);
    GC g = XCreateGC(t->dpy, t->win, 0, NULL);
    XGCValues v;
    XGetGCValues(t->dpy, g, GCSubwindowMode, &v);
    xts_check(t, v.subwindow_mode == ClipByChildren, "default subwindow_mode %d", v.subwindow_mode);
    XSetForeground(t->dpy, g, XTS_FG);
    XFillRectangle(t->dpy, t->win, g, 0, 0, 100, 100);
    xts_expect_region(t, c, 0, 0, xts_img_new(40, 40, CHILD), "child under a ClipByChildren fill");
    xts_expect_pixel(t, t->win, 10, 10, XTS_FG, "parent");
}

static void include_fill(xts_ctx *t)
{
    Window c = xts_window(t, t->win, 20, 20, 40, 40, CHILD);
    XSetSubwindowMode(t->dpy, t->gc, IncludeInferiors);
    XFillRectangle(t->dpy, t->win, t->gc, 0, 0, 50, 50);
    xts_img *e = xts_img_new(40, 40, CHILD);
    xts_img_rect(e, 0, 0, 30, 30, XTS_FG);
    xts_expect_region(t, c, 0, 0, e, "child under an IncludeInferiors fill");
}

static void include_line(xts_ctx *t)
{
    Window c = xts_window(t, t->win, 20, 20, 40, 40, CHILD);
    XSetSubwindowMode(t->dpy, t->gc, IncludeInferiors);
    XDrawLine(t->dpy, t->win, t->gc, 0, 30, 100, 30);
    xts_img *e = xts_img_new(40, 40, CHILD);
    xts_img_rect(e, 0, 10, 40, 1, XTS_FG);
    xts_expect_region(t, c, 0, 0, e, "child under an IncludeInferiors line");
}

static void grandchild(xts_ctx *t)
{
    Window c = xts_window(t, t->win, 20, 20, 60, 60, CHILD);
    Window g = xts_window(t, c, 10, 10, 20, 20, 0x0000ff);
    XSetSubwindowMode(t->dpy, t->gc, IncludeInferiors);
    XFillRectangle(t->dpy, t->win, t->gc, 0, 0, 45, 45);
    xts_img *e = xts_img_new(20, 20, 0x0000ff);
    xts_img_rect(e, 0, 0, 15, 15, XTS_FG);
    xts_expect_region(t, g, 0, 0, e, "grandchild under an IncludeInferiors fill");
}

static void copy_include(xts_ctx *t)
{
    Window c = xts_window(t, t->win, 20, 20, 30, 30, CHILD);
    (void)c;
    XSetSubwindowMode(t->dpy, t->gc, IncludeInferiors);
    XCopyArea(t->dpy, t->win, t->win, t->gc, 20, 20, 30, 30, 100, 100);
    xts_expect_region(t, t->win, 100, 100, xts_img_new(30, 30, CHILD), "copy of the area under the child");
}

static void clip_line(xts_ctx *t)
{
    Window c = xts_window(t, t->win, 20, 20, 40, 40, CHILD);
    XSetSubwindowMode(t->dpy, t->gc, IncludeInferiors);
    XSetSubwindowMode(t->dpy, t->gc, ClipByChildren);
    XDrawLine(t->dpy, t->win, t->gc, 0, 30, 100, 30);
    xts_expect_region(t, c, 0, 0, xts_img_new(40, 40, CHILD), "child after switching back to ClipByChildren");
    xts_expect_pixel(t, t->win, 70, 30, XTS_FG, "parent right of the child");
}

static const xts_assertion tests[] = {
    {1, "The default subwindow_mode ClipByChildren leaves mapped children unchanged", clip_default, 0},
    {2, "IncludeInferiors fills draw through mapped children", include_fill, 0},
    {3, "IncludeInferiors lines draw through mapped children", include_line, 0},
    {4, "IncludeInferiors draws through all inferiors, including grandchildren", grandchild, 0},
    {5, "XCopyArea from a window with IncludeInferiors copies the contents of its children", copy_include, 0},
    {6, "Setting ClipByChildren after IncludeInferiors clips by children again", clip_line, 0},
};

XTS_SCRIPT("XSetSubwindowMode", "gc", tests)

/* XCreateColormap: CreateColormap (X11 protocol §CreateColormap: for
 * StaticGray, StaticColor and TrueColor alloc must be AllocNone; AllocAll
 * on a dynamic class makes every entry writable). */
#include "xts.h"

static void truecolor_none(xts_ctx *t)
{
    Colormap c = xts_colormap(t, TrueColor, AllocNone);
    XColor col = {.red = xts_hw16(0x12), .green = xts_hw16(0x34), .blue = xts_hw16(0x56)};
    xts_check(t, XAllocColor(t->dpy, c, &col), "XAllocColor failed on a new TrueColor colormap");
    xts_check(t, col.pixel == 0x123456, "pixel 0x%lx, want 0x123456", col.pixel);
}

static void truecolor_all(xts_ctx *t)
{
    xts_expect_error_begin(t);
    xts_colormap(t, TrueColor, AllocAll);
    int e = xts_expect_error_end(t);
    xts_check(t, e == BadMatch, "AllocAll on TrueColor gave error %d, want BadMatch", e);
}

static void direct_all(xts_ctx *t)
{
    Colormap c = xts_colormap(t, DirectColor, AllocAll);
    XColor col = {.pixel = 0x0a0b0c, .red = xts_hw16(0x80), .green = xts_hw16(0x40), .blue = xts_hw16(0x20),
                  .flags = DoRed | DoGreen | DoBlue};
    XStoreColor(t->dpy, c, &col);
    xts_sync(t);
    XColor q = {.pixel = 0x0a0b0c};
    XQueryColor(t->dpy, c, &q);
    xts_check(t, q.red == xts_hw16(0x80) && q.green == xts_hw16(0x40) && q.blue == xts_hw16(0x20),
              "stored colour reads back %04x %04x %04x", q.red, q.green, q.blue);
}

static void direct_none_access(xts_ctx *t)
{
    Colormap c = xts_colormap(t, DirectColor, AllocNone);
    XColor col = {.pixel = 0x050505, .red = 1, .green = 2, .blue = 3, .flags = DoRed | DoGreen | DoBlue};
    xts_expect_error_begin(t);
    XStoreColor(t->dpy, c, &col);
    int e = xts_expect_error_end(t);
    xts_check(t, e == BadAccess, "storing into an unallocated cell gave error %d, want BadAccess", e);
}

static void bad_alloc_value(xts_ctx *t)
{
    xts_expect_error_begin(t);
    XCreateColormap(t->dpy, t->root, t->vis, 7);
    int e = xts_expect_error_end(t);
    xts_check(t, e == BadValue, "alloc 7 gave error %d, want BadValue", e);
}

static void freed(xts_ctx *t)
{
    Colormap c = xts_colormap(t, TrueColor, AllocNone);
    XFreeColormap(t->dpy, c);
    XColor q = {.pixel = 0};
    xts_expect_error_begin(t);
    XQueryColor(t->dpy, c, &q);
    int e = xts_expect_error_end(t);
    xts_check(t, e == BadColor, "query of a freed colormap gave error %d, want BadColor", e);
}

static void window_colormap(xts_ctx *t)
{
    Colormap c = xts_colormap(t, TrueColor, AllocNone);
    XSetWindowColormap(t->dpy, t->win, c);
    XWindowAttributes wa;
    XGetWindowAttributes(t->dpy, t->win, &wa);
    xts_check(t, wa.colormap == c, "window colormap 0x%lx, want 0x%lx", wa.colormap, c);
}

/* 8-bit: AllocAll on a dynamic class makes all 256 cells writable; on a
 * static class it is a Match error. */
static void allocall8(xts_ctx *t)
{
    Visual *v = xts_visual8(t, t->param);
    bool dynamic = t->param == PseudoColor || t->param == GrayScale;
    xts_expect_error_begin(t);
    Colormap c = XCreateColormap(t->dpy, t->root, v, AllocAll);
    int e = xts_expect_error_end(t);
    if (!dynamic) {
        xts_check(t, e == BadMatch, "AllocAll on a static class: error %d, want BadMatch", e);
        return;
    }
    xts_check(t, e == 0, "AllocAll gave error %d", e);
    XColor x = {.pixel = 255, .red = 0x4000, .green = 0x4000, .blue = 0x4000, .flags = DoRed | DoGreen | DoBlue};
    XStoreColor(t->dpy, c, &x);
    x.pixel = 0;
    XStoreColor(t->dpy, c, &x);
    xts_sync(t);
}

static const xts_assertion tests[] = {
    {1, "A TrueColor colormap created AllocNone allocates colours by the visual's masks", truecolor_none, 0},
    {2, "AllocAll on a TrueColor visual gives BadMatch", truecolor_all, 0},
    {3, "AllocAll on a DirectColor visual makes every entry writable", direct_all, 0},
    {4, "On a DirectColor colormap created AllocNone, storing into an unallocated entry gives BadAccess", direct_none_access, 0},
    {5, "An alloc value other than AllocNone/AllocAll gives BadValue", bad_alloc_value, 0},
    {6, "A freed colormap id gives BadColor", freed, 0},
    {7, "A created colormap can be set as a window's colormap attribute", window_colormap, 0},
    {8, "XCreateColormap AllocAll on the 8-bit PseudoColor visual makes cells 0 and 255 writable", allocall8, PseudoColor, XTS_ANY_DEPTH},
    {9, "XCreateColormap AllocAll on the 8-bit GrayScale visual makes cells 0 and 255 writable", allocall8, GrayScale, XTS_ANY_DEPTH},
    {10, "XCreateColormap AllocAll on the 8-bit StaticColor visual is a Match error", allocall8, StaticColor, XTS_ANY_DEPTH},
    {11, "XCreateColormap AllocAll on the 8-bit StaticGray visual is a Match error", allocall8, StaticGray, XTS_ANY_DEPTH},
};

XTS_SCRIPT("XCreateColormap", "colormap", tests)

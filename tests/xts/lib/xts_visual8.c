/* xts_visual8.c: the 8-bit visuals for the 8-bit assertions (PseudoColor,
 * GrayScale, StaticColor, StaticGray).  Looked for, never assumed: a
 * screen without the class makes the assertion UNSUPPORTED.  The same
 * calls serve a screen whose default visual is 8-bit (the stock Xvfb at
 * depth 8) and one whose 8-bit visuals sit beside a 24-bit root (Xtitan).
 */
#include "xts.h"

Visual *xts_visual8(xts_ctx *t, int class)
{
    XVisualInfo vi;
    if (t->depth == 8 && t->vis->class == class)
        return t->vis;
    if (!XMatchVisualInfo(t->dpy, t->scr, 8, class, &vi))
        xts_unsupported(t, "no depth-8 visual of class %d on this screen", class);
    return vi.visual;
}

Window xts_window8(xts_ctx *t, int class, int x, int y, int w, int h,
                   unsigned long bg)
{
    Visual *v = xts_visual8(t, class);
    XSetWindowAttributes a;
    a.colormap = XCreateColormap(t->dpy, t->root, v, AllocNone);
    a.background_pixel = bg;
    a.border_pixel = 0;
    a.override_redirect = True;
    a.event_mask = ExposureMask | StructureNotifyMask;
    a.backing_store = NotUseful;
    Window win = XCreateWindow(t->dpy, t->win, x, y, (unsigned)w, (unsigned)h, 0, 8, InputOutput, v,
                               CWColormap | CWBackPixel | CWBorderPixel | CWOverrideRedirect | CWEventMask |
                                   CWBackingStore,
                               &a);
    xts_map_wait(t, win);
    return win;
}

Colormap xts_window_colormap(xts_ctx *t, Window w)
{
    XWindowAttributes wa;
    if (!XGetWindowAttributes(t->dpy, w, &wa))
        xts_fail(t, "XGetWindowAttributes of 0x%lx failed", w);
    return wa.colormap;
}

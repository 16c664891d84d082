/* xts_dbe.c: the DOUBLE-BUFFER extension for the Xdbe* scripts: its
 * presence (UNSUPPORTED without it), whether a visual is double-buffered,
 * and a mapped window of a visual to double-buffer. */
#include "xts.h"

#include <X11/extensions/Xdbe.h>

void xts_need_dbe(xts_ctx *t)
{
    int major, minor;
    if (!XdbeQueryExtension(t->dpy, &major, &minor))
        xts_unsupported(t, "no DOUBLE-BUFFER extension");
}

bool xts_dbe_visual(xts_ctx *t, VisualID id)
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

Window xts_dbe_window(xts_ctx *t, Visual *v, int depth, int w, int h, unsigned long bg)
{
    XSetWindowAttributes a;
    a.background_pixel = bg;
    a.border_pixel = 0;
    a.override_redirect = True;
    a.event_mask = ExposureMask | StructureNotifyMask;
    a.colormap = v == t->vis ? DefaultColormap(t->dpy, t->scr) : XCreateColormap(t->dpy, t->root, v, AllocNone);
    Window win = XCreateWindow(t->dpy, t->win, 20, 20, (unsigned)w, (unsigned)h, 0, depth, InputOutput, v,
                               CWBackPixel | CWBorderPixel | CWOverrideRedirect | CWEventMask | CWColormap, &a);
    xts_map_wait(t, win);
    return win;
}

/* xts_colormap.c: visuals and colormaps for the colormap scripts.  The
 * DirectColor visual is looked for rather than assumed: where the server
 * under test offers none, its assertions are UNSUPPORTED. */
#include "xts.h"

Visual *xts_visual(xts_ctx *t, int class)
{
    XVisualInfo vi;
    if (t->vis->class == class)
        return t->vis;
    if (!XMatchVisualInfo(t->dpy, t->scr, t->depth, class, &vi))
        xts_unsupported(t, "no depth-%d visual of class %d on this screen", t->depth, class);
    return vi.visual;
}

Colormap xts_colormap(xts_ctx *t, int class, int alloc)
{
    return XCreateColormap(t->dpy, t->root, xts_visual(t, class), alloc);
}

unsigned short xts_hw16(unsigned v8) { return (unsigned short)(v8 * 257); }

/* XdbeGetVisualInfo (DOUBLE-BUFFER 1.0: for each screen asked for, or
 * every screen when none is, the visuals that support double-buffering
 * with their depth and performance hint). Checked against the core
 * visual list: every listed visual exists on the screen with that depth.
 * The 8-bit assertions are UNSUPPORTED where the screen has no 8-bit
 * visual of the class. */
#include "xts.h"

#include <X11/extensions/Xdbe.h>

static void all_exist(xts_ctx *t)
{
    xts_need_dbe(t);
    int n = 0;
    XdbeScreenVisualInfo *s = XdbeGetVisualInfo(t->dpy, NULL, &n);
    xts_check(t, s && n == ScreenCount(t->dpy), "%d screens listed, the display has %d", n, ScreenCount(t->dpy));
    for (int i = 0; i < s[0].count; i++) {
        XVisualInfo tmpl = {.visualid = s[0].visinfo[i].visual, .screen = t->scr}, *vi;
        int k = 0;
        vi = XGetVisualInfo(t->dpy, VisualIDMask | VisualScreenMask, &tmpl, &k);
        xts_check(t, vi && k == 1 && vi->depth == s[0].visinfo[i].depth,
                  "listed visual 0x%lx depth %d: %s", s[0].visinfo[i].visual, s[0].visinfo[i].depth,
                  vi ? "the screen has it with another depth" : "not a visual of the screen");
        XFree(vi);
    }
    XdbeFreeVisualInfo(s);
}

static void by_drawable(xts_ctx *t)
{
    xts_need_dbe(t);
    int n = 1;
    Drawable d = t->win;
    XdbeScreenVisualInfo *s = XdbeGetVisualInfo(t->dpy, &d, &n);
    xts_check(t, s && n == 1 && s->count > 0, "no visuals listed for the test window's screen");
    XdbeFreeVisualInfo(s);
}

static void listed8(xts_ctx *t)
{
    xts_need_dbe(t);
    Visual *v = xts_visual8(t, t->param);
    int n = 1;
    Drawable scr = t->root;
    XdbeScreenVisualInfo *s = XdbeGetVisualInfo(t->dpy, &scr, &n);
    int depth = -1;
    for (int i = 0; s && i < s->count; i++)
        if (s->visinfo[i].visual == XVisualIDFromVisual(v))
            depth = s->visinfo[i].depth;
    if (s)
        XdbeFreeVisualInfo(s);
    xts_check(t, depth == 8, "the 8-bit visual 0x%lx is %s", XVisualIDFromVisual(v),
              depth < 0 ? "not listed" : "listed with another depth");
}

static const xts_assertion tests[] = {
    {1, "XdbeGetVisualInfo with no screens lists every screen; each listed visual is one of the screen's, of that depth",
     all_exist, 0, XTS_ANY_DEPTH},
    {2, "XdbeGetVisualInfo of a window lists the double-buffered visuals of its screen", by_drawable, 0, XTS_ANY_DEPTH},
    {3, "The 8-bit PseudoColor visual is double-buffered with depth 8", listed8, PseudoColor, XTS_ANY_DEPTH},
    {4, "The 8-bit GrayScale visual is double-buffered with depth 8", listed8, GrayScale, XTS_ANY_DEPTH},
    {5, "The 8-bit StaticColor visual is double-buffered with depth 8", listed8, StaticColor, XTS_ANY_DEPTH},
    {6, "The 8-bit StaticGray visual is double-buffered with depth 8", listed8, StaticGray, XTS_ANY_DEPTH},
};

XTS_SCRIPT("XdbeGetVisualInfo", "window", tests)

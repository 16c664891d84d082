/* XInstallColormap: InstallColormap (X11 protocol §InstallColormap: the
 * map becomes installed; if it was not already, ColormapNotify with state
 * Installed goes to every window with that colormap; maps uninstalled to
 * make room get ColormapNotify with state Uninstalled). */
#include "xts.h"

static bool installed(xts_ctx *t, Colormap c)
{
    int n;
    Colormap *l = XListInstalledColormaps(t->dpy, t->root, &n);
    bool hit = false;
    for (int i = 0; i < n; i++)
        hit |= l[i] == c;
    XFree(l);
    return hit;
}

static void restore(xts_ctx *t)
{
    XInstallColormap(t->dpy, DefaultColormap(t->dpy, t->scr));
    xts_sync(t);
}

static void listed(xts_ctx *t)
{
    Colormap c = xts_colormap(t, TrueColor, AllocNone);
    XInstallColormap(t->dpy, c);
    bool ok = installed(t, c);
    restore(t);
    xts_check(t, ok, "installed colormap not in XListInstalledColormaps");
}

static void notify(xts_ctx *t)
{
    Colormap c = xts_colormap(t, TrueColor, AllocNone);
    Window w = xts_window(t, t->win, 0, 0, 10, 10, 0);
    XSetWindowColormap(t->dpy, w, c);
    XSelectInput(t->dpy, w, ColormapChangeMask);
    xts_drain(t);
    XInstallColormap(t->dpy, c);
    XEvent ev;
    bool got = xts_wait_event(t, w, ColormapNotify, &ev, 2000);
    restore(t);
    xts_check(t, got, "no ColormapNotify after installing the window's colormap");
    xts_check(t, ev.xcolormap.colormap == c && ev.xcolormap.state == ColormapInstalled && !ev.xcolormap.new,
              "ColormapNotify colormap 0x%lx state %d new %d", ev.xcolormap.colormap, ev.xcolormap.state,
              ev.xcolormap.new);
}

static void default_listed(xts_ctx *t)
{
    restore(t);
    xts_check(t, installed(t, DefaultColormap(t->dpy, t->scr)), "the default colormap is not installed after installing it");
}

static void already(xts_ctx *t)
{
    Colormap c = xts_colormap(t, TrueColor, AllocNone);
    Window w = xts_window(t, t->win, 0, 0, 10, 10, 0);
    XSetWindowColormap(t->dpy, w, c);
    XInstallColormap(t->dpy, c);
    xts_sync(t);
    XSelectInput(t->dpy, w, ColormapChangeMask);
    xts_drain(t);
    XInstallColormap(t->dpy, c);
    XEvent ev;
    bool got = xts_wait_event(t, w, ColormapNotify, &ev, 300);
    restore(t);
    xts_check(t, !got, "ColormapNotify after installing an already installed colormap");
}

static void uninstall_other(xts_ctx *t)
{
    if (MaxCmapsOfScreen(ScreenOfDisplay(t->dpy, t->scr)) != 1)
        xts_unsupported(t, "the screen can install %d maps at once; this needs exactly 1",
                        MaxCmapsOfScreen(ScreenOfDisplay(t->dpy, t->scr)));
    restore(t);
    Colormap c = xts_colormap(t, TrueColor, AllocNone);
    XSelectInput(t->dpy, t->win, ColormapChangeMask);
    xts_drain(t);
    XInstallColormap(t->dpy, c);
    XEvent ev;
    bool got = xts_wait_event(t, t->win, ColormapNotify, &ev, 2000);
    restore(t);
    xts_check(t, got && ev.xcolormap.state == ColormapUninstalled,
              "no ColormapNotify(Uninstalled) for a window of the default map displaced by a new one");
}

/* 8-bit: an 8-bit map installed is listed and its windows hear of it;
 * uninstalled, they hear that too. */
static void install8(xts_ctx *t)
{
    Window w = xts_window8(t, t->param, 0, 0, 10, 10, 0);
    Colormap c = xts_window_colormap(t, w);
    XEvent ev;
    XSelectInput(t->dpy, w, ColormapChangeMask);
    xts_drain(t);
    XInstallColormap(t->dpy, c);
    xts_sync(t);
    bool listed = installed(t, c);
    bool got = xts_wait_event(t, w, ColormapNotify, &ev, 2000);
    xts_check(t, listed, "the installed 8-bit map is not listed");
    xts_check(t, got && ev.xcolormap.colormap == c && ev.xcolormap.state == ColormapInstalled && !ev.xcolormap.new,
              "no ColormapNotify(Installed) for the 8-bit map");
    xts_drain(t);
    XUninstallColormap(t->dpy, c);
    xts_sync(t);
    got = xts_wait_event(t, w, ColormapNotify, &ev, 2000);
    listed = installed(t, c);
    restore(t);
    xts_check(t, got && ev.xcolormap.state == ColormapUninstalled, "no ColormapNotify(Uninstalled) for the 8-bit map");
    xts_check(t, !listed, "the uninstalled 8-bit map is still listed");
}

static const xts_assertion tests[] = {
    {1, "An installed colormap is in the list of installed colormaps", listed, 0},
    {2, "Installing a colormap sends ColormapNotify (state Installed, new False) to windows with that colormap", notify, 0},
    {3, "After installing the default colormap it is listed as installed", default_listed, 0},
    {4, "Installing an already installed colormap generates no ColormapNotify", already, 0},
    {5, "With one installable map, installing another uninstalls the old one: ColormapNotify(Uninstalled) to its windows", uninstall_other, 0},
    {6, "An 8-bit PseudoColor map installed is listed and its windows get ColormapNotify(Installed), then Uninstalled", install8, PseudoColor, XTS_ANY_DEPTH},
    {7, "An 8-bit GrayScale map installed is listed and its windows get ColormapNotify(Installed), then Uninstalled", install8, GrayScale, XTS_ANY_DEPTH},
    {8, "An 8-bit StaticColor map installed is listed and its windows get ColormapNotify(Installed), then Uninstalled", install8, StaticColor, XTS_ANY_DEPTH},
    {9, "An 8-bit StaticGray map installed is listed and its windows get ColormapNotify(Installed), then Uninstalled", install8, StaticGray, XTS_ANY_DEPTH},
};

XTS_SCRIPT("XInstallColormap", "colormap", tests)

/*
 * cmap: the 8-bit category's colormap requests (X11 protocol: the
 * colormap requests; §4.2 pseudo colour and §3's RAMDAC tables on the
 * board). They work on the seed's colormap (PseudoColor, all cells free
 * at the start) and on maps of the other 8-bit classes: AllocColor,
 * AllocNamedColor, LookupColor, AllocColorCells, StoreColors,
 * QueryColors, FreeColors, InstallColormap and UninstallColormap. What a server answers (status, pixels, masks, the
 * colours it resolved or holds) and every X error go into the op's
 * digest; the pixels allocated are drawn with (a rectangle in the op's
 * drawable), so the images depend on the allocation too. The requests'
 * arguments come from the random stream alone, never from an answer,
 * so a cell that is not writable gives both servers the same error.
 * Not compared: ListInstalledColormaps (the stock Xvfb installs one map,
 * Xtitan five: MaxInstalledMaps differs on purpose). Not sent:
 * AllocColorPlanes, whose cells the dix's FreeColormap later reads after
 * freeing them (valgrind on Debian's Xvfb 21.1.7: "Invalid read of size
 * 2 in FreeColormap", block allocated by AllocColorPlanes): both servers
 * share that code and died of the heap corruption a few requests later.
 * AllocColor and AllocNamedColor go to a GrayScale map of the seed: on
 * the stock Xvfb at depth 8 PseudoColor is the root visual, and the dix
 * starts a PseudoColor map's search for a free cell at the pixel the
 * colour has in the default map (FindColorInRootCmap: "red" went to cell
 * 49 of a new map there, to cell 0 on Xtitan, whose 8-bit PseudoColor is
 * not the root visual): a pixel choice the protocol leaves open.
 */
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "xdiff.h"

static const char *const color_names[] = {
	"red", "navy", "DarkSlateGray", "papaya whip", "gray50", "#1a2b3c", "rgb:80/40/c0",
	"no such colour", "white", "black",
};
#define NNAMES (int)(sizeof color_names / sizeof color_names[0])

/* Appends to the op's description, never past len. */
static void say(char *desc, size_t len, size_t *o, const char *fmt, ...)
{
	if (*o + 1 >= len)
		return;
	va_list ap;
	va_start(ap, fmt);
	int n = vsnprintf(desc + *o, len - *o, fmt, ap);
	va_end(ap);
	if (n > 0)
		*o += (size_t)n;
	if (*o >= len)
		*o = len - 1;
}

static void fold_color(xd_target *t, const XColor *c)
{
	xd_log_fold(t, (uint64_t)c->pixel << 48 ^ (uint64_t)c->red << 32 ^ (uint64_t)c->green << 16 ^ c->blue);
}

/* A rectangle of pixel in dst with GC g, its foreground then restored. */
static void draw_with(xd_target *t, xd_rng *r, int dst, int dw, int dh, int g, unsigned long pixel,
		      char *desc, size_t len, size_t *o)
{
	int x = xd_range(r, -10, dw), y = xd_range(r, -10, dh);
	int w = xd_range(r, 1, 60), h = xd_range(r, 1, 50);
	XSetForeground(t->dpy, t->gc[g], pixel);
	XFillRectangle(t->dpy, t->draw[dst], t->gc[g], x, y, (unsigned)w, (unsigned)h);
	XSetForeground(t->dpy, t->gc[g], t->m.gc[g].fg);
	say(desc, len, o, ", if allocated: PolyFillRectangle %s %dx%d+%d+%d gc%d",
			       xd_draw_name(dst), w, h, x, y, g);
}

static unsigned short channel(xd_rng *r)
{
	static const unsigned short special[] = { 0, 0xffff, 0x8000, 0x7fff, 0x0101 };
	return xd_chance(r, 25) ? special[xd_range(r, 0, 4)] : (unsigned short)xd_u32(r);
}

/* A pixel to name: mostly in range, sometimes past the map. */
static unsigned long some_pixel(xd_rng *r)
{
	return xd_chance(r, 95) ? (unsigned long)xd_range(r, 0, 255) : (unsigned long)xd_range(r, 256, 4096);
}

static void query(xd_target *t, xd_rng *r, Colormap cm, char *desc, size_t len, size_t *o)
{
	XColor c[8];
	int n = xd_range(r, 1, 8);
	say(desc, len, o, " QueryColors n=%d:", n);
	for (int i = 0; i < n; i++) {
		memset(&c[i], 0, sizeof c[i]);
		c[i].pixel = some_pixel(r);
		say(desc, len, o, " %lu", c[i].pixel);
	}
	XQueryColors(t->dpy, cm, c, n);
	XSync(t->dpy, False);
	for (int i = 0; i < n; i++)
		fold_color(t, &c[i]);
}

/* A map of another 8-bit class: its contents (static classes: the
 * server's), a colour resolved in it, and freed again. */
static void other_class(xd_target *t, xd_rng *r, char *desc, size_t len, size_t *o)
{
	/* not PseudoColor: the root visual on one server (see the header) */
	static const int classes[] = { StaticGray, GrayScale, StaticColor };
	static const char *const names[] = { "StaticGray", "GrayScale", "StaticColor" };
	int k = xd_range(r, 0, 2);
	XVisualInfo vi;
	say(desc, len, o, "CreateColormap %s AllocNone,", names[k]);
	if (!XMatchVisualInfo(t->dpy, t->screen, 8, classes[k], &vi)) {
		xd_log_fold(t, 0xbad00 + (uint64_t)k);
		return;
	}
	Colormap cm = XCreateColormap(t->dpy, t->root, vi.visual, AllocNone);
	query(t, r, cm, desc, len, o);
	XColor c = { .red = channel(r), .green = channel(r), .blue = channel(r), .flags = DoRed | DoGreen | DoBlue };
	say(desc, len, o, " AllocColor (%04x,%04x,%04x), FreeColormap", c.red, c.green,
			       c.blue);
	Status s = XAllocColor(t->dpy, cm, &c);
	xd_log_fold(t, s);
	if (s)
		fold_color(t, &c);
	XFreeColormap(t->dpy, cm);
}

void xd_cmap_op(xd_target *t, xd_rng *r, int dst, int dw, int dh, int g, char *desc, size_t len)
{
	Display *d = t->dpy;
	Colormap cm = t->cmap;
	size_t o = 0;
	desc[0] = 0;
	if (dst == XD_BITMAP) /* the op's drawable must have the GC's depth */
		dst = 0, dw = t->m.win[0].w, dh = t->m.win[0].h;
	switch (xd_range(r, 0, 9)) {
	case 0:
	case 1: {
		XColor c = { .red = channel(r), .green = channel(r), .blue = channel(r) };
		say(desc, len, &o, "AllocColor GrayScale map (%04x,%04x,%04x)", c.red, c.green, c.blue);
		Status s = XAllocColor(d, t->cmap_gray, &c);
		xd_log_fold(t, s);
		if (s)
			fold_color(t, &c);
		draw_with(t, r, dst, dw, dh, g, s ? c.pixel : 0, desc, len, &o);
		break;
	}
	case 2: {
		XColor scr, exact;
		const char *name = color_names[xd_range(r, 0, NNAMES - 1)];
		say(desc, len, &o, "AllocNamedColor GrayScale map \"%s\"", name);
		memset(&scr, 0, sizeof scr);
		memset(&exact, 0, sizeof exact);
		Status s = XAllocNamedColor(d, t->cmap_gray, name, &scr, &exact);
		xd_log_fold(t, s);
		if (s)
			fold_color(t, &scr), fold_color(t, &exact);
		draw_with(t, r, dst, dw, dh, g, s ? scr.pixel : 0, desc, len, &o);
		break;
	}
	case 3: {
		XColor scr, exact;
		const char *name = color_names[xd_range(r, 0, NNAMES - 1)];
		say(desc, len, &o, "LookupColor \"%s\"", name);
		memset(&scr, 0, sizeof scr);
		memset(&exact, 0, sizeof exact);
		Status s = XLookupColor(d, cm, name, &exact, &scr);
		xd_log_fold(t, s);
		if (s)
			fold_color(t, &scr), fold_color(t, &exact);
		break;
	}
	case 4: {
		unsigned long masks[2], pixels[6];
		Bool contig = xd_chance(r, 50);
		int np = xd_range(r, 0, 2), n = xd_range(r, 1, 6);
		say(desc, len, &o, "AllocColorCells contig=%d planes=%d pixels=%d", contig, np, n);
		Status s = XAllocColorCells(d, cm, contig, masks, (unsigned)np, pixels, (unsigned)n);
		xd_log_fold(t, s);
		for (int i = 0; s && i < np; i++)
			xd_log_fold(t, masks[i]);
		for (int i = 0; s && i < n; i++)
			xd_log_fold(t, pixels[i]);
		draw_with(t, r, dst, dw, dh, g, s ? pixels[0] : 0, desc, len, &o);
		break;
	}
	case 5: /* not AllocColorPlanes: see the header */
		say(desc, len, &o, "QueryColors of the seed's map:");
		query(t, r, cm, desc, len, &o);
		break;
	case 6: {
		XColor c[6];
		int n = xd_range(r, 1, 6);
		say(desc, len, &o, "StoreColors n=%d:", n);
		for (int i = 0; i < n; i++) {
			c[i].pixel = some_pixel(r);
			c[i].red = channel(r), c[i].green = channel(r), c[i].blue = channel(r);
			c[i].flags = (char)xd_range(r, 0, 7);
			say(desc, len, &o, " %lu=(%04x,%04x,%04x)/%d", c[i].pixel, c[i].red,
					      c[i].green, c[i].blue, c[i].flags);
		}
		XStoreColors(d, cm, c, n);
		query(t, r, cm, desc, len, &o);
		break;
	}
	case 7: {
		unsigned long px[4];
		int n = xd_range(r, 1, 4);
		say(desc, len, &o, "FreeColors n=%d:", n);
		for (int i = 0; i < n; i++) {
			px[i] = some_pixel(r);
			say(desc, len, &o, " %lu", px[i]);
		}
		XFreeColors(d, cm, px, n, 0);
		break;
	}
	case 8:
		if (xd_chance(r, 60)) {
			say(desc, len, &o, "InstallColormap");
			XInstallColormap(d, cm);
		} else {
			say(desc, len, &o, "UninstallColormap");
			XUninstallColormap(d, cm);
		}
		query(t, r, cm, desc, len, &o);
		break;
	default:
		other_class(t, r, desc, len, &o);
		break;
	}
}

/*
 * tests/video: colormaps on the RAMDACs' tables (§3, §4.4). Windows of
 * every visual class the screen offers at depths 8 and 24, each with its
 * own colormap (more maps than MaxInstalledMaps), drawn with one 4x4 cell
 * per pixel value; then maps are installed and uninstalled in several
 * orders, and colours stored, and after every step the client checks:
 *
 *   - XListInstalledColormaps against a model of the protocol's rules
 *     (at most MaxInstalledMaps installed, the least recently installed
 *     evicted, uninstalling a map puts the default map back);
 *   - the ColormapNotify events each window got (one per change of its
 *     map's installed state, with that state, none otherwise);
 *   - XQueryColors after XStoreColors, and the windows' pixel values
 *     (XGetImage) as drawn, unchanged by any colormap operation;
 *   - with --monitor XWDFILE (Xtitan's -fbdir image): every cell of every
 *     window and its border on the monitor, after the next refresh,
 *     against the colour
 *     the RAMDAC table the window's Id selects holds: its own map's when
 *     installed, else whatever the table it last used was loaded with.
 *     This part models Xtitan's table allocation (ddx/titan_cmap.c: first
 *     free table, else the least recently installed map's).
 *
 * Last, RENDER on an 8-bit window: drawn without an error on both servers
 * (tests/render/render8_client compares the pixels with Xvfb's).
 *
 * The protocol checks pass on the stock Xvfb too (at depth 8 there,
 * MaxInstalledMaps 1). Prints PASS/FAIL lines and "N passed, N failed".
 *
 *   vidclient DISPLAY [--monitor XWDFILE] [--steps N]
 */
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/XWDFile.h>
#include <X11/extensions/Xrender.h>
#include <arpa/inet.h>
#include <fcntl.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#define MAXW 10
#define CELL 4
#define SIDE (16 * CELL)
#define NTAB 5
#define BW 3       /* border width */
#define BORDER 90  /* the border's pixel value (index) */

static Display *dpy;
static int npass, nfail;

static void check(int ok, const char *what)
{
	if (ok)
		npass++;
	else
		nfail++;
	printf("%s %s\n", ok ? "PASS" : "FAIL", what);
	fflush(stdout);
}

typedef struct {
	int class, depth;
	Visual *vis;
	Window win;
	Colormap map;
	uint32_t rgb[256];  /* the map's colours, 8 bits a channel */
	int gx, gy;
} vwin;

static vwin W[MAXW];
static int nw;
static Colormap defmap;

/* ---- the protocol model: installed maps in order of installation ---- */
static int cap;
static Colormap inst[64];
static int ninst;

static int installed(Colormap m)
{
	for (int i = 0; i < ninst; i++)
		if (inst[i] == m)
			return 1;
	return 0;
}

static void model_remove(Colormap m)
{
	for (int i = 0; i < ninst; i++)
		if (inst[i] == m) {
			memmove(inst + i, inst + i + 1,
				(size_t)(ninst - i - 1) * sizeof(*inst));
			ninst--;
			return;
		}
}

/* ---- Xtitan's tables (monitor model) ---- */
static Colormap tab_map[NTAB];
static unsigned long tab_stamp[NTAB], clk;
static uint32_t tab_rgb[NTAB][256];
static int win_tab[MAXW];

static int table_of(Colormap m)
{
	for (int t = 0; t < NTAB; t++)
		if (tab_map[t] == m && m)
			return t;
	return -1;
}

static uint32_t *colours_of(Colormap m)
{
	static uint32_t ident[256];

	for (int i = 0; i < nw; i++)
		if (W[i].map == m)
			return W[i].rgb;
	for (int i = 0; i < 256; i++)
		ident[i] = (uint32_t)i * 0x010101u; /* the default TrueColor */
	return ident;
}

static void tables_install(Colormap m)
{
	int t = table_of(m), lru = 0;

	if (t >= 0) {
		tab_stamp[t] = ++clk;
		return;
	}
	for (t = 0; t < NTAB; t++) {
		if (!tab_map[t])
			break;
		if (tab_stamp[t] < tab_stamp[lru])
			lru = t;
	}
	if (t == NTAB)
		t = lru;
	tab_map[t] = m;
	tab_stamp[t] = ++clk;
	memcpy(tab_rgb[t], colours_of(m), sizeof(tab_rgb[t]));
}

static void retarget(void)
{
	for (int i = 0; i < nw; i++) {
		int t = table_of(W[i].map);

		if (t >= 0)
			win_tab[i] = t;
	}
}

static void model_install(Colormap m)
{
	if (installed(m)) {
		model_remove(m);
		inst[ninst++] = m;
	} else {
		if (ninst == cap)
			model_remove(inst[0]);
		inst[ninst++] = m;
	}
	tables_install(m);
	retarget();
}

static void model_uninstall(Colormap m)
{
	int t = table_of(m);

	if (!installed(m) || m == defmap)
		return;
	model_remove(m);
	if (t >= 0)
		tab_map[t] = 0;
	if (!installed(defmap))
		model_install(defmap);
	else
		retarget();
}

/* ---- windows ---- */

static uint32_t formula(int k, int p)
{
	unsigned r = (unsigned)(p * 7 + k * 37) & 0xff;
	unsigned g = (unsigned)(255 - p + k * 11) & 0xff;
	unsigned b = (unsigned)((p ^ (k * 29)) * 3) & 0xff;

	return r << 16 | g << 8 | b;
}

static unsigned long pixel_of(const vwin *v, int p)
{
	return v->depth == 8 ? (unsigned long)p
			     : (unsigned long)p * 0x010101ul;
}

static void store_all(vwin *v, int k)
{
	XColor c[256];

	for (int p = 0; p < 256; p++) {
		uint32_t rgb = formula(k, p);

		c[p].pixel = pixel_of(v, p);
		c[p].red = (unsigned short)((rgb >> 16) * 257);
		c[p].green = (unsigned short)(((rgb >> 8) & 0xff) * 257);
		c[p].blue = (unsigned short)((rgb & 0xff) * 257);
		c[p].flags = DoRed | DoGreen | DoBlue;
	}
	XStoreColors(dpy, v->map, c, 256);
}

/* The map's colours as the server holds them (XQueryColors). */
static void query_all(vwin *v, uint32_t *out)
{
	XColor c[256];

	for (int p = 0; p < 256; p++)
		c[p].pixel = pixel_of(v, p);
	XQueryColors(dpy, v->map, c, 256);
	for (int p = 0; p < 256; p++)
		out[p] = (uint32_t)(c[p].red >> 8) << 16 |
			 (uint32_t)(c[p].green >> 8) << 8 | (c[p].blue >> 8);
}

static void add_window(int class, int depth)
{
	XVisualInfo vi;
	XSetWindowAttributes a;
	vwin *v = &W[nw];
	GC gc;
	char what[160];
	int dynamic = class == PseudoColor || class == GrayScale ||
		      class == DirectColor;

	if (nw == MAXW || !XMatchVisualInfo(dpy, DefaultScreen(dpy), depth,
					   class, &vi))
		return;
	v->class = class;
	v->depth = depth;
	v->vis = vi.visual;
	v->map = XCreateColormap(dpy, DefaultRootWindow(dpy), vi.visual,
				 dynamic ? AllocAll : AllocNone);
	if (dynamic)
		store_all(v, nw);
	query_all(v, v->rgb);
	if (dynamic) {
		int same = 1;

		for (int p = 0; p < 256; p++) {
			uint32_t f = formula(nw, p);

			/* GrayScale cells hold one intensity */
			if (class != GrayScale && v->rgb[p] != f)
				same = 0;
			if (class == GrayScale &&
			    (v->rgb[p] >> 16 != (v->rgb[p] & 0xff) ||
			     ((v->rgb[p] >> 8) & 0xff) != (v->rgb[p] & 0xff)))
				same = 0;
		}
		snprintf(what, sizeof(what), "window %d (%s depth %d): "
			 "XQueryColors returns the stored colours", nw,
			 class == PseudoColor ? "PseudoColor" :
			 class == GrayScale ? "GrayScale" : "DirectColor",
			 depth);
		check(same, what);
	}
	v->gx = 10 + (nw % 5) * (SIDE + 16);
	v->gy = 10 + (nw / 5) * (SIDE + 16);
	a.colormap = v->map;
	a.border_pixel = pixel_of(v, BORDER);
	a.background_pixel = 0;
	a.event_mask = ColormapChangeMask;
	v->win = XCreateWindow(dpy, DefaultRootWindow(dpy), v->gx - BW,
			       v->gy - BW, SIDE, SIDE, BW, depth, InputOutput,
			       vi.visual,
			       CWColormap | CWBorderPixel | CWBackPixel |
			       CWEventMask, &a);
	XMapWindow(dpy, v->win);
	gc = XCreateGC(dpy, v->win, 0, NULL);
	for (int p = 0; p < 256; p++) {
		XSetForeground(dpy, gc, pixel_of(v, p));
		XFillRectangle(dpy, v->win, gc, (p % 16) * CELL,
			       (p / 16) * CELL, CELL, CELL);
	}
	XFreeGC(dpy, gc);
	nw++;
}

static const char *class_name(int c)
{
	static const char *n[] = { "StaticGray", "GrayScale", "StaticColor",
				   "PseudoColor", "TrueColor", "DirectColor" };
	return c >= 0 && c <= 5 ? n[c] : "?";
}

/* XGetImage of each window: the values drawn. */
static void check_pixels(const char *when)
{
	for (int i = 0; i < nw; i++) {
		XImage *im = XGetImage(dpy, W[i].win, 0, 0, SIDE, SIDE,
				       AllPlanes, ZPixmap);
		int bad = -1;
		char what[200];

		for (int p = 0; im && p < 256 && bad < 0; p++)
			for (int dy = 0; dy < CELL; dy++)
				for (int dx = 0; dx < CELL; dx++)
					if (XGetPixel(im, (p % 16) * CELL + dx,
						      (p / 16) * CELL + dy) !=
					    pixel_of(&W[i], p))
						bad = p;
		snprintf(what, sizeof(what), "%s: window %d (%s) pixel values "
			 "as drawn%s", when, i, class_name(W[i].class),
			 im ? "" : " (GetImage failed)");
		if (bad >= 0)
			snprintf(what + strlen(what), sizeof(what) - strlen(what),
				 " (cell %d differs)", bad);
		check(im && bad < 0, what);
		if (im)
			XDestroyImage(im);
	}
}

/* ---- the monitor image (-fbdir's XWD file) ---- */
static const uint32_t *mon;
static int mon_w;

static int open_monitor(const char *path)
{
	int fd = open(path, O_RDONLY);
	struct stat st;
	XWDFileHeader h;
	void *base;

	if (fd < 0 || fstat(fd, &st) != 0 || read(fd, &h, sizeof(h)) !=
	    (ssize_t)sizeof(h))
		return 0;
	base = mmap(NULL, (size_t)st.st_size, PROT_READ, MAP_SHARED, fd, 0);
	close(fd);
	if (base == MAP_FAILED)
		return 0;
	mon_w = (int)ntohl(h.pixmap_width);
	mon = (const uint32_t *)((const char *)base + ntohl(h.header_size) +
				 ntohl(h.ncolors) * sz_XWDColor);
	return 1;
}

/* First cell whose monitor colour is not the model's, or -1; 256 is
 * the border (the window's own table too). */
static int monitor_diff(int i, uint32_t *got, uint32_t *want)
{
	int bx[4] = { -2, SIDE + 1, 10, 30 }, by[4] = { 10, 30, -2, SIDE + 1 };

	for (int k = 0; k < 4; k++) {
		int x = W[i].gx + bx[k], y = W[i].gy + by[k];
		uint32_t g = mon[(size_t)y * mon_w + x] & 0xffffff;
		uint32_t e = tab_rgb[win_tab[i]][BORDER];

		if (g != e) {
			*got = g;
			*want = e;
			return 256;
		}
	}
	for (int p = 0; p < 256; p++) {
		int x = W[i].gx + (p % 16) * CELL + 1;
		int y = W[i].gy + (p / 16) * CELL + 1;
		uint32_t g = mon[(size_t)y * mon_w + x] & 0xffffff;
		uint32_t e = tab_rgb[win_tab[i]][p];

		if (g != e) {
			*got = g;
			*want = e;
			return p;
		}
	}
	return -1;
}

static void check_monitor(const char *when)
{
	char what[256];
	int bad = -1, badw = 0;
	uint32_t got = 0, want = 0;

	if (!mon)
		return;
	/* at the next refresh: poll for up to a second */
	for (int tries = 0; tries < 50; tries++) {
		bad = -1;
		for (int i = 0; i < nw && bad < 0; i++)
			if ((bad = monitor_diff(i, &got, &want)) >= 0)
				badw = i;
		if (bad < 0)
			break;
		usleep(20000);
	}
	snprintf(what, sizeof(what), "%s: monitor image through the RAMDAC "
		 "tables", when);
	if (bad >= 0)
		snprintf(what + strlen(what), sizeof(what) - strlen(what),
			 " (window %d %s, cell %d%s: 0x%06x, table %d holds "
			 "0x%06x)", badw, class_name(W[badw].class), bad,
			 bad == 256 ? " (border)" : "", got,
			 win_tab[badw], want);
	check(bad < 0, what);
}

/* ---- steps ---- */

static void check_state(const char *when, const int *was)
{
	Colormap *l;
	int n, ok = 1;
	char what[256];

	XSync(dpy, False);
	l = XListInstalledColormaps(dpy, DefaultRootWindow(dpy), &n);
	if (n != ninst)
		ok = 0;
	for (int i = 0; i < n && ok; i++)
		if (!installed(l[i]))
			ok = 0;
	snprintf(what, sizeof(what), "%s: %d maps installed as the protocol "
		 "says (got %d)", when, ninst, n);
	check(ok, what);
	XFree(l);

	/* ColormapNotify: one per change of a window's map's state */
	{
		int got[MAXW], state[MAXW], bad = 0;
		XEvent ev;

		memset(got, 0, sizeof(got));
		while (XCheckTypedEvent(dpy, ColormapNotify, &ev))
			for (int i = 0; i < nw; i++)
				if (ev.xcolormap.window == W[i].win) {
					got[i]++;
					state[i] = ev.xcolormap.state;
					if (ev.xcolormap.new ||
					    ev.xcolormap.colormap != W[i].map)
						bad = 1;
				}
		for (int i = 0; i < nw; i++) {
			int now = installed(W[i].map);

			if (now != was[i] && (got[i] != 1 || state[i] !=
					      (now ? ColormapInstalled
						   : ColormapUninstalled)))
				bad = 1;
			if (now == was[i] && got[i])
				bad = 1;
		}
		snprintf(what, sizeof(what), "%s: ColormapNotify events",
			 when);
		check(!bad, what);
	}
	check_monitor(when);
}

static void step(int install, int i)
{
	int was[MAXW];
	char when[80];

	for (int k = 0; k < nw; k++)
		was[k] = installed(W[k].map);
	if (install) {
		XInstallColormap(dpy, W[i].map);
		model_install(W[i].map);
	} else {
		XUninstallColormap(dpy, W[i].map);
		model_uninstall(W[i].map);
	}
	snprintf(when, sizeof(when), "%s map %d (%s)",
		 install ? "install" : "uninstall", i, class_name(W[i].class));
	check_state(when, was);
}

/* StoreColors on map i: XQueryColors follows; the monitor follows at the
 * next refresh where the map is installed (no redraw of pixel memory). */
static void store_step(int i, int k)
{
	vwin *v = &W[i];
	uint32_t q[256];
	int t = table_of(v->map), was[MAXW], same = 1;
	char what[160];

	if (v->class != PseudoColor && v->class != DirectColor)
		return;
	for (int j = 0; j < nw; j++)
		was[j] = installed(W[j].map);
	store_all(v, k);
	query_all(v, q);
	for (int p = 0; p < 256; p++)
		if (q[p] != formula(k, p))
			same = 0;
	memcpy(v->rgb, q, sizeof(q));
	if (t >= 0)
		memcpy(tab_rgb[t], q, sizeof(q));
	snprintf(what, sizeof(what), "store colours in map %d (%s, %s): "
		 "XQueryColors", i, class_name(v->class),
		 t >= 0 ? "installed" : "not installed");
	check(same, what);
	snprintf(what, sizeof(what), "after storing in map %d", i);
	check_state(what, was);
}

static int render_err;

static int count_error(Display *d, XErrorEvent *e)
{
	(void)d;
	if (!render_err) /* the first: CreatePicture's, if any */
		render_err = e->error_code;
	return 0;
}

/* RENDER on an 8-bit window: both servers composite it (Xtitan as a host
 * fallback, ddx/titan_render8.c) without an error and go on serving. */
static void render_on_8bit(void)
{
	int ev, er;
	XRenderPictFormat *f;
	XRenderColor c = { 0xffff, 0, 0, 0xffff };
	int (*old)(Display *, XErrorEvent *);
	char what[160];

	if (!XRenderQueryExtension(dpy, &ev, &er) || W[0].depth != 8 ||
	    !(f = XRenderFindVisualFormat(dpy, W[0].vis)))
		return;
	old = XSetErrorHandler(count_error);
	Picture p = XRenderCreatePicture(dpy, W[0].win, f, 0, NULL);
	XRenderFillRectangle(dpy, PictOpSrc, p, &c, 0, 0, 8, 8);
	XSync(dpy, False);
	XSetErrorHandler(old);
	snprintf(what, sizeof(what), "RENDER on an 8-bit window: %s, the "
		 "server goes on serving",
		 render_err ? "an X error" : "drawn without an error");
	XImage *im = XGetImage(dpy, W[0].win, 0, 0, 1, 1, AllPlanes, ZPixmap);
	check(im != NULL && render_err == 0, what);
	if (im)
		XDestroyImage(im);
	if (!render_err)
		XRenderFreePicture(dpy, p);
}

int main(int argc, char **argv)
{
	const char *monpath = NULL;
	int steps = 40, was[MAXW] = { 0 };
	unsigned seed = 11;
	Colormap *l;
	int n;

	if (argc < 2) {
		fprintf(stderr, "usage: vidclient DISPLAY [--monitor XWDFILE] "
			"[--steps N]\n");
		return 2;
	}
	for (int i = 2; i + 1 < argc; i += 2) {
		if (!strcmp(argv[i], "--monitor"))
			monpath = argv[i + 1];
		else if (!strcmp(argv[i], "--steps"))
			steps = atoi(argv[i + 1]);
	}
	/* a loaded host's fresh server may refuse the first connection */
	for (int tries = 0; tries < 20 && !dpy; tries++)
		if (!(dpy = XOpenDisplay(argv[1])))
			usleep(500000);
	if (!dpy) {
		fprintf(stderr, "vidclient: cannot open display %s\n", argv[1]);
		return 2;
	}
	if (monpath && !open_monitor(monpath)) {
		fprintf(stderr, "vidclient: cannot map %s\n", monpath);
		return 2;
	}
	defmap = DefaultColormap(dpy, DefaultScreen(dpy));
	cap = MaxCmapsOfScreen(DefaultScreenOfDisplay(dpy));
	printf("MaxInstalledMaps %d, MinInstalledMaps %d\n", cap,
	       MinCmapsOfScreen(DefaultScreenOfDisplay(dpy)));
	/* the state before: the default map alone */
	l = XListInstalledColormaps(dpy, DefaultRootWindow(dpy), &n);
	check(n == 1 && l[0] == defmap, "at start only the default map is "
	      "installed");
	XFree(l);
	inst[ninst++] = defmap;
	tab_map[0] = defmap;
	tab_stamp[0] = ++clk;
	memcpy(tab_rgb[0], colours_of(defmap), sizeof(tab_rgb[0]));

	add_window(PseudoColor, 8);
	add_window(PseudoColor, 8);
	add_window(PseudoColor, 8);
	add_window(GrayScale, 8);
	add_window(GrayScale, 8);
	add_window(StaticColor, 8);
	add_window(StaticGray, 8);
	add_window(DirectColor, 24);
	add_window(TrueColor, 24);
	for (int i = 0; i < nw; i++)
		win_tab[i] = table_of(defmap);
	printf("%d windows:", nw);
	for (int i = 0; i < nw; i++)
		printf(" %s/%d", class_name(W[i].class), W[i].depth);
	printf("\n");
	XSync(dpy, False);
	{
		/* setting the colormap attribute at creation: new = True */
		int got[MAXW] = { 0 }, bad = 0;
		XEvent ev;

		while (XCheckTypedEvent(dpy, ColormapNotify, &ev))
			for (int i = 0; i < nw; i++)
				if (ev.xcolormap.window == W[i].win) {
					got[i]++;
					if (!ev.xcolormap.new ||
					    ev.xcolormap.colormap != W[i].map ||
					    ev.xcolormap.state !=
					    ColormapUninstalled)
						bad = 1;
				}
		for (int i = 0; i < nw; i++)
			if (got[i] != 1)
				bad = 1;
		check(!bad, "windows created: one ColormapNotify (new) each");
	}
	check_pixels("drawn");
	check_state("windows mapped", was);

	/* every map in order (more than MaxInstalledMaps), then back down,
	 * then the same in reverse, then stores, then a random walk */
	for (int i = 0; i < nw; i++)
		step(1, i);
	for (int i = nw - 1; i >= 0; i--)
		step(0, i);
	for (int i = nw - 1; i >= 0; i--)
		step(1, i);
	for (int i = 0; i < nw; i++)
		step(0, i);
	step(1, 0);
	store_step(0, 20);  /* installed */
	store_step(1, 21);  /* not installed */
	step(1, 1);
	for (int s = 0; s < steps; s++) {
		seed = seed * 1103515245u + 12345u;
		step((seed >> 16) % 3 != 0, (int)((seed >> 8) % (unsigned)nw));
	}
	store_step(0, 22);
	check_pixels("after every colormap operation");
	render_on_8bit();
	printf("%d passed, %d failed\n", npass, nfail);
	XCloseDisplay(dpy);
	return nfail ? 1 : 0;
}

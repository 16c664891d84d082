/*
 * soak_client: the soak test's own clients (tests/soak/run), one mode each.
 *
 *   soak_client -display D draw SECONDS X Y [HOLD]   the surviving client: rounds
 *       of random filled rectangles (random GC function, plane mask and
 *       colour) into its own window at X,Y, each followed by a GetImage
 *       of the window compared with the pixels it computed itself; exit 0
 *       when the last round's drawing is intact, 1 at the first pixel that
 *       is not (named), 2 when the server is lost.
 *   soak_client -display D burst              connects and sends requests
 *       without waiting (PutImage, PolyFillRectangle, PolyArc, CopyArea)
 *       until killed: the client killed mid-request.
 *   soak_client -display D cmap SECONDS       creates, stores, installs,
 *       uninstalls and frees colormaps of every visual class the screen
 *       has, in a loop.
 *
 * Every mode prints "requests N" (requests sent, from XNextRequest) when
 * it ends by itself.
 */
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define DW 256
#define DH 192

static uint64_t rng_state = 88172645463325252ull;

static uint32_t rnd(uint32_t n)
{
	rng_state ^= rng_state << 13;
	rng_state ^= rng_state >> 7;
	rng_state ^= rng_state << 17;
	return n ? (uint32_t)(rng_state % n) : 0;
}

static double now_s(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + (double)ts.tv_nsec / 1e9;
}

static Window make_window(Display *dpy, int x, int y, int w, int h)
{
	XSetWindowAttributes wa;
	Window win;

	wa.override_redirect = True;
	wa.background_pixel = 0;
	win = XCreateWindow(dpy, DefaultRootWindow(dpy), x, y, (unsigned)w,
			    (unsigned)h, 0, CopyFromParent, InputOutput,
			    CopyFromParent, CWOverrideRedirect | CWBackPixel,
			    &wa);
	XMapRaised(dpy, win);
	return win;
}

/* the X11 raster ops on 24-bit pixels, as the server applies them */
static uint32_t rop(int f, uint32_t s, uint32_t d)
{
	switch (f) {
	case GXclear: return 0;
	case GXand: return s & d;
	case GXandReverse: return s & ~d;
	case GXcopy: return s;
	case GXandInverted: return ~s & d;
	case GXnoop: return d;
	case GXxor: return s ^ d;
	case GXor: return s | d;
	case GXnor: return ~(s | d);
	case GXequiv: return ~s ^ d;
	case GXinvert: return ~d;
	case GXorReverse: return s | ~d;
	case GXcopyInverted: return ~s;
	case GXorInverted: return ~s | d;
	case GXnand: return ~(s & d);
	default: return ~0u; /* GXset */
	}
}

/* one round: n random rectangles drawn and modelled */
static void draw_round(Display *dpy, Window win, GC gc, uint32_t *model)
{
	int n = 1 + (int)rnd(40);

	for (int i = 0; i < n; i++) {
		int x = (int)rnd(DW + 20) - 10, y = (int)rnd(DH + 20) - 10;
		int w = 1 + (int)rnd(80), h = 1 + (int)rnd(60);
		int f = (int)rnd(16);
		uint32_t fg = rnd(0x1000000), pm = rnd(4) ? 0xffffff : rnd(0x1000000);

		XSetFunction(dpy, gc, f);
		XSetForeground(dpy, gc, fg);
		XSetPlaneMask(dpy, gc, pm);
		XFillRectangle(dpy, win, gc, x, y, (unsigned)w, (unsigned)h);
		for (int yy = y < 0 ? 0 : y; yy < y + h && yy < DH; yy++)
			for (int xx = x < 0 ? 0 : x; xx < x + w && xx < DW; xx++) {
				uint32_t *d = &model[yy * DW + xx];

				*d = ((rop(f, fg, *d) & pm) | (*d & ~pm)) & 0xffffff;
			}
	}
}

static int check(Display *dpy, Window win, const uint32_t *model, int round)
{
	XImage *im = XGetImage(dpy, win, 0, 0, DW, DH, AllPlanes, ZPixmap);

	if (!im) {
		printf("soak_client draw: round %d: GetImage failed\n", round);
		return 1;
	}
	for (int y = 0; y < DH; y++)
		for (int x = 0; x < DW; x++) {
			uint32_t got = (uint32_t)XGetPixel(im, x, y) & 0xffffff;

			if (got != model[y * DW + x]) {
				printf("soak_client draw: round %d: pixel (%d,%d) is "
				       "0x%06x, drew 0x%06x\n", round, x, y, got,
				       model[y * DW + x]);
				XDestroyImage(im);
				return 1;
			}
		}
	XDestroyImage(im);
	return 0;
}

static int mode_draw(Display *dpy, double seconds, int x, int y, double hold)
{
	static uint32_t model[DW * DH];
	Window win = make_window(dpy, x, y, DW, DH);
	GC gc = XCreateGC(dpy, win, 0, NULL);
	double end = now_s() + seconds;
	int round = 0, bad = 0;

	XSync(dpy, False);
	XClearWindow(dpy, win);
	memset(model, 0, sizeof model);
	while (!bad && now_s() < end) {
		draw_round(dpy, win, gc, model);
		bad = check(dpy, win, model, ++round);
	}
	printf("soak_client draw: %d rounds, last drawing %s\n", round,
	       bad ? "NOT intact" : "intact");
	printf("requests %lu\n", XNextRequest(dpy) - 1);
	fflush(stdout);
	/* the window stays up a while, for a look at the monitor image */
	if (hold > 0) {
		struct timespec ts = { (time_t)hold, 0 };

		nanosleep(&ts, NULL);
	}
	return bad;
}

static int mode_burst(Display *dpy)
{
	/* right of x11perf's window and of xdiff's 640 x 480 at the origin */
	Window win = make_window(dpy, 660, 0 + (int)rnd(300), 200, 200);
	GC gc = XCreateGC(dpy, win, 0, NULL);
	Pixmap pix = XCreatePixmap(dpy, win, 200, 200, 24);
	char *data = malloc(4 * 200 * 200);
	XImage *im;

	if (!data)
		return 2;
	for (int i = 0; i < 4 * 200 * 200; i++)
		data[i] = (char)rnd(256);
	im = XCreateImage(dpy, DefaultVisual(dpy, DefaultScreen(dpy)), 24,
			  ZPixmap, 0, data, 200, 200, 32, 0);
	for (;;) { /* until killed, with requests in flight */
		XPutImage(dpy, pix, gc, im, 0, 0, 0, 0, 200, 200);
		for (int i = 0; i < 50; i++) {
			XSetForeground(dpy, gc, rnd(0x1000000));
			XFillRectangle(dpy, win, gc, (int)rnd(200), (int)rnd(200),
				       rnd(100), rnd(100));
			XDrawArc(dpy, win, gc, (int)rnd(200), (int)rnd(200),
				 rnd(150), rnd(150), 0, (int)rnd(360 * 64));
		}
		XCopyArea(dpy, pix, win, gc, 0, 0, 200, 200, 0, 0);
		XFlush(dpy);
	}
}

static int mode_cmap(Display *dpy, double seconds)
{
	int n = 0, rounds = 0;
	XVisualInfo tmpl = { .screen = DefaultScreen(dpy) }, *vi;
	double end = now_s() + seconds;

	vi = XGetVisualInfo(dpy, VisualScreenMask, &tmpl, &n);
	while (vi && now_s() < end) {
		for (int i = 0; i < n; i++) {
			int alloc = vi[i].class == DirectColor ||
				    vi[i].class == PseudoColor ||
				    vi[i].class == GrayScale;
			Colormap cm = XCreateColormap(dpy, DefaultRootWindow(dpy),
						      vi[i].visual,
						      alloc ? AllocAll : AllocNone);
			XColor c = { .pixel = rnd(256), .red = (unsigned short)rnd(65536),
				     .green = (unsigned short)rnd(65536),
				     .blue = (unsigned short)rnd(65536),
				     .flags = DoRed | DoGreen | DoBlue };

			if (alloc)
				XStoreColor(dpy, cm, &c);
			else
				XAllocColor(dpy, cm, &c);
			XInstallColormap(dpy, cm);
			XSync(dpy, False);
			XUninstallColormap(dpy, cm);
			XFreeColormap(dpy, cm);
		}
		rounds++;
	}
	XSync(dpy, False);
	printf("soak_client cmap: %d rounds over %d visuals\n", rounds, n);
	printf("requests %lu\n", XNextRequest(dpy) - 1);
	if (vi)
		XFree(vi);
	return 0;
}

static int on_io_error(Display *dpy)
{
	(void)dpy;
	printf("soak_client: connection to the server lost\n");
	exit(2);
}

int main(int argc, char **argv)
{
	Display *dpy;
	const char *mode;

	if (argc < 4 || strcmp(argv[1], "-display")) {
		fprintf(stderr, "usage: soak_client -display D draw SECONDS X Y [HOLD] | "
			"burst | cmap SECONDS\n");
		return 2;
	}
	mode = argv[3];
	dpy = XOpenDisplay(argv[2]);
	if (!dpy) {
		fprintf(stderr, "soak_client: cannot open display %s\n", argv[2]);
		return 2;
	}
	XSetIOErrorHandler(on_io_error);
	rng_state ^= (uint64_t)time(NULL) * 2654435761u ^ (uint64_t)clock();
	if (!strcmp(mode, "draw") && (argc == 7 || argc == 8))
		return mode_draw(dpy, atof(argv[4]), atoi(argv[5]), atoi(argv[6]),
				 argc == 8 ? atof(argv[7]) : 0);
	if (!strcmp(mode, "burst") && argc == 4)
		return mode_burst(dpy);
	if (!strcmp(mode, "cmap") && argc == 5)
		return mode_cmap(dpy, atof(argv[4]));
	fprintf(stderr, "soak_client: unknown mode or wrong arguments: %s\n", mode);
	return 2;
}

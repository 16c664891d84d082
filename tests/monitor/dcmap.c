/*
 * dcmap: the monitor-image test of window Ids and RAMDAC tables (§3 "three
 * RAMDACs ... five colormap tables selected per pixel through its window
 * Id", §4.4 clip mask). Two modes:
 *
 *   dcmap show             builds the scene, prints "ready", then holds its
 *                          windows until stdin closes
 *   dcmap check shot.png   checks the monitor image titanshot saved
 *
 * The scene: a DirectColor window D with its own installed colormap, an
 * inverted ramp on every channel; a TrueColor window T beside it; a small
 * TrueColor window S mapped over D and then moved to cover D's right edge
 * (so D's tags must follow its clipList as it changes). Twenty TrueColor
 * windows mapped first take every window Id before D asks for one, so D
 * must take its Id from one of them. All hold the pixel
 * value 0x204080 (S: 0x00ff00); a band of D is then filled with 0x0000ff
 * by PolyFillRect. Through the RAMDACs, D's pixels must show inverted,
 * T's and S's unchanged, and GetImage of D must return the pixel values,
 * not the monitor colours.
 */
#include <png.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <X11/Xlib.h>
#include <X11/Xutil.h>

#define PIX 0x204080ul
#define BAND 0x0000fful
#define GREEN 0x00ff00ul

/* screen positions (borders 0) */
enum { DX = 100, DY = 100, DW = 200, DH = 150 };
enum { TX = 350, TY = 100, TW = 200, TH = 150 };
enum { S0X = 120, S0Y = 120, SX = 250, SY = 180, SW = 60, SH = 40 };
enum { BAND_Y = 100, BAND_H = 20 }; /* relative to D */
enum { NFILL = 20, FX = 20, FY = 320, FW = 40, FH = 40, FSTEP = 50 };

static const struct probe {
	int x, y;
	unsigned long want;
	const char *what;
} probes[] = {
	{ DX + 10, DY + 10, 0xdfbf7ful, "DirectColor window, inverted map" },
	{ S0X + 20, S0Y + 20, 0xdfbf7ful,
	  "DirectColor window where the small window was before its move" },
	{ SX + 30, SY + 5, GREEN, "small TrueColor window over D" },
	{ DX + 50, DY + BAND_Y + 5, 0xffff00ul, "band filled with 0x0000ff in D" },
	{ SX + 30, DY + BAND_Y + 5, GREEN, "small window over D's band" },
	{ TX + 10, TY + 10, PIX, "TrueColor window beside D" },
	{ TX + TW - 2, TY + TH - 2, PIX, "TrueColor window's far corner" },
};

#define NPROBES (sizeof(probes) / sizeof(probes[0]))

static Window make_window(Display *d, Visual *v, int depth, Colormap cmap,
			  int x, int y, int w, int h, unsigned long bg)
{
	XSetWindowAttributes a;

	a.background_pixel = bg;
	a.border_pixel = 0;
	a.colormap = cmap;
	return XCreateWindow(d, DefaultRootWindow(d), x, y, w, h, 0, depth,
			     InputOutput, v,
			     CWBackPixel | CWBorderPixel | CWColormap, &a);
}

static int show(void)
{
	Display *d = XOpenDisplay(NULL);
	XVisualInfo tmpl, *vi;
	int n;
	Colormap cmap;
	XColor c[256];
	Window dw, tw, sw;
	GC gc;
	XImage *img;
	char buf[16];

	if (!d) {
		fprintf(stderr, "dcmap: cannot open display %s\n",
			XDisplayName(NULL));
		return 2;
	}
	tmpl.class = DirectColor;
	tmpl.depth = 24;
	tmpl.screen = DefaultScreen(d);
	vi = XGetVisualInfo(d, VisualClassMask | VisualDepthMask |
			    VisualScreenMask, &tmpl, &n);
	if (!vi || n == 0) {
		fprintf(stderr, "dcmap: the server has no depth-24 DirectColor "
			"visual\n");
		return 2;
	}
	cmap = XCreateColormap(d, DefaultRootWindow(d), vi->visual, AllocAll);
	for (int i = 0; i < 256; i++) {
		/* cell i: every channel 255 - i */
		c[i].pixel = (unsigned long)i << 16 | (unsigned long)i << 8 | i;
		c[i].red = c[i].green = c[i].blue =
			(unsigned short)((255 - i) * 257);
		c[i].flags = DoRed | DoGreen | DoBlue;
	}
	XStoreColors(d, cmap, c, 256);
	XInstallColormap(d, cmap);

	for (int i = 0; i < NFILL; i++)
		XMapWindow(d, make_window(d, DefaultVisual(d, DefaultScreen(d)),
					  DefaultDepth(d, DefaultScreen(d)),
					  DefaultColormap(d, DefaultScreen(d)),
					  FX + i * FSTEP, FY, FW, FH, PIX));
	XSync(d, False);
	dw = make_window(d, vi->visual, 24, cmap, DX, DY, DW, DH, PIX);
	tw = make_window(d, DefaultVisual(d, DefaultScreen(d)),
			 DefaultDepth(d, DefaultScreen(d)),
			 DefaultColormap(d, DefaultScreen(d)), TX, TY, TW, TH,
			 PIX);
	sw = make_window(d, DefaultVisual(d, DefaultScreen(d)),
			 DefaultDepth(d, DefaultScreen(d)),
			 DefaultColormap(d, DefaultScreen(d)), S0X, S0Y, SW, SH,
			 GREEN);
	XMapWindow(d, dw);
	XMapWindow(d, tw);
	XMapWindow(d, sw);
	XSync(d, False);
	XMoveWindow(d, sw, SX, SY);
	XSync(d, False);

	gc = XCreateGC(d, dw, 0, NULL);
	XSetForeground(d, gc, BAND);
	XFillRectangle(d, dw, gc, 0, BAND_Y, DW, BAND_H);
	XSync(d, False);

	/* pixel memory holds the values, not the monitor colours */
	img = XGetImage(d, dw, 10, 10, 1, 1, AllPlanes, ZPixmap);
	if (!img || (XGetPixel(img, 0, 0) & 0xffffff) != PIX) {
		fprintf(stderr, "dcmap: GetImage of the DirectColor window "
			"returned 0x%06lx, want 0x%06lx\n",
			img ? XGetPixel(img, 0, 0) & 0xffffff : 0ul, PIX);
		return 1;
	}
	XDestroyImage(img);

	printf("ready\n");
	fflush(stdout);
	while (fgets(buf, sizeof(buf), stdin))
		;
	XCloseDisplay(d);
	return 0;
}

static int check(const char *path)
{
	png_image im;
	uint8_t *px;
	int failed = 0;

	memset(&im, 0, sizeof(im));
	im.version = PNG_IMAGE_VERSION;
	if (!png_image_begin_read_from_file(&im, path)) {
		fprintf(stderr, "dcmap: cannot read PNG %s: %s\n", path,
			im.message);
		return 2;
	}
	im.format = PNG_FORMAT_RGB;
	px = malloc(PNG_IMAGE_SIZE(im));
	if (!px || !png_image_finish_read(&im, NULL, px, 0, NULL)) {
		fprintf(stderr, "dcmap: cannot decode PNG %s: %s\n", path,
			im.message);
		free(px);
		return 2;
	}
	for (size_t i = 0; i < NPROBES + NFILL; i++) {
		/* one of them lost its Id to D: its pixels must not carry it */
		struct probe fill = { FX + (int)(i - NPROBES) * FSTEP + FW / 2,
				      FY + FH / 2, PIX,
				      "a window mapped before D" };
		const struct probe *p = i < NPROBES ? &probes[i] : &fill;
		const uint8_t *q;
		unsigned long got;

		if (p->x >= (int)im.width || p->y >= (int)im.height) {
			fprintf(stderr, "dcmap: %s: (%d,%d) is outside the "
				"%ux%u image\n", p->what, p->x, p->y, im.width,
				im.height);
			failed = 1;
			continue;
		}
		q = px + ((size_t)p->y * im.width + p->x) * 3;
		got = (unsigned long)q[0] << 16 | (unsigned long)q[1] << 8 | q[2];
		printf("%s: monitor pixel (%d,%d) = 0x%06lx, want 0x%06lx: %s\n",
		       p->what, p->x, p->y, got, p->want,
		       got == p->want ? "ok" : "FAILED");
		failed |= got != p->want;
	}
	free(px);
	return failed;
}

int main(int argc, char **argv)
{
	if (argc == 2 && strcmp(argv[1], "show") == 0)
		return show();
	if (argc == 3 && strcmp(argv[1], "check") == 0)
		return check(argv[2]);
	fprintf(stderr, "usage: dcmap show | dcmap check shot.png\n");
	return 2;
}

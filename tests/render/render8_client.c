/*
 * render8_client: RENDER on an 8-bit PseudoColor window (issue 11), as an
 * Xft or cairo client on such a window draws: the window's picture from
 * XRenderFindVisualFormat, FillRectangle (Src, then Over with a
 * translucent colour), Composite of a solid through an a8 mask (Over and
 * Add), a Composite with the window itself as source, a trapezoid and
 * glyphs of an a8 glyph set. Prints the window's pixel values (GetImage,
 * ZPixmap) as hex rows, so tests/render/run compares the output of the
 * stock Xvfb at depth 8 with Xtitan's; with -index it prints the visual
 * format's index values (which pixel means which colour) first.
 * Usage: render8_client [-display D] [-index]
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/Xrender.h>

enum { W = 160, H = 120 };

static void fail(const char *what)
{
	fprintf(stderr, "render8_client: %s\n", what);
	exit(1);
}

/* An a8 mask of w x h: a horizontal ramp with a hole. */
static Picture ramp_mask(Display *dpy, Window root, int w, int h)
{
	Pixmap p = XCreatePixmap(dpy, root, (unsigned)w, (unsigned)h, 8);
	XImage *im = XCreateImage(dpy, NULL, 8, ZPixmap, 0, NULL, (unsigned)w,
				  (unsigned)h, 32, 0);
	im->data = malloc((size_t)im->bytes_per_line * (size_t)h);
	for (int y = 0; y < h; y++)
		for (int x = 0; x < w; x++) {
			int dx = x - w / 2, dy = y - h / 2;
			XPutPixel(im, x, y, dx * dx + dy * dy < 64
					    ? 0 : (unsigned long)(x * 255 / (w - 1)));
		}
	GC gc = XCreateGC(dpy, p, 0, NULL);
	XPutImage(dpy, p, gc, im, 0, 0, 0, 0, (unsigned)w, (unsigned)h);
	XFreeGC(dpy, gc);
	XDestroyImage(im);
	Picture m = XRenderCreatePicture(dpy, p, XRenderFindStandardFormat(
						 dpy, PictStandardA8), 0, NULL);
	XFreePixmap(dpy, p);
	return m;
}

/* Two 8x10 a8 glyphs: a soft bar and a cross. */
static void glyphs(Display *dpy, Picture src, Picture dst)
{
	XRenderPictFormat *a8 = XRenderFindStandardFormat(dpy, PictStandardA8);
	GlyphSet gs = XRenderCreateGlyphSet(dpy, a8);
	char img[2][10 * 8];
	Glyph ids[2] = { 1, 2 };
	XGlyphInfo gi[2];
	for (int g = 0; g < 2; g++) {
		for (int y = 0; y < 10; y++)
			for (int x = 0; x < 8; x++)
				img[g][y * 8 + x] = (char)(g == 0
					? (y * 25 + x * 3)
					: (x == 3 || y == 4 ? 255 : 40));
		gi[g] = (XGlyphInfo){ .width = 8, .height = 10, .x = 0, .y = 10,
				      .xOff = 7, .yOff = 0 };
	}
	XRenderAddGlyphs(dpy, gs, ids, gi, 2, &img[0][0], sizeof img);
	const char s[] = "\1\2\1\1\2\2\1\2";
	XRenderCompositeString8(dpy, PictOpOver, src, dst, a8, gs, 0, 0, 8, 100,
				s, (int)sizeof s - 1);
	XRenderCompositeString8(dpy, PictOpOver, src, dst, NULL, gs, 0, 0, 80,
				112, s, (int)sizeof s - 1);
	XRenderFreeGlyphSet(dpy, gs);
}

int main(int argc, char **argv)
{
	const char *name = NULL;
	int index = 0;
	for (int i = 1; i < argc; i++) {
		if (!strcmp(argv[i], "-display") && i + 1 < argc)
			name = argv[++i];
		else if (!strcmp(argv[i], "-index"))
			index = 1;
		else
			fail("usage: render8_client [-display D] [-index]");
	}
	Display *dpy = XOpenDisplay(name);
	if (!dpy)
		fail("cannot open display");
	int scr = DefaultScreen(dpy);
	Window root = RootWindow(dpy, scr);
	XVisualInfo vi;
	if (!XMatchVisualInfo(dpy, scr, 8, PseudoColor, &vi))
		fail("no 8-bit PseudoColor visual");
	XRenderPictFormat *fmt = XRenderFindVisualFormat(dpy, vi.visual);
	if (!fmt)
		fail("no RENDER format for the 8-bit PseudoColor visual");
	if (index) {
		int n = 0;
		XIndexValue *v = XRenderQueryPictIndexValues(dpy, fmt, &n);
		for (int i = 0; i < n; i++)
			printf("index %lu %04x %04x %04x %04x\n", v[i].pixel,
			       v[i].red, v[i].green, v[i].blue, v[i].alpha);
		XFree(v);
	}

	XSetWindowAttributes wa = {
		.background_pixel = 0x23, .border_pixel = 0,
		.colormap = vi.visual == DefaultVisual(dpy, scr)
			    ? DefaultColormap(dpy, scr)
			    : XCreateColormap(dpy, root, vi.visual, AllocNone),
		.event_mask = ExposureMask,
	};
	Window win = XCreateWindow(dpy, root, 10, 10, W, H, 0, 8, InputOutput,
				   vi.visual, CWBackPixel | CWBorderPixel |
				   CWColormap | CWEventMask, &wa);
	XMapWindow(dpy, win);
	XEvent ev;
	do
		XNextEvent(dpy, &ev);
	while (ev.type != Expose);

	Picture dst = XRenderCreatePicture(dpy, win, fmt, 0, NULL);
	XRenderColor red = { 0xffff, 0x2000, 0x1000, 0xffff };
	XRenderColor half = { 0x4000, 0x4000, 0x7fff, 0x8000 };
	XRenderFillRectangle(dpy, PictOpSrc, dst, &red, 5, 5, 70, 50);
	XRenderFillRectangle(dpy, PictOpOver, dst, &half, 40, 20, 90, 60);

	XRenderColor green = { 0x1000, 0xe000, 0x3000, 0xffff };
	Picture solid = XRenderCreateSolidFill(dpy, &green);
	Picture mask = ramp_mask(dpy, root, 64, 40);
	XRenderComposite(dpy, PictOpOver, solid, mask, dst, 0, 0, 0, 0, 90, 8,
			 64, 40);
	XRenderComposite(dpy, PictOpAdd, solid, mask, dst, 0, 0, 0, 0, 20, 60,
			 64, 40);
	/* the window as its own source, overlapping */
	XRenderComposite(dpy, PictOpOver, dst, mask, dst, 10, 10, 0, 0, 30, 70,
			 64, 40);

	XTrapezoid t = {
		.top = XDoubleToFixed(62.5), .bottom = XDoubleToFixed(110.25),
		.left = { { XDoubleToFixed(100.3), XDoubleToFixed(60) },
			  { XDoubleToFixed(85.7), XDoubleToFixed(115) } },
		.right = { { XDoubleToFixed(130.1), XDoubleToFixed(60) },
			   { XDoubleToFixed(155.9), XDoubleToFixed(115) } },
	};
	XRenderCompositeTrapezoids(dpy, PictOpOver, solid, dst,
				   XRenderFindStandardFormat(dpy, PictStandardA8),
				   0, 0, &t, 1);
	glyphs(dpy, solid, dst);

	XImage *im = XGetImage(dpy, win, 0, 0, W, H, AllPlanes, ZPixmap);
	if (!im)
		fail("GetImage of the window failed");
	for (int y = 0; y < H; y++) {
		for (int x = 0; x < W; x++)
			printf("%02lx", XGetPixel(im, x, y));
		putchar('\n');
	}
	XDestroyImage(im);
	XRenderFreePicture(dpy, mask);
	XRenderFreePicture(dpy, solid);
	XRenderFreePicture(dpy, dst);
	XCloseDisplay(dpy);
	return 0;
}

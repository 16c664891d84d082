/*
 * RENDER's shape requests on a window: Triangles, TriStrip and TriFan
 * (anti-aliased and sharp, with a8, a1 and no mask format, solid and
 * pixmap sources, the Porter-Duff operators), Trapezoids, and AddTraps
 * both onto the window (pixman leaves a window's picture as it is) and
 * into an a8 mask then composited. The shapes come from a fixed
 * pseudo-random sequence, so every server draws the same frame. It
 * draws, syncs, prints "drawn" and waits to be killed, so the caller
 * can take its screenshot.
 *
 *   shapes_client [-display name]
 */
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include <X11/Xlib.h>
#include <X11/extensions/Xrender.h>

static uint32_t state = 12345;

static int rnd(int lo, int hi) /* lo..hi, a fixed sequence */
{
	state = state * 1103515245u + 12345u;
	return lo + (int)((state >> 8) % (uint32_t)(hi - lo + 1));
}

static XFixed fx(int lo, int hi)
{
	return XDoubleToFixed(rnd(lo, hi)) + rnd(0, 0xffff);
}

static Picture pixmap_source(Display *dpy, Window root)
{
	XRenderPictFormat *f = XRenderFindStandardFormat(dpy,
							 PictStandardARGB32);
	Pixmap p = XCreatePixmap(dpy, root, 24, 16, 32);
	XRenderPictureAttributes pa = { .repeat = RepeatNormal };
	Picture pic = XRenderCreatePicture(dpy, p, f, CPRepeat, &pa);
	XFreePixmap(dpy, p);
	for (int i = 0; i < 6; i++) {
		XRenderColor c = { (unsigned short)(0x2000 * i), 0x4000,
				   (unsigned short)(0xa000 - 0x1800 * i),
				   (unsigned short)(0x6000 + 0x1800 * i) };
		XRenderFillRectangle(dpy, PictOpSrc, pic, &c, 4 * i, 0, 4, 16);
	}
	return pic;
}

static void draw(Display *dpy, Window win, int w, int h)
{
	/* the first shapes with operators that reach the whole window
	 * (Src, In, Out: the mask covers all of it), the rest with those
	 * on which a transparent source has no effect */
	static const int whole[] = { PictOpSrc, PictOpIn, PictOpOut,
				     PictOpInReverse };
	static const int ops[] = { PictOpOver, PictOpOver, PictOpAdd,
				   PictOpOverReverse, PictOpAtop, PictOpXor,
				   PictOpOutReverse, PictOpOver };
	XRenderPictFormat *wf = XRenderFindVisualFormat(
		dpy, DefaultVisual(dpy, DefaultScreen(dpy)));
	XRenderPictFormat *a8 = XRenderFindStandardFormat(dpy, PictStandardA8);
	XRenderPictFormat *a1 = XRenderFindStandardFormat(dpy, PictStandardA1);
	Picture d = XRenderCreatePicture(dpy, win, wf, 0, NULL);
	Picture img = pixmap_source(dpy, DefaultRootWindow(dpy));
	XRenderColor bg = { 0xf000, 0xf000, 0xe800, 0xffff };
	XRenderFillRectangle(dpy, PictOpSrc, d, &bg, 0, 0, (unsigned)w,
			     (unsigned)h);
	for (int i = 0; i < 64; i++) {
		if (i == 4) { /* a translucent wash over what they left */
			XRenderColor wash = { 0x7000, 0x7400, 0x6800, 0x8000 };
			XRenderFillRectangle(dpy, PictOpOver, d, &wash, 0, 0,
					     (unsigned)w, (unsigned)h);
		}
		XRenderColor c = { (unsigned short)rnd(0, 0x8000),
				   (unsigned short)rnd(0, 0x8000),
				   (unsigned short)rnd(0, 0x8000), 0x8000 };
		Picture s = rnd(0, 3) ? XRenderCreateSolidFill(dpy, &c) : img;
		int op = i < 4 ? whole[i] : ops[rnd(0, 7)], m = rnd(0, 3);
		XRenderPictFormat *mf = m < 2 ? a8 : m == 2 ? a1 : NULL;
		XRenderPictureAttributes pa = { .poly_edge = rnd(0, 1) };
		XRenderChangePicture(dpy, d, CPPolyEdge, &pa);
		XPointFixed pt[8];
		int cx = rnd(0, w), cy = rnd(0, h), n = rnd(3, 8);
		for (int k = 0; k < n; k++) {
			pt[k].x = fx(cx - 60, cx + 60);
			pt[k].y = fx(cy - 50, cy + 50);
		}
		switch (i % 4) {
		case 0:
			XRenderCompositeTriangles(dpy, op, s, d, mf, 0, 0,
						  (XTriangle *)(void *)pt, n / 3);
			break;
		case 1:
			XRenderCompositeTriStrip(dpy, op, s, d, mf, 0, 0, pt, n);
			break;
		case 2:
			XRenderCompositeTriFan(dpy, op, s, d, mf, 0, 0, pt, n);
			break;
		default: {
			XTrapezoid t = { .top = fx(cy - 40, cy),
					 .bottom = fx(cy + 1, cy + 40) };
			t.left.p1.x = fx(cx - 50, cx);
			t.left.p2.x = fx(cx - 50, cx);
			t.right.p1.x = fx(cx + 1, cx + 50);
			t.right.p2.x = fx(cx + 1, cx + 50);
			t.left.p1.y = t.right.p1.y = t.top;
			t.left.p2.y = t.right.p2.y = t.bottom;
			XRenderCompositeTrapezoids(dpy, op, s, d, mf, 0, 0, &t, 1);
			break;
		}
		}
		if (s != img)
			XRenderFreePicture(dpy, s);
	}
	/* AddTraps onto the window changes nothing; into an a8 mask it is
	 * the coverage of a composite */
	XTrap tr[3];
	for (int k = 0; k < 3; k++) {
		tr[k].top.y = fx(10, 60);
		tr[k].bottom.y = tr[k].top.y + fx(10, 60);
		tr[k].top.left = fx(5, 60);
		tr[k].top.right = tr[k].top.left + fx(10, 80);
		tr[k].bottom.left = fx(5, 60);
		tr[k].bottom.right = tr[k].bottom.left + fx(10, 80);
	}
	XRenderAddTraps(dpy, d, 0, 0, tr, 3);
	Pixmap mp = XCreatePixmap(dpy, win, 160, 140, 8);
	Picture mask = XRenderCreatePicture(dpy, mp, a8, 0, NULL);
	XRenderColor none = { 0, 0, 0, 0 };
	XRenderFillRectangle(dpy, PictOpSrc, mask, &none, 0, 0, 160, 140);
	XRenderAddTraps(dpy, mask, 0, 0, tr, 3);
	XRenderComposite(dpy, PictOpOver, img, mask, d, 0, 0, 0, 0, 20,
			 h - 150, 160, 140);
	XRenderFreePicture(dpy, mask);
	XFreePixmap(dpy, mp);
	XRenderFreePicture(dpy, img);
	XRenderFreePicture(dpy, d);
}

int main(int argc, char **argv)
{
	const char *name = NULL;
	for (int i = 1; i < argc; i++)
		if (!strcmp(argv[i], "-display") && i + 1 < argc)
			name = argv[++i];
	Display *dpy = XOpenDisplay(name);
	if (!dpy) {
		fprintf(stderr, "shapes_client: cannot open display %s\n",
			name ? name : "(default)");
		return 1;
	}
	int w = 520, h = 400, scr = DefaultScreen(dpy);
	Window win = XCreateSimpleWindow(dpy, RootWindow(dpy, scr), 20, 20,
					 (unsigned)w, (unsigned)h, 0, 0,
					 WhitePixel(dpy, scr));
	XSelectInput(dpy, win, ExposureMask);
	XMapWindow(dpy, win);
	for (XEvent ev;;) {
		XNextEvent(dpy, &ev);
		if (ev.type == Expose)
			break;
	}
	draw(dpy, win, w, h);
	XSync(dpy, False);
	printf("drawn\n");
	fflush(stdout);
	pause();
	XCloseDisplay(dpy);
	return 0;
}

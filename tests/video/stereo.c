/*
 * tests/video: the stereo video mode (§3, ddx/titan_stereo.c). On a
 * server run with -vram 1m -stereo -stereo-view VIEW -fbdir DIR, a 24-bit
 * window is made stereo (TITAN-STEREO CreateEyeBuffer) and each eye drawn
 * with core requests: the window itself is the left eye, the eye buffer
 * the right. A mono window lies over part of it. Then, pixel by pixel over
 * the area the windows use, in both the TITAN-3D GetMonitorImage rows and
 * the -fbdir XWD file, within a few refreshes:
 *
 *   - the left eye is the screen's contents (XGetImage of the root);
 *   - the right eye is the eye buffer where the stereo window is visible
 *     (its interior, not under the mono window) and the screen's contents
 *     elsewhere (the border, the mono window, the root);
 *   - VIEW left / right shows that eye at the screen's width, both shows
 *     left | right side by side at twice the width.
 *
 * The same after a DBE swap of the stereo window's left eye (by copy: a
 * stereo window does not flip display buffers, the statistics say so),
 * after the window moves, is resized (the eye buffer with it) and after
 * the eye buffer is destroyed (both eyes the same). The requests' errors: a bad window, an InputOnly
 * window, a second eye buffer, a bad buffer id; with --no-stereo (a
 * server without -stereo) CreateEyeBuffer is BadMatch. Prints PASS/FAIL
 * lines and "N passed, N failed".
 *
 *   stereo DISPLAY --view left|right|both --monitor XWDFILE
 *   stereo DISPLAY --no-stereo
 */
#include <X11/Xlibint.h>
#include <X11/Xutil.h>
#include <X11/XWDFile.h>
#include <X11/extensions/Xdbe.h>
#include <arpa/inet.h>
#include <fcntl.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "titan3d_client.h"
#include "titanstereoproto.h"

#define AREA_W 360
#define AREA_H 240
#define BW 3
#define SW 100
#define SH 60

static Display *dpy;
static int scr, npass, nfail, st_major, t3d_major, last_error;
static const char *xwd_path;
static XID ids[8]; /* resource ids, allocated before any error */

static void check(int ok, const char *what)
{
	if (ok)
		npass++;
	else
		nfail++;
	printf("%s %s\n", ok ? "PASS" : "FAIL", what);
	fflush(stdout);
}

static int on_error(Display *d, XErrorEvent *e)
{
	(void)d;
	last_error = e->error_code;
	return 0;
}

static int query(int *stereo, int *view)
{
	xTitanStereoQueryVersionReq *req;
	xTitanStereoQueryVersionReply rep;
	int ok;

	LockDisplay(dpy);
	GetReq(TitanStereoQueryVersion, req);
	req->reqType = (CARD8)st_major;
	req->stereoReqType = X_TitanStereoQueryVersion;
	req->majorVersion = TITANSTEREO_MAJOR_VERSION;
	req->minorVersion = TITANSTEREO_MINOR_VERSION;
	ok = _XReply(dpy, (xReply *)&rep, 0, xTrue);
	UnlockDisplay(dpy);
	SyncHandle();
	*stereo = rep.stereo;
	*view = rep.view;
	return ok && rep.majorVersion == TITANSTEREO_MAJOR_VERSION;
}

/* The request, then the error it drew (0 for none). */
static int create_eye(Window win, XID buffer)
{
	xTitanStereoCreateEyeBufferReq *req;

	last_error = 0;
	LockDisplay(dpy);
	GetReq(TitanStereoCreateEyeBuffer, req);
	req->reqType = (CARD8)st_major;
	req->stereoReqType = X_TitanStereoCreateEyeBuffer;
	req->window = (CARD32)win;
	req->buffer = (CARD32)buffer;
	UnlockDisplay(dpy);
	SyncHandle();
	XSync(dpy, False);
	return last_error;
}

static int destroy_eye(XID buffer)
{
	xTitanStereoDestroyEyeBufferReq *req;

	last_error = 0;
	LockDisplay(dpy);
	GetReq(TitanStereoDestroyEyeBuffer, req);
	req->reqType = (CARD8)st_major;
	req->stereoReqType = X_TitanStereoDestroyEyeBuffer;
	req->buffer = (CARD32)buffer;
	UnlockDisplay(dpy);
	SyncHandle();
	XSync(dpy, False);
	return last_error;
}

/* What each eye should show over the area: the root's contents, and in
 * the right eye the eye buffer over the stereo window's visible inside. */
typedef struct scene {
	int sx, sy;      /* the stereo window's inside, screen coordinates */
	int sw, sh;      /* and its size */
	int mx, my, mw, mh; /* the mono window on top */
	int has_eye;
	XImage *eye;
} scene;

static uint32_t want_px(const scene *s, XImage *root, int eye, int x, int y)
{
	int in_s = x >= s->sx && x < s->sx + s->sw && y >= s->sy &&
		   y < s->sy + s->sh;
	int in_m = x >= s->mx && x < s->mx + s->mw && y >= s->my &&
		   y < s->my + s->mh;

	if (eye == 1 && s->has_eye && in_s && !in_m)
		return (uint32_t)XGetPixel(s->eye, x - s->sx, y - s->sy) &
		       0xffffff;
	return (uint32_t)XGetPixel(root, x, y) & 0xffffff;
}

/* The monitor rows (GetMonitorImage) or the XWD file as one image. */
static uint32_t *monitor_image(int from_file, int *mw)
{
	static uint32_t *img;
	int w = 0, h;

	if (!from_file) {
		uint32_t rows[2560 * 64];

		for (int r0 = 0; r0 < AREA_H; r0 += 64) {
			int n = AREA_H - r0 < 64 ? AREA_H - r0 : 64;

			if (!titan3d_get_monitor_rows(dpy, t3d_major, scr, r0,
						      n, rows, 2560 * 64, &w,
						      &h))
				return NULL;
			if (!img)
				img = malloc((size_t)w * AREA_H * 4);
			memcpy(img + (size_t)r0 * w, rows, (size_t)n * w * 4);
		}
		*mw = w;
		return img;
	}
	{
		int fd = open(xwd_path, O_RDONLY);
		XWDFileHeader hd;
		static uint32_t *fimg;
		size_t off;

		if (fd < 0 || read(fd, &hd, sizeof(hd)) != (ssize_t)sizeof(hd)) {
			if (fd >= 0)
				close(fd);
			return NULL;
		}
		w = (int)ntohl(hd.pixmap_width);
		off = ntohl(hd.header_size) + ntohl(hd.ncolors) * sz_XWDColor;
		free(fimg);
		fimg = malloc((size_t)w * AREA_H * 4);
		if (pread(fd, fimg, (size_t)w * AREA_H * 4, (off_t)off) !=
		    (ssize_t)((size_t)w * AREA_H * 4)) {
			close(fd);
			return NULL;
		}
		close(fd);
		*mw = w;
		return fimg;
	}
}

/* One comparison; the first difference in bad. */
static int monitor_ok(const scene *s, int view, int from_file, char *bad,
		      size_t badlen)
{
	XImage *root = XGetImage(dpy, RootWindow(dpy, scr), 0, 0, AREA_W,
				 AREA_H, AllPlanes, ZPixmap);
	int mw = 0, sw = DisplayWidth(dpy, scr), ok = 1;
	uint32_t *mon = root ? monitor_image(from_file, &mw) : NULL;
	int want_w = view == TITANSTEREO_VIEW_BOTH ? 2 * sw : sw;

	if (!mon) {
		snprintf(bad, badlen, "no monitor image");
		ok = 0;
	} else if (mw != want_w) {
		snprintf(bad, badlen, "monitor width %d, want %d", mw, want_w);
		ok = 0;
	}
	for (int half = 0; ok && half < (view == 2 ? 2 : 1); half++) {
		int eye = view == 2 ? half : view;

		for (int y = 0; ok && y < AREA_H; y++)
			for (int x = 0; ok && x < AREA_W; x++) {
				uint32_t g = mon[(size_t)y * mw + half * sw +
						 x] & 0xffffff;
				uint32_t e = want_px(s, root, eye, x, y);

				if (g != e) {
					snprintf(bad, badlen, "%s eye at %d,%d "
						 "is 0x%06x, want 0x%06x",
						 eye ? "right" : "left", x, y,
						 g, e);
					ok = 0;
				}
			}
	}
	if (root)
		XDestroyImage(root);
	return ok;
}

static void expect_monitor(const scene *s, int view, const char *step)
{
	for (int from_file = 0; from_file < 2; from_file++) {
		char bad[160] = "", what[256];
		int ok = 0;

		if (from_file && !xwd_path)
			continue;
		for (int tries = 0; tries < 100 && !ok; tries++) {
			ok = monitor_ok(s, view, from_file, bad, sizeof(bad));
			if (!ok)
				usleep(30000);
		}
		snprintf(what, sizeof(what), "%s: the %s shows each eye%s%s",
			 step, from_file ? "-fbdir image" : "GetMonitorImage",
			 ok ? "" : ": ", ok ? "" : bad);
		check(ok, what);
	}
}

static long long stat_of(int k)
{
	titan3d_stats st;
	long long n;

	if (!titan3d_get_stats(dpy, t3d_major, scr, &st))
		return -1;
	n = st.num_scalars > k ? (long long)st.scalar[k] : -1;
	titan3d_stats_free(&st);
	return n;
}

static void fill(Drawable d, GC gc, uint32_t c, int x, int y, int w, int h)
{
	XSetForeground(dpy, gc, c);
	XFillRectangle(dpy, d, gc, x, y, (unsigned)w, (unsigned)h);
}

static Window make_window(int x, int y, int w, int h, int bw, uint32_t bg)
{
	XSetWindowAttributes a;
	Window win;

	a.override_redirect = True;
	a.background_pixel = bg;
	a.border_pixel = 0xffffff;
	win = XCreateWindow(dpy, RootWindow(dpy, scr), x, y, (unsigned)w,
			    (unsigned)h, (unsigned)bw, 24, InputOutput,
			    DefaultVisual(dpy, scr),
			    CWOverrideRedirect | CWBackPixel | CWBorderPixel,
			    &a);
	XMapRaised(dpy, win);
	return win;
}

static void errors(Window s, XID eye)
{
	XSetWindowAttributes a;
	Window io;
	char what[128];
	int e;

	e = create_eye(0x7fffff, ids[2]);
	snprintf(what, sizeof(what), "CreateEyeBuffer on no window: "
		 "BadWindow (got %d)", e);
	check(e == BadWindow, what);
	a.override_redirect = True;
	io = XCreateWindow(dpy, RootWindow(dpy, scr), 0, 0, 10, 10, 0, 0,
			   InputOnly, CopyFromParent, CWOverrideRedirect, &a);
	e = create_eye(io, ids[3]);
	snprintf(what, sizeof(what), "CreateEyeBuffer on an InputOnly window: "
		 "BadMatch (got %d)", e);
	check(e == BadMatch, what);
	XDestroyWindow(dpy, io);
	e = create_eye(s, ids[4]);
	snprintf(what, sizeof(what), "a second eye buffer: BadAccess (got %d)",
		 e);
	check(e == BadAccess, what);
	e = create_eye(s, eye);
	snprintf(what, sizeof(what), "an eye buffer id in use: BadIDChoice "
		 "(got %d)", e);
	check(e == BadIDChoice, what);
	e = destroy_eye(s);
	snprintf(what, sizeof(what), "DestroyEyeBuffer of a window: "
		 "BadDrawable (got %d)", e);
	check(e == BadDrawable, what);
}

int main(int argc, char **argv)
{
	const char *name = argc > 1 ? argv[1] : NULL;
	int want_view = -1, no_stereo = 0, stereo, view, ev, er, vmaj, vmin;
	Window s, m;
	XID eye;
	GC gc;
	scene sc = { 0 };
	char what[160];

	for (int i = 2; i < argc; i++) {
		if (!strcmp(argv[i], "--view") && i + 1 < argc) {
			i++;
			want_view = !strcmp(argv[i], "left") ? 0
				  : !strcmp(argv[i], "right") ? 1 : 2;
		} else if (!strcmp(argv[i], "--monitor") && i + 1 < argc) {
			xwd_path = argv[++i];
		} else if (!strcmp(argv[i], "--no-stereo")) {
			no_stereo = 1;
		}
	}
	for (int tries = 0; tries < 20 && !dpy; tries++)
		if (!(dpy = XOpenDisplay(name)))
			usleep(500000);
	if (!dpy || !XQueryExtension(dpy, TITANSTEREO_NAME, &st_major, &ev,
				     &er) ||
	    !titan3d_open(dpy, &t3d_major, &vmaj, &vmin)) {
		fprintf(stderr, "stereo: no display, TITAN-STEREO or "
			"TITAN-3D\n");
		return 2;
	}
	scr = DefaultScreen(dpy);
	for (int k = 0; k < 8; k++) {
		ids[k] = XAllocID(dpy);
		XNoOp(dpy); /* Xlib fetches the next id at its next call */
	}
	XSetErrorHandler(on_error);
	check(query(&stereo, &view), "QueryVersion 1.0");
	if (no_stereo) {
		int e;

		check(!stereo, "QueryVersion: not in the stereo mode");
		s = make_window(20, 20, SW, SH, BW, 0);
		e = create_eye(s, ids[0]);
		snprintf(what, sizeof(what), "CreateEyeBuffer without -stereo: "
			 "BadMatch (got %d)", e);
		check(e == BadMatch, what);
		printf("%d passed, %d failed\n", npass, nfail);
		return nfail ? 1 : 0;
	}
	snprintf(what, sizeof(what), "QueryVersion: stereo mode, view %d "
		 "(want %d)", view, want_view);
	check(stereo && view == want_view, what);

	s = make_window(20, 20, SW, SH, BW, 0);
	eye = ids[0];
	snprintf(what, sizeof(what), "CreateEyeBuffer (error %d)",
		 create_eye(s, eye));
	check(last_error == 0, what);
	gc = XCreateGC(dpy, s, 0, NULL);
	/* the left eye: the window; the right: its eye buffer */
	fill(s, gc, 0xc00000, 0, 0, SW, SH);
	fill(s, gc, 0x00c000, 10, 10, 20, 20);
	fill(eye, gc, 0x0000c0, 0, 0, SW, SH);
	fill(eye, gc, 0xc0c000, 50, 20, 20, 20);
	fill(eye, gc, 0x00c0c0, 90, 50, 10, 10);
	m = make_window(90, 50, 60, 40, 0, 0x808080);
	fill(m, gc, 0xc000c0, 5, 5, 20, 10);
	XSync(dpy, False);
	sc.sx = 20 + BW;
	sc.sy = 20 + BW;
	sc.sw = SW;
	sc.sh = SH;
	sc.mx = 90, sc.my = 50, sc.mw = 60, sc.mh = 40;
	sc.has_eye = 1;
	sc.eye = XGetImage(dpy, eye, 0, 0, SW, SH, AllPlanes, ZPixmap);
	check(sc.eye && (XGetPixel(sc.eye, 55, 25) & 0xffffff) == 0xc0c000 &&
	      (XGetPixel(sc.eye, 5, 5) & 0xffffff) == 0x0000c0,
	      "GetImage of the eye buffer gives the right eye as drawn");
	expect_monitor(&sc, view, "drawn");
	errors(s, eye);
	{
		/* the left eye double-buffered: swapped by copy */
		XdbeBackBuffer bb = XdbeAllocateBackBufferName(dpy, s,
							       XdbeUndefined);
		XdbeSwapInfo si = { s, XdbeUndefined };
		long long c0 = stat_of(TITAN3D_STAT_DBE_SWAPS_COPY);
		long long s0 = stat_of(TITAN3D_STAT_DBE_SWAPS_SELECT);

		fill(bb, gc, 0x505050, 0, 0, SW, SH);
		fill(bb, gc, 0xff8000, 30, 30, 30, 20);
		XdbeSwapBuffers(dpy, &si, 1);
		XSync(dpy, False);
		expect_monitor(&sc, view, "the left eye swapped by DBE");
		snprintf(what, sizeof(what), "a stereo window's DBE swap: "
			 "%lld by copy, %lld by select (want 1, 0)",
			 stat_of(TITAN3D_STAT_DBE_SWAPS_COPY) - c0,
			 stat_of(TITAN3D_STAT_DBE_SWAPS_SELECT) - s0);
		check(stat_of(TITAN3D_STAT_DBE_SWAPS_COPY) - c0 == 1 &&
		      stat_of(TITAN3D_STAT_DBE_SWAPS_SELECT) == s0, what);
		XdbeDeallocateBackBufferName(dpy, bb);
	}

	XMoveWindow(dpy, s, 200, 120);
	XSync(dpy, False);
	sc.sx = 200 + BW;
	sc.sy = 120 + BW;
	expect_monitor(&sc, view, "moved");

	/* drawn again after the move: the right eye follows */
	fill(eye, gc, 0x606000, 0, 40, SW, 20);
	XSync(dpy, False);
	XDestroyImage(sc.eye);
	sc.eye = XGetImage(dpy, eye, 0, 0, SW, SH, AllPlanes, ZPixmap);
	expect_monitor(&sc, view, "the eye buffer drawn again");

	/* resized: the eye buffer follows, its old pixels at the top left */
	XResizeWindow(dpy, s, SW + 40, SH + 20);
	XSync(dpy, False);
	sc.sw = SW + 40;
	sc.sh = SH + 20;
	XDestroyImage(sc.eye);
	sc.eye = XGetImage(dpy, eye, 0, 0, (unsigned)sc.sw, (unsigned)sc.sh,
			   AllPlanes, ZPixmap);
	check(sc.eye && (XGetPixel(sc.eye, 55, 25) & 0xffffff) == 0xc0c000 &&
	      (XGetPixel(sc.eye, SW + 10, SH + 10) & 0xffffff) == 0,
	      "resized: the eye buffer keeps its pixels, black beyond");
	expect_monitor(&sc, view, "resized");
	fill(eye, gc, 0xe0e0e0, SW, SH, 40, 20);
	XSync(dpy, False);
	XDestroyImage(sc.eye);
	sc.eye = XGetImage(dpy, eye, 0, 0, (unsigned)sc.sw, (unsigned)sc.sh,
			   AllPlanes, ZPixmap);
	expect_monitor(&sc, view, "drawn in the eye buffer's new part");

	snprintf(what, sizeof(what), "DestroyEyeBuffer (error %d)",
		 destroy_eye(eye));
	check(last_error == 0, what);
	sc.has_eye = 0;
	expect_monitor(&sc, view, "the eye buffer destroyed");

	/* a stereo window that dies takes its eye buffer along */
	eye = ids[1];
	snprintf(what, sizeof(what), "CreateEyeBuffer again (error %d)",
		 create_eye(s, eye));
	check(last_error == 0, what);
	XDestroyWindow(dpy, s);
	XSync(dpy, False);
	last_error = 0;
	fill(eye, gc, 0, 0, 0, 1, 1);
	XSync(dpy, False);
	snprintf(what, sizeof(what), "the window destroyed: its eye buffer is "
		 "gone (BadDrawable, got %d)", last_error);
	check(last_error == BadDrawable, what);
	expect_monitor(&sc, view, "the stereo window destroyed");
	printf("%d passed, %d failed\n", npass, nfail);
	return nfail ? 1 : 0;
}

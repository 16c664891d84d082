/*
 * tests/video: a double-buffered animation sampled on the monitor (§3.2,
 * §5: what the viewer sees is the display buffer after the RAMDACs). A
 * child process animates a 24-bit window: each frame fills the DBE back
 * buffer with a colour that encodes the frame number, draws 40 small
 * rectangles of a second colour one request (and one round trip) at a
 * time, then swaps. The
 * parent samples the window's rows of the monitor image (TITAN-3D
 * GetMonitorImage, one request: one moment) and checks every sample is
 * one whole frame, pixel for pixel. With --single the child draws
 * straight into the window instead: then half-drawn frames are expected
 * to be seen (a check that the sampler can see them). The statistics'
 * DBE swaps must count at least every frame seen (none without DBE): by
 * copy, or with --select (a -vram 1m server, §3.2) by display-buffer
 * select, and then none by copy.
 *
 *   dbeanim DISPLAY [--single] [--select] [--samples N]
 *
 * Prints "N passed, N failed" (samples); --single inverts the verdict.
 */
#include <X11/Xlib.h>
#include <X11/extensions/Xdbe.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "titan3d_client.h"

#define WW 160
#define WH 64 /* one GetMonitorImage request */
#define NRECT 40

static uint32_t back_colour(int f)
{
	return 0x200000u | (uint32_t)(f & 0xffff);
}

static uint32_t rect_colour(int f)
{
	return 0xd00000u | (uint32_t)(f & 0xffff);
}

static void rect_of(int f, int k, int *x, int *y)
{
	*x = (f * 13 + k * 37) % (WW - 6);
	*y = (f * 5 + k * 11) % (WH - 6);
}

static void animate(const char *name, Window win, int single)
{
	Display *d = NULL;
	XdbeBackBuffer b;

	for (int tries = 0; tries < 20 && !d; tries++)
		if (!(d = XOpenDisplay(name)))
			usleep(500000);
	Drawable dst;
	GC gc;

	if (!d)
		_exit(2);
	b = single ? 0 : XdbeAllocateBackBufferName(d, win, XdbeUndefined);
	dst = single ? win : b;
	gc = XCreateGC(d, dst, 0, NULL);
	for (int f = 1;; f++) {
		XSetForeground(d, gc, back_colour(f));
		XFillRectangle(d, dst, gc, 0, 0, WW, WH);
		XSetForeground(d, gc, rect_colour(f));
		for (int k = 0; k < NRECT; k++) {
			int x, y;

			rect_of(f, k, &x, &y);
			XFillRectangle(d, dst, gc, x, y, 6, 6);
			/* a round trip a rectangle: the server goes idle
			 * between them, so its refresh (block handler) and
			 * the sampler's request can fall inside a frame */
			XSync(d, False);
		}
		if (!single) {
			XdbeSwapInfo si = { win, XdbeUndefined };

			XdbeSwapBuffers(d, &si, 1);
		}
		XSync(d, False);
	}
}

/* Whether rows hold exactly frame f for some f (both colours carry f in
 * their low 16 bits); *frame gets it. */
static int whole_frame(const uint32_t *px, int stride, int *frame)
{
	uint32_t bg = px[0] & 0xffffff;
	int f = (int)(bg & 0xffff);
	static uint32_t want[WW * WH];

	/* (0,0) is the frame's background or one of its rectangles */
	if ((bg & 0xff0000) != 0x200000u && (bg & 0xff0000) != 0xd00000u)
		f = -1;
	*frame = f;
	if (f < 0)
		return 0;
	for (int i = 0; i < WW * WH; i++)
		want[i] = back_colour(f);
	for (int k = 0; k < NRECT; k++) {
		int x, y;

		rect_of(f, k, &x, &y);
		for (int j = 0; j < 6; j++)
			for (int i = 0; i < 6; i++)
				want[(y + j) * WW + x + i] = rect_colour(f);
	}
	for (int y = 0; y < WH; y++)
		for (int x = 0; x < WW; x++)
			if ((px[(size_t)y * stride + x] & 0xffffff) !=
			    want[y * WW + x])
				return 0;
	return 1;
}

/* Before the animator's first swap the window is its black background. */
static int f_before_first(const uint32_t *px, int stride)
{
	for (int y = 0; y < WH; y++)
		for (int x = 0; x < WW; x++)
			if (px[(size_t)y * stride + x] & 0xffffff)
				return 0;
	return 1;
}

/* A statistics scalar (TITAN-3D GetStatistics): DBE swaps by copy or by
 * select. */
static long long stat_scalar(Display *d, int major, int screen, int k)
{
	titan3d_stats st;
	long long n;

	if (!titan3d_get_stats(d, major, screen, &st))
		return -1000000;
	n = st.num_scalars > k ? (long long)st.scalar[k] : -1000000;
	titan3d_stats_free(&st);
	return n;
}

int main(int argc, char **argv)
{
	const char *name = argc > 1 ? argv[1] : NULL;
	int single = 0, select = 0, samples = 300, major, vmaj, vmin;
	int screen = -1;
	int whole = 0, torn = 0, frames_seen = 0, last = -1;
	Display *d;
	Window win;
	XSetWindowAttributes a;
	pid_t kid;
	uint32_t *px;
	long long swaps0, swaps, other0, other;
	int kind = TITAN3D_STAT_DBE_SWAPS_COPY;
	int other_kind = TITAN3D_STAT_DBE_SWAPS_SELECT;
	int statbad, waited = 0;

	for (int i = 2; i < argc; i++) {
		if (!strcmp(argv[i], "--single"))
			single = 1;
		else if (!strcmp(argv[i], "--select"))
			select = 1;
		else if (!strcmp(argv[i], "--samples") && i + 1 < argc)
			samples = atoi(argv[++i]);
	}
	/* a loaded host's fresh server may not accept at once */
	for (int tries = 0; tries < 20; tries++) {
		d = titan3d_connect("dbeanim", name, &screen, &major, &vmaj,
				    &vmin);
		if (d)
			break;
		usleep(500000);
	}
	if (!d)
		return 2;
	if (!single && !XdbeQueryExtension(d, &vmaj, &vmin)) {
		fprintf(stderr, "dbeanim: no DOUBLE-BUFFER extension\n");
		return 2;
	}
	a.override_redirect = True;
	a.background_pixel = 0;
	win = XCreateWindow(d, RootWindow(d, screen), 0, 0, WW, WH, 0,
			    CopyFromParent, InputOutput, CopyFromParent,
			    CWOverrideRedirect | CWBackPixel, &a);
	XMapRaised(d, win);
	XSync(d, False);
	px = malloc((size_t)DisplayWidth(d, screen) * WH * 4);
	if (select) {
		kind = TITAN3D_STAT_DBE_SWAPS_SELECT;
		other_kind = TITAN3D_STAT_DBE_SWAPS_COPY;
	}
	swaps0 = stat_scalar(d, major, screen, kind);
	other0 = stat_scalar(d, major, screen, other_kind);
	kid = fork();
	if (kid == 0) {
		/* the animator dies with the sampler */
		signal(SIGALRM, SIG_DFL);
		alarm(120);
		animate(name, win, single);
	}
	usleep(100000);
	for (int s = 0; s < samples; s++) {
		int w, h, f;

		if (!titan3d_get_monitor_rows(d, major, screen, 0, WH, px,
					      (size_t)DisplayWidth(d, screen) *
					      WH, &w, &h))
			break;
		if (last < 0 && f_before_first(px, w) && waited++ < 5000) {
			/* the first frame is not swapped in yet */
			s--;
			usleep(1000);
			continue;
		}
		if (whole_frame(px, w, &f)) {
			whole++;
			if (f != last)
				frames_seen++;
			last = f;
		} else {
			torn++;
			if (!single && torn <= 3)
				printf("FAIL sample %d: not one whole frame "
				       "(frame %d's background at 0,0)\n", s, f);
		}
		usleep(3000);
	}
	kill(kid, SIGKILL);
	waitpid(kid, NULL, 0);
	XSync(d, False);
	swaps = stat_scalar(d, major, screen, kind) - swaps0;
	other = stat_scalar(d, major, screen, other_kind) - other0;
	printf("%d samples: %d whole frames (%d different), %d half-drawn; "
	       "%lld DBE swaps by %s, %lld by %s in the statistics\n",
	       whole + torn, whole, frames_seen, torn, swaps,
	       select ? "select" : "copy", other, select ? "copy" : "select");
	/* every frame seen was swapped in, all of one kind; without DBE
	 * nothing was */
	statbad = single ? swaps != 0 || other != 0
			 : swaps < frames_seen || other != 0;
	if (statbad)
		printf("FAIL the statistics count %lld swaps by %s and %lld by "
		       "%s, want %s %d and 0\n", swaps,
		       select ? "select" : "copy", other,
		       select ? "copy" : "select",
		       single ? "exactly" : "at least",
		       single ? 0 : frames_seen);
	if (single) {
		/* the sampler must be able to see a frame being drawn */
		printf("%d passed, %d failed\n", (torn > 0) + !statbad,
		       (torn == 0) + statbad);
		return torn > 0 && !statbad ? 0 : 1;
	}
	/* every sample whole, the animation did move, every swap counted */
	printf("%d passed, %d failed\n", whole + (frames_seen > 1) + !statbad,
	       torn + (frames_seen <= 1) + statbad);
	return torn == 0 && frames_seen > 1 && !statbad ? 0 : 1;
}

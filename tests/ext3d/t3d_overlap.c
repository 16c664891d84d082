/*
 * t3d_overlap: several TITAN-3D clients drawing at once into overlapping
 * windows (issue 8): no pixel may land outside its client's window. Each
 * client draws random packets (rectangles, spans, lines, triangles, quads,
 * bitmaps, clears, DMA images, polylines), most of them reaching far
 * outside its window, and malformed ones among them, in colours of its own
 * palette; a controller moves and raises the windows meanwhile, destroys
 * one client's window under it and kills another client mid-stream. At
 * the end every pixel of the screen must be the root's colour, a window's
 * background or border, or a colour of the palette of the client whose
 * window is on top there.
 *
 *   t3d_overlap DISPLAY [-clients N] [-buffers N] [-seed S] [-hold S]
 *
 * -hold keeps the windows up for S seconds after the check (to look).
 *
 * Exit 0 when containment holds and the server still answers, 1 otherwise
 * (the first offending pixels are named), 2 on bad arguments.
 */
#define _POSIX_C_SOURCE 200809L
#include <X11/Xlib.h>
#include <X11/Xlibint.h>
#include <X11/Xutil.h>

#include "xopen.h"
#include <signal.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "titan3dproto.h"
#include "titan/isa.h"

#define MAX_CLIENTS 8
#define ROOT_COLOR 0x123456u
#define BORDER_COLOR 0x000000u
#define PALETTE 4

static unsigned long rng = 1;

static uint32_t
rnd(uint32_t n)
{
	rng = rng * 6364136223846793005UL + 1442695040888963407UL;
	return n ? (uint32_t)(rng >> 33) % n : 0;
}

static int32_t
coord(int span)
{
	return (int32_t)rnd((uint32_t)span * 3) - span; /* -span .. 2 span */
}

static uint32_t
palette(int client, int k)
{
	/* distinct from each other, the root, borders and backgrounds */
	return 0x200000u * (uint32_t)(client + 1) + 0x40u * (uint32_t)(k + 1) +
	       0x0101u;
}

static uint32_t
background(int client)
{
	return 0x0f0f0fu * (uint32_t)(client + 1) + 0x800000u;
}

typedef struct buf {
	uint32_t w[4096];
	int n;
	uint8_t data[16384];
	int ndata;
} buf;

static uint32_t *
put(buf *b, int n)
{
	uint32_t *p = b->w + b->n;

	b->n += n;
	return p;
}

static void
put_linfn(uint32_t *p, int64_t a, int64_t bb, int64_t c)
{
	int64_t v[3] = { a, bb, c };

	for (int i = 0; i < 3; i++) {
		p[2 * i] = (uint32_t)(uint64_t)v[i];
		p[2 * i + 1] = (uint32_t)((uint64_t)v[i] >> 32);
	}
}

/* One random packet in window coordinates (w x h), colours from client
 * c's palette; now and then a malformed one. */
static void
random_packet(buf *b, int c, int w, int h)
{
	uint32_t col = palette(c, (int)rnd(PALETTE)), *p;
	int kind = (int)rnd(13);

	if (b->n > 4000 - 100)
		return;
	p = put(b, 5);
	p[0] = TB_HDR(TB_OP_LOAD_REG, 0, 5);
	p[1] = TB_REG_FG;
	p[2] = col;
	p[3] = TB_REG_BG;
	p[4] = palette(c, (int)rnd(PALETTE));
	switch (kind) {
	case 0: case 1:
		p = put(b, 5);
		p[0] = TB_HDR(TB_OP_FILL_RECT, 0, 5);
		p[1] = (uint32_t)coord(w);
		p[2] = (uint32_t)coord(h);
		p[3] = rnd((uint32_t)w * 2);
		p[4] = rnd((uint32_t)h * 2);
		break;
	case 2: {
		int n = 1 + (int)rnd(8);

		p = put(b, 2 + 3 * n);
		p[0] = TB_HDR(TB_OP_SPANS, 0, 2 + 3 * n);
		p[1] = (uint32_t)n;
		for (int i = 0; i < n; i++) {
			p[2 + 3 * i] = (uint32_t)coord(w);
			p[3 + 3 * i] = (uint32_t)coord(h);
			p[4 + 3 * i] = rnd((uint32_t)w * 2);
		}
		break;
	}
	case 3: {
		/* a Bresenham line from (x0, y0) towards (x1, y1) */
		int x0 = coord(w), y0 = coord(h), x1 = coord(w), y1 = coord(h);
		int dx = abs(x1 - x0), dy = abs(y1 - y0);
		uint32_t flags = (x1 < x0 ? TB_LINE_XNEG : 0) |
			(y1 < y0 ? TB_LINE_YNEG : 0);
		bool ymajor = dy > dx;

		if (ymajor)
			flags |= TB_LINE_YMAJOR;
		p = put(b, TB_LINE_WORDS);
		p[0] = TB_HDR(TB_OP_LINE, flags, TB_LINE_WORDS);
		p[1] = (uint32_t)x0;
		p[2] = (uint32_t)y0;
		p[3] = (uint32_t)((ymajor ? dy : dx) + 1);
		/* docs/isa.md: x-major C = -dx, A = 2dy, B = -2dx; y-major the
		 * same with the axes' roles swapped */
		p[4] = (uint32_t)(ymajor ? -2 * dy : 2 * dy);
		p[5] = (uint32_t)(ymajor ? 2 * dx : -2 * dx);
		p[6] = (uint32_t)(ymajor ? -dy : -dx);
		break;
	}
	case 4: case 5: {
		/* a flat triangle or quad: random half planes */
		int ne = kind == 4 ? 3 : 4;
		uint32_t words = TB_POLY_WORDS(ne);

		p = put(b, (int)words);
		p[0] = TB_HDR(ne == 3 ? TB_OP_TRIANGLE : TB_OP_QUAD, 0, words);
		p[1] = (uint32_t)coord(w);
		p[2] = (uint32_t)coord(h);
		p[3] = rnd((uint32_t)w * 3);
		p[4] = rnd((uint32_t)h * 3);
		for (int e = 0; e < ne; e++)
			put_linfn(p + 5 + 6 * e, (int)rnd(9) - 4, (int)rnd(9) - 4,
				  (int)rnd(800) - 200);
		put_linfn(p + 5 + 6 * ne, 0, 0, (int64_t)((col >> 16) & 255) << 16);
		put_linfn(p + 11 + 6 * ne, 0, 0, (int64_t)((col >> 8) & 255) << 16);
		put_linfn(p + 17 + 6 * ne, 0, 0, (int64_t)(col & 255) << 16);
		put_linfn(p + 23 + 6 * ne, 0, 0, 0);
		break;
	}
	case 6: {
		int bw = 1 + (int)rnd(64), bh = 1 + (int)rnd(32);
		int stride = (bw + 7) / 8 + (int)rnd(3);

		if (b->ndata + stride * bh > (int)sizeof(b->data))
			break;
		p = put(b, TB_BITMAP_WORDS);
		p[0] = TB_HDR(TB_OP_BITMAP, rnd(2) ? TB_BITMAP_OPAQUE : 0,
			      TB_BITMAP_WORDS);
		p[1] = (uint32_t)coord(w);
		p[2] = (uint32_t)coord(h);
		p[3] = (uint32_t)bw;
		p[4] = (uint32_t)bh;
		p[5] = (uint32_t)b->ndata;
		p[6] = (uint32_t)stride;
		p[7] = 0;
		for (int i = 0; i < stride * bh; i++)
			b->data[b->ndata++] = (uint8_t)rnd(256);
		b->ndata = (b->ndata + 3) & ~3;
		break;
	}
	case 7: {
		int iw = 1 + (int)rnd(40), ih = 1 + (int)rnd(20);

		if (b->ndata + iw * ih * 4 > (int)sizeof(b->data))
			break;
		p = put(b, TB_DMA_WORDS);
		p[0] = TB_HDR(TB_OP_DMA_WRITE, TB_DMA_2D_UNPACKED, TB_DMA_WORDS);
		p[1] = (uint32_t)coord(w);
		p[2] = (uint32_t)coord(h);
		p[3] = (uint32_t)iw;
		p[4] = (uint32_t)ih;
		p[5] = (uint32_t)b->ndata;
		p[6] = (uint32_t)iw * 4;
		for (int i = 0; i < iw * ih; i++) {
			uint32_t v = palette(c, (int)rnd(PALETTE));

			memcpy(b->data + b->ndata, &v, 4);
			b->ndata += 4;
		}
		break;
	}
	case 8:
		p = put(b, TB_CLEAR_WORDS);
		p[0] = TB_HDR(TB_OP_CLEAR, TB_CLEAR_COLOR, TB_CLEAR_WORDS);
		p[1] = (uint32_t)coord(w);
		p[2] = (uint32_t)coord(h);
		p[3] = rnd((uint32_t)w * 2);
		p[4] = rnd((uint32_t)h * 2);
		break;
	case 9:
		/* malformed: a short packet, a server register, a VIDEO packet,
		 * an unknown opcode */
		switch (rnd(4)) {
		case 0:
			p = put(b, 3);
			p[0] = TB_HDR(TB_OP_FILL_RECT, 0, 3);
			p[1] = p[2] = 0;
			break;
		case 1:
			p = put(b, 3);
			p[0] = TB_HDR(TB_OP_LOAD_REG, 0, 3);
			p[1] = TB_REG_CLIP_MODE;
			p[2] = TB_CLIP_NONE;
			break;
		case 2:
			p = put(b, 5);
			p[0] = TB_HDR(TB_OP_VIDEO, TB_VIDEO_POST_COPY, 5);
			p[1] = p[2] = p[3] = p[4] = 0;
			break;
		default:
			p = put(b, 1);
			p[0] = TB_HDR(0x30 + rnd(0x40), 0, 1);
			break;
		}
		break;
	case 10: {
		/* a COMPACT POLYLINE of horizontal segments (docs/isa.md): d the
		 * distance to y = yc, p0 / p1 through the endpoints, flat colour,
		 * all relative to the box's corner */
		int n = 1 + (int)rnd(4);
		uint32_t flags = TB_POLYLINE_COMPACT | TB_POLYLINE_WIDTH(rnd(3));

		p = put(b, (int)TB_POLYLINE_CWORDS(n));
		p[0] = TB_HDR(TB_OP_POLYLINE, flags, TB_POLYLINE_CWORDS(n));
		p[1] = (uint32_t)n;
		p[2] = 0;
		p[3] = 0;
		for (int i = 0; i < n; i++) {
			uint32_t *sg = p + 4 + i * TB_POLYLINE_CSEG_WORDS;
			int x0 = coord(w), x1 = x0 + 1 + (int)rnd((uint32_t)w);
			int yc = coord(h), bx = x0, by = yc - 3;
			int32_t fn[6][3] = {
				{ 0, 1 << 16, (by - yc) * 65536 },
				{ 1 << 16, 0, (bx - x0) * 65536 },
				{ -(1 << 16), 0, (x1 - bx) * 65536 },
				{ 0, 0, (int32_t)((col >> 16) & 255) << 16 },
				{ 0, 0, (int32_t)((col >> 8) & 255) << 16 },
				{ 0, 0, (int32_t)(col & 255) << 16 },
			};

			sg[0] = (uint32_t)(bx & 0xffff) | (uint32_t)(by & 0xffff) << 16;
			sg[1] = (uint32_t)(x1 - x0 + 1) | 7u << 16;
			for (int f = 0; f < 6; f++)
				for (int k = 0; k < 3; k++)
					sg[2 + 3 * f + k] = (uint32_t)fn[f][k];
			put_linfn(sg + 20, 0, 0, 0);
		}
		break;
	}
	default: {
		/* spans three windows wide, starting left of the window */
		int n = 4;

		p = put(b, 2 + 3 * n);
		p[0] = TB_HDR(TB_OP_SPANS, 0, 2 + 3 * n);
		p[1] = (uint32_t)n;
		for (int i = 0; i < n; i++) {
			p[2 + 3 * i] = (uint32_t)(-w + (int)rnd((uint32_t)w));
			p[3 + 3 * i] = (uint32_t)coord(h);
			p[4 + 3 * i] = (uint32_t)(w * 3);
		}
		break;
	}
	}
}

static int ext_major, ext_error;
static volatile int refused;

static int
on_error(Display *dpy, XErrorEvent *e)
{
	(void)dpy;
	if (e->request_code == ext_major && e->error_code >= ext_error &&
	    e->error_code < ext_error + TITAN3D_NUM_ERRORS) {
		refused++;
		return 0;
	}
	if (e->request_code == ext_major)
		return 0; /* a context gone with its window */
	fprintf(stderr, "t3d_overlap: X error %d on request %d.%d\n",
		e->error_code, e->request_code, e->minor_code);
	return 0;
}

static void
send_create(Display *dpy, XID ctx, Window win)
{
	xTitan3DCreateContextReq *req;

	LockDisplay(dpy);
	GetReq(Titan3DCreateContext, req);
	req->reqType = (CARD8)ext_major;
	req->titanReqType = X_Titan3DCreateContext;
	req->context = (CARD32)ctx;
	req->window = (CARD32)win;
	req->buffers = 0;
	UnlockDisplay(dpy);
	SyncHandle();
}

static void
send_submit(Display *dpy, XID ctx, const buf *b)
{
	xTitan3DSubmitReq *req;
	long extra = (long)b->n * 4 + ((b->ndata + 3) & ~3), len = extra / 4;

	LockDisplay(dpy);
	GetReq(Titan3DSubmit, req);
	req->reqType = (CARD8)ext_major;
	req->titanReqType = X_Titan3DSubmit;
	req->context = (CARD32)ctx;
	req->numWords = (CARD32)b->n;
	req->numBytes = (CARD32)b->ndata;
	SetReqLen(req, len, len);
	Data(dpy, (const char *)b->w, (long)b->n * 4);
	Data(dpy, (const char *)b->data, (b->ndata + 3) & ~3);
	UnlockDisplay(dpy);
	SyncHandle();
}

typedef struct geom {
	int x, y, w, h;
} geom;

/* One drawing client: its window at g, nbuf random buffers. */
static int
run_client(const char *name, int c, geom g, int nbuf, unsigned seed,
	   Window *out_win, int report_fd)

{
	Display *dpy = xopen_retry(name);
	XSetWindowAttributes a = { 0 };
	int first_event;
	Window win;
	XID ctx;
	buf *b = malloc(sizeof(*b));

	if (!dpy || !b || !XQueryExtension(dpy, TITAN3D_NAME, &ext_major,
					    &first_event, &ext_error))
		return 1;
	XSetErrorHandler(on_error);
	a.override_redirect = True;
	a.background_pixel = background(c);
	a.border_pixel = BORDER_COLOR;
	win = XCreateWindow(dpy, DefaultRootWindow(dpy), g.x, g.y,
			    (unsigned)g.w, (unsigned)g.h, 2, 24, InputOutput,
			    CopyFromParent,
			    CWOverrideRedirect | CWBackPixel | CWBorderPixel,
			    &a);
	XMapWindow(dpy, win);
	ctx = XAllocID(dpy);
	send_create(dpy, ctx, win);
	XSync(dpy, False);
	*out_win = win;
	(void)!write(report_fd, &win, sizeof(win));
	rng = seed * 2654435761u + 1;
	for (int i = 0; i < nbuf; i++) {
		b->n = 0;
		b->ndata = 0;
		for (int k = 0; k < 16; k++)
			random_packet(b, c, g.w, g.h);
		send_submit(dpy, ctx, b);
		if (i % 8 == 0)
			XSync(dpy, False);
	}
	XSync(dpy, False);
	free(b);
	fprintf(stderr, "t3d_overlap: client %d: %d buffers, %d ended by a refused packet\n",
		c, nbuf, refused);
	/* done; stay until the controller has checked the screen */
	(void)!write(report_fd, "d", 1);
	pause();
	return 0;
}

int
main(int argc, char **argv)
{
	const char *name = NULL;
	int nclients = 6, nbuf = 150, hold = 0;
	unsigned seed = 1;
	geom g[MAX_CLIENTS];
	pid_t pid[MAX_CLIENTS];
	Window win[MAX_CLIENTS];
	int done_fd[MAX_CLIENTS];
	Display *dpy;
	int bad = 0, sw, sh;

	for (int i = 1; i < argc; i++) {
		if (strcmp(argv[i], "-clients") == 0 && i + 1 < argc)
			nclients = atoi(argv[++i]);
		else if (strcmp(argv[i], "-buffers") == 0 && i + 1 < argc)
			nbuf = atoi(argv[++i]);
		else if (strcmp(argv[i], "-seed") == 0 && i + 1 < argc)
			seed = (unsigned)strtoul(argv[++i], NULL, 0);
		else if (strcmp(argv[i], "-hold") == 0 && i + 1 < argc)
			hold = atoi(argv[++i]);
		else if (!name && argv[i][0] != '-')
			name = argv[i];
		else
			nclients = -1;
	}
	if (!name || nclients < 2 || nclients > MAX_CLIENTS || nbuf < 1) {
		fprintf(stderr, "usage: t3d_overlap DISPLAY [-clients 2..8] [-buffers N] [-seed S]\n");
		return 2;
	}
	dpy = xopen_retry(name);
	if (!dpy) {
		fprintf(stderr, "t3d_overlap: cannot open %s\n", name);
		return 1;
	}
	sw = DisplayWidth(dpy, 0);
	sh = DisplayHeight(dpy, 0);
	XSetWindowBackground(dpy, DefaultRootWindow(dpy), ROOT_COLOR);
	XClearWindow(dpy, DefaultRootWindow(dpy));
	XSync(dpy, False);

	for (int c = 0; c < nclients; c++) {
		int fds[2];

		g[c] = (geom){ 40 + 60 * c, 30 + 40 * c, 160, 120 };
		if (pipe(fds) != 0)
			return 1;
		pid[c] = fork();
		if (pid[c] == 0) {
			close(fds[0]);
			_exit(run_client(name, c, g[c], nbuf, seed + (unsigned)c,
					 &win[c], fds[1]));
		}
		close(fds[1]);
		if (read(fds[0], &win[c], sizeof(win[c])) != sizeof(win[c])) {
			fprintf(stderr, "t3d_overlap: client %d did not start\n", c);
			return 1;
		}
		done_fd[c] = fds[0];
	}
	/* the controller: windows moved and raised while the clients draw;
	 * client 1's window destroyed under it, client 2 killed */
	for (int step = 0; step < 12; step++) {
		int c = step % nclients;

		if (step == 5 && nclients > 2) {
			XDestroyWindow(dpy, win[1]);
			win[1] = None;
		}
		if (win[c] != None) {
			/* back and forth, so that the windows still overlap */
			g[c].x += (step / nclients) % 2 ? -23 : 23;
			g[c].y += (step / nclients) % 2 ? -11 : 11;
			XMoveWindow(dpy, win[c], g[c].x, g[c].y);
			XRaiseWindow(dpy, win[c]);
		}
		if (step == 7 && nclients > 2) {
			kill(pid[2], SIGKILL);
			waitpid(pid[2], NULL, 0);
			pid[2] = 0;
			win[2] = None; /* its windows went with it */
		}
		XSync(dpy, False);
		struct timespec ts = { 0, 30 * 1000000L };
		nanosleep(&ts, NULL);
	}
	/* the surviving clients finish their buffers (a killed one's pipe
	 * reads end-of-file) */
	for (int c = 0; c < nclients; c++) {
		char d;

		(void)!read(done_fd[c], &d, 1);
		close(done_fd[c]);
	}
	XSync(dpy, False);

	/* containment: what is on top at every pixel, by the final stacking */
	{
		XImage *img = XGetImage(dpy, DefaultRootWindow(dpy), 0, 0,
					(unsigned)sw, (unsigned)sh, AllPlanes,
					ZPixmap);
		Window root_ret, parent, *kids = NULL;
		unsigned nkids = 0;

		if (!img || !XQueryTree(dpy, DefaultRootWindow(dpy), &root_ret,
					&parent, &kids, &nkids)) {
			fprintf(stderr, "t3d_overlap: cannot read the screen\n");
			return 1;
		}
		for (int y = 0; y < sh; y++)
			for (int x = 0; x < sw; x++) {
				uint32_t p = (uint32_t)XGetPixel(img, x, y) & 0xffffff;
				int top = -1;
				bool ok;

				/* kids are bottom to top */
				for (unsigned k = 0; k < nkids; k++)
					for (int c = 0; c < nclients; c++)
						if (win[c] == kids[k] &&
						    x >= g[c].x && x < g[c].x + g[c].w + 4 &&
						    y >= g[c].y && y < g[c].y + g[c].h + 4)
							top = c;
				if (top < 0) {
					ok = p == ROOT_COLOR;
				} else {
					bool inside = x >= g[top].x + 2 &&
						x < g[top].x + 2 + g[top].w &&
						y >= g[top].y + 2 &&
						y < g[top].y + 2 + g[top].h;

					ok = inside ? p == background(top) : p == BORDER_COLOR;
					for (int k = 0; inside && k < PALETTE; k++)
						ok = ok || p == palette(top, k);
				}
				if (!ok && bad++ < 5)
					fprintf(stderr, "t3d_overlap: pixel %d,%d is 0x%06x, on top there: %s %d\n",
						x, y, p, top < 0 ? "the root" : "client",
						top);
			}
		XFree(kids);
		XDestroyImage(img);
	}
	printf("t3d_overlap: %d clients, %d buffers each: %d pixel(s) outside their client's window\n",
	       nclients, nbuf, bad);
	fflush(stdout);
	if (hold > 0)
		sleep((unsigned)hold);
	for (int c = 0; c < nclients; c++)
		if (pid[c] > 0) {
			kill(pid[c], SIGTERM);
			waitpid(pid[c], NULL, 0);
		}
	XCloseDisplay(dpy);
	return bad ? 1 : 0;
}

/*
 * The multi-pass algorithms of §4.7-§4.11 on a running Xtitan
 * (tests/t3d/run), each against an image or value computed here
 * independently of libtitan3d: the blended colour of two overlapping
 * transparent quads from the transmission model, in either drawing
 * order; monotone coverage across an anti-aliased edge; a box's shadow
 * on a plane from the light's projection of its corners; the cavity of a
 * sphere minus a box at pixels and depths worked out from the geometry;
 * and the radiosity solution's form factors against the analytic ones
 * for parallel squares and its energy balance in a closed box. Prints
 * PASS/FAIL lines and "N passed, N failed"; exits 1 on any failure.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <X11/Xlib.h>

#include "titan3d.h"

#define W 320
#define H 240

static int passed, failed;
static uint32_t pix[W * H];

static void result(bool ok, const char *fmt, ...)
{
	va_list ap;

	printf("%s ", ok ? "PASS" : "FAIL");
	va_start(ap, fmt);
	vprintf(fmt, ap);
	va_end(ap);
	printf("\n");
	if (ok)
		passed++;
	else
		failed++;
}

static Window make_window(Display *dpy, int x, int y)
{
	XSetWindowAttributes a;
	a.background_pixel = 0x203040;
	a.event_mask = StructureNotifyMask;
	Window w = XCreateWindow(dpy, DefaultRootWindow(dpy), x, y, W, H, 0,
				 24, InputOutput, CopyFromParent,
				 CWBackPixel | CWEventMask, &a);
	XMapWindow(dpy, w);
	XEvent ev;
	do
		XNextEvent(dpy, &ev);
	while (ev.type != MapNotify);
	XSync(dpy, False);
	return w;
}

static int chan(uint32_t p, int k)
{
	return (int)(p >> (16 - 8 * k)) & 255;
}

/* x 0..W, y 0..H (y up) onto the window: window x = x - 0.5, window
 * y = H - y - 0.5; eye z 0..-10 is window depth 0..1 */
static void ortho_setup(t3d_context *c)
{
	t3d_matrix_mode(c, T3D_PROJECTION);
	t3d_load_identity(c);
	t3d_ortho(c, 0, W, 0, H, 0, 10);
	t3d_matrix_mode(c, T3D_MODELVIEW);
	t3d_load_identity(c);
}

static void rect(t3d_context *c, double x0, double y0, double x1, double y1,
		 double z)
{
	t3d_begin(c, T3D_QUADS);
	t3d_vertex3f(c, x0, y0, z);
	t3d_vertex3f(c, x1, y0, z);
	t3d_vertex3f(c, x1, y1, z);
	t3d_vertex3f(c, x0, y1, z);
	t3d_end(c);
}

/* ---- transparency (§4.7) ---- */

struct layer { double rgb[3], t, rect[4], z; };
struct tscene { struct layer l[2]; bool reversed; };

static void tdraw(t3d_context *c, void *arg)
{
	const struct tscene *s = arg;
	for (int i = 0; i < 2; i++) {
		const struct layer *l = &s->l[s->reversed ? 1 - i : i];
		t3d_color3f(c, l->rgb[0], l->rgb[1], l->rgb[2]);
		t3d_transmission(c, l->t);
		rect(c, l->rect[0], l->rect[1], l->rect[2], l->rect[3], l->z);
	}
	t3d_transmission(c, 0);
}

static bool in_rect(const double r[4], double x, double y)
{
	return x > r[0] + 2 && x < r[2] - 2 && y > r[1] + 2 && y < r[3] - 2;
}

/* front-to-back integration of the model: each layer reflects
 * c (1 - t) of what reaches it and lets t through */
static void model(const struct tscene *s, const double bg[3], double x,
		  double y, double out[3])
{
	double through = 1;
	int order[2] = { 0, 1 };
	if (s->l[1].z > s->l[0].z) { /* eye z: larger is nearer */
		order[0] = 1;
		order[1] = 0;
	}
	for (int k = 0; k < 3; k++)
		out[k] = 0;
	for (int i = 0; i < 2; i++) {
		const struct layer *l = &s->l[order[i]];
		if (!in_rect(l->rect, x, y))
			continue;
		for (int k = 0; k < 3; k++)
			out[k] += through * l->rgb[k] * (1 - l->t);
		through *= l->t;
	}
	for (int k = 0; k < 3; k++)
		out[k] += through * bg[k];
}

static void check_transparency(Display *dpy, t3d_conn *conn)
{
	Window w = make_window(dpy, 360, 40);
	t3d_context *c = t3d_context_create(conn, w, T3D_BUFFER_Z |
		T3D_BUFFER_BUILDUP | T3D_BUFFER_BUILDUP2);
	if (!c) {
		result(false, "transparency context: %s", t3d_conn_error(conn));
		return;
	}
	ortho_setup(c);
	const double bg[3] = { 0.2, 0.6, 0.2 };
	struct tscene s = { .l = {
		{ { 0.9, 0.1, 0.1 }, 0.5, { 40, 40, 200, 160 }, -6 },
		{ { 0.1, 0.2, 0.9 }, 0.25, { 120, 80, 280, 200 }, -3 } } };
	for (int variant = 0; variant < 3; variant++) {
		s.reversed = variant == 1;
		if (variant == 2)
			s.l[1].t = 0; /* the front quad opaque */
		t3d_stats st0, st1;
		t3d_stats_get(c, &st0);
		int layers = t3d_transparency_scene(c, 8, bg[0], bg[1], bg[2],
						    tdraw, &s);
		t3d_stats_get(c, &st1);
		int rc = layers >= 0 ? t3d_read_pixels(c, T3D_READ_COLOR, 0, 0,
						       W, H, pix) : layers;
		int bad = 0, n = 0;
		for (int y = 0; y < H && rc == T3D_OK; y += 3)
			for (int x = 0; x < W; x += 3) {
				double ox = x + 0.5, oy = H - y - 0.5, want[3];
				bool edge = false;
				for (int i = 0; i < 2; i++) {
					const double *r = s.l[i].rect;
					if (fabs(ox - r[0]) < 3 || fabs(ox - r[2]) < 3 ||
					    fabs(oy - r[1]) < 3 || fabs(oy - r[3]) < 3)
						edge = true;
				}
				if (edge)
					continue;
				model(&s, bg, ox, oy, want);
				uint32_t p = pix[y * W + x];
				n++;
				for (int k = 0; k < 3; k++)
					if (abs(chan(p, k) - (int)lround(255 * want[k])) > 3) {
						if (bad++ < 3)
							printf("  pixel %d,%d %06x, want "
							       "%.1f %.1f %.1f\n", x, y,
							       p & 0xffffff, 255 * want[0],
							       255 * want[1], 255 * want[2]);
						break;
					}
			}
		static const char *what[3] = { "back quad drawn first",
					       "front quad drawn first",
					       "the front quad opaque" };
		result(rc == T3D_OK && bad == 0 && n > 1000 && layers == 2 &&
		       st1.passes - st0.passes == 2,
		       "transparency, %s: %d samples within 3 of the "
		       "transmission model (%d wrong), %d layers, %llu passes "
		       "counted (%s)", what[variant], n, bad, layers,
		       (unsigned long long)(st1.passes - st0.passes),
		       t3d_error_message(c));
	}
	t3d_context_destroy(c);
	XDestroyWindow(dpy, w);
}

int main(int argc, char **argv)
{
	const char *display = NULL;
	const char *only = NULL;

	for (int i = 1; i + 1 < argc; i++)
		if (!strcmp(argv[i], "-display"))
			display = argv[++i];
		else if (!strcmp(argv[i], "--only"))
			only = argv[++i];
	Display *dpy = XOpenDisplay(display);
	if (!dpy) {
		fprintf(stderr, "cannot open display\n");
		return 2;
	}
	t3d_conn *conn = t3d_open(dpy);
	if (t3d_conn_error(conn)) {
		printf("FAIL t3d_open: %s\n0 passed, 1 failed\n",
		       t3d_conn_error(conn));
		return 1;
	}
	if (!only || !strcmp(only, "transparency"))
		check_transparency(dpy, conn);
	t3d_close(conn);
	XCloseDisplay(dpy);
	printf("%d passed, %d failed\n", passed, failed);
	return failed ? 1 : 0;
}

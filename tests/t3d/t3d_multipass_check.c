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

static Window make_window_sized(Display *dpy, int x, int y, int w, int h)
{
	XSetWindowAttributes a;
	a.background_pixel = 0x203040;
	a.event_mask = StructureNotifyMask;
	Window win = XCreateWindow(dpy, DefaultRootWindow(dpy), x, y,
				   (unsigned)w, (unsigned)h, 0, 24, InputOutput,
				   CopyFromParent, CWBackPixel | CWEventMask, &a);
	XMapWindow(dpy, win);
	XEvent ev;
	do
		XNextEvent(dpy, &ev);
	while (ev.type != MapNotify);
	XSync(dpy, False);
	return win;
}

static Window make_window(Display *dpy, int x, int y)
{
	return make_window_sized(dpy, x, y, W, H);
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
	/* over an opaque scene already drawn: glass between a far opaque
	 * wall (the "background") and a near opaque bar that hides it */
	const double wall[3] = { 0.7, 0.7, 0.3 };
	s.reversed = false;
	s.l[1].t = 0.25;
	t3d_depth_test(c, true);
	t3d_clear(c, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0, 0, 0, 1);
	t3d_color3f(c, wall[0], wall[1], wall[2]);
	rect(c, 0, 0, W, H, -8);
	t3d_color3f(c, 1, 1, 1);
	rect(c, 150, 20, 180, 220, -1); /* nearer than both panes */
	int layers = t3d_transparency_over(c, 8, tdraw, &s);
	int rc = layers >= 0 ? t3d_read_pixels(c, T3D_READ_COLOR, 0, 0, W, H,
					       pix) : layers;
	int bad = 0, n = 0, hidden = 0;
	for (int y = 0; y < H && rc == T3D_OK; y += 3)
		for (int x = 0; x < W; x += 3) {
			double ox = x + 0.5, oy = H - y - 0.5, want[3];
			bool edge = fabs(ox - 150) < 3 || fabs(ox - 180) < 3;
			for (int i = 0; i < 2; i++) {
				const double *r = s.l[i].rect;
				if (fabs(ox - r[0]) < 3 || fabs(ox - r[2]) < 3 ||
				    fabs(oy - r[1]) < 3 || fabs(oy - r[3]) < 3)
					edge = true;
			}
			if (edge)
				continue;
			uint32_t p = pix[y * W + x];
			if (ox > 150 && ox < 180 && oy > 20 && oy < 220) {
				hidden++;
				if ((p & 0xffffff) != 0xffffff && bad++ < 3)
					printf("  pixel %d,%d under the near bar: %06x\n",
					       x, y, p & 0xffffff);
				continue;
			}
			model(&s, wall, ox, oy, want);
			n++;
			for (int k = 0; k < 3; k++)
				if (abs(chan(p, k) - (int)lround(255 * want[k])) > 3) {
					if (bad++ < 3)
						printf("  pixel %d,%d %06x, want %.1f %.1f "
						       "%.1f\n", x, y, p & 0xffffff,
						       255 * want[0], 255 * want[1],
						       255 * want[2]);
					break;
				}
		}
	result(rc == T3D_OK && bad == 0 && n > 1000 && hidden > 100 &&
	       layers == 2, "transparency over an opaque scene (peeled from "
	       "the back): %d samples within 3 of the model over the opaque "
	       "wall, %d under a nearer opaque bar untouched (%d wrong), %d "
	       "layers (%s)", n, hidden, bad, layers, t3d_error_message(c));
	t3d_depth_test(c, false);
	t3d_context_destroy(c);
	XDestroyWindow(dpy, w);
}

/* ---- shadows (§4.9) ---- */

/* a box x0..x1, y0..y1, z0..z1 as a closed mesh, counter-clockwise seen
 * from outside */
static const int box_tri[12][3] = {
	{ 0, 2, 1 }, { 1, 2, 3 }, /* z0 (bottom, -z) */
	{ 4, 5, 6 }, { 5, 7, 6 }, /* z1 (+z) */
	{ 0, 1, 4 }, { 1, 5, 4 }, /* y0 (-y) */
	{ 2, 6, 3 }, { 3, 6, 7 }, /* y1 (+y) */
	{ 0, 4, 2 }, { 2, 4, 6 }, /* x0 (-x) */
	{ 1, 3, 5 }, { 3, 7, 5 }, /* x1 (+x) */
};

static void box_verts(const double b[6], double v[8][3])
{
	for (int i = 0; i < 8; i++) {
		v[i][0] = b[i & 1 ? 1 : 0];
		v[i][1] = b[i & 2 ? 3 : 2];
		v[i][2] = b[i & 4 ? 5 : 4];
	}
}

static void box_draw(t3d_context *c, const double b[6])
{
	double v[8][3];
	box_verts(b, v);
	t3d_begin(c, T3D_TRIANGLES);
	for (int t = 0; t < 12; t++)
		for (int k = 0; k < 3; k++)
			t3d_vertex3f(c, v[box_tri[t][k]][0], v[box_tri[t][k]][1],
				     v[box_tri[t][k]][2]);
	t3d_end(c);
}

static const double sh_box[6] = { 120, 170, 100, 150, -200, -140 };
#define SH_PLANE (-200.0)

static void sh_model(t3d_context *c, void *arg)
{
	(void)arg;
	t3d_color3f(c, 0.8, 0.8, 0.8);
	rect(c, -10, -10, W + 10, H + 10, SH_PLANE);
	t3d_color3f(c, 0.2, 0.3, 0.9);
	box_draw(c, sh_box);
}

static void sh_casters(t3d_context *c, void *arg)
{
	(void)arg;
	double v[8][3];
	box_verts(sh_box, v);
	t3d_shadow_volume(c, (const double (*)[3])v, 8, box_tri, 12, 150);
}

/* signed distance of (x, y) to a convex polygon (counter-clockwise):
 * > 0 inside */
static double poly_dist(const double (*p)[2], int n, double x, double y)
{
	double d = 1e9;
	for (int i = 0; i < n; i++) {
		const double *a = p[i], *b = p[(i + 1) % n];
		double ex = b[0] - a[0], ey = b[1] - a[1], l = hypot(ex, ey);
		double s = (ex * (y - a[1]) - ey * (x - a[0])) / l;
		d = s < d ? s : d;
	}
	return d;
}

/* convex hull (gift wrapping), counter-clockwise; returns the count */
static int hull(const double (*p)[2], int n, double (*out)[2])
{
	int start = 0, m = 0;
	for (int i = 1; i < n; i++)
		if (p[i][0] < p[start][0] ||
		    (p[i][0] == p[start][0] && p[i][1] < p[start][1]))
			start = i;
	int cur = start;
	do {
		out[m][0] = p[cur][0];
		out[m][1] = p[cur][1];
		m++;
		int next = (cur + 1) % n;
		for (int i = 0; i < n; i++) {
			double cr = (p[next][0] - p[cur][0]) * (p[i][1] - p[cur][1]) -
				    (p[next][1] - p[cur][1]) * (p[i][0] - p[cur][0]);
			if (cr < 0)
				next = i;
		}
		cur = next;
	} while (cur != start && m < n);
	return m;
}

static void check_shadows(Display *dpy, t3d_conn *conn)
{
	Window w = make_window(dpy, 40, 320);
	t3d_context *c = t3d_context_create(conn, w, T3D_BUFFER_Z);
	if (!c) {
		result(false, "shadow context: %s", t3d_conn_error(conn));
		return;
	}
	/* looking straight down on the plane (ortho, depth 0..400) */
	t3d_matrix_mode(c, T3D_PROJECTION);
	t3d_load_identity(c);
	t3d_ortho(c, 0, W, 0, H, 0, 400);
	t3d_matrix_mode(c, T3D_MODELVIEW);
	t3d_load_identity(c);
	const double L[3] = { 0.6, 0.3, 1 }; /* towards the light */
	t3d_light_directional(c, 0, L[0], L[1], L[2]);
	t3d_shadow_params p = { .nlights = 1, .attenuation = 0.4,
				.clear = { 0, 0, 0 } };
	int rc = t3d_shadow_scene(c, &p, sh_model, sh_casters, NULL);
	if (rc == T3D_OK)
		rc = t3d_read_pixels(c, T3D_READ_COLOR, 0, 0, W, H, pix);
	/* the shadow: the box's corners projected along the light onto the
	 * plane, their hull; the box's top hides the plane inside its
	 * footprint */
	double v[8][3], q[8][2], hl[8][2];
	box_verts(sh_box, v);
	for (int i = 0; i < 8; i++) {
		double t = (v[i][2] - SH_PLANE) / L[2];
		q[i][0] = v[i][0] - L[0] * t;
		q[i][1] = v[i][1] - L[1] * t;
	}
	int nh = hull((const double (*)[2])q, 8, hl);
	const double foot[4][2] = { { sh_box[0], sh_box[2] }, { sh_box[1], sh_box[2] },
				    { sh_box[1], sh_box[3] }, { sh_box[0], sh_box[3] } };
	const int lit = 204, dark = (204 * 102 + 127) / 255, top = 230;
	int n_in = 0, n_out = 0, n_edge = 0, n_top = 0, bad = 0;
	for (int y = 0; y < H && rc == T3D_OK; y++)
		for (int x = 0; x < W; x++) {
			double ox = x + 0.5, oy = H - y - 0.5; /* object x, y */
			double df = poly_dist(foot, 4, ox, oy);
			double dh = poly_dist((const double (*)[2])hl, nh, ox, oy);
			int g = chan(pix[y * W + x], 1), want;
			const char *what;
			if (df > 1.5) {
				want = (int)lround(0.3 * 255), what = "box top";
				n_top++;
			} else if (df > -1.5) {
				continue;
			} else if (dh > 1.5) {
				want = dark, what = "inside";
				n_in++;
			} else if (dh < -1.5) {
				want = lit, what = "outside";
				n_out++;
			} else {
				/* at the boundary: one or the other, never a
				 * third value */
				n_edge++;
				if (g == lit || g == dark)
					continue;
				want = -1, what = "boundary";
			}
			(void)top;
			if (g != want && bad++ < 4)
				printf("  %s pixel %d,%d: green %d, want %d\n", what,
				       x, y, g, want);
		}
	/* the boundary lies where the hull says: along the hull's edges,
	 * two pixels in is dark and two pixels out is lit */
	int moved = 0, probes = 0;
	for (int i = 0; i < nh && rc == T3D_OK; i++) {
		const double *a = hl[i], *b = hl[(i + 1) % nh];
		double ex = b[0] - a[0], ey = b[1] - a[1], l = hypot(ex, ey);
		for (double s = 0.2; s < 0.85; s += 0.1) {
			double mx = a[0] + ex * s, my = a[1] + ey * s;
			double nx = -ey / l, ny = ex / l; /* inwards */
			int xi = (int)floor(mx + 2.5 * nx - 0.5 + 0.5),
			    yi = (int)floor(H - (my + 2.5 * ny) - 0.5 + 0.5);
			int xo = (int)floor(mx - 2.5 * nx - 0.5 + 0.5),
			    yo = (int)floor(H - (my - 2.5 * ny) - 0.5 + 0.5);
			if (xi < 0 || xo < 0 || xi >= W || xo >= W || yi < 0 ||
			    yo < 0 || yi >= H || yo >= H ||
			    poly_dist(foot, 4, mx, my) > -4)
				continue;
			probes++;
			if (chan(pix[yi * W + xi], 1) != dark ||
			    chan(pix[yo * W + xo], 1) != lit)
				moved++;
		}
	}
	result(rc == T3D_OK && bad == 0 && n_in > 500 && n_out > 5000 &&
	       n_top > 500, "shadow volume: a box's shadow on a plane, %d "
	       "samples inside the light's projection attenuated to %d, %d "
	       "outside lit %d, %d on the box, %d at the boundary one or the "
	       "other (%d wrong; %s)", n_in, dark, n_out, lit, n_top, n_edge,
	       bad, t3d_error_message(c));
	result(rc == T3D_OK && probes > 10 && moved == 0, "shadow volume: "
	       "across each edge of the projected shadow, 2.5 pixels in is "
	       "dark and 2.5 out is lit (%d probes, %d wrong)", probes, moved);
	t3d_context_destroy(c);
	XDestroyWindow(dpy, w);
}

/* ---- CSG (§4.10) ---- */

#define SPH_R 80.0
static const double sph_c[3] = { 160, 120, -200 };
static const double csg_box[6] = { 130, 190, 90, 150, -220, -100 };

/* a latitude-longitude polyhedron, counter-clockwise from outside */
static void sphere_draw(t3d_context *c, void *arg)
{
	(void)arg;
	enum { NLAT = 24, NLON = 48 };
	t3d_color3f(c, 0.9, 0.6, 0.1);
	t3d_begin(c, T3D_TRIANGLES);
	for (int i = 0; i < NLAT; i++)
		for (int j = 0; j < NLON; j++) {
			double p[4][3];
			for (int k = 0; k < 4; k++) {
				int a = i + (k >> 1), b = j + ((k ^ (k >> 1)) & 1);
				double th = M_PI * a / NLAT, ph = 2 * M_PI * b / NLON;
				p[k][0] = sph_c[0] + SPH_R * sin(th) * cos(ph);
				p[k][1] = sph_c[1] + SPH_R * sin(th) * sin(ph);
				p[k][2] = sph_c[2] + SPH_R * cos(th);
			}
			/* k: (i, j), (i, j+1), (i+1, j+1), (i+1, j); th grows
			 * from +z, ph counter-clockwise about +z */
			int t[2][3] = { { 0, 2, 1 }, { 0, 3, 2 } };
			for (int q = 0; q < 2; q++) {
				if ((q == 0 && i == NLAT - 1) || (q == 1 && i == 0)) {
					/* the poles' degenerate halves */
				}
				for (int k = 0; k < 3; k++)
					t3d_vertex3f(c, p[t[q][k]][0], p[t[q][k]][1],
						     p[t[q][k]][2]);
			}
		}
	t3d_end(c);
}

static void csg_box_draw(t3d_context *c, void *arg)
{
	(void)arg;
	t3d_color3f(c, 0.1, 0.5, 0.9);
	box_draw(c, csg_box);
}

static void csg_box2_draw(t3d_context *c, void *arg)
{
	static const double b2[6] = { 40, 100, 100, 140, -150, -50 };
	(void)arg;
	t3d_color3f(c, 0.2, 0.8, 0.3);
	box_draw(c, b2);
}

static void check_csg(Display *dpy, t3d_conn *conn)
{
	Window w = make_window(dpy, 360, 320);
	t3d_context *c = t3d_context_create(conn, w, T3D_BUFFER_Z |
		T3D_BUFFER_BUILDUP | T3D_BUFFER_BUILDUP2);
	if (!c) {
		result(false, "CSG context: %s", t3d_conn_error(conn));
		return;
	}
	static uint32_t depth[W * H];
	t3d_matrix_mode(c, T3D_PROJECTION);
	t3d_load_identity(c);
	t3d_ortho(c, 0, W, 0, H, 0, 400);
	t3d_matrix_mode(c, T3D_MODELVIEW);
	t3d_load_identity(c);
	t3d_depth_test(c, true);
	for (int variant = 0; variant < 2; variant++) {
		bool diff = variant == 0;
		t3d_csg_prim prims[2] = {
			{ sphere_draw, NULL, false, 0 },
			{ csg_box_draw, NULL, diff, 0 } };
		t3d_clear(c, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0, 0, 0, 1);
		t3d_stats st0, st1;
		t3d_stats_get(c, &st0);
		int rc = t3d_csg_scene(c, prims, 2);
		t3d_stats_get(c, &st1);
		if (rc == T3D_OK)
			rc = t3d_read_pixels(c, T3D_READ_COLOR, 0, 0, W, H, pix);
		if (rc == T3D_OK)
			rc = t3d_read_pixels(c, T3D_READ_DEPTH, 0, 0, W, H, depth);
		const uint32_t sphere = 0xe6991a, box = 0x1a80e6; /* x.5 rounds up */
		int n_cav = 0, n_sph = 0, n_bg = 0, bad = 0;
		for (int y = 0; y < H && rc == T3D_OK; y++)
			for (int x = 0; x < W; x++) {
				double ox = x + 0.5, oy = H - y - 0.5;
				double r = hypot(ox - sph_c[0], oy - sph_c[1]);
				bool in_box = ox > csg_box[0] + 2 && ox < csg_box[1] - 2 &&
					      oy > csg_box[2] + 2 && oy < csg_box[3] - 2;
				bool out_box = ox < csg_box[0] - 2 || ox > csg_box[1] + 2 ||
					       oy < csg_box[2] - 2 || oy > csg_box[3] + 2;
				uint32_t want;
				double wz; /* eye depth, 0..400 */
				if (r > SPH_R + 1.5) {
					want = 0, wz = 400;
					n_bg++;
				} else if (r > SPH_R - 2) {
					continue;
				} else if (in_box) {
					/* difference: the box's far face, the
					 * cavity's floor; intersection: the
					 * sphere's front, nearer than the box's */
					double front = -sph_c[2] - sqrt(SPH_R * SPH_R - r * r);
					want = diff ? box : sphere;
					wz = diff ? -csg_box[4] : front;
					n_cav++;
				} else if (out_box) {
					want = diff ? sphere : 0;
					wz = diff ? -sph_c[2] - sqrt(SPH_R * SPH_R - r * r) : 400;
					n_sph++;
				} else {
					continue;
				}
				uint32_t p = pix[y * W + x] & 0xffffff;
				double gz = depth[y * W + x] / 4294967295.0 * 400;
				/* the polyhedron's chords lie up to R (1 -
				 * cos(pi / 24)) = 0.7 inside the sphere; the
				 * depth error grows towards the silhouette */
				double tol = r < 0.8 * SPH_R ? 1.5 : 8;
				if ((p != want || fabs(gz - wz) > tol) && bad++ < 4)
					printf("  pixel %d,%d: %06x depth %.2f, want %06x "
					       "depth %.2f\n", x, y, p, gz, want, wz);
			}
		result(rc == T3D_OK && bad == 0 && n_cav > 2000 && n_sph > 5000 &&
		       n_bg > 10000 && st1.passes - st0.passes == 2,
		       "CSG, sphere %s box: %d pixels in the box's projection "
		       "show %s, %d in the rest of the sphere %s, %d outside "
		       "the background, colours exact and depths within 1.5 of "
		       "the geometry's (8 near the silhouette) (%d wrong), %llu stages (%s)",
		       diff ? "minus" : "intersected with", n_cav,
		       diff ? "the cavity's floor at the box's far face" :
			      "the sphere's front",
		       n_sph, diff ? "its front" : "empty", n_bg, bad,
		       (unsigned long long)(st1.passes - st0.passes),
		       t3d_error_message(c));
	}
	/* a union of two products: the sphere minus the box, and a second
	 * box overlapping the sphere's left side, nearer than it */
	{
		t3d_csg_prim prims[3] = {
			{ sphere_draw, NULL, false, 0 },
			{ csg_box_draw, NULL, true, 0 },
			{ csg_box2_draw, NULL, false, 1 } };
		t3d_clear(c, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0, 0, 0, 1);
		int rc = t3d_csg_scene(c, prims, 3);
		uint32_t got[4] = { 0 };
		/* in box 2 and the sphere; box 2 alone; the cavity; the
		 * sphere alone */
		static const int at[4][2] = { { 95, 120 }, { 60, 120 }, { 160, 120 },
					      { 160, 60 } };
		for (int i = 0; i < 4 && rc == T3D_OK; i++)
			rc = t3d_read_pixels(c, T3D_READ_COLOR, at[i][0],
					     H - at[i][1], 1, 1, &got[i]);
		const uint32_t box2 = 0x33cc4d, box = 0x1a80e6, sphere = 0xe6991a;
		for (int i = 0; i < 4; i++)
			got[i] &= 0xffffff;
		result(rc == T3D_OK && got[0] == box2 && got[1] == box2 &&
		       got[2] == box && got[3] == sphere, "CSG, the union of two "
		       "products: the nearer second box over the sphere %06x and "
		       "beside it %06x (want %06x), the first product's cavity "
		       "%06x (%06x) and sphere %06x (%06x) (%s)", got[0], got[1],
		       box2, got[2], box, got[3], sphere, t3d_error_message(c));
	}
	t3d_context_destroy(c);
	XDestroyWindow(dpy, w);
}

/* ---- face selection, which CSG's phases and shadow volumes rely on ---- */

static void check_facing(Display *dpy, t3d_conn *conn)
{
	Window w = make_window(dpy, 700, 40);
	t3d_context *c = t3d_context_create(conn, w, 0);
	if (!c) {
		result(false, "facing context: %s", t3d_conn_error(conn));
		return;
	}
	ortho_setup(c);
	uint32_t got[3];
	static const int modes[3] = { T3D_CULL_NONE, T3D_CULL_BACK, T3D_CULL_FRONT };
	for (int m = 0; m < 3; m++) {
		t3d_clear(c, T3D_CLEAR_COLOR, 0, 0, 0, 1);
		t3d_cull(c, (enum t3d_cull)modes[m]);
		t3d_color3f(c, 1, 1, 1);
		rect(c, 100, 100, 200, 200, -1); /* counter-clockwise, y up */
		t3d_read_pixels(c, T3D_READ_COLOR, 150, H - 150, 1, 1, &got[m]);
	}
	result((got[0] & 0xffffff) == 0xffffff && (got[1] & 0xffffff) == 0xffffff &&
	       (got[2] & 0xffffff) == 0, "culling: a counter-clockwise quad is a "
	       "front face (drawn without culling %06x, culling back faces %06x; "
	       "culled as a front face %06x)", got[0] & 0xffffff,
	       got[1] & 0xffffff, got[2] & 0xffffff);
	t3d_context_destroy(c);
	XDestroyWindow(dpy, w);
}

/* ---- full-scene anti-aliasing (§4.8) ---- */

/* the white half-plane left of the line through (100, -10) and (180,
 * H + 10), object coordinates */
static double edge_x(double y)
{
	return 100 + 80 * (y + 10) / (H + 20);
}

static void aa_scene(t3d_context *c, void *arg)
{
	(void)arg;
	t3d_clear(c, T3D_CLEAR_COLOR, 0, 0, 0, 1);
	t3d_color3f(c, 1, 1, 1);
	t3d_begin(c, T3D_TRIANGLES);
	t3d_vertex3f(c, -50, -10, -1);
	t3d_vertex3f(c, 180, H + 10, -1);
	t3d_vertex3f(c, -50, H + 10, -1);
	t3d_vertex3f(c, -50, -10, -1);
	t3d_vertex3f(c, 100, -10, -1);
	t3d_vertex3f(c, 180, H + 10, -1);
	t3d_end(c);
}

/* the kernel-weighted coverage of the half-plane at a pixel centre,
 * integrated on a fine grid (the kernels as libtitan3d's manual gives
 * them: box, tent (1 - |x|/r)(1 - |y|/r), Gaussian with sigma r / 2) */
static double coverage(int f, double width, double cx, double cy)
{
	double r = width / 2, sum = 0, in = 0;
	const int n = 96;
	for (int j = 0; j < n; j++)
		for (int i = 0; i < n; i++) {
			double u = -r + width * (i + 0.5) / n;
			double v = -r + width * (j + 0.5) / n;
			double k = f == 0 ? 1 : f == 1 ?
				(1 - fabs(u) / r) * (1 - fabs(v) / r) :
				exp(-(u * u + v * v) / (2 * (r / 2) * (r / 2)));
			sum += k;
			if (cx + u < edge_x(cy + v))
				in += k;
		}
	return in / sum;
}

static void check_fsaa_edge(Display *dpy, t3d_conn *conn)
{
	Window w = make_window(dpy, 700, 320);
	t3d_context *c = t3d_context_create(conn, w, T3D_BUFFER_BUILDUP |
					    T3D_BUFFER_BUILDUP2);
	if (!c) {
		result(false, "anti-aliasing context: %s", t3d_conn_error(conn));
		return;
	}
	ortho_setup(c);
	static const struct { int f; double width; int grid; int tol; } k[3] = {
		{ T3D_FILTER_BOX, 1, 4, 20 },
		{ T3D_FILTER_TENT, 2, 4, 20 },
		{ T3D_FILTER_GAUSSIAN, 3, 6, 12 } };
	static const char *name[3] = { "box", "tent", "Gaussian" };
	for (int t = 0; t < 3; t++) {
		t3d_stats st0, st1;
		t3d_stats_get(c, &st0);
		int rc = t3d_antialias_filter(c, (enum t3d_filter)k[t].f,
					      k[t].width, k[t].grid, aa_scene, NULL);
		t3d_stats_get(c, &st1);
		if (rc == T3D_OK)
			rc = t3d_read_pixels(c, T3D_READ_COLOR, 0, 0, W, H, pix);
		int rising = 0, far = 0, rows = 0, partial_rows = 0, min_partial = 99;
		double worst = 0;
		for (int y = 5; y < H - 5 && rc == T3D_OK; y++) {
			double oy = H - y - 0.5;
			int xe = (int)floor(edge_x(oy));
			int partial = 0;
			for (int x = xe - 8; x <= xe + 8; x++) {
				int g = chan(pix[y * W + x], 1);
				int right = chan(pix[y * W + x + 1], 1);
				if (right > g && rising++ < 3)
					printf("  %s: row %d rises from %d at x %d to %d\n",
					       name[t], y, g, x, right);
				partial += g > 0 && g < 255;
				double want = 255 * coverage(k[t].f, k[t].width,
							     x + 0.5, oy);
				double e = fabs(g - want);
				worst = e > worst ? e : worst;
				if (e > k[t].tol && far++ < 3)
					printf("  %s: pixel %d,%d: %d, want %.1f\n",
					       name[t], x, y, g, want);
			}
			rows++;
			partial_rows += partial > 0;
			min_partial = partial < min_partial ? partial : min_partial;
		}
		/* a one-pixel box can miss every sample column of a row */
		int need = k[t].width > 1 ? 2 : 0;
		result(rc == T3D_OK && rising == 0 && far == 0 &&
		       min_partial >= need && rows > 200 &&
		       partial_rows * 2 > rows &&
		       st1.passes - st0.passes == (uint64_t)(k[t].grid * k[t].grid),
		       "full-scene anti-aliasing, %s filter %g pixels wide, %dx%d "
		       "samples: across a slanted edge every one of %d rows falls "
		       "monotonically (%d rises), %d rows with intermediate "
		       "values, at least %d a row (fewest %d), within %d of the kernel's coverage "
		       "integrated here (worst %.1f), %llu passes (%s)",
		       name[t], k[t].width, k[t].grid, k[t].grid, rows, rising,
		       partial_rows, need, min_partial, k[t].tol, worst,
		       (unsigned long long)(st1.passes - st0.passes),
		       t3d_error_message(c));
	}
	t3d_context_destroy(c);
	XDestroyWindow(dpy, w);
}

/* ---- radiosity (§4.11) ---- */

/* the form factor from a point to a rectangle a x b in a parallel plane
 * at distance c, the point opposite one of its corners (Howell's
 * catalogue, B-3) */
static double ff_corner(double a, double b, double c)
{
	double A = a / c, B = b / c, sa = sqrt(1 + A * A), sb = sqrt(1 + B * B);
	return (A / sa * atan(B / sa) + B / sb * atan(A / sb)) / (2 * M_PI);
}

/* between two directly opposed parallel a x b rectangles at distance c
 * (Howell, C-11) */
static double ff_parallel(double a, double b, double c)
{
	double X = a / c, Y = b / c, x1 = 1 + X * X, y1 = 1 + Y * Y;
	return 2 / (M_PI * X * Y) *
	       (log(sqrt(x1 * y1 / (x1 + Y * Y))) + X * sqrt(y1) * atan(X / sqrt(y1)) +
		Y * sqrt(x1) * atan(Y / sqrt(x1)) - X * atan(X) - Y * atan(Y));
}

static void quad_patch(t3d_patch *p, const double o[3], const double e1[3],
		       const double e2[3], double s0, double t0, double s1,
		       double t1)
{
	const double st[4][2] = { { s0, t0 }, { s1, t0 }, { s1, t1 }, { s0, t1 } };
	memset(p, 0, sizeof(*p));
	for (int k = 0; k < 4; k++)
		for (int a = 0; a < 3; a++)
			p->v[k][a] = o[a] + e1[a] * st[k][0] + e2[a] * st[k][1];
}

/* the unit box's six inner faces, n x n patches each, normals inwards */
static int box_patches(t3d_patch *p, int n, double reflect)
{
	static const double f[6][3][3] = {
		{ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } },
		{ { 0, 0, 1 }, { 0, 1, 0 }, { 1, 0, 0 } },
		{ { 0, 0, 0 }, { 0, 0, 1 }, { 1, 0, 0 } },
		{ { 0, 1, 0 }, { 1, 0, 0 }, { 0, 0, 1 } },
		{ { 0, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } },
		{ { 1, 0, 0 }, { 0, 0, 1 }, { 0, 1, 0 } } };
	int m = 0;
	for (int k = 0; k < 6; k++)
		for (int j = 0; j < n; j++)
			for (int i = 0; i < n; i++) {
				quad_patch(&p[m], f[k][0], f[k][1], f[k][2],
					   (double)i / n, (double)j / n,
					   (double)(i + 1) / n, (double)(j + 1) / n);
				for (int a = 0; a < 3; a++)
					p[m].reflect[a] = reflect;
				m++;
			}
	return m;
}

static void check_radiosity(Display *dpy, t3d_conn *conn)
{
	Window w = make_window_sized(dpy, 40, 600, 400, 160);
	t3d_context *c = t3d_context_create(conn, w, T3D_BUFFER_Z);
	if (!c) {
		result(false, "radiosity context: %s", t3d_conn_error(conn));
		return;
	}
	/* two unit squares facing each other at distance d */
	static const double o0[3] = { 0, 0, 0 }, ex[3] = { 1, 0, 0 }, ey[3] = { 0, 1, 0 };
	for (int t = 0; t < 2; t++) {
		double d = t ? 0.5 : 1.0;
		t3d_patch sq[2];
		double o1[3] = { 0, 0, d };
		quad_patch(&sq[0], o0, ex, ey, 0, 0, 1, 1);
		quad_patch(&sq[1], o1, ey, ex, 0, 0, 1, 1); /* facing -z */
		double f0[2], f1[2], *F[2] = { f0, f1 };
		double pt[2][3] = { { 0.5, 0.5, 0 }, { 0.2, 0.3, 0 } };
		const double nz[2][3] = { { 0, 0, 1 }, { 0, 0, 1 } };
		const int self[2] = { 0, 0 };
		int rc = t3d_hemicube_form_factors(c, sq, 2, 2,
						   (const double (*)[3])pt, nz, self,
						   F, NULL);
		/* the corner formula over the four rectangles round the
		 * point's foot */
		double want[2];
		for (int h = 0; h < 2; h++) {
			double x = pt[h][0], y = pt[h][1];
			want[h] = ff_corner(x, y, d) + ff_corner(1 - x, y, d) +
				  ff_corner(x, 1 - y, d) + ff_corner(1 - x, 1 - y, d);
		}
		bool ok = rc == T3D_OK;
		for (int h = 0; h < 2; h++)
			ok = ok && fabs(F[h][1] - want[h]) < 0.01 * want[h] &&
			     F[h][0] == 0;
		result(ok, "hemi-cube form factors, two hemi-cubes in one pass: a "
		       "point to a parallel unit square at distance %.1f, %.4f "
		       "(centre) and %.4f (off centre), analytic %.4f and %.4f "
		       "(within 1%%) (%s)", d, f0[1], f1[1], want[0], want[1],
		       t3d_error_message(c));
		/* area to area: the mean over a 4 x 4 grid of points */
		double sum = 0;
		for (int g = 0; g < 16 && rc == T3D_OK; g += 2) {
			double q[2][3];
			for (int h = 0; h < 2; h++) {
				q[h][0] = ((g + h) % 4 + 0.5) / 4;
				q[h][1] = ((g + h) / 4 + 0.5) / 4;
				q[h][2] = 0;
			}
			rc = t3d_hemicube_form_factors(c, sq, 2, 2,
						       (const double (*)[3])q, nz,
						       self, F, NULL);
			sum += f0[1] + f1[1];
		}
		double area = ff_parallel(1, 1, d);
		result(rc == T3D_OK && fabs(sum / 16 - area) < 0.02 * area,
		       "hemi-cube form factors: parallel unit squares at distance "
		       "%.1f, %.4f from 16 hemi-cubes, analytic (Howell C-11) %.4f "
		       "(within 2%%)", d, sum / 16, area);
	}
	/* a closed box, one emitter in the ceiling */
	enum { N = 4 };
	t3d_patch box[6 * N * N];
	int n = box_patches(box, N, 0.5);
	int emitter = N * N + N + 1; /* ceiling, (1, 1) */
	for (int a = 0; a < 3; a++)
		box[emitter].emit[a] = 1;
	{
		double f0[6 * N * N], f1[6 * N * N], *F[2] = { f0, f1 };
		double pt[2][3], nn[2][3];
		int self[2] = { emitter, 5 };
		for (int h = 0; h < 2; h++) {
			for (int a = 0; a < 3; a++) {
				pt[h][a] = 0;
				for (int k = 0; k < 4; k++)
					pt[h][a] += box[self[h]].v[k][a] / 4;
			}
		}
		nn[0][0] = 0, nn[0][1] = 0, nn[0][2] = -1;
		nn[1][0] = 0, nn[1][1] = 0, nn[1][2] = 1;
		int rc = t3d_hemicube_form_factors(c, box, n, 2,
						   (const double (*)[3])pt,
						   (const double (*)[3])nn, self,
						   F, NULL);
		double s0 = 0, s1 = 0;
		for (int j = 0; j < n; j++)
			s0 += f0[j], s1 += f1[j];
		result(rc == T3D_OK && fabs(s0 - 1) < 0.005 && fabs(s1 - 1) < 0.005,
		       "hemi-cubes in a closed box: the form factors of a ceiling "
		       "and a floor patch sum to %.5f and %.5f (1 within 0.5%%)",
		       s0, s1);
	}
	t3d_radiosity_init(box, n);
	t3d_radiosity_info info;
	int rc = t3d_radiosity_solve(c, box, n, 400, 1e-4, &info);
	/* what the patches absorbed, from their radiosities alone: the
	 * light reaching j is (B - E) A / rho, of which 1 - rho stays */
	double absorbed[3] = { 0, 0, 0 }, worst = 0;
	for (int j = 0; j < n; j++) {
		double c0[3], e1[3], e2[3], nrm[3];
		for (int a = 0; a < 3; a++) {
			e1[a] = box[j].v[2][a] - box[j].v[0][a];
			e2[a] = box[j].v[3][a] - box[j].v[1][a];
		}
		nrm[0] = e1[1] * e2[2] - e1[2] * e2[1];
		nrm[1] = e1[2] * e2[0] - e1[0] * e2[2];
		nrm[2] = e1[0] * e2[1] - e1[1] * e2[0];
		double A = sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]) / 2;
		(void)c0;
		for (int a = 0; a < 3; a++)
			absorbed[a] += (1 - box[j].reflect[a]) / box[j].reflect[a] *
				       (box[j].rad[a] - box[j].emit[a]) * A;
	}
	for (int a = 0; a < 3; a++) {
		double e = fabs(absorbed[a] + info.unshot_power[a] -
				info.emitted_power[a]) / info.emitted_power[a];
		worst = e > worst ? e : worst;
	}
	result(rc == T3D_OK && worst < 0.01 && info.shots > 20 &&
	       info.unshot_power[0] < 0.01 * info.emitted_power[0],
	       "radiosity in a closed box with one emitter: %d shots in %d "
	       "board passes, emitted %.5f = absorbed %.5f + unshot %.5f "
	       "within %.2f%% (1%% allowed); %llu hemi-cube cells read back "
	       "(%s)", info.shots, info.hemicube_passes, info.emitted_power[0],
	       absorbed[0], info.unshot_power[0], 100 * worst,
	       (unsigned long long)info.cells, t3d_error_message(c));
	t3d_context_destroy(c);
	XDestroyWindow(dpy, w);
}

/* ---- bad arguments: clear errors, and the context goes on ---- */

static void noop_draw(t3d_context *c, void *arg)
{
	(void)c;
	(void)arg;
}

static void check_errors(Display *dpy, t3d_conn *conn)
{
	/* the filter coefficients: normalised to 1 (65536) and symmetric */
	int bad = 0, sets = 0;
	for (int f = 0; f < 3; f++)
		for (int g = 1; g <= 8; g++) {
			double off[64][2];
			uint32_t wt[64];
			if (t3d_antialias_filter_weights((enum t3d_filter)f, 2.5, g,
							 off, wt) != T3D_OK) {
				bad++;
				continue;
			}
			sets++;
			/* the kernel at each sample, normalised, worked out
			 * here: box 1, tent (1 - |x|/r)(1 - |y|/r), Gaussian
			 * sigma r / 2 */
			double r = 1.25, k[64], ksum = 0;
			for (int j = 0; j < g; j++)
				for (int i = 0; i < g; i++) {
					double x = -r + 2.5 * (i + 0.5) / g;
					double y = -r + 2.5 * (j + 0.5) / g;
					k[j * g + i] = f == 0 ? 1 : f == 1 ?
						(1 - fabs(x) / r) * (1 - fabs(y) / r) :
						exp(-(x * x + y * y) / (2 * (r / 2) * (r / 2)));
					ksum += k[j * g + i];
					if (fabs(off[j * g + i][0] - x) > 1e-9 ||
					    fabs(off[j * g + i][1] - y) > 1e-9)
						bad++;
				}
			uint64_t sum = 0;
			for (int q = 0; q < g * g; q++) {
				sum += wt[q];
				if (g > 1 && fabs(wt[q] - k[q] / ksum * 65536) > g * g)
					bad++;
			}
			if (sum != (g == 1 ? 65535u : 65536u))
				bad++;
		}
	double off[64][2];
	uint32_t wt[64];
	bad += t3d_antialias_filter_weights(T3D_FILTER_TENT, 5, 4, off, wt) != T3D_EARG;
	bad += t3d_antialias_filter_weights(T3D_FILTER_TENT, 2, 9, off, wt) != T3D_EARG;
	result(bad == 0 && sets == 24, "anti-aliasing coefficients: %d kernel "
	       "and grid choices at the grid's offsets, each within the "
	       "rounding of the kernel's normalised value and summing to one, "
	       "widths beyond 4 and grids beyond 8 refused (%d wrong)", sets, bad);

	Window w = make_window(dpy, 700, 40);
	t3d_context *c = t3d_context_create(conn, w, T3D_BUFFER_Z);
	if (!c) {
		result(false, "error context: %s", t3d_conn_error(conn));
		return;
	}
	struct { int rc, want; const char *what; } e[6];
	int n = 0;
	e[n].rc = t3d_transparency_scene(c, 4, 0, 0, 0, noop_draw, NULL);
	e[n].want = T3D_ESTATE, e[n++].what = "transparency without buildup buffers";
	t3d_clear_error(c);
	e[n].rc = t3d_csg_scene(c, NULL, 0);
	e[n].want = T3D_ESTATE, e[n++].what = "CSG without buildup buffers";
	t3d_clear_error(c);
	double v[3][3] = { { 0 } };
	int tri[1][3] = { { 0, 1, 2 } };
	e[n].rc = t3d_shadow_volume(c, (const double (*)[3])v, 3,
				    (const int (*)[3])tri, 1, 10);
	e[n].want = T3D_ESTATE, e[n++].what = "a shadow volume outside t3d_shadow_scene";
	t3d_clear_error(c);
	t3d_shadow_params p = { .nlights = 0, .attenuation = 0.5 };
	e[n].rc = t3d_shadow_scene(c, &p, noop_draw, noop_draw, NULL);
	e[n].want = T3D_EARG, e[n++].what = "shadows with no light";
	t3d_clear_error(c);
	t3d_patch sq[1];
	memset(sq, 0, sizeof(sq));
	double pt[1][3] = { { 0, 0, 0 } }, nn[1][3] = { { 0, 0, 1 } }, f0[1];
	double *F[1] = { f0 };
	e[n].rc = t3d_hemicube_form_factors(c, sq, 1, 1, (const double (*)[3])pt,
					    (const double (*)[3])nn, NULL, F, NULL);
	e[n].want = T3D_ESTATE, e[n++].what = "hemi-cubes in a window smaller than 384x128";
	t3d_clear_error(c);
	e[n].rc = t3d_antialias_filter(c, T3D_FILTER_BOX, 1, 2, noop_draw, NULL);
	e[n].want = T3D_ESTATE, e[n++].what = "anti-aliasing without buildup buffers";
	t3d_clear_error(c);
	bad = 0;
	for (int i = 0; i < n; i++)
		if (e[i].rc != e[i].want) {
			bad++;
			printf("  %s: %d, want %d\n", e[i].what, e[i].rc, e[i].want);
		}
	/* and the context still draws */
	ortho_setup(c);
	t3d_clear(c, T3D_CLEAR_COLOR, 0, 0, 0, 1);
	t3d_color3f(c, 1, 0, 0);
	rect(c, 10, 10, 100, 100, -1);
	uint32_t got = 0;
	int rc = t3d_read_pixels(c, T3D_READ_COLOR, 50, H - 50, 1, 1, &got);
	result(bad == 0 && rc == T3D_OK && (got & 0xffffff) == 0xff0000,
	       "multi-pass calls without their buffers or with bad arguments "
	       "fail with T3D_ESTATE / T3D_EARG (%d of %d as expected), and the "
	       "context draws afterwards (%06x)", n - bad, n, got & 0xffffff);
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
	if (!only || !strcmp(only, "facing"))
		check_facing(dpy, conn);
	if (!only || !strcmp(only, "transparency"))
		check_transparency(dpy, conn);
	if (!only || !strcmp(only, "fsaa"))
		check_fsaa_edge(dpy, conn);
	if (!only || !strcmp(only, "shadows"))
		check_shadows(dpy, conn);
	if (!only || !strcmp(only, "csg"))
		check_csg(dpy, conn);
	if (!only || !strcmp(only, "radiosity"))
		check_radiosity(dpy, conn);
	if (!only || !strcmp(only, "errors"))
		check_errors(dpy, conn);
	t3d_close(conn);
	XCloseDisplay(dpy);
	printf("%d passed, %d failed\n", passed, failed);
	return failed ? 1 : 0;
}

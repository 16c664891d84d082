/*
 * Shadows (§4.9): a box's shadow on a plane against the light's
 * projection of its corners, inside, outside and across its edges; two
 * lights summed; the specular pass against the lighting equation.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mp_check.h"

/* ---- shadows (§4.9) ---- */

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

/* the shadow checks' window and context, looking straight down on the
 * plane (ortho, depth 0..400) */
static t3d_context *shadow_context(Display *dpy, t3d_conn *conn, Window *w,
				   unsigned buffers)
{
	t3d_context *c = window_context(dpy, conn, w, 40, 320, "shadow",
					buffers);
	if (c)
		ortho_depth(c, 400);
	return c;
}

void check_shadows(Display *dpy, t3d_conn *conn)
{
	Window w;
	t3d_context *c = shadow_context(dpy, conn, &w, T3D_BUFFER_Z);
	if (!c)
		return;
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

/* the shadow hull of sh_box for a light towards L, on the plane */
static int shadow_hull(const double L[3], double (*hl)[2])
{
	double v[8][3], q[8][2];
	box_verts(sh_box, v);
	for (int i = 0; i < 8; i++) {
		double t = (v[i][2] - SH_PLANE) / L[2];
		q[i][0] = v[i][0] - L[0] * t;
		q[i][1] = v[i][1] - L[1] * t;
	}
	return hull((const double (*)[2])q, 8, hl);
}

/* Two lit lights, each image attenuated in its own shadow and summed in
 * the buildup buffer, with and without ambient thresholding; the plane's
 * colours from the lighting equation here: ambient 0.8 x 0.2, each
 * light's diffuse 0.8 x 0.5 x n.l */
void check_shadow_lights(Display *dpy, t3d_conn *conn)
{
	Window w;
	t3d_context *c = shadow_context(dpy, conn, &w, T3D_BUFFER_Z |
						T3D_BUFFER_BUILDUP);
	if (!c)
		return;
	const double L[2][3] = { { 0.6, 0.3, 1 }, { -0.7, 0.2, 1 } };
	const double half[3] = { 0.5, 0.5, 0.5 }, none[3] = { 0, 0, 0 };
	for (int i = 0; i < 2; i++) {
		t3d_light_directional(c, i, L[i][0], L[i][1], L[i][2]);
		t3d_light_color(c, i, half, none);
		t3d_light_enable(c, i, true);
	}
	t3d_ambient(c, 0.2, 0.2, 0.2);
	t3d_lighting(c, true);
	double hl[2][8][2];
	int nh[2];
	for (int i = 0; i < 2; i++)
		nh[i] = shadow_hull(L[i], hl[i]);
	const double foot[4][2] = { { sh_box[0], sh_box[2] }, { sh_box[1], sh_box[2] },
				    { sh_box[1], sh_box[3] }, { sh_box[0], sh_box[3] } };
	double dif[2];
	for (int i = 0; i < 2; i++)
		dif[i] = 255 * 0.8 * 0.5 * L[i][2] /
			 sqrt(L[i][0] * L[i][0] + L[i][1] * L[i][1] + L[i][2] * L[i][2]);
	const double amb = 255 * 0.8 * 0.2;
	for (int variant = 0; variant < 2; variant++) {
		/* 0.1 keeps 26/255: in both shadows the sum falls below the
		 * ambient level, which the threshold then restores */
		t3d_shadow_params p = { .nlights = 2, .attenuation = 0.1,
					.flags = variant ? T3D_SHADOW_AMBIENT : 0 };
		int rc = t3d_shadow_scene(c, &p, sh_model, sh_casters, NULL);
		if (rc == T3D_OK)
			rc = t3d_read_pixels(c, T3D_READ_COLOR, 0, 0, W, H, pix);
		int n[4] = { 0 }, bad = 0, raised = 0;
		for (int y = 0; y < H && rc == T3D_OK; y += 2)
			for (int x = 0; x < W; x += 2) {
				double ox = x + 0.5, oy = H - y - 0.5;
				if (poly_dist(foot, 4, ox, oy) > -1.5)
					continue;
				bool in[2], edge = false;
				for (int i = 0; i < 2; i++) {
					double d = poly_dist((const double (*)[2])hl[i],
							     nh[i], ox, oy);
					in[i] = d > 0;
					edge |= fabs(d) < 1.5;
				}
				if (edge)
					continue;
				/* each light's pass in 8 bits, attenuated
				 * where its count is positive, added */
				double img[2] = { dif[0] + (variant ? 0 : amb), dif[1] };
				int sum = 0;
				for (int i = 0; i < 2; i++) {
					int v = (int)lround(img[i]);
					if (in[i])
						v = (v * 26 + 127) / 255;
					sum += v;
				}
				if (variant && sum < (int)lround(amb)) {
					sum = (int)lround(amb);
					raised++;
				}
				sum = sum > 255 ? 255 : sum;
				n[in[0] * 2 + in[1]]++;
				int g = chan(pix[y * W + x], 1);
				if (abs(g - sum) > 3 && bad++ < 3)
					printf("  pixel %d,%d: %d, want %d (shadow of light "
					       "0: %d, 1: %d)\n", x, y, g, sum, in[0], in[1]);
			}
		result(rc == T3D_OK && bad == 0 && n[0] > 1000 && n[1] > 100 &&
		       n[2] > 100 && n[3] > 10 && (!variant || raised == n[3]),
		       "shadows of two lights%s: %d samples lit by both, %d in "
		       "light 1's shadow, %d in light 0's, %d in both (%d raised "
		       "to the ambient level), within 3 of the lighting "
		       "equation's sum of the attenuated passes (%d wrong; %s)",
		       variant ? ", ambient thresholded by pixel max" :
				 ", ambient with light 0", n[0], n[1], n[2], n[3],
		       raised, bad, t3d_error_message(c));
	}
	t3d_context_destroy(c);
	XDestroyWindow(dpy, w);
}

/* The plane as a grid of triangles whose vertices lie on pixel centres
 * ((5 i + 0.5, 5 j + 0.5): window pixel 5 i, H - 1 - 5 j), so that the
 * Gouraud-interpolated colour at those pixels is the vertex's own, and
 * the box on it */
#define SPEC_STEP 5

static void spec_model(t3d_context *c, void *arg)
{
	(void)arg;
	t3d_color3f(c, 0.8, 0.8, 0);
	t3d_normal3f(c, 0, 0, 1);
	t3d_begin(c, T3D_TRIANGLES);
	for (int j = -1; j <= H / SPEC_STEP; j++)
		for (int i = -1; i <= W / SPEC_STEP; i++) {
			double x0 = SPEC_STEP * i + 0.5, y0 = SPEC_STEP * j + 0.5;
			double x1 = x0 + SPEC_STEP, y1 = y0 + SPEC_STEP;
			const double q[6][2] = { { x0, y0 }, { x1, y0 }, { x1, y1 },
						 { x0, y0 }, { x1, y1 }, { x0, y1 } };
			for (int k = 0; k < 6; k++)
				t3d_vertex3f(c, q[k][0], q[k][1], SH_PLANE);
		}
	t3d_end(c);
	t3d_color3f(c, 0.2, 0.3, 0);
	box_draw(c, sh_box);
}

/* The specular pass (§4.9's option): light 0's specular term in a pass of
 * its own, removed in shadow and added to the shadowed diffuse image.
 * The light's specular colour is blue only and the material has no blue,
 * so blue is the specular pass alone and red and green the diffuse pass;
 * both against the Blinn-Phong equation evaluated here with the eye at
 * the origin (N = +z, V = -p, H = L + V, (N.H)^30). */
void check_shadow_specular(Display *dpy, t3d_conn *conn)
{
	Window w;
	t3d_context *c = shadow_context(dpy, conn, &w, T3D_BUFFER_Z |
						T3D_BUFFER_BUILDUP);
	if (!c)
		return;
	const double L[3] = { 0.6, 0.3, 1 };
	const double dif[3] = { 0.5, 0.5, 0 }, spc[3] = { 0, 0, 1 };
	const double one[3] = { 1, 1, 1 };
	const double shin = 30;
	t3d_light_directional(c, 0, L[0], L[1], L[2]);
	t3d_light_color(c, 0, dif, spc);
	t3d_light_enable(c, 0, true);
	t3d_ambient(c, 0.2, 0.2, 0.2);
	t3d_material(c, one, one, one, shin);
	t3d_lighting(c, true);
	t3d_shadow_params p = { .nlights = 1, .attenuation = 0.4,
				.flags = T3D_SHADOW_SPECULAR };
	int rc = t3d_shadow_scene(c, &p, spec_model, sh_casters, NULL);
	if (rc == T3D_OK)
		rc = t3d_read_pixels(c, T3D_READ_COLOR, 0, 0, W, H, pix);
	double hl[8][2];
	int nh = shadow_hull(L, hl);
	const double foot[4][2] = { { sh_box[0], sh_box[2] }, { sh_box[1], sh_box[2] },
				    { sh_box[1], sh_box[3] }, { sh_box[0], sh_box[3] } };
	double ln = sqrt(L[0] * L[0] + L[1] * L[1] + L[2] * L[2]);
	double Lu[3] = { L[0] / ln, L[1] / ln, L[2] / ln };
	/* diffuse pass: ambient 0.2 x 0.8 + 0.5 x 0.8 x N.L, kept 102/255 in
	 * shadow */
	int diff = (int)lround(255 * (0.2 * 0.8 + 0.5 * 0.8 * Lu[2]));
	int diff_dark = (diff * 102 + 127) / 255;
	int n_lit = 0, n_dark = 0, n_dark_bright = 0, bad = 0, smin = 255,
	    smax = 0;
	for (int j = 0; j < H / SPEC_STEP && rc == T3D_OK; j++)
		for (int i = 0; i < W / SPEC_STEP; i++) {
			double ox = SPEC_STEP * i + 0.5, oy = SPEC_STEP * j + 0.5;
			int x = SPEC_STEP * i, y = H - 1 - SPEC_STEP * j;
			if (poly_dist(foot, 4, ox, oy) > -1.5)
				continue;
			double d = poly_dist((const double (*)[2])hl, nh, ox, oy);
			if (fabs(d) < 1.5)
				continue;
			bool dark = d > 0;
			double v[3] = { -ox, -oy, -SH_PLANE }, vn = 0;
			for (int k = 0; k < 3; k++)
				vn += v[k] * v[k];
			vn = sqrt(vn);
			double h[3], hn = 0;
			for (int k = 0; k < 3; k++) {
				h[k] = Lu[k] + v[k] / vn;
				hn += h[k] * h[k];
			}
			double nh_ = h[2] / sqrt(hn);
			double s = nh_ > 0 ? pow(nh_, shin) : 0;
			int spec = (int)lround(255 * (s > 1 ? 1 : s));
			int want_rg = dark ? diff_dark : diff;
			int want_b = dark ? 0 : spec;
			if (dark) {
				n_dark++;
				n_dark_bright += spec > 64;
			} else {
				n_lit++;
				smin = spec < smin ? spec : smin;
				smax = spec > smax ? spec : smax;
			}
			uint32_t px = pix[y * W + x];
			int r = chan(px, 0), g = chan(px, 1), b = chan(px, 2);
			bool ok = abs(r - want_rg) <= 2 && abs(g - want_rg) <= 2 &&
				  (dark ? b == 0 : abs(b - want_b) <= 2);
			if (!ok && bad++ < 4)
				printf("  %s pixel %d,%d: %d %d %d, want %d %d %d\n",
				       dark ? "shadowed" : "lit", x, y, r, g, b,
				       want_rg, want_rg, want_b);
		}
	result(rc == T3D_OK && bad == 0 && n_lit > 1000 && n_dark > 50 &&
	       n_dark_bright > 40 && smax - smin > 100,
	       "shadows with the specular pass: %d lit samples with the "
	       "specular term (N.H)^30 of the equation (%d..%d) within 2, %d "
	       "shadowed samples with no specular at all (%d of them where "
	       "the equation gives more than 64) and the diffuse pass "
	       "attenuated to %d (%d lit) (%d wrong; %s)", n_lit, smin, smax,
	       n_dark, n_dark_bright, diff_dark, diff, bad,
	       t3d_error_message(c));
	t3d_context_destroy(c);
	XDestroyWindow(dpy, w);
}

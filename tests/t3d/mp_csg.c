/*
 * CSG (§4.10): a sphere minus a box (the cavity's floor), a sphere
 * intersected with a box, a union of two products, ordinary drawing kept
 * outside the CSG object, no depth written under a window on top, and
 * the face selection (culling) the phases rely on.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mp_check.h"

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

/* Ordinary drawing before the CSG call (a core X fill, depth-buffered
 * bars in front of and behind the sphere) is what the composite starts
 * from (§4.10's union into the buildup area, then to the window): outside
 * the sphere's pixels colours and depths are untouched, the nearer bar
 * still hides the sphere, the sphere hides the farther one. */
static void check_csg_keeps_window(Display *dpy, Window w, t3d_context *c)
{
	static uint32_t before[W * H], zbefore[W * H], depth[W * H];
	GC gc = XCreateGC(dpy, w, 0, NULL);
	t3d_clear(c, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0, 0, 0, 1);
	t3d_flush(c);
	XSetForeground(dpy, gc, 0x808000);
	XFillRectangle(dpy, w, gc, 0, 0, 60, 60);
	XSync(dpy, False);
	t3d_color3f(c, 0.3, 0.9, 0.9);
	rect(c, 100, 0, 130, H, -50);   /* in front of the sphere */
	t3d_color3f(c, 0.9, 0.3, 0.9);
	rect(c, 200, 0, 230, H, -390);  /* behind it */
	int rc = t3d_read_pixels(c, T3D_READ_COLOR, 0, 0, W, H, before);
	if (rc == T3D_OK)
		rc = t3d_read_pixels(c, T3D_READ_DEPTH, 0, 0, W, H, zbefore);
	t3d_csg_prim prims[2] = { { sphere_draw, NULL, false, 0 },
				  { csg_box_draw, NULL, true, 0 } };
	if (rc == T3D_OK)
		rc = t3d_csg_scene(c, prims, 2);
	if (rc == T3D_OK)
		rc = t3d_read_pixels(c, T3D_READ_COLOR, 0, 0, W, H, pix);
	if (rc == T3D_OK)
		rc = t3d_read_pixels(c, T3D_READ_DEPTH, 0, 0, W, H, depth);
	const uint32_t sphere = 0xe6991a, box = 0x1a80e6;
	int n_out = 0, n_front = 0, n_csg = 0, n_core = 0, bad = 0;
	for (int y = 0; y < H && rc == T3D_OK; y++)
		for (int x = 0; x < W; x++) {
			double ox = x + 0.5, oy = H - y - 0.5;
			double r = hypot(ox - sph_c[0], oy - sph_c[1]);
			size_t i = (size_t)y * W + x;
			uint32_t p = pix[i] & 0xffffff, b = before[i] & 0xffffff;
			bool ok;
			const char *what;
			if (r > SPH_R + 1.5) {
				what = "outside the sphere";
				ok = p == b && depth[i] == zbefore[i];
				n_out++;
				n_core += x < 60 && y < 60;
			} else if (r < SPH_R - 2 && ox > 102 && ox < 128) {
				what = "under the nearer bar";
				ok = p == b && depth[i] == zbefore[i];
				n_front++;
			} else if (r < SPH_R - 2 && (ox < 98 || ox > 132) &&
				   fabs(ox - csg_box[0]) > 2 &&
				   fabs(ox - csg_box[1]) > 2 &&
				   fabs(oy - csg_box[2]) > 2 &&
				   fabs(oy - csg_box[3]) > 2) {
				what = "on the CSG object";
				ok = p == sphere || p == box;
				n_csg++;
			} else {
				continue;
			}
			if (!ok && bad++ < 4)
				printf("  pixel %d,%d %s: %06x depth %08x, before "
				       "%06x depth %08x\n", x, y, what, p, depth[i],
				       b, zbefore[i]);
		}
	result(rc == T3D_OK && bad == 0 && n_out > 40000 && n_core == 3600 &&
	       n_front > 2000 && n_csg > 10000, "CSG over ordinary drawing: "
	       "%d pixels outside the sphere (%d of a core X fill) keep their "
	       "colour and depth, %d under a nearer bar keep it, %d show the "
	       "sphere minus box over a farther bar (%d wrong) (%s)", n_out,
	       n_core, n_front, n_csg, bad, t3d_error_message(c));
	XFreeGC(dpy, gc);
}

/* The union writes the Z buffer, which is the screen's, from the buildup
 * area: a window on top of the CSG window keeps its depths where it
 * covers the sphere (the server clips those writes to the CSG window's
 * clip list), while the uncovered half shows the sphere. */
static void check_csg_z_contained(Display *dpy, t3d_conn *conn)
{
	static uint32_t za[W * H];
	Window a = make_window(dpy, 700, 40);
	Window b = make_window(dpy, 700 + W / 2, 40); /* on top, right half */
	t3d_context *ca = t3d_context_create(conn, a, T3D_BUFFER_Z |
		T3D_BUFFER_BUILDUP | T3D_BUFFER_BUILDUP2);
	t3d_context *cb = t3d_context_create(conn, b, T3D_BUFFER_Z);
	if (!ca || !cb) {
		result(false, "CSG containment contexts: %s", t3d_conn_error(conn));
		return;
	}
	t3d_clear(cb, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0, 0, 0, 1);
	t3d_flush(cb);
	ortho_depth(ca, 400);
	t3d_depth_test(ca, true);
	t3d_clear(ca, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0, 0, 0, 1);
	t3d_csg_prim prims[2] = { { sphere_draw, NULL, false, 0 },
				  { csg_box_draw, NULL, true, 0 } };
	int rc = t3d_csg_scene(ca, prims, 2);
	uint32_t left = 0;
	if (rc == T3D_OK) /* the sphere's left side, uncovered */
		rc = t3d_read_pixels(ca, T3D_READ_COLOR, 100, H / 2, 1, 1, &left);
	if (rc == T3D_OK) /* b's left half lies over a's right half */
		rc = t3d_read_pixels(cb, T3D_READ_DEPTH, 0, 0, W / 2, H, za);
	int moved = 0;
	for (int i = 0; i < W / 2 * H && rc == T3D_OK; i++)
		moved += za[i] != 0xffffffffu;
	result(rc == T3D_OK && moved == 0 && (left & 0xffffff) == 0xe6991a,
	       "CSG's union into the buildup area writes no depth under a "
	       "window on top (%d of %d depths of the covering window moved; "
	       "the uncovered sphere %06x) (%s)", moved, W / 2 * H,
	       left & 0xffffff, t3d_error_message(ca));
	t3d_context_destroy(cb);
	t3d_context_destroy(ca);
	XDestroyWindow(dpy, b);
	XDestroyWindow(dpy, a);
}

void check_csg(Display *dpy, t3d_conn *conn)
{
	Window w;
	t3d_context *c = window_context(dpy, conn, &w, 360, 320, "CSG",
					T3D_BUFFER_Z | T3D_BUFFER_BUILDUP |
					T3D_BUFFER_BUILDUP2);
	if (!c)
		return;
	static uint32_t depth[W * H];
	ortho_depth(c, 400);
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
	check_csg_keeps_window(dpy, w, c);
	t3d_context_destroy(c);
	XDestroyWindow(dpy, w);
	check_csg_z_contained(dpy, conn);
}

/* ---- face selection, which CSG's phases and shadow volumes rely on ---- */

void check_facing(Display *dpy, t3d_conn *conn)
{
	Window w;
	t3d_context *c = window_context(dpy, conn, &w, 700, 40, "facing", 0);
	if (!c)
		return;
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

/*
 * libtitan3d's anti-aliased polygon outlines (§4.2, Figure 11): a square
 * and a triangle in outline mode with t3d_line_antialias drawn white on
 * black; every pixel around them must be the filter table's value (the
 * library's cone: full within half a pixel, zero at the radius) at the
 * distance the min/max rules select: in a corner region the smaller of
 * the two edge distances where the pixel is inside both edges, the larger
 * where it is outside both, the outside one's where it is outside one.
 * The distances are computed here from the vertices; at the square's
 * outer corners that is the Chebyshev distance, where two line ends would
 * give the radial approximation (darker) and overlap.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <X11/Xlib.h>

#include "check_common.h"

#define RADIUS 1.5

/* the library's filter table entry for a distance (t3d_linetab.c) */
static int filter(double dist)
{
	int i = (int)floor(dist * 16);
	i = i > 255 ? 255 : i;
	double d = i / 16.0, f = d <= 0.5 ? 1 : d >= RADIUS ? 0 :
		   1 - (d - 0.5) / (RADIUS - 0.5);
	return (int)lround(255 * f);
}

/* signed distance from (x, y) to the line a -> b, positive on the side
 * of the polygon's other vertex c */
static double dist(const double a[2], const double b[2], const double c[2],
		   double x, double y)
{
	double nx = -(b[1] - a[1]), ny = b[0] - a[0], n = hypot(nx, ny);
	double s = ((c[0] - a[0]) * nx + (c[1] - a[1]) * ny) > 0 ? 1 : -1;
	return s * ((x - a[0]) * nx + (y - a[1]) * ny) / n;
}

/* What edge e of the convex polygon v[0..n-1] draws at (x, y) by the
 * rules of Figure 11 (-1: nothing); *index_d the distance it uses. */
static int edge_value(const double (*v)[2], int n, int e, double x, double y,
		      double *used)
{
	const double *a = v[e], *b = v[(e + 1) % n];
	const double *other = v[(e + 2) % n];
	double d = dist(a, b, other, x, y);
	double p0 = dist(v[(e + n - 1) % n], a, b, x, y);
	double p1 = dist(b, v[(e + 2) % n], a, x, y);
	double q = p0 < p1 ? p0 : p1, use;
	if (fabs(d) > RADIUS || p0 < -RADIUS || p1 < -RADIUS)
		return -1; /* outside the segment's scan */
	if (d >= 0 && q >= 0)
		use = d < q ? d : q;
	else if (d < 0 && q < 0)
		use = -d > -q ? -d : -q;
	else if (d < 0)
		use = -d;
	else
		return -1; /* left to the adjacent edge */
	int f = filter(use);
	*used = use;
	return f ? f : -1;
}

/* Every pixel of the box around the polygon against the rules: the value
 * of the edges that draw it (they agree where several do), background
 * where none does. slack: the filter index may be one off (slanted
 * edges' distances are not exact in 16.16). */
static void check_polygon(const char *what, const double (*v)[2], int n,
			  bool slack)
{
	double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
	for (int i = 0; i < n; i++) {
		x0 = fmin(x0, v[i][0]);
		y0 = fmin(y0, v[i][1]);
		x1 = fmax(x1, v[i][0]);
		y1 = fmax(y1, v[i][1]);
	}
	int checked = 0, bad = 0, lit = 0, corner_ok = 0;
	char first[200] = "";
	for (int y = (int)y0 - 4; y <= (int)y1 + 4; y++)
		for (int x = (int)x0 - 4; x <= (int)x1 + 4; x++) {
			int want = -1, lo = 0, hi = 0;
			double used = 0;
			for (int e = 0; e < n; e++) {
				double u = 0;
				int f = edge_value(v, n, e, x, y, &u);
				if (f > want) {
					want = f;
					used = u;
				}
			}
			if (want < 0)
				lo = hi = 0;
			else if (slack)
				lo = filter(used + 1 / 16.0), hi = filter(used - 1 / 16.0);
			else
				lo = hi = want;
			int got = chan(pix[y * W + x], 0);
			bool ok = got >= lo - 1 && got <= hi + 1 &&
				  chan(pix[y * W + x], 1) == got &&
				  chan(pix[y * W + x], 2) == got;
			if (slack && want < 0)
				ok = got <= filter(RADIUS - 1 / 16.0) + 1;
			if (!ok && !bad)
				snprintf(first, sizeof(first), "pixel %d,%d is "
					 "%06x, want %d..%d (distance %.3f)",
					 x, y, pix[y * W + x] & 0xffffff, lo,
					 hi, used);
			bad += !ok;
			lit += got > 0;
			checked++;
		}
	/* the outer corner pixels one pixel out diagonally: the larger
	 * distance (1 pixel), as bright as one pixel out along an edge */
	if (!slack)
		for (int i = 0; i < n; i++) {
			int cx = (int)v[i][0], cy = (int)v[i][1];
			int sx = cx == (int)x0 ? -1 : 1, sy = cy == (int)y0 ? -1 : 1;
			corner_ok += chan(pix[(cy + sy) * W + cx + sx], 0) ==
				     filter(1.0);
		}
	result(checked > 500 && bad == 0 && lit > 100, "%s: %d pixels as the "
	       "min/max distance rules and the filter give (%d lit, %d wrong%s%s)",
	       what, checked, lit, bad, bad ? ": " : "", first);
	if (!slack)
		result(corner_ok == n, "%s: each outer corner pixel is the "
		       "filter at the larger distance, %d (%d of %d corners; two "
		       "line ends would give %d)", what, filter(1.0), corner_ok,
		       n, filter(1.375));
}

static void outline(t3d_context *c, const double (*v)[2], int n)
{
	t3d_begin(c, n == 4 ? T3D_QUADS : T3D_TRIANGLES);
	for (int i = 0; i < n; i++)
		t3d_vertex3f(c, v[i][0] + 0.5, H - v[i][1] - 0.5, -1);
	t3d_end(c);
}

int main(int argc, char **argv)
{
	Display *dpy = open_display_arg(argc, argv);
	if (!dpy)
		return 1;
	t3d_conn *conn = t3d_open(dpy);
	Window w;
	t3d_context *c = t3d_conn_error(conn) ? NULL :
		window_context(dpy, conn, &w, 420, 420, "outline",
			       T3D_BUFFER_TABLE);
	if (!c) {
		result(false, "TITAN-3D: %s", t3d_conn_error(conn));
		printf("%d passed, %d failed\n", passed, failed);
		return 1;
	}
	/* window pixel centres; the square counter-clockwise as seen, the
	 * triangle clockwise (the library turns it round) */
	static const double square[4][2] = { { 30, 30 }, { 30, 110 },
					     { 150, 110 }, { 150, 30 } };
	static const double tri[3][2] = { { 190, 40 }, { 300, 70 },
					  { 230, 200 } };
	/* a sliver with a 7 degree corner at (280, 221): beyond the
	 * library's miter limit (29 degrees) its edges end in square caps */
	static const double sliver[3][2] = { { 40, 206 }, { 40, 236 },
					     { 280, 221 } };
	ortho_setup(c);
	t3d_clear(c, T3D_CLEAR_COLOR, 0, 0, 0, 1);
	t3d_color3f(c, 1, 1, 1);
	int rc = t3d_polygon_mode(c, T3D_OUTLINE);
	if (rc == T3D_OK)
		rc = t3d_line_antialias(c, true, RADIUS);
	outline(c, square, 4);
	outline(c, tri, 3);
	outline(c, sliver, 3);
	if (rc == T3D_OK)
		rc = t3d_read_pixels(c, T3D_READ_COLOR, 0, 0, W, H, pix);
	result(rc == T3D_OK, "anti-aliased outlines drawn and read back (%s)",
	       t3d_error_message(c));
	if (rc == T3D_OK) {
		check_polygon("square", square, 4, false);
		check_polygon("triangle", tri, 3, true);
	}
	if (rc == T3D_OK) {
		/* the sliver's tip: lit up to the vertex, and nothing more
		 * than the filter radius past it, where the larger-distance
		 * rule alone would reach 1.5 / sin(3.6 deg) = 24 pixels */
		int tip = chan(pix[221 * W + 279], 0), past = 0;
		for (int y = 211; y <= 231; y++)
			for (int x = 282; x < 300; x++)
				past += chan(pix[y * W + x], 0) > 0;
		result(tip > 128 && past == 0, "sliver: its sharp tip is lit "
		       "(%d) and %d pixels lie more than the radius past it",
		       tip, past);
	}
	t3d_stats st;
	if (t3d_stats_get(c, &st) == T3D_OK)
		result(st.segments == 10, "one outline segment per edge (%llu)",
		       (unsigned long long)st.segments);
	/* fill + outline: the square filled red, its anti-aliased outline
	 * white in front of the fill (depth tested): the band of the rules
	 * in white scaled by the filter over the fill, red inside it */
	t3d_context *cz = t3d_context_create(conn, w, T3D_BUFFER_TABLE |
					     T3D_BUFFER_Z);
	rc = cz ? T3D_OK : T3D_EARG;
	if (cz) {
		ortho_setup(cz);
		t3d_depth_test(cz, true);
		t3d_clear(cz, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0, 0, 0, 1);
		t3d_polygon_mode(cz, T3D_FILL | T3D_OUTLINE);
		t3d_outline_color(cz, 1, 1, 1);
		t3d_line_antialias(cz, true, RADIUS);
		t3d_color3f(cz, 1, 0, 0);
		outline(cz, square, 4);
		rc = t3d_read_pixels(cz, T3D_READ_COLOR, 0, 0, W, H, pix);
	}
	if (rc == T3D_OK) {
		/* along the top edge's middle: 2 out, 1 out, on, 1 in, 3 in */
		static const int dy[5] = { -2, -1, 0, 1, 3 };
		int got[5], want[5];
		bool ok = true;
		for (int k = 0; k < 5; k++) {
			uint32_t p = pix[(30 + dy[k]) * W + 90];
			int f = filter(fabs((double)dy[k]));
			got[k] = (int)(p & 0xffffff);
			want[k] = dy[k] < 0 && f == 0 ? 0 :
				  f == 0 ? 0xff0000 : f << 16 | f << 8 | f;
			ok = ok && got[k] == want[k];
		}
		result(ok, "fill+outline: across the top edge %06x %06x %06x "
		       "%06x %06x, want %06x %06x %06x %06x %06x", got[0],
		       got[1], got[2], got[3], got[4], want[0], want[1],
		       want[2], want[3], want[4]);
	} else {
		result(false, "fill+outline context: %s", cz ?
		       t3d_error_message(cz) : t3d_conn_error(conn));
	}
	t3d_context_destroy(cz);
	t3d_context_destroy(c);
	XDestroyWindow(dpy, w);
	t3d_close(conn);
	XCloseDisplay(dpy);
	printf("%d passed, %d failed\n", passed, failed);
	return failed != 0;
}

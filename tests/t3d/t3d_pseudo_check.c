/*
 * libtitan3d's 12-bit pseudo colour selected per window (§4.2, TITAN-3D
 * 1.1's PseudoColorWindow): two windows, each with a context that loads
 * the same two tables computed here, are put on different tables and get
 * the same pseudo-colour triangle; every sampled pixel must be its
 * window's table entry at the index interpolated here from the vertices'
 * indices. The tables encode their index and their name in each entry
 * (index in bits 8-19, a tag byte in bits 0-7), so a pixel says which
 * table and which index it came from. Then: a window moved to the other
 * table, a second context on a window sees the window's table (and a
 * context created after the others went), the
 * setting kept while fifteen windows with colormaps of their own take
 * every window Id and after they go (the packet counts show the Id lost
 * and regained), and the errors.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include "check_common.h"

#define TAB_A 3
#define TAB_B 9
#define TAG_A 0x33
#define TAG_B 0x99
#define CMAP_WINDOWS 15

/* table A: index i in bits 8-19 as it is; table B: reversed */
static uint32_t entry(int table, int i)
{
	return table == TAB_A ? (uint32_t)i << 8 | TAG_A
			      : (uint32_t)(4095 - i) << 8 | TAG_B;
}

static uint32_t tables[2][4096];

static const double tv[3][2] = { { 20.5, 10.5 }, { 300.5, 60.5 },
				 { 90.5, 230.5 } };
static const double tindex[3] = { 100, 3900, 2000 };

static int load_tables(t3d_context *c)
{
	int rc = t3d_pseudocolor_table(c, TAB_A, tables[0]);
	if (rc == T3D_OK)
		rc = t3d_pseudocolor_table(c, TAB_B, tables[1]);
	return rc;
}

static int draw_triangle(t3d_context *c)
{
	ortho_setup(c);
	t3d_clear(c, T3D_CLEAR_COLOR, 0, 0, 0, 1);
	int rc = t3d_pseudocolor(c, true);
	t3d_begin(c, T3D_TRIANGLES);
	for (int i = 0; i < 3; i++) {
		t3d_index1f(c, tindex[i]);
		t3d_vertex3f(c, tv[i][0] + 0.5, H - tv[i][1] - 0.5, -1);
	}
	t3d_end(c);
	t3d_pseudocolor(c, false);
	if (rc == T3D_OK)
		rc = t3d_finish(c);
	return rc;
}

/* The triangle's pixels against table (TAB_A or TAB_B): samples inside
 * (every fifth pixel), their count, those not from table or more than two
 * indices from the interpolated one. */
static void compare(t3d_context *c, int table, int *n, int *bad,
		    char *first, size_t len)
{
	*n = *bad = 0;
	first[0] = 0;
	if (t3d_read_pixels(c, T3D_READ_COLOR, 0, 0, W, H, pix) != T3D_OK) {
		*bad = 1;
		snprintf(first, len, "read-back: %s", t3d_error_message(c));
		return;
	}
	const double (*v)[2] = tv;
	double det = (v[1][0] - v[0][0]) * (v[2][1] - v[0][1]) -
		     (v[2][0] - v[0][0]) * (v[1][1] - v[0][1]);
	for (int y = 0; y < H; y += 5)
		for (int x = 0; x < W; x += 5) {
			double b1 = ((x - v[0][0]) * (v[2][1] - v[0][1]) -
				     (v[2][0] - v[0][0]) * (y - v[0][1])) / det;
			double b2 = ((v[1][0] - v[0][0]) * (y - v[0][1]) -
				     (x - v[0][0]) * (v[1][1] - v[0][1])) / det;
			double b0 = 1 - b1 - b2;
			if (b0 < 0.01 || b1 < 0.01 || b2 < 0.01)
				continue;
			double want = b0 * tindex[0] + b1 * tindex[1] +
				      b2 * tindex[2];
			int i = (int)lround(want), ok = 0;
			uint32_t p = pix[y * W + x] & 0xffffff;
			for (int d = -2; d <= 2 && !ok; d++)
				ok = i + d >= 0 && i + d < 4096 &&
				     p == entry(table, i + d);
			if (!ok && !*bad)
				snprintf(first, len, "pixel %d,%d 0x%06x, want "
					 "table %d entry %d = 0x%06x", x, y, p,
					 table, i, entry(table, i));
			*bad += !ok;
			(*n)++;
		}
}

static bool expect(t3d_context *c, int table, const char *what)
{
	int n, bad;
	char first[160];
	compare(c, table, &n, &bad, first, sizeof(first));
	result(n > 300 && bad == 0, "%s: %d samples are table %d at the "
	       "interpolated index (%d wrong%s%s)", what, n, table, bad,
	       bad ? ": " : "", first);
	return n > 300 && bad == 0;
}

/* A pseudo-colour line (§4.2: lines share the polygons' functions) on
 * row LINE_Y from x 20 (index 0) to 300 (index 4000), over the triangle */
#define LINE_Y 200
static int draw_line(t3d_context *c)
{
	ortho_setup(c);
	int rc = t3d_pseudocolor(c, true);
	t3d_begin(c, T3D_LINES);
	t3d_index1f(c, 0);
	t3d_vertex3f(c, 20 + 0.5, H - LINE_Y - 0.5, -1);
	t3d_index1f(c, 4000);
	t3d_vertex3f(c, 300 + 0.5, H - LINE_Y - 0.5, -1);
	t3d_end(c);
	t3d_pseudocolor(c, false);
	if (rc == T3D_OK)
		rc = t3d_finish(c);
	return rc;
}

static bool expect_line(t3d_context *c, int table, const char *what)
{
	uint32_t row[W];
	int n = 0, bad = 0, rc = t3d_read_pixels(c, T3D_READ_COLOR, 0, LINE_Y,
						 W, 1, row);
	char first[160] = "";
	for (int x = 22; x <= 298 && rc == T3D_OK; x += 3) {
		int i = (int)lround(4000.0 * (x - 20) / 280), ok = 0;
		uint32_t p = row[x] & 0xffffff;
		for (int d = -3; d <= 3 && !ok; d++)
			ok = i + d >= 0 && i + d < 4096 && p == entry(table, i + d);
		if (!ok && !bad)
			snprintf(first, sizeof(first), ": pixel %d,%d 0x%06x, want "
				 "table %d entry %d = 0x%06x", x, LINE_Y, p, table,
				 i, entry(table, i));
		bad += !ok;
		n++;
	}
	result(rc == T3D_OK && n > 80 && bad == 0, "%s: %d pixels of a "
	       "pseudo-colour line are table %d at the interpolated index (%d "
	       "wrong%s)", what, n, table, bad, first);
	return bad == 0;
}

static uint64_t packets(t3d_context *c)
{
	t3d_stats st;
	return t3d_stats_get(c, &st) == T3D_OK ? st.packets : 0;
}

/* Packets one draw of the triangle costs: the server adds the window-Id
 * register and the Id's pseudo-colour entry to each buffer of a window
 * with an Id, so fewer when the window lost it. */
static uint64_t draw_cost(t3d_context *c, int *rc)
{
	uint64_t before = packets(c);
	*rc = draw_triangle(c);
	return packets(c) - before;
}

/* Windows whose own colormap gives them a claim on a window Id above the
 * test windows' (xlib_ops/xo_wid.c): they take all fifteen. */
static void cmap_windows(Display *dpy, Window *out)
{
	XVisualInfo tmpl = { .screen = DefaultScreen(dpy), .depth = 24,
			     .class = TrueColor }, *vi;
	int nv;
	vi = XGetVisualInfo(dpy, VisualScreenMask | VisualDepthMask |
			    VisualClassMask, &tmpl, &nv);
	Colormap cm = XCreateColormap(dpy, DefaultRootWindow(dpy),
				      vi ? vi->visual : DefaultVisual(dpy, 0),
				      AllocNone);
	for (int k = 0; k < CMAP_WINDOWS; k++) {
		XSetWindowAttributes a = { .background_pixel = 0x808080,
					   .colormap = cm,
					   .border_pixel = 0 };
		out[k] = XCreateWindow(dpy, DefaultRootWindow(dpy), 980,
				       10 + 24 * k, 20, 20, 0, 24, InputOutput,
				       vi ? vi->visual : CopyFromParent,
				       CWBackPixel | CWColormap | CWBorderPixel,
				       &a);
		XMapWindow(dpy, out[k]);
	}
	XSync(dpy, False);
	if (vi)
		XFree(vi);
}

static void check_pseudocolor(Display *dpy, t3d_conn *conn)
{
	Window wa, wb;
	t3d_context *a = window_context(dpy, conn, &wa, 30, 40, "pseudo A",
					T3D_BUFFER_TABLE);
	t3d_context *b = window_context(dpy, conn, &wb, 400, 40, "pseudo B",
					T3D_BUFFER_TABLE);
	if (!a || !b)
		return;
	int rc = load_tables(a);
	if (rc == T3D_OK)
		rc = load_tables(b);
	if (rc == T3D_OK)
		rc = t3d_pseudocolor_window(a, TAB_A);
	if (rc == T3D_OK)
		rc = t3d_pseudocolor_window(b, TAB_B);
	result(rc == T3D_OK, "two tables loaded by two contexts, window A on "
	       "table %d and B on %d (%s)", TAB_A, TAB_B,
	       t3d_error_message(rc == T3D_OK ? a : t3d_error(a) ? a : b));
	uint64_t cost_id = draw_cost(a, &rc);
	result(rc == T3D_OK, "the triangle in window A (%s)",
	       t3d_error_message(a));
	expect(a, TAB_A, "window A");
	rc = draw_triangle(b);
	result(rc == T3D_OK, "the same triangle in window B (%s)",
	       t3d_error_message(b));
	expect(b, TAB_B, "window B");
	rc = draw_line(a);
	if (rc == T3D_OK)
		rc = draw_line(b);
	result(rc == T3D_OK, "the same pseudo-colour line in both windows (%s)",
	       t3d_error_message(rc == T3D_OK ? a : t3d_error(a) ? a : b));
	expect_line(a, TAB_A, "window A");
	expect_line(b, TAB_B, "window B");

	/* the window's table, not the context's: another context on A */
	t3d_context *a2 = t3d_context_create(conn, wa, T3D_BUFFER_TABLE);
	rc = a2 ? load_tables(a2) : T3D_EARG;
	if (rc == T3D_OK)
		rc = draw_triangle(a2);
	result(rc == T3D_OK, "a second context on window A draws without "
	       "choosing a table (%s)", a2 ? t3d_error_message(a2) :
	       t3d_conn_error(conn));
	if (a2)
		expect(a2, TAB_A, "window A through its second context");

	/* fifteen windows with their own colormaps take every Id; the
	 * setting stays with the window */
	Window cw[CMAP_WINDOWS];
	cmap_windows(dpy, cw);
	uint64_t cost_noid = draw_cost(a, &rc);
	result(rc == T3D_OK && cost_noid < cost_id, "window A without a window "
	       "Id (%llu packets a draw, %llu with its Id; %s)",
	       (unsigned long long)cost_noid, (unsigned long long)cost_id,
	       t3d_error_message(a));
	expect(a, TAB_A, "window A without an Id");
	rc = t3d_pseudocolor_window(b, TAB_A);
	if (rc == T3D_OK)
		rc = draw_triangle(b);
	result(rc == T3D_OK, "window B moved to table %d without an Id (%s)",
	       TAB_A, t3d_error_message(b));
	expect(b, TAB_A, "window B on table A without an Id");
	rc = draw_line(b);
	expect_line(b, TAB_A, "window B on table A without an Id");
	for (int k = 0; k < CMAP_WINDOWS; k++)
		XDestroyWindow(dpy, cw[k]);
	XSync(dpy, False);
	uint64_t cost_back = draw_cost(a, &rc);
	result(rc == T3D_OK && cost_back == cost_id, "window A with an Id "
	       "again (%llu packets a draw; %s)",
	       (unsigned long long)cost_back, t3d_error_message(a));
	expect(a, TAB_A, "window A after regaining an Id");
	rc = draw_triangle(b);
	expect(b, TAB_A, "window B after regaining an Id");
	rc = t3d_pseudocolor_window(b, TAB_B);
	if (rc == T3D_OK)
		rc = draw_triangle(b);
	expect(b, TAB_B, "window B back on table B");

	/* errors: the mode off, a table this context never loaded, bad
	 * arguments; the contexts go on drawing */
	rc = t3d_pseudocolor_window(a, -1);
	int off = rc == T3D_OK ? draw_triangle(a) : rc;
	char msg[512];
	snprintf(msg, sizeof(msg), "%s", t3d_error_message(a));
	result(off == T3D_EPACKET && strstr(msg, "pseudo colour off"),
	       "a pseudo-colour triangle in a window with the mode off is "
	       "refused: %s", msg);
	t3d_clear_error(a);
	/* the same triangle inside a long drawing: its batch goes without
	 * a round trip (the library's automatic flush past 1 MiB), the
	 * application's own round trip brings the error, the library's
	 * error hook takes it (the default handler would exit), and it
	 * comes back from t3d_finish */
	ortho_setup(a);
	t3d_begin(a, T3D_TRIANGLES);
	for (int k = 0; k < 3000; k++)
		for (int i = 0; i < 3; i++)
			t3d_vertex3f(a, tv[i][0] + 0.5, H - tv[i][1] - 0.5,
				     -1);
	t3d_end(a);
	t3d_pseudocolor(a, true);
	t3d_begin(a, T3D_TRIANGLES);
	for (int i = 0; i < 3; i++) {
		t3d_index1f(a, tindex[i]);
		t3d_vertex3f(a, tv[i][0] + 0.5, H - tv[i][1] - 0.5, -1);
	}
	t3d_end(a);
	t3d_pseudocolor(a, false);
	t3d_begin(a, T3D_TRIANGLES);
	for (int k = 0; k < 4000; k++) /* past 1 MiB: one batch sent */
		for (int i = 0; i < 3; i++)
			t3d_vertex3f(a, tv[i][0] + 0.5, H - tv[i][1] - 0.5,
				     -1);
	t3d_end(a);
	XSync(dpy, False);
	while (XPending(dpy)) {
		XEvent ev;
		XNextEvent(dpy, &ev);
	}
	int late = t3d_finish(a);
	snprintf(msg, sizeof(msg), "%s", t3d_error_message(a));
	result(late == T3D_EPACKET && strstr(msg, "pseudo colour off"),
	       "the refused triangle's error comes back after a long "
	       "drawing sent without waiting and the application's own "
	       "round trip: %s", msg);
	t3d_clear_error(a);
	rc = t3d_pseudocolor_window(a, 12);
	int unloaded = rc == T3D_OK ? draw_triangle(a) : rc;
	snprintf(msg, sizeof(msg), "%s", t3d_error_message(a));
	result(unloaded == T3D_EPACKET && strstr(msg, "table 12"),
	       "on table 12, which no context loaded: refused: %s", msg);
	t3d_clear_error(a);
	int e1 = t3d_pseudocolor_window(a, 16);
	t3d_clear_error(a);
	int e2 = t3d_pseudocolor_table(a, -1, tables[0]);
	t3d_clear_error(a);
	tables[0][7] = 0x1000000;
	int e3 = t3d_pseudocolor_table(a, 0, tables[0]);
	tables[0][7] = entry(TAB_A, 7);
	t3d_clear_error(a);
	result(e1 == T3D_EARG && e2 == T3D_EARG && e3 == T3D_EARG,
	       "table 16, slot -1 and a 25-bit entry are bad arguments");
	rc = t3d_pseudocolor_window(a, TAB_B);
	if (rc == T3D_OK)
		rc = draw_triangle(a);
	result(rc == T3D_OK, "window A draws again after the errors (%s)",
	       t3d_error_message(a));
	expect(a, TAB_B, "window A on table B after the errors");
	/* the setting is the window's: every context on it gone, a new one
	 * still draws through table B */
	t3d_context_destroy(a2);
	t3d_context_destroy(a);
	XSync(dpy, False);
	t3d_context *a3 = t3d_context_create(conn, wa, T3D_BUFFER_TABLE);
	rc = a3 ? load_tables(a3) : T3D_EARG;
	if (rc == T3D_OK)
		rc = draw_triangle(a3);
	result(rc == T3D_OK, "a new context on window A after its others "
	       "went (%s)", a3 ? t3d_error_message(a3) : t3d_conn_error(conn));
	if (a3)
		expect(a3, TAB_B, "window A through a context created later");
	t3d_context_destroy(a3);
	t3d_context_destroy(b);
	XDestroyWindow(dpy, wa);
	XDestroyWindow(dpy, wb);
}

int main(int argc, char **argv)
{
	Display *dpy = open_display_arg(argc, argv);
	if (!dpy)
		return 1;
	for (int i = 0; i < 4096; i++) {
		tables[0][i] = entry(TAB_A, i);
		tables[1][i] = entry(TAB_B, i);
	}
	t3d_conn *conn = t3d_open(dpy);
	if (!t3d_conn_error(conn))
		check_pseudocolor(dpy, conn);
	else
		result(false, "TITAN-3D: %s", t3d_conn_error(conn));
	t3d_close(conn);
	XCloseDisplay(dpy);
	printf("%d passed, %d failed\n", passed, failed);
	return failed != 0;
}

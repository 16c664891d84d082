/*
 * libtitan3d's summed-area texture (§4.6, t3d_summed_area_scene): a
 * 256 x 256 image whose red channel is a one-texel checkerboard (0 / 255)
 * and whose green and blue are u and v, on a square minified four times
 * (64 pixels for the 256 texels) and on one mapped texel for pixel. The
 * expected pixels are a box filter over the texel footprint computed here
 * from the image itself, multiplied (the board's (s d + 127) / 255) by
 * the square's shade: where four texels fall on a pixel the checker
 * averages to grey (point sampling would give 0 or 255), u and v to the
 * box's mean; one texel a pixel keeps the checker. A nearer untextured
 * square over part of the first keeps its own colour (only visible
 * surfaces are textured), and pixels of no surface keep the background.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <X11/Xlib.h>

#include "check_common.h"

#define TEX 256
#define BG_R 51 /* the clear colour 0.2, 0.4, 0.6 */
#define BG_G 102
#define BG_B 153

static uint32_t texel(int u, int v)
{
	u &= TEX - 1;
	v &= TEX - 1;
	int r = (u ^ v) & 1 ? 255 : 0;
	return 0xff000000u | (uint32_t)r << 16 | (uint32_t)u << 8 | (uint32_t)v;
}

/* The square from window x0, y0 (pixel centres at integers), n pixels
 * each way, texture coordinates 0..s across, depth z (eye space), shade
 * grey g. */
static void square(t3d_context *c, double x0, double y0, double n, double s,
		   double z, double g, bool textured)
{
	t3d_texture(c, textured ? T3D_SUMMED_AREA : -1);
	t3d_color3f(c, g, g, g);
	double px[4][2] = { { x0, y0 }, { x0, y0 + n }, { x0 + n, y0 + n },
			    { x0 + n, y0 } };
	double st[4][2] = { { 0, 0 }, { 0, s }, { s, s }, { s, 0 } };
	t3d_begin(c, T3D_QUADS);
	for (int i = 0; i < 4; i++) {
		t3d_texcoord2f(c, st[i][0], st[i][1]);
		t3d_vertex3f(c, px[i][0] + 0.5, H - px[i][1] - 0.5, z);
	}
	t3d_end(c);
	t3d_texture(c, -1);
}

static void scene(t3d_context *c, void *arg)
{
	(void)arg;
	/* A: 256 texels over 64 pixels; B: 64 texels over 64 pixels, grey
	 * 0.5; C: untextured red, nearer, over A's right part */
	square(c, 39.5, 39.5, 64, 1, -2, 1, true);
	square(c, 159.5, 39.5, 64, 0.25, -2, 0.5, true);
	t3d_color3f(c, 1, 0, 0);
	t3d_begin(c, T3D_QUADS);
	double q[4][2] = { { 90, 30 }, { 90, 120 }, { 130, 120 }, { 130, 30 } };
	for (int i = 0; i < 4; i++)
		t3d_vertex3f(c, q[i][0] + 0.5, H - q[i][1] - 0.5, -1);
	t3d_end(c);
}

/* The box mean of channel k (0 b, 1 g, 2 r) over [u0, u0 + wu) x [v0,
 * v0 + wv), rounded as the library rounds (+ n / 2), straight from the
 * image. */
static int box_mean(int u0, int v0, int wu, int wv, int k)
{
	long s = 0, n = (long)wu * wv;
	for (int v = v0; v < v0 + wv; v++)
		for (int u = u0; u < u0 + wu; u++)
			s += texel(u, v) >> (8 * k) & 255;
	return (int)((s + n / 2) / n);
}

static int mul(int s, int d)
{
	return (s * d + 127) / 255;
}

/* Window pixel (x, y) of square A or B (its edge half a pixel before
 * x0, y0) against the filter: its centre at texel coordinate
 * scale (x - x0 + 1/2), so the board's u is scale (x - x0) + scale / 2
 * (the division may land one texel lower), the box scale wide. */
static bool pixel_ok(uint32_t p, int x, int y, int x0, int y0, int scale,
		     int shade, char *why, size_t len)
{
	int u = scale * (x - x0) + scale / 2, v = scale * (y - y0) + scale / 2;
	for (int du = 0; du >= -1; du--)
		for (int dv = 0; dv >= -1; dv--) {
			int uu = u + du, vv = v + dv, ok = 1;
			for (int k = 0; k < 3 && ok; k++) {
				int want = mul(box_mean(uu - scale / 2,
							vv - scale / 2, scale,
							scale, k), shade);
				ok = abs(chan(p, 2 - k) - want) <= 1;
			}
			if (ok)
				return true;
		}
	snprintf(why, len, "pixel %d,%d is %06x; at u, v = %d, %d the filter "
		 "gives %02x%02x%02x", x, y, p & 0xffffff, u, v,
		 mul(box_mean(u - scale / 2, v - scale / 2, scale, scale, 2), shade),
		 mul(box_mean(u - scale / 2, v - scale / 2, scale, scale, 1), shade),
		 mul(box_mean(u - scale / 2, v - scale / 2, scale, scale, 0), shade));
	return false;
}

static void check_square(const char *what, int x0, int x1, int scale,
			 int shade)
{
	int n = 0, bad = 0, grey = 0;
	char first[200] = "";
	for (int y = 42; y < 102; y += 3)
		for (int x = x0 + 2; x < x1; x += 3) {
			uint32_t p = pix[y * W + x];
			char why[200];
			bool ok = pixel_ok(p, x, y, x0, 40, scale, shade, why,
					   sizeof(why));
			if (!ok && !bad)
				snprintf(first, sizeof(first), "%s", why);
			bad += !ok;
			grey += abs(chan(p, 0) - mul(128, shade)) <= 2;
			n++;
		}
	result(n > 200 && bad == 0, "%s: %d samples equal the box filter of "
	       "the texels under them times the shade %d (%d wrong%s%s; %d "
	       "with red at the checker's mean)", what, n, shade, bad,
	       bad ? ": " : "", first, grey);
	if (scale == 4)
		result(grey == n, "%s: the one-texel checker filtered to grey "
		       "everywhere (%d of %d)", what, grey, n);
	else
		result(grey == 0, "%s: one texel a pixel keeps the checker (%d "
		       "of %d grey)", what, grey, n);
}

int main(int argc, char **argv)
{
	Display *dpy = open_display_arg(argc, argv);
	if (!dpy)
		return 1;
	t3d_conn *conn = t3d_open(dpy);
	Window w;
	t3d_context *c = t3d_conn_error(conn) ? NULL :
		window_context(dpy, conn, &w, 60, 420, "summed-area",
			       T3D_BUFFER_Z | T3D_BUFFER_BUILDUP |
			       T3D_BUFFER_TABLE);
	if (!c) {
		result(false, "TITAN-3D: %s", t3d_conn_error(conn));
		printf("%d passed, %d failed\n", passed, failed);
		return 1;
	}
	uint32_t *img = malloc(TEX * TEX * sizeof(uint32_t));
	for (int v = 0; v < TEX; v++)
		for (int u = 0; u < TEX; u++)
			img[v * TEX + u] = texel(u, v);
	ortho_setup(c);
	t3d_depth_test(c, true);
	t3d_clear(c, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0.2, 0.4, 0.6, 1);
	int rc = t3d_summed_area_image(c, TEX, TEX, img);
	if (rc == T3D_OK)
		rc = t3d_summed_area_scene(c, scene, NULL);
	if (rc == T3D_OK)
		rc = t3d_read_pixels(c, T3D_READ_COLOR, 0, 0, W, H, pix);
	result(rc == T3D_OK, "a summed-area scene drawn and read back (%s)",
	       t3d_error_message(c));
	if (rc == T3D_OK) {
		check_square("4 texels a pixel", 40, 88, 4, 255);
		check_square("1 texel a pixel, shade 0.5", 160, 222, 1, 128);
		uint32_t red = pix[70 * W + 110] & 0xffffff;
		uint32_t bg = pix[150 * W + 20] & 0xffffff;
		uint32_t want_bg = BG_R << 16 | BG_G << 8 | BG_B;
		result(red == 0xff0000 && bg == want_bg, "the nearer untextured "
		       "square keeps its red (%06x) and the background its "
		       "colour (%06x, want %06x)", red, bg, want_bg);
	}
	/* errors: no image, no depth test; the context goes on */
	t3d_context *c2 = t3d_context_create(conn, w, T3D_BUFFER_Z |
					     T3D_BUFFER_BUILDUP |
					     T3D_BUFFER_TABLE);
	int e1 = c2 ? t3d_summed_area_scene(c2, scene, NULL) : T3D_OK;
	char m1[256];
	snprintf(m1, sizeof(m1), "%s", c2 ? t3d_error_message(c2) : "");
	t3d_clear_error(c);
	t3d_depth_test(c, false);
	int e2 = t3d_summed_area_scene(c, scene, NULL);
	t3d_clear_error(c);
	int e3 = t3d_summed_area_image(c, 5000, 10, img);
	t3d_clear_error(c);
	t3d_depth_test(c, true);
	rc = t3d_summed_area_scene(c, scene, NULL);
	result(e1 == T3D_ESTATE && strstr(m1, "no summed-area image") &&
	       e2 == T3D_ESTATE && e3 == T3D_EARG && rc == T3D_OK,
	       "no image, the depth test off and a 5000-texel image are "
	       "refused, then the scene draws again (%s)", m1);
	free(img);
	t3d_context_destroy(c2);
	t3d_context_destroy(c);
	XDestroyWindow(dpy, w);
	t3d_close(conn);
	XCloseDisplay(dpy);
	printf("%d passed, %d failed\n", passed, failed);
	return failed != 0;
}

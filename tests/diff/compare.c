/*
 * compare: reads the compared area of the root back from a server
 * (GetImage, ZPixmap, all planes), compares two such images pixel for pixel
 * and saves a mismatch as PNGs: image a, image b, and a diff image (differing
 * pixels red, equal ones a dimmed grey of image a).
 * No paper section: test plumbing. Reading the root, not the windows, makes
 * every pixel defined (the root is never obscured) and includes borders,
 * backgrounds and children.
 */
#include <stdlib.h>
#include <string.h>

#include "xdiff.h"

/* The pixmap and the bitmap (bits as 0 and the depth's all-ones), side by
 * side in the rows below the compared area: pixmap drawing (fb on both
 * servers, and IOP DMA when copied from windows) is compared too. */
static bool capture_pixmaps(xd_target *t, xd_image *img)
{
	static const int d[2] = { XD_PIX24, XD_BITMAP }, x0[2] = { 0, XD_PIX24_W + 10 };
	static const int w[2] = { XD_PIX24_W, XD_BITMAP_W }, h[2] = { XD_PIX24_H, XD_BITMAP_H };
	if (!t->draw[XD_PIX24]) /* no scene (the root background check) */
		return true;
	for (int k = 0; k < 2; k++) {
		XImage *im = XGetImage(t->dpy, t->draw[d[k]], 0, 0, (unsigned)w[k], (unsigned)h[k], AllPlanes, ZPixmap);
		if (!im) {
			fprintf(stderr, "xdiff: GetImage of %s on display %s failed\n", xd_draw_name(d[k]),
				t->display_name);
			return false;
		}
		for (int y = 0; y < h[k]; y++)
			for (int x = 0; x < w[k]; x++) {
				uint32_t v = (uint32_t)XGetPixel(im, x, y) & (uint32_t)t->pixmask;
				img->px[(size_t)(XD_AREA_H + y) * XD_AREA_W + x0[k] + x] = k && v ? (uint32_t)t->pixmask : v;
			}
		XDestroyImage(im);
	}
	return true;
}

bool xd_capture(xd_target *t, xd_image *img)
{
	XImage *im = XGetImage(t->dpy, t->top, 0, 0, XD_AREA_W, XD_AREA_H, AllPlanes, ZPixmap);
	if (!im) {
		fprintf(stderr, "xdiff: GetImage of the %s on display %s failed\n", t->top == t->root ? "root" : "frame",
			t->display_name);
		return false;
	}
	img->w = XD_AREA_W, img->h = XD_CAPTURE_H;
	img->px = calloc((size_t)XD_AREA_W * XD_CAPTURE_H, sizeof(uint32_t));
	if (!img->px) {
		XDestroyImage(im);
		return false;
	}
	bool direct = im->bits_per_pixel == 32 && im->byte_order == LSBFirst;
	for (int y = 0; y < XD_AREA_H; y++) {
		uint32_t *out = img->px + (size_t)y * XD_AREA_W;
		if (direct) {
			memcpy(out, im->data + (size_t)y * im->bytes_per_line, sizeof(uint32_t) * XD_AREA_W);
			for (int x = 0; x < XD_AREA_W; x++)
				out[x] &= 0xffffff;
		} else {
			for (int x = 0; x < XD_AREA_W; x++)
				out[x] = (uint32_t)XGetPixel(im, x, y) & 0xffffff;
		}
	}
	XDestroyImage(im);
	return capture_pixmaps(t, img);
}

void xd_image_free(xd_image *img)
{
	free(img->px);
	img->px = NULL;
}

long xd_compare(const xd_image *a, const xd_image *b, xd_diffstat *st)
{
	memset(st, 0, sizeof *st);
	st->fx = st->fy = -1;
	size_t n = (size_t)a->w * a->h;
	if (memcmp(a->px, b->px, n * sizeof *a->px) == 0)
		return 0;
	for (size_t i = 0; i < n; i++)
		if (a->px[i] != b->px[i]) {
			if (st->ndiff++ == 0) {
				st->fx = (int)(i % a->w), st->fy = (int)(i / a->w);
				st->va = a->px[i], st->vb = b->px[i];
			}
		}
	return st->ndiff;
}

/* What a PNG shows of a pixel: the colour, or in the 8-bit category the
 * value spread over 3-3-2 bits of red, green and blue (so that values a
 * few apart look apart; the colormap is not what is compared). */
static uint32_t shown(uint32_t v)
{
	if (xd_depth != 8)
		return v;
	return (v & 0xe0) << 16 | (v & 0x1c) << 11 | (v & 0x03) << 6;
}

bool xd_save_png(const char *path, const xd_image *img)
{
	size_t n = (size_t)img->w * img->h;
	uint32_t *c = malloc(n * sizeof *c);
	if (!c)
		return false;
	for (size_t i = 0; i < n; i++)
		c[i] = shown(img->px[i]);
	bool ok = xd_write_png(path, img->w, img->h, c);
	free(c);
	return ok;
}

bool xd_save_pngs(const char *dir, const char *stem, const xd_image *a, const xd_image *b)
{
	char path[4096];
	size_t n = (size_t)a->w * a->h;
	uint32_t *d = malloc(n * sizeof *d);
	if (!d)
		return false;
	for (size_t i = 0; i < n; i++) {
		if (a->px[i] != b->px[i]) {
			d[i] = 0xff0000;
		} else {
			uint32_t p = shown(a->px[i]);
			uint32_t grey = (((p >> 16) & 0xff) + ((p >> 8) & 0xff) + (p & 0xff)) / 9 + 20;
			d[i] = grey << 16 | grey << 8 | grey;
		}
	}
	bool ok = true;
	snprintf(path, sizeof path, "%s/%s-a.png", dir, stem);
	ok = ok && xd_save_png(path, a);
	snprintf(path, sizeof path, "%s/%s-b.png", dir, stem);
	ok = ok && xd_save_png(path, b);
	snprintf(path, sizeof path, "%s/%s-diff.png", dir, stem);
	ok = ok && xd_write_png(path, a->w, a->h, d);
	free(d);
	return ok;
}

/*
 * titanshot: saves the monitor image of a running Xtitan as a PNG: the
 * display buffer scanned through the three RAMDACs (§3), which is what a
 * user of the machine saw, rather than the window contents GetImage
 * returns. It first waits for two video refreshes, so that everything the
 * server had drawn before it was asked has reached the display buffer
 * through the post-rendering area copy (§5).
 *
 *   titanshot [-display name] [-screen n] [-nowait] out.png
 */
#include <errno.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <X11/Xlib.h>

#include "titan3d_client.h"

static void
usage(FILE *f)
{
	fprintf(f, "usage: titanshot [-display name] [-screen n] [-nowait] "
		"out.png\n  saves the monitor image of a running Xtitan as "
		"PNG\n");
}

static void
sleep_ms(long ms)
{
	struct timespec t = { ms / 1000, (ms % 1000) * 1000000L };

	nanosleep(&t, NULL);
}

/* Waits until the board has raised two more refresh events. */
static void
wait_for_refresh(Display *dpy, int major, int screen)
{
	titan3d_stats s;
	uint64_t start;

	XSync(dpy, False);
	if (!titan3d_get_stats(dpy, major, screen, &s))
		return;
	start = s.scalar[TITAN3D_STAT_REFRESH_EVENTS];
	titan3d_stats_free(&s);
	for (int tries = 0; tries < 400; tries++) {
		uint64_t now;

		sleep_ms(5);
		if (!titan3d_get_stats(dpy, major, screen, &s))
			return;
		now = s.scalar[TITAN3D_STAT_REFRESH_EVENTS];
		titan3d_stats_free(&s);
		if (now >= start + 2)
			return;
	}
	fprintf(stderr, "titanshot: no video refresh in 2 s; saving the "
		"display buffer as it is\n");
}

static bool
write_png(const char *path, const uint32_t *pixels, int width, int height)
{
	FILE *f = fopen(path, "wb");
	png_structp png;
	png_infop info;
	png_bytep row;

	if (!f) {
		fprintf(stderr, "titanshot: cannot create %s: %s\n", path,
			strerror(errno));
		return false;
	}
	png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
	info = png ? png_create_info_struct(png) : NULL;
	row = malloc((size_t)width * 3);
	if (!png || !info || !row || setjmp(png_jmpbuf(png))) {
		fprintf(stderr, "titanshot: cannot write PNG %s\n", path);
		png_destroy_write_struct(&png, &info);
		free(row);
		fclose(f);
		return false;
	}
	png_init_io(png, f);
	png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB,
		     PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
		     PNG_FILTER_TYPE_DEFAULT);
	png_write_info(png, info);
	for (int y = 0; y < height; y++) {
		const uint32_t *p = pixels + (size_t)y * width;

		for (int x = 0; x < width; x++) {
			row[3 * x] = p[x] >> 16;
			row[3 * x + 1] = p[x] >> 8;
			row[3 * x + 2] = p[x];
		}
		png_write_row(png, row);
	}
	png_write_end(png, NULL);
	png_destroy_write_struct(&png, &info);
	free(row);
	if (fclose(f) != 0) {
		fprintf(stderr, "titanshot: error closing %s: %s\n", path,
			strerror(errno));
		return false;
	}
	return true;
}

int
main(int argc, char **argv)
{
	const char *display = NULL, *out = NULL;
	int screen = -1, major, vmaj, vmin, width, height;
	bool wait = true;
	uint32_t *pixels;
	Display *dpy;

	for (int i = 1; i < argc; i++) {
		int common = titan3d_common_arg("titanshot", argc, argv, &i,
						&display, &screen);

		if (common < 0)
			return 2;
		if (common > 0)
			continue;
		if (strcmp(argv[i], "-nowait") == 0) {
			wait = false;
		} else if (strcmp(argv[i], "-h") == 0 ||
			   strcmp(argv[i], "-help") == 0) {
			usage(stdout);
			return 0;
		} else if (argv[i][0] != '-' && !out) {
			out = argv[i];
		} else {
			fprintf(stderr, "titanshot: unexpected argument '%s'\n",
				argv[i]);
			usage(stderr);
			return 2;
		}
	}
	if (!out) {
		usage(stderr);
		return 2;
	}
	dpy = titan3d_connect("titanshot", display, &screen, &major, &vmaj,
			      &vmin);
	if (!dpy)
		return 1;
	if (wait)
		wait_for_refresh(dpy, major, screen);

	width = DisplayWidth(dpy, screen);
	height = DisplayHeight(dpy, screen);
	/* the monitor's size from its first row: the screen's, or twice its
	 * width with both eyes of the stereo mode side by side */
	pixels = malloc((size_t)width * 2 * sizeof(*pixels));
	if (pixels && !titan3d_get_monitor_rows(dpy, major, screen, 0, 1,
						 pixels, (size_t)width * 2,
						 &width, &height))
		return 1;
	free(pixels);
	pixels = malloc((size_t)width * height * sizeof(*pixels));
	if (!pixels) {
		fprintf(stderr, "titanshot: out of memory for %dx%d\n", width,
			height);
		return 1;
	}
	for (int y = 0; y < height; y += TITAN3D_MAX_IMAGE_ROWS) {
		int n = height - y < TITAN3D_MAX_IMAGE_ROWS
			? height - y : TITAN3D_MAX_IMAGE_ROWS;
		int w, h;
		size_t room = (size_t)(height - y) * width;

		if (!titan3d_get_monitor_rows(dpy, major, screen, y, n,
					      pixels + (size_t)y * width, room,
					      &w, &h))
			return 1;
		if (w != width || h != height) {
			fprintf(stderr, "titanshot: monitor is %dx%d, screen "
				"%dx%d\n", w, h, width, height);
			return 1;
		}
	}
	XCloseDisplay(dpy);
	if (!write_png(out, pixels, width, height))
		return 1;
	free(pixels);
	return 0;
}

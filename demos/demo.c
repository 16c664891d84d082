/*
 * The demos' shared window, event loop and screenshot (demo.h). Not a
 * model of anything in the paper: the X client side of every demo.
 */
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <X11/Xutil.h>
#include <X11/keysym.h>

#include "demo.h"

static void usage(const char *name)
{
	fprintf(stderr, "usage: %s [-display NAME] [--frames N] "
		"[--screenshot FILE.png] [options]\n", name);
}

static bool parse(demo *d, int argc, char **argv)
{
	d->argv = calloc((size_t)argc + 1, sizeof(char *));
	if (!d->argv)
		return false;
	d->argv[d->argc++] = argv[0];
	for (int i = 1; i < argc; i++) {
		const char *a = argv[i];
		bool has = i + 1 < argc;
		if ((!strcmp(a, "-display") || !strcmp(a, "--display")) && has) {
			setenv("DISPLAY", argv[++i], 1);
		} else if (!strcmp(a, "--frames") && has) {
			char *end;
			d->frames = strtol(argv[++i], &end, 10);
			if (*end || d->frames < 1) {
				fprintf(stderr, "%s: bad frame count '%s'\n",
					d->name, argv[i]);
				return false;
			}
		} else if (!strcmp(a, "--screenshot") && has) {
			d->shot = argv[++i];
		} else if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
			return false;
		} else {
			d->argv[d->argc++] = argv[i];
		}
	}
	return true;
}

bool demo_open(demo *d, const char *name, int argc, char **argv, int w,
	       int h, unsigned buffers)
{
	memset(d, 0, sizeof(*d));
	d->name = name;
	d->w = w;
	d->h = h;
	if (!parse(d, argc, argv)) {
		usage(name);
		return false;
	}
	d->dpy = XOpenDisplay(NULL);
	if (!d->dpy) {
		fprintf(stderr, "%s: cannot open display '%s'\n", name,
			XDisplayName(NULL));
		return false;
	}
	XSetWindowAttributes a;
	a.background_pixel = 0;
	a.event_mask = StructureNotifyMask | ExposureMask | KeyPressMask;
	d->win = XCreateWindow(d->dpy, DefaultRootWindow(d->dpy), 0, 0,
			       (unsigned)w, (unsigned)h, 0, 24, InputOutput,
			       CopyFromParent, CWBackPixel | CWEventMask, &a);
	XStoreName(d->dpy, d->win, name);
	d->wm_delete = XInternAtom(d->dpy, "WM_DELETE_WINDOW", False);
	XSetWMProtocols(d->dpy, d->win, &d->wm_delete, 1);
	XMapWindow(d->dpy, d->win);
	XEvent ev;
	do
		XNextEvent(d->dpy, &ev);
	while (ev.type != MapNotify);
	d->conn = t3d_open(d->dpy);
	if (t3d_conn_error(d->conn)) {
		fprintf(stderr, "%s: %s\n", name, t3d_conn_error(d->conn));
		return false;
	}
	d->ctx = t3d_context_create(d->conn, d->win, buffers);
	if (!d->ctx) {
		fprintf(stderr, "%s: %s\n", name, t3d_conn_error(d->conn));
		return false;
	}
	return true;
}

bool demo_next(demo *d, long frame)
{
	while (XPending(d->dpy)) {
		XEvent ev;
		XNextEvent(d->dpy, &ev);
		if (ev.type == ClientMessage &&
		    (Atom)ev.xclient.data.l[0] == d->wm_delete)
			d->closed = true;
		else if (ev.type == KeyPress &&
			 XLookupKeysym(&ev.xkey, 0) == XK_q)
			d->closed = true;
		else if (ev.type == ConfigureNotify &&
			 (ev.xconfigure.width != d->w ||
			  ev.xconfigure.height != d->h)) {
			int w = ev.xconfigure.width, h = ev.xconfigure.height;
			if (t3d_window_size(d->ctx, w, h) == T3D_OK &&
			    t3d_viewport(d->ctx, 0, 0, w, h) == T3D_OK) {
				d->w = w;
				d->h = h;
			}
		} else if (ev.type == DestroyNotify) {
			d->closed = true;
		}
	}
	return !d->closed && (d->frames == 0 || frame < d->frames);
}

bool demo_write_png(const char *file, const uint32_t *px, int w, int h)
{
	FILE *f = fopen(file, "wb");
	if (!f)
		return false;
	png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL,
						  NULL, NULL);
	png_infop info = png ? png_create_info_struct(png) : NULL;
	unsigned char *row = malloc((size_t)w * 3);
	bool ok = png && info && row;
	if (ok && setjmp(png_jmpbuf(png)))
		ok = false;
	else if (ok) {
		png_init_io(png, f);
		png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, 8,
			     PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
			     PNG_COMPRESSION_TYPE_DEFAULT,
			     PNG_FILTER_TYPE_DEFAULT);
		png_write_info(png, info);
		for (int y = 0; y < h; y++) {
			for (int x = 0; x < w; x++) {
				uint32_t p = px[(size_t)y * w + x];
				row[3 * x] = (unsigned char)(p >> 16);
				row[3 * x + 1] = (unsigned char)(p >> 8);
				row[3 * x + 2] = (unsigned char)p;
			}
			png_write_row(png, row);
		}
		png_write_end(png, NULL);
	}
	png_destroy_write_struct(png ? &png : NULL, info ? &info : NULL);
	free(row);
	return fclose(f) == 0 && ok;
}

int demo_close(demo *d)
{
	int status = 0;

	if (d->ctx && t3d_finish(d->ctx) != T3D_OK) {
		fprintf(stderr, "%s: %s\n", d->name, t3d_error_message(d->ctx));
		status = 1;
	}
	if (d->ctx && d->shot && status == 0) {
		uint32_t *px = malloc((size_t)d->w * d->h * sizeof(uint32_t));
		if (!px || t3d_read_pixels(d->ctx, T3D_READ_COLOR, 0, 0, d->w,
					   d->h, px) != T3D_OK) {
			fprintf(stderr, "%s: read-back failed: %s\n", d->name,
				t3d_error_message(d->ctx));
			status = 1;
		} else if (!demo_write_png(d->shot, px, d->w, d->h)) {
			fprintf(stderr, "%s: cannot write %s\n", d->name, d->shot);
			status = 1;
		}
		free(px);
	}
	t3d_close(d->conn);
	if (d->dpy)
		XCloseDisplay(d->dpy);
	free(d->argv);
	return status;
}

/*
 * A small cairo client on cairo's xlib surface (RENDER underneath):
 * rectangles with alpha, anti-aliased paths (trapezoids), gradients left
 * out (they are pixman's on every server), text through cairo's glyph
 * path, an image painted with alpha and a clip. It draws one frame,
 * syncs, prints "drawn" and waits to be killed, so the caller can take
 * its screenshot.
 *
 *   cairo_client [-display name]
 */
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include <cairo-xlib.h>
#include <cairo.h>
#include <X11/Xlib.h>

static void draw(cairo_t *cr)
{
	cairo_set_source_rgb(cr, 0.95, 0.95, 0.9);
	cairo_paint(cr);
	for (int i = 0; i < 6; i++) { /* translucent rectangles */
		cairo_set_source_rgba(cr, 0.2 * i, 0.3, 1.0 - 0.15 * i, 0.5);
		cairo_rectangle(cr, 10 + 30 * i, 10 + 12 * i, 90, 60);
		cairo_fill(cr);
	}
	cairo_set_line_width(cr, 3.5); /* anti-aliased paths */
	cairo_set_source_rgba(cr, 0.8, 0.1, 0.1, 0.8);
	cairo_arc(cr, 300, 90, 55, 0, 6.283);
	cairo_stroke(cr);
	cairo_move_to(cr, 230, 200);
	cairo_curve_to(cr, 260, 120, 330, 260, 380, 170);
	cairo_line_to(cr, 350, 240);
	cairo_close_path(cr);
	cairo_set_source_rgba(cr, 0.1, 0.6, 0.2, 0.6);
	cairo_fill(cr);
	cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
			       CAIRO_FONT_WEIGHT_NORMAL);
	for (int k = 0; k < 3; k++) { /* text of three sizes */
		cairo_set_font_size(cr, 11 + 7 * k);
		cairo_set_source_rgba(cr, 0.1, 0.1, 0.3, 1.0 - 0.25 * k);
		cairo_move_to(cr, 12, 190 + 30 * k);
		cairo_show_text(cr, "Stardent 3000: RENDER on the board");
	}
	cairo_surface_t *img = cairo_image_surface_create(CAIRO_FORMAT_ARGB32,
							  40, 40);
	cairo_t *ic = cairo_create(img);
	cairo_set_source_rgba(ic, 1, 0.5, 0, 0.7);
	cairo_arc(ic, 20, 20, 18, 0, 6.283);
	cairo_fill(ic);
	cairo_destroy(ic);
	cairo_save(cr); /* an image with alpha under a clip */
	cairo_rectangle(cr, 390, 20, 60, 200);
	cairo_clip(cr);
	for (int k = 0; k < 4; k++) {
		cairo_set_source_surface(cr, img, 380 + 10 * k, 20 + 45 * k);
		cairo_paint_with_alpha(cr, 0.4 + 0.15 * k);
	}
	cairo_restore(cr);
	cairo_surface_destroy(img);
}

int main(int argc, char **argv)
{
	const char *name = NULL;
	for (int i = 1; i < argc; i++)
		if (!strcmp(argv[i], "-display") && i + 1 < argc)
			name = argv[++i];
	Display *dpy = XOpenDisplay(name);
	if (!dpy) {
		fprintf(stderr, "cairo_client: cannot open display %s\n",
			name ? name : "(default)");
		return 2;
	}
	int scr = DefaultScreen(dpy), w = 470, h = 300;
	Window win = XCreateSimpleWindow(dpy, RootWindow(dpy, scr), 40, 420,
					 (unsigned)w, (unsigned)h, 0, 0,
					 WhitePixel(dpy, scr));
	XSelectInput(dpy, win, ExposureMask);
	XMapWindow(dpy, win);
	for (XEvent ev;;) {
		XNextEvent(dpy, &ev);
		if (ev.type == Expose)
			break;
	}
	cairo_surface_t *s = cairo_xlib_surface_create(
		dpy, win, DefaultVisual(dpy, scr), w, h);
	cairo_t *cr = cairo_create(s);
	draw(cr);
	cairo_destroy(cr);
	cairo_surface_flush(s);
	XSync(dpy, False);
	printf("drawn\n");
	fflush(stdout);
	pause();
	cairo_surface_destroy(s);
	XCloseDisplay(dpy);
	return 0;
}

/*
 * What every demo shares: the command line (-display NAME, --frames N,
 * --screenshot FILE), a window with a TITAN-3D context, the event loop
 * that animates until the window is closed, and the PNG of the window's
 * pixels (read back through ReadPixels) that tests look at.
 */
#ifndef DEMO_H
#define DEMO_H

#include <stdbool.h>

#include <X11/Xlib.h>

#include "titan3d.h"

typedef struct demo {
	const char *name;
	Display *dpy;
	Window win;
	int w, h;
	t3d_conn *conn;
	t3d_context *ctx;
	long frames;       /* --frames N: stop after N (0: until closed) */
	const char *shot;  /* --screenshot FILE */
	Atom wm_delete;
	bool closed;
	int argc;          /* what is left after the common options */
	char **argv;
} demo;

/* Parses the common options (the rest stay in d->argc/argv), opens the
 * display, maps a w x h window and creates a context with the buffers.
 * Prints why and returns false when it cannot. */
bool demo_open(demo *d, const char *name, int argc, char **argv, int w,
	       int h, unsigned buffers);
/* Handles pending events; false once the window was closed or frame
 * reached --frames. */
bool demo_next(demo *d, long frame);
/* Finishes the context, checks its error, writes the screenshot if asked
 * for and closes everything; the exit status. */
int demo_close(demo *d);
/* Writes w x h pixels 0x..RRGGBB as an RGB PNG. */
bool demo_write_png(const char *file, const uint32_t *px, int w, int h);

#endif

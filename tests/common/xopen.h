/*
 * XOpenDisplay with retries, for the test clients: a server that resets
 * when its last client leaves (as Xvfb and Xtitan do without -noreset)
 * refuses connections for a moment while it resets, so a client started
 * right after another one closed may find the door shut. Tries for up to
 * about five seconds before giving up.
 */
#ifndef TESTS_XOPEN_H
#define TESTS_XOPEN_H

#include <X11/Xlib.h>
#include <time.h>

static Display *
xopen_retry(const char *name)
{
	for (int i = 0; i < 100; i++) {
		Display *dpy = XOpenDisplay(name);
		struct timespec ts = { 0, 50 * 1000000L };

		if (dpy)
			return dpy;
		nanosleep(&ts, NULL);
	}
	return NULL;
}

#endif

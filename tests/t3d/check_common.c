/*
 * What both libtitan3d checks share (check_common.h).
 */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "check_common.h"

int passed, failed;
uint32_t pix[W * H];

void result(bool ok, const char *fmt, ...)
{
	va_list ap;

	printf("%s ", ok ? "PASS" : "FAIL");
	va_start(ap, fmt);
	vprintf(fmt, ap);
	va_end(ap);
	printf("\n");
	if (ok)
		passed++;
	else
		failed++;
}

Window make_window_sized(Display *dpy, int x, int y, int w, int h)
{
	XSetWindowAttributes a;
	a.background_pixel = 0x203040;
	a.event_mask = StructureNotifyMask;
	Window win = XCreateWindow(dpy, DefaultRootWindow(dpy), x, y,
				   (unsigned)w, (unsigned)h, 0, 24, InputOutput,
				   CopyFromParent, CWBackPixel | CWEventMask, &a);
	XMapWindow(dpy, win);
	XEvent ev;
	do
		XNextEvent(dpy, &ev);
	while (ev.type != MapNotify);
	XSync(dpy, False);
	return win;
}

Window make_window(Display *dpy, int x, int y)
{
	return make_window_sized(dpy, x, y, W, H);
}

t3d_context *window_context(Display *dpy, t3d_conn *conn, Window *w, int x,
			    int y, const char *what, unsigned buffers)
{
	*w = make_window(dpy, x, y);
	t3d_context *c = t3d_context_create(conn, *w, buffers);
	if (!c)
		result(false, "%s context: %s", what, t3d_conn_error(conn));
	return c;
}

int chan(uint32_t p, int k)
{
	return (int)(p >> (16 - 8 * k)) & 255;
}

void ortho_depth(t3d_context *c, double far)
{
	t3d_matrix_mode(c, T3D_PROJECTION);
	t3d_load_identity(c);
	t3d_ortho(c, 0, W, 0, H, 0, far);
	t3d_matrix_mode(c, T3D_MODELVIEW);
	t3d_load_identity(c);
}

void ortho_setup(t3d_context *c)
{
	ortho_depth(c, 10);
}

Display *open_display_arg(int argc, char **argv)
{
	const char *name = NULL;
	for (int i = 1; i + 1 < argc; i++)
		if (!strcmp(argv[i], "-display"))
			name = argv[i + 1];
	Display *dpy = XOpenDisplay(name);
	if (!dpy)
		printf("FAIL cannot open display %s\n0 passed, 1 failed\n",
		       XDisplayName(name));
	return dpy;
}

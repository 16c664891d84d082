/* widedash: draws the one wide dashed PolyLine that made xorg-server
 * 21.1.7's miWideDash (mi/miwideline.c) write past a heap block and abort
 * ("double free or corruption"), then asks the server for the window's
 * pixels. No paper section: this guards the X server's mi layer, which the
 * DDX uses for wide lines (xorg-server.diff carries the fix).
 *
 * Usage: widedash [display]. Exit 0 if the server answers after the line
 * and the line left foreground pixels; 1 otherwise (message on stderr). */
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdio.h>
#include <stdlib.h>

static int io_error(Display *dpy)
{
    (void)dpy;
    fprintf(stderr, "widedash: lost the connection to the X server after the PolyLine "
                    "(the server probably crashed)\n");
    exit(1);
}

static int x_errors;

static int x_error(Display *dpy, XErrorEvent *ev)
{
    char text[128];
    XGetErrorText(dpy, ev->error_code, text, sizeof text);
    fprintf(stderr, "widedash: X error %s (request %d) for a valid request\n", text,
            ev->request_code);
    x_errors++;
    return 0;
}

int main(int argc, char **argv)
{
    const char *name = argc > 1 ? argv[1] : NULL;
    Display *dpy = XOpenDisplay(name);
    if (!dpy) {
        fprintf(stderr, "widedash: cannot open display %s\n", XDisplayName(name));
        return 1;
    }
    XSetIOErrorHandler(io_error);
    XSetErrorHandler(x_error);

    int scr = DefaultScreen(dpy);
    unsigned long white = WhitePixel(dpy, scr), black = BlackPixel(dpy, scr);
    Window win = XCreateSimpleWindow(dpy, RootWindow(dpy, scr), 0, 0, 300, 300, 0,
                                     black, black);
    XSelectInput(dpy, win, ExposureMask);
    XMapWindow(dpy, win);
    XEvent ev;
    do
        XNextEvent(dpy, &ev);
    while (ev.type != Expose);

    /* The failing request, exactly as found by tests/diff seed 305. */
    GC gc = XCreateGC(dpy, win, 0, NULL);
    XSetForeground(dpy, gc, white);
    XSetFunction(dpy, gc, GXcopy);
    XSetLineAttributes(dpy, gc, 16, LineOnOffDash, CapProjecting, JoinMiter);
    static const char dashes[] = {2, 7, 10, 5};
    XSetDashes(dpy, gc, 24, dashes, (int)sizeof dashes);
    XPoint pts[] = {{-11, 55}, {51, -18}, {37, 38}, {117, 13}, {8, -12},
                    {64, 132}, {40, 35}, {77, 35}, {25, 20}, {-11, 55}};
    XDrawLines(dpy, win, gc, pts, (int)(sizeof pts / sizeof pts[0]), CoordModeOrigin);
    XSync(dpy, False);

    /* A round trip that needs the server alive, and proof the line was drawn. */
    XImage *img = XGetImage(dpy, win, 0, 0, 300, 300, AllPlanes, ZPixmap);
    if (!img) {
        fprintf(stderr, "widedash: XGetImage of the 300x300 window failed\n");
        return 1;
    }
    long lit = 0;
    for (int y = 0; y < 300; y++)
        for (int x = 0; x < 300; x++)
            lit += XGetPixel(img, x, y) == white;
    XDestroyImage(img);
    XFreeGC(dpy, gc);
    XDestroyWindow(dpy, win);
    XSync(dpy, False);
    XCloseDisplay(dpy);

    if (lit == 0) {
        fprintf(stderr, "widedash: the server answered but drew no foreground pixel\n");
        return 1;
    }
    if (x_errors)
        return 1;
    printf("widedash: server alive, %ld foreground pixels\n", lit);
    return 0;
}

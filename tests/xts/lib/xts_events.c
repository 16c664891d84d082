/* xts_events.c: waiting for events with a time-out, and gathering the
 * rectangles of an Expose or GraphicsExpose series (ended by count == 0)
 * into a region, so an assertion can compare what the server reported
 * with the region the protocol says it must report.
 */
#include "xts.h"

#include <poll.h>
#include <time.h>

static long now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1000L + ts.tv_nsec / 1000000L;
}

typedef struct {
    Window w;
    int type;
} match_arg;

static Bool match(Display *dpy, XEvent *ev, XPointer arg)
{
    (void)dpy;
    const match_arg *m = (const match_arg *)arg;
    if (ev->xany.window != m->w)
        return False;
    if (ev->type == m->type)
        return True;
    /* NoExpose ends a GraphicsExpose wait too. */
    return m->type == GraphicsExpose && ev->type == NoExpose;
}

bool xts_wait_event(xts_ctx *t, Window w, int type, XEvent *ev, int ms)
{
    long end = now_ms() + ms;
    match_arg m = {w, type};
    XFlush(t->dpy);
    for (;;) {
        if (XCheckIfEvent(t->dpy, ev, match, (XPointer)&m))
            return true;
        long left = end - now_ms();
        if (left <= 0)
            return false;
        struct pollfd p = {.fd = ConnectionNumber(t->dpy), .events = POLLIN};
        poll(&p, 1, (int)left);
        XEventsQueued(t->dpy, QueuedAfterReading);
    }
}

int xts_collect_exposures(xts_ctx *t, Drawable w, int type, Region r, int ms)
{
    int n = 0;
    XEvent ev;
    while (xts_wait_event(t, w, type, &ev, ms)) {
        if (ev.type == NoExpose)
            return -1;
        XRectangle rc;
        int count;
        if (ev.type == Expose) {
            rc.x = (short)ev.xexpose.x;
            rc.y = (short)ev.xexpose.y;
            rc.width = (unsigned short)ev.xexpose.width;
            rc.height = (unsigned short)ev.xexpose.height;
            count = ev.xexpose.count;
        } else {
            rc.x = (short)ev.xgraphicsexpose.x;
            rc.y = (short)ev.xgraphicsexpose.y;
            rc.width = (unsigned short)ev.xgraphicsexpose.width;
            rc.height = (unsigned short)ev.xgraphicsexpose.height;
            count = ev.xgraphicsexpose.count;
        }
        XUnionRectWithRegion(&rc, r, r);
        n++;
        if (count == 0)
            break;
    }
    return n;
}

void xts_drain(xts_ctx *t)
{
    XEvent ev;
    XSync(t->dpy, False);
    while (XPending(t->dpy))
        XNextEvent(t->dpy, &ev);
}

bool xts_region_is_rect(Region r, int x, int y, int w, int h)
{
    Region e = XCreateRegion();
    XRectangle rc = {(short)x, (short)y, (unsigned short)w, (unsigned short)h};
    XUnionRectWithRegion(&rc, e, e);
    bool eq = XEqualRegion(r, e);
    XDestroyRegion(e);
    return eq;
}

Region xts_queued_exposures(xts_ctx *t, Window w)
{
    Region r = XCreateRegion();
    XEvent ev;
    XSync(t->dpy, False);
    while (XCheckTypedWindowEvent(t->dpy, w, Expose, &ev)) {
        XRectangle rc = {(short)ev.xexpose.x, (short)ev.xexpose.y, (unsigned short)ev.xexpose.width,
                         (unsigned short)ev.xexpose.height};
        XUnionRectWithRegion(&rc, r, r);
    }
    return r;
}

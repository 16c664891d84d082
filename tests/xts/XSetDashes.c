/* XSetDashes: the dash list and offset (X11 protocol §SetDashes,
 * §CreateGC: dash lengths are exact for horizontal and vertical lines; an
 * odd-length list is the list concatenated with itself). */
#include "xts.h"

/* Expects a thin horizontal dashed line at row 10 from x 10 to x 10+n-1. */
static void expect_pattern(xts_ctx *t, const int *list, int len, int offset, int n, bool vertical)
{
    int period = 0;
    for (int i = 0; i < len; i++)
        period += list[i];
    if (len % 2)
        period *= 2;
    xts_img *e = vertical ? xts_img_new(1, n, 0) : xts_img_new(n, 1, 0);
    for (int i = 0; i < n; i++) {
        int ph = (i + offset) % period, k = 0;
        while (ph >= list[k % len])
            ph -= list[k++ % len];
        uint32_t v = (k % 2) ? XTS_WINBG : XTS_FG;
        xts_img_set(e, vertical ? 0 : i, vertical ? i : 0, v);
    }
    xts_expect_region(t, t->win, 10, 10, e, "dash pattern");
}

static void set_and_draw(xts_ctx *t, const int *list, int len, int offset, int n, bool vertical)
{
    char d[8];
    for (int i = 0; i < len; i++)
        d[i] = (char)list[i];
    XSetLineAttributes(t->dpy, t->gc, 0, LineOnOffDash, CapButt, JoinMiter);
    XSetDashes(t->dpy, t->gc, offset, d, len);
    if (vertical)
        XDrawLine(t->dpy, t->win, t->gc, 10, 10, 10, 10 + n - 1);
    else
        XDrawLine(t->dpy, t->win, t->gc, 10, 10, 10 + n - 1, 10);
    expect_pattern(t, list, len, offset, n, vertical);
}

static void two(xts_ctx *t) { static const int l[] = {2, 3}; set_and_draw(t, l, 2, 0, 40, false); }
static void offset(xts_ctx *t) { static const int l[] = {2, 3}; set_and_draw(t, l, 2, 3, 40, false); }
static void odd_one(xts_ctx *t) { static const int l[] = {3}; set_and_draw(t, l, 1, 0, 40, false); }
static void odd_three(xts_ctx *t) { static const int l[] = {1, 2, 3}; set_and_draw(t, l, 3, 0, 50, false); }
static void big_offset(xts_ctx *t) { static const int l[] = {4, 1}; set_and_draw(t, l, 2, 23, 40, false); }
static void vertical(xts_ctx *t) { static const int l[] = {5, 2}; set_and_draw(t, l, 2, 0, 60, true); }
static void four(xts_ctx *t) { static const int l[] = {1, 1, 6, 2}; set_and_draw(t, l, 4, 0, 60, false); }

static void defaults(xts_ctx *t)
{
    GC g = XCreateGC(t->dpy, t->win, 0, NULL);
    XSetForeground(t->dpy, g, XTS_FG);
    XSetLineAttributes(t->dpy, g, 0, LineOnOffDash, CapButt, JoinMiter);
    XDrawLine(t->dpy, t->win, g, 10, 10, 49, 10);
    static const int l[] = {4, 4};
    expect_pattern(t, l, 2, 0, 40, false);
}

static void zero_bad(xts_ctx *t)
{
    char d[2] = {3, 0};
    xts_expect_error_begin(t);
    XSetDashes(t->dpy, t->gc, 0, d, 2);
    int e = xts_expect_error_end(t);
    xts_check(t, e == BadValue, "a zero dash length gave error %d, want BadValue (%d)", e, BadValue);
}

static void wide_dashes(xts_ctx *t)
{
    XSetLineAttributes(t->dpy, t->gc, 4, LineOnOffDash, CapButt, JoinMiter);
    char d[2] = {6, 4};
    XSetDashes(t->dpy, t->gc, 0, d, 2);
    XDrawLine(t->dpy, t->win, t->gc, 10, 30, 50, 30);
    xts_img *e = xts_winimg();
    for (int x = 10; x < 50; x += 10)
        xts_img_rect(e, x, 28, 6, 4, XTS_FG);
    xts_expect_win(t, e, "wide OnOffDash line: each dash a butt-capped rectangle");
}

static const xts_assertion tests[] = {
    {1, "A dash list {2,3} on a thin horizontal line draws 2 pixels on, 3 off, repeating from the first point", two, 0},
    {2, "dash_offset 3 starts the pattern 3 pixels into the dash list", offset, 0},
    {3, "An odd-length dash list {3} is equivalent to {3,3}", odd_one, 0},
    {4, "An odd-length dash list {1,2,3} is equivalent to {1,2,3,1,2,3}", odd_three, 0},
    {5, "A dash_offset beyond the pattern length wraps modulo the pattern", big_offset, 0},
    {6, "Dash lengths on a thin vertical line are exact", vertical, 0},
    {7, "A four-element dash list {1,1,6,2} is followed exactly", four, 0},
    {8, "A new GC's dashes are {4} (4 on, 4 off) with offset 0", defaults, 0},
    {9, "A dash list containing a zero element gives BadValue", zero_bad, 0},
    {10, "Each dash of a wide OnOffDash line is drawn as a butt-capped line of the dash's length", wide_dashes, 0},
};

XTS_SCRIPT("XSetDashes", "gc", tests)

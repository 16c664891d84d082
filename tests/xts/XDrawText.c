/* XDrawText: PolyText8 with items (X11 protocol §PolyText8: each item's
 * delta moves the origin before its string; a font other than None
 * switches the GC font for that and later items). */
#include "xts.h"

static XFontStruct *font(xts_ctx *t)
{
    XFontStruct *f = xts_font(t, "fixed");
    XSetFont(t->dpy, t->gc, f->fid);
    return f;
}

static xts_img *snap(xts_ctx *t)
{
    xts_img *g = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    XClearWindow(t->dpy, t->win);
    return g;
}

static void one_item(xts_ctx *t)
{
    font(t);
    XDrawString(t->dpy, t->win, t->gc, 10, 30, "abcXYZ", 6);
    xts_img *a = snap(t);
    XTextItem it = {"abcXYZ", 6, 0, None};
    XDrawText(t->dpy, t->win, t->gc, 10, 30, &it, 1);
    xts_expect_win(t, a, "one item with delta 0");
}

static void delta(xts_ctx *t)
{
    XFontStruct *f = font(t);
    int d = t->param;
    XDrawString(t->dpy, t->win, t->gc, 10, 30, "ab", 2);
    XDrawString(t->dpy, t->win, t->gc, 10 + xts_text_width(f, "ab", 2) + d, 30, "cd", 2);
    xts_img *a = snap(t);
    XTextItem it[2] = {{"ab", 2, 0, None}, {"cd", 2, d, None}};
    XDrawText(t->dpy, t->win, t->gc, 10, 30, it, 2);
    xts_expect_win(t, a, "second item moved by delta");
}

static void first_delta(xts_ctx *t)
{
    font(t);
    XDrawString(t->dpy, t->win, t->gc, 17, 30, "x", 1);
    xts_img *a = snap(t);
    XTextItem it = {"x", 1, 7, None};
    XDrawText(t->dpy, t->win, t->gc, 10, 30, &it, 1);
    xts_expect_win(t, a, "delta on the first item");
}

static void font_switch(xts_ctx *t)
{
    XFontStruct *f = font(t);
    XFontStruct *big = xts_font(t, "10x20");
    XDrawString(t->dpy, t->win, t->gc, 10, 40, "ab", 2);
    XSetFont(t->dpy, t->gc, big->fid);
    XDrawString(t->dpy, t->win, t->gc, 10 + xts_text_width(f, "ab", 2), 40, "CD", 2);
    xts_img *a = snap(t);
    XSetFont(t->dpy, t->gc, f->fid);
    XTextItem it[2] = {{"ab", 2, 0, None}, {"CD", 2, 0, big->fid}};
    XDrawText(t->dpy, t->win, t->gc, 10, 40, it, 2);
    xts_expect_win(t, a, "font switched by the second item");
    XGCValues v;
    XGetGCValues(t->dpy, t->gc, GCFont, &v);
    xts_check(t, v.font == big->fid, "the GC font was not left at the item's font");
}

static void empty_items(xts_ctx *t)
{
    font(t);
    XDrawString(t->dpy, t->win, t->gc, 10 + 5 + 6, 30, "q", 1);
    xts_img *a = snap(t);
    XTextItem it[3] = {{"", 0, 5, None}, {"", 0, 6, None}, {"q", 1, 0, None}};
    XDrawText(t->dpy, t->win, t->gc, 10, 30, it, 3);
    xts_expect_win(t, a, "deltas of empty items accumulate");
}

static void none(xts_ctx *t)
{
    font(t);
    XTextItem it = {"abc", 3, 0, None};
    XDrawText(t->dpy, t->win, t->gc, 10, 30, &it, 0);
    xts_expect_win(t, xts_winimg(), "nitems 0");
}

static const xts_assertion tests[] = {
    {1, "A single item with delta 0 draws exactly what XDrawString draws", one_item, 0},
    {2, "An item's positive delta moves its start right of the previous item's end", delta, 9},
    {3, "An item's negative delta moves its start left", delta, -4},
    {4, "The first item's delta moves the start from x", first_delta, 0},
    {5, "An item with a font switches the font for it and later items, and the GC keeps it", font_switch, 0},
    {6, "The deltas of empty items accumulate", empty_items, 0},
    {7, "With nitems 0 nothing is drawn", none, 0},
};

XTS_SCRIPT("XDrawText", "text", tests)

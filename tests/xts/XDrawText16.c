/* XDrawText16: PolyText16 with items (X11 protocol §PolyText16). */
#include "xts.h"

static void same_as_8(xts_ctx *t)
{
    XFontStruct *f = xts_font(t, "fixed");
    XSetFont(t->dpy, t->gc, f->fid);
    XTextItem a[2] = {{"ab", 2, 0, None}, {"cd", 2, 5, None}};
    XDrawText(t->dpy, t->win, t->gc, 10, 30, a, 2);
    xts_img *want = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    XClearWindow(t->dpy, t->win);
    XChar2b s1[2] = {{0, 'a'}, {0, 'b'}}, s2[2] = {{0, 'c'}, {0, 'd'}};
    XTextItem16 b[2] = {{s1, 2, 0, None}, {s2, 2, 5, None}};
    XDrawText16(t->dpy, t->win, t->gc, 10, 30, b, 2);
    xts_expect_win(t, want, "16-bit items vs 8-bit items");
}

static void delta(xts_ctx *t)
{
    XFontStruct *f = xts_font(t, "fixed");
    XSetFont(t->dpy, t->gc, f->fid);
    XDrawString(t->dpy, t->win, t->gc, 10 + 13, 30, "Z", 1);
    xts_img *want = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    XClearWindow(t->dpy, t->win);
    XChar2b s[1] = {{0, 'Z'}};
    XTextItem16 it = {s, 1, 13, None};
    XDrawText16(t->dpy, t->win, t->gc, 10, 30, &it, 1);
    xts_expect_win(t, want, "16-bit item delta");
}

static void font_switch(xts_ctx *t)
{
    XFontStruct *f = xts_font(t, "fixed"), *big = xts_font(t, "10x20");
    XSetFont(t->dpy, t->gc, big->fid);
    XDrawString(t->dpy, t->win, t->gc, 10, 40, "Q", 1);
    xts_img *want = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    XClearWindow(t->dpy, t->win);
    XSetFont(t->dpy, t->gc, f->fid);
    XChar2b s[1] = {{0, 'Q'}};
    XTextItem16 it = {s, 1, 0, big->fid};
    XDrawText16(t->dpy, t->win, t->gc, 10, 40, &it, 1);
    xts_expect_win(t, want, "16-bit item with a font");
}

static const xts_assertion tests[] = {
    {1, "For a one-byte font, 16-bit items with byte1 0 draw what the 8-bit items draw", same_as_8, 0},
    {2, "A 16-bit item's delta moves its start", delta, 0},
    {3, "A 16-bit item's font is used for its string", font_switch, 0},
};

XTS_SCRIPT("XDrawText16", "text", tests)

/* XDrawString16: PolyText16 with one string; for a font with one-byte
 * encoding the characters are byte2 with byte1 0 (X11 protocol
 * §PolyText16). */
#include "xts.h"

static const char S[] = "Hi, 16 bit";
#define N ((int)sizeof S - 1)

static XFontStruct *font(xts_ctx *t)
{
    XFontStruct *f = xts_font(t, "fixed");
    XSetFont(t->dpy, t->gc, f->fid);
    return f;
}

static void to16(XChar2b *c)
{
    for (int i = 0; i < N; i++)
        c[i] = (XChar2b){0, (unsigned char)S[i]};
}

static void same_as_8(xts_ctx *t)
{
    font(t);
    XDrawString(t->dpy, t->win, t->gc, 10, 30, S, N);
    xts_img *a = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    XClearWindow(t->dpy, t->win);
    XChar2b c[N];
    to16(c);
    XDrawString16(t->dpy, t->win, t->gc, 10, 30, c, N);
    xts_img *b = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    xts_expect_img(t, a, b, "16-bit string vs 8-bit string");
}

static void empty(xts_ctx *t)
{
    font(t);
    XChar2b c[1] = {{0, 'A'}};
    XDrawString16(t->dpy, t->win, t->gc, 10, 30, c, 0);
    xts_expect_win(t, xts_winimg(), "empty 16-bit string");
}

static void xor_twice(xts_ctx *t)
{
    font(t);
    XChar2b c[N];
    to16(c);
    XSetFunction(t->dpy, t->gc, GXxor);
    XDrawString16(t->dpy, t->win, t->gc, 10, 30, c, N);
    XDrawString16(t->dpy, t->win, t->gc, 10, 30, c, N);
    xts_expect_win(t, xts_winimg(), "16-bit text twice with GXxor");
}

static void within_ink(xts_ctx *t)
{
    XFontStruct *f = font(t);
    XChar2b c[N];
    to16(c);
    XDrawString16(t->dpy, t->win, t->gc, 10, 30, c, N);
    xts_img *g = xts_changed(t, XTS_WINBG);
    xts_img *ink = xts_img_new(XTS_W, XTS_H, 0);
    xts_ink_boxes(ink, f, S, N, 10, 30);
    for (int i = 0; i < g->w * g->h; i++)
        xts_check(t, !g->px[i] || ink->px[i], "pixel (%d,%d) outside the ink boxes", i % g->w, i / g->w);
    xts_check(t, xts_count(g, 1) > 0, "nothing drawn");
}

static const xts_assertion tests[] = {
    {1, "For a one-byte font, XDrawString16 with byte1 0 draws exactly what XDrawString draws", same_as_8, 0},
    {2, "A 16-bit string of length 0 draws nothing", empty, 0},
    {3, "16-bit text drawn twice with GXxor restores the destination", xor_twice, 0},
    {4, "16-bit text pixels lie within the characters' ink boxes", within_ink, 0},
};

XTS_SCRIPT("XDrawString16", "text", tests)

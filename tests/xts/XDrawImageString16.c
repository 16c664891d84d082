/* XDrawImageString16: ImageText16 (X11 protocol §ImageText16); for a
 * one-byte font, byte1 0 and byte2 the character. */
#include "xts.h"

static const char S[] = "Image16";
#define N ((int)sizeof S - 1)

static void to16(XChar2b *c)
{
    for (int i = 0; i < N; i++)
        c[i] = (XChar2b){0, (unsigned char)S[i]};
}

static void same_as_8(xts_ctx *t)
{
    XFontStruct *f = xts_font(t, "fixed");
    XSetFont(t->dpy, t->gc, f->fid);
    XDrawImageString(t->dpy, t->win, t->gc, 10, 30, S, N);
    xts_img *a = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    XClearWindow(t->dpy, t->win);
    XChar2b c[N];
    to16(c);
    XDrawImageString16(t->dpy, t->win, t->gc, 10, 30, c, N);
    xts_img *b = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    xts_expect_img(t, a, b, "16-bit image text vs 8-bit");
}

static void box(xts_ctx *t)
{
    XFontStruct *f = xts_font(t, "fixed");
    XSetFont(t->dpy, t->gc, f->fid);
    XChar2b c[3] = {{0, ' '}, {0, ' '}, {0, ' '}};
    XDrawImageString16(t->dpy, t->win, t->gc, 10, 30, c, 3);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 10, 30 - f->ascent, 3 * xts_char(f, ' ')->width, f->ascent + f->descent, XTS_BG);
    xts_expect_win(t, e, "16-bit image text box");
}

static void function_ignored(xts_ctx *t)
{
    XFontStruct *f = xts_font(t, "fixed");
    XSetFont(t->dpy, t->gc, f->fid);
    XChar2b c[N];
    to16(c);
    XDrawImageString16(t->dpy, t->win, t->gc, 10, 30, c, N);
    xts_img *a = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    XSetFunction(t->dpy, t->gc, GXinvert);
    XDrawImageString16(t->dpy, t->win, t->gc, 10, 30, c, N);
    xts_img *b = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    xts_expect_img(t, a, b, "16-bit image text drawn again with GXinvert in the GC");
}

static void empty(xts_ctx *t)
{
    XFontStruct *f = xts_font(t, "fixed");
    XSetFont(t->dpy, t->gc, f->fid);
    XChar2b c[1] = {{0, 'A'}};
    XDrawImageString16(t->dpy, t->win, t->gc, 10, 30, c, 0);
    xts_expect_win(t, xts_winimg(), "empty 16-bit image string");
}

static const xts_assertion tests[] = {
    {1, "For a one-byte font XDrawImageString16 draws exactly what XDrawImageString draws", same_as_8, 0},
    {2, "The background box of 16-bit image text has the overall width and font ascent+descent height", box, 0},
    {3, "The GC function is ignored by XDrawImageString16", function_ignored, 0},
    {4, "A 16-bit image string of length 0 draws nothing", empty, 0},
};

XTS_SCRIPT("XDrawImageString16", "text", tests)

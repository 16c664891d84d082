/* XDrawString: assertions on PolyText8 with one string (X11 protocol
 * §PolyText8: each character image is drawn as if a stipple of its glyph,
 * in the foreground with the GC's function and fill style; origins advance
 * by each character's width). */
#include "xts.h"

static const char S[] = "Xg|ij_Mw";
#define N ((int)sizeof S - 1)

static XFontStruct *font(xts_ctx *t)
{
    XFontStruct *f = xts_font(t, "fixed");
    XSetFont(t->dpy, t->gc, f->fid);
    return f;
}

static void within_ink(xts_ctx *t)
{
    XFontStruct *f = font(t);
    XDrawString(t->dpy, t->win, t->gc, 20, 40, S, N);
    xts_img *g = xts_changed(t, XTS_WINBG);
    xts_img *ink = xts_img_new(XTS_W, XTS_H, 0);
    xts_ink_boxes(ink, f, S, N, 20, 40);
    int drawn = 0;
    for (int y = 0; y < XTS_H; y++)
        for (int x = 0; x < XTS_W; x++)
            if (xts_px(g, x, y)) {
                drawn++;
                xts_check(t, xts_px(ink, x, y), "pixel (%d,%d) drawn outside every character's ink box", x, y);
            }
    xts_check(t, drawn > 0, "\"%s\" drew no pixel", S);
}

static void fg_only(xts_ctx *t)
{
    font(t);
    XDrawString(t->dpy, t->win, t->gc, 20, 40, S, N);
    xts_img *g = xts_read(t, t->win, 0, 0, XTS_W, XTS_H);
    for (int i = 0; i < g->w * g->h; i++)
        xts_check(t, g->px[i] == XTS_WINBG || g->px[i] == XTS_FG, "a text pixel is 0x%06x, neither foreground nor unchanged", g->px[i]);
}

static void space(xts_ctx *t)
{
    font(t);
    XDrawString(t->dpy, t->win, t->gc, 20, 40, "   ", 3);
    xts_expect_win(t, xts_winimg(), "spaces");
}

static void xor_twice(xts_ctx *t)
{
    font(t);
    XSetFunction(t->dpy, t->gc, GXxor);
    XDrawString(t->dpy, t->win, t->gc, 20, 40, S, N);
    XDrawString(t->dpy, t->win, t->gc, 20, 40, S, N);
    xts_expect_win(t, xts_winimg(), "text drawn twice with GXxor");
}

static void translate(xts_ctx *t)
{
    font(t);
    XDrawString(t->dpy, t->win, t->gc, 10, 20, S, N);
    XDrawString(t->dpy, t->win, t->gc, 10 + 37, 20 + 61, S, N);
    xts_img *g = xts_changed(t, XTS_WINBG);
    for (int y = 0; y < 40; y++)
        for (int x = 0; x < 100; x++)
            xts_check(t, xts_px(g, x, y) == xts_px(g, x + 37, y + 61), "pixel (%d,%d) differs from its translate", x, y);
}

static void advance(xts_ctx *t)
{
    XFontStruct *f = font(t);
    XDrawString(t->dpy, t->win, t->gc, 10, 20, S, N);
    xts_img *a = xts_changed(t, XTS_WINBG);
    XClearWindow(t->dpy, t->win);
    int x = 10;
    for (int i = 0; i < N; i++) {
        XDrawString(t->dpy, t->win, t->gc, x, 20, S + i, 1);
        x += xts_char(f, (unsigned char)S[i])->width;
    }
    xts_img *b = xts_changed(t, XTS_WINBG);
    xts_expect_img(t, a, b, "string vs characters at advancing origins");
}

static void tiled(xts_ctx *t)
{
    font(t);
    XDrawString(t->dpy, t->win, t->gc, 10, 20, S, N);
    xts_img *mask = xts_changed(t, XTS_WINBG);
    XClearWindow(t->dpy, t->win);
    XSetTile(t->dpy, t->gc, xts_tile(t, 5, 3));
    XSetFillStyle(t->dpy, t->gc, FillTiled);
    XDrawString(t->dpy, t->win, t->gc, 10, 20, S, N);
    xts_img *e = xts_winimg();
    for (int y = 0; y < XTS_H; y++)
        for (int x = 0; x < XTS_W; x++)
            if (xts_px(mask, x, y))
                xts_img_set(e, x, y, xts_tile_value(x % 5, y % 3));
    xts_expect_win(t, e, "tiled text: glyph pixels take the tile");
}

static void clipped(xts_ctx *t)
{
    font(t);
    XDrawString(t->dpy, t->win, t->gc, 10, 20, S, N);
    xts_img *full = xts_changed(t, XTS_WINBG);
    XClearWindow(t->dpy, t->win);
    XRectangle r = {0, 0, 25, XTS_H};
    XSetClipRectangles(t->dpy, t->gc, 0, 0, &r, 1, Unsorted);
    XDrawString(t->dpy, t->win, t->gc, 10, 20, S, N);
    xts_img *g = xts_changed(t, XTS_WINBG);
    for (int y = 0; y < XTS_H; y++)
        for (int x = 0; x < XTS_W; x++)
            xts_check(t, xts_px(g, x, y) == (x < 25 ? xts_px(full, x, y) : 0), "pixel (%d,%d) wrong under the clip", x, y);
}

static const xts_assertion tests[] = {
    {1, "Every pixel drawn lies within some character's ink box (lbearing..rbearing, -ascent..descent) and some pixel is drawn", within_ink, 0},
    {2, "Text pixels are drawn in the foreground; no other value appears", fg_only, 0},
    {3, "A string of spaces (no ink) draws nothing", space, 0},
    {4, "Text drawn twice with GXxor restores the destination", xor_twice, 0},
    {5, "Text drawn at a translated origin sets exactly the translated pixels", translate, 0},
    {6, "Character origins advance by each character's width: the string equals its characters drawn one by one", advance, 0},
    {7, "With FillTiled the glyph pixels take the tile's values", tiled, 0},
    {8, "Text is clipped by the clip rectangles without changing the pixels inside", clipped, 0},
};

XTS_SCRIPT("XDrawString", "text", tests)

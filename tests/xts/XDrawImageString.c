/* XDrawImageString: ImageText8 (X11 protocol §ImageText8: first the
 * rectangle [x, y - font-ascent] of width overall-width and height
 * font-ascent + font-descent is filled with the background, then the
 * glyphs in the foreground; function and fill-style are ignored: the
 * effective function is Copy and fill-style Solid). */
#include "xts.h"

static const char S[] = "Image Text";
#define N ((int)sizeof S - 1)
#define X0 12
#define Y0 40

static XFontStruct *font(xts_ctx *t)
{
    XFontStruct *f = xts_font(t, "fixed");
    XSetFont(t->dpy, t->gc, f->fid);
    return f;
}

/* Glyph pixels of S as XDrawString draws them at (X0,Y0). */
static xts_img *glyphs(xts_ctx *t)
{
    XDrawString(t->dpy, t->win, t->gc, X0, Y0, S, N);
    xts_img *m = xts_changed(t, XTS_WINBG);
    XClearWindow(t->dpy, t->win);
    return m;
}

static xts_img *expected(xts_ctx *t, XFontStruct *f, xts_img *m, uint32_t fg, uint32_t bg)
{
    (void)t;
    xts_img *e = xts_winimg();
    int w = xts_text_width(f, S, N);
    xts_img_rect(e, X0, Y0 - f->ascent, w, f->ascent + f->descent, bg);
    for (int y = 0; y < XTS_H; y++)
        for (int x = 0; x < XTS_W; x++)
            if (xts_px(m, x, y))
                xts_img_set(e, x, y, fg);
    return e;
}

static void box_and_glyphs(xts_ctx *t)
{
    XFontStruct *f = font(t);
    xts_img *m = glyphs(t);
    XDrawImageString(t->dpy, t->win, t->gc, X0, Y0, S, N);
    xts_expect_win(t, expected(t, f, m, XTS_FG, XTS_BG), "image text: background box plus glyphs");
}

static void function_ignored(xts_ctx *t)
{
    XFontStruct *f = font(t);
    xts_img *m = glyphs(t);
    XSetFunction(t->dpy, t->gc, GXxor);
    XDrawImageString(t->dpy, t->win, t->gc, X0, Y0, S, N);
    xts_expect_win(t, expected(t, f, m, XTS_FG, XTS_BG), "image text with GXxor in the GC");
}

static void fill_ignored(xts_ctx *t)
{
    XFontStruct *f = font(t);
    xts_img *m = glyphs(t);
    XSetTile(t->dpy, t->gc, xts_tile(t, 3, 3));
    XSetFillStyle(t->dpy, t->gc, FillTiled);
    XDrawImageString(t->dpy, t->win, t->gc, X0, Y0, S, N);
    xts_expect_win(t, expected(t, f, m, XTS_FG, XTS_BG), "image text with FillTiled in the GC");
}

static void planemask(xts_ctx *t)
{
    XFontStruct *f = font(t);
    xts_img *m = glyphs(t);
    XSetPlaneMask(t->dpy, t->gc, 0x00ff00);
    XDrawImageString(t->dpy, t->win, t->gc, X0, Y0, S, N);
    uint32_t fg = (XTS_FG & 0x00ff00) | (XTS_WINBG & ~0x00ff00u);
    uint32_t bg = (XTS_BG & 0x00ff00) | (XTS_WINBG & ~0x00ff00u);
    xts_expect_win(t, expected(t, f, m, fg, bg), "image text with plane_mask 0x00ff00");
}

static void clipped(xts_ctx *t)
{
    XFontStruct *f = font(t);
    xts_img *m = glyphs(t);
    XRectangle r = {0, 0, 40, XTS_H};
    XSetClipRectangles(t->dpy, t->gc, 0, 0, &r, 1, Unsorted);
    XDrawImageString(t->dpy, t->win, t->gc, X0, Y0, S, N);
    xts_img *e = expected(t, f, m, XTS_FG, XTS_BG);
    xts_img_rect(e, 40, 0, XTS_W - 40, XTS_H, XTS_WINBG);
    xts_expect_win(t, e, "clipped image text");
}

static void spaces_box(xts_ctx *t)
{
    XFontStruct *f = font(t);
    XDrawImageString(t->dpy, t->win, t->gc, X0, Y0, "    ", 4);
    xts_img *e = xts_winimg();
    xts_img_rect(e, X0, Y0 - f->ascent, xts_text_width(f, "    ", 4), f->ascent + f->descent, XTS_BG);
    xts_expect_win(t, e, "image text of spaces is its background box");
}

static const xts_assertion tests[] = {
    {1, "XDrawImageString fills [x, y-ascent, overall width, ascent+descent] with the background and draws the glyphs in the foreground", box_and_glyphs, 0},
    {2, "The GC function is ignored: the effective function is GXcopy", function_ignored, 0},
    {3, "The GC fill_style is ignored: the effective fill style is FillSolid", fill_ignored, 0},
    {4, "The plane_mask applies to image text", planemask, 0},
    {5, "Image text is clipped by the clip rectangles", clipped, 0},
    {6, "Image text of spaces draws exactly the background box", spaces_box, 0},
};

XTS_SCRIPT("XDrawImageString", "text", tests)

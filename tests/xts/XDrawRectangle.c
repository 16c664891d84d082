/* XDrawRectangle: assertions on rectangle outlines (PolyRectangle: "as if
 * a five-point PolyLine [x,y] [x+w,y] [x+w,y+h] [x,y+h] [x,y]"; X11
 * protocol §PolyRectangle). */
#include "xts.h"

static void outline(xts_img *e, int x, int y, int w, int h, uint32_t v)
{
    xts_img_rect(e, x, y, w + 1, 1, v);
    xts_img_rect(e, x, y + h, w + 1, 1, v);
    xts_img_rect(e, x, y, 1, h + 1, v);
    xts_img_rect(e, x + w, y, 1, h + 1, v);
}

static void thin(xts_ctx *t)
{
    XDrawRectangle(t->dpy, t->win, t->gc, 20, 30, 50, 40);
    xts_img *e = xts_winimg();
    outline(e, 20, 30, 50, 40, XTS_FG);
    xts_expect_win(t, e, "thin outline 50x40+20+30 covers x..x+w, y..y+h");
}

static void degenerate_w0(xts_ctx *t)
{
    XDrawRectangle(t->dpy, t->win, t->gc, 40, 20, 0, 30);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 40, 20, 1, 31, XTS_FG);
    xts_expect_win(t, e, "zero-width rectangle is a vertical line");
}

static void wide_miter(xts_ctx *t)
{
    XSetLineAttributes(t->dpy, t->gc, 4, LineSolid, CapButt, JoinMiter);
    XDrawRectangle(t->dpy, t->win, t->gc, 30, 30, 60, 50);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 28, 28, 64, 54, XTS_FG);
    xts_img_rect(e, 32, 32, 56, 46, XTS_WINBG);
    xts_expect_win(t, e, "wide mitred outline");
}

static void wide_xor(xts_ctx *t)
{
    XSetLineAttributes(t->dpy, t->gc, 6, LineSolid, CapButt, JoinMiter);
    XSetFunction(t->dpy, t->gc, GXxor);
    XDrawRectangle(t->dpy, t->win, t->gc, 30, 30, 60, 50);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 27, 27, 66, 56, XTS_FG ^ XTS_WINBG);
    xts_img_rect(e, 33, 33, 54, 44, XTS_WINBG);
    xts_expect_win(t, e, "wide outline drawn with GXxor, each pixel once");
}

static void corner(xts_ctx *t)
{
    XSetLineAttributes(t->dpy, t->gc, 8, LineSolid, CapButt, t->param);
    XDrawRectangle(t->dpy, t->win, t->gc, 40, 40, 60, 60);
    xts_expect_pixel(t, t->win, 36, 36, XTS_WINBG, "outer corner pixel (36,36)");
    xts_expect_pixel(t, t->win, 40, 40, XTS_FG, "corner point (40,40)");
    xts_expect_pixel(t, t->win, 70, 37, XTS_FG, "edge pixel (70,37)");
}

static void interior(xts_ctx *t)
{
    XDrawRectangle(t->dpy, t->win, t->gc, 10, 10, 100, 100);
    xts_img *g = xts_read(t, t->win, 11, 11, 99, 99);
    xts_check(t, xts_count(g, XTS_WINBG) == 99 * 99, "the interior was changed");
}

static void on_pixmap(xts_ctx *t)
{
    Pixmap p = xts_pixmap(t, 30, 30, t->depth, 0);
    XDrawRectangle(t->dpy, p, t->gc, 2, 3, 20, 10);
    xts_img *e = xts_img_new(30, 30, 0);
    outline(e, 2, 3, 20, 10, XTS_FG);
    xts_expect_region(t, p, 0, 0, e, "outline on a pixmap");
}

static void clipped(xts_ctx *t)
{
    XDrawRectangle(t->dpy, t->win, t->gc, -10, -10, 50, 50);
    xts_img *e = xts_winimg();
    xts_img_rect(e, 0, 40, 41, 1, XTS_FG);
    xts_img_rect(e, 40, 0, 1, 41, XTS_FG);
    xts_expect_win(t, e, "outline partly outside the window");
}

static void dashed(xts_ctx *t)
{
    XSetLineAttributes(t->dpy, t->gc, 0, LineOnOffDash, CapButt, JoinMiter);
    char d[2] = {5, 5};
    XSetDashes(t->dpy, t->gc, 0, d, 2);
    XDrawRectangle(t->dpy, t->win, t->gc, 20, 20, 12, 40);
    /* top edge: path pixels 0..4 on, 5..9 off, 10..12 on; the dash goes
     * on around the corner (x=32): path pixels 13,14 on y=21,22 */
    xts_expect_pixel(t, t->win, 20, 20, XTS_FG, "path pixel 0");
    xts_expect_pixel(t, t->win, 26, 20, XTS_WINBG, "path pixel 6 (off)");
    xts_expect_pixel(t, t->win, 31, 20, XTS_FG, "path pixel 11 (on)");
    xts_expect_pixel(t, t->win, 32, 26, XTS_WINBG, "path pixel 18 (off): dash continued round the corner");
    xts_expect_pixel(t, t->win, 32, 30, XTS_FG, "path pixel 22 (on)");
}

static const xts_assertion tests[] = {
    {1, "A thin rectangle outline sets the pixels of [x,y]-[x+w,y]-[x+w,y+h]-[x,y+h] and no others", thin, 0},
    {2, "A rectangle of width 0 is drawn as the path of a vertical line x, y..y+h", degenerate_w0, 0},
    {3, "A wide outline with JoinMiter covers [x-lw/2,x+w+lw/2) minus [x+lw/2,x+w-lw/2) in each axis", wide_miter, 0},
    {4, "A wide outline is drawn as one shape: with GXxor every outline pixel is combined exactly once", wide_xor, 0},
    {5, "With JoinBevel the outer corner pixel of a wide outline is not drawn", corner, JoinBevel},
    {6, "With JoinRound the outer corner pixel of a wide outline is not drawn", corner, JoinRound},
    {7, "The interior of the rectangle is not changed", interior, 0},
    {8, "An outline on a pixmap is read back exactly", on_pixmap, 0},
    {9, "An outline partly outside the drawable is clipped to it", clipped, 0},
    {10, "Dashes of a rectangle outline are continuous around its corners", dashed, 0},
};

XTS_SCRIPT("XDrawRectangle", "drawing", tests)

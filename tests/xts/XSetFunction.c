/* XSetFunction: the 16 GC functions (X11 protocol §CreateGC, the function
 * table: result = ((src FUNC dst) AND plane-mask) OR (dst AND NOT
 * plane-mask)), checked through XFillRectangle (src = foreground), through
 * XCopyArea (src = source pixels, 16 src/dst combinations), and with a
 * plane mask. */
#include "xts.h"

#define SRC 0x5ac3f0u
#define DST 0x3c96a5u

static void via_fill(xts_ctx *t)
{
    int f = t->param;
    xts_fill(t, t->win, 0, 0, XTS_W, XTS_H, DST);
    XSetForeground(t->dpy, t->gc, SRC);
    XSetFunction(t->dpy, t->gc, f);
    XFillRectangle(t->dpy, t->win, t->gc, 10, 10, 30, 20);
    xts_img *e = xts_img_new(XTS_W, XTS_H, DST);
    xts_img_rect(e, 10, 10, 30, 20, xts_rop(f, SRC, DST) & 0xffffff);
    xts_expect_win(t, e, xts_rop_name(f));
}

static const uint32_t srcs[4] = {0x000000, 0xffffff, 0xf0f0f0, 0x3355aa};
static const uint32_t dsts[4] = {0x000000, 0xffffff, 0x0ff00f, 0x9966cc};

static void via_copy(xts_ctx *t)
{
    int f = t->param;
    Pixmap s = xts_pixmap(t, 16, 16, t->depth, 0);
    for (int i = 0; i < 16; i++) {
        xts_fill(t, s, i % 4 * 4, i / 4 * 4, 4, 4, srcs[i % 4]);
        xts_fill(t, t->win, 20 + i % 4 * 4, 20 + i / 4 * 4, 4, 4, dsts[i / 4]);
    }
    XSetFunction(t->dpy, t->gc, f);
    XCopyArea(t->dpy, s, t->win, t->gc, 0, 0, 16, 16, 20, 20);
    xts_img *e = xts_img_new(16, 16, 0);
    for (int i = 0; i < 16; i++)
        xts_img_rect(e, i % 4 * 4, i / 4 * 4, 4, 4, xts_rop(f, srcs[i % 4], dsts[i / 4]) & 0xffffff);
    xts_expect_region(t, t->win, 20, 20, e, xts_rop_name(f));
}

static void with_planemask(xts_ctx *t)
{
    int f = t->param;
    const uint32_t pm = 0x0ff00f;
    xts_fill(t, t->win, 0, 0, XTS_W, XTS_H, DST);
    XSetForeground(t->dpy, t->gc, SRC);
    XSetFunction(t->dpy, t->gc, f);
    XSetPlaneMask(t->dpy, t->gc, pm);
    XFillRectangle(t->dpy, t->win, t->gc, 50, 50, 20, 20);
    xts_img *e = xts_img_new(XTS_W, XTS_H, DST);
    xts_img_rect(e, 50, 50, 20, 20, ((xts_rop(f, SRC, DST) & pm) | (DST & ~pm)) & 0xffffff);
    xts_expect_win(t, e, xts_rop_name(f));
}

#define F(n, fn, name) {n, "With function " #name " XFillRectangle stores (foreground " #name " destination) in every pixel of the rectangle", fn, name}
#define C(n, fn, name) {n, "With function " #name " XCopyArea stores (source " #name " destination) for all 16 combinations of four source and four destination pixels", fn, name}
#define P(n, fn, name) {n, "With function " #name " and plane_mask 0x0ff00f a fill stores ((fg " #name " dst) AND mask) OR (dst AND NOT mask)", fn, name}

/* 8-bit: the 16 functions on an 8-bit window's pixel values, source the
 * foreground over destinations of four stripes (the table on 8 bits). */
static void function8(xts_ctx *t)
{
    static const uint32_t dst[4] = {0x00, 0xff, 0x5a, 0xc3};
    const uint32_t src = 0x96;
    Window w = xts_window8(t, t->param, 0, 0, 64, 16, 0);
    GC gc = XCreateGC(t->dpy, w, 0, NULL);
    xts_img *e = xts_img_new(64, 16, 0);
    for (int f = 0; f < 16; f++) {
        XSetFunction(t->dpy, gc, GXcopy);
        for (int s = 0; s < 4; s++) {
            XSetForeground(t->dpy, gc, dst[s]);
            XFillRectangle(t->dpy, w, gc, f * 4, s * 4, 4, 4);
            xts_img_rect(e, f * 4, s * 4, 4, 4, xts_rop(f, src, dst[s]) & 0xff);
        }
        XSetFunction(t->dpy, gc, f);
        XSetForeground(t->dpy, gc, src);
        XFillRectangle(t->dpy, w, gc, f * 4, 0, 4, 16);
    }
    xts_expect_region(t, w, 0, 0, e, "the 16 functions, one 4-pixel column each");
    xts_img_free(e);
}

static const xts_assertion tests[] = {
    F(1, via_fill, GXclear), F(2, via_fill, GXand), F(3, via_fill, GXandReverse), F(4, via_fill, GXcopy),
    F(5, via_fill, GXandInverted), F(6, via_fill, GXnoop), F(7, via_fill, GXxor), F(8, via_fill, GXor),
    F(9, via_fill, GXnor), F(10, via_fill, GXequiv), F(11, via_fill, GXinvert), F(12, via_fill, GXorReverse),
    F(13, via_fill, GXcopyInverted), F(14, via_fill, GXorInverted), F(15, via_fill, GXnand), F(16, via_fill, GXset),
    C(17, via_copy, GXclear), C(18, via_copy, GXand), C(19, via_copy, GXandReverse), C(20, via_copy, GXcopy),
    C(21, via_copy, GXandInverted), C(22, via_copy, GXnoop), C(23, via_copy, GXxor), C(24, via_copy, GXor),
    C(25, via_copy, GXnor), C(26, via_copy, GXequiv), C(27, via_copy, GXinvert), C(28, via_copy, GXorReverse),
    C(29, via_copy, GXcopyInverted), C(30, via_copy, GXorInverted), C(31, via_copy, GXnand), C(32, via_copy, GXset),
    P(33, with_planemask, GXclear), P(34, with_planemask, GXand), P(35, with_planemask, GXandReverse), P(36, with_planemask, GXcopy),
    P(37, with_planemask, GXandInverted), P(38, with_planemask, GXnoop), P(39, with_planemask, GXxor), P(40, with_planemask, GXor),
    P(41, with_planemask, GXnor), P(42, with_planemask, GXequiv), P(43, with_planemask, GXinvert), P(44, with_planemask, GXorReverse),
    P(45, with_planemask, GXcopyInverted), P(46, with_planemask, GXorInverted), P(47, with_planemask, GXnand), P(48, with_planemask, GXset),
    {49, "In an 8-bit PseudoColor window each of the 16 functions combines 8-bit source and destination as the protocol's table says", function8, PseudoColor, XTS_ANY_DEPTH},
    {50, "In an 8-bit GrayScale window each of the 16 functions combines 8-bit source and destination as the protocol's table says", function8, GrayScale, XTS_ANY_DEPTH},
    {51, "In an 8-bit StaticColor window each of the 16 functions combines 8-bit source and destination as the protocol's table says", function8, StaticColor, XTS_ANY_DEPTH},
    {52, "In an 8-bit StaticGray window each of the 16 functions combines 8-bit source and destination as the protocol's table says", function8, StaticGray, XTS_ANY_DEPTH},
};

XTS_SCRIPT("XSetFunction", "gc", tests)

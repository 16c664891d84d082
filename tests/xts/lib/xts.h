/* xts.h: the shared library of the xts-style conformance suite.
 *
 * Models the X Test Suite's shape (not its code): a test script per Xlib
 * function holds a table of numbered assertions, each restating what the X11
 * protocol / Xlib specifications require; each assertion runs in its own
 * forked client with a time limit and ends PASS, FAIL, UNRESOLVED (the
 * precondition could not be set up) or UNSUPPORTED.  No paper section: this
 * tests the X server as X, not the board.  Approximates xts's TET journal by
 * one tab-separated line per assertion (see README.md).
 */
#ifndef XTS_LIB_H
#define XTS_LIB_H

#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdbool.h>
#include <stdint.h>

/* Pixel values used throughout (24-bit TrueColor, 0xRRGGBB). */
#define XTS_WINBG 0x0a141eUL /* background pixel of the test window */
#define XTS_FG 0xf0e1d2UL    /* foreground of the test GC */
#define XTS_BG 0x2d3c4bUL    /* background of the test GC */
#define XTS_W 200            /* size of the test window */
#define XTS_H 160
#define XTS_X 16 /* position of the test window on the root */
#define XTS_Y 16

typedef struct xts_ctx {
    Display *dpy;
    int scr;
    Window root;
    Window win;          /* mapped, exposed, override-redirect, XTS_WINBG */
    GC gc;               /* fg XTS_FG, bg XTS_BG, graphics_exposures False */
    Visual *vis;
    int depth;
    unsigned long allplanes; /* (1 << depth) - 1 */
    int param;           /* the assertion table's param */
    const char *func;    /* the script's function name */
    int number;
} xts_ctx;

typedef void (*xts_fn)(xts_ctx *t);

typedef struct {
    int number;       /* must equal its position in the table, from 1 */
    const char *text; /* the assertion, phrased from the specification */
    xts_fn fn;
    int param;        /* a parameter for table-driven assertions */
    unsigned flags;   /* XTS_ANY_DEPTH, or 0 */
} xts_assertion;

/* The assertion chooses its own visuals and pixel values, so it also runs
 * where the default visual is 8-bit PseudoColor (the stock Xvfb at depth
 * 8); the others need the 24-bit 0xRRGGBB TrueColor default. */
#define XTS_ANY_DEPTH 1u

int xts_main(const char *func, const char *section, const xts_assertion *tab,
             int n, int argc, char **argv);

#define XTS_SCRIPT(func, section, table)                                     \
    int main(int argc, char **argv)                                          \
    {                                                                        \
        return xts_main(func, section, table,                                \
                        (int)(sizeof(table) / sizeof((table)[0])), argc,     \
                        argv);                                               \
    }

/* Outcomes other than PASS end the assertion's client at once. */
_Noreturn void xts_fail(xts_ctx *t, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
_Noreturn void xts_unresolved(xts_ctx *t, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
_Noreturn void xts_unsupported(xts_ctx *t, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
#define xts_check(t, cond, ...)                                              \
    do {                                                                     \
        if (!(cond))                                                         \
            xts_fail(t, __VA_ARGS__);                                        \
    } while (0)

/* X errors: unexpected ones fail the assertion at the next xts_sync; an
 * assertion that provokes one on purpose brackets the request. */
void xts_sync(xts_ctx *t);
void xts_expect_error_begin(xts_ctx *t);
int xts_expect_error_end(xts_ctx *t); /* the error_code seen, 0 if none */

/* Windows, pixmaps, GCs. */
Window xts_window(xts_ctx *t, Window parent, int x, int y, int w, int h,
                  unsigned long bg); /* mapped and waited for Expose */
Window xts_window_unmapped(xts_ctx *t, Window parent, int x, int y, int w,
                           int h, unsigned long bg);
void xts_map_wait(xts_ctx *t, Window w);
Pixmap xts_pixmap(xts_ctx *t, int w, int h, int depth, unsigned long fill);
Pixmap xts_bitmap(xts_ctx *t, int w, int h, const char *rows); /* '#'=1 */
GC xts_gc(xts_ctx *t, Drawable d); /* like t->gc, for drawable d */
void xts_fill(xts_ctx *t, Drawable d, int x, int y, int w, int h,
              unsigned long pixel);
XFontStruct *xts_font(xts_ctx *t, const char *name); /* unresolved if none */

/* An expected or read-back picture of a drawable region. */
typedef struct {
    int w, h;
    uint32_t *px;
} xts_img;

xts_img *xts_img_new(int w, int h, uint32_t fill);
void xts_img_free(xts_img *im);
static inline uint32_t xts_px(const xts_img *im, int x, int y)
{
    return im->px[y * im->w + x];
}
void xts_img_set(xts_img *im, int x, int y, uint32_t v);
void xts_img_rect(xts_img *im, int x, int y, int w, int h, uint32_t v);
xts_img *xts_read(xts_ctx *t, Drawable d, int x, int y, int w, int h);
uint32_t xts_pixel(xts_ctx *t, Drawable d, int x, int y);
/* Fails naming the first differing pixel and the count of differences. */
void xts_expect_img(xts_ctx *t, const xts_img *exp, const xts_img *got,
                    const char *what);
void xts_expect_region(xts_ctx *t, Drawable d, int x, int y,
                       const xts_img *exp, const char *what);
void xts_expect_pixel(xts_ctx *t, Drawable d, int x, int y, uint32_t v,
                      const char *what);
/* Counts pixels of got equal to v, inside or outside a rectangle. */
int xts_count(const xts_img *im, uint32_t v);

/* The spec's pixel-inclusion rule for filled shapes (a pixel is drawn when
 * its centre is inside; on a boundary, when the interior is immediately
 * right, or for horizontal edges, immediately below). */
bool xts_poly_contains(const XPoint *p, int n, int rule, int px, int py);
void xts_img_poly(xts_img *im, const XPoint *p, int n, int rule, uint32_t v);

/* Checks got against a classifier: +1 the pixel must be v, -1 it must not
 * be v, 0 the specification leaves it open.  For shapes whose exact
 * boundary pixels the protocol does not pin down (arcs). */
typedef int (*xts_classify)(int x, int y, const void *arg);
void xts_expect_classified(xts_ctx *t, const xts_img *got, xts_classify f,
                           const void *arg, uint32_t v, const char *what);

/* An arc as the protocol defines it, for xts_arc_classify: the ellipse in
 * the bounding box x,y,w,h, angles in degrees counter-clockwise from three
 * o'clock, lw the line width (0: filled), chord true for ArcChord fills. */
typedef struct {
    double x, y, w, h, a1, a2, lw;
    bool fill, chord;
    double margin;
} xts_arc;
int xts_arc_classify(int px, int py, const void *arg);

static inline xts_img *xts_winimg(void)
{
    return xts_img_new(XTS_W, XTS_H, XTS_WINBG);
}
#define xts_expect_win(t, e, what) xts_expect_region(t, (t)->win, 0, 0, e, what)

/* Events. */
bool xts_wait_event(xts_ctx *t, Window w, int type, XEvent *ev, int ms);
/* Collects Expose (or GraphicsExpose) rectangles for w until count==0,
 * into region r; returns the number of events, -1 on NoExpose, 0 on
 * time-out. */
int xts_collect_exposures(xts_ctx *t, Drawable w, int type, Region r,
                          int ms);
void xts_drain(xts_ctx *t);
/* After XSync: the union of every queued Expose rectangle for w. */
Region xts_queued_exposures(xts_ctx *t, Window w);
bool xts_region_is_rect(Region r, int x, int y, int w, int h);

/* Tiles and stipples with known contents (w, h <= 64). */
uint32_t xts_tile_value(int tx, int ty);
Pixmap xts_tile(xts_ctx *t, int w, int h);
bool xts_stipple_bit(int sx, int sy);
Pixmap xts_stipple(xts_ctx *t, int w, int h);
int xts_mod(int a, int m);

/* Text: metrics and ink boxes; xts_changed maps the test window to 1 where
 * a pixel differs from bg. */
const XCharStruct *xts_char(const XFontStruct *f, unsigned c);
void xts_ink_boxes(xts_img *im, const XFontStruct *f, const char *s, int n, int x, int y);
int xts_text_width(const XFontStruct *f, const char *s, int n);
xts_img *xts_changed(xts_ctx *t, uint32_t bg);

/* Colormaps: a visual of the class (UNSUPPORTED if none), a colormap on
 * it, and an 8-bit intensity scaled to 16 bits as the protocol scales
 * hardware values (full intensity 65535). */
Visual *xts_visual(xts_ctx *t, int class);
Colormap xts_colormap(xts_ctx *t, int class, int alloc);
unsigned short xts_hw16(unsigned v8);

/* The 8-bit visuals (xts_visual8.c): a depth-8 visual of the class
 * (UNSUPPORTED where the screen has none), and a mapped, exposed 8-bit
 * window of it inside the test window, with a new colormap of its visual
 * (AllocNone). On Xtitan these are the root's 8-bit siblings of 24-bit
 * TrueColor; on the stock Xvfb at depth 8, its own visuals. */
Visual *xts_visual8(xts_ctx *t, int class);
Window xts_window8(xts_ctx *t, int class, int x, int y, int w, int h,
                   unsigned long bg);
Colormap xts_window_colormap(xts_ctx *t, Window w);

/* DOUBLE-BUFFER (xts_dbe.c): UNSUPPORTED without the extension; whether
 * the screen double-buffers a visual; a mapped w x h window of visual v
 * (the default colormap for the default visual, else a new one) at 20,20
 * in the test window. */
void xts_need_dbe(xts_ctx *t);
bool xts_dbe_visual(xts_ctx *t, VisualID id);
Window xts_dbe_window(xts_ctx *t, Visual *v, int depth, int w, int h, unsigned long bg);

/* GC function semantics, as the protocol's table defines them. */
uint32_t xts_rop(int function, uint32_t src, uint32_t dst);
const char *xts_rop_name(int function);

#endif

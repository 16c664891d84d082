/*
 * xdiff: the randomized differential test's shared types. Two X servers
 * (targets A and B) receive the same operation sequences; each target keeps
 * its own copy of a client-side shadow model (window geometry, GC values) that
 * evolves identically on both, so every random decision depends only on the
 * seed and never on what a server answered.
 * Not a model of the board: it checks the DDX against the stock Xvfb, the
 * reference the issue names ("pixel-identical to Xvfb"), DESIGN.md "Testing".
 */
#ifndef XDIFF_H
#define XDIFF_H

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include "rng.h"

/* Compared area: the root window from (0,0), holding the whole window tree. */
#define XD_AREA_W 640
#define XD_AREA_H 480

enum { XD_NWIN = 6, XD_NGC = 3, XD_NFONT = 8, XD_MAXCLIP = 8, XD_MAXDASH = 8 };
/* Drawables: windows 0..XD_NWIN-1, then the pixmap of the windows' depth
 * (24, or 8 in the 8-bit category), then the bitmap. */
enum { XD_PIX24 = XD_NWIN, XD_BITMAP = XD_NWIN + 1, XD_NDRAW = XD_NWIN + 2 };
enum { XD_PIX24_W = 230, XD_PIX24_H = 170, XD_BITMAP_W = 150, XD_BITMAP_H = 110 };
/* A captured image: the compared area, then below it the pixmap and the
 * bitmap side by side (compare.c). */
enum { XD_CAPTURE_H = XD_AREA_H + XD_PIX24_H };

enum xd_bg_kind { XD_BG_PIXEL, XD_BG_PIXMAP, XD_BG_PARENT };

typedef struct xd_win {
	int parent; /* index, or -1 for the root */
	int x, y, w, h, bw;
	bool mapped;
	enum xd_bg_kind bg_kind;
	unsigned long bg_pixel;
	int bg_tile_w, bg_tile_h;
} xd_win;

enum xd_clip_kind { XD_CLIP_NONE, XD_CLIP_RECTS, XD_CLIP_MASK };

/* Shadow of one GC's values, for decisions and for the op description. */
typedef struct xd_gcv {
	int function;
	unsigned long planemask, fg, bg;
	int line_width, line_style, cap_style, join_style;
	int fill_style, fill_rule, arc_mode, subwindow_mode;
	bool graphics_exposures;
	int tile_w, tile_h, stip_w, stip_h; /* 0: server default */
	int ts_x, ts_y;
	enum xd_clip_kind clip_kind;
	int clip_x, clip_y;
	int nclip;
	XRectangle clip[XD_MAXCLIP];
	int mask_w, mask_h;
	int dash_offset, ndash;
	unsigned char dash[XD_MAXDASH];
	int font; /* index into the font table, -1: server default */
} xd_gcv;

/* What one op produced besides pixels: events, errors, GetImage data. */
typedef struct xd_oplog {
	uint64_t digest;
	int expose, gexpose, noexpose, errors, getimages;
} xd_oplog;

typedef struct xd_model {
	xd_win win[XD_NWIN];
	xd_gcv gc[XD_NGC];
} xd_model;

/* One X server under test. */
typedef struct xd_target {
	const char *name; /* "a" or "b" */
	const char *display_name;
	Display *dpy;
	int screen;
	Window root;
	Visual *visual;          /* of the windows: the default, or 8-bit PseudoColor */
	int depth;               /* xd_depth */
	unsigned long pixmask;   /* (1 << depth) - 1 */
	Window top;              /* parent of the top-levels: the root, or the 8-bit frame */
	Colormap cmap;           /* the 8-bit category's colormap, per seed (else None) */
	Colormap cmap_gray;      /* and a GrayScale one for AllocColor (cmap.c says why) */
	Drawable draw[XD_NDRAW]; /* windows, pixmap, bitmap */
	GC gc[XD_NGC];           /* the GCs under test (of the windows' depth) */
	GC gc1;                  /* a GC under test for the bitmap (depth 1) */
	GC plain, plain1;        /* default GCs for setup uploads */
	Font font[XD_NFONT];
	XFontStruct *fontinfo[XD_NFONT];
	xd_model m;
	xd_oplog log; /* of the op being run */
} xd_target;

extern const char *const xd_font_names[XD_NFONT];
/* -noborders: every window border width forced to 0 (a debugging aid for
 * looking past a known border bug; the random streams stay the same). */
extern bool xd_no_borders;
/* -norender: no RENDER requests (render.c), the core streams of before */
extern bool xd_render;
/* -depth 8: the 8-bit window category. The scene's windows are 8-bit
 * PseudoColor (the stock Xvfb at depth 8: its default visual; Xtitan: the
 * 8-bit sibling of its 24-bit root) inside an 8-bit frame window over the
 * compared area, which is read instead of the root; pixmaps, tiles and
 * images have depth 8; colormap requests join the ops (cmap.c) and RENDER
 * leaves them. 24 (default): the 24-bit TrueColor category. */
extern int xd_depth;
extern const char *const xd_function_names[16];

/* target.c: connecting, fonts, events and errors */
bool xd_target_open(xd_target *t, const char *name, const char *display_name);
void xd_target_close(xd_target *t);
void xd_log_reset(xd_target *t);
void xd_log_fold(xd_target *t, uint64_t v);
void xd_sync_and_drain(xd_target *t);
const char *xd_draw_name(int d);

/* scene.c: the window tree, pixmaps and GCs of one seed */
void xd_scene_create(xd_target *t, uint64_t seed);
void xd_scene_destroy(xd_target *t);
void xd_scene_describe(const xd_target *t, char *buf, size_t len);
XImage *xd_create_image(xd_target *t, int depth, int format, int w, int h);
void xd_set_background(xd_target *t, int i, xd_rng *r);
Pixmap xd_random_pixmap(xd_target *t, xd_rng *r, int w, int h, int depth);
void xd_random_fill_image(XImage *im, xd_rng *r);

/* gcgen.c: random GC attributes */
void xd_gc_mutate(xd_target *t, xd_rng *r, int g, int nchanges);
void xd_gc_describe(const xd_gcv *v, char *buf, size_t len);

/* ops.c: one generator per X request family */
void xd_op_run(xd_target *t, xd_rng *r, char *desc, size_t len);

/* cmap.c: the 8-bit category's colormap requests on the seed's colormap;
 * dst (dw x dh) and GC g draw with the cells allocated */
void xd_cmap_op(xd_target *t, xd_rng *r, int dst, int dw, int dh, int g, char *desc, size_t len);

/* compare.c: image capture, comparison, report */
typedef struct xd_image {
	int w, h;
	uint32_t *px; /* 0x00RRGGBB, or pixel values 0..255 in the 8-bit category */
} xd_image;

bool xd_capture(xd_target *t, xd_image *img);
void xd_image_free(xd_image *img);
typedef struct xd_diffstat {
	long ndiff;
	int fx, fy;
	uint32_t va, vb;
} xd_diffstat;
long xd_compare(const xd_image *a, const xd_image *b, xd_diffstat *st);
bool xd_save_pngs(const char *dir, const char *stem, const xd_image *a, const xd_image *b);
bool xd_save_png(const char *path, const xd_image *img);

/* png.c */
bool xd_write_png(const char *path, int w, int h, const uint32_t *px);

#endif

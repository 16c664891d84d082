/*
 * xlib_ops internals shared by its files: the screen and GC privates, the
 * register cache in front of the command buffer, and the drawing helpers
 * every op is built from (clip-box iteration, fill of a rectangle in the
 * GC's fill style, bitmap and Bresenham emitters).
 *
 * Reference for every pixel is fb (the stock Xvfb): each helper names the
 * fb routine whose output it reproduces with engine packets (§3 "twenty
 * compact high level graphics instructions", §4.4 windowing).
 */
#ifndef XO_PRIV_H
#define XO_PRIV_H

#ifdef HAVE_DIX_CONFIG_H
#include <dix-config.h>
#endif

#include <stdint.h>

#include "xo.h"

#include "fb.h"
#include "gcstruct.h"
#include "mi.h"
#include "picturestr.h"
#include "regionstr.h"
#include "windowstr.h"

/* Command buffer sizes after which an op flushes (words / bytes): both
 * below the 4 MiB a board buffer keeps when emptied (hwemu/cmdbuf.c), so
 * a buffer handed to the engine is not freed and page-faulted back for
 * the next one (images and RENDER masks fill the data buffer fast). */
#define XO_FLUSH_CMD_WORDS (256u * 1024u)
#define XO_FLUSH_DATA_BYTES (1024u * 1024u)

/* Window Ids (xo_wid.c): slot k (1..15) is Id k. tagged is where tag k
 * lies in the tag plane (or will, once the pending writes are emitted);
 * dirty slots have tag writes pending. */
typedef struct xo_wid_slot {
	WindowPtr win; /* holder, NULL when free */
	RegionRec tagged;
	Bool dirty;
	int prio;
	uint64_t last_use;
} xo_wid_slot;

typedef struct xo_wids {
	ScreenPtr screen;
	xo_wid_slot slot[TB_NUM_WIDS];
	int ndirty;
	uint64_t clock; /* counts draws, for least recently drawn */
} xo_wids;

typedef struct xo_screen {
	xo_engine *eng;
	xo_wids wids;
	ClipNotifyProcPtr ClipNotify;
	DestroyWindowProcPtr DestroyWindow;
	ChangeWindowAttributesProcPtr ChangeWindowAttributes;
	CloseScreenProcPtr CloseScreen;
	CreateGCProcPtr CreateGC;
	GetImageProcPtr GetImage;
	GetSpansProcPtr GetSpans;
	CopyWindowProcPtr CopyWindow;
	/* RENDER hooks wrapped as counted fallbacks (xo_render.c) */
	CompositeProcPtr Composite;
	GlyphsProcPtr Glyphs;
	CompositeRectsProcPtr CompositeRects;
	TrapezoidsProcPtr Trapezoids;
	TrianglesProcPtr Triangles;
	AddTrapsProcPtr AddTraps;
	AddTrianglesProcPtr AddTriangles;
	RasterizeTrapezoidProcPtr RasterizeTrapezoid;
	/* RENDER requests on windows by type (xo_render_priv.h): on the
	 * board, on pixman; the fallback reasons logged so far */
	uint64_t render_board[8], render_fallbacks[8];
#define XO_RENDER_WHY_MAX 16
	const char *render_why[XO_RENDER_WHY_MAX];
	int render_nwhy;
} xo_screen;

typedef struct xo_gc {
	const GCFuncs *wrapped_funcs; /* fb's */
} xo_gc;

extern DevPrivateKeyRec xo_screen_key_rec;
extern DevPrivateKeyRec xo_gc_key_rec;
extern DevPrivateKeyRec xo_window_key_rec;

static inline xo_screen *xo_scr(ScreenPtr s)
{
	return dixLookupPrivate(&s->devPrivates, &xo_screen_key_rec);
}

static inline xo_gc *xo_gc_priv(GCPtr gc)
{
	return dixLookupPrivate(&gc->devPrivates, &xo_gc_key_rec);
}

/* True when d's pixels live in the rgba quadrant: the screen pixmap, or a
 * window drawn into it (a window redirected by Composite has a pixmap of
 * its own in system memory and is drawn by fb like any pixmap). */
Bool xo_in_engine(DrawablePtr d);
/* xo_depth8.c: windows of depth 8 hold a byte per 32-bit word */
Bool xo_depth_packed8(int depth);
void xo_narrow8(uint8_t *dst, size_t dstride, const uint32_t *src,
		size_t sstride, int w, int h);
void xo_gc_cut_to_depth(GCPtr gc, DrawablePtr d);
unsigned long xo_depth8_changes(GCPtr gc, unsigned long changes);

/* ---- register cache and buffer (xo_engine.c) ---- */

void xo_reg(xo_engine *eng, enum tb_reg reg, uint32_t value);
/* Flushes when the buffer has grown past the limits above (or always,
 * with XO_FLUSH_ALWAYS set in the environment: a debugging switch). */
extern Bool xo_flush_always;
void xo_maybe_flush(xo_engine *eng);
/* Loads the quadrant, write-enable and clip registers every 2D op
 * expects (data plane only, no clip mask, no visibility test). */
void xo_begin(xo_engine *eng);
/* xo_begin, then FG, BG, PLANEMASK and ROP the way fbValidateGC reduced them
 * (fb's GC private: pixel values and plane mask as fb writes them). */
void xo_load_gc(xo_engine *eng, GCPtr gc);
/* Loads an explicit foreground (dashes' odd pixels, image text). */
void xo_load_fg(xo_engine *eng, uint32_t fg);
/* Reads a rectangle of the rgba quadrant into dst (stride in bytes)
 * by DMA_READ, after submitting everything pending. */
Bool xo_read_rect(xo_engine *eng, int x, int y, int w, int h, void *dst,
		  uint32_t stride);

/* ---- window Ids (xo_wid.c, §4.4 clip mask) ---- */

Bool xo_wid_init(ScreenPtr screen);
void xo_wid_fini(ScreenPtr screen);
/* Emits the pending tag writes (xo_begin and xo_flush call it). Leaves
 * WRITE_EN = DATA, CLIP_MODE = NONE, DST_QUAD = the rgba quadrant. */
void xo_wid_sync(xo_engine *eng);
/* The Id to draw d with gc by one packet per primitive under CLIP_DST, or
 * -1 (then: one packet per clip box). An Id exists for this only when the
 * composite clip is d's clipList (no client clip, ClipByChildren) of more
 * than one box; may give d an Id now and emit its tag writes, so call it
 * before loading the GC's registers. */
int xo_draw_id(DrawablePtr d, GCPtr gc);
/* The Id of the window whose clipList clip is, when it has more than one
 * box and its tags are written, else -1. For helpers given only a clip. */
int xo_clip_id(xo_engine *eng, RegionPtr clip);
/* Whether one op packet over prim (inside clip's extents) under the tag
 * test costs the board less than one per box of clip it meets, by the
 * cycle costs of docs/isa.md; rmw: the rop or plane mask reads the
 * destination anyway. The _boxes form takes the boxes themselves and
 * returns their extents. */
Bool xo_tags_pay(RegionPtr clip, const BoxRec *prim, enum tb_opcode op,
		 Bool rmw);
Bool xo_tags_pay_boxes(BoxPtr box, int nbox, BoxPtr ext, enum tb_opcode op,
		       Bool rmw);
Bool xo_rop_reads_dst(GCPtr gc);
/* The same for the ROP and PLANEMASK registers as last loaded. */
Bool xo_loaded_rop_reads_dst(xo_engine *eng);
/* CLIP_MODE = DST against wid / back to NONE. */
void xo_clip_begin(xo_engine *eng, int wid);
void xo_clip_end(xo_engine *eng);

/* ---- fills (xo_fill.c): fbFill with engine packets ---- */

/* Fills the screen rectangle (already clipped) in gc's fill style, with
 * fg as the foreground pixel (normally fb's reduced fg). */
void xo_fill_rect(xo_engine *eng, GCPtr gc, DrawablePtr d, int x, int y,
		  int w, int h);
/* A batch of solid spans (x, y, w triples), for FILL_SOLID callers. */
typedef struct xo_spanbuf {
	xo_engine *eng;
	uint32_t n;
	int32_t xyw[3 * 1024];
} xo_spanbuf;
void xo_span_init(xo_spanbuf *sb, xo_engine *eng);
void xo_span_flush(xo_spanbuf *sb);
/* inline: an arc adds every pixel as a span of one */
static inline void xo_span_add(xo_spanbuf *sb, int x, int y, int w)
{
	if (sb->n == sizeof(sb->xyw) / sizeof(sb->xyw[0]) / 3)
		xo_span_flush(sb);
	int32_t *p = sb->xyw + 3 * sb->n++;
	p[0] = x;
	p[1] = y;
	p[2] = w;
}

/* ---- pattern arrays (xo_pattern.c, §4.4) ---- */

enum xo_pat_kind { XO_PAT_TILE, XO_PAT_STIPPLE, XO_PAT_DASH };
/* The pattern array (0..7) holding pix as a tile (its pixels) or a
 * stipple (1 and 0 words), loaded into the least recently used array
 * when none holds it yet; -1 when it does not fit an array (wider or
 * taller than 32) or the board has no table quadrant for them. */
int xo_pattern_tile(xo_engine *eng, PixmapPtr pix);
int xo_pattern_stipple(xo_engine *eng, PixmapPtr pix);
/* The same for gc's dash pattern as a line style: fbDashInit's on/off
 * sequence from offset 0, *period words long (at most 1024: word i at
 * P[i / 32][i % 32]). */
int xo_pattern_dash(xo_engine *eng, GCPtr gc, int *period);
/* The rows of a 32 bpp tile (too large for an array) in the data buffer,
 * tile width words apart: a copy appended for it earlier when the buffer
 * still holds exactly its pixels, else a new one. */
uint32_t xo_pattern_tile_data(xo_engine *eng, PixmapPtr pix);
/* A GC op begins (xo_load_gc): pixmaps may have changed since the last. */
void xo_pattern_op(xo_engine *eng);
/* The arrays' contents are no longer known (another submitter ran). */
void xo_pattern_forget(xo_engine *eng);
/* Frees the arrays' quadrant (CloseScreen). */
void xo_pattern_fini(xo_engine *eng);

/* ---- wide lines of width 1, 2, 4 (xo_wideline.c, §4.1, §4.4) ---- */

/* PolySegment of a wide line: its solid horizontal and vertical segments
 * as the board's wide lines, the rest by miPolySegment. */
void xo_wide_segments(DrawablePtr d, GCPtr gc, int nseg, xSegment *seg);
/* A two-point wide PolyLine the same way; FALSE (nothing drawn) when it
 * is not such a segment. */
Bool xo_wide_line2(DrawablePtr d, GCPtr gc, int mode, DDXPointPtr pt);

/* ---- bitmaps (xo_bitmap.c) ---- */

/* Draws a 1-bit image (LSB-first bits, stride bytes per row, first pixel
 * at bit bitx of each row) at screen (x, y) clipped by clip, as BITMAP
 * packets: opaque draws 0 bits in BG. FG/BG/ROP/PLANEMASK must be
 * loaded. When clip is the clipList of a window with an Id (xo_clip_id)
 * it may leave CLIP_MODE = DST loaded (harmless for anything drawn inside
 * clip; the next xo_begin resets it). */
void xo_bitmap_clipped(xo_engine *eng, RegionPtr clip, const uint8_t *bits,
		       uint32_t stride, int bitx, int x, int y, int w, int h,
		       Bool opaque);
/* fbPushImage: the 1 bits of a bitmap filled in gc's fill style. */
void xo_push_image(xo_engine *eng, GCPtr gc, DrawablePtr d,
		   const uint8_t *bits, uint32_t stride, int bitx, int x,
		   int y, int w, int h);

/* ---- zero-width lines (xo_line.c) ---- */

void xo_segment(xo_engine *eng, GCPtr gc, DrawablePtr d, int x1, int y1,
		int x2, int y2, Bool draw_last, int *dash_offset);

/* ---- GC ops (xo_ops.c and the op files) ---- */

extern GCOps xo_window_ops; /* drawable in the engine */
extern GCOps xo_pixmap_ops; /* fb's, with window-source copies by DMA */
void xo_ops_init(void);
Bool xo_CreateGC(GCPtr gc);

void xo_FillSpans(DrawablePtr, GCPtr, int, DDXPointPtr, int *, int);
void xo_SetSpans(DrawablePtr, GCPtr, char *, DDXPointPtr, int *, int, int);
void xo_PutImage(DrawablePtr, GCPtr, int, int, int, int, int, int, int,
		 char *);
RegionPtr xo_CopyArea(DrawablePtr, DrawablePtr, GCPtr, int, int, int, int,
		      int, int);
RegionPtr xo_CopyPlane(DrawablePtr, DrawablePtr, GCPtr, int, int, int, int,
		       int, int, unsigned long);
RegionPtr xo_pix_CopyArea(DrawablePtr, DrawablePtr, GCPtr, int, int, int,
			  int, int, int);
RegionPtr xo_pix_CopyPlane(DrawablePtr, DrawablePtr, GCPtr, int, int, int,
			   int, int, int, unsigned long);
void xo_PolyPoint(DrawablePtr, GCPtr, int, int, xPoint *);
void xo_Polylines(DrawablePtr, GCPtr, int, int, DDXPointPtr);
void xo_PolySegment(DrawablePtr, GCPtr, int, xSegment *);
void xo_PolyArc(DrawablePtr, GCPtr, int, xArc *);
void xo_PolyFillRect(DrawablePtr, GCPtr, int, xRectangle *);
void xo_ImageGlyphBlt(DrawablePtr, GCPtr, int, int, unsigned int,
		      CharInfoPtr *, void *);
void xo_PolyGlyphBlt(DrawablePtr, GCPtr, int, int, unsigned int,
		     CharInfoPtr *, void *);
void xo_PushPixels(GCPtr, PixmapPtr, DrawablePtr, int, int, int, int);

/* ---- screen hooks ---- */

void xo_GetImage(DrawablePtr, int, int, int, int, unsigned int,
		 unsigned long, char *);
void xo_GetSpans(DrawablePtr, int, DDXPointPtr, int *, int, char *);
void xo_CopyWindow(WindowPtr, DDXPointRec, RegionPtr);
Bool xo_render_init(ScreenPtr screen);
void xo_render_fini(ScreenPtr screen);

/* ---- per-request-type counts (xo_reqstats.c, xo_reqnames.c) ---- */

/* After xo_ops_init and xo_render_init: shims on the GC ops, GetImage,
 * CopyWindow and the RENDER hooks, and the request vectors wrapped at the
 * first block handler. fini before xo_render_fini. */
Bool xo_reqstats_init(ScreenPtr screen);
void xo_reqstats_fini(ScreenPtr screen);
/* xo_prepare_access: the drawing in progress touched window pixels on
 * the host. */
void xo_reqstats_fallback(void);
/* A RENDER fallback's reason, counted once per request that had it. */
void xo_reqstats_reason(ScreenPtr screen, const char *why);
void xo_request_name(int major, int minor, char *buf, size_t len);

#endif

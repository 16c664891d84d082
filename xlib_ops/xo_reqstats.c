/*
 * Per-request-type counts (titanstat, issues 10 and 15): every X request
 * that drew is counted once, under its major opcode (and minor, for an
 * extension), by the path it took:
 *
 *   board     its drawing ran as the board's packets (§3) itself
 *   mi        mi decomposed it into other drawing (spans, rectangles,
 *             segments, composites) that then ran on the board
 *   fallback  host fb/pixman touched window pixels (xo_prepare_access)
 *   pixmap    drawn by fb in system memory, as on the real system
 *
 * Counted at the request, not per GC op: the request being dispatched is
 * noted by wrapping dix's request vectors (the client's majorOp and
 * minorOp), and the drawing entry points (GC ops, GetImage, CopyWindow,
 * the RENDER hooks) are wrapped by shims that note the path; the ops an
 * mi decomposition calls are nested in the first and only mark it "mi".
 * Text ops (mi's ImageText/PolyText hand the glyphs to the glyph blits)
 * and CompositeGlyphs / Trapezoids / Triangles (their composites are
 * how the board draws them) forward rather than decompose. Drawing done
 * outside any request (the software cursor at block time) counts under
 * "(server, no request)", one per entry point. The counts outlive server
 * resets (the last client leaving), as the board's statistics do: a
 * titanstat after an x11perf run reads what x11perf did.
 */
#include "xo_priv.h"

#include <stdlib.h>
#include <string.h>

#include "dixstruct.h"
#include "mipict.h"

enum { P_BOARD = 1, P_MI = 2, P_FALLBACK = 4, P_PIXMAP = 8 };
/* with P_BOARD: an entry point mi and fb also call inside other drawing
 * (GetImage, CopyWindow), which is then no decomposition of it */
#define P_NOT_PIECE 16

#define EXT_ROWS 64
#define REASONS 32
#define NEST_MAX 8

struct xo_reqstats {
	uint64_t core[128][XO_PATH_COUNT]; /* by major; 0: no request */
	struct {
		uint8_t major;
		uint16_t minor;
		uint64_t count[XO_PATH_COUNT];
	} ext[EXT_ROWS];
	int next;
	struct {
		uint8_t major;
		uint16_t minor;
		const char *why;
		uint64_t count, last_serial;
	} reason[REASONS];
	int nreason;
	/* wrapped screen and RENDER hooks */
	GetImageProcPtr GetImage;
	CopyWindowProcPtr CopyWindow;
	CompositeProcPtr Composite;
	GlyphsProcPtr Glyphs;
	CompositeRectsProcPtr CompositeRects;
	TrapezoidsProcPtr Trapezoids;
	TrianglesProcPtr Triangles;
	AddTrapsProcPtr AddTraps;
	AddTrianglesProcPtr AddTriangles;
	Bool render_wrapped;
};

/* The request being dispatched and what its drawing did so far (dix
 * dispatches one request at a time, on one thread). */
static struct {
	int dispatch_depth;
	Bool in_request;
	uint8_t major;
	uint16_t minor;
	uint64_t serial;
	ScreenPtr screen; /* where it drew first; NULL: nothing yet */
	unsigned paths;
	int depth;
	Bool forwards[NEST_MAX];
} cur;

/* by screen number, kept across server generations */
static struct xo_reqstats *by_screen[MAXSCREENS];

static struct xo_reqstats *rs_of(ScreenPtr screen)
{
	return by_screen[screen->myNum];
}

static uint64_t *row_counts(struct xo_reqstats *rs, uint8_t major,
			    uint16_t minor)
{
	int k;

	if (major < 128)
		return rs->core[major];
	for (k = 0; k < rs->next; k++)
		if (rs->ext[k].major == major && rs->ext[k].minor == minor)
			return rs->ext[k].count;
	if (rs->next == EXT_ROWS) /* full: the last row takes the rest */
		return rs->ext[EXT_ROWS - 1].count;
	rs->ext[k].major = major;
	rs->ext[k].minor = minor;
	memset(rs->ext[k].count, 0, sizeof(rs->ext[k].count));
	rs->next++;
	return rs->ext[k].count;
}

/* The request's path is the worst of what its drawing did. */
static void commit(void)
{
	struct xo_reqstats *rs = cur.screen ? rs_of(cur.screen) : NULL;

	if (rs && cur.paths) {
		enum xo_path p = cur.paths & P_FALLBACK ? XO_PATH_FALLBACK :
				 cur.paths & P_MI ? XO_PATH_MI :
				 cur.paths & P_BOARD ? XO_PATH_BOARD :
				 XO_PATH_PIXMAP;

		row_counts(rs, cur.in_request ? cur.major : 0,
			   cur.in_request ? cur.minor : 0)[p]++;
	}
	cur.screen = NULL;
	cur.paths = 0;
	cur.serial++;
}

/* An entry point of kind P_BOARD (drawing into the board) or P_PIXMAP. */
static void rq_enter(ScreenPtr screen, unsigned kind, Bool forwards)
{
	if (cur.depth == 0) {
		if (!cur.screen)
			cur.screen = screen;
		cur.paths |= kind & ~P_NOT_PIECE;
	} else if (kind == P_BOARD &&
		   !cur.forwards[cur.depth <= NEST_MAX ? cur.depth - 1 :
				 NEST_MAX - 1]) {
		cur.paths |= P_MI;
	}
	if (cur.depth < NEST_MAX)
		cur.forwards[cur.depth] = forwards;
	cur.depth++;
}

static void rq_leave(void)
{
	if (--cur.depth == 0 && !cur.in_request)
		commit();
}

void xo_reqstats_fallback(void)
{
	if (cur.depth > 0)
		cur.paths |= P_FALLBACK;
}

void xo_reqstats_reason(ScreenPtr screen, const char *why)
{
	struct xo_reqstats *rs = rs_of(screen);
	uint8_t major = cur.in_request ? cur.major : 0;
	uint16_t minor = cur.in_request ? cur.minor : 0;
	int k;

	if (!rs || !why)
		return;
	for (k = 0; k < rs->nreason; k++)
		if (rs->reason[k].major == major &&
		    rs->reason[k].minor == minor &&
		    strcmp(rs->reason[k].why, why) == 0)
			break;
	if (k == rs->nreason) {
		if (k == REASONS)
			return; /* the per-type fallback counts still have it */
		rs->reason[k].major = major;
		rs->reason[k].minor = minor;
		rs->reason[k].why = why;
		rs->reason[k].count = 0;
		rs->reason[k].last_serial = cur.serial - 1;
		rs->nreason++;
	}
	/* once per request, like the per-type counts */
	if (rs->reason[k].last_serial != cur.serial) {
		rs->reason[k].last_serial = cur.serial;
		rs->reason[k].count++;
	}
}

/* ---- the request being dispatched: dix's request vectors ---- */

static int (*saved_proc[256])(ClientPtr);
static int (*saved_sproc[256])(ClientPtr);

static void request_begin(ClientPtr client)
{
	if (cur.dispatch_depth++ == 0) {
		commit(); /* nothing is pending normally; be safe */
		cur.in_request = TRUE;
		cur.major = client->majorOp;
		cur.minor = client->minorOp;
	}
}

static void request_end(void)
{
	if (--cur.dispatch_depth == 0) {
		commit();
		cur.in_request = FALSE;
	}
}

static int rq_dispatch(ClientPtr client)
{
	int rc;

	request_begin(client);
	rc = (*saved_proc[client->majorOp])(client);
	request_end();
	return rc;
}

/* A byte-swapped client's core request reaches ProcVector after its
 * swapping, an extension's does not: both are noted, the nesting once. */
static int rq_sdispatch(ClientPtr client)
{
	int rc;

	request_begin(client);
	rc = (*saved_sproc[client->majorOp])(client);
	request_end();
	return rc;
}

static void no_wakeup(void *data, int result)
{
	(void)data;
	(void)result;
}

/* At the first block handler, once InitExtensions has set the extensions'
 * entries (again each server generation; the core entries stay wrapped). */
static void wrap_vectors(void *data, void *timeout)
{
	(void)timeout;
	for (int i = 0; i < 256; i++) {
		if (ProcVector[i] != rq_dispatch) {
			saved_proc[i] = ProcVector[i];
			ProcVector[i] = rq_dispatch;
		}
		if (SwappedProcVector[i] != rq_sdispatch) {
			saved_sproc[i] = SwappedProcVector[i];
			SwappedProcVector[i] = rq_sdispatch;
		}
	}
	RemoveBlockAndWakeupHandlers(wrap_vectors, no_wakeup, data);
}

/* ---- GC op shims: one per op for the engine's table and fb's ---- */

static GCOps inner_win, inner_pix;

static unsigned pix_kind(DrawablePtr src)
{
	return xo_in_engine(src) ? P_BOARD : P_PIXMAP; /* a DMA read */
}

#define SHIM(tab, kind, fwd, scr, name, params, args) \
	static void tab##_##name params \
	{ \
		rq_enter(scr, kind, fwd); \
		(*inner_##tab.name) args; \
		rq_leave(); \
	}
#define SHIM_RET(tab, kind, fwd, scr, type, name, params, args) \
	static type tab##_##name params \
	{ \
		type r_; \
		rq_enter(scr, kind, fwd); \
		r_ = (*inner_##tab.name) args; \
		rq_leave(); \
		return r_; \
	}
/* both tables; a window-table op forwards when fwd is set */
#define BOTH(fwd, name, params, args) \
	SHIM(win, P_BOARD, fwd, d->pScreen, name, params, args) \
	SHIM(pix, P_PIXMAP, FALSE, d->pScreen, name, params, args)

BOTH(FALSE, FillSpans, (DrawablePtr d, GCPtr gc, int n, DDXPointPtr p,
     int *w, int s), (d, gc, n, p, w, s))
BOTH(FALSE, SetSpans, (DrawablePtr d, GCPtr gc, char *b, DDXPointPtr p,
     int *w, int n, int s), (d, gc, b, p, w, n, s))
BOTH(FALSE, PutImage, (DrawablePtr d, GCPtr gc, int depth, int x, int y,
     int w, int h, int pad, int f, char *b),
     (d, gc, depth, x, y, w, h, pad, f, b))
BOTH(FALSE, PolyPoint, (DrawablePtr d, GCPtr gc, int m, int n,
     DDXPointPtr p), (d, gc, m, n, p))
BOTH(FALSE, Polylines, (DrawablePtr d, GCPtr gc, int m, int n,
     DDXPointPtr p), (d, gc, m, n, p))
BOTH(FALSE, PolySegment, (DrawablePtr d, GCPtr gc, int n, xSegment *s),
     (d, gc, n, s))
BOTH(FALSE, PolyRectangle, (DrawablePtr d, GCPtr gc, int n,
     xRectangle *r), (d, gc, n, r))
BOTH(FALSE, PolyArc, (DrawablePtr d, GCPtr gc, int n, xArc *a),
     (d, gc, n, a))
BOTH(FALSE, FillPolygon, (DrawablePtr d, GCPtr gc, int shape, int m, int n,
     DDXPointPtr p), (d, gc, shape, m, n, p))
BOTH(FALSE, PolyFillRect, (DrawablePtr d, GCPtr gc, int n, xRectangle *r),
     (d, gc, n, r))
BOTH(FALSE, PolyFillArc, (DrawablePtr d, GCPtr gc, int n, xArc *a),
     (d, gc, n, a))
BOTH(TRUE, ImageText8, (DrawablePtr d, GCPtr gc, int x, int y, int n,
     char *c), (d, gc, x, y, n, c))
BOTH(TRUE, ImageText16, (DrawablePtr d, GCPtr gc, int x, int y, int n,
     unsigned short *c), (d, gc, x, y, n, c))
BOTH(FALSE, ImageGlyphBlt, (DrawablePtr d, GCPtr gc, int x, int y,
     unsigned int n, CharInfoPtr *ci, void *base),
     (d, gc, x, y, n, ci, base))
BOTH(FALSE, PolyGlyphBlt, (DrawablePtr d, GCPtr gc, int x, int y,
     unsigned int n, CharInfoPtr *ci, void *base),
     (d, gc, x, y, n, ci, base))
BOTH(FALSE, PushPixels, (GCPtr gc, PixmapPtr bits, DrawablePtr d, int w,
     int h, int x, int y), (gc, bits, d, w, h, x, y))
SHIM_RET(win, P_BOARD, TRUE, d->pScreen, int, PolyText8, (DrawablePtr d,
	 GCPtr gc, int x, int y, int n, char *c), (d, gc, x, y, n, c))
SHIM_RET(pix, P_PIXMAP, FALSE, d->pScreen, int, PolyText8, (DrawablePtr d,
	 GCPtr gc, int x, int y, int n, char *c), (d, gc, x, y, n, c))
SHIM_RET(win, P_BOARD, TRUE, d->pScreen, int, PolyText16, (DrawablePtr d,
	 GCPtr gc, int x, int y, int n, unsigned short *c),
	 (d, gc, x, y, n, c))
SHIM_RET(pix, P_PIXMAP, FALSE, d->pScreen, int, PolyText16, (DrawablePtr d,
	 GCPtr gc, int x, int y, int n, unsigned short *c),
	 (d, gc, x, y, n, c))
SHIM_RET(win, P_BOARD, FALSE, d->pScreen, RegionPtr, CopyArea,
	 (DrawablePtr s, DrawablePtr d, GCPtr gc, int sx, int sy, int w,
	  int h, int dx, int dy), (s, d, gc, sx, sy, w, h, dx, dy))
SHIM_RET(pix, pix_kind(s), FALSE, d->pScreen, RegionPtr, CopyArea,
	 (DrawablePtr s, DrawablePtr d, GCPtr gc, int sx, int sy, int w,
	  int h, int dx, int dy), (s, d, gc, sx, sy, w, h, dx, dy))
SHIM_RET(win, P_BOARD, FALSE, d->pScreen, RegionPtr, CopyPlane,
	 (DrawablePtr s, DrawablePtr d, GCPtr gc, int sx, int sy, int w,
	  int h, int dx, int dy, unsigned long pl),
	 (s, d, gc, sx, sy, w, h, dx, dy, pl))
SHIM_RET(pix, pix_kind(s), FALSE, d->pScreen, RegionPtr, CopyPlane,
	 (DrawablePtr s, DrawablePtr d, GCPtr gc, int sx, int sy, int w,
	  int h, int dx, int dy, unsigned long pl),
	 (s, d, gc, sx, sy, w, h, dx, dy, pl))

#define SET_BOTH(name) do { \
	xo_window_ops.name = win_##name; \
	xo_pixmap_ops.name = pix_##name; \
} while (0)

/* After xo_ops_init filled the tables: the shims call what it put there. */
static void shim_gc_ops(void)
{
	inner_win = xo_window_ops;
	inner_pix = xo_pixmap_ops;
	SET_BOTH(FillSpans);
	SET_BOTH(SetSpans);
	SET_BOTH(PutImage);
	SET_BOTH(CopyArea);
	SET_BOTH(CopyPlane);
	SET_BOTH(PolyPoint);
	SET_BOTH(Polylines);
	SET_BOTH(PolySegment);
	SET_BOTH(PolyRectangle);
	SET_BOTH(PolyArc);
	SET_BOTH(FillPolygon);
	SET_BOTH(PolyFillRect);
	SET_BOTH(PolyFillArc);
	SET_BOTH(PolyText8);
	SET_BOTH(PolyText16);
	SET_BOTH(ImageText8);
	SET_BOTH(ImageText16);
	SET_BOTH(ImageGlyphBlt);
	SET_BOTH(PolyGlyphBlt);
	SET_BOTH(PushPixels);
}

/* ---- screen hooks: GetImage (a DMA read), CopyWindow (area copy) ---- */

static void rs_GetImage(DrawablePtr d, int x, int y, int w, int h,
			unsigned int format, unsigned long mask, char *out)
{
	ScreenPtr screen = d->pScreen;
	struct xo_reqstats *rs = rs_of(screen);

	rq_enter(screen, P_NOT_PIECE | (xo_in_engine(d) ? P_BOARD : P_PIXMAP),
		 TRUE);
	screen->GetImage = rs->GetImage;
	(*screen->GetImage)(d, x, y, w, h, format, mask, out);
	rs->GetImage = screen->GetImage;
	screen->GetImage = rs_GetImage;
	rq_leave();
}

static void rs_CopyWindow(WindowPtr win, DDXPointRec old, RegionPtr src)
{
	ScreenPtr screen = win->drawable.pScreen;
	struct xo_reqstats *rs = rs_of(screen);

	rq_enter(screen, P_NOT_PIECE |
		 (xo_in_engine(&win->drawable) ? P_BOARD : P_PIXMAP), TRUE);
	screen->CopyWindow = rs->CopyWindow;
	(*screen->CopyWindow)(win, old, src);
	rs->CopyWindow = screen->CopyWindow;
	screen->CopyWindow = rs_CopyWindow;
	rq_leave();
}

/* ---- RENDER hooks ---- */

static unsigned pict_kind(PicturePtr a, PicturePtr b, PicturePtr c)
{
	PicturePtr p[3] = { a, b, c };

	for (int k = 0; k < 3; k++)
		if (p[k] && p[k]->pDrawable && xo_in_engine(p[k]->pDrawable))
			return P_BOARD;
	return P_PIXMAP;
}

/* The hook called through the picture screen, unwrapped around it. */
#define PS_SHIM(screen, kind, fwd, field, call) do { \
	PictureScreenPtr ps_ = GetPictureScreen(screen); \
	struct xo_reqstats *rs_ = rs_of(screen); \
	rq_enter(screen, kind, fwd); \
	ps_->field = rs_->field; \
	call; \
	rs_->field = ps_->field; \
	ps_->field = rs_##field; \
	rq_leave(); \
} while (0)

static void rs_Composite(CARD8 op, PicturePtr src, PicturePtr mask,
			 PicturePtr dst, INT16 xs, INT16 ys, INT16 xm, INT16 ym,
			 INT16 xd, INT16 yd, CARD16 w, CARD16 h)
{
	PS_SHIM(dst->pDrawable->pScreen, pict_kind(src, mask, dst), FALSE,
		Composite, (*ps_->Composite)(op, src, mask, dst, xs, ys, xm,
					     ym, xd, yd, w, h));
}

static void rs_Glyphs(CARD8 op, PicturePtr src, PicturePtr dst,
		      PictFormatPtr mf, INT16 xs, INT16 ys, int nlist,
		      GlyphListPtr lists, GlyphPtr *glyphs)
{
	PS_SHIM(dst->pDrawable->pScreen, pict_kind(src, dst, NULL), TRUE,
		Glyphs, (*ps_->Glyphs)(op, src, dst, mf, xs, ys, nlist, lists,
				       glyphs));
}

/* mi's: core fills or a Composite per rectangle, so "mi" */
static void rs_CompositeRects(CARD8 op, PicturePtr dst, xRenderColor *color,
			      int n, xRectangle *rects)
{
	PS_SHIM(dst->pDrawable->pScreen, pict_kind(dst, NULL, NULL), FALSE,
		CompositeRects, (*ps_->CompositeRects)(op, dst, color, n,
						       rects));
}

static void rs_Trapezoids(CARD8 op, PicturePtr src, PicturePtr dst,
			  PictFormatPtr mf, INT16 xs, INT16 ys, int n,
			  xTrapezoid *traps)
{
	PS_SHIM(dst->pDrawable->pScreen, pict_kind(src, dst, NULL), TRUE,
		Trapezoids, (*ps_->Trapezoids)(op, src, dst, mf, xs, ys, n,
					       traps));
}

static void rs_Triangles(CARD8 op, PicturePtr src, PicturePtr dst,
			 PictFormatPtr mf, INT16 xs, INT16 ys, int n,
			 xTriangle *tris)
{
	PS_SHIM(dst->pDrawable->pScreen, pict_kind(src, dst, NULL), TRUE,
		Triangles, (*ps_->Triangles)(op, src, dst, mf, xs, ys, n,
					     tris));
}

static void rs_AddTraps(PicturePtr p, INT16 xo, INT16 yo, int n,
			xTrap *traps)
{
	PS_SHIM(p->pDrawable->pScreen, pict_kind(p, NULL, NULL), TRUE,
		AddTraps, (*ps_->AddTraps)(p, xo, yo, n, traps));
}

static void rs_AddTriangles(PicturePtr p, INT16 xo, INT16 yo, int n,
			    xTriangle *tris)
{
	PS_SHIM(p->pDrawable->pScreen, pict_kind(p, NULL, NULL), TRUE,
		AddTriangles, (*ps_->AddTriangles)(p, xo, yo, n, tris));
}

#define WRAP(obj, field, fn) do { rs->field = (obj)->field; \
	(obj)->field = fn; } while (0)

Bool xo_reqstats_init(ScreenPtr screen)
{
	PictureScreenPtr ps = GetPictureScreenIfSet(screen);
	struct xo_reqstats *rs = by_screen[screen->myNum];

	if (!rs)
		rs = by_screen[screen->myNum] = calloc(1, sizeof(*rs));
	if (!rs)
		return FALSE;
	rs->render_wrapped = FALSE;
	shim_gc_ops();
	WRAP(screen, GetImage, rs_GetImage);
	WRAP(screen, CopyWindow, rs_CopyWindow);
	if (ps) {
		WRAP(ps, Composite, rs_Composite);
		WRAP(ps, Glyphs, rs_Glyphs);
		WRAP(ps, CompositeRects, rs_CompositeRects);
		WRAP(ps, Trapezoids, rs_Trapezoids);
		WRAP(ps, Triangles, rs_Triangles);
		WRAP(ps, AddTraps, rs_AddTraps);
		WRAP(ps, AddTriangles, rs_AddTriangles);
		rs->render_wrapped = TRUE;
	}
	/* one block handler per generation wraps the request vectors */
	if (screen->myNum == 0)
		RegisterBlockAndWakeupHandlers(wrap_vectors, no_wakeup, NULL);
	return TRUE;
}

/* Before xo_render_fini, which unwraps the RENDER hooks under these. */
void xo_reqstats_fini(ScreenPtr screen)
{
	struct xo_reqstats *rs = rs_of(screen);
	PictureScreenPtr ps = GetPictureScreenIfSet(screen);

	if (!rs)
		return;
	if (cur.screen == screen)
		commit();
	if (screen->GetImage == rs_GetImage)
		screen->GetImage = rs->GetImage;
	if (screen->CopyWindow == rs_CopyWindow)
		screen->CopyWindow = rs->CopyWindow;
	if (ps && rs->render_wrapped && ps->Composite == rs_Composite) {
		ps->Composite = rs->Composite;
		ps->Glyphs = rs->Glyphs;
		ps->CompositeRects = rs->CompositeRects;
		ps->Trapezoids = rs->Trapezoids;
		ps->Triangles = rs->Triangles;
		ps->AddTraps = rs->AddTraps;
		ps->AddTriangles = rs->AddTriangles;
	}
	rs->render_wrapped = FALSE; /* the counts stay, for the next
				     * generation */
}

/* ---- reading and resetting (TITAN-3D GetRequestStatistics) ---- */

static Bool any(const uint64_t *c)
{
	for (int p = 0; p < XO_PATH_COUNT; p++)
		if (c[p])
			return TRUE;
	return FALSE;
}

static void put_row(xo_reqstat *o, int major, int minor, const uint64_t *c)
{
	o->major = (uint8_t)major;
	o->minor = (uint16_t)minor;
	xo_request_name(major, minor, o->name, sizeof(o->name));
	memcpy(o->count, c, sizeof(o->count));
}

int xo_reqstats_rows(ScreenPtr screen, xo_reqstat *out, int max)
{
	struct xo_reqstats *rs = rs_of(screen);
	int n = 0;

	if (!rs)
		return 0;
	for (int m = 0; m < 128 && n < max; m++)
		if (any(rs->core[m]))
			put_row(&out[n++], m, 0, rs->core[m]);
	for (int k = 0; k < rs->next && n < max; k++)
		if (any(rs->ext[k].count))
			put_row(&out[n++], rs->ext[k].major, rs->ext[k].minor,
				rs->ext[k].count);
	return n;
}

int xo_reqstats_reasons(ScreenPtr screen, xo_reqreason *out, int max)
{
	struct xo_reqstats *rs = rs_of(screen);
	int n = 0;

	if (!rs)
		return 0;
	for (int k = 0; k < rs->nreason && n < max; k++) {
		if (!rs->reason[k].count)
			continue;
		out[n].major = rs->reason[k].major;
		out[n].minor = rs->reason[k].minor;
		out[n].why = rs->reason[k].why;
		out[n].count = rs->reason[k].count;
		n++;
	}
	return n;
}

void xo_reqstats_reset(ScreenPtr screen)
{
	struct xo_reqstats *rs = rs_of(screen);

	if (!rs)
		return;
	memset(rs->core, 0, sizeof(rs->core));
	rs->next = 0;
	rs->nreason = 0;
}

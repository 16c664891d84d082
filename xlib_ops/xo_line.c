/*
 * Zero-width lines as the engine's staircase scan (§2.2, §4.1: TB_OP_LINE
 * walks an edge function, stepping the major axis each pixel and the minor
 * one when the function says so). The host does the setup fb does: the
 * Bresenham octant, error term and increments with the screen's zero-line
 * bias (miGetZeroLineBias), clipping by miZeroClipLine per clip box with
 * the error term unwound to the first visible pixel, CapNotLast, and the
 * dash pattern carried along the polyline. So the pixels are those of
 * fbSegment / fbPolyline32, including fbPolyline32's rule of not drawing
 * the closing point of a closed polyline twice.
 * Solid-filled dashed lines are styled lines (§4.4) reading the dash
 * pattern from a pattern array, or one LINE packet per dash when the
 * pattern is longer than an array; tiled and stippled lines
 * are filled pixel by pixel (fbBresFill), which is what fb does too.
 */
#include "xo_priv.h"

#include "miline.h"

#include <stdlib.h>

/* Vertical lines up to this long join an open SPANS list as one-pixel
 * spans rather than end it (3 words a pixel against a LINE's 7 words). */
#define XO_COLUMN_SPANS 2

/* Whether the buffer's last packet is the list *end tracks. */
static Bool list_open(const tb_cmdbuf *cb, size_t end)
{
	return end != 0 && end == cb->ncmd;
}

/* One TB_OP_LINE: Bresenham state (e, e1, e3) maps onto f = C, and the
 * major / minor increments onto A / B as the axis says. */
static void emit_line(xo_engine *eng, int sdx, int sdy, int axis, int x,
		      int y, int e, int e1, int e3, int len)
{
	uint32_t flags = TB_LINE_STEP_ON_ZERO;

	if (len <= 0)
		return;
	/* a horizontal or vertical line: the minor axis never steps (e
	 * stays below zero), so the same pixels are a span, a column of
	 * spans, a rectangle or a LINE, which the board draws alike (a
	 * LINE along an axis is a span or column to it). The packet is
	 * chosen to keep the buffer's open list going, since the board
	 * pays per packet (x11perf -seg10's every few axis-parallel
	 * segments, and PolyRectangle's sides, had cut the LINE list into
	 * packets of a line or two): a span in an open SPANS list or where
	 * no LINE list is open, a short column in an open SPANS list, a
	 * column in an open FILL list, else a LINE. */
	if (e1 == 0) {
		int y0 = sdy < 0 ? y - len + 1 : y;
		Bool spans = list_open(&eng->cb, eng->cb.span_end);

		if (axis == X_AXIS &&
		    (spans || !list_open(&eng->cb, eng->cb.line_end))) {
			tb_emit_span(&eng->cb, sdx < 0 ? x - len + 1 : x, y,
				     len);
			return;
		}
		if (axis == Y_AXIS && spans && len <= XO_COLUMN_SPANS) {
			tb_emit_span_column(&eng->cb, x, y0, len);
			return;
		}
		if (axis == Y_AXIS && list_open(&eng->cb, eng->cb.fill_end)) {
			tb_emit_fill_rect_join(&eng->cb, x, y0, 1, len);
			return;
		}
	}
	if (sdx < 0)
		flags |= TB_LINE_XNEG;
	if (sdy < 0)
		flags |= TB_LINE_YNEG;
	/* consecutive lines share one LINE list packet */
	if (axis == X_AXIS) {
		tb_emit_line_join(&eng->cb, flags, x, y, (uint32_t)len, e1, e3,
				  e);
	} else {
		flags |= TB_LINE_YMAJOR;
		tb_emit_line_join(&eng->cb, flags, x, y, (uint32_t)len, e3, e1,
				  e);
	}
}

typedef struct bres {
	int sdx, sdy, axis, x, y, e, e1, e3;
} bres;

static void bres_step(bres *b)
{
	if (b->axis == X_AXIS) {
		b->x += b->sdx;
		b->e += b->e1;
		if (b->e >= 0) {
			b->y += b->sdy;
			b->e += b->e3;
		}
	} else {
		b->y += b->sdy;
		b->e += b->e1;
		if (b->e >= 0) {
			b->x += b->sdx;
			b->e += b->e3;
		}
	}
}

/* fb's dash position (FbDashInit): index into the list, pixels left in
 * the current dash, and whether it is an even (on) dash. */
typedef struct dash {
	int idx, left;
	Bool even;
} dash;

static void dash_init(GCPtr gc, int offset, dash *ds)
{
	FbGCPrivPtr fp = fbGetGCPrivate(gc);

	ds->even = TRUE;
	ds->idx = 0;
	offset %= (int)fp->dashLength;
	while (offset >= gc->dash[ds->idx]) {
		offset -= gc->dash[ds->idx];
		ds->even = !ds->even;
		if (++ds->idx == gc->numInDashList)
			ds->idx = 0;
	}
	ds->left = gc->dash[ds->idx] - offset;
}

static void dash_advance(GCPtr gc, dash *ds, int n)
{
	ds->left -= n;
	if (ds->left == 0) {
		if (++ds->idx == gc->numInDashList)
			ds->idx = 0;
		ds->left = gc->dash[ds->idx];
		ds->even = !ds->even;
	}
}

/* fbBresDash as one styled line (§4.4 line style): the GC's dash
 * sequence in a pattern array (xo_pattern.c) and the line's phase in it,
 * fbDashInit's offset modulo the dash length (so that an odd list's
 * second round, which that offset never starts in, is read only along the
 * line). False when the sequence does not fit an array. */
static Bool styled_line(xo_engine *eng, GCPtr gc, int dashoff, const bres *b,
			int len)
{
	FbGCPrivPtr fp = fbGetGCPrivate(gc);
	int period, slot = xo_pattern_dash(eng, gc, &period);
	uint32_t flags = TB_LINE_STEP_ON_ZERO;

	if (slot < 0)
		return FALSE;
	if (len <= 0)
		return TRUE;
	flags |= TB_LINE_STYLE_BITS(slot, dashoff % (int)fp->dashLength,
				    period);
	if (gc->lineStyle == LineDoubleDash) {
		flags |= TB_LINE_STYLE_DOUBLE;
		xo_reg(eng, TB_REG_BG, (uint32_t)fp->bg);
	}
	xo_load_fg(eng, (uint32_t)fp->fg);
	if (b->sdx < 0)
		flags |= TB_LINE_XNEG;
	if (b->sdy < 0)
		flags |= TB_LINE_YNEG;
	if (b->axis == X_AXIS)
		tb_emit_line_join(&eng->cb, flags, b->x, b->y, (uint32_t)len,
				  b->e1, b->e3, b->e);
	else
		tb_emit_line_join(&eng->cb, flags | TB_LINE_YMAJOR, b->x, b->y,
				  (uint32_t)len, b->e3, b->e1, b->e);
	return TRUE;
}

/* fbBresSolid / fbBresDash / fbBresFill / fbBresFillDash. */
static void bres_draw(xo_engine *eng, GCPtr gc, DrawablePtr d, int dashoff,
		      bres b, int len)
{
	FbGCPrivPtr fp = fbGetGCPrivate(gc);
	Bool solid = gc->fillStyle == FillSolid;
	Bool do_odd = gc->lineStyle == LineDoubleDash;
	dash ds;

	if (gc->lineStyle == LineSolid) {
		if (solid) {
			emit_line(eng, b.sdx, b.sdy, b.axis, b.x, b.y, b.e, b.e1,
				  b.e3, len);
			return;
		}
		while (len--) {
			xo_fill_rect(eng, gc, d, b.x, b.y, 1, 1);
			bres_step(&b);
		}
		return;
	}
	if (solid && styled_line(eng, gc, dashoff, &b, len))
		return;
	dash_init(gc, dashoff, &ds);
	if (solid) {
		while (len > 0) {
			int run = min(ds.left, len);

			if (ds.even || do_odd) {
				xo_load_fg(eng, ds.even ? (uint32_t)fp->fg
						       : (uint32_t)fp->bg);
				emit_line(eng, b.sdx, b.sdy, b.axis, b.x, b.y,
					  b.e, b.e1, b.e3, run);
			}
			for (int i = 0; i < run; i++)
				bres_step(&b);
			len -= run;
			dash_advance(gc, &ds, run);
		}
		xo_load_fg(eng, (uint32_t)fp->fg);
		return;
	}
	/* the odd dashes of stippled lines are stippled in the background */
	while (len--) {
		if (ds.even || do_odd) {
			if (do_odd && gc->fillStyle == FillStippled)
				xo_load_fg(eng, ds.even ? (uint32_t)fp->fg
						       : (uint32_t)fp->bg);
			xo_fill_rect(eng, gc, d, b.x, b.y, 1, 1);
		}
		bres_step(&b);
		dash_advance(gc, &ds, 1);
	}
	xo_load_fg(eng, (uint32_t)fp->fg);
}

/* Bresenham parameters of x1,y1 -> x2,y2 as fbSegment sets them up. */
static inline void bres_setup(unsigned int bias, int x1, int y1, int x2,
			      int y2, bres *b, int *adx, int *ady, int *octant,
			      int *len)
{
	int e2;

	CalcLineDeltas(x1, y1, x2, y2, *adx, *ady, b->sdx, b->sdy, 1, 1,
		       *octant);
	if (*adx > *ady) {
		b->axis = X_AXIS;
		b->e1 = *ady << 1;
		e2 = b->e1 - (*adx << 1);
		b->e = b->e1 - *adx;
		*len = *adx;
	} else {
		b->axis = Y_AXIS;
		b->e1 = *adx << 1;
		e2 = b->e1 - (*ady << 1);
		b->e = b->e1 - *ady;
		SetYMajorOctant(*octant);
		*len = *ady;
	}
	FIXUP_ERROR(b->e, *octant, bias);
	/* compare against zero */
	b->e3 = e2 - b->e1;
	b->e = b->e - b->e1;
	b->x = x1;
	b->y = y1;
}

/* The error term unwound to the first visible pixel, major / minor steps
 * past the first one. Each product can pass 2^31 near +-32768 (e3 is about
 * -2 * 65536) although the sum, an error term on the line, fits; fb
 * computes it in int and wraps, so the 64-bit sum taken modulo 2^32 is
 * fb's value and the pixels stay fb's. */
static int clip_error(const bres *b, int major, int minor)
{
	int64_t e = (int64_t)b->e + (int64_t)b->e3 * minor +
		    (int64_t)b->e1 * major;

	return (int)(int32_t)(uint32_t)(uint64_t)e;
}

void xo_segment(xo_engine *eng, GCPtr gc, DrawablePtr d, int x1, int y1,
		int x2, int y2, Bool draw_last, int *dash_offset)
{
	RegionPtr clip = fbGetCompositeClip(gc);
	int nbox = RegionNumRects(clip);
	BoxPtr box = RegionRects(clip);
	unsigned int bias = miGetZeroLineBias(d->pScreen);
	int adx, ady, octant, len, dashoff;
	bres b;

	bres_setup(bias, x1, y1, x2, y2, &b, &adx, &ady, &octant, &len);
	if (draw_last)
		len++;
	dashoff = *dash_offset;
	*dash_offset = dashoff + len;
	for (; nbox--; box++) {
		unsigned int oc1 = 0, oc2 = 0;
		int nx1 = x1, ny1 = y1, nx2 = x2, ny2 = y2;
		int clip1 = 0, clip2 = 0, n;
		bres c = b;
		int doff = dashoff;

		OUTCODES(oc1, x1, y1, box);
		OUTCODES(oc2, x2, y2, box);
		if ((oc1 | oc2) == 0) {
			bres_draw(eng, gc, d, dashoff, b, len);
			break;
		}
		if (oc1 & oc2)
			continue;
		if (miZeroClipLine(box->x1, box->y1, box->x2 - 1, box->y2 - 1,
				   &nx1, &ny1, &nx2, &ny2, adx, ady, &clip1,
				   &clip2, octant, bias, oc1, oc2) == -1)
			continue;
		n = b.axis == X_AXIS ? abs(nx2 - nx1) : abs(ny2 - ny1);
		if (clip2 != 0 || draw_last)
			n++;
		if (!n)
			continue;
		if (clip1) {
			int cdx = abs(nx1 - x1), cdy = abs(ny1 - y1);
			Bool xmajor = b.axis == X_AXIS;

			doff += xmajor ? cdx : cdy;
			c.e = clip_error(&b, xmajor ? cdx : cdy,
					 xmajor ? cdy : cdx);
		}
		c.x = nx1;
		c.y = ny1;
		bres_draw(eng, gc, d, doff, c, n);
	}
}

/* fbPolyline32's point packing and clip test (both halves at once). */
static int32_t pack_pt(int x, int y)
{
	return (int32_t)(((uint32_t)(uint16_t)y << 16) | (uint16_t)x);
}

static Bool pt_clipped(int32_t c, int32_t ul, int32_t lr)
{
	uint32_t uc = (uint32_t)c;

	return ((uc | (uc - (uint32_t)ul) | ((uint32_t)lr - uc)) &
		0x80008000u) != 0;
}

/* fbPolyline32: one clip rectangle, solid; segments with both ends inside
 * are drawn unclipped, and the last point is not drawn when it closes the
 * polyline. */
static void polyline_one_box(xo_engine *eng, GCPtr gc, DrawablePtr d,
			     int npt, DDXPointPtr pts)
{
	BoxPtr ext = RegionExtents(fbGetCompositeClip(gc));
	int xo = d->x, yo = d->y;
	int32_t ul = pack_pt(ext->x1 - xo, ext->y1 - yo);
	int32_t lr = pack_pt(ext->x2 - xo - 1, ext->y2 - yo - 1);
	int32_t first = pack_pt(pts[0].x, pts[0].y);
	Bool cap_last = gc->capStyle != CapNotLast;
	unsigned int bias = miGetZeroLineBias(d->pScreen);
	int dashoff = 0;

	for (int i = 1; i < npt; i++) {
		int x1 = pts[i - 1].x, y1 = pts[i - 1].y;
		int x2 = pts[i].x, y2 = pts[i].y;
		int32_t p1 = pack_pt(x1, y1), p2 = pack_pt(x2, y2);
		Bool last = i == npt - 1;

		if (pt_clipped(p1, ul, lr) || pt_clipped(p2, ul, lr)) {
			xo_segment(eng, gc, d, x1 + xo, y1 + yo, x2 + xo,
				   y2 + yo, last && cap_last, &dashoff);
		} else {
			int adx, ady, octant, len;
			bres b;

			bres_setup(bias, x1 + xo, y1 + yo, x2 + xo, y2 + yo,
				   &b, &adx, &ady, &octant, &len);
			emit_line(eng, b.sdx, b.sdy, b.axis, b.x, b.y, b.e,
				  b.e1, b.e3, len);
			if (last && cap_last && p2 != first)
				tb_emit_span(&eng->cb, x2 + xo, y2 + yo, 1);
		}
	}
}

void xo_Polylines(DrawablePtr d, GCPtr gc, int mode, int npt,
		  DDXPointPtr ppt)
{
	xo_engine *eng = xo_screen_engine(d->pScreen);
	int dashoff = gc->dashOffset;

	if (gc->lineWidth != 0) {
		if (gc->lineStyle != LineSolid)
			miWideDash(d, gc, mode, npt, ppt);
		else if (npt != 2 || !xo_wide_line2(d, gc, mode, ppt))
			miWideLine(d, gc, mode, npt, ppt);
		return;
	}
	if (npt < 2)
		return;
	xo_load_gc(eng, gc);
	if (gc->fillStyle == FillSolid && gc->lineStyle == LineSolid &&
	    RegionNumRects(fbGetCompositeClip(gc)) == 1) {
		if (mode == CoordModePrevious)
			fbFixCoordModePrevious(npt, ppt);
		polyline_one_box(eng, gc, d, npt, ppt);
		xo_maybe_flush(eng);
		return;
	}
	{
		/* fbZeroLine: absolute points kept in ints as it goes */
		int x1 = ppt[0].x, y1 = ppt[0].y;

		for (int i = 1; i < npt; i++) {
			int x2 = ppt[i].x, y2 = ppt[i].y;

			if (mode == CoordModePrevious) {
				x2 += x1;
				y2 += y1;
			}
			xo_segment(eng, gc, d, x1 + d->x, y1 + d->y, x2 + d->x,
				   y2 + d->y,
				   i == npt - 1 && gc->capStyle != CapNotLast,
				   &dashoff);
			x1 = x2;
			y1 = y2;
		}
	}
	xo_maybe_flush(eng);
}

/* PolySegment of solid lines under one clip rectangle: a segment with
 * both ends inside goes straight to its LINE (fbSegment's clip would
 * keep all of it), others through xo_segment. */
static void segments_one_box(xo_engine *eng, GCPtr gc, DrawablePtr d,
			     int nseg, const xSegment *seg)
{
	const BoxPtr box = RegionExtents(fbGetCompositeClip(gc));
	unsigned int bias = miGetZeroLineBias(d->pScreen);
	Bool draw_last = gc->capStyle != CapNotLast;
	int xo = d->x, yo = d->y;
	int bx1 = box->x1, by1 = box->y1, bx2 = box->x2, by2 = box->y2;

	for (; nseg--; seg++) {
		int x1 = seg->x1 + xo, y1 = seg->y1 + yo;
		int x2 = seg->x2 + xo, y2 = seg->y2 + yo;

		if (x1 < bx1 || x1 >= bx2 || y1 < by1 || y1 >= by2 ||
		    x2 < bx1 || x2 >= bx2 || y2 < by1 || y2 >= by2) {
			int dashoff = gc->dashOffset;

			xo_segment(eng, gc, d, x1, y1, x2, y2, draw_last,
				   &dashoff);
			continue;
		}
		int adx, ady, octant, len;
		bres b;

		bres_setup(bias, x1, y1, x2, y2, &b, &adx, &ady, &octant,
			   &len);
		emit_line(eng, b.sdx, b.sdy, b.axis, b.x, b.y, b.e, b.e1,
			  b.e3, len + (draw_last ? 1 : 0));
	}
}

void xo_PolySegment(DrawablePtr d, GCPtr gc, int nseg, xSegment *seg)
{
	xo_engine *eng = xo_screen_engine(d->pScreen);
	Bool draw_last = gc->capStyle != CapNotLast;

	if (gc->lineWidth != 0) {
		xo_wide_segments(d, gc, nseg, seg);
		return;
	}
	xo_load_gc(eng, gc);
	if (gc->fillStyle == FillSolid && gc->lineStyle == LineSolid &&
	    RegionNumRects(fbGetCompositeClip(gc)) == 1) {
		segments_one_box(eng, gc, d, nseg, seg);
		xo_maybe_flush(eng);
		return;
	}
	for (; nseg--; seg++) {
		int dashoff = gc->dashOffset;

		xo_segment(eng, gc, d, seg->x1 + d->x, seg->y1 + d->y,
			   seg->x2 + d->x, seg->y2 + d->y, draw_last, &dashoff);
	}
	xo_maybe_flush(eng);
}

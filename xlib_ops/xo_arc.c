/*
 * Zero-width arcs. fbPolyArc draws a solid arc that lies wholly inside the
 * clip with its own rasteriser (fbArc32) and hands every other arc to mi.
 * Here the same choice is made: the inside case generates fbArc32's pixels
 * from miZeroArcSetup's parameters and the mizerarc.h stepping macros and
 * sends them as SPANS (one pixel each, every pixel as often as fb writes
 * it: unlike miZeroArcPts nothing is de-duplicated); the other cases are
 * miZeroPolyArc / miPolyArc, which call back into xo_PolyPoint, FillSpans
 * and PolyFillRect, so they too are drawn by the engine. The stepping is
 * mizerarc.h's macros written out as functions on one state struct, with
 * the octant shift free of undefined behaviour.
 */
#include "xo_priv.h"

#include "mizerarc.h"

#include <limits.h>

#define PIX(px, py) xo_span_add(sb, (px) + ox, (py) + oy, 1)
#define DOPIX(bit, px, py) do { if (mask & (1 << (bit))) PIX(px, py); } while (0)

/* The arc's stepping state: mizerarc.h's MIARCSETUP locals. */
typedef struct arc_step {
	int x, y, a, b, d, k1, k3, dx, dy;
} arc_step;

/* MIARCOCTANTSHIFT(;) with its (k1 << 1), a left shift of a negative
 * value, done as a multiplication in unsigned arithmetic: the same bits
 * fb's compiled macro produces (wrapping as it does), without the undefined
 * behaviour. The right shifts of negative values are arithmetic on the
 * compilers the server builds with, as they are in fb. */
static void arc_octant_shift(const miZeroArcRec *info, arc_step *s)
{
	if (s->a >= 0)
		return;
	if (s->y == info->h) {
		s->d = -1;
		s->a = s->b = s->k1 = 0;
		return;
	}
	s->dx = (int)((unsigned)s->k1 * 2u - (unsigned)s->k3);
	s->k1 = s->dx - s->k1;
	s->k3 = -s->k3;
	s->b = s->b + s->a - (s->k1 >> 1);
	s->d = s->b + ((-s->a) >> 1) - s->d + (s->k3 >> 3);
	if (s->dx < 0)
		s->a = -((-s->dx) >> 1) - s->a;
	else
		s->a = (s->dx >> 1) - s->a;
	s->dx = 0;
	s->dy = 1;
}

/* MIARCSTEP(;, ;) */
static void arc_step_next(arc_step *s)
{
	s->b -= s->k1;
	if (s->d < 0) {
		s->x += s->dx;
		s->y += s->dy;
		s->a += s->k1;
		s->d += s->b;
	} else {
		s->x++;
		s->y++;
		s->a += s->k3;
		s->d -= s->a;
	}
}

/* MIARCCIRCLESTEP(;) */
static void arc_circle_step(arc_step *s)
{
	s->b -= s->k1;
	s->x++;
	if (s->d < 0) {
		s->a += s->k1;
		s->d += s->b;
	} else {
		s->y++;
		s->a += s->k3;
		s->d -= s->a;
	}
}

static void arc_pixels(xo_spanbuf *sb, xArc *arc, int ox, int oy)
{
	miZeroArcRec info;
	Bool do360 = miZeroArcSetup(arc, &info, TRUE);
	arc_step s = { info.x, info.y, info.a, info.b, info.d,
		       info.k1, info.k3, info.dx, info.dy };
	int mask = info.initialMask;

	if (!(arc->width & 1)) {
		DOPIX(1, info.xorgo, info.yorg);
		DOPIX(3, info.xorgo, info.yorgo);
	}
	if (!info.end.x || !info.end.y) {
		mask = info.end.mask;
		info.end = info.altend;
	}
	if (do360 && arc->width == arc->height && !(arc->width & 1)) {
		int yorgh = info.yorg + info.h;
		int xorghp = info.xorg + info.h, xorghn = info.xorg - info.h;

		for (;;) {
			PIX(info.xorg + s.x, info.yorg + s.y);
			PIX(info.xorg - s.x, info.yorg + s.y);
			PIX(info.xorg - s.x, info.yorgo - s.y);
			PIX(info.xorg + s.x, info.yorgo - s.y);
			if (s.a < 0)
				break;
			PIX(xorghp - s.y, yorgh - s.x);
			PIX(xorghn + s.y, yorgh - s.x);
			PIX(xorghn + s.y, yorgh + s.x);
			PIX(xorghp - s.y, yorgh + s.x);
			arc_circle_step(&s);
		}
		s.x = info.w;
		s.y = info.h;
	} else if (do360) {
		while (s.y < info.h || s.x < info.w) {
			arc_octant_shift(&info, &s);
			PIX(info.xorg + s.x, info.yorg + s.y);
			PIX(info.xorgo - s.x, info.yorg + s.y);
			PIX(info.xorgo - s.x, info.yorgo - s.y);
			PIX(info.xorg + s.x, info.yorgo - s.y);
			arc_step_next(&s);
		}
	} else {
		while (s.y < info.h || s.x < info.w) {
			arc_octant_shift(&info, &s);
			if (s.x == info.start.x || s.y == info.start.y) {
				mask = info.start.mask;
				info.start = info.altstart;
			}
			DOPIX(0, info.xorg + s.x, info.yorg + s.y);
			DOPIX(1, info.xorgo - s.x, info.yorg + s.y);
			DOPIX(2, info.xorgo - s.x, info.yorgo - s.y);
			DOPIX(3, info.xorg + s.x, info.yorgo - s.y);
			if (s.x == info.end.x || s.y == info.end.y) {
				mask = info.end.mask;
				info.end = info.altend;
			}
			arc_step_next(&s);
		}
	}
	if (s.x == info.start.x || s.y == info.start.y)
		mask = info.start.mask;
	DOPIX(0, info.xorg + s.x, info.yorg + s.y);
	DOPIX(2, info.xorgo - s.x, info.yorgo - s.y);
	if (arc->height & 1) {
		DOPIX(1, info.xorgo - s.x, info.yorg + s.y);
		DOPIX(3, info.xorg + s.x, info.yorgo - s.y);
	}
}

void xo_PolyArc(DrawablePtr d, GCPtr gc, int narcs, xArc *arcs)
{
	xo_engine *eng = xo_screen_engine(d->pScreen);
	RegionPtr clip = fbGetCompositeClip(gc);
	xo_spanbuf sb;

	if (gc->lineWidth != 0) {
		miPolyArc(d, gc, narcs, arcs);
		return;
	}
	if (gc->lineStyle != LineSolid || gc->fillStyle != FillSolid) {
		miZeroPolyArc(d, gc, narcs, arcs);
		return;
	}
	/* the inside arcs' pixels gather in one buffer of spans (one
	 * SPANS packet for many small arcs), emptied before mi draws */
	xo_span_init(&sb, eng);
	for (; narcs--; arcs++) {
		BoxRec box;
		int x2, y2;

		if (!miCanZeroArc(arcs)) {
			xo_span_flush(&sb);
			miPolyArc(d, gc, 1, arcs);
			continue;
		}
		box.x1 = arcs->x + d->x;
		box.y1 = arcs->y + d->y;
		x2 = box.x1 + (int)arcs->width + 1;
		y2 = box.y1 + (int)arcs->height + 1;
		box.x2 = x2;
		box.y2 = y2;
		if (x2 <= SHRT_MAX && y2 <= SHRT_MAX &&
		    RegionContainsRect(clip, &box) == rgnIN) {
			if (sb.n == 0)
				xo_load_gc(eng, gc);
			arc_pixels(&sb, arcs, d->x, d->y);
		} else {
			xo_span_flush(&sb);
			miZeroPolyArc(d, gc, 1, arcs);
		}
	}
	xo_span_flush(&sb);
	xo_maybe_flush(eng);
}

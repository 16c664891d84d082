/*
 * Zero-width arcs. fbPolyArc draws a solid arc that lies wholly inside the
 * clip with its own rasteriser (fbArc32) and hands every other arc to mi.
 * Here the same choice is made: the inside case generates fbArc32's pixels
 * from miZeroArcSetup's parameters and the mizerarc.h stepping macros and
 * sends them as SPANS (one pixel each, every pixel as often as fb writes
 * it: unlike miZeroArcPts nothing is de-duplicated); the other cases are
 * miZeroPolyArc / miPolyArc, which call back into xo_PolyPoint, FillSpans
 * and PolyFillRect, so they too are drawn by the engine.
 */
#include "xo_priv.h"

#include "mizerarc.h"

#include <limits.h>

#define PIX(px, py) xo_span_add(sb, (px) + ox, (py) + oy, 1)
#define DOPIX(bit, px, py) do { if (mask & (1 << (bit))) PIX(px, py); } while (0)

static void arc_pixels(xo_spanbuf *sb, xArc *arc, int ox, int oy)
{
	miZeroArcRec info;
	int x, y, a, b, d, mask;
	int k1, k3, dx, dy;
	Bool do360 = miZeroArcSetup(arc, &info, TRUE);

	MIARCSETUP();
	mask = info.initialMask;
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
			PIX(info.xorg + x, info.yorg + y);
			PIX(info.xorg - x, info.yorg + y);
			PIX(info.xorg - x, info.yorgo - y);
			PIX(info.xorg + x, info.yorgo - y);
			if (a < 0)
				break;
			PIX(xorghp - y, yorgh - x);
			PIX(xorghn + y, yorgh - x);
			PIX(xorghn + y, yorgh + x);
			PIX(xorghp - y, yorgh + x);
			MIARCCIRCLESTEP(;);
		}
		x = info.w;
		y = info.h;
	} else if (do360) {
		while (y < info.h || x < info.w) {
			MIARCOCTANTSHIFT(;);
			PIX(info.xorg + x, info.yorg + y);
			PIX(info.xorgo - x, info.yorg + y);
			PIX(info.xorgo - x, info.yorgo - y);
			PIX(info.xorg + x, info.yorgo - y);
			MIARCSTEP(;, ;);
		}
	} else {
		while (y < info.h || x < info.w) {
			MIARCOCTANTSHIFT(;);
			if (x == info.start.x || y == info.start.y) {
				mask = info.start.mask;
				info.start = info.altstart;
			}
			DOPIX(0, info.xorg + x, info.yorg + y);
			DOPIX(1, info.xorgo - x, info.yorg + y);
			DOPIX(2, info.xorgo - x, info.yorgo - y);
			DOPIX(3, info.xorg + x, info.yorgo - y);
			if (x == info.end.x || y == info.end.y) {
				mask = info.end.mask;
				info.end = info.altend;
			}
			MIARCSTEP(;, ;);
		}
	}
	if (x == info.start.x || y == info.start.y)
		mask = info.start.mask;
	DOPIX(0, info.xorg + x, info.yorg + y);
	DOPIX(2, info.xorgo - x, info.yorgo - y);
	if (arc->height & 1) {
		DOPIX(1, info.xorgo - x, info.yorg + y);
		DOPIX(3, info.xorg + x, info.yorgo - y);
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
	for (; narcs--; arcs++) {
		BoxRec box;
		int x2, y2;

		if (!miCanZeroArc(arcs)) {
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
			xo_load_gc(eng, gc);
			xo_span_init(&sb, eng);
			arc_pixels(&sb, arcs, d->x, d->y);
			xo_span_flush(&sb);
		} else {
			miZeroPolyArc(d, gc, 1, arcs);
		}
	}
	xo_maybe_flush(eng);
}

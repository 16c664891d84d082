/*
 * The X protocol fuzzer's core requests: the resources a connection draws
 * on (a mapped window, pixmaps of depth 24 and 1, the font "fixed") and a
 * batch of drawing requests: a fresh GC with random state (every GC
 * component, enumerations sometimes out of range), clip lists, dashes,
 * then PolyPoint .. ImageText8, CopyArea / CopyPlane, PutImage, GetImage
 * and ClearArea with coordinates at the int16 extremes. Lengths are true
 * here; fzp_ext.c is where requests lie.
 */
#include <string.h>

#include <X11/Xproto.h>

#include "fzp.h"

uint32_t fzp_rand(fzp_rng *r)
{
	r->s ^= r->s >> 12;
	r->s ^= r->s << 25;
	r->s ^= r->s >> 27;
	return (uint32_t)((r->s * 0x2545f4914f6cdd1dull) >> 32);
}

uint32_t fzp_below(fzp_rng *r, uint32_t n)
{
	return n ? fzp_rand(r) % n : 0;
}

int fzp_coord(fzp_rng *r)
{
	static const int v[] = { -32768, -32767, -16384, -1, 0, 1, 16383,
				 32766, 32767, 400, 399, -400 };

	if (fzp_below(r, 4) == 0)
		return v[fzp_below(r, sizeof v / sizeof v[0])];
	return (int)fzp_below(r, 460) - 30;
}

/* a CARD16 size: mostly small, sometimes an extreme */
static uint32_t size16(fzp_rng *r)
{
	static const uint32_t v[] = { 0, 1, 2, 32767, 32768, 65535, 400 };

	if (fzp_below(r, 6) == 0)
		return v[fzp_below(r, sizeof v / sizeof v[0])];
	return fzp_below(r, 120);
}

/* an arc's size: extremes rarer, since mi's wide arcs of 65535 pixels
 * take seconds each (a minute for a few dozen on a sanitized server) */
static uint32_t arc_size(fzp_rng *r)
{
	return fzp_below(r, 8) ? fzp_below(r, 120) : size16(r);
}

/* an enumeration value 0..n-1, out of range one time in 32 */
static uint32_t choice(fzp_rng *r, uint32_t n)
{
	return fzp_below(r, 32) ? fzp_below(r, n) : n + fzp_below(r, 3);
}

void fzp_setup_resources(fzp_conn *c)
{
	size_t at;
	const char *font = "fixed";

	c->win = fzp_new_id(c);
	at = fzp_begin(c, X_CreateWindow, 0);
	fzp_put32(c, c->win);
	fzp_put32(c, c->root);
	fzp_put16(c, 10);
	fzp_put16(c, 10);
	fzp_put16(c, 400);
	fzp_put16(c, 400);
	fzp_put16(c, 0);
	fzp_put16(c, 1);    /* InputOutput */
	fzp_put32(c, 0);    /* CopyFromParent */
	fzp_put32(c, 0x202); /* background pixel, override redirect */
	fzp_put32(c, 0x203040);
	fzp_put32(c, 1);
	fzp_end(c, at, -1);
	at = fzp_begin(c, X_MapWindow, 0);
	fzp_put32(c, c->win);
	fzp_end(c, at, -1);
	for (int depth = 24; depth >= 1; depth -= 23) {
		uint32_t id = fzp_new_id(c);

		at = fzp_begin(c, X_CreatePixmap, depth);
		fzp_put32(c, id);
		fzp_put32(c, c->win);
		fzp_put16(c, 64);
		fzp_put16(c, 48);
		fzp_end(c, at, -1);
		*(depth == 24 ? &c->pix24 : &c->pix1) = id;
	}
	c->gc1 = fzp_new_id(c);
	at = fzp_begin(c, X_CreateGC, 0);
	fzp_put32(c, c->gc1);
	fzp_put32(c, c->pix1);
	fzp_put32(c, 0);
	fzp_end(c, at, -1);
	c->font = fzp_new_id(c);
	at = fzp_begin(c, X_OpenFont, 0);
	fzp_put32(c, c->font);
	fzp_put16(c, (uint32_t)strlen(font));
	fzp_put16(c, 0);
	for (const char *p = font; *p; p++)
		fzp_put8(c, (uint8_t)*p);
	fzp_end(c, at, -1);
}

/* one GC component's value, bit k of the value mask */
static uint32_t gc_value(fzp_conn *c, fzp_rng *r, int k)
{
	switch (k) {
	case 0: return choice(r, 16);               /* function */
	case 1: return fzp_below(r, 2) ? ~0u : fzp_rand(r); /* plane mask */
	case 2: case 3: return fzp_rand(r);         /* fg, bg */
	case 4: /* line width */
		return fzp_below(r, 2) ? 0 : fzp_below(r, 64) ? fzp_below(r, 12)
							     : size16(r);
	case 5: return choice(r, 3);                /* line style */
	case 6: return choice(r, 4);                /* cap style */
	case 7: return choice(r, 3);                /* join style */
	case 8: return choice(r, 4);                /* fill style */
	case 9: return choice(r, 2);                /* fill rule */
	case 10: return fzp_below(r, 8) ? c->pix24 : c->pix1; /* tile */
	case 11: return fzp_below(r, 8) ? c->pix1 : c->pix24; /* stipple */
	case 12: case 13: case 17: case 18:         /* origins */
		return (uint32_t)fzp_coord(r);
	case 14: return c->font;
	case 15: case 16: case 22: return choice(r, 2);
	case 19: return fzp_below(r, 3) ? 0 : c->pix1; /* clip mask */
	case 20: return fzp_below(r, 65536);        /* dash offset */
	default: return fzp_below(r, 32) ? 1 + fzp_below(r, 255) : 0;
	}
}

static void gc_values(fzp_conn *c, fzp_rng *r)
{
	uint32_t mask = fzp_rand(r) & 0x7fffff;

	fzp_put32(c, mask);
	for (int k = 0; k < 23; k++)
		if (mask & (1u << k))
			fzp_put32(c, gc_value(c, r, k));
}

static void new_gc(fzp_conn *c, fzp_rng *r)
{
	size_t at;

	if (c->gc) {
		at = fzp_begin(c, X_FreeGC, 0);
		fzp_put32(c, c->gc);
		fzp_end(c, at, -1);
	}
	c->gc = fzp_new_id(c);
	at = fzp_begin(c, X_CreateGC, 0);
	fzp_put32(c, c->gc);
	fzp_put32(c, c->win);
	gc_values(c, r);
	fzp_end(c, at, -1);
}

static void clip_rects(fzp_conn *c, fzp_rng *r)
{
	size_t at = fzp_begin(c, X_SetClipRectangles, (int)choice(r, 4));
	uint32_t n = fzp_below(r, 12);

	fzp_put32(c, c->gc);
	fzp_put16(c, (uint32_t)fzp_coord(r));
	fzp_put16(c, (uint32_t)fzp_coord(r));
	for (uint32_t i = 0; i < n; i++) {
		fzp_put16(c, (uint32_t)fzp_coord(r));
		fzp_put16(c, (uint32_t)fzp_coord(r));
		fzp_put16(c, size16(r));
		fzp_put16(c, size16(r));
	}
	fzp_end(c, at, -1);
}

static void dashes(fzp_conn *c, fzp_rng *r)
{
	size_t at = fzp_begin(c, X_SetDashes, 0);
	uint32_t n = 1 + fzp_below(r, 9);

	fzp_put32(c, c->gc);
	fzp_put16(c, fzp_below(r, 65536));
	fzp_put16(c, n);
	for (uint32_t i = 0; i < n; i++)
		fzp_put8(c, fzp_below(r, 64) ? 1 + fzp_below(r, 20) : 0);
	fzp_end(c, at, -1);
}

static uint32_t drawable(fzp_conn *c, fzp_rng *r)
{
	return fzp_below(r, 3) ? c->win : c->pix24;
}

/* the n coordinate groups of a poly request: k int16 coordinates and
 * m CARD16 sizes per item (points 2,0; segments 4,0; rectangles 2,2;
 * arcs 2,2 + two angles) */
static void items(fzp_conn *c, fzp_rng *r, uint32_t n, int k, int m,
		  int angles)
{
	for (uint32_t i = 0; i < n; i++) {
		for (int j = 0; j < k; j++)
			fzp_put16(c, (uint32_t)fzp_coord(r));
		for (int j = 0; j < m; j++)
			fzp_put16(c, angles ? arc_size(r) : size16(r));
		for (int j = 0; j < angles; j++)
			fzp_put16(c, fzp_rand(r));
	}
}

static void poly(fzp_conn *c, fzp_rng *r, int op)
{
	uint32_t n = fzp_below(r, 16) ? fzp_below(r, 12) : fzp_below(r, 100);
	size_t at = fzp_begin(c, op, (int)choice(r, 2));

	fzp_put32(c, drawable(c, r));
	fzp_put32(c, c->gc);
	switch (op) {
	case X_PolyPoint: case X_PolyLine:
		items(c, r, n, 2, 0, 0);
		break;
	case X_FillPoly:
		fzp_put8(c, choice(r, 3));
		fzp_put8(c, choice(r, 2));
		fzp_put16(c, 0);
		items(c, r, n, 2, 0, 0);
		break;
	case X_PolySegment:
		items(c, r, n, 4, 0, 0);
		break;
	case X_PolyRectangle: case X_PolyFillRectangle:
		items(c, r, n, 2, 2, 0);
		break;
	default: /* X_PolyArc, X_PolyFillArc */
		items(c, r, n, 2, 2, 2);
	}
	fzp_end(c, at, -1);
}

static void copy(fzp_conn *c, fzp_rng *r, int plane)
{
	size_t at = fzp_begin(c, plane ? X_CopyPlane : X_CopyArea, 0);

	fzp_put32(c, plane && fzp_below(r, 2) ? c->pix1 : drawable(c, r));
	fzp_put32(c, drawable(c, r));
	fzp_put32(c, c->gc);
	for (int i = 0; i < 4; i++)
		fzp_put16(c, (uint32_t)fzp_coord(r));
	fzp_put16(c, size16(r));
	fzp_put16(c, size16(r));
	if (plane)
		fzp_put32(c, fzp_below(r, 8) ? 1u << fzp_below(r, 24)
					     : fzp_rand(r));
	fzp_end(c, at, -1);
}

static void put_image(fzp_conn *c, fzp_rng *r)
{
	int bitmap = fzp_below(r, 3) == 0;
	uint32_t w = fzp_below(r, 17), h = fzp_below(r, 17);
	uint32_t pad = bitmap ? fzp_below(r, 32) : 0;
	uint32_t bytes = bitmap ? ((w + pad + 31) / 32) * 4 * h : 4 * w * h;
	size_t at = fzp_begin(c, X_PutImage, bitmap ? 0 : 2);

	fzp_put32(c, drawable(c, r));
	fzp_put32(c, c->gc);
	fzp_put16(c, w);
	fzp_put16(c, h);
	fzp_put16(c, (uint32_t)fzp_coord(r));
	fzp_put16(c, (uint32_t)fzp_coord(r));
	fzp_put8(c, pad);
	fzp_put8(c, bitmap ? 1 : 24);
	fzp_put16(c, 0);
	for (uint32_t i = 0; i < bytes; i++)
		fzp_put8(c, fzp_rand(r));
	fzp_end(c, at, -1);
}

static void text(fzp_conn *c, fzp_rng *r, int image)
{
	uint32_t n = fzp_below(r, 20);
	size_t at = fzp_begin(c, image ? X_ImageText8 : X_PolyText8,
			      image ? (int)n : 0);

	fzp_put32(c, drawable(c, r));
	fzp_put32(c, c->gc);
	fzp_put16(c, (uint32_t)fzp_coord(r));
	fzp_put16(c, (uint32_t)fzp_coord(r));
	if (!image) {
		fzp_put8(c, n);
		fzp_put8(c, fzp_rand(r));
	}
	for (uint32_t i = 0; i < n; i++)
		fzp_put8(c, fzp_rand(r));
	fzp_end(c, at, -1);
}

static void area(fzp_conn *c, fzp_rng *r, int op)
{
	size_t at = fzp_begin(c, op, op == X_GetImage ? 1 + (int)fzp_below(r, 2)
						      : (int)fzp_below(r, 2));

	fzp_put32(c, op == X_GetImage ? drawable(c, r) : c->win);
	fzp_put16(c, (uint32_t)fzp_coord(r));
	fzp_put16(c, (uint32_t)fzp_coord(r));
	fzp_put16(c, op == X_GetImage ? fzp_below(r, 40) : size16(r));
	fzp_put16(c, op == X_GetImage ? fzp_below(r, 40) : size16(r));
	if (op == X_GetImage)
		fzp_put32(c, fzp_rand(r));
	fzp_end(c, at, -1);
}

static void change_gc(fzp_conn *c, fzp_rng *r)
{
	size_t at = fzp_begin(c, X_ChangeGC, 0);

	fzp_put32(c, c->gc);
	gc_values(c, r);
	fzp_end(c, at, -1);
}

void fzp_core_batch(fzp_conn *c, fzp_rng *r, int n)
{
	static const int draw[] = { X_PolyPoint, X_PolyLine, X_PolySegment,
				    X_PolyRectangle, X_PolyArc, X_FillPoly,
				    X_PolyFillRectangle, X_PolyFillArc };

	new_gc(c, r);
	for (int i = 0; i < n; i++) {
		uint32_t k = fzp_below(r, 20);

		if (k < 8)
			poly(c, r, draw[k]);
		else if (k == 8)
			change_gc(c, r);
		else if (k == 9)
			clip_rects(c, r);
		else if (k == 10)
			dashes(c, r);
		else if (k == 11 || k == 12)
			copy(c, r, k == 12);
		else if (k == 13)
			put_image(c, r);
		else if (k == 14 || k == 15)
			text(c, r, k == 15);
		else if (k == 16)
			area(c, r, X_GetImage);
		else if (k == 17)
			area(c, r, X_ClearArea);
		else
			poly(c, r, draw[fzp_below(r, 8)]);
	}
}

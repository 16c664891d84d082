/*
 * Filling a clipped rectangle in the GC's fill style, the engine's side of
 * fbFill: solid by FILL_RECT / SPANS, tiled by IOP DMA_WRITE of the tile's
 * pixels (2D unpacked) under the board's rop and plane mask, stippled and
 * opaque stippled by BITMAP packets built from the stipple (§4.4 "bitmap",
 * "primitive patterning"). The tile and stipple origin is the GC's ts
 * origin plus the drawable's, as in fb.
 * A tile or stipple of at most 32 x 32 is one of the board's pattern
 * arrays (xo_pattern.c) and a fill one PATTERN packet (§4.4: "pattern
 * table selection and ... offset and repeat count in the pattern
 * domain"); larger ones are expanded by the host into the data buffer.
 */
#include "xo_priv.h"

#include <string.h>

/* Solid rectangles up to this many rows and columns go out as spans. */
#define XO_RECT_SPANS 4

static int pmod(int a, int m)
{
	int r = a % m;

	return r < 0 ? r + m : r;
}

void xo_span_init(xo_spanbuf *sb, xo_engine *eng)
{
	sb->eng = eng;
	sb->n = 0;
}

void xo_span_flush(xo_spanbuf *sb)
{
	if (sb->n)
		tb_emit_spans(&sb->eng->cb, sb->xyw, sb->n);
	sb->n = 0;
}

/* A 32 bpp tile's rows in the data buffer once (xo_pattern_tile_data),
 * the rectangle one DMA_WRITE per piece of the tile it covers. */
static void fill_tiled_pieces(xo_engine *eng, PixmapPtr tile, int ox, int oy,
			      int x, int y, int w, int h)
{
	int tw = tile->drawable.width, th = tile->drawable.height;
	uint32_t off = xo_pattern_tile_data(eng, tile);

	for (int j = 0, ty = pmod(y - oy, th); j < h; ty = 0) {
		int nr = min(th - ty, h - j);

		for (int i = 0, tx = pmod(x - ox, tw); i < w; tx = 0) {
			int nc = min(tw - tx, w - i);

			tb_emit_dma(&eng->cb, TB_OP_DMA_WRITE,
				    TB_DMA_2D_UNPACKED, x + i, y + j, nc, nr,
				    off + ((uint32_t)ty * (uint32_t)tw +
					   (uint32_t)tx) * 4,
				    (uint32_t)tw * 4);
			i += nc;
		}
		j += nr;
	}
}

/* Tile rows needed for h destination rows from tile row ty0, expanded to
 * w pixels from screen x; then one DMA_WRITE per tile period. */
static void fill_tiled(xo_engine *eng, PixmapPtr tile, int ox, int oy, int x,
		       int y, int w, int h)
{
	if (tile->drawable.bitsPerPixel == 32) {
		fill_tiled_pieces(eng, tile, ox, oy, x, y, w, h);
		return;
	}
	int tw = tile->drawable.width, th = tile->drawable.height;
	int k = h < th ? h : th;
	int ty0 = pmod(y - oy, th), tx0 = pmod(x - ox, tw);
	uint32_t stride = (uint32_t)w * 4;
	uint32_t *px;
	uint32_t off = tb_data_alloc(&eng->cb, (size_t)stride * k, (void **)&px);

	for (int r = 0; r < k; r++) {
		const uint8_t *row = (const uint8_t *)tile->devPrivate.ptr +
			(size_t)((ty0 + r) % th) * tile->devKind;
		const uint32_t *src = (const uint32_t *)row;
		uint32_t *d = px + (size_t)r * w;
		int tx = tx0;

		/* a depth-8 tile's bytes widen to words (xo_depth8.c) */
		if (tile->drawable.bitsPerPixel == 8) {
			for (int i = 0; i < w; i++) {
				d[i] = row[tx];
				if (++tx == tw)
					tx = 0;
			}
			continue;
		}
		/* the tile row's pieces copied whole */
		for (int i = 0; i < w;) {
			int n = min(tw - tx, w - i);

			memcpy(d + i, src + tx, (size_t)n * 4);
			i += n;
			tx = 0;
		}
	}
	for (int j = 0; j < h; j += k) {
		int n = h - j < k ? h - j : k;

		tb_emit_dma(&eng->cb, TB_OP_DMA_WRITE, TB_DMA_2D_UNPACKED, x,
			    y + j, w, n, off, stride);
	}
}

static void fill_stippled(xo_engine *eng, PixmapPtr stip, int ox, int oy,
			  int x, int y, int w, int h, Bool opaque)
{
	int sw = stip->drawable.width, sh = stip->drawable.height;
	int k = h < sh ? h : sh;
	int sy0 = pmod(y - oy, sh), sx0 = pmod(x - ox, sw);
	uint32_t stride = (uint32_t)((w + 31) / 32) * 4;
	uint8_t *bits;
	uint32_t off = tb_data_alloc(&eng->cb, (size_t)stride * k,
				     (void **)&bits);

	memset(bits, 0, (size_t)stride * k);
	for (int r = 0; r < k; r++) {
		const uint8_t *src = (const uint8_t *)stip->devPrivate.ptr +
			(size_t)((sy0 + r) % sh) * stip->devKind;
		uint8_t *d = bits + (size_t)r * stride;
		int sx = sx0;

		for (int i = 0; i < w; i++) {
			if (src[sx >> 3] & (1u << (sx & 7)))
				d[i >> 3] |= (uint8_t)(1u << (i & 7));
			if (++sx == sw)
				sx = 0;
		}
	}
	for (int j = 0; j < h; j += k) {
		int n = h - j < k ? h - j : k;

		tb_emit_bitmap(&eng->cb, opaque ? TB_BITMAP_OPAQUE : 0, x,
			       y + j, w, n, off, stride, 0);
	}
}

/* A PATTERN rectangle from array slot: the pixel at (x, y) reads the
 * pattern at ((x - ox) mod pw, (y - oy) mod ph), which is the array's
 * (x + (-ox mod pw)) mod pw. Consecutive rectangles of one pattern join
 * one PATTERN list (a PolyFillRect costs the board one instruction). */
static void fill_pattern(xo_engine *eng, int slot, PixmapPtr pix,
			 enum tb_pattern_style style, int ox, int oy, int x,
			 int y, int w, int h)
{
	int pw = pix->drawable.width, ph = pix->drawable.height;

	tb_emit_pattern_join(&eng->cb, style, x, y, w, h, (uint32_t)slot,
			     (uint32_t)pmod(-ox, pw), (uint32_t)pmod(-oy, ph),
			     (uint32_t)pw, (uint32_t)ph);
}

void xo_fill_rect(xo_engine *eng, GCPtr gc, DrawablePtr d, int x, int y,
		  int w, int h)
{
	int ox = gc->patOrg.x + d->x, oy = gc->patOrg.y + d->y;
	int slot;

	if (w <= 0 || h <= 0)
		return;
	switch (gc->fillStyle) {
	case FillTiled:
		slot = xo_pattern_tile(eng, gc->tile.pixmap);
		if (slot >= 0) {
			fill_pattern(eng, slot, gc->tile.pixmap,
				     TB_PATTERN_TILED, ox, oy, x, y, w, h);
			return;
		}
		break;
	case FillStippled:
	case FillOpaqueStippled:
		slot = xo_pattern_stipple(eng, gc->stipple);
		if (slot >= 0) {
			fill_pattern(eng, slot, gc->stipple,
				     gc->fillStyle == FillStippled
					     ? TB_PATTERN_STIPPLED
					     : TB_PATTERN_OPAQUE_STIPPLED,
				     ox, oy, x, y, w, h);
			return;
		}
		break;
	}
	switch (gc->fillStyle) {
	case FillSolid:
		/* rectangles join the buffer's last FILL_RECT list, tiny
		 * ones its last SPANS packet (the board's narrow spans):
		 * small fills cost the board no packet each */
		if (h > XO_RECT_SPANS || w > XO_RECT_SPANS) {
			tb_emit_fill_rect_join(&eng->cb, x, y, w, h);
			break;
		}
		for (int r = 0; r < h; r++)
			tb_emit_span(&eng->cb, x, y + r, w);
		break;
	case FillTiled:
		fill_tiled(eng, gc->tile.pixmap, ox, oy, x, y, w, h);
		break;
	case FillStippled:
	case FillOpaqueStippled:
		fill_stippled(eng, gc->stipple, ox, oy, x, y, w, h,
			      gc->fillStyle == FillOpaqueStippled);
		break;
	}
}

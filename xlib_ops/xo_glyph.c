/*
 * Core-font text and PushPixels as BITMAP packets (§4.4 "bitmap: the
 * application of bitmaps apply to fonts, icons and images. Bitmaps can be
 * non-aligned"): glyph bits stay as the font holds them (LSB first, rows
 * padded to GLYPHPADBYTES) and go to the data buffer; the packet names the
 * first bit. PolyText / ImageText reach these through miPolyText8 and
 * friends, as in fb. Structure and clipping follow fbPolyGlyphBlt,
 * fbImageGlyphBlt and fbPushPixels, so text is fb's pixel for pixel.
 * A string whose glyphs do not overlap goes as one bitmap (the glyphs'
 * bits side by side in the data buffer, one BITMAP packet per clip box)
 * instead of a packet per glyph: each pixel is still drawn at most once,
 * so the result is the same for every raster op; opaque strings only when
 * their glyph boxes tile the string's box exactly.
 */
#include "xo_priv.h"

#include "dixfontstr.h"

#include <limits.h>

/* Bits w wide of an LSB-first glyph row ORed into row d at bit p. */
static void or_bits(uint8_t *d, int p, const uint8_t *src, int w)
{
	for (int k = 0; 8 * k < w; k++) {
		unsigned v = src[k];
		int q = p + 8 * k, s = q & 7;
		uint8_t hi;

		if (8 * k + 8 > w)
			v &= (1u << (w - 8 * k)) - 1;
		d[q >> 3] |= (uint8_t)(v << s);
		hi = s ? (uint8_t)(v >> (8 - s)) : 0;
		if (hi) /* non-zero only inside the row */
			d[(q >> 3) + 1] |= hi;
	}
}

typedef struct string_bits {
	int x, y, w, h;   /* the string's box on the screen */
	uint32_t off, stride;
} string_bits;

/* Lays the glyphs of a string (origin x, y) side by side into the data
 * buffer. FALSE (nothing emitted) when fewer than two glyphs have ink,
 * when ink boxes overlap or run right to left, or, with tile, unless the
 * boxes tile one rectangle edge to edge. */
static Bool string_bitmap(xo_engine *eng, int x, int y, unsigned int n,
			  CharInfoPtr *ppci, void *base, Bool tile,
			  string_bits *sb)
{
	int x1 = INT_MAX, y1 = INT_MAX, x2 = INT_MIN, y2 = INT_MIN;
	int prev = INT_MIN, cx = x;
	unsigned int inked = 0;
	uint8_t *bits;

	for (unsigned int i = 0; i < n; i++) {
		CharInfoPtr pci = ppci[i];
		int w = GLYPHWIDTHPIXELS(pci), h = GLYPHHEIGHTPIXELS(pci);
		int gx = cx + pci->metrics.leftSideBearing;
		int gy = y - pci->metrics.ascent;

		cx += pci->metrics.characterWidth;
		if (!w || !h) {
			if (tile)
				return FALSE;
			continue;
		}
		if (gx < prev)
			return FALSE;
		if (tile && inked &&
		    (gx != prev || gy != y1 || gy + h != y2))
			return FALSE;
		prev = gx + w;
		x1 = min(x1, gx);
		y1 = min(y1, gy);
		x2 = max(x2, gx + w);
		y2 = max(y2, gy + h);
		inked++;
	}
	if (inked < 2 || x2 - x1 > 8192 || y2 - y1 > 8192)
		return FALSE;
	sb->x = x1;
	sb->y = y1;
	sb->w = x2 - x1;
	sb->h = y2 - y1;
	sb->stride = (uint32_t)((sb->w + 31) / 32) * 4;
	/* tb_data_alloc hands out zeroed bytes */
	sb->off = tb_data_alloc(&eng->cb, (size_t)sb->stride * sb->h,
				(void **)&bits);
	cx = x;
	for (unsigned int i = 0; i < n; i++) {
		CharInfoPtr pci = ppci[i];
		int w = GLYPHWIDTHPIXELS(pci), h = GLYPHHEIGHTPIXELS(pci);
		int gx = cx + pci->metrics.leftSideBearing;
		int gy = y - pci->metrics.ascent;
		const uint8_t *g = FONTGLYPHBITS(base, pci);
		uint32_t gs = GLYPHWIDTHBYTESPADDED(pci);

		cx += pci->metrics.characterWidth;
		if (!w || !h)
			continue;
		for (int r = 0; r < h; r++)
			or_bits(bits + (size_t)(gy - y1 + r) * sb->stride,
				gx - x1, g + (size_t)r * gs, w);
	}
	return TRUE;
}

/* One BITMAP packet per clip box over the string's bits. */
static void string_emit(xo_engine *eng, RegionPtr clip, const string_bits *sb,
			Bool opaque)
{
	int nbox = RegionNumRects(clip);
	BoxPtr b = RegionRects(clip);

	for (; nbox--; b++) {
		int x1 = max(sb->x, b->x1), y1 = max(sb->y, b->y1);
		int x2 = min(sb->x + sb->w, b->x2);
		int y2 = min(sb->y + sb->h, b->y2);

		if (x1 >= x2 || y1 >= y2)
			continue;
		tb_emit_bitmap(&eng->cb, opaque ? TB_BITMAP_OPAQUE : 0, x1, y1,
			       x2 - x1, y2 - y1,
			       sb->off + (uint32_t)(y1 - sb->y) * sb->stride,
			       sb->stride, (uint32_t)(x1 - sb->x));
	}
}

void xo_PolyGlyphBlt(DrawablePtr d, GCPtr gc, int x, int y,
		     unsigned int nglyph, CharInfoPtr *ppci, void *base)
{
	xo_engine *eng = xo_screen_engine(d->pScreen);
	string_bits sb;

	x += d->x;
	y += d->y;
	if (gc->fillStyle == FillSolid &&
	    string_bitmap(eng, x, y, nglyph, ppci, base, FALSE, &sb)) {
		xo_load_gc(eng, gc);
		string_emit(eng, fbGetCompositeClip(gc), &sb, FALSE);
		xo_maybe_flush(eng);
		return;
	}
	while (nglyph--) {
		CharInfoPtr pci = *ppci++;
		int w = GLYPHWIDTHPIXELS(pci), h = GLYPHHEIGHTPIXELS(pci);

		if (w && h)
			xo_push_image(eng, gc, d, FONTGLYPHBITS(base, pci),
				      GLYPHWIDTHBYTESPADDED(pci), 0,
				      x + pci->metrics.leftSideBearing,
				      y - pci->metrics.ascent, w, h);
		x += pci->metrics.characterWidth;
	}
	xo_maybe_flush(eng);
}

void xo_ImageGlyphBlt(DrawablePtr d, GCPtr gc, int x, int y,
		      unsigned int nglyph, CharInfoPtr *ppci, void *base)
{
	xo_engine *eng = xo_screen_engine(d->pScreen);
	FbGCPrivPtr fp = fbGetGCPrivate(gc);
	RegionPtr clip = fbGetCompositeClip(gc);
	Bool opaque;
	string_bits sb;

	x += d->x;
	y += d->y;
	xo_begin(eng);
	xo_reg(eng, TB_REG_PLANEMASK, (uint32_t)fp->pm);
	xo_reg(eng, TB_REG_ROP, GXcopy);
	xo_reg(eng, TB_REG_FG, (uint32_t)fp->fg);
	xo_reg(eng, TB_REG_BG, (uint32_t)fp->bg);
	/* fb fills the background box first unless the font is a terminal
	 * font and fb's glyph fast path is off (then glyphs go opaque) */
	if (TERMINALFONT(gc->font) && fp->and != 0) {
		opaque = TRUE;
	} else {
		int wb = 0, xb = x, yb = y - FONTASCENT(gc->font);
		int hb = FONTASCENT(gc->font) + FONTDESCENT(gc->font);
		int nbox = RegionNumRects(clip);
		BoxPtr b = RegionRects(clip);

		for (unsigned int i = 0; i < nglyph; i++)
			wb += ppci[i]->metrics.characterWidth;
		if (wb < 0) {
			xb += wb;
			wb = -wb;
		}
		xo_load_fg(eng, (uint32_t)fp->bg);
		for (; nbox--; b++) {
			int x1 = max(xb, b->x1), y1 = max(yb, b->y1);
			int x2 = min(xb + wb, b->x2), y2 = min(yb + hb, b->y2);

			if (x1 < x2 && y1 < y2)
				tb_emit_fill_rect_join(&eng->cb, x1, y1,
						       x2 - x1, y2 - y1);
		}
		xo_load_fg(eng, (uint32_t)fp->fg);
		opaque = FALSE;
	}
	if (string_bitmap(eng, x, y, nglyph, ppci, base, opaque, &sb)) {
		string_emit(eng, clip, &sb, opaque);
		xo_maybe_flush(eng);
		return;
	}
	while (nglyph--) {
		CharInfoPtr pci = *ppci++;
		int w = GLYPHWIDTHPIXELS(pci), h = GLYPHHEIGHTPIXELS(pci);

		if (w && h)
			xo_bitmap_clipped(eng, clip, FONTGLYPHBITS(base, pci),
					  GLYPHWIDTHBYTESPADDED(pci), 0,
					  x + pci->metrics.leftSideBearing,
					  y - pci->metrics.ascent, w, h, opaque);
		x += pci->metrics.characterWidth;
	}
	xo_maybe_flush(eng);
}

void xo_PushPixels(GCPtr gc, PixmapPtr bitmap, DrawablePtr d, int dx, int dy,
		   int xorg, int yorg)
{
	xo_engine *eng = xo_screen_engine(d->pScreen);

	xo_push_image(eng, gc, d, bitmap->devPrivate.ptr,
		      (uint32_t)bitmap->devKind, 0, xorg, yorg, dx, dy);
	xo_maybe_flush(eng);
}

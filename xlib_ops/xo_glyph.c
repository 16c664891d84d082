/*
 * Core-font text and PushPixels as BITMAP packets (§4.4 "bitmap: the
 * application of bitmaps apply to fonts, icons and images. Bitmaps can be
 * non-aligned"): glyph bits stay as the font holds them (LSB first, rows
 * padded to GLYPHPADBYTES) and go to the data buffer; the packet names the
 * first bit. PolyText / ImageText reach these through miPolyText8 and
 * friends, as in fb. Structure and clipping follow fbPolyGlyphBlt,
 * fbImageGlyphBlt and fbPushPixels, so text is fb's pixel for pixel.
 */
#include "xo_priv.h"

#include "dixfontstr.h"

void xo_PolyGlyphBlt(DrawablePtr d, GCPtr gc, int x, int y,
		     unsigned int nglyph, CharInfoPtr *ppci, void *base)
{
	xo_engine *eng = xo_screen_engine(d->pScreen);

	x += d->x;
	y += d->y;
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
				tb_emit_fill_rect(&eng->cb, x1, y1, x2 - x1,
						  y2 - y1);
		}
		xo_load_fg(eng, (uint32_t)fp->fg);
		opaque = FALSE;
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

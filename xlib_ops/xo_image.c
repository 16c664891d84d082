/*
 * Images between client and window: PutImage as IOP DMA (§3.1, 2D unpacked
 * for ZPixmap) or BITMAP packets (XYBitmap opaque with fg/bg, XYPixmap one
 * opaque bitmap per plane under a one-plane mask, as fbPutImage does);
 * GetImage and GetSpans as DMA_READ into system memory, after which fb's
 * own GetImage formats the pixels (so planes and formats are fb's).
 */
#include "xo_priv.h"

#include <stdlib.h>
#include <string.h>

void xo_PutImage(DrawablePtr d, GCPtr gc, int depth, int x, int y, int w,
		 int h, int leftPad, int format, char *image)
{
	xo_engine *eng = xo_screen_engine(d->pScreen);
	RegionPtr clip = fbGetCompositeClip(gc);
	uint32_t stride;

	x += d->x;
	y += d->y;
	xo_load_gc(eng, gc);
	switch (format) {
	case XYBitmap:
		stride = BitmapBytePad(w + leftPad);
		xo_bitmap_clipped(eng, clip, (const uint8_t *)image, stride,
				  leftPad, x, y, w, h, TRUE);
		break;
	case XYPixmap:
		stride = BitmapBytePad(w + leftPad);
		xo_reg(eng, TB_REG_FG, 0xffffffffu);
		xo_reg(eng, TB_REG_BG, 0);
		for (unsigned long i = 1ul << (d->depth - 1); i; i >>= 1) {
			if (i & gc->planemask) {
				xo_reg(eng, TB_REG_PLANEMASK, (uint32_t)i);
				xo_bitmap_clipped(eng, clip,
						  (const uint8_t *)image, stride,
						  leftPad, x, y, w, h, TRUE);
			}
			image += (size_t)stride * h;
		}
		break;
	case ZPixmap: {
		int nbox = RegionNumRects(clip);
		BoxPtr b = RegionRects(clip);
		Bool uploaded = FALSE;
		uint32_t off = 0;
		Bool p8 = xo_depth_packed8(d->depth);

		stride = PixmapBytePad(w, d->depth);
		for (; nbox--; b++) {
			int x1 = max(x, b->x1), y1 = max(y, b->y1);
			int x2 = min(x + w, b->x2), y2 = min(y + h, b->y2);

			if (x1 >= x2 || y1 >= y2)
				continue;
			if (!uploaded) {
				off = tb_data_append(&eng->cb, image,
						     (size_t)stride * h);
				uploaded = TRUE;
			}
			tb_emit_dma(&eng->cb, TB_OP_DMA_WRITE,
				    p8 ? TB_DMA_2D_PACKED8 : TB_DMA_2D_UNPACKED,
				    x1, y1, x2 - x1, y2 - y1,
				    off + (uint32_t)(y1 - y) * stride +
				    (uint32_t)(x1 - x) * (p8 ? 1 : 4), stride);
		}
		break;
	}
	}
	xo_maybe_flush(eng);
}

void xo_GetImage(DrawablePtr d, int x, int y, int w, int h,
		 unsigned int format, unsigned long planemask, char *dst)
{
	ScreenPtr screen = d->pScreen;
	xo_screen *s = xo_scr(screen);
	uint32_t *px;
	PixmapPtr tmp;

	if (!xo_in_engine(d) || w <= 0 || h <= 0) {
		screen->GetImage = s->GetImage;
		(*screen->GetImage)(d, x, y, w, h, format, planemask, dst);
		s->GetImage = screen->GetImage;
		screen->GetImage = xo_GetImage;
		return;
	}
	px = malloc((size_t)w * h * 4);
	if (!px)
		return;
	if (xo_read_rect(s->eng, x + d->x, y + d->y, w, h, px,
			 (uint32_t)w * 4)) {
		int bpp = 32, pitch = w * 4;

		if (xo_depth_packed8(d->depth)) {
			bpp = 8;
			pitch = PixmapBytePad(w, d->depth);
			xo_narrow8((uint8_t *)px, (size_t)pitch, px,
				   (size_t)w * 4, w, h);
		}
		tmp = GetScratchPixmapHeader(screen, w, h, d->depth, bpp,
					     pitch, px);
		if (tmp) {
			fbGetImage(&tmp->drawable, 0, 0, w, h, format,
				   planemask, dst);
			FreeScratchPixmapHeader(tmp);
		}
	}
	free(px);
}

/* GetSpans of a depth-8 window: words read, their low bytes kept. */
static void get_spans8(xo_engine *eng, DrawablePtr d, DDXPointPtr ppt,
		       int *pwidth, int nspans, char *dst)
{
	for (; nspans--; ppt++, pwidth++) {
		int x = ppt->x, w = *pwidth;
		int x1 = max(x, 0), x2 = min(x + w, TB_QUAD_W);
		uint32_t *row;

		if (w <= 0)
			continue;
		memset(dst, 0, (size_t)w);
		if (ppt->y >= 0 && ppt->y < TB_QUAD_H && x1 < x2 &&
		    (row = malloc((size_t)(x2 - x1) * 4))) {
			if (xo_read_rect(eng, x1, ppt->y, x2 - x1, 1, row,
					 (uint32_t)(x2 - x1) * 4))
				xo_narrow8((uint8_t *)dst + (x1 - x), 0, row,
					   0, x2 - x1, 1);
			free(row);
		}
		dst += PixmapBytePad(w, d->depth);
	}
}

void xo_GetSpans(DrawablePtr d, int wmax, DDXPointPtr ppt, int *pwidth,
		 int nspans, char *dst)
{
	ScreenPtr screen = d->pScreen;
	xo_screen *s = xo_scr(screen);

	if (!xo_in_engine(d)) {
		screen->GetSpans = s->GetSpans;
		(*screen->GetSpans)(d, wmax, ppt, pwidth, nspans, dst);
		s->GetSpans = screen->GetSpans;
		screen->GetSpans = xo_GetSpans;
		return;
	}
	xo_flush(s->eng);
	if (xo_depth_packed8(d->depth)) {
		get_spans8(s->eng, d, ppt, pwidth, nspans, dst);
		return;
	}
	while (nspans--) {
		int x = ppt->x, w = *pwidth;

		/* fb reads whatever the screen pixmap holds; stay inside it */
		if (ppt->y >= 0 && ppt->y < TB_QUAD_H && w > 0) {
			int x1 = max(x, 0), x2 = min(x + w, TB_QUAD_W);

			memset(dst, 0, (size_t)w * 4);
			if (x1 < x2)
				xo_read_rect(s->eng, x1, ppt->y, x2 - x1, 1,
					     dst + (x1 - x) * 4,
					     (uint32_t)(x2 - x1) * 4);
		}
		dst += PixmapBytePad(w, d->depth);
		ppt++;
		pwidth++;
	}
}

/*
 * RENDER's CompositeGlyphs onto a window (§4.5): what fbGlyphs does
 * through pixman_composite_glyphs, with the final composite on the board.
 * The glyphs are the server's glyph pictures (a8, a1 or a8r8g8b8 pixmaps
 * in system memory, the glyph cache the host holds). With a mask format
 * they are ADDed into a mask of the glyphs' extents in system memory by
 * pixman (an alpha-only glyph into a mask with colour channels through a
 * white source, as pixman does), and the source is composited through the
 * mask (component alpha when it has colour channels) by COMPOSITE
 * packets, the mask's rows brought in by DMA; without a mask format each
 * glyph is the mask of its own composite. The composites go through
 * CompositePicture, so what the board cannot do exactly is a counted
 * fallback in xo_Composite.
 */
#include "xo_render_priv.h"

#include "mipict.h"

static pixman_image_t *pixmap_image(PixmapPtr pix, CARD32 format)
{
	return pixman_image_create_bits((pixman_format_code_t)format,
					pix->drawable.width,
					pix->drawable.height,
					pix->devPrivate.ptr, pix->devKind);
}

/* pixman_glyph_get_extents: every glyph with a picture counts. */
static Bool glyph_extents(ScreenPtr screen, int nlist, GlyphListPtr list,
			  GlyphPtr *glyphs, BoxRec *e)
{
	int x = 0, y = 0, x1 = MAXSHORT, y1 = MAXSHORT, x2 = MINSHORT,
	    y2 = MINSHORT;
	for (; nlist--; list++) {
		x += list->xOff;
		y += list->yOff;
		for (int n = list->len; n--; glyphs++) {
			GlyphPtr g = *glyphs;
			if (GetGlyphPicture(g, screen)) {
				x1 = min(x1, x - g->info.x);
				y1 = min(y1, y - g->info.y);
				x2 = max(x2, x - g->info.x + g->info.width);
				y2 = max(y2, y - g->info.y + g->info.height);
			}
			x += g->info.xOff;
			y += g->info.yOff;
		}
	}
	if (x2 <= x1 || y2 <= y1)
		return FALSE;
	*e = (BoxRec){ (short)x1, (short)y1, (short)x2, (short)y2 };
	return TRUE;
}

/* pixman's add_glyphs into the mask image at offset (ox, oy). */
static Bool add_glyphs(ScreenPtr screen, pixman_image_t *mask, CARD32 mfmt,
		       int ox, int oy, int nlist, GlyphListPtr list,
		       GlyphPtr *glyphs)
{
	static const pixman_color_t white = { 0xffff, 0xffff, 0xffff, 0xffff };
	pixman_image_t *wimg = NULL;
	int x = 0, y = 0;
	Bool ok = TRUE;
	for (; nlist--; list++) {
		x += list->xOff;
		y += list->yOff;
		for (int n = list->len; n--; glyphs++) {
			GlyphPtr g = *glyphs;
			PicturePtr gp = GetGlyphPicture(g, screen);
			if (gp && gp->pDrawable) {
				pixman_image_t *gi = pixmap_image(
					(PixmapPtr)gp->pDrawable, gp->format);
				Bool alpha_only = PICT_FORMAT_TYPE(gp->format) ==
							  PICT_TYPE_A &&
						  PICT_FORMAT_TYPE(mfmt) !=
							  PICT_TYPE_A;
				if (alpha_only && !wimg)
					wimg = pixman_image_create_solid_fill(
						&white);
				if (!gi || (alpha_only && !wimg)) {
					ok = FALSE;
				} else {
					pixman_image_composite32(
						PIXMAN_OP_ADD,
						alpha_only ? wimg : gi,
						alpha_only ? gi : NULL, mask,
						0, 0, 0, 0, ox + x - g->info.x,
						oy + y - g->info.y,
						g->info.width, g->info.height);
				}
				if (gi)
					pixman_image_unref(gi);
			}
			x += g->info.xOff;
			y += g->info.yOff;
		}
	}
	if (wimg)
		pixman_image_unref(wimg);
	return ok;
}

static void glyphs_no_mask(CARD8 op, PicturePtr src, PicturePtr dst,
			   INT16 xs, INT16 ys, int nlist, GlyphListPtr list,
			   GlyphPtr *glyphs)
{
	ScreenPtr screen = dst->pDrawable->pScreen;
	int x = 0, y = 0, xd = list->xOff, yd = list->yOff;
	for (; nlist--; list++) {
		x += list->xOff;
		y += list->yOff;
		for (int n = list->len; n--; glyphs++) {
			GlyphPtr g = *glyphs;
			PicturePtr gp = GetGlyphPicture(g, screen);
			if (gp)
				CompositePicture(op, src, gp, dst,
						 xs + (x - g->info.x) - xd,
						 ys + (y - g->info.y) - yd, 0, 0,
						 x - g->info.x, y - g->info.y,
						 g->info.width, g->info.height);
			x += g->info.xOff;
			y += g->info.yOff;
		}
	}
}

Bool xo_render_glyphs(CARD8 op, PicturePtr src, PicturePtr dst,
		      PictFormatPtr mf, INT16 xs, INT16 ys, int nlist,
		      GlyphListPtr list, GlyphPtr *glyphs, const char **why)
{
	ScreenPtr screen = dst->pDrawable->pScreen;
	BoxRec e;
	int error;

	if (!mf) {
		glyphs_no_mask(op, src, dst, xs, ys, nlist, list, glyphs);
		return TRUE;
	}
	/* a PictFormat's code leaves out the bits per pixel (fbGlyphs adds
	 * the depth, which is the bpp of these formats) */
	CARD32 mfmt = mf->format | (CARD32)mf->depth << 24;
	if (mfmt != PICT_a8 && mfmt != PICT_a1 && mfmt != PICT_a8r8g8b8) {
		*why = "mask format not a8, a1 or a8r8g8b8";
		return FALSE;
	}
	if (!glyph_extents(screen, nlist, list, glyphs, &e))
		return TRUE;
	int w = e.x2 - e.x1, h = e.y2 - e.y1;
	PixmapPtr pix = (*screen->CreatePixmap)(screen, w, h, mf->depth,
						CREATE_PIXMAP_USAGE_SCRATCH);
	if (!pix) {
		*why = "out of memory for the glyph mask";
		return FALSE;
	}
	pixman_image_t *mi = pixmap_image(pix, mfmt);
	CARD32 ca = PICT_FORMAT_A(mf->format) && PICT_FORMAT_RGB(mf->format);
	PicturePtr mask = mi ? CreatePicture(0, &pix->drawable, mf,
					     CPComponentAlpha, &ca,
					     serverClient, &error)
			     : NULL;
	Bool ok = mask != NULL;
	if (ok) {
		memset(pix->devPrivate.ptr, 0, (size_t)pix->devKind * h);
		ok = add_glyphs(screen, mi, mfmt, -e.x1, -e.y1, nlist,
				list, glyphs);
	}
	if (!ok)
		*why = mask ? "a glyph picture pixman cannot read"
			    : "out of memory for the glyph mask";
	if (ok)
		CompositePicture(op, src, mask, dst, xs + e.x1 - list->xOff,
				 ys + e.y1 - list->yOff, 0, 0, e.x1, e.y1, w, h);
	if (mask)
		FreePicture(mask, 0);
	if (mi)
		pixman_image_unref(mi);
	(*screen->DestroyPixmap)(pix);
	return ok;
}

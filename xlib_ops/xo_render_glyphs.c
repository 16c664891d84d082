/*
 * RENDER's CompositeGlyphs onto a window (§4.5): what fbGlyphs does
 * through pixman_composite_glyphs, with the final composite on the board.
 * The glyphs are the server's glyph pictures (a8, a1 or a8r8g8b8 pixmaps
 * in system memory, the glyph cache the host holds). With a mask format
 * they are ADDed into a mask of the glyphs' extents built in the engine's
 * data buffer (saturating adds, pixman's ADD exactly; an alpha-only glyph
 * into a mask with colour channels as through a white source, as pixman
 * does), and the source is composited through the mask (component alpha
 * when it has colour channels) by COMPOSITE packets, the mask's rows
 * read by the IOP's DMA where the host wrote them; without a mask format
 * each glyph is the mask of its own composite (CompositePicture). When
 * the board cannot do a composite exactly, the mask goes into a scratch
 * pixmap and CompositePicture, a counted fallback in xo_Composite.
 */
#include "xo_render_priv.h"

#include "mipict.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

/* d[i] = min(d[i] + s[i], 255): pixman's ADD on 8-bit channels */
static void add_sat_bytes(uint8_t *d, const uint8_t *s, size_t n)
{
	size_t i = 0;
#if defined(__SSE2__)
	for (; i + 16 <= n; i += 16)
		_mm_storeu_si128((__m128i *)(void *)(d + i), _mm_adds_epu8(
			_mm_loadu_si128((const __m128i *)(const void *)(d + i)),
			_mm_loadu_si128((const __m128i *)(const void *)(s + i))));
#endif
	for (; i < n; i++) {
		unsigned v = d[i] + s[i];
		d[i] = (uint8_t)(v > 255 ? 255 : v);
	}
}

/* An a1 glyph ORed into an a1 mask (pixman's ADD of two 1-bit images:
 * 0 or 255 each, saturated), its corner at (gx, gy); the glyph's bits
 * beyond its width are left out (its pixmap's padding is not defined). */
static void or_glyph_a1(PixmapPtr gpix, int gx, int gy, uint8_t *bits,
			size_t stride, int w, int h)
{
	int gw = gpix->drawable.width;
	int x0 = max(gx, 0), x1 = min(gx + gw, w);
	int y0 = max(gy, 0), y1 = min(gy + (int)gpix->drawable.height, h);
	for (int y = y0; y < y1; y++) {
		const uint8_t *grow = (const uint8_t *)gpix->devPrivate.ptr +
				      (size_t)(y - gy) * (size_t)gpix->devKind;
		uint8_t *mrow = bits + (size_t)y * stride;
		for (int x = x0; x < x1;) {
			int k = x - gx; /* the glyph's bit */
			int n = min(8 - (k & 7), x1 - x);
			unsigned b = (unsigned)(grow[k >> 3] >> (k & 7)) &
				     ((1u << n) - 1);
			/* n bits from mask bit x on */
			unsigned sh = (unsigned)x & 7;
			mrow[x >> 3] |= (uint8_t)(b << sh);
			if (sh + (unsigned)n > 8)
				mrow[(x >> 3) + 1] |= (uint8_t)(b >> (8 - sh));
			x += n;
		}
	}
}

/* Saturating ADD of glyph g (picture gp, its corner at (gx, gy) of the
 * mask) into a mask of format mfmt (a8, a8r8g8b8; a1 for a1 glyphs) at
 * bits / stride,
 * w x h: what pixman's ADD of the glyph (an alpha-only glyph into a mask
 * with colour channels through a white source) computes, since neither
 * multiplies (white IN a = a exactly). FALSE when the glyph's format is
 * not a8, a1 or a8r8g8b8 (the caller uses pixman then). */
static Bool add_glyph_direct(PicturePtr gp, const GlyphRec *g, int gx,
			     int gy, uint8_t *bits, size_t stride, int w,
			     int h, CARD32 mfmt)
{
	PixmapPtr gpix = (PixmapPtr)gp->pDrawable;
	CARD32 gf = gp->format;
	if ((gf != PICT_a8 && gf != PICT_a1 && gf != PICT_a8r8g8b8) ||
	    gpix->drawable.bitsPerPixel != PIXMAN_FORMAT_BPP(gf))
		return FALSE;
	if (mfmt == PICT_a1) {
		if (gf != PICT_a1)
			return FALSE; /* pixman's ADD and its a1 store */
		or_glyph_a1(gpix, gx, gy, bits, stride, w, h);
		return TRUE;
	}
	Bool argb_mask = mfmt == PICT_a8r8g8b8;
	int x0 = max(gx, 0), x1 = min(gx + (int)gpix->drawable.width, w);
	int y0 = max(gy, 0), y1 = min(gy + (int)gpix->drawable.height, h);
	(void)g;
	if (x1 <= x0)
		return TRUE;
	/* the same format's bytes: one saturating add per row */
	Bool same = (gf == PICT_a8r8g8b8 && argb_mask) ||
		    (gf == PICT_a8 && !argb_mask);
	size_t bpp = gf == PICT_a8r8g8b8 ? 4 : 1;
	for (int y = y0; y < y1; y++) {
		const uint8_t *grow = (const uint8_t *)gpix->devPrivate.ptr +
				      (size_t)(y - gy) * (size_t)gpix->devKind;
		uint8_t *mrow = bits + (size_t)y * stride;
		if (same) {
			add_sat_bytes(mrow + bpp * (size_t)x0,
				      grow + bpp * (size_t)(x0 - gx),
				      bpp * (size_t)(x1 - x0));
			continue;
		}
		for (int x = x0; x < x1; x++) {
			int k = x - gx;
			if (gf == PICT_a8r8g8b8) {
				const uint8_t *sp = grow + 4 * k;
				if (argb_mask) {
					uint8_t *dp = mrow + 4 * x;
					for (int c = 0; c < 4; c++) {
						unsigned v = dp[c] + sp[c];
						dp[c] = (uint8_t)(v > 255 ? 255 : v);
					}
				} else {
					unsigned v = mrow[x] + sp[3];
					mrow[x] = (uint8_t)(v > 255 ? 255 : v);
				}
				continue;
			}
			unsigned a = gf == PICT_a8 ? grow[k]
				     : (grow[k >> 3] >> (k & 7) & 1) * 255u;
			if (!a)
				continue;
			if (argb_mask) {
				uint8_t *dp = mrow + 4 * x;
				for (int c = 0; c < 4; c++) {
					unsigned v = dp[c] + a;
					dp[c] = (uint8_t)(v > 255 ? 255 : v);
				}
			} else {
				unsigned v = mrow[x] + a;
				mrow[x] = (uint8_t)(v > 255 ? 255 : v);
			}
		}
	}
	return TRUE;
}

/* The mask of the glyphs' extents e built in the engine's data buffer
 * (system memory the IOP's DMA reads) and the source composited through
 * it on the board: no scratch pixmap, picture or copy. FALSE (nothing
 * drawn) when the board cannot do the composite; the caller then goes
 * the way of a mask picture. */
static Bool glyphs_in_data(CARD8 op, PicturePtr src, PicturePtr dst,
			   PictFormatPtr mf, CARD32 mfmt, const BoxRec *e,
			   INT16 xs, INT16 ys, int nlist, GlyphListPtr list,
			   GlyphPtr *glyphs)
{
	ScreenPtr screen = dst->pDrawable->pScreen;
	xo_engine *eng = xo_screen_engine(screen);
	const char *why;
	int w = e->x2 - e->x1, h = e->y2 - e->y1;
	int bpp = PIXMAN_FORMAT_BPP(mfmt);
	size_t stride = ((size_t)w * (size_t)bpp + 31) / 32 * 4;

	if (stride * (size_t)h > (16u << 20) ||
	    !xo_render_source_ok(op, src, dst, &why))
		return FALSE;
	void *p;
	uint32_t off = tb_data_alloc(&eng->cb, stride * (size_t)h, &p);
	pixman_image_t *mi = NULL;
	int x = 0, y = 0;
	GlyphListPtr l = list;
	GlyphPtr *gl = glyphs;
	for (int nl = nlist; nl--; l++) {
		x += l->xOff;
		y += l->yOff;
		for (int n = l->len; n--; gl++) {
			GlyphPtr g = *gl;
			PicturePtr gp = GetGlyphPicture(g, screen);
			int gx = x - g->info.x - e->x1, gy = y - g->info.y - e->y1;
			if (gp && gp->pDrawable &&
			    !add_glyph_direct(gp, g, gx, gy, p, stride, w, h,
					      mfmt)) {
				/* another glyph format: pixman's ADD */
				if (!mi)
					mi = pixman_image_create_bits(
						(pixman_format_code_t)mfmt, w,
						h, p, (int)stride);
				struct _GlyphList one = { .xOff = (INT16)x,
							  .yOff = (INT16)y,
							  .len = 1 };
				if (!mi || !add_glyphs(screen, mi, mfmt, -e->x1,
						       -e->y1, 1, &one, gl)) {
					if (mi)
						pixman_image_unref(mi);
					return FALSE;
				}
			}
			x += g->info.xOff;
			y += g->info.yOff;
		}
	}
	if (mi)
		pixman_image_unref(mi);
	tb_cmp_image m = { .kind = TB_CMP_DATA,
			   .fmt = mfmt == PICT_a8 ? TB_CFMT_A8
				  : mfmt == PICT_a1 ? TB_CFMT_A1
						    : TB_CFMT_A8R8G8B8,
			   .a0 = off, .a1 = (uint32_t)stride, .w = w, .h = h };
	Bool ca = PICT_FORMAT_A(mf->format) && PICT_FORMAT_RGB(mf->format);
	return xo_render_composite_data(op, src, &m, ca, dst,
					xs + e->x1 - list->xOff,
					ys + e->y1 - list->yOff, e->x1, e->y1,
					w, h, &why);
}

Bool xo_render_glyphs(CARD8 op, PicturePtr src, PicturePtr dst,
		      PictFormatPtr mf, INT16 xs, INT16 ys, int nlist,
		      GlyphListPtr list, GlyphPtr *glyphs, const char **why)
{
	ScreenPtr screen = dst->pDrawable->pScreen;
	BoxRec e;
	int error;

	if (!mf) {
		/* a glyph's composite the board cannot do goes to fbGlyphs
		 * whole: pixman_composite_glyphs_no_mask's pixels are not
		 * always those of one composite per glyph (a disjoint
		 * operator through component-alpha glyphs: xdiff -seeds 755) */
		if (!xo_render_source_ok(op, src, dst, why))
			return FALSE;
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
	if (glyphs_in_data(op, src, dst, mf, mfmt, &e, xs, ys, nlist, list,
			   glyphs))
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

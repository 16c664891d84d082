/*
 * RENDER's Composite on a window as COMPOSITE packets (§4.5 compositing,
 * ISA 3): the destination in the rgba quadrant, the source and mask
 * solid, pixmaps in system memory (their rows brought in by the IOP's
 * DMA through the data buffer) or windows (SRC_QUAD), with pixman's
 * arithmetic on the board (hwemu/compositing.c). The region is pixman's
 * own for fbComposite: the destination rectangle cut by the picture's
 * composite clip; sources are not clipped (repeat none reads transparent
 * outside the image, a window source reads the screen pixmap as fb's
 * does). Whatever the board cannot do exactly returns FALSE and goes to
 * pixman as a counted fallback (docs/render.md lists the cases).
 */
#include "xo_render_priv.h"

#include "mipict.h"

/* Largest image copied into the data buffer for one operand (pixels). */
#define XO_OPERAND_MAX_PIXELS (4u * 1024u * 1024u)

/* A pixmap operand at least this large (bytes the extents read) is read
 * by the IOP's DMA where it is, in the pixmap's own memory, instead of
 * being copied into the data buffer; smaller ones are copied, so that
 * their packets keep joining the engine's queued buffers. */
#define XO_OPERAND_REF_BYTES 4096u

typedef struct operand {
	tb_cmp_image img;
	Bool solid16;    /* solid whose 16-bit channels are not c * 257 */
	Bool opaque_fmt; /* a format without alpha, or a solid of 0xffff */
	Bool placed;     /* DATA rows already in the data buffer (img) */
	Bool ref;        /* DATA read in place: a0 is relative to bits */
	/* DATA: the pixmap's bits; QUAD: none. The image of pixman's
	 * coordinates is (ix, iy) + the pixmap: ox = ix + offset in it. */
	const uint8_t *bits;
	uint32_t stride;
	int bpp;
	int xoff, yoff; /* pixman's coordinates = picture's + these */
	int pw, ph;     /* the whole image pixman sees */
} operand;

static Bool cmp_format(CARD32 f, enum tb_cmp_format *out)
{
	switch (f) {
	case PICT_a8r8g8b8: *out = TB_CFMT_A8R8G8B8; return TRUE;
	case PICT_x8r8g8b8: *out = TB_CFMT_X8R8G8B8; return TRUE;
	case PICT_a8: *out = TB_CFMT_A8; return TRUE;
	case PICT_a1: *out = TB_CFMT_A1; return TRUE;
	}
	return FALSE;
}

static uint32_t solid_pixel(const xRenderColor *c, Bool *inexact)
{
	*inexact = c->alpha % 257 || c->red % 257 || c->green % 257 ||
		   c->blue % 257;
	return (uint32_t)(c->alpha >> 8) << 24 | (uint32_t)(c->red >> 8) << 16 |
	       (uint32_t)(c->green >> 8) << 8 | (uint32_t)(c->blue >> 8);
}

/* What the board can take of picture p as an operand, or FALSE. */
static Bool operand_of(PicturePtr p, operand *o, const char **why)
{
	memset(o, 0, sizeof(*o));
	if (!p) {
		o->img.kind = TB_CMP_NONE;
		o->opaque_fmt = TRUE;
		return TRUE;
	}
	if (p->alphaMap) {
		*why = "alpha map";
		return FALSE;
	}
	if (!p->pDrawable) {
		if (!p->pSourcePict ||
		    p->pSourcePict->type != SourcePictTypeSolidFill) {
			*why = "gradient";
			return FALSE;
		}
		const xRenderColor *c = &p->pSourcePict->solidFill.fullcolor;
		o->img.kind = TB_CMP_SOLID;
		o->img.fmt = TB_CFMT_A8R8G8B8;
		o->img.a0 = solid_pixel(c, &o->solid16);
		o->opaque_fmt = c->alpha == 0xffff;
		return TRUE;
	}
	if (p->transform) {
		*why = "transform";
		return FALSE;
	}
	if (p->filter == PictFilterConvolution) {
		*why = "convolution filter";
		return FALSE;
	}
	if (p->repeatType != RepeatNone && p->repeatType != RepeatNormal) {
		*why = "pad or reflect repeat";
		return FALSE;
	}
	enum tb_cmp_format fmt;
	if (!cmp_format(p->format, &fmt)) {
		*why = "picture format";
		return FALSE;
	}
	DrawablePtr d = p->pDrawable;
	o->img.fmt = fmt;
	o->img.repeat = p->repeatType == RepeatNormal;
	o->opaque_fmt = fmt == TB_CFMT_X8R8G8B8;
	if (xo_in_engine(d)) {
		PixmapPtr spix = (*d->pScreen->GetScreenPixmap)(d->pScreen);
		if (fmt > TB_CFMT_X8R8G8B8 || o->img.repeat) {
			*why = "window source not 32-bit or repeated";
			return FALSE;
		}
		o->img.kind = TB_CMP_QUAD;
		o->xoff = d->type == DRAWABLE_WINDOW ? d->x : 0;
		o->yoff = d->type == DRAWABLE_WINDOW ? d->y : 0;
		o->pw = spix->drawable.width;
		o->ph = spix->drawable.height;
		return TRUE;
	}
	if (d->type != DRAWABLE_PIXMAP) {
		*why = "redirected window";
		return FALSE;
	}
	PixmapPtr pix = (PixmapPtr)d;
	int bpp = fmt == TB_CFMT_A1 ? 1 : fmt == TB_CFMT_A8 ? 8 : 32;
	if (d->bitsPerPixel != bpp || !pix->devPrivate.ptr) {
		*why = "pixmap depth";
		return FALSE;
	}
	if (o->img.repeat && d->width == 1 && d->height == 1 && bpp != 1) {
		/* a repeated 1x1 pixmap is one colour, as pixman takes it
		 * (the usual source of text and trapezoids): a solid
		 * operand, its pixel read once rather than per run */
		const uint8_t *px = pix->devPrivate.ptr;
		uint32_t v = bpp == 8 ? (uint32_t)px[0] << 24
				      : *(const uint32_t *)(const void *)px;
		o->img.kind = TB_CMP_SOLID;
		o->img.fmt = TB_CFMT_A8R8G8B8;
		o->img.repeat = FALSE;
		o->img.a0 = fmt == TB_CFMT_X8R8G8B8 ? v | 0xff000000u : v;
		return TRUE;
	}
	o->img.kind = TB_CMP_DATA;
	o->bits = pix->devPrivate.ptr;
	o->stride = (uint32_t)pix->devKind;
	o->bpp = bpp;
	o->pw = d->width;
	o->ph = d->height;
	return TRUE;
}

/* pixman's opacity over the region's extents e (dest coordinates), with
 * the operand at (sx, sy) under the extents' corner. */
static Bool operand_opaque(const operand *o, const BoxRec *e, int sx, int sy)
{
	if (o->img.kind == TB_CMP_NONE || o->img.kind == TB_CMP_SOLID)
		return o->opaque_fmt;
	if (!o->opaque_fmt)
		return FALSE;
	return o->img.repeat ||
	       (sx >= 0 && sy >= 0 && sx + (e->x2 - e->x1) <= o->pw &&
		sy + (e->y2 - e->y1) <= o->ph);
}

/* Points the operand's image at what the region's extents e read, the
 * operand's pixel (sx, sy) under e's corner: a window's rectangle of the
 * screen, or a pixmap's rows copied into the data buffer (or, ref_ok and
 * large, left in the pixmap: o->ref). ox, oy are then relative to e's
 * corner (callers add the box's offset). */
static Bool operand_place(xo_engine *eng, operand *o, const BoxRec *e, int sx,
			  int sy, Bool ref_ok)
{
	tb_cmp_image *im = &o->img;
	if (im->kind == TB_CMP_NONE || im->kind == TB_CMP_SOLID)
		return TRUE;
	if (o->placed) { /* the whole image is in the data buffer */
		im->ox = sx;
		im->oy = sy;
		return TRUE;
	}
	int w = e->x2 - e->x1, h = e->y2 - e->y1;
	int x0 = 0, y0 = 0, x1 = o->pw, y1 = o->ph;
	if (!im->repeat) { /* only what the extents read */
		x0 = max(sx, 0);
		y0 = max(sy, 0);
		x1 = min(sx + w, o->pw);
		y1 = min(sy + h, o->ph);
	}
	if (x1 <= x0 || y1 <= y0) {
		/* reads nothing inside: every sample is transparent */
		im->kind = TB_CMP_SOLID;
		im->fmt = TB_CFMT_A8R8G8B8;
		im->a0 = 0;
		im->repeat = FALSE;
		return TRUE;
	}
	if (im->kind == TB_CMP_DATA && im->repeat && o->pw == 1 &&
	    o->ph == 1) {
		/* a repeated single pixel (how clients make a solid colour
		 * picture): every sample is that pixel, so it goes in the
		 * packet as a solid, as pixman takes it as one */
		uint32_t p = o->bpp == 32 ? *(const uint32_t *)(const void *)o->bits
			     : o->bpp == 8 ? (uint32_t)o->bits[0] << 24
			     : (o->bits[0] & 1) ? 0xff000000u : 0;
		if (im->fmt == TB_CFMT_X8R8G8B8)
			p |= 0xff000000u;
		im->kind = TB_CMP_SOLID;
		im->fmt = TB_CFMT_A8R8G8B8;
		im->a0 = p;
		im->repeat = FALSE;
		im->w = im->h = 0;
		im->ox = im->oy = 0;
		return TRUE;
	}
	if (im->kind == TB_CMP_DATA && o->bpp == 1)
		x0 &= ~7; /* whole bytes of the bitmap */
	if ((uint64_t)(x1 - x0) * (uint64_t)(y1 - y0) > XO_OPERAND_MAX_PIXELS)
		return FALSE;
	im->w = x1 - x0;
	im->h = y1 - y0;
	im->ox = sx - x0;
	im->oy = sy - y0;
	if (im->kind == TB_CMP_QUAD) {
		im->a0 = (uint32_t)x0;
		im->a1 = (uint32_t)y0;
		return TRUE;
	}
	size_t row = o->bpp == 32 ? (size_t)im->w * 4
		     : o->bpp == 8 ? (size_t)im->w : ((size_t)im->w + 7) / 8;
	size_t stride = (row + 3) & ~(size_t)3;
	if (ref_ok && stride * (size_t)im->h >= XO_OPERAND_REF_BYTES) {
		/* the rows where they are (submit_in_place) */
		o->ref = TRUE;
		im->a0 = (uint32_t)((size_t)y0 * o->stride +
				    (size_t)x0 * (size_t)o->bpp / 8);
		im->a1 = o->stride;
		return TRUE;
	}
	void *dst;
	im->a0 = tb_data_alloc(&eng->cb, stride * (size_t)im->h, &dst);
	im->a1 = (uint32_t)stride;
	const uint8_t *src = o->bits + (size_t)y0 * o->stride +
			     (size_t)x0 * (size_t)o->bpp / 8;
	for (int r = 0; r < im->h; r++)
		memcpy((uint8_t *)dst + (size_t)r * stride,
		       src + (size_t)r * o->stride, row);
	return TRUE;
}

/* Whether a screen operand reads pixels the composite writes. pixman
 * walks the clip boxes and, in each, the rows top down, so a source
 * overlapping its destination sees the rows it has already composited;
 * the board reads its operand as it was, so such a case stays on
 * pixman to stay exact. */
static Bool quad_overlaps(const operand *o, RegionPtr region)
{
	if (o->img.kind != TB_CMP_QUAD)
		return FALSE;
	BoxRec r = { .x1 = (short)o->img.a0, .y1 = (short)o->img.a1,
		     .x2 = (short)(o->img.a0 + o->img.w),
		     .y2 = (short)(o->img.a1 + o->img.h) };
	return RegionContainsRect(region, &r) != rgnOUT;
}

/* Packets that read a pixmap in place (o->ref) go in a command buffer of
 * their own whose data buffer is the pixmap's memory, submitted at once
 * after the engine's queued buffers: the IOP's DMA reads the rows in
 * system memory, and the request returns only after it has, so the
 * pixmap may change or go with the next request (the host-access wait
 * of tb_submit). */
static Bool submit_in_place(xo_engine *eng, const operand *o, tb_cmdbuf *cb)
{
	tb_status st;

	xo_flush(eng); /* the packets before this request run first */
	Bool ok = tb_submit(eng->board, cb->cmd, cb->ncmd, (void *)o->bits,
			    (size_t)o->stride * (size_t)o->ph, &st);
	if (!ok) {
		eng->submit_errors++;
		ErrorF("Xtitan: COMPOSITE from a pixmap in place failed: %s "
		       "(%s)\n", st.message, tb_error_name(st.error));
	}
	return ok;
}

/* xo_begin's registers, into a command buffer of one's own */
static void begin_regs(xo_engine *eng, tb_cmdbuf *cb)
{
	tb_emit_reg_join(cb, TB_REG_DST_QUAD, (uint32_t)eng->rgba_quad);
	tb_emit_reg_join(cb, TB_REG_SRC_QUAD, (uint32_t)eng->rgba_quad);
	tb_emit_reg_join(cb, TB_REG_WRITE_EN, TB_WE_DATA);
	tb_emit_reg_join(cb, TB_REG_CLIP_MODE, TB_CLIP_NONE);
	tb_emit_reg_join(cb, TB_REG_ZFUNC, TB_Z_ALWAYS);
}

/* The composite of operands so (source) and mo (mask, kind NONE for
 * none) from their pictures' coordinates (xs, ys), (xm, ym) onto dst at
 * (xd, yd), w x h: pixman's region, reduction and the packets. */
static Bool composite_operands(CARD8 op, PicturePtr src, operand *so,
			       operand *mo, Bool ca, PicturePtr dst, INT16 xs,
			       INT16 ys, INT16 xm, INT16 ym, INT16 xd, INT16 yd,
			       CARD16 w, CARD16 h, const char **why)
{
	DrawablePtr dd = dst->pDrawable;
	xo_engine *eng = xo_screen_engine(dd->pScreen);
	Bool has_mask = mo->img.kind != TB_CMP_NONE;
	enum tb_cmp_format dfmt = dst->format == PICT_x8r8g8b8
				  ? TB_CFMT_X8R8G8B8 : TB_CFMT_A8R8G8B8;

	/* pixman's region: the destination rectangle in the window's
	 * pixman coordinates, cut by the composite clip */
	BoxRec box = { .x1 = (short)max(dd->x + xd, MINSHORT),
		       .y1 = (short)max(dd->y + yd, MINSHORT),
		       .x2 = (short)min(dd->x + xd + w, MAXSHORT),
		       .y2 = (short)min(dd->y + yd + h, MAXSHORT) };
	RegionRec region;
	if (box.x2 <= box.x1 || box.y2 <= box.y1)
		return TRUE; /* nothing to draw */
	RegionInit(&region, &box, 1);
	RegionIntersect(&region, &region, dst->pCompositeClip);
	if (!RegionNotEmpty(&region)) {
		RegionUninit(&region);
		return TRUE;
	}
	const BoxRec *e = RegionExtents(&region);
	/* each operand's pixman coordinates under e's corner */
	int ssx = xs + so->xoff + (e->x1 - (dd->x + xd));
	int ssy = ys + so->yoff + (e->y1 - (dd->y + yd));
	int msx = xm + mo->xoff + (e->x1 - (dd->x + xd));
	int msy = ym + mo->yoff + (e->y1 - (dd->y + yd));
	enum tb_render_op bop = tb_composite_reduce(
		op, operand_opaque(so, e, ssx, ssy) &&
			    (!has_mask ||
			     (!ca && operand_opaque(mo, e, msx, msy))),
		dfmt == TB_CFMT_X8R8G8B8);
	if (bop == TB_RENDER_SATURATE &&
	    (so->solid16 || mo->solid16 || (ca && mo->opaque_fmt))) {
		/* pixman's float path reads 16-bit solids */
		RegionUninit(&region);
		*why = "saturate with a 16-bit solid";
		return FALSE;
	}
	if (src)
		miCompositeSourceValidate(src);
	xo_begin(eng);
	/* one operand may be read in place: the only one in system memory
	 * that is not already in the data buffer */
	Bool s_data = so->img.kind == TB_CMP_DATA,
	     m_data = mo->img.kind == TB_CMP_DATA;
	if (!operand_place(eng, so, e, ssx, ssy, !m_data) ||
	    !operand_place(eng, mo, e, msx, msy, !s_data)) {
		RegionUninit(&region);
		*why = "operand too large";
		return FALSE;
	}
	if (quad_overlaps(so, &region) || quad_overlaps(mo, &region)) {
		RegionUninit(&region);
		*why = "window operand overlapping the destination";
		return FALSE;
	}
	const operand *ref = so->ref ? so : mo->ref ? mo : NULL;
	/* several boxes of a window holding an Id: one packet over the
	 * extents under the clip mask (§4.4) */
	int nbox = RegionNumRects(&region), wid = -1;
	WindowPtr win = (WindowPtr)dd;
	if (!ref && nbox > 1 &&
	    RegionEqual(dst->pCompositeClip, &win->clipList))
		wid = xo_clip_id(eng, &win->clipList);
	const BoxRec *b = wid >= 0 ? e : RegionRects(&region);
	if (wid >= 0) {
		xo_clip_begin(eng, wid);
		nbox = 1;
	}
	tb_cmdbuf own;
	tb_cmdbuf *cb = &eng->cb;
	if (ref) {
		tb_cmdbuf_init(&own);
		cb = &own;
		begin_regs(eng, cb);
	}
	for (int k = 0; k < nbox; k++, b++) {
		tb_cmp_image si = so->img, mi = mo->img;
		int dx = b->x1 - e->x1, dy = b->y1 - e->y1;
		si.ox += dx;
		si.oy += dy;
		mi.ox += dx;
		mi.oy += dy;
		tb_emit_composite(cb, bop, b->x1, b->y1, b->x2 - b->x1,
				  b->y2 - b->y1, dfmt, &si,
				  has_mask ? &mi : NULL, ca);
	}
	if (wid >= 0)
		xo_clip_end(eng);
	RegionUninit(&region);
	if (ref) {
		submit_in_place(eng, ref, cb);
		tb_cmdbuf_fini(cb);
		return TRUE;
	}
	xo_maybe_flush(eng);
	return TRUE;
}

/* The checks every composite onto a window makes first. */
static Bool composite_ok(CARD8 op, PicturePtr dst, const char **why)
{
	DrawablePtr dd = dst->pDrawable;

	*why = NULL;
	if (op > PictOpSaturate) {
		*why = "disjoint, conjoint or blend operator";
		return FALSE;
	}
	if (dd->type != DRAWABLE_WINDOW || dst->alphaMap ||
	    (dst->format != PICT_a8r8g8b8 && dst->format != PICT_x8r8g8b8)) {
		*why = "destination format";
		return FALSE;
	}
	return TRUE;
}

Bool xo_render_composite(CARD8 op, PicturePtr src, PicturePtr mask,
			 PicturePtr dst, INT16 xs, INT16 ys, INT16 xm,
			 INT16 ym, INT16 xd, INT16 yd, CARD16 w, CARD16 h,
			 const char **why)
{
	operand so, mo;

	if (!composite_ok(op, dst, why) || !operand_of(src, &so, why) ||
	    !operand_of(mask, &mo, why))
		return FALSE;
	if (mask)
		miCompositeSourceValidate(mask);
	return composite_operands(op, src, &so, &mo,
				  mask && mask->componentAlpha, dst, xs, ys,
				  xm, ym, xd, yd, w, h, why);
}

Bool xo_render_source_ok(CARD8 op, PicturePtr src, PicturePtr dst,
			 const char **why)
{
	operand so;

	return composite_ok(op, dst, why) && operand_of(src, &so, why);
}

Bool xo_render_composite_data(CARD8 op, PicturePtr src,
			      const tb_cmp_image *mask, Bool ca,
			      PicturePtr dst, INT16 xs, INT16 ys, INT16 xd,
			      INT16 yd, CARD16 w, CARD16 h, const char **why)
{
	operand so, mo;

	if (!composite_ok(op, dst, why) || !operand_of(src, &so, why))
		return FALSE;
	memset(&mo, 0, sizeof(mo));
	mo.img = *mask;
	mo.placed = TRUE;
	mo.pw = mask->w;
	mo.ph = mask->h;
	return composite_operands(op, src, &so, &mo, ca, dst, xs, ys, 0, 0,
				  xd, yd, w, h, why);
}

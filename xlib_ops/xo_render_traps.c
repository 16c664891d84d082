/*
 * RENDER's Trapezoids and Triangles (TriStrip and TriFan come as
 * Triangles, mi's) onto a window (§4.5): what fbTrapezoids and
 * fbTriangles do through pixman_composite_trapezoids and
 * pixman_composite_triangles (a triangle as pixman's two trapezoids),
 * with the composite on the board.
 * The trapezoids are rasterised by pixman (pixman_rasterize_trapezoid,
 * the coverage pixman samples) into an a8 or a1 mask in system memory
 * (the engine's data buffer, which the IOP's DMA reads),
 * of the trapezoids' extents or, for an operator on which a transparent
 * source has an effect, of the whole destination as pixman takes it; the
 * source is then composited through the mask by COMPOSITE packets (the
 * mask's rows brought in by DMA). Without a mask format each trapezoid
 * (each triangle) is a composite of its own (a1 for a sharp polygon
 * edge, else a8). When the board cannot do the composite exactly, the
 * mask goes into a scratch pixmap and through CompositePicture to a
 * counted fallback in xo_Composite.
 */
#include "xo_render_priv.h"

/* pixman's zero_src_has_no_effect: Dst, Over, OverReverse, OutReverse,
 * Atop, Xor, Add */
static Bool zero_src_no_effect(CARD8 op)
{
	return op == PictOpDst || op == PictOpOver ||
	       op == PictOpOverReverse || op == PictOpOutReverse ||
	       op == PictOpAtop || op == PictOpXor || op == PictOpAdd;
}

static int fixed_floor_int(xFixed f)
{
	return (int)(f >> 16);
}

static int fixed_ceil_int(xFixed f)
{
	return (int)((f + 0xffff) >> 16);
}

/* get_trap_extents, in the trapezoids' coordinates */
static Bool trap_extents(CARD8 op, PixmapPtr spix, int xoff, int yoff,
			 const xTrapezoid *t, int n, int box[4])
{
	if (!zero_src_no_effect(op)) {
		/* the whole destination image, which for a window is the
		 * screen pixmap: pixman's coordinates, less the window's
		 * origin that x_dst carries */
		box[0] = 0;
		box[1] = 0;
		box[2] = spix->drawable.width;
		box[3] = spix->drawable.height;
		(void)xoff;
		(void)yoff;
		return TRUE;
	}
	box[0] = box[1] = INT32_MAX;
	box[2] = box[3] = INT32_MIN;
	for (int i = 0; i < n; i++, t++) {
		if (!pixman_trapezoid_valid(t))
			continue;
		box[1] = min(box[1], fixed_floor_int(t->top));
		box[3] = max(box[3], fixed_ceil_int(t->bottom));
		const xFixed xs[4] = { t->left.p1.x, t->left.p2.x,
				       t->right.p1.x, t->right.p2.x };
		for (int k = 0; k < 4; k++) {
			box[0] = min(box[0], fixed_floor_int(xs[k]));
			box[2] = max(box[2], fixed_ceil_int(xs[k]));
		}
	}
	return box[0] < box[2] && box[1] < box[3];
}

/* The mask rasterised by pixman into the engine's data buffer (system
 * memory the IOP's DMA reads) and the source composited through it on
 * the board, with no scratch pixmap, picture or copy; FALSE (nothing
 * drawn) when the board cannot do the composite. */
static Bool traps_in_data(CARD8 op, PicturePtr src, PicturePtr dst,
			  int depth, int xs, int ys, int n,
			  const xTrapezoid *traps, const int box[4])
{
	xo_engine *eng = xo_screen_engine(dst->pDrawable->pScreen);
	const char *why;
	int w = box[2] - box[0], h = box[3] - box[1];
	size_t stride = ((size_t)w * (size_t)depth + 31) / 32 * 4;

	if (stride * (size_t)h > (16u << 20) ||
	    !xo_render_source_ok(op, src, dst, &why))
		return FALSE;
	void *p;
	uint32_t off = tb_data_alloc(&eng->cb, stride * (size_t)h, &p);
	pixman_image_t *mi = pixman_image_create_bits(
		depth == 1 ? PIXMAN_a1 : PIXMAN_a8, w, h, p, (int)stride);
	if (!mi)
		return FALSE;
	for (int i = 0; i < n; i++)
		pixman_rasterize_trapezoid(mi,
					   (const pixman_trapezoid_t *)&traps[i],
					   -box[0], -box[1]);
	pixman_image_unref(mi);
	tb_cmp_image m = { .kind = TB_CMP_DATA,
			   .fmt = depth == 1 ? TB_CFMT_A1 : TB_CFMT_A8,
			   .a0 = off, .a1 = (uint32_t)stride, .w = w, .h = h };
	return xo_render_composite_data(op, src, &m, FALSE, dst, xs + box[0],
					ys + box[1], box[0], box[1], w, h,
					&why);
}

/* One pixman_composite_trapezoids: n trapezoids through a mask of depth
 * (8 or 1); xs, ys the source's picture coordinates of the trapezoids'
 * origin. */
static Bool composite_traps(CARD8 op, PicturePtr src, PicturePtr dst,
			    int depth, int xs, int ys, int n,
			    const xTrapezoid *traps)
{
	ScreenPtr screen = dst->pDrawable->pScreen;
	PixmapPtr spix = (*screen->GetScreenPixmap)(screen);
	int box[4], error;

	if (!trap_extents(op, spix, dst->pDrawable->x, dst->pDrawable->y,
			  traps, n, box))
		return TRUE;
	int w = box[2] - box[0], h = box[3] - box[1];
	if (box[0] < MINSHORT || box[1] < MINSHORT || box[2] > MAXSHORT ||
	    box[3] > MAXSHORT || w > 0xffff || h > 0xffff)
		return FALSE;
	if (traps_in_data(op, src, dst, depth, xs, ys, n, traps, box))
		return TRUE;
	/* the board cannot: a mask picture for CompositePicture, whose
	 * fallback is counted in xo_Composite */
	PictFormatPtr mf = PictureMatchFormat(screen, depth,
					      depth == 1 ? PICT_a1 : PICT_a8);
	if (!mf)
		return FALSE;
	PixmapPtr pix = (*screen->CreatePixmap)(screen, w, h, depth,
						CREATE_PIXMAP_USAGE_SCRATCH);
	if (!pix)
		return FALSE;
	memset(pix->devPrivate.ptr, 0, (size_t)pix->devKind * (size_t)h);
	pixman_image_t *mi = pixman_image_create_bits(
		depth == 1 ? PIXMAN_a1 : PIXMAN_a8, w, h, pix->devPrivate.ptr,
		pix->devKind);
	PicturePtr mask = mi ? CreatePicture(0, &pix->drawable, mf, 0, NULL,
					     serverClient, &error)
			     : NULL;
	if (mask) {
		for (int i = 0; i < n; i++)
			pixman_rasterize_trapezoid(
				mi, (const pixman_trapezoid_t *)&traps[i],
				-box[0], -box[1]);
		/* the mask's corner is the trapezoids' (box[0], box[1]),
		 * which pixman puts at the window's origin plus that */
		CompositePicture(op, src, mask, dst, xs + box[0], ys + box[1],
				 0, 0, box[0], box[1], w, h);
		FreePicture(mask, 0);
	}
	if (mi)
		pixman_image_unref(mi);
	(*screen->DestroyPixmap)(pix);
	return mask != NULL;
}

/* Whether the board path may take the request at all: an a8 or a1 mask
 * (a4 is not a packet format), a Porter-Duff operator, and every mask's
 * extents within 16 bits, checked before anything is drawn. */
static Bool traps_ok(PictFormatPtr mf, CARD8 op, int n,
		     const xTrapezoid *traps)
{
	if ((mf && PICT_FORMAT_A(mf->format) == 4) || op > PictOpSaturate)
		return FALSE;
	for (int i = 0; i < n; i++) {
		const xTrapezoid *t = &traps[i];
		const xFixed v[6] = { t->top, t->bottom, t->left.p1.x,
				      t->left.p2.x, t->right.p1.x,
				      t->right.p2.x };
		for (int k = 0; k < 6; k++)
			if (fixed_floor_int(v[k]) < MINSHORT ||
			    fixed_ceil_int(v[k]) > MAXSHORT)
				return FALSE;
	}
	return TRUE;
}

/* fbShapes: with a mask format one mask for all n shapes (each per
 * trapezoids of a shape), without one a mask per shape (a1 for a sharp
 * polygon edge, else a8); sx, sy the source's coordinates of the
 * trapezoids' origin. */
static Bool composite_shapes(CARD8 op, PicturePtr src, PicturePtr dst,
			     PictFormatPtr mf, int sx, int sy, int nshapes,
			     int per, const xTrapezoid *traps)
{
	if (mf)
		return composite_traps(op, src, dst,
				       PICT_FORMAT_A(mf->format) == 1 ? 1 : 8,
				       sx, sy, nshapes * per, traps);
	int depth = dst->polyEdge == PolyEdgeSharp ? 1 : 8;
	for (int i = 0; i < nshapes; i++)
		if (!composite_traps(op, src, dst, depth, sx, sy, per,
				     traps + i * per))
			return FALSE;
	return TRUE;
}

Bool xo_render_trapezoids(CARD8 op, PicturePtr src, PicturePtr dst,
			  PictFormatPtr mf, INT16 xs, INT16 ys, int n,
			  xTrapezoid *traps)
{
	if (n <= 0)
		return TRUE;
	if (!traps_ok(mf, op, n, traps))
		return FALSE;
	return composite_shapes(op, src, dst, mf,
				xs - (traps[0].left.p1.x >> 16),
				ys - (traps[0].left.p1.y >> 16), n, 1, traps);
}

/* pixman's order of two points: by y, then by x */
static Bool below(const xPointFixed *a, const xPointFixed *b)
{
	return a->y == b->y ? a->x > b->x : a->y > b->y;
}

/* pixman's turn test from ref to a and b (y down), its differences in
 * 32-bit fixed point as pixman takes them */
static Bool clockwise(const xPointFixed *ref, const xPointFixed *a,
		      const xPointFixed *b)
{
	int32_t ax = (int32_t)((uint32_t)a->x - (uint32_t)ref->x);
	int32_t ay = (int32_t)((uint32_t)a->y - (uint32_t)ref->y);
	int32_t bx = (int32_t)((uint32_t)b->x - (uint32_t)ref->x);
	int32_t by = (int32_t)((uint32_t)b->y - (uint32_t)ref->y);
	return (int64_t)by * ax - (int64_t)ay * bx < 0;
}

/* A triangle as the two trapezoids pixman composites it as (the top
 * vertex, the other two as left and right by their turn, split at the
 * higher of them), so its coverage is pixman's. */
static void triangle_traps(const xTriangle *t, xTrapezoid out[2])
{
	const xPointFixed *top = &t->p1, *l = &t->p2, *r = &t->p3, *tmp;
	if (below(top, l)) {
		tmp = l;
		l = top;
		top = tmp;
	}
	if (below(top, r)) {
		tmp = r;
		r = top;
		top = tmp;
	}
	if (clockwise(top, r, l)) {
		tmp = r;
		r = l;
		l = tmp;
	}
	out[0].top = top->y;
	out[0].bottom = r->y < l->y ? r->y : l->y;
	out[0].left.p1 = *top;
	out[0].left.p2 = *l;
	out[0].right.p1 = *top;
	out[0].right.p2 = *r;
	out[1] = out[0];
	if (r->y < l->y) {
		out[1].top = r->y;
		out[1].bottom = l->y;
		out[1].right.p1 = *r;
		out[1].right.p2 = *l;
	} else {
		out[1].top = l->y;
		out[1].bottom = r->y;
		out[1].left.p1 = *l;
		out[1].left.p2 = *r;
	}
}

Bool xo_render_triangles(CARD8 op, PicturePtr src, PicturePtr dst,
			 PictFormatPtr mf, INT16 xs, INT16 ys, int n,
			 xTriangle *tris)
{
	if (n <= 0)
		return TRUE;
	xTrapezoid *traps = xallocarray((size_t)n, 2 * sizeof(xTrapezoid));
	if (!traps)
		return FALSE;
	for (int i = 0; i < n; i++)
		triangle_traps(&tris[i], traps + 2 * i);
	Bool ok = traps_ok(mf, op, 2 * n, traps) &&
		  composite_shapes(op, src, dst, mf, xs - (tris[0].p1.x >> 16),
				   ys - (tris[0].p1.y >> 16), n, 2, traps);
	free(traps);
	return ok;
}

/*
 * RENDER's Trapezoids onto a window (§4.5): what fbTrapezoids does
 * through pixman_composite_trapezoids, with the composite on the board.
 * The trapezoids are rasterised by pixman (pixman_rasterize_trapezoid,
 * the coverage pixman samples) into an a8 or a1 mask in system memory,
 * of the trapezoids' extents or, for an operator on which a transparent
 * source has an effect, of the whole destination as pixman takes it; the
 * source is then composited through the mask by COMPOSITE packets (its
 * rows brought in by DMA). Without a mask format each trapezoid is a
 * composite of its own (a1 for a sharp polygon edge, else a8). The
 * composites go through CompositePicture: what the board cannot do
 * exactly is a counted fallback in xo_Composite.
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

Bool xo_render_trapezoids(CARD8 op, PicturePtr src, PicturePtr dst,
			  PictFormatPtr mf, INT16 xs, INT16 ys, int n,
			  xTrapezoid *traps)
{
	if (n <= 0)
		return TRUE;
	if (mf && PICT_FORMAT_A(mf->format) == 4)
		return FALSE; /* a4 masks: not a packet format */
	if (op > PictOpSaturate)
		return FALSE;
	/* every mask's extents within 16 bits before anything is drawn */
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
	int sx = xs - (traps[0].left.p1.x >> 16);
	int sy = ys - (traps[0].left.p1.y >> 16);
	if (mf)
		return composite_traps(op, src, dst,
				       PICT_FORMAT_A(mf->format) == 1 ? 1 : 8,
				       sx, sy, n, traps);
	int depth = dst->polyEdge == PolyEdgeSharp ? 1 : 8;
	for (int i = 0; i < n; i++)
		if (!composite_traps(op, src, dst, depth, sx, sy, 1, traps + i))
			return FALSE;
	return TRUE;
}

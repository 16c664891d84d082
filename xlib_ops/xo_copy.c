/*
 * Area copies (§3 "area copy in pixel memory", §3.1 IOP DMA): CopyArea and
 * CopyPlane with a window on either side, and CopyWindow on window moves.
 * miDoCopy does the clipping and the graphics exposures exactly as for fb;
 * the per-box work is the engine's:
 *   window -> window   COPY_AREA per box (the board handles overlap; box
 *                      order is miCopyRegion's)
 *   pixmap -> window   DMA_WRITE of the pixmap's pixels per box
 *   window -> pixmap   DMA_READ of the boxes' extents, then fb's copy
 *   CopyPlane -> window  the selected plane as an opaque BITMAP (fg/bg)
 * rop and plane mask are the board's pixel logic, loaded from the GC.
 * When each side's clip is a window Id in the tag plane (or one box), the
 * boxes become one packet over their extents with source and/or
 * destination Id masks (§4.4): same pixels, since the tags lie exactly
 * over the clipLists miDoCopy cut the boxes from.
 */
#include "xo_priv.h"

#include <stdlib.h>
#include <string.h>

/* How a copy into a window may be clipped by the tag plane instead of box
 * by box (§4.4 "area copy masking is per either a source window Id, a
 * destination window Id, or both"): mode is the CLIP_MODE for one packet
 * over the extents of miDoCopy's boxes, -1 for one packet per box. */
typedef struct xo_copy_clip {
	int mode;
	int dst_id, src_id;
} xo_copy_clip;

/* Whether the boxes go as one packet over their extents (set in *ext). */
static Bool one_packet(const xo_copy_clip *cc, GCPtr gc, BoxPtr box,
		       int nbox, enum tb_opcode op, BoxPtr ext)
{
	return cc && cc->mode >= 0 && nbox > 1 &&
		xo_tags_pay_boxes(box, nbox, ext, op, xo_rop_reads_dst(gc));
}

static void copy_clip_begin(xo_engine *eng, const xo_copy_clip *cc)
{
	xo_reg(eng, TB_REG_WINDOW_ID, (uint32_t)cc->dst_id);
	xo_reg(eng, TB_REG_SRC_ID, (uint32_t)cc->src_id);
	xo_reg(eng, TB_REG_CLIP_MODE, (uint32_t)cc->mode);
}

static void copy_win_win(DrawablePtr src, DrawablePtr dst, GCPtr gc,
			 BoxPtr box, int nbox, int dx, int dy, Bool reverse,
			 Bool upsidedown, Pixel bitplane, void *closure)
{
	xo_engine *eng = xo_screen_engine(dst->pScreen);
	const xo_copy_clip *cc = closure;
	BoxRec ext;

	if (one_packet(cc, gc, box, nbox, TB_OP_COPY_AREA, &ext)) {
		copy_clip_begin(eng, cc);
		tb_emit_copy_area(&eng->cb, ext.x1 + dx, ext.y1 + dy, ext.x1,
				  ext.y1, ext.x2 - ext.x1, ext.y2 - ext.y1);
		xo_clip_end(eng);
		return;
	}
	for (; nbox--; box++)
		tb_emit_copy_area(&eng->cb, box->x1 + dx, box->y1 + dy, box->x1,
				  box->y1, box->x2 - box->x1,
				  box->y2 - box->y1);
}

typedef void box_emitter(xo_engine *eng, DrawablePtr src, BoxPtr box,
			 int dx, int dy);

/* A copy whose source is in system memory: one packet (op) over the boxes'
 * extents under the window-Id masks where that pays, else one per box. */
static void host_source_boxes(DrawablePtr src, DrawablePtr dst, GCPtr gc,
			      BoxPtr box, int nbox, int dx, int dy,
			      void *closure, enum tb_opcode op,
			      box_emitter *emit)
{
	xo_engine *eng = xo_screen_engine(dst->pScreen);
	const xo_copy_clip *cc = closure;
	BoxRec ext;

	if (one_packet(cc, gc, box, nbox, op, &ext)) {
		copy_clip_begin(eng, cc);
		emit(eng, src, &ext, dx, dy);
		xo_clip_end(eng);
		return;
	}
	for (; nbox--; box++)
		emit(eng, src, box, dx, dy);
}

/* Source pixels of box (+dx, dy) of a pixmap as one DMA_WRITE: 2D
 * unpacked from 32 bpp, 2D packed 8-bit from depth 8 (xo_depth8.c). */
static void dma_box(xo_engine *eng, DrawablePtr src, BoxPtr box, int dx,
		    int dy)
{
	FbBits *bits;
	FbStride stride;
	int bpp, xoff, yoff;
	int w = box->x2 - box->x1, h = box->y2 - box->y1;
	const uint8_t *s;
	uint8_t *d;
	uint32_t off;
	int n;

	fbGetDrawable(src, bits, stride, bpp, xoff, yoff);
	n = bpp == 8 ? 1 : 4;
	s = (const uint8_t *)(bits + (box->y1 + dy + yoff) * stride) +
		(box->x1 + dx + xoff) * n;
	off = tb_data_alloc(&eng->cb, (size_t)w * h * n, (void **)&d);
	for (int r = 0; r < h; r++)
		memcpy(d + (size_t)r * w * n,
		       s + (size_t)r * stride * sizeof(FbBits), (size_t)w * n);
	tb_emit_dma(&eng->cb, TB_OP_DMA_WRITE,
		    n == 1 ? TB_DMA_2D_PACKED8 : TB_DMA_2D_UNPACKED, box->x1,
		    box->y1, w, h, off, (uint32_t)(w * n));
}

static void copy_pix_win(DrawablePtr src, DrawablePtr dst, GCPtr gc,
			 BoxPtr box, int nbox, int dx, int dy, Bool reverse,
			 Bool upsidedown, Pixel bitplane, void *closure)
{
	/* the boxes lie inside the pixmap, so their extents do too */
	host_source_boxes(src, dst, gc, box, nbox, dx, dy, closure,
			  TB_OP_DMA_WRITE, dma_box);
}

/* The source rectangles of boxes (dst + dx, dy) read from the engine into
 * a scratch pixmap; *ox, *oy is its screen origin. */
static PixmapPtr read_source(DrawablePtr src, BoxPtr box, int nbox, int dx,
			     int dy, int *ox, int *oy, uint32_t **mem)
{
	xo_engine *eng = xo_screen_engine(src->pScreen);
	int x1 = INT32_MAX, y1 = INT32_MAX, x2 = INT32_MIN, y2 = INT32_MIN;
	PixmapPtr tmp;
	int w, h;

	for (int i = 0; i < nbox; i++) {
		x1 = min(x1, box[i].x1 + dx);
		y1 = min(y1, box[i].y1 + dy);
		x2 = max(x2, box[i].x2 + dx);
		y2 = max(y2, box[i].y2 + dy);
	}
	if (nbox <= 0 || x1 >= x2 || y1 >= y2)
		return NULL;
	w = x2 - x1;
	h = y2 - y1;
	*mem = malloc((size_t)w * h * 4);
	if (!*mem)
		return NULL;
	if (!xo_read_rect(eng, x1, y1, w, h, *mem, (uint32_t)w * 4)) {
		free(*mem);
		return NULL;
	}
	/* a depth-8 window's bytes, for fb's copy to an 8 bpp pixmap */
	if (xo_depth_packed8(src->depth)) {
		xo_narrow8((uint8_t *)*mem, (size_t)PixmapBytePad(w, 8), *mem,
			   (size_t)w * 4, w, h);
		tmp = GetScratchPixmapHeader(src->pScreen, w, h, src->depth, 8,
					     PixmapBytePad(w, 8), *mem);
	} else {
		tmp = GetScratchPixmapHeader(src->pScreen, w, h, src->depth,
					     32, w * 4, *mem);
	}
	if (!tmp) {
		free(*mem);
		return NULL;
	}
	*ox = x1;
	*oy = y1;
	return tmp;
}

static void copy_win_pix(DrawablePtr src, DrawablePtr dst, GCPtr gc,
			 BoxPtr box, int nbox, int dx, int dy, Bool reverse,
			 Bool upsidedown, Pixel bitplane, void *closure)
{
	uint32_t *mem;
	int ox, oy;
	PixmapPtr tmp = read_source(src, box, nbox, dx, dy, &ox, &oy, &mem);
	miCopyProc fbproc = (miCopyProc)closure;

	if (!tmp)
		return;
	(*fbproc)(&tmp->drawable, dst, gc, box, nbox, dx - ox, dy - oy,
		  reverse, upsidedown, bitplane, NULL);
	FreeScratchPixmapHeader(tmp);
	free(mem);
}

/* Plane 'bitplane' of a 32 bpp source (stride in bytes) as LSB-first
 * bits, then one opaque BITMAP for the box. */
static void plane_bitmap(xo_engine *eng, const uint8_t *s, size_t sstride,
			 int n, Pixel bitplane, BoxPtr box)
{
	int w = box->x2 - box->x1, h = box->y2 - box->y1;
	uint32_t stride = (uint32_t)((w + 31) / 32) * 4;
	uint8_t *bits;
	uint32_t off = tb_data_alloc(&eng->cb, (size_t)stride * h,
				     (void **)&bits);

	memset(bits, 0, (size_t)stride * h);
	for (int r = 0; r < h; r++) {
		const uint32_t *row = (const uint32_t *)(s + r * sstride);
		const uint8_t *row8 = s + r * sstride;

		/* n: bytes a source pixel, 1 for depth 8 (xo_depth8.c) */
		for (int i = 0; i < w; i++)
			if ((n == 1 ? row8[i] : row[i]) & bitplane)
				bits[r * stride + (i >> 3)] |=
					(uint8_t)(1u << (i & 7));
	}
	tb_emit_bitmap(&eng->cb, TB_BITMAP_OPAQUE, box->x1, box->y1, w, h, off,
		       stride, 0);
}

/* fbCopyNto1 into a window: the source read from the engine or from
 * system memory. */
static void plane_to_win(DrawablePtr src, DrawablePtr dst, GCPtr gc,
			 BoxPtr box, int nbox, int dx, int dy, Bool reverse,
			 Bool upsidedown, Pixel bitplane, void *closure)
{
	xo_engine *eng = xo_screen_engine(dst->pScreen);

	if (xo_in_engine(src)) {
		uint32_t *mem;
		int ox, oy;
		PixmapPtr tmp = read_source(src, box, nbox, dx, dy, &ox, &oy,
					    &mem);

		if (!tmp)
			return;
		int n = tmp->drawable.bitsPerPixel / 8;

		for (; nbox--; box++)
			plane_bitmap(eng, (const uint8_t *)mem +
				     (size_t)(box->y1 + dy - oy) * tmp->devKind +
				     (size_t)(box->x1 + dx - ox) * n,
				     (size_t)tmp->devKind, n, bitplane, box);
		FreeScratchPixmapHeader(tmp);
		free(mem);
		return;
	}
	{
		FbBits *bits;
		FbStride stride;
		int bpp, xoff, yoff;

		fbGetDrawable(src, bits, stride, bpp, xoff, yoff);
		for (; nbox--; box++)
			plane_bitmap(eng, (const uint8_t *)(bits +
				     (box->y1 + dy + yoff) * stride) +
				     (box->x1 + dx + xoff) * (bpp / 8),
				     (size_t)stride * sizeof(FbBits), bpp / 8,
				     bitplane, box);
	}
}

/* One opaque BITMAP of a depth-1 pixmap's bits over box (+dx, dy). */
static void bitmap_box(xo_engine *eng, DrawablePtr src, BoxPtr box, int dx,
		       int dy)
{
	FbStip *bits;
	FbStride stride;
	int bpp, xoff, yoff;
	int h = box->y2 - box->y1;
	uint32_t bstride, off;

	fbGetStipDrawable(src, bits, stride, bpp, xoff, yoff);
	bstride = (uint32_t)stride * sizeof(FbStip);
	off = tb_data_append(&eng->cb, bits + (box->y1 + dy + yoff) * stride,
			     (size_t)bstride * h);
	tb_emit_bitmap(&eng->cb, TB_BITMAP_OPAQUE, box->x1, box->y1,
		       box->x2 - box->x1, h, off, bstride,
		       (uint32_t)(box->x1 + dx + xoff));
	(void)bpp;
}

/* fbCopy1toN into a window: a depth-1 pixmap's bits as opaque BITMAPs. */
static void bitmap_to_win(DrawablePtr src, DrawablePtr dst, GCPtr gc,
			  BoxPtr box, int nbox, int dx, int dy, Bool reverse,
			  Bool upsidedown, Pixel bitplane, void *closure)
{
	host_source_boxes(src, dst, gc, box, nbox, dx, dy, closure,
			  TB_OP_BITMAP, bitmap_box);
}

/* Whether the boxes miDoCopy will hand over can be drawn as one packet
 * over their extents under the tag plane. They are the request's rectangle
 * cut by the destination's composite clip and, for a window source, the
 * source's clipList (ClipByChildren). Each side is exact by itself when
 * its clip is one box (the extents lie inside it) or when it is a
 * clipList whose window holds an Id (the tag test is the clipList). A
 * pixmap source is cut by its bounds only, a rectangle. */
static void copy_clip_for(DrawablePtr src, DrawablePtr dst, GCPtr gc,
			  int dst_id, xo_copy_clip *cc)
{
	Bool dst_ok = dst_id >= 0 ||
		RegionNumRects(fbGetCompositeClip(gc)) == 1;
	int mode = dst_id >= 0 ? TB_CLIP_DST : TB_CLIP_NONE;

	cc->mode = -1;
	cc->dst_id = dst_id < 0 ? 0 : dst_id;
	cc->src_id = 0;
	if (!dst_ok || gc->subWindowMode != ClipByChildren)
		return;
	if (src->type == DRAWABLE_WINDOW) {
		WindowPtr sw = (WindowPtr)src;
		int src_id = xo_clip_id(xo_screen_engine(src->pScreen),
					&sw->clipList);

		if (src_id >= 0) {
			cc->src_id = src_id;
			mode |= TB_CLIP_SRC;
		} else if (RegionNumRects(&sw->clipList) > 1) {
			return;
		}
	}
	cc->mode = mode;
}

RegionPtr xo_CopyArea(DrawablePtr src, DrawablePtr dst, GCPtr gc, int sx,
		      int sy, int w, int h, int dx, int dy)
{
	xo_engine *eng = xo_screen_engine(dst->pScreen);
	int dst_id = xo_draw_id(dst, gc);
	xo_copy_clip cc;
	RegionPtr r;

	xo_load_gc(eng, gc); /* writes any pending tags first */
	copy_clip_for(src, dst, gc, dst_id, &cc);
	r = miDoCopy(src, dst, gc, sx, sy, w, h, dx, dy,
		     xo_in_engine(src) ? copy_win_win : copy_pix_win, 0, &cc);
	xo_maybe_flush(eng);
	return r;
}

RegionPtr xo_CopyPlane(DrawablePtr src, DrawablePtr dst, GCPtr gc, int sx,
		       int sy, int w, int h, int dx, int dy,
		       unsigned long bitplane)
{
	xo_engine *eng = xo_screen_engine(dst->pScreen);
	int dst_id = src->bitsPerPixel == 1 ? xo_draw_id(dst, gc) : -1;
	xo_copy_clip cc;
	RegionPtr r;

	xo_load_gc(eng, gc);
	/* a plane of a window source is per box: only COPY_AREA has the
	 * source test */
	cc.mode = dst_id >= 0 ? TB_CLIP_DST : -1;
	cc.dst_id = dst_id;
	cc.src_id = 0;
	if (src->bitsPerPixel > 1)
		r = miDoCopy(src, dst, gc, sx, sy, w, h, dx, dy, plane_to_win,
			     (Pixel)bitplane, NULL);
	else if (bitplane & 1)
		r = miDoCopy(src, dst, gc, sx, sy, w, h, dx, dy, bitmap_to_win,
			     (Pixel)bitplane, &cc);
	else
		r = miHandleExposures(src, dst, gc, sx, sy, w, h, dx, dy);
	xo_maybe_flush(eng);
	return r;
}

/* Pixmap destinations: fb's ops, except that a source in the engine is
 * read by DMA first. */
RegionPtr xo_pix_CopyArea(DrawablePtr src, DrawablePtr dst, GCPtr gc, int sx,
			  int sy, int w, int h, int dx, int dy)
{
	if (!xo_in_engine(src))
		return fbCopyArea(src, dst, gc, sx, sy, w, h, dx, dy);
	return miDoCopy(src, dst, gc, sx, sy, w, h, dx, dy, copy_win_pix, 0,
			(void *)fbCopyNtoN);
}

RegionPtr xo_pix_CopyPlane(DrawablePtr src, DrawablePtr dst, GCPtr gc,
			   int sx, int sy, int w, int h, int dx, int dy,
			   unsigned long bitplane)
{
	if (!xo_in_engine(src))
		return fbCopyPlane(src, dst, gc, sx, sy, w, h, dx, dy, bitplane);
	return miDoCopy(src, dst, gc, sx, sy, w, h, dx, dy, copy_win_pix,
			(Pixel)bitplane, (void *)fbCopyNto1);
}

/* fbCopyWindow: the window's old contents moved inside the quadrant. */
static void copy_window_proc(DrawablePtr src, DrawablePtr dst, GCPtr gc,
			     BoxPtr box, int nbox, int dx, int dy,
			     Bool reverse, Bool upsidedown, Pixel bitplane,
			     void *closure)
{
	copy_win_win(src, dst, gc, box, nbox, dx, dy, reverse, upsidedown,
		     bitplane, closure);
}

void xo_CopyWindow(WindowPtr win, DDXPointRec old, RegionPtr src_rgn)
{
	ScreenPtr screen = win->drawable.pScreen;
	xo_screen *s = xo_scr(screen);
	xo_engine *eng = s->eng;
	PixmapPtr pix = (*screen->GetWindowPixmap)(win);
	RegionRec dst_rgn;
	int dx, dy;

	if (!xo_in_engine(&win->drawable)) {
		screen->CopyWindow = s->CopyWindow;
		(*screen->CopyWindow)(win, old, src_rgn);
		s->CopyWindow = screen->CopyWindow;
		screen->CopyWindow = xo_CopyWindow;
		return;
	}
	dx = old.x - win->drawable.x;
	dy = old.y - win->drawable.y;
	RegionTranslate(src_rgn, -dx, -dy);
	RegionNull(&dst_rgn);
	RegionIntersect(&dst_rgn, &win->borderClip, src_rgn);
	xo_begin(eng);
	xo_reg(eng, TB_REG_ROP, GXcopy);
	xo_reg(eng, TB_REG_PLANEMASK, 0xffffffffu);
	/* the old borderClip holds the subtree's many Ids: box by box; the
	 * tags stay where ClipNotify put them, tags are never copied */
	miCopyRegion(&pix->drawable, &pix->drawable, NULL, &dst_rgn, dx, dy,
		     copy_window_proc, 0, NULL);
	RegionUninit(&dst_rgn);
	xo_maybe_flush(eng);
}

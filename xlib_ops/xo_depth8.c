/*
 * Windows of depth 8 (the 8-bit visuals, §3 video-out): in the rgba
 * quadrant each of their pixels is the low byte of a 32-bit word (the
 * RAMDACs read that byte through the window's Id, §4.4), while clients,
 * pixmaps and tiles hold depth 8 at 8 bits per pixel. Images cross with
 * the IOP DMA's 2D packed 8-bit format (§3.1: a byte zero-extended into
 * the word on the way in); the way out reads words and keeps their low
 * bytes. The GC's reduced pixel values are cut to the depth so that the
 * other three bytes of such a window's words stay zero.
 */
#include "xo_priv.h"

Bool xo_depth_packed8(int depth)
{
	return BitsPerPixel(depth) == 8;
}

void xo_narrow8(uint8_t *dst, size_t dstride, const uint32_t *src,
		size_t sstride, int w, int h)
{
	/* forward, so that dst may be src itself (each byte lands at or
	 * before the word it came from) */
	for (int r = 0; r < h; r++) {
		const uint32_t *s = (const uint32_t *)
			((const uint8_t *)src + (size_t)r * sstride);
		uint8_t *d = dst + (size_t)r * dstride;

		for (int i = 0; i < w; i++)
			d[i] = (uint8_t)s[i];
	}
}

/* fb reduces a GC's pixel values and pads its tile and stipple for the
 * bits per pixel of the drawable it validates against, and keeps them
 * until they change: every drawable of a GC's depth has one format on
 * other servers. A depth-8 GC draws 8 bpp pixmaps and 32-bit windows, so
 * fb redoes them at each validation (there is one whenever the drawable
 * changes); without it a fill into a pixmap after a window wrote only
 * one pixel in four (the window's plane mask, 0xff, taken for four
 * pixels' 0xffffffff). */
unsigned long xo_depth8_changes(GCPtr gc, unsigned long changes)
{
	if (xo_depth_packed8(gc->depth))
		changes |= GCForeground | GCBackground | GCPlaneMask |
			   GCFunction | GCTile | GCStipple;
	return changes;
}

void xo_gc_cut_to_depth(GCPtr gc, DrawablePtr d)
{
	FbGCPrivPtr fp = fbGetGCPrivate(gc);
	FbBits mask = FbFullMask(d->depth);

	if (d->depth >= 24 || d->bitsPerPixel != 32)
		return;
	fp->fg &= mask;
	fp->bg &= mask;
	fp->pm &= mask;
	fp->and = fbAnd(gc->alu, fp->fg, fp->pm);
	fp->xor = fbXor(gc->alu, fp->fg, fp->pm);
	fp->bgand = fbAnd(gc->alu, fp->bg, fp->pm);
	fp->bgxor = fbXor(gc->alu, fp->bg, fp->pm);
}

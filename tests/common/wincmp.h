/*
 * Two windows' pixels compared, for the differential test clients: the
 * first pixel (in row order) whose 24 colour bits differ between window a
 * of display da and window b of display db, both w x h.
 */
#ifndef TESTS_WINCMP_H
#define TESTS_WINCMP_H

#include <X11/Xlib.h>
#include <X11/Xutil.h>

/* 1 when all w x h pixels agree; else 0 with the first difference in
 * *x, *y, *pa, *pb (-1 in *x when an image could not be read). */
static int
windows_agree(Display *da, Window a, Display *db, Window b, int w, int h,
	      int *x, int *y, unsigned long *pa, unsigned long *pb)
{
	XImage *ia = XGetImage(da, a, 0, 0, (unsigned)w, (unsigned)h,
			       AllPlanes, ZPixmap);
	XImage *ib = XGetImage(db, b, 0, 0, (unsigned)w, (unsigned)h,
			       AllPlanes, ZPixmap);
	int ok = ia && ib;

	*x = *y = -1;
	*pa = *pb = 0;
	for (int j = 0; ok && j < h; j++)
		for (int i = 0; ok && i < w; i++) {
			*pa = XGetPixel(ia, i, j) & 0xffffff;
			*pb = XGetPixel(ib, i, j) & 0xffffff;
			if (*pa != *pb) {
				*x = i;
				*y = j;
				ok = 0;
			}
		}
	if (ia)
		XDestroyImage(ia);
	if (ib)
		XDestroyImage(ib);
	return ok && ia && ib;
}

#endif

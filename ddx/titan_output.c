/*
 * The DDX entry points the dix calls at start-up and exit: InitOutput sets
 * the pixmap formats and adds one screen per board; ddxGiveUp releases the
 * boards and the monitor files. Pixmap formats follow Xvfb's (depth 24 at
 * 32 bits per pixel, the board's 32 data bits of a 36-bit word, §3.2).
 */
#ifdef HAVE_DIX_CONFIG_H
#include <dix-config.h>
#endif

#include <stdarg.h>

#include "scrnintstr.h"
#include "servermd.h"
#include "os.h"

#include "titan.h"

static int
bits_per_pixel(int depth)
{
	if (depth == 1)
		return 1;
	if (depth <= 8)
		return 8;
	if (depth <= 16)
		return 16;
	return 32;
}

void
InitOutput(ScreenInfo *info, int argc, char **argv)
{
	bool *depths = titan_opts.pixmap_depths;
	int n = 0;

	titan_args_finish();
	titan3d_extension_init();
	titan_stereo_extension_init();

	depths[1] = true;
	depths[8] = true; /* the 8-bit visuals' windows (titan_visuals.c) */
	depths[TITAN_DEPTH] = true;
	if (titan_opts.render) {
		/* the formats RENDER's standard picture formats need */
		depths[4] = depths[8] = depths[16] = depths[32] = true;
	}
	for (int d = 1; d <= 32; d++) {
		if (!depths[d])
			continue;
		if (n >= MAXFORMATS)
			FatalError("Xtitan: more pixmap depths than MAXFORMATS "
				   "(%d)\n", MAXFORMATS);
		info->formats[n].depth = d;
		info->formats[n].bitsPerPixel = bits_per_pixel(d);
		info->formats[n].scanlinePad = BITMAP_SCANLINE_PAD;
		n++;
	}
	info->numPixmapFormats = n;
	info->imageByteOrder = IMAGE_BYTE_ORDER;
	info->bitmapScanlineUnit = BITMAP_SCANLINE_UNIT;
	info->bitmapScanlinePad = BITMAP_SCANLINE_PAD;
	info->bitmapBitOrder = BITMAP_BIT_ORDER;

	for (int i = 0; i < titan_opts.num_screens; i++)
		if (AddScreen(titan_screen_init, argc, argv) < 0)
			FatalError("Xtitan: could not add screen %d\n", i);
}

void
ddxGiveUp(enum ExitCode error)
{
	titan_screens_give_up();
}

void
OsVendorInit(void)
{
}

void
OsVendorFatalError(const char *f, va_list args)
{
}

#ifdef DDXBEFORERESET
void
ddxBeforeReset(void)
{
}
#endif

#if INPUTTHREAD
void
ddxInputThreadInit(void)
{
}
#endif

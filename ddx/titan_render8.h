/*
 * titan_render8.c: RENDER on 8-bit windows drawn in the rgba quadrant,
 * through an 8 bpp host view of their pixels for the duration of each
 * operation (a counted host fallback). Installed on the PictureScreen
 * after fbPictureInit and before xo_screen_init, so xlib_ops' RENDER
 * wrappers (the board's COMPOSITE path and its own fallback bracket)
 * stay outside it.
 */
#ifndef TITAN_RENDER8_H
#define TITAN_RENDER8_H

#include "scrnintstr.h"

Bool titan_render8_init(ScreenPtr screen);
void titan_render8_fini(ScreenPtr screen);

#endif

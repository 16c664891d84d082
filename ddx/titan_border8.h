/*
 * titan_border8.c: the border tiles of 8-bit windows drawn in the rgba
 * quadrant, painted through the 24-bit screen pixmap (wraps PaintWindow).
 */
#ifndef TITAN_BORDER8_H
#define TITAN_BORDER8_H

#include "scrnintstr.h"

Bool titan_border8_init(ScreenPtr screen);
void titan_border8_fini(ScreenPtr screen);

#endif

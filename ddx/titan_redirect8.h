/*
 * titan_redirect8.c: an 8-bit window under a 24-bit parent keeps its
 * pixel values when Composite redirects and unredirects it. Called from
 * the SetWindowPixmap wrapper (titan_visuals.c) before the switch.
 */
#ifndef TITAN_REDIRECT8_H
#define TITAN_REDIRECT8_H

#include "pixmap.h"
#include "scrnintstr.h"
#include "window.h"

void titan_redirect8_switch(WindowPtr win, PixmapPtr old, PixmapPtr new);
Bool titan_redirect8_init(ScreenPtr screen);
void titan_redirect8_fini(ScreenPtr screen);

#endif

/*
 * The differential test's RENDER requests (render.c), run like ops.c's
 * families on the op's destination drawable dst of size dw x dh; each
 * writes its description into desc.
 */
#ifndef XDIFF_RENDER_H
#define XDIFF_RENDER_H

#include <stddef.h>

#include "xdiff.h"

void xd_render_composite(xd_target *t, xd_rng *r, int dst, int dw, int dh,
			 char *desc, size_t len);
void xd_render_glyphs(xd_target *t, xd_rng *r, int dst, int dw, int dh,
		      char *desc, size_t len);
void xd_render_fill(xd_target *t, xd_rng *r, int dst, int dw, int dh,
		    char *desc, size_t len);
void xd_render_traps(xd_target *t, xd_rng *r, int dst, int dw, int dh,
		     char *desc, size_t len);

#endif

/*
 * The colour and depth of one line pixel (§4.1, §4.4; ipe_line.c's
 * header says how): the one definition of both paths, inline so that the
 * fast path's segment loops (render_fast_polyline.c) compile it once per
 * common flag set, with the flag tests folded away. flags are the
 * POLYLINE packet's, pseudo whether its style word selects the 12-bit
 * pseudo-colour mode.
 */
#ifndef HWEMU_LINE_SHADE_H
#define HWEMU_LINE_SHADE_H

#include "board_priv.h"

static inline __attribute__((always_inline)) bool
line_shade_k(const struct tb_exec *e, const struct line_vals *v,
	     uint32_t *colour, uint32_t *z, uint32_t flags, bool pseudo)
{
	int64_t d = v->d, p0 = v->p0, p1 = v->p1;
	*z = interp_depth(v->z);
	if (flags & TB_POLYLINE_STYLE) {
		uint32_t st = e->in->u.polyline.style;
		uint32_t along = p0 > 0 ? (uint32_t)(p0 >> 16) : 0;
		uint32_t k = (along + (st >> 8 & 0xff)) % (st >> 16 & 0xff);
		if (table_at(&e->tab[1], k) == 0)
			return false;
	}
	uint32_t r = interp_color(v->r);
	uint32_t g = interp_color(v->g);
	uint32_t b = interp_color(v->b);
	if (pseudo) {
		/* 12-bit pseudo colour (§4.2): the table entry at r >> 12 */
		int64_t i = v->r < 0 ? 0 : v->r >> 12;
		uint32_t px = table_at(&e->tab[2], i > 4095 ? 4095 : (uint32_t)i);
		r = px >> 16 & 0xff;
		g = px >> 8 & 0xff;
		b = px & 0xff;
	}
	uint32_t alpha = 0;
	if (flags & (TB_POLYLINE_AA | TB_POLYLINE_DEPTHCUE)) {
		uint32_t hi = (flags & TB_POLYLINE_DEPTHCUE) ? *z >> 24 : 0;
		uint32_t lo = 0;
		if ((flags & TB_POLYLINE_AA) && (flags & TB_POLYLINE_OUTLINE)) {
			/* Figure 11: the two edge functions of a corner */
			int64_t q = p0 < p1 ? p0 : p1, dist;
			if (d >= 0 && q >= 0)
				dist = d < q ? d : q;
			else if (d < 0 && q < 0)
				dist = -d > -q ? -d : -q;
			else if (d < 0)
				dist = -d;
			else
				return false; /* the adjacent edge's pixel */
			int64_t idx = dist >> 12;
			lo = idx > 255 ? 255 : (uint32_t)idx;
		} else if (flags & TB_POLYLINE_AA) {
			int64_t dist = d < 0 ? -d : d;
			int64_t end = p0 < p1 ? p0 : p1;
			if (end < 0) { /* endpoint region */
				int64_t a = dist, c = -end;
				int64_t mx = a > c ? a : c, mn = a > c ? c : a;
				dist = mx + (mn >> 2) + (mn >> 3);
			}
			int64_t idx = dist >> 12;
			lo = idx > 255 ? 255 : (uint32_t)idx;
		}
		uint32_t in = table_at(&e->tab[0], hi << 8 | lo) & 0xff;
		if (in == 0 && (flags & TB_POLYLINE_AA))
			return false; /* outside the filter */
		r = (r * in + 127) / 255;
		g = (g * in + 127) / 255;
		b = (b * in + 127) / 255;
		alpha = in;
	}
	*colour = r << 16 | g << 8 | b;
	if (flags & TB_POLYLINE_AA_ALPHA)
		*colour |= alpha << 24;
	return true;
}

#endif

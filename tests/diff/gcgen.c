/*
 * gcgen: random GC attributes for the differential test: all 16 functions,
 * plane masks, colours, line width/style/cap/join, dashes with offsets, fill
 * styles with tiles and stipples of odd sizes and their origins, fill rule,
 * arc mode, subwindow mode, graphics exposures, clip rectangles and clip
 * masks with origins, fonts.
 * No paper section: these are the X protocol's GC components (the DDX maps
 * them to the engine's raster op, plane mask and pattern registers). Changes
 * are applied a few at a time so the server's GC validation sees partial
 * changes as real clients cause them.
 */
#include <string.h>

#include "xdiff.h"

const char *const xd_function_names[16] = {
	"clear", "and", "andReverse", "copy", "andInverted", "noop", "xor", "or",
	"nor", "equiv", "invert", "orReverse", "copyInverted", "orInverted", "nand", "set",
};

static unsigned long random_pixel(xd_rng *r)
{
	static const unsigned long special[] = { 0, 0xffffff, 0xff0000, 0x00ff00, 0x0000ff, 0x808080 };
	if (xd_chance(r, 25))
		return special[xd_range(r, 0, 5)];
	return xd_u32(r) & 0xffffff;
}

/* Odd sizes on purpose: the ones that do not divide 32 catch pattern
 * alignment errors. */
static int pattern_size(xd_rng *r)
{
	static const int sizes[] = { 1, 2, 3, 4, 5, 7, 8, 9, 13, 16, 17, 23, 31, 32, 33, 47 };
	return sizes[xd_range(r, 0, 15)];
}

static void set_clip(xd_target *t, xd_rng *r, int g)
{
	xd_gcv *v = &t->m.gc[g];
	int k = xd_range(r, 0, 9);
	if (k < 3) {
		v->clip_kind = XD_CLIP_NONE;
		XSetClipMask(t->dpy, t->gc[g], None);
	} else if (k < 7) {
		v->clip_kind = XD_CLIP_RECTS;
		v->nclip = xd_chance(r, 5) ? 0 : xd_range(r, 1, XD_MAXCLIP);
		for (int i = 0; i < v->nclip; i++) {
			XRectangle *c = &v->clip[i];
			c->x = xd_range(r, -30, 420), c->y = xd_range(r, -30, 320);
			c->width = xd_range(r, 1, 220), c->height = xd_range(r, 1, 160);
		}
		v->clip_x = xd_range(r, -40, 40), v->clip_y = xd_range(r, -40, 40);
		XSetClipRectangles(t->dpy, t->gc[g], v->clip_x, v->clip_y, v->clip, v->nclip, Unsorted);
	} else {
		v->clip_kind = XD_CLIP_MASK;
		v->mask_w = xd_range(r, 8, 360), v->mask_h = xd_range(r, 8, 280);
		Pixmap p = xd_random_pixmap(t, r, v->mask_w, v->mask_h, 1);
		v->clip_x = xd_range(r, -40, 60), v->clip_y = xd_range(r, -40, 60);
		XSetClipOrigin(t->dpy, t->gc[g], v->clip_x, v->clip_y);
		XSetClipMask(t->dpy, t->gc[g], p);
		XFreePixmap(t->dpy, p);
	}
}

static void set_dashes(xd_target *t, xd_rng *r, int g)
{
	xd_gcv *v = &t->m.gc[g];
	v->ndash = xd_range(r, 1, XD_MAXDASH);
	for (int i = 0; i < v->ndash; i++)
		v->dash[i] = (unsigned char)xd_range(r, 1, xd_chance(r, 20) ? 40 : 12);
	v->dash_offset = xd_range(r, 0, 30);
	XSetDashes(t->dpy, t->gc[g], v->dash_offset, (char *)v->dash, v->ndash);
}

/* Applies nchanges random attribute changes to GC g (and its shadow). */
void xd_gc_mutate(xd_target *t, xd_rng *r, int g, int nchanges)
{
	xd_gcv *v = &t->m.gc[g];
	Display *d = t->dpy;
	GC gc = t->gc[g];
	for (int n = 0; n < nchanges; n++) {
		XGCValues x;
		unsigned long mask = 0;
		switch (xd_range(r, 0, 19)) {
		case 0:
			x.function = v->function = xd_chance(r, 30) ? GXcopy : xd_range(r, 0, 15);
			mask = GCFunction;
			break;
		case 1: {
			int k = xd_range(r, 0, 3);
			v->planemask = k == 0 ? 0xffffffffUL : k == 1 ? (xd_u32(r) & 0xffffff) : k == 2 ? 0xff00ff : xd_u32(r);
			x.plane_mask = v->planemask;
			mask = GCPlaneMask;
			break;
		}
		case 2: x.foreground = v->fg = random_pixel(r), mask = GCForeground; break;
		case 3: x.background = v->bg = random_pixel(r), mask = GCBackground; break;
		case 4:
			x.line_width = v->line_width = xd_chance(r, 40) ? xd_range(r, 0, 2) : xd_range(r, 0, 20);
			mask = GCLineWidth;
			break;
		case 5: x.line_style = v->line_style = xd_range(r, LineSolid, LineDoubleDash), mask = GCLineStyle; break;
		case 6: x.cap_style = v->cap_style = xd_range(r, CapNotLast, CapProjecting), mask = GCCapStyle; break;
		case 7: x.join_style = v->join_style = xd_range(r, JoinMiter, JoinBevel), mask = GCJoinStyle; break;
		case 8: x.fill_style = v->fill_style = xd_range(r, FillSolid, FillOpaqueStippled), mask = GCFillStyle; break;
		case 9: x.fill_rule = v->fill_rule = xd_range(r, EvenOddRule, WindingRule), mask = GCFillRule; break;
		case 10:
			v->tile_w = pattern_size(r), v->tile_h = pattern_size(r);
			x.tile = xd_random_pixmap(t, r, v->tile_w, v->tile_h, t->depth);
			XChangeGC(d, gc, GCTile, &x);
			XFreePixmap(d, x.tile);
			break;
		case 11:
			v->stip_w = pattern_size(r), v->stip_h = pattern_size(r);
			x.stipple = xd_random_pixmap(t, r, v->stip_w, v->stip_h, 1);
			XChangeGC(d, gc, GCStipple, &x);
			XFreePixmap(d, x.stipple);
			break;
		case 12:
			x.ts_x_origin = v->ts_x = xd_range(r, -40, 40);
			x.ts_y_origin = v->ts_y = xd_range(r, -40, 40);
			mask = GCTileStipXOrigin | GCTileStipYOrigin;
			break;
		case 13:
			if (v->clip_kind == XD_CLIP_NONE)
				set_clip(t, r, g);
			x.clip_x_origin = v->clip_x = xd_range(r, -40, 40);
			x.clip_y_origin = v->clip_y = xd_range(r, -40, 40);
			mask = GCClipXOrigin | GCClipYOrigin;
			break;
		case 14: set_clip(t, r, g); break;
		case 15: set_dashes(t, r, g); break;
		case 16: x.arc_mode = v->arc_mode = xd_range(r, ArcChord, ArcPieSlice), mask = GCArcMode; break;
		case 17:
			x.subwindow_mode = v->subwindow_mode = xd_chance(r, 70) ? ClipByChildren : IncludeInferiors;
			mask = GCSubwindowMode;
			break;
		case 18: x.graphics_exposures = v->graphics_exposures = xd_chance(r, 60), mask = GCGraphicsExposures; break;
		default:
			v->font = xd_range(r, 0, XD_NFONT - 1);
			x.font = t->font[v->font];
			mask = GCFont;
			break;
		}
		if (mask)
			XChangeGC(d, gc, mask, &x);
	}
}

static const char *pick(const char *const *names, int n, int i)
{
	return i >= 0 && i < n ? names[i] : "?";
}

void xd_gc_describe(const xd_gcv *v, char *buf, size_t len)
{
	static const char *const ls[] = { "Solid", "OnOffDash", "DoubleDash" };
	static const char *const cs[] = { "NotLast", "Butt", "Round", "Projecting" };
	static const char *const js[] = { "Miter", "Round", "Bevel" };
	static const char *const fs[] = { "Solid", "Tiled", "Stippled", "OpaqueStippled" };
	char dash[64] = "", clip[96] = "none";
	size_t o = 0;
	for (int i = 0; i < v->ndash && o < sizeof dash - 5; i++)
		o += (size_t)snprintf(dash + o, sizeof dash - o, "%s%d", i ? "," : "", v->dash[i]);
	if (v->clip_kind == XD_CLIP_RECTS)
		snprintf(clip, sizeof clip, "%d rects@(%d,%d) first %dx%d+%d+%d", v->nclip, v->clip_x, v->clip_y,
			 v->nclip ? v->clip[0].width : 0, v->nclip ? v->clip[0].height : 0,
			 v->nclip ? v->clip[0].x : 0, v->nclip ? v->clip[0].y : 0);
	else if (v->clip_kind == XD_CLIP_MASK)
		snprintf(clip, sizeof clip, "mask %dx%d@(%d,%d)", v->mask_w, v->mask_h, v->clip_x, v->clip_y);
	snprintf(buf, len,
		 "function=%s planemask=0x%lx fg=0x%06lx bg=0x%06lx line_width=%d line_style=%s "
		 "dashes=[%s] dash_offset=%d cap=%s join=%s fill=%s tile=%dx%d stipple=%dx%d ts=(%d,%d) "
		 "fill_rule=%s arc_mode=%s subwindow=%s graphics_exposures=%d clip=%s font=%s",
		 pick(xd_function_names, 16, v->function), v->planemask, v->fg, v->bg, v->line_width,
		 pick(ls, 3, v->line_style), dash, v->dash_offset, pick(cs, 4, v->cap_style),
		 pick(js, 3, v->join_style), pick(fs, 4, v->fill_style), v->tile_w, v->tile_h, v->stip_w,
		 v->stip_h, v->ts_x, v->ts_y, v->fill_rule == EvenOddRule ? "EvenOdd" : "Winding",
		 v->arc_mode == ArcChord ? "Chord" : "PieSlice",
		 v->subwindow_mode == ClipByChildren ? "ClipByChildren" : "IncludeInferiors",
		 v->graphics_exposures, clip, v->font < 0 ? "default" : xd_font_names[v->font]);
}

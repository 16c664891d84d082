/*
 * Window Ids (§4.4 "clip mask: primitive clipping to window boundaries is
 * handled by comparing pixel clip mask to a predefined, registered
 * destination window Id"): the 4-bit tag a window holds in the tag plane.
 *
 * Ids 1..15 go to viewable windows while they last; 0 means "no Id".
 * A window of another depth than the root's (an 8-bit window) comes
 * first: only its Id tells the RAMDACs its pixel format (§3). Then a
 * window whose colormap is not the default one (its Id is what points
 * the RAMDACs at its colormap's table), then top-level
 * windows and the root, then whichever window is drawn into with a clip of
 * several boxes (least recently drawn loses). The invariant kept in the
 * tag plane: tag k (k > 0) lies exactly over the clipList of the window
 * holding k and over its visible border (id_region), and every other
 * pixel of the screen has tag 0. So a window
 * with an Id can be drawn with one packet per primitive under CLIP_DST,
 * and windows without one still clip box by box, never through a stale
 * tag.
 *
 * Clip changes are seen in ClipNotify (every clipList change in mi's
 * ValidateTree, unrealize and the root's map calls it) and only recorded;
 * the tag writes are emitted before the next drawing packet (xo_begin) or
 * submission: first every stale piece is cleared to 0, then every new
 * clipList piece gets its Id, so the order in which ValidateTree visited
 * the windows never matters.
 *
 * Approximates: the tag writes are FILL_RECT packets with only the tag
 * plane enabled, one per box of the changed region, as the host side of
 * the real system would issue them.
 */
#include "xo_priv.h"

#include <stdlib.h>

/* An Id taken on demand from another window drawn this many draws ago,
 * not sooner: a few windows drawn in turn must not thrash the tag plane. */
#define XO_WID_STEAL_AGE 64u

enum { PRIO_OTHER = 0, PRIO_TOP = 1, PRIO_CMAP = 2, PRIO_DEPTH = 3 };

static int *wid_priv(WindowPtr win)
{
	return dixLookupPrivate(&win->devPrivates, &xo_window_key_rec);
}

int xo_window_id(WindowPtr win)
{
	int wid = *wid_priv(win);

	return wid > 0 ? wid : -1;
}

static int prio_of(WindowPtr win)
{
	Colormap cmap = wColormap(win);

	if (win->drawable.depth != win->drawable.pScreen->rootDepth)
		return PRIO_DEPTH;
	if (cmap != None && cmap != win->drawable.pScreen->defColormap)
		return PRIO_CMAP;
	if (!win->parent || !win->parent->parent)
		return PRIO_TOP;
	return PRIO_OTHER;
}

/* Whether win can hold an Id: drawn in the rgba quadrant and viewable. */
static Bool wants_id(WindowPtr win)
{
	return win->viewable && win->drawable.class == InputOutput &&
		xo_in_engine(&win->drawable);
}

static void mark_dirty(xo_wids *w, int k)
{
	if (!w->slot[k].dirty) {
		w->slot[k].dirty = TRUE;
		w->ndirty++;
	}
}

static void release(xo_wids *w, int k)
{
	xo_wid_slot *s = &w->slot[k];
	xo_engine *eng = xo_scr(w->screen)->eng;
	WindowPtr win = s->win;

	if (!win)
		return;
	*wid_priv(win) = 0;
	s->win = NULL;
	mark_dirty(w, k); /* its tags are cleared at the next sync */
	if (eng->wid_changed)
		(*eng->wid_changed)(w->screen, win, -1);
}

static void assign(xo_wids *w, int k, WindowPtr win, int prio)
{
	xo_wid_slot *s = &w->slot[k];
	xo_engine *eng = xo_scr(w->screen)->eng;

	s->win = win;
	s->prio = prio;
	s->last_use = ++w->clock;
	*wid_priv(win) = k;
	mark_dirty(w, k);
	if (eng->wid_changed)
		(*eng->wid_changed)(w->screen, win, k);
}

/* A free Id, or one taken from a window that needs it less: lower
 * priority, or (on_demand) equal priority and not drawn for a while.
 * Returns 0 when none is to be had. */
static int pick(xo_wids *w, int prio, Bool on_demand)
{
	int victim = 0;

	for (int k = 1; k < TB_NUM_WIDS; k++) {
		xo_wid_slot *s = &w->slot[k];

		if (!s->win)
			return k;
		if (s->prio > prio ||
		    (s->prio == prio &&
		     (!on_demand || w->clock - s->last_use < XO_WID_STEAL_AGE)))
			continue;
		if (!victim || s->prio < w->slot[victim].prio ||
		    (s->prio == w->slot[victim].prio &&
		     s->last_use < w->slot[victim].last_use))
			victim = k;
	}
	if (victim)
		release(w, victim);
	return victim;
}

static int try_assign(xo_wids *w, WindowPtr win, Bool on_demand)
{
	int prio = prio_of(win);
	int k = pick(w, prio, on_demand);

	if (k)
		assign(w, k, win, prio);
	return k;
}

static void fill_tag(xo_engine *eng, RegionPtr r, uint32_t tag)
{
	int n = RegionNumRects(r);
	BoxPtr b = RegionRects(r);

	if (n == 0)
		return;
	xo_reg(eng, TB_REG_TAG, tag);
	for (; n--; b++)
		tb_emit_fill_rect_join(&eng->cb, b->x1, b->y1, b->x2 - b->x1,
				       b->y2 - b->y1);
}

/* What a window's Id covers: its clipList and, for a window without a
 * SHAPE, the visible part of its border, so that the RAMDACs show the
 * border through the window's own table and pixel format (§3, §4.4). A
 * drawing packet under the tag test is bounded by its clip's extents,
 * which for an unshaped window lie inside its interior, so a border
 * holding the Id never takes drawing meant for the inside. */
static void id_region(WindowPtr win, RegionPtr out)
{
	BoxRec in;
	RegionRec inside, border;

	RegionCopy(out, &win->clipList);
	if (!win->borderWidth || wBoundingShape(win) || wClipShape(win))
		return;
	in.x1 = win->drawable.x;
	in.y1 = win->drawable.y;
	in.x2 = win->drawable.x + win->drawable.width;
	in.y2 = win->drawable.y + win->drawable.height;
	RegionInit(&inside, &in, 1);
	RegionNull(&border);
	RegionSubtract(&border, &win->borderClip, &inside);
	RegionUnion(out, out, &border);
	RegionUninit(&border);
	RegionUninit(&inside);
}

void xo_wid_sync(xo_engine *eng)
{
	xo_wids *w = eng->xo_wids;
	RegionRec tmp, cover;

	if (!w || !w->ndirty)
		return;
	xo_reg(eng, TB_REG_DST_QUAD, (uint32_t)eng->rgba_quad);
	xo_reg(eng, TB_REG_WRITE_EN, TB_WE_TAG);
	xo_reg(eng, TB_REG_CLIP_MODE, TB_CLIP_NONE);
	RegionNull(&tmp);
	RegionNull(&cover);
	/* pass 1: pixels that carry an Id their window no longer covers */
	for (int k = 1; k < TB_NUM_WIDS; k++) {
		xo_wid_slot *s = &w->slot[k];

		if (!s->dirty)
			continue;
		if (s->win) {
			id_region(s->win, &cover);
			RegionSubtract(&tmp, &s->tagged, &cover);
		} else
			RegionCopy(&tmp, &s->tagged);
		fill_tag(eng, &tmp, 0);
	}
	/* pass 2: the new parts of every clipList; windows' clipLists are
	 * disjoint, so no pass-2 write lands on another Id's pixels */
	for (int k = 1; k < TB_NUM_WIDS; k++) {
		xo_wid_slot *s = &w->slot[k];

		if (!s->dirty)
			continue;
		if (s->win) {
			id_region(s->win, &cover);
			RegionSubtract(&tmp, &cover, &s->tagged);
			fill_tag(eng, &tmp, (uint32_t)k);
			RegionCopy(&s->tagged, &cover);
		} else {
			RegionEmpty(&s->tagged);
		}
		s->dirty = FALSE;
	}
	w->ndirty = 0;
	RegionUninit(&tmp);
	RegionUninit(&cover);
	/* back to xo_begin's state */
	xo_reg(eng, TB_REG_WRITE_EN, TB_WE_DATA);
}

int xo_clip_id(xo_engine *eng, RegionPtr clip)
{
	xo_wids *w = eng->xo_wids;

	if (!w || RegionNumRects(clip) <= 1)
		return -1;
	for (int k = 1; k < TB_NUM_WIDS; k++) {
		xo_wid_slot *s = &w->slot[k];

		if (s->win && &s->win->clipList == clip) {
			if (s->dirty)
				return -1; /* tags not written yet */
			s->last_use = ++w->clock;
			return k;
		}
	}
	return -1;
}

int xo_draw_id(DrawablePtr d, GCPtr gc)
{
	xo_engine *eng = xo_screen_engine(d->pScreen);
	WindowPtr win = (WindowPtr)d;
	RegionPtr clip = fbGetCompositeClip(gc);
	int k;

	/* the composite clip is the clipList itself exactly when there is
	 * no client clip and the GC clips by children (miComputeCompositeClip) */
	if (d->type != DRAWABLE_WINDOW || clip != &win->clipList ||
	    RegionNumRects(clip) <= 1 || !eng->xo_wids)
		return -1;
	k = *wid_priv(win);
	if (k <= 0) {
		if (!wants_id(win))
			return -1;
		k = try_assign(eng->xo_wids, win, TRUE);
		if (!k)
			return -1;
	}
	xo_wid_sync(eng);
	eng->xo_wids->slot[k].last_use = ++eng->xo_wids->clock;
	return k;
}

int xo_wid_acquire(WindowPtr win)
{
	xo_engine *eng = xo_screen_engine(win->drawable.pScreen);
	xo_wids *w = eng ? eng->xo_wids : NULL;
	int k;

	if (!w || !wants_id(win) || !RegionNotEmpty(&win->clipList))
		return -1;
	k = *wid_priv(win);
	if (k <= 0)
		k = try_assign(w, win, TRUE);
	if (k <= 0)
		return -1;
	w->slot[k].last_use = ++w->clock;
	xo_wid_sync(eng);
	return k;
}

/* Board cost (docs/isa.md, IPE cycles) of an instruction: the setup every
 * IPE runs once, and the cycles per pixel of the primitive it owns. */
static void op_cost(enum tb_opcode op, int64_t *setup, int64_t *per_pixel)
{
	switch (op) {
	case TB_OP_BITMAP: /* adjust, scan_line, attr, flat, stipple, memop */
		*setup = 46;
		*per_pixel = 6;
		break;
	case TB_OP_COPY_AREA: /* adjust, scan_line, draw_copy/dma, memop */
	case TB_OP_DMA_WRITE:
		*setup = 34;
		*per_pixel = 5;
		break;
	default: /* FILL_RECT: adjust, scan_bidirect, draw_flat, memop */
		*setup = 50;
		*per_pixel = 4;
		break;
	}
}

/* n boxes of total area a inside extents of area e: one packet over the
 * extents under the tag test is cheaper when the setups saved on all 20
 * IPEs outweigh the clip mask's read-modify-write (2 more cycles a pixel
 * unless the rop reads the destination anyway) and the obscured pixels
 * scanned. */
static Bool pays(enum tb_opcode op, int64_t n, int64_t a, int64_t e,
		 Bool rmw)
{
	int64_t setup, pp;

	if (n <= 1)
		return FALSE;
	op_cost(op, &setup, &pp);
	return TB_NUM_IPES * setup * (n - 1) >
		(pp + 2) * e - (pp + (rmw ? 2 : 0)) * a;
}

Bool xo_tags_pay(RegionPtr clip, const BoxRec *prim, enum tb_opcode op,
		 Bool rmw)
{
	int nbox = RegionNumRects(clip);
	BoxPtr b = RegionRects(clip);
	int64_t n = 0, a = 0;

	for (; nbox--; b++) {
		int x1, x2, y1, y2;

		if (b->y1 >= prim->y2)
			break; /* boxes are sorted by band */
		x1 = max(b->x1, prim->x1);
		x2 = min(b->x2, prim->x2);
		y1 = max(b->y1, prim->y1);
		y2 = min(b->y2, prim->y2);
		if (x1 < x2 && y1 < y2) {
			n++;
			a += (int64_t)(x2 - x1) * (y2 - y1);
		}
	}
	return pays(op, n, a, (int64_t)(prim->x2 - prim->x1) *
		    (prim->y2 - prim->y1), rmw);
}

Bool xo_tags_pay_boxes(BoxPtr box, int nbox, BoxPtr ext, enum tb_opcode op,
		       Bool rmw)
{
	int64_t a = 0;

	if (nbox <= 0)
		return FALSE;
	*ext = box[0];
	for (int i = 0; i < nbox; i++) {
		ext->x1 = min(ext->x1, box[i].x1);
		ext->y1 = min(ext->y1, box[i].y1);
		ext->x2 = max(ext->x2, box[i].x2);
		ext->y2 = max(ext->y2, box[i].y2);
		a += (int64_t)(box[i].x2 - box[i].x1) * (box[i].y2 - box[i].y1);
	}
	return pays(op, nbox, a, (int64_t)(ext->x2 - ext->x1) *
		    (ext->y2 - ext->y1), rmw);
}

Bool xo_rop_reads_dst(GCPtr gc)
{
	FbGCPrivPtr fp = fbGetGCPrivate(gc);

	return !(gc->alu == GXclear || gc->alu == GXcopy ||
		 gc->alu == GXcopyInverted || gc->alu == GXset) ||
		(uint32_t)fp->pm != 0xffffffffu;
}

Bool xo_loaded_rop_reads_dst(xo_engine *eng)
{
	uint32_t need = (1u << TB_REG_ROP) | (1u << TB_REG_PLANEMASK);
	uint32_t rop = eng->xo_regs[TB_REG_ROP];

	if ((eng->xo_regs_valid & need) != need)
		return FALSE;
	return !(rop == GXclear || rop == GXcopy || rop == GXcopyInverted ||
		 rop == GXset) || eng->xo_regs[TB_REG_PLANEMASK] != 0xffffffffu;
}

void xo_clip_begin(xo_engine *eng, int wid)
{
	xo_reg(eng, TB_REG_WINDOW_ID, (uint32_t)wid);
	xo_reg(eng, TB_REG_CLIP_MODE, TB_CLIP_DST);
}

void xo_clip_end(xo_engine *eng)
{
	xo_reg(eng, TB_REG_CLIP_MODE, TB_CLIP_NONE);
}

/* ---- screen hooks ---- */

static void xo_ClipNotify(WindowPtr win, int dx, int dy)
{
	ScreenPtr screen = win->drawable.pScreen;
	xo_screen *s = xo_scr(screen);
	int k = *wid_priv(win);

	if (s->ClipNotify) {
		screen->ClipNotify = s->ClipNotify;
		(*screen->ClipNotify)(win, dx, dy);
		s->ClipNotify = screen->ClipNotify;
		screen->ClipNotify = xo_ClipNotify;
	}
	if (k > 0) {
		if (wants_id(win))
			mark_dirty(&s->wids, k);
		else
			release(&s->wids, k);
	} else if (wants_id(win) && RegionNotEmpty(&win->clipList)) {
		(void)try_assign(&s->wids, win, FALSE);
	}
}

static Bool xo_DestroyWindow(WindowPtr win)
{
	ScreenPtr screen = win->drawable.pScreen;
	xo_screen *s = xo_scr(screen);
	int k = *wid_priv(win);
	Bool ok;

	if (k > 0)
		release(&s->wids, k);
	screen->DestroyWindow = s->DestroyWindow;
	ok = (*screen->DestroyWindow)(win);
	s->DestroyWindow = screen->DestroyWindow;
	screen->DestroyWindow = xo_DestroyWindow;
	return ok;
}

static Bool xo_ChangeWindowAttributes(WindowPtr win, unsigned long mask)
{
	ScreenPtr screen = win->drawable.pScreen;
	xo_screen *s = xo_scr(screen);
	int k;
	Bool ok;

	screen->ChangeWindowAttributes = s->ChangeWindowAttributes;
	ok = (*screen->ChangeWindowAttributes)(win, mask);
	s->ChangeWindowAttributes = screen->ChangeWindowAttributes;
	screen->ChangeWindowAttributes = xo_ChangeWindowAttributes;

	if (!(mask & CWColormap))
		return ok;
	k = *wid_priv(win);
	if (k > 0)
		s->wids.slot[k].prio = prio_of(win);
	else if (wants_id(win) && prio_of(win) == PRIO_CMAP)
		(void)try_assign(&s->wids, win, FALSE);
	return ok;
}

Bool xo_wid_init(ScreenPtr screen)
{
	xo_screen *s = xo_scr(screen);
	xo_wids *w = &s->wids;
	xo_engine *eng = s->eng;

	w->screen = screen;
	for (int k = 0; k < TB_NUM_WIDS; k++)
		RegionNull(&w->slot[k].tagged);
	eng->xo_wids = w;
	/* pixel memory outlives server generations: no tag is valid now */
	xo_reg(eng, TB_REG_DST_QUAD, (uint32_t)eng->rgba_quad);
	xo_reg(eng, TB_REG_WRITE_EN, TB_WE_TAG);
	xo_reg(eng, TB_REG_CLIP_MODE, TB_CLIP_NONE);
	xo_reg(eng, TB_REG_TAG, 0);
	tb_emit_fill_rect(&eng->cb, 0, 0, TB_QUAD_W, TB_QUAD_H);
	xo_reg(eng, TB_REG_WRITE_EN, TB_WE_DATA);

	s->ClipNotify = screen->ClipNotify;
	screen->ClipNotify = xo_ClipNotify;
	s->DestroyWindow = screen->DestroyWindow;
	screen->DestroyWindow = xo_DestroyWindow;
	s->ChangeWindowAttributes = screen->ChangeWindowAttributes;
	screen->ChangeWindowAttributes = xo_ChangeWindowAttributes;
	return TRUE;
}

void xo_wid_fini(ScreenPtr screen)
{
	xo_screen *s = xo_scr(screen);
	xo_wids *w = &s->wids;

	screen->ClipNotify = s->ClipNotify;
	screen->DestroyWindow = s->DestroyWindow;
	screen->ChangeWindowAttributes = s->ChangeWindowAttributes;
	for (int k = 0; k < TB_NUM_WIDS; k++) {
		if (w->slot[k].win)
			*wid_priv(w->slot[k].win) = 0;
		RegionUninit(&w->slot[k].tagged);
	}
	s->eng->xo_wids = NULL;
}

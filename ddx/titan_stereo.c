/*
 * The stereo video mode (§3: "various video and stereo display modes ...
 * controlled by an integrated video timing generator"; §3.2: four display
 * quadrants with 1M VRAM). With -stereo the timing generator runs its
 * stereo mode (tb_video_set_stereo): the left eye is the display as
 * always (buffer 0, or a window's DBE flip buffer), the right eye reads
 * each pixel from the display buffer its Id's attribute entry names for
 * that eye (WID_ATTR with TB_WID_STEREO). A window made stereo through
 * TITAN-STEREO (titan_stereo_ext.c) has a right-eye buffer: a pixmap in
 * system memory, drawn by fb like every pixmap (and like DBE's back
 * buffers), which reaches display buffer 1 by IOP DMA at the refresh
 * after it changed (its damage) or the window's clip moved; the window's
 * border goes there by an area copy from the draw buffer, so both eyes
 * show it. The window's Id selects buffer 1 for the right eye; every
 * other window's Id shows its own buffer to both eyes. docs/video.md.
 *
 * When the window changes size, so does its eye buffer (PositionWindow,
 * as mi's DBE resizes back buffers): the old contents stay at the top
 * left, the rest is black.
 *
 * Approximates: a stereo window needs an Id of its own (taken again at
 * each refresh if another window took it); without one it shows its left
 * eye to both.
 */
#ifdef HAVE_DIX_CONFIG_H
#include <dix-config.h>
#endif

#include <stdlib.h>
#include <string.h>

#include "scrnintstr.h"
#include "windowstr.h"
#include "pixmapstr.h"
#include "gcstruct.h"
#include "resource.h"
#include "damage.h"

#include "titan/cmdbuf.h"
#include "titan.h"

#define RIGHT_BUFFER 1 /* the display quadrant of the right eye */

typedef struct stereo_win {
	struct stereo_win *next;
	WindowPtr win;       /* NULL once the window is gone */
	XID eye_id;
	PixmapPtr eye;
	DamagePtr damage;
	RegionRec shown;     /* the window's clip list at the last upload */
	bool uploaded;
} stereo_win;

static stereo_win *stereo_wins[TITAN_MAX_SCREENS];
static DestroyWindowProcPtr wrapped_destroy[TITAN_MAX_SCREENS];
static PositionWindowProcPtr wrapped_position[TITAN_MAX_SCREENS];
RESTYPE titan_stereo_eye_type;

static stereo_win *
find_window(ScreenPtr screen, WindowPtr win)
{
	for (stereo_win *e = stereo_wins[screen->myNum]; e; e = e->next)
		if (e->win == win)
			return e;
	return NULL;
}

bool
titan_stereo_window(titan_screen *ts, WindowPtr win)
{
	return find_window(screenInfo.screens[ts->index], win) != NULL;
}

/* The Id entry of win stops naming a right-eye buffer. */
static void
drop_right_eye(ScreenPtr screen, WindowPtr win)
{
	titan_screen *ts = titan_screen_get(screen);

	for (int wid = 0; wid < TB_NUM_WIDS; wid++)
		if (ts->wid_display_window[wid] == win &&
		    ts->wid_right_on[wid]) {
			ts->wid_right_on[wid] = false;
			titan_cmap_reload_wid(screen, wid);
		}
}

/* The eye buffer resource's delete function (DestroyEyeBuffer, the
 * window's destruction, the client's end). */
int
titan_stereo_eye_delete(void *value, XID id)
{
	PixmapPtr eye = value;
	ScreenPtr screen = eye->drawable.pScreen;
	stereo_win **p = &stereo_wins[screen->myNum];

	while (*p && (*p)->eye != eye)
		p = &(*p)->next;
	if (*p) {
		stereo_win *e = *p;

		*p = e->next;
		if (e->win)
			drop_right_eye(screen, e->win);
		if (e->damage) {
			DamageUnregister(e->damage);
			DamageDestroy(e->damage);
		}
		RegionUninit(&e->shown);
		free(e);
	}
	(*screen->DestroyPixmap)(eye);
	return Success;
}

int
titan_stereo_create(ClientPtr client, WindowPtr win, XID id)
{
	ScreenPtr screen = win->drawable.pScreen;
	int w = win->drawable.width, h = win->drawable.height;
	stereo_win *e;
	PixmapPtr eye;
	GCPtr gc;

	if (!titan_opts.stereo || win->drawable.class == InputOnly ||
	    win->drawable.depth != TITAN_DEPTH)
		return BadMatch;
	if (find_window(screen, win))
		return BadAccess;
	eye = (*screen->CreatePixmap)(screen, w ? w : 1, h ? h : 1,
				      TITAN_DEPTH, 0);
	e = calloc(1, sizeof(*e));
	if (!eye || !e || !DamageSetup(screen)) {
		free(e);
		if (eye)
			(*screen->DestroyPixmap)(eye);
		return BadAlloc;
	}
	/* both eyes start as the window is now */
	gc = GetScratchGC(TITAN_DEPTH, screen);
	if (gc) {
		ValidateGC(&eye->drawable, gc);
		(*gc->ops->CopyArea)(&win->drawable, &eye->drawable, gc, 0, 0,
				     (unsigned)w, (unsigned)h, 0, 0);
		FreeScratchGC(gc);
	}
	e->win = win;
	e->eye_id = id;
	e->eye = eye;
	RegionNull(&e->shown);
	e->damage = DamageCreate(NULL, NULL, DamageReportNone, TRUE, screen,
				 NULL);
	if (e->damage)
		DamageRegister(&eye->drawable, e->damage);
	e->next = stereo_wins[screen->myNum];
	stereo_wins[screen->myNum] = e;
	/* on failure AddResource has called titan_stereo_eye_delete */
	return AddResource(id, titan_stereo_eye_type, eye) ? Success
							   : BadAlloc;
}

/* A stereo window's destruction frees its eye buffer first. */
static Bool
titan_stereo_destroy_window(WindowPtr win)
{
	ScreenPtr screen = win->drawable.pScreen;
	stereo_win *e;
	Bool ok;

	while ((e = find_window(screen, win)) != NULL) {
		e->win = NULL; /* its Id forgets it with titan_cmap's hook */
		drop_right_eye(screen, win);
		FreeResource(e->eye_id, RT_NONE);
	}
	screen->DestroyWindow = wrapped_destroy[screen->myNum];
	ok = (*screen->DestroyWindow)(win);
	wrapped_destroy[screen->myNum] = screen->DestroyWindow;
	screen->DestroyWindow = titan_stereo_destroy_window;
	return ok;
}

/* A new eye buffer of the window's size: the old one's pixels at the top
 * left, black elsewhere. */
static void
resize_eye(stereo_win *e)
{
	WindowPtr win = e->win;
	ScreenPtr screen = win->drawable.pScreen;
	int w = max(win->drawable.width, 1), h = max(win->drawable.height, 1);
	PixmapPtr old = e->eye, eye;
	xRectangle all = { 0, 0, (CARD16)w, (CARD16)h };
	ChangeGCVal black = { .val = 0 };
	GCPtr gc;

	if (old->drawable.width == w && old->drawable.height == h)
		return;
	eye = (*screen->CreatePixmap)(screen, w, h, TITAN_DEPTH, 0);
	gc = GetScratchGC(TITAN_DEPTH, screen);
	if (!eye || !gc) {
		if (eye)
			(*screen->DestroyPixmap)(eye);
		if (gc)
			FreeScratchGC(gc);
		return; /* out of memory: the old size stays */
	}
	ChangeGC(NullClient, gc, GCForeground, &black);
	ValidateGC(&eye->drawable, gc);
	(*gc->ops->PolyFillRect)(&eye->drawable, gc, 1, &all);
	(*gc->ops->CopyArea)(&old->drawable, &eye->drawable, gc, 0, 0,
			     old->drawable.width, old->drawable.height, 0, 0);
	FreeScratchGC(gc);
	if (e->damage)
		DamageUnregister(e->damage);
	ChangeResourceValue(e->eye_id, titan_stereo_eye_type, eye);
	e->eye = eye;
	if (e->damage)
		DamageRegister(&eye->drawable, e->damage);
	e->uploaded = false;
	(*screen->DestroyPixmap)(old);
}

static Bool
titan_stereo_position_window(WindowPtr win, int x, int y)
{
	ScreenPtr screen = win->drawable.pScreen;
	stereo_win *e = find_window(screen, win);
	Bool ok;

	screen->PositionWindow = wrapped_position[screen->myNum];
	ok = (*screen->PositionWindow)(win, x, y);
	wrapped_position[screen->myNum] = screen->PositionWindow;
	screen->PositionWindow = titan_stereo_position_window;
	if (e)
		resize_eye(e);
	return ok;
}

/* The right eye of the window's visible part: its eye buffer by DMA into
 * display buffer 1 (black beyond the buffer), its border by an area copy
 * from the draw buffer. */
static void
upload(titan_screen *ts, stereo_win *e, int quad)
{
	tb_cmdbuf *cb = &ts->eng.cb;
	WindowPtr win = e->win;
	PixmapPtr eye = e->eye;
	int ex = win->drawable.x, ey = win->drawable.y;
	int ew = eye->drawable.width, eh = eye->drawable.height;
	const uint8_t *bits = eye->devPrivate.ptr;
	int n = RegionNumRects(&win->clipList);
	BoxPtr b = RegionRects(&win->clipList);
	RegionRec border;

	tb_emit_reg(cb, TB_REG_DST_QUAD, (uint32_t)quad);
	tb_emit_reg(cb, TB_REG_SRC_QUAD, (uint32_t)ts->rgba_quad);
	tb_emit_reg(cb, TB_REG_CLIP_MODE, TB_CLIP_NONE);
	tb_emit_reg(cb, TB_REG_WRITE_EN, TB_WE_DATA);
	tb_emit_reg(cb, TB_REG_ROP, 3 /* GXcopy */);
	tb_emit_reg(cb, TB_REG_PLANEMASK, 0xffffffffu);
	tb_emit_reg(cb, TB_REG_FG, 0);
	for (int k = 0; k < n; k++) {
		int x1 = max(b[k].x1, ex), y1 = max(b[k].y1, ey);
		int x2 = min(b[k].x2, ex + ew), y2 = min(b[k].y2, ey + eh);
		uint8_t *dst;
		uint32_t off;

		if (x1 > b[k].x1 || y1 > b[k].y1 || x2 < b[k].x2 ||
		    y2 < b[k].y2)
			tb_emit_fill_rect(cb, b[k].x1, b[k].y1,
					  b[k].x2 - b[k].x1, b[k].y2 - b[k].y1);
		if (x1 >= x2 || y1 >= y2)
			continue;
		off = tb_data_alloc(cb, (size_t)(x2 - x1) * (y2 - y1) * 4,
				    (void **)&dst);
		for (int y = y1; y < y2; y++)
			memcpy(dst + (size_t)(y - y1) * (x2 - x1) * 4,
			       bits + (size_t)(y - ey) * eye->devKind +
			       (size_t)(x1 - ex) * 4, (size_t)(x2 - x1) * 4);
		tb_emit_dma(cb, TB_OP_DMA_WRITE, TB_DMA_2D_UNPACKED, x1, y1,
			    x2 - x1, y2 - y1, off, (uint32_t)(x2 - x1) * 4);
	}
	RegionNull(&border);
	RegionSubtract(&border, &win->borderClip, &win->clipList);
	n = RegionNumRects(&border);
	b = RegionRects(&border);
	for (int k = 0; k < n; k++)
		tb_emit_copy_area(cb, b[k].x1, b[k].y1, b[k].x1, b[k].y1,
				  b[k].x2 - b[k].x1, b[k].y2 - b[k].y1);
	RegionUninit(&border);
	xo_invalidate_regs(&ts->eng);
}

/* Before each refresh: every stereo window keeps an Id whose entry names
 * the right-eye buffer, and what changed goes to display buffer 1. */
void
titan_stereo_refresh(titan_screen *ts)
{
	ScreenPtr screen = screenInfo.screens[ts->index];

	for (stereo_win *e = stereo_wins[ts->index]; e; e = e->next) {
		WindowPtr win = e->win;
		int wid, quad;

		if (!win || !win->viewable)
			continue;
		wid = xo_wid_acquire(win);
		if (wid < 0)
			continue;
		if (ts->wid_display_window[wid] != win ||
		    !ts->wid_right_on[wid]) {
			if (ts->wid_display_window[wid] != win)
				ts->wid_display[wid] = 0;
			ts->wid_display_window[wid] = win;
			ts->wid_right_on[wid] = true;
			titan_cmap_reload_wid(screen, wid);
		}
		if (e->uploaded && RegionEqual(&e->shown, &win->clipList) &&
		    e->damage && !RegionNotEmpty(DamageRegion(e->damage)))
			continue;
		quad = titan_video_display_quad(ts, RIGHT_BUFFER);
		if (quad < 0)
			continue;
		upload(ts, e, quad);
		if (e->damage)
			DamageEmpty(e->damage);
		RegionCopy(&e->shown, &win->clipList);
		e->uploaded = true;
	}
}

Bool
titan_stereo_screen_init(ScreenPtr screen)
{
	titan_screen *ts = titan_screen_get(screen);

	tb_video_set_stereo(ts->board, titan_opts.stereo);
	if (!titan_opts.stereo)
		return TRUE;
	wrapped_destroy[screen->myNum] = screen->DestroyWindow;
	screen->DestroyWindow = titan_stereo_destroy_window;
	wrapped_position[screen->myNum] = screen->PositionWindow;
	screen->PositionWindow = titan_stereo_position_window;
	return TRUE;
}

void
titan_stereo_screen_fini(ScreenPtr screen)
{
	if (screen->DestroyWindow == titan_stereo_destroy_window)
		screen->DestroyWindow = wrapped_destroy[screen->myNum];
	if (screen->PositionWindow == titan_stereo_position_window)
		screen->PositionWindow = wrapped_position[screen->myNum];
	/* the clients' resources, eye buffers among them, are gone */
	stereo_wins[screen->myNum] = NULL;
}

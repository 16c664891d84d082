/*
 * Colormaps in the RAMDACs (§3: three RAMDACs, one per colour channel, each
 * with five colormap tables chosen per pixel through its window Id, §4.4).
 * Each installed colormap owns one of the five tables, so up to five maps
 * are installed at once (MaxInstalledMaps = 5); installing a sixth evicts
 * the least recently installed. TrueColor maps load identity ramps,
 * DirectColor maps their cells, the 8-bit classes one cell per index.
 * Every window that holds a window Id gets that Id's attribute entry
 * (table, pixel format of its depth, display buffer) pointed at its
 * colormap's table; a window whose map is not installed keeps the table
 * its Id had, showing whatever that table now holds. Every other pixel
 * carries tag 0 (xlib_ops keeps the tag plane so, xo_wid.c) and shows
 * through Id 0's entry, the default colormap's. An Id also covers its
 * window's visible border (xo_wid.c), so borders show through their
 * window's table and pixel format.
 *
 * Approximates: the table loads and selects are engine packets in the
 * command buffer; they reach the RAMDACs when it is next submitted (the
 * block handler, or the refresh timer), not at a vertical blank.
 */
#ifdef HAVE_DIX_CONFIG_H
#include <dix-config.h>
#endif

#include <string.h>

#include "colormapst.h"
#include "resource.h"
#include "scrnintstr.h"
#include "windowstr.h"

#include "titan/cmdbuf.h"
#include "titan.h"

#define RAMDAC_ENTRIES 256
#define RAMDAC_CHANNELS 3

static int
table_of(titan_screen *ts, ColormapPtr map)
{
	for (int t = 0; t < TB_NUM_CMAPS; t++)
		if (ts->table_map[t] == map)
			return t;
	return -1;
}

static int
table_of_id(titan_screen *ts, Colormap id)
{
	for (int t = 0; t < TB_NUM_CMAPS; t++)
		if (ts->table_map[t] && ts->table_map[t]->mid == id)
			return t;
	return -1;
}

/* The table a window's pixels should be seen through: its colormap's
 * when that is installed; else the one its Id already selects (a map
 * that lost its table shows through whatever that table holds now, as on
 * the hardware); else, for a new Id, the default colormap's. */
static int
table_for_window(titan_screen *ts, ScreenPtr screen, WindowPtr win, int wid)
{
	Colormap id = win ? wColormap(win) : None;
	int t = id != None ? table_of_id(ts, id) : -1;

	if (t >= 0)
		return t;
	if (win && ts->wid_sel_window[wid] == win)
		return ts->wid_sel[wid];
	t = table_of_id(ts, screen->defColormap);
	return t < 0 ? 0 : t;
}

/* Loads Id wid's attribute entry (§4.4): the table, the pixel format of
 * win's depth (an 8-bit pixel in the low byte of the word), the display
 * buffer (0, or win's DBE flip buffer: titan_video_wid_buffer). */
static void
load_wid_attr(titan_screen *ts, ScreenPtr screen, int wid, WindowPtr win)
{
	int t = table_for_window(ts, screen, win, wid);

	ts->wid_sel[wid] = t;
	ts->wid_sel_window[wid] = win;
	tb_emit_wid_attr(&ts->eng.cb, wid, t, titan_window_format(win), 0,
			 titan_video_wid_buffer(ts, wid, win));
	ts->cmap_serial++;
}

void
titan_cmap_reload_wid(ScreenPtr screen, int wid)
{
	titan_screen *ts = titan_screen_get(screen);

	load_wid_attr(ts, screen, wid, ts->wid_window[wid]);
}

static void
retarget_wids(titan_screen *ts, ScreenPtr screen)
{
	for (int wid = 0; wid < TB_NUM_WIDS; wid++)
		load_wid_attr(ts, screen, wid, ts->wid_window[wid]);
}

static void
load_identity(titan_screen *ts, int table)
{
	for (int i = 0; i < RAMDAC_ENTRIES; i++)
		for (int ch = 0; ch < RAMDAC_CHANNELS; ch++)
			tb_emit_ramdac_store(&ts->eng.cb, ch, table, i,
					     (uint32_t)i);
}

/* A cell's colour; cells of AllocColorPlanes share their values. */
static void
cell_rgb(const Entry *e, unsigned *r, unsigned *g, unsigned *b)
{
	if (e->fShared) {
		*r = e->co.shco.red->color;
		*g = e->co.shco.green->color;
		*b = e->co.shco.blue->color;
	} else {
		*r = e->co.local.red;
		*g = e->co.local.green;
		*b = e->co.local.blue;
	}
}

static void
load_table(titan_screen *ts, int table, ColormapPtr map)
{
	if (map->class == TrueColor) {
		load_identity(ts, table);
	} else if (map->class != DirectColor) {
		/* 8-bit classes: one cell per index, all three RAMDACs */
		int n = map->pVisual->ColormapEntries;

		for (int i = 0; i < RAMDAC_ENTRIES; i++) {
			unsigned r = 0, g = 0, b = 0;

			if (i < n)
				cell_rgb(&map->red[i], &r, &g, &b);
			tb_emit_ramdac_store(&ts->eng.cb, 0, table, i, r >> 8);
			tb_emit_ramdac_store(&ts->eng.cb, 1, table, i, g >> 8);
			tb_emit_ramdac_store(&ts->eng.cb, 2, table, i, b >> 8);
		}
	} else {
		for (int i = 0; i < RAMDAC_ENTRIES; i++) {
			tb_emit_ramdac_store(&ts->eng.cb, 0, table, i,
					     map->red[i].co.local.red >> 8);
			tb_emit_ramdac_store(&ts->eng.cb, 1, table, i,
					     map->green[i].co.local.green >> 8);
			tb_emit_ramdac_store(&ts->eng.cb, 2, table, i,
					     map->blue[i].co.local.blue >> 8);
		}
	}
	ts->cmap_serial++;
}

static int
pick_table(titan_screen *ts)
{
	int lru = 0;

	for (int t = 0; t < TB_NUM_CMAPS; t++) {
		if (!ts->table_map[t])
			return t;
		if (ts->table_stamp[t] < ts->table_stamp[lru])
			lru = t;
	}
	return lru;
}

static void
titan_install_colormap(ColormapPtr map)
{
	ScreenPtr screen = map->pScreen;
	titan_screen *ts = titan_screen_get(screen);
	int t = table_of(ts, map);
	ColormapPtr old;

	if (t >= 0) {
		ts->table_stamp[t] = ++ts->install_clock;
		return;
	}
	t = pick_table(ts);
	old = ts->table_map[t];
	ts->table_map[t] = map;
	ts->table_stamp[t] = ++ts->install_clock;
	load_table(ts, t, map);
	retarget_wids(ts, screen);
	titan_engine_flush(ts);
	if (old)
		WalkTree(screen, TellLostMap, &old->mid);
	WalkTree(screen, TellGainedMap, &map->mid);
}

/* The installed map seen last by the layers above: the default map when
 * uninstalling took it away, else the most recently installed one. */
static ColormapPtr
current_after_uninstall(titan_screen *ts, ScreenPtr screen)
{
	void *def = NULL;
	int best = -1;

	if (dixLookupResourceByType(&def, screen->defColormap, RT_COLORMAP,
				    serverClient, DixUseAccess) == Success &&
	    table_of(ts, def) < 0)
		return def;
	for (int t = 0; t < TB_NUM_CMAPS; t++)
		if (ts->table_map[t] &&
		    (best < 0 || ts->table_stamp[t] > ts->table_stamp[best]))
			best = t;
	return best < 0 ? NULL : ts->table_map[best];
}

static void
titan_uninstall_colormap(ColormapPtr map)
{
	ScreenPtr screen = map->pScreen;
	titan_screen *ts = titan_screen_get(screen);
	int t = table_of(ts, map);
	ColormapPtr next;

	/* As mi does: the default map stays; others leave room for it. */
	if (t < 0 || map->mid == screen->defColormap)
		return;
	ts->table_map[t] = NULL;
	WalkTree(screen, TellLostMap, &map->mid);
	retarget_wids(ts, screen);
	titan_engine_flush(ts);
	/*
	 * Layers above keep the map last installed through the screen (mi's
	 * sprite finds the cursor's colours in it, and this map is about to
	 * be freed): install the map that is current now through
	 * pScreen->InstallColormap, as miUninstallColormap does, even when it
	 * is already in a table (then only its stamp moves, to where it is).
	 */
	next = current_after_uninstall(ts, screen);
	if (next)
		(*screen->InstallColormap)(next);
}

static int
titan_list_installed_colormaps(ScreenPtr screen, Colormap *ids)
{
	titan_screen *ts = titan_screen_get(screen);
	bool listed[TB_NUM_CMAPS] = { false };
	int n = 0;

	/* most recently installed first */
	for (;;) {
		int best = -1;

		for (int t = 0; t < TB_NUM_CMAPS; t++)
			if (ts->table_map[t] && !listed[t] &&
			    (best < 0 ||
			     ts->table_stamp[t] > ts->table_stamp[best]))
				best = t;
		if (best < 0)
			return n;
		listed[best] = true;
		ids[n++] = ts->table_map[best]->mid;
	}
}

/* PseudoColor, GrayScale: the pixel is the index of all three RAMDACs */
static void
store_indexed(titan_screen *ts, int t, int n, const xColorItem *defs)
{
	for (int i = 0; i < n; i++) {
		int p = (int)(defs[i].pixel & 0xff);

		if (defs[i].flags & DoRed)
			tb_emit_ramdac_store(&ts->eng.cb, 0, t, p,
					     defs[i].red >> 8);
		if (defs[i].flags & DoGreen)
			tb_emit_ramdac_store(&ts->eng.cb, 1, t, p,
					     defs[i].green >> 8);
		if (defs[i].flags & DoBlue)
			tb_emit_ramdac_store(&ts->eng.cb, 2, t, p,
					     defs[i].blue >> 8);
	}
	ts->cmap_serial++;
	titan_engine_flush(ts);
}

static void
titan_store_colors(ColormapPtr map, int n, xColorItem *defs)
{
	titan_screen *ts = titan_screen_get(map->pScreen);
	VisualPtr v = map->pVisual;
	int t = table_of(ts, map);

	if (t < 0 || !(map->class & DynamicClass))
		return; /* static maps and TrueColor ramps never change */
	if (map->class != DirectColor) {
		store_indexed(ts, t, n, defs);
		return;
	}
	for (int i = 0; i < n; i++) {
		Pixel p = defs[i].pixel;

		if (defs[i].flags & DoRed)
			tb_emit_ramdac_store(&ts->eng.cb, 0, t,
					     (p & v->redMask) >> v->offsetRed,
					     defs[i].red >> 8);
		if (defs[i].flags & DoGreen)
			tb_emit_ramdac_store(&ts->eng.cb, 1, t,
					     (p & v->greenMask) >>
					     v->offsetGreen,
					     defs[i].green >> 8);
		if (defs[i].flags & DoBlue)
			tb_emit_ramdac_store(&ts->eng.cb, 2, t,
					     (p & v->blueMask) >> v->offsetBlue,
					     defs[i].blue >> 8);
	}
	ts->cmap_serial++;
	titan_engine_flush(ts);
}

static void
forget_window(titan_screen *ts, WindowPtr win)
{
	for (int wid = 0; wid < TB_NUM_WIDS; wid++)
		if (ts->wid_window[wid] == win)
			ts->wid_window[wid] = NULL;
}

/* xo_engine.wid_changed: xlib_ops gave win the Id wid, or took it (-1). */
void
titan_cmap_wid_changed(ScreenPtr screen, WindowPtr win, int wid)
{
	titan_screen *ts = titan_screen_get(screen);

	forget_window(ts, win);
	if (wid < 0 || wid >= TB_NUM_WIDS)
		return;
	ts->wid_window[wid] = win;
	titan_video_wid_given(ts, wid);
	load_wid_attr(ts, screen, wid, win);
}

static Bool
titan_change_window_attributes(WindowPtr win, unsigned long mask)
{
	ScreenPtr screen = win->drawable.pScreen;
	titan_screen *ts = titan_screen_get(screen);
	Bool ok;

	screen->ChangeWindowAttributes = ts->change_window_attributes;
	ok = (*screen->ChangeWindowAttributes)(win, mask);
	ts->change_window_attributes = screen->ChangeWindowAttributes;
	screen->ChangeWindowAttributes = titan_change_window_attributes;

	if (mask & CWColormap)
		for (int wid = 0; wid < TB_NUM_WIDS; wid++)
			if (ts->wid_window[wid] == win)
				load_wid_attr(ts, screen, wid, win);
	return ok;
}

static Bool
titan_destroy_window(WindowPtr win)
{
	ScreenPtr screen = win->drawable.pScreen;
	titan_screen *ts = titan_screen_get(screen);
	Bool ok;

	/* a window that dies holding an Id must not leave a stale pointer */
	forget_window(ts, win);
	screen->DestroyWindow = ts->destroy_window;
	ok = (*screen->DestroyWindow)(win);
	ts->destroy_window = screen->DestroyWindow;
	screen->DestroyWindow = titan_destroy_window;
	return ok;
}

Bool
titan_cmap_screen_init(ScreenPtr screen)
{
	titan_screen *ts = titan_screen_get(screen);

	screen->minInstalledCmaps = 1;
	screen->maxInstalledCmaps = TB_NUM_CMAPS;
	screen->InstallColormap = titan_install_colormap;
	screen->UninstallColormap = titan_uninstall_colormap;
	screen->ListInstalledColormaps = titan_list_installed_colormaps;
	screen->StoreColors = titan_store_colors;

	ts->change_window_attributes = screen->ChangeWindowAttributes;
	screen->ChangeWindowAttributes = titan_change_window_attributes;
	ts->destroy_window = screen->DestroyWindow;
	screen->DestroyWindow = titan_destroy_window;

	/* power-on state: every table an identity ramp, every Id on table 0 */
	for (int t = 0; t < TB_NUM_CMAPS; t++)
		load_identity(ts, t);
	for (int wid = 0; wid < TB_NUM_WIDS; wid++)
		tb_emit_wid_attr(&ts->eng.cb, wid, 0, TB_PIXFMT_RGB24, 0, 0);
	memset(ts->wid_sel, 0, sizeof(ts->wid_sel));
	ts->cmap_serial++;
	return TRUE;
}

/* CloseScreen: this layer's window hooks come off (when nothing wrapped
 * them since), and no table or Id keeps a map or window of the old
 * generation. */
void
titan_cmap_screen_fini(ScreenPtr screen)
{
	titan_screen *ts = titan_screen_get(screen);

	if (screen->ChangeWindowAttributes == titan_change_window_attributes)
		screen->ChangeWindowAttributes = ts->change_window_attributes;
	if (screen->DestroyWindow == titan_destroy_window)
		screen->DestroyWindow = ts->destroy_window;
	memset(ts->table_map, 0, sizeof(ts->table_map));
	memset(ts->wid_window, 0, sizeof(ts->wid_window));
	memset(ts->wid_sel_window, 0, sizeof(ts->wid_sel_window));
}

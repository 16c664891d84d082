/*
 * xlib_ops: X drawing semantics turned into engine packets. The interface
 * between the DDX (ddx/) and this layer. It depends on the X server's
 * headers and on hwemu's packet builders, never on ddx/ internals.
 */
#ifndef XO_H
#define XO_H

#include "titan/board.h"
#include "titan/cmdbuf.h"

#include "scrnintstr.h"

/* One per screen: the board, the pending command buffer and where the
 * screen lives in pixel memory. Created by the DDX. */
typedef struct xo_engine {
	tb_board *board;
	tb_cmdbuf cb;
	int rgba_quad;      /* pinned logical quadrant holding the screen */
	uint32_t fence_seq; /* last fence emitted */
	uint64_t submit_errors;
	/* Set by the DDX: told when a window gets or loses (wid = -1) a window
	 * Id, so the RAMDAC table select can follow its colormap. May be NULL. */
	void (*wid_changed)(ScreenPtr screen, WindowPtr win, int wid);
	/* xlib_ops' own state, set up by xo_screen_init: the board registers
	 * as last loaded through cb (forgotten at each xo_flush, since other
	 * submitters may change them), and the fallback nesting depth. */
	uint32_t xo_regs[TB_REG_COUNT];
	uint32_t xo_regs_valid; /* bit per enum tb_reg */
	int xo_access_depth;
	struct xo_wids *xo_wids; /* window-Id state (xo_wid.c) */
	/* the pattern arrays as a cache (xo_pattern.c), and how many times
	 * xlib_ops loaded one: other users of the board's table directory
	 * (TITAN-3D contexts) reload theirs when this has changed */
	struct xo_patterns *xo_patterns;
	uint64_t xo_pattern_loads;
} xo_engine;

/* Called by the DDX right after fbScreenInit and fbPictureInit (and before
 * miDCInitialize / damage; the RENDER hooks are wrapped only when
 * fbPictureInit ran first): installs the GC, window and fallback hooks that route every core
 * drawing request on a window through the engine. */
Bool xo_screen_init(ScreenPtr screen, xo_engine *eng);
xo_engine *xo_screen_engine(ScreenPtr screen);

/* Submits pending packets (called from the block handler, before the video
 * refresh and before any read of pixel memory). Errors are logged with the
 * board's message and counted; they never abort the server. */
void xo_flush(xo_engine *eng);

/* Brackets a host access to window pixels (a fallback): flushes, waits and
 * counts it in the board's statistics. */
void xo_prepare_access(xo_engine *eng);
void xo_finish_access(xo_engine *eng);

/* Window Ids (§4.4): the 4-bit tag of a window, or -1 when it has none.
 * The colormap code asks this to point a window's RAMDAC table select. */
int xo_window_id(WindowPtr win);
/* An Id for drawing into win from outside the GC path (TITAN-3D): win's
 * own, a free one, or one taken from a window that needs it less (as core
 * drawing takes them on demand); its tag writes are queued in eng->cb, so
 * flush before submitting. -1 when win cannot get one: then clip box by
 * box to its clipList. */
int xo_wid_acquire(WindowPtr win);

/* Forgets the registers xlib_ops last loaded: another submitter ran
 * packets on the board since xlib_ops' last flush. */
void xo_invalidate_regs(xo_engine *eng);

/* X requests that drew, by type and by the path they took (xo_reqstats.c;
 * TITAN-3D GetRequestStatistics): on the board by its own packets, by mi
 * decomposition into drawing that ran on the board, by host fallback on
 * window pixels, or by fb on pixmaps in system memory. */
enum xo_path {
	XO_PATH_BOARD, XO_PATH_MI, XO_PATH_FALLBACK, XO_PATH_PIXMAP,
	XO_PATH_COUNT
};
typedef struct xo_reqstat {
	uint8_t major;  /* 0: drawing outside any request */
	uint16_t minor; /* extension requests */
	char name[48];
	uint64_t count[XO_PATH_COUNT];
} xo_reqstat;
typedef struct xo_reqreason {
	uint8_t major;
	uint16_t minor;
	const char *why;
	uint64_t count; /* requests that fell back for it */
} xo_reqreason;
#define XO_REQSTAT_MAX_ROWS 192
#define XO_REQSTAT_MAX_REASONS 32
/* The rows with a count, core requests by major opcode first. */
int xo_reqstats_rows(ScreenPtr screen, xo_reqstat *out, int max);
int xo_reqstats_reasons(ScreenPtr screen, xo_reqreason *out, int max);
void xo_reqstats_reset(ScreenPtr screen);

#endif

/*
 * Xtitan's DDX: the state its files share. One titan_screen per X screen,
 * each holding one emulated rendering board (the paper allows two boards per
 * system, §3); the board, its quadrants and the monitor output outlive
 * server resets, so statistics cover the whole run, as Xvfb's framebuffer
 * outlives its resets.
 */
#ifndef TITAN_DDX_H
#define TITAN_DDX_H

#include <stdbool.h>
#include <stdint.h>

#include "scrnintstr.h"
#include "colormapst.h"
#include "resource.h"

#include "titan/board.h"
#include "xo.h"

#define TITAN_MAX_SCREENS 2 /* boards per system (§3) */
#define TITAN_DEFAULT_WIDTH 1280
#define TITAN_DEFAULT_HEIGHT 1024
#define TITAN_DEPTH 24

/* Where -fbdir / -shmem put the monitor image (Xvfb's conventions). */
enum titan_monitor_kind { TITAN_MONITOR_NONE, TITAN_MONITOR_FILE,
			  TITAN_MONITOR_SHM };

typedef struct titan_monitor {
	enum titan_monitor_kind kind;
	char path[4096];
	int fd, shmid;
	void *base;       /* XWD header, window name, colormap, pixels */
	size_t size;
	uint32_t *pixels; /* width x height 0x00RRGGBB, stride = width */
} titan_monitor;

/* Command-line settings (titan_args.c), read by the other files. */
typedef struct titan_screen_args {
	int width, height, depth;
	Pixel black_pixel, white_pixel;
	unsigned line_bias;
} titan_screen_args;

/* What the monitor output shows in the stereo mode (-stereo-view); the
 * values are TITAN-STEREO's (proto/titanstereoproto.h). */
enum titan_stereo_view { TITAN_VIEW_LEFT = 0, TITAN_VIEW_RIGHT = 1,
			 TITAN_VIEW_BOTH = 2 };

typedef struct titan_args {
	int num_screens; /* 0: none given, one default screen */
	titan_screen_args screen[TITAN_MAX_SCREENS];
	enum tb_vram vram;
	double refresh_hz;
	enum tb_path path;
	bool path_given;
	enum titan_monitor_kind monitor;
	const char *fbdir;
	bool render;
	bool pixmap_depths[33];
	bool stereo;          /* -stereo: the stereo video mode (1M VRAM) */
	enum titan_stereo_view stereo_view;
} titan_args;

extern titan_args titan_opts;
/* Adds the default screen when the command line named none. */
void titan_args_finish(void);

struct _Picture;
struct _DbeSwapInfoRec;

typedef struct titan_screen {
	int index;
	titan_screen_args args;
	tb_board *board;
	int rgba_quad, z_quad;
	xo_engine eng;
	uint64_t t0_ns;         /* host time the video clock counts from */
	OsTimerPtr refresh_timer;
	titan_monitor monitor;
	uint64_t monitor_packets; /* board packet count at the last scanout */
	uint64_t monitor_cmap_serial;
	uint32_t *scan;         /* monitor image for GetMonitorImage */
	/* colormaps: the RAMDACs' five tables (§3) */
	ColormapPtr table_map[TB_NUM_CMAPS];
	uint64_t table_stamp[TB_NUM_CMAPS];
	uint64_t install_clock, cmap_serial;
	WindowPtr wid_window[TB_NUM_WIDS];
	/* each Id's table select as last loaded, and for which window */
	int wid_sel[TB_NUM_WIDS];
	WindowPtr wid_sel_window[TB_NUM_WIDS];
	/* wrapped screen procedures */
	CloseScreenProcPtr close_screen;
	ScreenBlockHandlerProcPtr block_handler;
	ChangeWindowAttributesProcPtr change_window_attributes;
	DestroyWindowProcPtr destroy_window;
	CreateWindowProcPtr create_window;
	SetWindowPixmapProcPtr set_window_pixmap;
	/* DBE (titan_dbe.c): the wrapped SwapBuffers, windows swapped */
	int (*dbe_swap)(ClientPtr client, int *nwin, struct _DbeSwapInfoRec *);
	bool dbe_hooked;
	uint64_t dbe_swaps_copy;
	/* the display buffers (§3.2) each Id's attribute entry selects, as
	 * the DBE flip (titan_dbe.c) and stereo (titan_stereo.c) set them
	 * for the window holding the Id: the left (mono) buffer, and whether
	 * the right eye reads buffer 1 */
	uint8_t wid_display[TB_NUM_WIDS];
	bool wid_right_on[TB_NUM_WIDS];
	WindowPtr wid_display_window[TB_NUM_WIDS];
	/* display buffers 1..3 as logical quadrants (1M VRAM), made once */
	int display_quad[TB_NUM_DISPLAY_BUFFERS];
	bool display_quad_made[TB_NUM_DISPLAY_BUFFERS];
	bool display_quad_failed[TB_NUM_DISPLAY_BUFFERS];
	uint64_t dbe_swaps_select;
} titan_screen;

titan_screen *titan_screen_get(ScreenPtr screen);
titan_screen *titan_screen_by_index(int index);

/* titan_screen.c */
Bool titan_screen_init(ScreenPtr screen, int argc, char **argv);
void titan_screens_give_up(void);
/* Submits the engine's pending packets. */
void titan_engine_flush(titan_screen *ts);

/* titan_randr.c */
Bool titan_randr_init(ScreenPtr screen);

/* titan_cmap.c */
Bool titan_cmap_screen_init(ScreenPtr screen);
void titan_cmap_screen_fini(ScreenPtr screen);
void titan_cmap_wid_changed(ScreenPtr screen, WindowPtr win, int wid);

/* titan_visuals.c: depth 24 and depth 8 visuals; windows drawn in the
 * rgba quadrant are 32-bit drawables whatever their depth */
Bool titan_visuals_init(void);
int titan_visuals_hide_cc(void);
void titan_visuals_restore_cc(int cc);
void titan_window_bpp_init(ScreenPtr screen);
void titan_window_bpp_fini(ScreenPtr screen);
enum tb_pixel_format titan_window_format(WindowPtr win);
/* RENDER on 8-bit windows in the quadrant: titan_render8.c's hooks */
void titan_render_guard_init(ScreenPtr screen);
void titan_render_guard_fini(ScreenPtr screen);

/* titan_dbe.c: DBE swaps by copy (256K VRAM) or by display-buffer select
 * (1M VRAM), counted; hooked at the first block handler, after
 * DbeExtensionInit */
void titan_dbe_hook(ScreenPtr screen);
void titan_dbe_unhook(ScreenPtr screen);

/* The display-buffer word of Id wid's attribute entry (TB_VIDEO_WID_ATTR)
 * for win: the DBE flip buffer and stereo right eye win set (titan_dbe.c,
 * titan_stereo.c), buffer 0 for another window. titan_video_wid_given
 * forgets them when the Id changes hands; titan_cmap_reload_wid reloads
 * Id wid's entry (titan_cmap.c). */
int titan_video_wid_buffer(titan_screen *ts, int wid, WindowPtr win);
void titan_video_wid_given(titan_screen *ts, int wid);
void titan_cmap_reload_wid(ScreenPtr screen, int wid);
/* Display buffer 'buffer' (1..3) as a logical quadrant, made on first
 * use; -1 (the reason logged once) on a 256K board or when it cannot be
 * had. */
int titan_video_display_quad(titan_screen *ts, int buffer);

/* titan_stereo.c: the stereo video mode's right-eye buffers */
Bool titan_stereo_screen_init(ScreenPtr screen);
void titan_stereo_screen_fini(ScreenPtr screen);
bool titan_stereo_window(titan_screen *ts, WindowPtr win);
/* Before a refresh: the right eyes that changed go to display buffer 1. */
void titan_stereo_refresh(titan_screen *ts);
/* CreateEyeBuffer: an X error code or Success. */
int titan_stereo_create(ClientPtr client, WindowPtr win, XID id);
int titan_stereo_eye_delete(void *value, XID id);
extern RESTYPE titan_stereo_eye_type;
/* titan_stereo_ext.c: TITAN-STEREO on the extension list */
void titan_stereo_extension_init(void);

/* titan_video.c */
/* The monitor image's width: the screen's, twice it for both eyes side
 * by side (-stereo -stereo-view both). */
int titan_monitor_width(const titan_screen *ts);
void titan_video_start(titan_screen *ts);
void titan_video_stop(titan_screen *ts);
/* Flushes, advances the video clock and scans the monitor image into
 * ts->scan; returns it (width x height, stride width) or NULL. */
const uint32_t *titan_video_snapshot(titan_screen *ts);
uint64_t titan_host_ns(void);

/* titan_monitor.c: the XWD file or shm segment (-fbdir / -shmem) */
bool titan_monitor_open(titan_monitor *m, enum titan_monitor_kind kind,
			const char *fbdir, int screen, int width, int height);
void titan_monitor_close(titan_monitor *m);

/* ext3d/titan3d.c */
void titan3d_extension_init(void);

#endif

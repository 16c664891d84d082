/*
 * The Stardent 3000 rendering engine (SIGGRAPH'90) as a library: the public
 * API of hwemu. It knows nothing of X. A board is created from a
 * configuration, is fed command buffers of packets (titan/isa.h) with their
 * data buffers, and reports its statistics and its monitor image.
 *
 * Several boards may live in one process (the paper allows two per system);
 * there is no hidden global state.
 */
#ifndef TITAN_BOARD_H
#define TITAN_BOARD_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "titan/isa.h"

typedef struct tb_board tb_board;

enum tb_vram {
	TB_VRAM_256K = 0, /* 4 draw + 1 display quadrant: 180 bits/pixel */
	TB_VRAM_1M = 1    /* 4 draw + 4 display quadrants: 288 bits/pixel */
};

enum tb_path {
	TB_PATH_FAST = 0,      /* renders rows and spans */
	TB_PATH_REFERENCE = 1  /* visits each IPE's own pixels */
};

typedef struct tb_config {
	enum tb_vram vram;
	int width, height;  /* display resolution, at most 1280x1024 */
	double refresh_hz;  /* video timing generator, e.g. 60.0 */
	enum tb_path path;
} tb_config;

/* Fills cfg with 256K VRAM, 1280x1024, 60 Hz, fast path. The environment
 * variable TITAN_PATH=reference switches a board to the reference path. */
void tb_config_defaults(tb_config *cfg);

/* NULL on failure, with the reason in err (e.g. "display 1600x1200 exceeds
 * the board's 1280x1024 quadrant"). */
tb_board *tb_board_create(const tb_config *cfg, char *err, size_t errlen);
void tb_board_destroy(tb_board *board); /* accepts NULL */
const tb_config *tb_board_config(const tb_board *board);

/* ---- quadrant allocation (§3.2) ---- */

enum tb_quad_use {
	TB_QUAD_RGBA = 0, TB_QUAD_Z, TB_QUAD_BUILDUP, TB_QUAD_TABLE,
	TB_QUAD_TEXTURE, TB_QUAD_PIXMAP, TB_QUAD_USE_COUNT
};

/* Allocates a logical quadrant; returns its id (>= 0) or -1 with err set.
 * A TB_QUAD_Z quadrant is placed horizontally aligned with the rgba
 * quadrant named by 'partner' (ignored for other uses, pass -1).
 * More logical quadrants than physical ones may be allocated: the
 * excess are paged to system memory and paged in when a packet uses
 * them; tb_stats counts each page-in and page-out. */
int tb_quadrant_alloc(tb_board *board, enum tb_quad_use use, int partner,
		      char *err, size_t errlen);
void tb_quadrant_free(tb_board *board, int quad);
/* A pinned quadrant stays resident (never paged out), so the pointers
 * tb_quadrant_data/tb_quadrant_tags return for it stay valid until it is
 * unpinned or freed. The DDX pins the screen's rgba quadrant and hands its
 * data plane to fb as the screen pixmap. Fails if every physical quadrant
 * is already pinned. */
bool tb_quadrant_pin(tb_board *board, int quad, bool pin);
int tb_quadrant_count_physical(const tb_board *board);
/* A logical quadrant (use TB_QUAD_PIXMAP) fixed in display buffer 'buffer'
 * (1..3, 1M VRAM only, §3.2): pinned there, so that packets draw into the
 * display quadrant the window-Id attribute table can select for scanout
 * (the DDX's DBE flip buffer). Its previous occupant
 * is paged to system memory. -1 with err when the buffer does not exist,
 * is already fixed, or its occupant cannot be paged out. Freed by
 * tb_quadrant_free, which gives the slot back to paging. */
int tb_quadrant_alloc_display(tb_board *board, int buffer, char *err,
			      size_t errlen);

/* ---- command submission (§3, §3.1) ---- */

enum tb_error {
	TB_OK = 0,
	TB_ERR_OPCODE,       /* unknown or unassigned opcode */
	TB_ERR_LENGTH,       /* length field wrong for the opcode, or past end */
	TB_ERR_COORD,        /* coordinates outside the quadrant */
	TB_ERR_DATA_REF,     /* data reference outside the data buffer */
	TB_ERR_REGISTER,     /* unknown register or value out of range */
	TB_ERR_QUADRANT,     /* quadrant not allocated */
	TB_ERR_PARAM,        /* other parameter out of range */
	TB_ERR_TABLE,        /* ISA 2: table not loaded, index out of range */
	TB_ERR_COUNT
};

typedef struct tb_status {
	enum tb_error error;
	uint32_t packet_index;  /* failing packet's index in the buffer (on
				 * success: the packets run; message empty) */
	uint32_t offset;        /* its offset in words */
	uint32_t opcode;
	char message[192];      /* "packet 17 (TRIANGLE) at offset 0x3c: ..." */
} tb_status;

/* Runs the packets of cmd (ncmd words) against data (ndata bytes; DMA
 * reads write into it). Stops at the first malformed packet: packets
 * before it have taken effect, none after it runs, and the board stays
 * usable. Returns true when every packet ran. Runs after every buffer
 * queued before it (tb_cmdbuf_queue, titan/cmdbuf.h) and completes before
 * return. */
bool tb_submit(tb_board *board, const uint32_t *cmd, size_t ncmd,
	       void *data, size_t ndata, tb_status *status);

/* The last sequence number a TB_OP_FENCE packet passed (after the queued
 * buffers have run). */
uint32_t tb_fence_value(const tb_board *board);
/* Blocks until every submitted and queued packet has run. */
void tb_wait(tb_board *board);
/* Queued buffers that stopped at a malformed packet since the last call
 * (their packets before it ran), with the first one's status in *first
 * (may be NULL). Does not wait. */
unsigned tb_queue_errors(tb_board *board, tb_status *first);
/* Buffers queued since creation, how many of them ran at once on the
 * host's thread (small ones while the board was idle, or all with
 * TITAN_ENGINE_THREAD=0), and how often the host had to wait for the
 * board to take one (both buffers in use). Waits for the queue. Each
 * pointer may be NULL. */
void tb_queue_stats(tb_board *board, uint64_t *queued, uint64_t *inline_runs,
		    uint64_t *host_waits);

const char *tb_opcode_name(uint32_t opcode);
const char *tb_error_name(enum tb_error error);

/* ---- direct access by the host (fallbacks) ---- */

/* Waits for the engine, counts a fallback, and returns the data plane of a
 * logical quadrant (1280x1024 uint32_t, stride TB_QUAD_W) paging it in. */
uint32_t *tb_prepare_access(tb_board *board, int quad);
void tb_finish_access(tb_board *board, int quad);
/* Read-only views that do not count as fallbacks (tests, snapshots). */
const uint32_t *tb_quadrant_data(tb_board *board, int quad);
const uint8_t *tb_quadrant_tags(tb_board *board, int quad);

/* ---- video (§3, §3.3) ---- */

/* Advances the video timing generator to host time now_ns. Each elapsed
 * refresh period raises a refresh event, serviced at the next PCE boundary
 * (immediately when the board is idle); when auto post-copy is enabled the
 * event copies the rgba quadrant to the display buffer. Returns the number
 * of refresh events raised. */
unsigned tb_video_advance(tb_board *board, uint64_t now_ns);
void tb_video_set_auto_post(tb_board *board, int src_quad, bool enable);
/* The monitor image: display quadrant 0 scanned through the three RAMDACs,
 * width x height 24-bit RGB, packed as 0x00RRGGBB words into out (stride in
 * words). */
void tb_video_scanout(tb_board *board, uint32_t *out, size_t stride);
uint64_t tb_video_frame_count(const tb_board *board);
/* The timing generator's stereo mode (§3: "various video and stereo
 * display modes"): two fields per frame, left and right eye. The left eye
 * reads each pixel from the display buffer its Id's attribute entry
 * selects (as tb_video_scanout), the right eye from the entry's right-eye
 * buffer (WID_ATTR with TB_WID_STEREO; without it, the same buffer). Out
 * of stereo mode both eyes are the left image. */
enum tb_eye { TB_EYE_LEFT = 0, TB_EYE_RIGHT = 1 };
void tb_video_set_stereo(tb_board *board, bool on);
void tb_video_scanout_eye(tb_board *board, enum tb_eye eye, uint32_t *out,
			  size_t stride);

/* ---- statistics ---- */

enum tb_pce {
	/* the six-stage control pipeline (§3.3, Figure 7), one entry per PCE */
	TB_PCE_ADJUST_ID = 0,      /* adjustment: Id alignment to bbox corner */
	TB_PCE_SCAN_STAIRCASE,     /* scan: lines */
	TB_PCE_SCAN_BIDIRECT,      /* scan: polygons, rectangles */
	TB_PCE_SCAN_LINE,          /* scan: copies, bitmaps, DMA */
	TB_PCE_ATTR_SCAN,          /* attribute scan: pattern/bitmap index */
	TB_PCE_DRAW_FLAT,          /* draw_compute: flat colour */
	TB_PCE_DRAW_SHADED,        /* draw_compute: r, g, b interpolation */
	TB_PCE_DRAW_COPY,          /* draw_compute: source pixel read */
	TB_PCE_DRAW_DMA,           /* draw_compute: pixel from the IOP */
	TB_PCE_COMPOSITE,          /* compositing */
	TB_PCE_PATTERN_STIPPLE,    /* patterning: stipple / bitmap */
	TB_PCE_MEMOP_WRITE,        /* memory_op: write */
	TB_PCE_MEMOP_RMW,          /* memory_op: read-modify-write (rop) */
	TB_PCE_MEMOP_ZTEST,        /* memory_op: visibility test */
	TB_PCE_MEMOP_READ,         /* memory_op: read back to the IOP */
	TB_PCE_MEMOP_FLASH,        /* memory_op: flash (block) write for clear */
	TB_PCE_VIDEO_REFRESH,      /* video refresh service */
	TB_PCE_REGISTER,           /* register load */
	/* ISA version 2 */
	TB_PCE_TABLE_GEN,          /* draw_compute: x^2 + y^2 by the MAC */
	TB_PCE_PATTERN_TILE,       /* patterning: tile / pattern array word */
	TB_PCE_DRAW_PSEUDO,        /* draw_compute: 12-bit pseudo colour */
	TB_PCE_DRAW_TEXTURE,       /* draw_compute: perspective texel */
	TB_PCE_DRAW_LOOKUP2D,      /* draw_compute: 2D lookup table */
	TB_PCE_DRAW_DEPTHCUE,      /* draw_compute: depth-cue table scaling */
	TB_PCE_DRAW_AALINE,        /* draw_compute: AA filter + endpoints */
	TB_PCE_DRAW_SPHERE,        /* draw_compute: x^2+y^2, sqrt, shading */
	TB_PCE_COMPUTE_MAC,        /* draw_compute: 16-bit MAC accumulate */
	TB_PCE_COMPUTE_PASS,       /* draw_compute: depth count, CSG flags */
	TB_PCE_ATTR_TABLE,         /* attribute scan: a table word per pixel */
	TB_PCE_COUNT
};

typedef struct tb_stats {
	uint64_t packets;
	uint64_t errors;
	uint64_t instructions[TB_OP_COUNT];
	uint64_t pce_runs[TB_PCE_COUNT];
	uint64_t ipe_pixels[TB_NUM_IPES];  /* pixels written, IPE (i,j) at j*5+i */
	uint64_t ipe_cycles[TB_NUM_IPES];
	uint64_t iop_cycles[TB_NUM_IOPS];
	uint64_t dma_bytes_in;   /* system memory -> pixel memory */
	uint64_t dma_bytes_out;  /* pixel memory -> system memory */
	uint64_t page_ins, page_outs;
	uint64_t refresh_events;
	/* pixels the post-rendering copy moved draw -> display (§5), as the
	 * board copies them: a full frame per refresh event with auto post */
	uint64_t post_copy_pixels;
	uint64_t fallbacks;      /* tb_prepare_access calls */
	/* ISA version 2: the cycle model (docs/cycle-model.md) */
	uint64_t cmd_words;      /* command words read over the S_bus */
	uint64_t model_ps;       /* the board's time for the work, in ps */
	/* the eight pattern arrays (§4.4) as the host's cache of tiles,
	 * stipples and line styles: TABLE_LOADs of a pattern array, those
	 * that replaced a loaded one, and uses (PATTERN packets, styled
	 * lines) of an array already used since its load */
	uint64_t pattern_loads, pattern_evictions, pattern_hits;
} tb_stats;

void tb_stats_get(const tb_board *board, tb_stats *out);
void tb_stats_reset(tb_board *board);
const char *tb_pce_name(enum tb_pce pce);
/* Cycle clock of the IPEs, for turning cycles into rates. */
#define TB_IPE_CLOCK_HZ 40000000.0
/* The buses of §3: the S_bus (system memory <-> IOPs) and the four pixel
 * buses (IOP j -> IPE row j), 256 MBytes/s together. */
#define TB_SBUS_BYTES_PER_S 128000000.0
#define TB_PIXBUS_BYTES_PER_S 64000000.0
/* The cycle model's time for the work counted in s, in seconds: per
 * packet the largest of the IPEs' execution, the pixel buses' broadcast
 * and data words and the S_bus's bytes (the two-deep instruction queue
 * overlaps them), summed over packets (docs/cycle-model.md). */
double tb_stats_model_seconds(const tb_stats *s);

#endif

/*
 * The TITAN-3D extension's wire protocol, shared by the server (ddx/ext3d)
 * and its clients (tools/titanstat, tools/titanshot, libtitan3d). Version
 * 1.0: the board's statistics and monitor image (§3), and 3D contexts on
 * windows that submit command buffers of engine packets (titan/isa.h), in
 * the request or through a shared-memory command/data buffer pair (§3:
 * "command and data buffers in system memory"); docs/titan3d-protocol.md
 * is the prose reference.
 *
 * Layouts follow the X protocol's conventions: every request starts with
 * the extension's major opcode and a minor opcode, lengths count 4-byte
 * units, replies are 32 bytes plus length units of data, and clients of
 * either byte order are served.
 */
#ifndef TITAN3DPROTO_H
#define TITAN3DPROTO_H

#include <X11/Xmd.h>

#define TITAN3D_NAME "TITAN-3D"
#define TITAN3D_MAJOR_VERSION 1
#define TITAN3D_MINOR_VERSION 1 /* 1.1: PseudoColorWindow */

#define X_Titan3DQueryVersion 0
#define X_Titan3DGetStatistics 1
#define X_Titan3DResetStatistics 2
#define X_Titan3DGetMonitorImage 3
#define X_Titan3DCreateContext 4
#define X_Titan3DDestroyContext 5
#define X_Titan3DSubmit 6
#define X_Titan3DSubmitShm 7
#define X_Titan3DQueryFence 8
#define X_Titan3DReadPixels 9
#define X_Titan3DGetContextStatistics 10
#define X_Titan3DPseudoColorWindow 11 /* version 1.1 */
#define X_Titan3DGetRequestStatistics 12 /* version 1.1 */
#define TITAN3D_NUM_REQUESTS 13

/* Errors, added to the extension's first error. BadContext: the context
 * XID names no context of this extension. BadPacket: a packet of a
 * submitted command buffer was refused; the error's value is the packet's
 * byte offset in the command buffer, and GetContextStatistics gives the
 * message. Packets before it have taken effect, none after it ran. */
#define Titan3DBadContext 0
#define Titan3DBadPacket 1
#define TITAN3D_NUM_ERRORS 2

/* GetMonitorImage returns at most this many rows per request. */
#define TITAN3D_MAX_IMAGE_ROWS 64

typedef struct {
	CARD8 reqType;      /* extension major opcode */
	CARD8 titanReqType; /* X_Titan3DQueryVersion */
	CARD16 length;      /* 2 */
	CARD16 majorVersion;
	CARD16 minorVersion;
} xTitan3DQueryVersionReq;
#define sz_xTitan3DQueryVersionReq 8

typedef struct {
	BYTE type; /* X_Reply */
	CARD8 pad0;
	CARD16 sequenceNumber;
	CARD32 length; /* 0 */
	CARD16 majorVersion;
	CARD16 minorVersion;
	CARD32 pad1, pad2, pad3, pad4, pad5;
} xTitan3DQueryVersionReply;
#define sz_xTitan3DQueryVersionReply 32

/* GetStatistics and ResetStatistics name a screen (one board each). */
typedef struct {
	CARD8 reqType;
	CARD8 titanReqType; /* X_Titan3DGetStatistics / ResetStatistics */
	CARD16 length;      /* 2 */
	CARD16 screen;
	CARD16 pad;
} xTitan3DGetStatisticsReq;
#define sz_xTitan3DGetStatisticsReq 8

typedef xTitan3DGetStatisticsReq xTitan3DResetStatisticsReq;
#define sz_xTitan3DResetStatisticsReq 8

/* The reply's data: 64-bit counters, each as two CARD32 (high word first),
 * in this order: numScalars scalars (enum titan3d_stat), numOpcodes
 * instruction counts (by opcode), numPces PCE run counts (enum tb_pce),
 * numIpes pixel counts, numIpes cycle counts (IPE (i,j) at j*ipeCols+i),
 * numIops IOP cycle counts. length = 2 * (sum of the counts). */
typedef struct {
	BYTE type; /* X_Reply */
	CARD8 pad0;
	CARD16 sequenceNumber;
	CARD32 length;
	CARD16 numScalars;
	CARD16 numOpcodes;
	CARD16 numPces;
	CARD16 numIpes;
	CARD16 numIops;
	CARD8 ipeCols;
	CARD8 ipeRows;
	CARD32 pad1, pad2, pad3;
} xTitan3DGetStatisticsReply;
#define sz_xTitan3DGetStatisticsReply 32

enum titan3d_stat {
	TITAN3D_STAT_PACKETS = 0,
	TITAN3D_STAT_ERRORS,          /* malformed packets the board refused */
	TITAN3D_STAT_DMA_BYTES_IN,    /* system memory -> pixel memory */
	TITAN3D_STAT_DMA_BYTES_OUT,   /* pixel memory -> system memory */
	TITAN3D_STAT_PAGE_INS,        /* quadrant paging (§6) */
	TITAN3D_STAT_PAGE_OUTS,
	TITAN3D_STAT_REFRESH_EVENTS,
	TITAN3D_STAT_FALLBACKS,       /* host accesses to window pixels */
	TITAN3D_STAT_SUBMIT_ERRORS,   /* command buffers the DDX saw fail */
	TITAN3D_STAT_FRAMES,          /* video frames scanned */
	TITAN3D_STAT_DBE_SWAPS_COPY,  /* DBE windows swapped by copy */
	TITAN3D_STAT_POST_COPY_PIXELS, /* draw -> display post copy (§5) */
	TITAN3D_STAT_DBE_SWAPS_SELECT, /* DBE windows swapped by display-
					* buffer select (1M VRAM, §3.2) */
	TITAN3D_STAT_PATTERN_LOADS,   /* pattern arrays loaded (§4.4) */
	TITAN3D_STAT_PATTERN_EVICTIONS, /* of them over a loaded array */
	TITAN3D_STAT_PATTERN_HITS,    /* uses of an array already used */
	TITAN3D_STAT_COUNT
};

typedef struct {
	CARD8 reqType;
	CARD8 titanReqType; /* X_Titan3DGetMonitorImage */
	CARD16 length;      /* 3 */
	CARD16 screen;
	CARD16 firstRow;
	CARD16 numRows;     /* 1..TITAN3D_MAX_IMAGE_ROWS */
	CARD16 pad;
} xTitan3DGetMonitorImageReq;
#define sz_xTitan3DGetMonitorImageReq 12

/* Followed by numRows * width CARD32 pixels 0x00RRGGBB, row by row. */
typedef struct {
	BYTE type; /* X_Reply */
	CARD8 pad0;
	CARD16 sequenceNumber;
	CARD32 length; /* numRows * width */
	CARD16 width;
	CARD16 height;
	CARD16 firstRow;
	CARD16 numRows;
	CARD32 pad1, pad2, pad3, pad4;
} xTitan3DGetMonitorImageReply;
#define sz_xTitan3DGetMonitorImageReply 32

/* ---- 3D contexts (version 1.0) ---- */

/* Buffers a context owns beside its window's pixels (§3.2): each is a
 * quadrant of the board, allocated at CreateContext and paged to system
 * memory when the board runs out (§6). In packets, the quadrant registers
 * (DST_QUAD, SRC_QUAD, Z_QUAD, BUILDUP_QUAD, BUILDUP2_QUAD) and
 * TABLE_LOAD's quad word
 * take these buffer numbers, never the board's quadrant numbers. The
 * board's table directory is shared: the server reloads a context's
 * tables when another context loaded tables since its last submission. */
enum titan3d_buffer {
	TITAN3D_BUFFER_WINDOW = 0,  /* the window's pixels (the rgba quadrant) */
	TITAN3D_BUFFER_Z = 1,       /* depth: the screen's, written through
				     * the window's clip (Z_QUAD only) */
	TITAN3D_BUFFER_BUILDUP = 2, /* image buildup (§4.7-§4.10) */
	TITAN3D_BUFFER_TABLE = 3,   /* tables (§4.1-§4.3): TABLE_LOAD's quad */
	TITAN3D_BUFFER_TEXTURE = 4, /* texture tables (§4.6) */
	TITAN3D_BUFFER_BUILDUP2 = 5, /* the MAC's second 16-bit pair (§4.8) */
	TITAN3D_BUFFER_TABLE2 = 6,  /* a second table quadrant: the x^2+y^2
				     * table fills one (§4.3) */
	TITAN3D_BUFFER_COUNT = 7
};
#define TITAN3D_BUFFER_BIT(b) (1u << (b))

typedef struct {
	CARD8 reqType;
	CARD8 titanReqType; /* X_Titan3DCreateContext */
	CARD16 length;      /* 4 */
	CARD32 context;     /* new XID from the client's range */
	CARD32 window;      /* an InputOutput window of a Titan screen */
	CARD32 buffers;     /* TITAN3D_BUFFER_BIT(Z) | ...; WINDOW implied */
} xTitan3DCreateContextReq;
#define sz_xTitan3DCreateContextReq 16

typedef struct {
	CARD8 reqType;
	CARD8 titanReqType; /* X_Titan3DDestroyContext */
	CARD16 length;      /* 2 */
	CARD32 context;
} xTitan3DDestroyContextReq;
#define sz_xTitan3DDestroyContextReq 8

/* Followed by numWords CARD32 command words (the client's byte order) and
 * numBytes of data padded to 4 bytes. 32-bit entries of the data buffer
 * that packets read as words (DMA 2D unpacked and 3D formats) are in the
 * client's byte order too. Coordinates are window-relative. Big requests
 * (BIG-REQUESTS) carry large buffers. */
typedef struct {
	CARD8 reqType;
	CARD8 titanReqType; /* X_Titan3DSubmit */
	CARD16 length;      /* 4 + numWords + (numBytes + 3) / 4 */
	CARD32 context;
	CARD32 numWords;
	CARD32 numBytes;
} xTitan3DSubmitReq;
#define sz_xTitan3DSubmitReq 16

/* The command and data buffers lie in an MIT-SHM segment the client
 * attached (ShmAttach). The server copies them before it checks them, runs
 * them, and copies what DMA_READ packets read back into the segment's
 * data buffer before the request completes. */
typedef struct {
	CARD8 reqType;
	CARD8 titanReqType; /* X_Titan3DSubmitShm */
	CARD16 length;      /* 7 */
	CARD32 context;
	CARD32 shmseg;      /* ShmSeg XID */
	CARD32 cmdOffset;   /* bytes, multiple of 4 */
	CARD32 numWords;
	CARD32 dataOffset;  /* bytes */
	CARD32 numBytes;
} xTitan3DSubmitShmReq;
#define sz_xTitan3DSubmitShmReq 28

typedef struct {
	CARD8 reqType;
	CARD8 titanReqType; /* X_Titan3DQueryFence */
	CARD16 length;      /* 2 */
	CARD32 context;
} xTitan3DQueryFenceReq;
#define sz_xTitan3DQueryFenceReq 8

/* lastFence: the sequence number of the context's last FENCE packet that
 * has run (0 before any). */
typedef struct {
	BYTE type;
	CARD8 pad0;
	CARD16 sequenceNumber;
	CARD32 length; /* 0 */
	CARD32 lastFence;
	CARD32 pad1, pad2, pad3, pad4, pad5;
} xTitan3DQueryFenceReply;
#define sz_xTitan3DQueryFenceReply 32

/* A rectangle of one of the context's buffers, window-relative, inside
 * the window; at most TITAN3D_MAX_READ_PIXELS pixels. */
#define TITAN3D_MAX_READ_PIXELS (256 * 1024)
typedef struct {
	CARD8 reqType;
	CARD8 titanReqType; /* X_Titan3DReadPixels */
	CARD16 length;      /* 5 */
	CARD32 context;
	CARD16 buffer;      /* enum titan3d_buffer */
	CARD16 pad;
	INT16 x, y;
	CARD16 width, height;
} xTitan3DReadPixelsReq;
#define sz_xTitan3DReadPixelsReq 20

/* Followed by width * height CARD32 words, row by row: the buffer's 32
 * bits (pixels 0xAARRGGBB, depth as stored). */
typedef struct {
	BYTE type;
	CARD8 pad0;
	CARD16 sequenceNumber;
	CARD32 length; /* width * height */
	CARD16 width, height;
	CARD32 pad1, pad2, pad3, pad4, pad5;
} xTitan3DReadPixelsReply;
#define sz_xTitan3DReadPixelsReply 32

typedef struct {
	CARD8 reqType;
	CARD8 titanReqType; /* X_Titan3DGetContextStatistics */
	CARD16 length;      /* 2 */
	CARD32 context;
} xTitan3DGetContextStatisticsReq;
#define sz_xTitan3DGetContextStatisticsReq 8

/* The reply's data: numCounters 64-bit counters as two CARD32 each (high
 * word first, enum titan3d_ctx_stat order), then messageLength bytes of the
 * last refused packet's message (padded to 4). */
typedef struct {
	BYTE type;
	CARD8 pad0;
	CARD16 sequenceNumber;
	CARD32 length;
	CARD16 numCounters;
	CARD16 messageLength;
	CARD32 lastErrorOffset; /* byte offset of the last refused packet */
	CARD32 buffers;         /* the buffers the context owns */
	CARD32 pad1, pad2, pad3;
} xTitan3DGetContextStatisticsReply;
#define sz_xTitan3DGetContextStatisticsReply 32

/* Version 1.1: the 12-bit pseudo-colour mode (§4.2) of the context's
 * window, selected per window through its window-Id attribute entry: on
 * with table 0..15 (the PSEUDO table slot the window's contexts load), or
 * off. It belongs to the window (every context on it sees it) and is kept
 * while the window lives, across losing and regaining its Id. Polygons in
 * PSEUDO mode with the PSEUDO_WID mode bit use it. */
typedef struct {
	CARD8 reqType;
	CARD8 titanReqType; /* X_Titan3DPseudoColorWindow */
	CARD16 length;      /* 3 */
	CARD32 context;
	CARD8 enable;       /* 0 off, 1 on */
	CARD8 table;        /* 0..15 (0 when off) */
	CARD16 pad;
} xTitan3DPseudoColorWindowReq;
#define sz_xTitan3DPseudoColorWindowReq 12

/* Version 1.1: the X requests that drew on a screen, by type, each counted
 * once by the path its drawing took. A request of its own (not more data
 * in GetStatistics' reply, whose length clients check exactly). */
typedef xTitan3DGetStatisticsReq xTitan3DGetRequestStatisticsReq;
#define sz_xTitan3DGetRequestStatisticsReq 8

enum titan3d_path {
	TITAN3D_PATH_BOARD = 0, /* the board's packets (§3) */
	TITAN3D_PATH_MI,        /* mi decomposition, the pieces on the board */
	TITAN3D_PATH_FALLBACK,  /* host fb/pixman on window pixels */
	TITAN3D_PATH_PIXMAP,    /* fb on pixmaps in system memory */
	TITAN3D_PATH_COUNT
};

/* The reply's data: numRequests xTitan3DRequestCount, each followed by
 * numPaths 64-bit counters (two CARD32, high word first, enum
 * titan3d_path order) and nameLength bytes of the request's name padded
 * to 4; then numReasons xTitan3DFallbackReason, each followed by
 * textLength bytes padded to 4. length counts all of it. */
typedef struct {
	BYTE type; /* X_Reply */
	CARD8 pad0;
	CARD16 sequenceNumber;
	CARD32 length;
	CARD16 numRequests;
	CARD16 numPaths;
	CARD16 numReasons;
	CARD16 pad1;
	CARD32 pad2, pad3, pad4, pad5;
} xTitan3DGetRequestStatisticsReply;
#define sz_xTitan3DGetRequestStatisticsReply 32

typedef struct {
	CARD8 majorOpcode;  /* 0: drawing outside any request */
	CARD8 pad0;
	CARD16 minorOpcode; /* an extension's request; 0 for core */
	CARD16 nameLength;
	CARD16 pad1;
} xTitan3DRequestCount;
#define sz_xTitan3DRequestCount 8

/* A reason RENDER requests of one type stayed on pixman, and how many
 * requests had it. */
typedef struct {
	CARD8 majorOpcode;
	CARD8 pad0;
	CARD16 minorOpcode;
	CARD16 textLength;
	CARD16 pad1;
	CARD32 countHigh;
	CARD32 countLow;
} xTitan3DFallbackReason;
#define sz_xTitan3DFallbackReason 16

enum titan3d_ctx_stat {
	TITAN3D_CTX_SUBMITS = 0,   /* command buffers submitted */
	TITAN3D_CTX_SHM_SUBMITS,   /* of them through shared memory */
	TITAN3D_CTX_PACKETS,       /* packets run */
	TITAN3D_CTX_ERRORS,        /* packets refused */
	TITAN3D_CTX_PIXELS,        /* pixels written by the IPEs */
	TITAN3D_CTX_CYCLES,        /* board time: the busiest IPE's cycles */
	TITAN3D_CTX_PAGE_INS,      /* quadrant page-ins during its buffers */
	TITAN3D_CTX_PAGE_OUTS,
	TITAN3D_CTX_STAT_COUNT
};

#endif

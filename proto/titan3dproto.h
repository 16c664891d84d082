/*
 * The TITAN-3D extension's wire protocol, shared by the server (ddx/ext3d)
 * and its clients (tools/titanstat, tools/titanshot, later the client
 * library). This first version carries the board's statistics and its
 * monitor image (§3: what the RAMDACs send to the monitor); the 3D requests
 * of §4 come with their own protocol version.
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
#define TITAN3D_MAJOR_VERSION 0
#define TITAN3D_MINOR_VERSION 1

#define X_Titan3DQueryVersion 0
#define X_Titan3DGetStatistics 1
#define X_Titan3DResetStatistics 2
#define X_Titan3DGetMonitorImage 3
#define TITAN3D_NUM_REQUESTS 4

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

#endif

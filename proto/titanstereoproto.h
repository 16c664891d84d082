/*
 * The TITAN-STEREO extension's wire protocol (ddx/titan_stereo.c, docs
 * video.md): per-window eye buffers for the board's stereo video mode (§3:
 * "various video and stereo display modes ... controlled by an integrated
 * video timing generator"). On a server started with -stereo (1M VRAM),
 * a 24-bit window's left eye is the window itself and CreateEyeBuffer
 * gives it a right-eye buffer: a drawable, named by an XID the client
 * chooses (as DBE names back buffers), of the window's size and depth,
 * that takes every core drawing request and GetImage. The right eye of
 * the monitor shows it where the window is visible; other windows show
 * the same image to both eyes.
 *
 * Version 1.0. Requests follow the X conventions (major opcode, minor
 * opcode, length in 4-byte units); clients of either byte order.
 */
#ifndef TITANSTEREOPROTO_H
#define TITANSTEREOPROTO_H

#include <X11/Xmd.h>

#define TITANSTEREO_NAME "TITAN-STEREO"
#define TITANSTEREO_MAJOR_VERSION 1
#define TITANSTEREO_MINOR_VERSION 0

#define X_TitanStereoQueryVersion 0
#define X_TitanStereoCreateEyeBuffer 1
#define X_TitanStereoDestroyEyeBuffer 2
#define TITANSTEREO_NUM_REQUESTS 3

/* QueryVersion's view: what the monitor output shows (-stereo-view) */
#define TITANSTEREO_VIEW_LEFT 0
#define TITANSTEREO_VIEW_RIGHT 1
#define TITANSTEREO_VIEW_BOTH 2 /* side by side, left eye first */

typedef struct {
	CARD8 reqType;       /* extension major opcode */
	CARD8 stereoReqType; /* X_TitanStereoQueryVersion */
	CARD16 length;       /* 2 */
	CARD16 majorVersion;
	CARD16 minorVersion;
} xTitanStereoQueryVersionReq;
#define sz_xTitanStereoQueryVersionReq 8

typedef struct {
	BYTE type; /* X_Reply */
	CARD8 pad0;
	CARD16 sequenceNumber;
	CARD32 length; /* 0 */
	CARD16 majorVersion;
	CARD16 minorVersion;
	CARD8 stereo;  /* the server runs the stereo video mode */
	CARD8 view;    /* TITANSTEREO_VIEW_* */
	CARD16 pad1;
	CARD32 pad2, pad3, pad4, pad5;
} xTitanStereoQueryVersionReply;
#define sz_xTitanStereoQueryVersionReply 32

/* BadWindow: no such window. BadMatch: not in the stereo mode, an
 * InputOnly window, or a depth other than 24. BadAccess: the window has an
 * eye buffer already. BadIDChoice: buffer is not a new id of the client.
 * The buffer starts as a copy of the window's contents and follows the
 * window's size (its pixels kept at the top left, black beyond). It is
 * freed with DestroyEyeBuffer, the window, or the client. */
typedef struct {
	CARD8 reqType;
	CARD8 stereoReqType; /* X_TitanStereoCreateEyeBuffer */
	CARD16 length;       /* 3 */
	CARD32 window;
	CARD32 buffer;
} xTitanStereoCreateEyeBufferReq;
#define sz_xTitanStereoCreateEyeBufferReq 12

/* BadDrawable: buffer names no eye buffer. */
typedef struct {
	CARD8 reqType;
	CARD8 stereoReqType; /* X_TitanStereoDestroyEyeBuffer */
	CARD16 length;       /* 2 */
	CARD32 buffer;
} xTitanStereoDestroyEyeBufferReq;
#define sz_xTitanStereoDestroyEyeBufferReq 8

#endif

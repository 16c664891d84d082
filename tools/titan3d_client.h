/*
 * The client side of the TITAN-3D requests the tools use (titanstat,
 * titanshot), written with Xlib's extension conventions (GetReq, _XReply)
 * until the TITAN-3D client library exists.
 */
#ifndef TITAN3D_CLIENT_H
#define TITAN3D_CLIENT_H

#include <stdbool.h>
#include <stdint.h>

#include <X11/Xlib.h>

#include "titan3dproto.h"

typedef struct titan3d_stats {
	int num_scalars, num_opcodes, num_pces, num_ipes, num_iops;
	int ipe_cols, ipe_rows;
	uint64_t *scalar, *instructions, *pce_runs;
	uint64_t *ipe_pixels, *ipe_cycles, *iop_cycles;
	uint64_t *all; /* one allocation behind the pointers above */
} titan3d_stats;

/* GetRequestStatistics (1.1): the X requests that drew, by type, counted
 * by path (enum titan3d_path), and the reasons of RENDER fallbacks. */
typedef struct titan3d_reqrow {
	int major, minor;
	char name[256];
	uint64_t count[TITAN3D_PATH_COUNT];
} titan3d_reqrow;
typedef struct titan3d_reason {
	int major, minor;
	char text[256];
	uint64_t count;
} titan3d_reason;
typedef struct titan3d_reqstats {
	int num_rows, num_reasons;
	titan3d_reqrow *rows;
	titan3d_reason *reasons;
} titan3d_reqstats;

/* The -display NAME and -screen N options every tool takes: returns 1 when
 * argv[*i] was one of them (and advances *i past its value), 0 when it is
 * not, -1 (with a message naming prog) when its value is bad. */
int titan3d_common_arg(const char *prog, int argc, char **argv, int *i,
		       const char **display, int *screen);
/* Opens the display, checks the screen (defaulting -1 to the default
 * screen) and the extension; NULL with a message naming prog otherwise. */
Display *titan3d_connect(const char *prog, const char *display, int *screen,
			 int *major, int *version_major, int *version_minor);
/* The extension's major opcode, or false with a message on stderr. */
bool titan3d_open(Display *dpy, int *major, int *version_major,
		  int *version_minor);
bool titan3d_get_stats(Display *dpy, int major, int screen,
		       titan3d_stats *out);
void titan3d_stats_free(titan3d_stats *s);
bool titan3d_reset_stats(Display *dpy, int major, int screen);
/* false with a message when the reply is malformed (every length is
 * checked against the reply's) */
bool titan3d_get_request_stats(Display *dpy, int major, int screen,
			       titan3d_reqstats *out);
void titan3d_reqstats_free(titan3d_reqstats *s);
/* rows firstRow.. into out (numRows * width 0x00RRGGBB); sets *width and
 * *height from the reply. */
bool titan3d_get_monitor_rows(Display *dpy, int major, int screen,
			      int first_row, int num_rows, uint32_t *out,
			      size_t out_words, int *width, int *height);

#endif

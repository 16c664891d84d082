/*
 * The TITAN-3D protocol as the library speaks it (t3d_wire.c): requests of
 * proto/titan3dproto.h, errors caught per request, command buffers through
 * MIT-SHM or in the request.
 */
#ifndef T3D_WIRE_H
#define T3D_WIRE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include <X11/Xlib.h>
#include <X11/Xlibint.h>
#include <X11/extensions/XShm.h>

#define T3D_WIRE_ERRORS 32

typedef struct t3d_xerr {
	unsigned long serial;
	int major, minor; /* request codes */
	int code;         /* error code */
	unsigned long value;
} t3d_xerr;

#define T3D_WIRE_DEFERRED 8 /* contexts with an error waiting */

typedef struct t3d_wire {
	Display *dpy;
	XExtCodes *codes;
	XExtData *ext;           /* our entry on the display's list */
	int version_major, version_minor;
	int shm_major;           /* MIT-SHM's opcode, 0 without it */
	/* errors of the library's requests the handler caught since the
	 * last round trip, oldest first */
	t3d_xerr err[T3D_WIRE_ERRORS];
	int nerr;
	unsigned long lost;      /* errors beyond the array */
	unsigned long attach_serial; /* the ShmAttach being tried */
	/* the MIT-SHM segment holding a command buffer then its data */
	bool shm;
	XShmSegmentInfo seg;
	size_t seg_bytes;
	size_t max_request;      /* bytes of one in-request Submit */
	char msg[320];
	/* the asynchronous Submit in flight (t3d_wire_submit_async): its
	 * serial (0: none) and context; the first round trip after it
	 * settles it, and its error, if any, waits in deferred */
	unsigned long async_serial;
	XID async_ctx;
	struct t3d_deferred {
		XID ctx;
		int rc;
		t3d_xerr err;
		char msg[320];
	} deferred[T3D_WIRE_DEFERRED]; /* by context, oldest first */
	int ndeferred;
} t3d_wire;

/* QueryExtension, QueryVersion and the shared-memory segment; false with
 * w->msg set. */
bool t3d_wire_open(t3d_wire *w, Display *dpy);
void t3d_wire_close(t3d_wire *w);

/* Each returns T3D_OK or a T3D_E* code with msg set, and ends with a
 * round trip (but t3d_wire_submit_async), so that each call reports its
 * own requests' errors; the library's error hook takes them in any case,
 * never the application's handler. */
int t3d_wire_create_context(t3d_wire *w, Window win, uint32_t buffers,
			    XID *out);
void t3d_wire_destroy_context(t3d_wire *w, XID ctx);
/* PseudoColorWindow (1.1): the context's window's 12-bit pseudo-colour
 * table, or off */
int t3d_wire_pseudocolor_window(t3d_wire *w, XID ctx, bool on, int table);
/* SubmitShm when the buffers fit the segment, else Submit; *err gets the
 * server's error (its value: the refused packet's byte offset). */
int t3d_wire_submit(t3d_wire *w, XID ctx, const uint32_t *cmd, size_t nwords,
		    const uint8_t *data, size_t nbytes, t3d_xerr *err);
/* The same without the round trip, so that the application builds the
 * next buffer while the server runs this one: it first waits for the
 * asynchronous Submit before it (the segment is then free), and the
 * server's error for this one comes back from t3d_wire_take_deferred
 * after a later call's round trip. The library's error handler takes it
 * whenever it arrives, never the application's. Buffers too large for
 * the segment go through t3d_wire_submit (*err set as there). */
int t3d_wire_submit_async(t3d_wire *w, XID ctx, const uint32_t *cmd,
			  size_t nwords, const uint8_t *data, size_t nbytes,
			  t3d_xerr *err);
/* The settled asynchronous Submits' error for context ctx: its code, with
 * w->msg and *err set, or T3D_OK; each error is taken once. */
int t3d_wire_take_deferred(t3d_wire *w, XID ctx, t3d_xerr *err);
/* A round trip if an asynchronous Submit is in flight, so that its error
 * is there for t3d_wire_take_deferred. */
void t3d_wire_settle(t3d_wire *w);
int t3d_wire_query_fence(t3d_wire *w, XID ctx, uint32_t *last);
int t3d_wire_read_pixels(t3d_wire *w, XID ctx, int buffer, int x, int y,
			 int wd, int ht, uint32_t *out);
typedef struct t3d_wire_stats {
	uint64_t counter[16];
	int ncounters;
	uint32_t last_error_offset, buffers;
	char message[256];
} t3d_wire_stats;
int t3d_wire_context_stats(t3d_wire *w, XID ctx, t3d_wire_stats *out);
/* "BadWindow (invalid Window parameter)" style text for an error */
void t3d_wire_error_text(t3d_wire *w, const t3d_xerr *e, char *buf,
			 size_t len);

#endif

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
} t3d_wire;

/* QueryExtension, QueryVersion and the shared-memory segment; false with
 * w->msg set. */
bool t3d_wire_open(t3d_wire *w, Display *dpy);
void t3d_wire_close(t3d_wire *w);

/* Each returns T3D_OK or a T3D_E* code with msg set, and ends with a
 * round trip, so that no error of the library's requests can reach the
 * application's error handler after the call returns. */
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

/*
 * The protocol (proto/titan3dproto.h, issue 8): the client side of the
 * TITAN-3D requests with Xlib's extension conventions (XInitExtension,
 * GetReq, _XReply, an XESetError handler). Command and data buffers go
 * through an MIT-SHM segment when the server and the display allow it
 * (§3: "command and data buffers in system memory" the board reads), two
 * halves used in turn so that filling one overlaps the server reading the
 * other; else in the Submit request, BIG-REQUESTS carrying the large
 * ones. The client sends its native byte order; swapping is the server's.
 * Errors of the library's requests are caught by the handler, attributed
 * to a context by request serial, and never reach the application's
 * handler. Approximates: a lost error (more than T3D_WIRE_ERRORS pending)
 * is only counted.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ipc.h>
#include <sys/shm.h>

#include "t3d_wire.h"
#include "titan3d.h"
#include "titan3dproto.h"

#define SHM_BYTES (4u << 20)

static t3d_wire *wire_of(Display *dpy, XExtCodes *codes)
{
	XExtData **head = XEHeadOfExtensionList((XEDataObject)dpy);
	XExtData *e = XFindOnExtensionList(head, codes->extension);

	return e ? (t3d_wire *)e->private_data : NULL;
}

static int catch_error(Display *dpy, xError *err, XExtCodes *codes,
		       int *ret)
{
	t3d_wire *w = wire_of(dpy, codes);
	unsigned long serial;

	(void)ret;
	if (!w)
		return False;
	serial = _XSetLastRequestRead(dpy, (xGenericReply *)err);
	bool ours = err->majorCode == codes->major_opcode ||
		    (w->attach_serial && serial == w->attach_serial);
	if (!ours)
		return False;
	if (w->nerr == T3D_WIRE_ERRORS) {
		w->lost++;
		return True;
	}
	t3d_xerr *e = &w->err[w->nerr++];
	e->serial = serial;
	e->major = err->majorCode;
	e->minor = err->minorCode;
	e->code = err->errorCode;
	e->value = err->resourceID;
	return True;
}

static int forget(XExtData *e)
{
	/* the display goes (XCloseDisplay): the wire is the conn's */
	t3d_wire *w = (t3d_wire *)e->private_data;

	if (w) {
		w->ext = NULL;
		w->dpy = NULL;
	}
	return 0;
}

static bool shm_setup(t3d_wire *w)
{
	Display *dpy = w->dpy;
	int ev, er;
	const char *no = getenv("T3D_NO_SHM");

	if ((no && *no && strcmp(no, "0") != 0) || !XShmQueryExtension(dpy) ||
	    !XQueryExtension(dpy, "MIT-SHM", &w->shm_major, &ev, &er))
		return false;
	w->seg.shmid = shmget(IPC_PRIVATE, SHM_BYTES, IPC_CREAT | 0600);
	if (w->seg.shmid < 0)
		return false;
	w->seg.shmaddr = shmat(w->seg.shmid, NULL, 0);
	if (w->seg.shmaddr == (char *)-1) {
		shmctl(w->seg.shmid, IPC_RMID, NULL);
		return false;
	}
	/* writable: the server copies DMA_READ results back into it */
	w->seg.readOnly = False;
	w->seg.shmseg = 0;
	/* the attach's serial, so the handler knows its error (a remote
	 * display answers BadAccess) */
	w->attach_serial = NextRequest(dpy);
	int before = w->nerr;
	if (!XShmAttach(dpy, &w->seg))
		w->nerr = before + 1;
	XSync(dpy, False);
	shmctl(w->seg.shmid, IPC_RMID, NULL); /* gone when both detach */
	w->attach_serial = 0;
	if (w->nerr > before) {
		w->nerr = before;
		shmdt(w->seg.shmaddr);
		w->seg.shmaddr = NULL;
		return false;
	}
	w->seg_bytes = SHM_BYTES;
	return true;
}

bool t3d_wire_open(t3d_wire *w, Display *dpy)
{
	xTitan3DQueryVersionReq *req;
	xTitan3DQueryVersionReply rep;

	memset(w, 0, sizeof(*w));
	w->dpy = dpy;
	w->codes = XInitExtension(dpy, TITAN3D_NAME);
	if (!w->codes) {
		snprintf(w->msg, sizeof(w->msg), "display %s has no %s "
			 "extension (is it Xtitan?)", DisplayString(dpy),
			 TITAN3D_NAME);
		return false;
	}
	w->ext = calloc(1, sizeof(*w->ext));
	if (!w->ext) {
		snprintf(w->msg, sizeof(w->msg), "out of memory");
		return false;
	}
	w->ext->number = w->codes->extension;
	w->ext->private_data = (XPointer)w;
	w->ext->free_private = forget;
	XAddToExtensionList(XEHeadOfExtensionList((XEDataObject)dpy), w->ext);
	XESetError(dpy, w->codes->extension, catch_error);

	LockDisplay(dpy);
	GetReq(Titan3DQueryVersion, req);
	req->reqType = (CARD8)w->codes->major_opcode;
	req->titanReqType = X_Titan3DQueryVersion;
	req->majorVersion = TITAN3D_MAJOR_VERSION;
	req->minorVersion = TITAN3D_MINOR_VERSION;
	Status ok = _XReply(dpy, (xReply *)&rep, 0, xTrue);
	UnlockDisplay(dpy);
	SyncHandle();
	w->nerr = 0;
	if (!ok) {
		snprintf(w->msg, sizeof(w->msg), "%s QueryVersion failed",
			 TITAN3D_NAME);
		return false;
	}
	w->version_major = rep.majorVersion;
	w->version_minor = rep.minorVersion;
	if (w->version_major != TITAN3D_MAJOR_VERSION) {
		snprintf(w->msg, sizeof(w->msg), "%s version %d.%d on the "
			 "server, the library speaks %d.%d", TITAN3D_NAME,
			 w->version_major, w->version_minor,
			 TITAN3D_MAJOR_VERSION, TITAN3D_MINOR_VERSION);
		return false;
	}
	long units = XExtendedMaxRequestSize(dpy);
	if (units <= 0)
		units = XMaxRequestSize(dpy);
	w->max_request = (size_t)units * 4;
	w->shm = shm_setup(w);
	return true;
}

static void unlink_ext(t3d_wire *w)
{
	XExtData **p = XEHeadOfExtensionList((XEDataObject)w->dpy);

	for (; *p; p = &(*p)->next)
		if (*p == w->ext) {
			*p = w->ext->next;
			free(w->ext);
			break;
		}
	w->ext = NULL;
}

void t3d_wire_close(t3d_wire *w)
{
	if (w->dpy && w->shm) {
		XShmDetach(w->dpy, &w->seg);
		XSync(w->dpy, False);
	}
	if (w->seg.shmaddr)
		shmdt(w->seg.shmaddr);
	w->seg.shmaddr = NULL;
	w->shm = false;
	if (w->dpy && w->ext)
		unlink_ext(w);
	w->dpy = NULL;
}

static const char *request_name(int minor)
{
	static const char *const names[TITAN3D_NUM_REQUESTS] = {
		"QueryVersion", "GetStatistics", "ResetStatistics",
		"GetMonitorImage", "CreateContext", "DestroyContext", "Submit",
		"SubmitShm", "QueryFence", "ReadPixels", "GetContextStatistics",
		"PseudoColorWindow", "GetRequestStatistics"
	};
	return minor >= 0 && minor < TITAN3D_NUM_REQUESTS ? names[minor] : "?";
}

void t3d_wire_error_text(t3d_wire *w, const t3d_xerr *e, char *buf,
			 size_t len)
{
	char text[128] = "";
	int ext = e->code - w->codes->first_error;

	if (ext == Titan3DBadContext)
		snprintf(text, sizeof(text), "BadContext (no such context "
			 "0x%lx)", e->value);
	else if (ext == Titan3DBadPacket)
		snprintf(text, sizeof(text), "BadPacket at offset 0x%lx",
			 e->value);
	else if (w->dpy)
		XGetErrorText(w->dpy, e->code, text, sizeof(text));
	if (e->major == w->codes->major_opcode)
		snprintf(buf, len, "%s %s: %s", TITAN3D_NAME,
			 request_name(e->minor), text);
	else
		snprintf(buf, len, "request %d.%d: %s", e->major, e->minor,
			 text);
}

/* The error the server sent for the request with this serial, once a
 * round trip made sure it arrived; the errors of other requests of the
 * library that are still listed are dropped (their calls returned). */
static int check_sync(t3d_wire *w, unsigned long serial, t3d_xerr *out);

static int error_rc(t3d_wire *w, const t3d_xerr *e)
{
	return e->code - w->codes->first_error == Titan3DBadPacket
		       ? T3D_EPACKET : T3D_EXERROR;
}

/* After a round trip: the asynchronous Submit is done; its error (the
 * first), if any, is kept for t3d_wire_take_deferred (a context's newer
 * one after its older one; the oldest context's goes when all are
 * taken). */
static void settle_async(t3d_wire *w)
{
	if (!w->async_serial)
		return;
	for (int i = 0; i < w->nerr; i++) {
		if (w->err[i].serial != w->async_serial)
			continue;
		if (w->ndeferred == T3D_WIRE_DEFERRED) {
			memmove(w->deferred, w->deferred + 1,
				sizeof(w->deferred[0]) * (T3D_WIRE_DEFERRED - 1));
			w->ndeferred--;
		}
		struct t3d_deferred *d = &w->deferred[w->ndeferred++];
		d->ctx = w->async_ctx;
		d->err = w->err[i];
		d->rc = error_rc(w, &w->err[i]);
		t3d_wire_error_text(w, &w->err[i], d->msg, sizeof(d->msg));
		break;
	}
	w->async_serial = 0;
}

int t3d_wire_take_deferred(t3d_wire *w, XID ctx, t3d_xerr *err)
{
	for (int i = 0; i < w->ndeferred; i++) {
		if (w->deferred[i].ctx != ctx)
			continue;
		struct t3d_deferred d = w->deferred[i];
		memmove(w->deferred + i, w->deferred + i + 1,
			sizeof(d) * (size_t)(w->ndeferred - i - 1));
		w->ndeferred--;
		snprintf(w->msg, sizeof(w->msg), "%s", d.msg);
		if (err)
			*err = d.err;
		return d.rc;
	}
	return T3D_OK;
}

void t3d_wire_settle(t3d_wire *w)
{
	if (!w->dpy || !w->async_serial)
		return;
	XSync(w->dpy, False);
	check_sync(w, 0, NULL);
}

static int check_sync(t3d_wire *w, unsigned long serial, t3d_xerr *out)
{
	int rc = T3D_OK;

	settle_async(w);
	for (int i = 0; i < w->nerr; i++)
		if (w->err[i].serial == serial && rc == T3D_OK) {
			t3d_wire_error_text(w, &w->err[i], w->msg, sizeof(w->msg));
			rc = error_rc(w, &w->err[i]);
			if (out)
				*out = w->err[i];
		}
	w->nerr = 0;
	return rc;
}

/* a request with a reply failed: its error, or a generic failure */
static int reply_failed(t3d_wire *w, unsigned long serial, const char *req)
{
	int rc = check_sync(w, serial, NULL);

	if (rc == T3D_OK) {
		snprintf(w->msg, sizeof(w->msg), "%s %s failed", TITAN3D_NAME,
			 req);
		rc = T3D_EXERROR;
	}
	return rc;
}

int t3d_wire_create_context(t3d_wire *w, Window win, uint32_t buffers,
			    XID *out)
{
	Display *dpy = w->dpy;
	xTitan3DCreateContextReq *req;

	if (!dpy)
		return T3D_ENOEXT;
	LockDisplay(dpy);
	unsigned long serial = NextRequest(dpy);
	XID id = XAllocID(dpy);
	GetReq(Titan3DCreateContext, req);
	req->reqType = (CARD8)w->codes->major_opcode;
	req->titanReqType = X_Titan3DCreateContext;
	req->context = (CARD32)id;
	req->window = (CARD32)win;
	req->buffers = buffers;
	UnlockDisplay(dpy);
	SyncHandle();
	XSync(dpy, False);
	*out = id;
	return check_sync(w, serial, NULL);
}

int t3d_wire_pseudocolor_window(t3d_wire *w, XID ctx, bool on, int table)
{
	Display *dpy = w->dpy;
	xTitan3DPseudoColorWindowReq *req;

	if (!dpy)
		return T3D_ENOEXT;
	if (w->version_minor < 1) {
		snprintf(w->msg, sizeof(w->msg), "%s %d.%d on the server has "
			 "no PseudoColorWindow (1.1)", TITAN3D_NAME,
			 w->version_major, w->version_minor);
		return T3D_ENOEXT;
	}
	LockDisplay(dpy);
	unsigned long serial = NextRequest(dpy);
	GetReq(Titan3DPseudoColorWindow, req);
	req->reqType = (CARD8)w->codes->major_opcode;
	req->titanReqType = X_Titan3DPseudoColorWindow;
	req->context = (CARD32)ctx;
	req->enable = on;
	req->table = on ? (CARD8)table : 0;
	UnlockDisplay(dpy);
	SyncHandle();
	XSync(dpy, False);
	return check_sync(w, serial, NULL);
}

void t3d_wire_destroy_context(t3d_wire *w, XID ctx)
{
	Display *dpy = w->dpy;
	xTitan3DDestroyContextReq *req;

	if (!dpy)
		return;
	LockDisplay(dpy);
	GetReq(Titan3DDestroyContext, req);
	req->reqType = (CARD8)w->codes->major_opcode;
	req->titanReqType = X_Titan3DDestroyContext;
	req->context = (CARD32)ctx;
	UnlockDisplay(dpy);
	SyncHandle();
	XSync(dpy, False);
	w->nerr = 0; /* a window destroyed first took the context along */
}

static unsigned long submit_shm(t3d_wire *w, XID ctx, const uint32_t *cmd,
				size_t nwords, const uint8_t *data,
				size_t nbytes)
{
	Display *dpy = w->dpy;
	xTitan3DSubmitShmReq *req;
	size_t base = 0, cmd_bytes = nwords * 4;

	/* every submission ends in a round trip, or the next one begins
	 * with it (t3d_wire_submit_async), so the server is done with the
	 * segment's previous contents */
	memcpy(w->seg.shmaddr + base, cmd, cmd_bytes);
	if (nbytes)
		memcpy(w->seg.shmaddr + base + cmd_bytes, data, nbytes);
	LockDisplay(dpy);
	unsigned long serial = NextRequest(dpy);
	GetReq(Titan3DSubmitShm, req);
	req->reqType = (CARD8)w->codes->major_opcode;
	req->titanReqType = X_Titan3DSubmitShm;
	req->context = (CARD32)ctx;
	req->shmseg = (CARD32)w->seg.shmseg;
	req->cmdOffset = (CARD32)base;
	req->numWords = (CARD32)nwords;
	req->dataOffset = (CARD32)(base + cmd_bytes);
	req->numBytes = (CARD32)nbytes;
	UnlockDisplay(dpy);
	SyncHandle();
	return serial;
}

static unsigned long submit_inline(t3d_wire *w, XID ctx, const uint32_t *cmd,
				   size_t nwords, const uint8_t *data,
				   size_t nbytes)
{
	Display *dpy = w->dpy;
	xTitan3DSubmitReq *req;
	size_t units = 4 + nwords + (nbytes + 3) / 4;

	LockDisplay(dpy);
	unsigned long serial = NextRequest(dpy);
	GetReq(Titan3DSubmit, req);
	req->reqType = (CARD8)w->codes->major_opcode;
	req->titanReqType = X_Titan3DSubmit;
	req->context = (CARD32)ctx;
	req->numWords = (CARD32)nwords;
	req->numBytes = (CARD32)nbytes;
	long extra = (long)(units - 4);
	SetReqLen(req, extra, extra);
	Data(dpy, (const char *)cmd, (long)(nwords * 4));
	if (nbytes)
		Data(dpy, (const char *)data, (long)nbytes);
	UnlockDisplay(dpy);
	SyncHandle();
	return serial;
}

int t3d_wire_submit(t3d_wire *w, XID ctx, const uint32_t *cmd, size_t nwords,
		    const uint8_t *data, size_t nbytes, t3d_xerr *err)
{
	unsigned long serial;
	size_t bytes = 16 + nwords * 4 + ((nbytes + 3) & ~(size_t)3);

	if (!w->dpy)
		return T3D_ENOEXT;
	if (!nwords)
		return T3D_OK;
	if (w->shm && nwords * 4 + nbytes <= w->seg_bytes) {
		t3d_wire_settle(w); /* an asynchronous Submit's segment */
		serial = submit_shm(w, ctx, cmd, nwords, data, nbytes);
	} else if (bytes <= w->max_request) {
		serial = submit_inline(w, ctx, cmd, nwords, data, nbytes);
	} else {
		snprintf(w->msg, sizeof(w->msg), "a command buffer of %zu "
			 "bytes exceeds the server's request limit of %zu "
			 "bytes%s", bytes, w->max_request,
			 w->shm ? " and the shared segment" : " (no shared memory)");
		return T3D_ETOOBIG;
	}
	/* the round trip brings the request's error, if any, to the
	 * handler before control returns to the application */
	XSync(w->dpy, False);
	return check_sync(w, serial, err);
}

int t3d_wire_submit_async(t3d_wire *w, XID ctx, const uint32_t *cmd,
			  size_t nwords, const uint8_t *data, size_t nbytes,
			  t3d_xerr *err)
{
	if (!w->dpy)
		return T3D_ENOEXT;
	if (!nwords)
		return T3D_OK;
	/* buffers in the request (no segment, T3D_NO_SHM) keep the
	 * round trip: the tests run both ways, so both paths are used */
	bool shm = w->shm && nwords * 4 + nbytes <= w->seg_bytes;
	if (!shm)
		return t3d_wire_submit(w, ctx, cmd, nwords, data, nbytes, err);
	t3d_wire_settle(w); /* the one before: done, the segment free */
	w->async_ctx = ctx;
	w->async_serial = submit_shm(w, ctx, cmd, nwords, data, nbytes);
	XFlush(w->dpy); /* the server starts on it now */
	return T3D_OK;
}

int t3d_wire_query_fence(t3d_wire *w, XID ctx, uint32_t *last)
{
	Display *dpy = w->dpy;
	xTitan3DQueryFenceReq *req;
	xTitan3DQueryFenceReply rep;

	if (!dpy)
		return T3D_ENOEXT;
	LockDisplay(dpy);
	unsigned long serial = NextRequest(dpy);
	GetReq(Titan3DQueryFence, req);
	req->reqType = (CARD8)w->codes->major_opcode;
	req->titanReqType = X_Titan3DQueryFence;
	req->context = (CARD32)ctx;
	Status ok = _XReply(dpy, (xReply *)&rep, 0, xTrue);
	UnlockDisplay(dpy);
	SyncHandle();
	if (!ok)
		return reply_failed(w, serial, "QueryFence");
	*last = rep.lastFence;
	return T3D_OK;
}

static int read_band(t3d_wire *w, XID ctx, int buffer, int x, int y, int wd,
		     int ht, uint32_t *out)
{
	Display *dpy = w->dpy;
	xTitan3DReadPixelsReq *req;
	xTitan3DReadPixelsReply rep;
	int rc = T3D_OK;

	LockDisplay(dpy);
	unsigned long serial = NextRequest(dpy);
	GetReq(Titan3DReadPixels, req);
	req->reqType = (CARD8)w->codes->major_opcode;
	req->titanReqType = X_Titan3DReadPixels;
	req->context = (CARD32)ctx;
	req->buffer = (CARD16)buffer;
	req->x = (INT16)x;
	req->y = (INT16)y;
	req->width = (CARD16)wd;
	req->height = (CARD16)ht;
	Status ok = _XReply(dpy, (xReply *)&rep, 0, xFalse);
	if (ok) {
		if (rep.width != wd || rep.height != ht ||
		    rep.length != (CARD32)wd * (CARD32)ht) {
			_XEatDataWords(dpy, rep.length);
			snprintf(w->msg, sizeof(w->msg), "%s ReadPixels: a "
				 "reply of %ux%u for %dx%d", TITAN3D_NAME,
				 rep.width, rep.height, wd, ht);
			rc = T3D_EXERROR;
		} else {
			_XRead(dpy, (char *)out, (long)wd * ht * 4);
		}
	}
	UnlockDisplay(dpy);
	SyncHandle();
	if (!ok)
		return reply_failed(w, serial, "ReadPixels");
	return rc;
}

int t3d_wire_read_pixels(t3d_wire *w, XID ctx, int buffer, int x, int y,
			 int wd, int ht, uint32_t *out)
{
	if (!w->dpy)
		return T3D_ENOEXT;
	if (wd <= 0 || ht <= 0)
		return T3D_OK;
	int rows = TITAN3D_MAX_READ_PIXELS / wd;
	rows = rows < 1 ? 1 : rows;
	for (int r = 0; r < ht; r += rows) {
		int n = ht - r < rows ? ht - r : rows;
		int rc = read_band(w, ctx, buffer, x, y + r, wd, n,
				   out + (size_t)r * wd);
		if (rc)
			return rc;
	}
	return T3D_OK;
}

int t3d_wire_context_stats(t3d_wire *w, XID ctx, t3d_wire_stats *out)
{
	Display *dpy = w->dpy;
	xTitan3DGetContextStatisticsReq *req;
	xTitan3DGetContextStatisticsReply rep;
	int rc = T3D_OK;

	memset(out, 0, sizeof(*out));
	if (!dpy)
		return T3D_ENOEXT;
	LockDisplay(dpy);
	unsigned long serial = NextRequest(dpy);
	GetReq(Titan3DGetContextStatistics, req);
	req->reqType = (CARD8)w->codes->major_opcode;
	req->titanReqType = X_Titan3DGetContextStatistics;
	req->context = (CARD32)ctx;
	Status ok = _XReply(dpy, (xReply *)&rep, 0, xFalse);
	if (ok) {
		size_t want = 2u * rep.numCounters +
			      ((size_t)rep.messageLength + 3) / 4;
		CARD32 *words = NULL;
		if (rep.length != want ||
		    !(words = malloc(rep.length * 4u + 4))) {
			_XEatDataWords(dpy, rep.length);
			snprintf(w->msg, sizeof(w->msg), "%s "
				 "GetContextStatistics: a malformed reply",
				 TITAN3D_NAME);
			rc = T3D_EXERROR;
		} else {
			_XRead(dpy, (char *)words, (long)rep.length * 4);
			int n = rep.numCounters < 16 ? rep.numCounters : 16;
			for (int i = 0; i < n; i++)
				out->counter[i] = (uint64_t)words[2 * i] << 32 |
						  words[2 * i + 1];
			out->ncounters = n;
			size_t m = rep.messageLength < sizeof(out->message) - 1
					   ? rep.messageLength
					   : sizeof(out->message) - 1;
			memcpy(out->message, words + 2 * rep.numCounters, m);
			out->message[m] = 0;
			out->last_error_offset = rep.lastErrorOffset;
			out->buffers = rep.buffers;
			free(words);
		}
	}
	UnlockDisplay(dpy);
	SyncHandle();
	if (!ok)
		return reply_failed(w, serial, "GetContextStatistics");
	return rc;
}

/*
 * Raw TITAN-3D requests for resubmitting prepared command buffers
 * (bench/t3d_raw.h): a context of the bench's own, its buffer in an
 * MIT-SHM segment when the server shares memory with us (SubmitShm) or
 * in the request (Submit, BIG-REQUESTS for large ones).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ipc.h>
#include <sys/shm.h>

#include <X11/Xlibint.h>
#include <X11/extensions/XShm.h>

#include "t3d_raw.h"
#include "t3d_reply.h"
#include "titan/cmdbuf.h"
#include "titan3dproto.h"

struct t3d_raw {
	Display *dpy;
	int major;
	XID ctx;
	uint32_t fence;
	bool shm;
	XShmSegmentInfo seg;
	size_t cap;
	/* the loaded buffer: in seg.shmaddr (shm) or in copy */
	uint8_t *copy;
	size_t nwords, nbytes;
};

static int raw_errors;
static int (*old_handler)(Display *, XErrorEvent *);

static int on_error(Display *dpy, XErrorEvent *e)
{
	char text[128];

	XGetErrorText(dpy, e->error_code, text, sizeof(text));
	fprintf(stderr, "t3d_raw: X error %s (request %d.%d)\n", text,
		e->request_code, e->minor_code);
	raw_errors++;
	return 0;
}

static void attach_shm(t3d_raw *r)
{
	if (!XShmQueryExtension(r->dpy))
		return;
	r->seg.shmid = shmget(IPC_PRIVATE, r->cap, IPC_CREAT | 0600);
	if (r->seg.shmid < 0)
		return;
	r->seg.shmaddr = shmat(r->seg.shmid, NULL, 0);
	if (r->seg.shmaddr == (char *)-1) {
		shmctl(r->seg.shmid, IPC_RMID, NULL);
		return;
	}
	r->seg.readOnly = True;
	int before = raw_errors;
	if (XShmAttach(r->dpy, &r->seg)) {
		XSync(r->dpy, False);
		r->shm = raw_errors == before;
	}
	raw_errors = before; /* a refused attach (remote server) is no error */
	shmctl(r->seg.shmid, IPC_RMID, NULL);
	if (!r->shm)
		shmdt(r->seg.shmaddr);
}

t3d_raw *t3d_raw_open(Display *dpy, Window win, uint32_t buffers,
		      size_t cap_bytes)
{
	int ev, err;
	t3d_raw *r = calloc(1, sizeof(*r));

	if (!r)
		return NULL;
	r->dpy = dpy;
	r->cap = cap_bytes;
	if (!XQueryExtension(dpy, TITAN3D_NAME, &r->major, &ev, &err)) {
		fprintf(stderr, "t3d_raw: no %s on the display\n", TITAN3D_NAME);
		free(r);
		return NULL;
	}
	if (!old_handler)
		old_handler = XSetErrorHandler(on_error);
	attach_shm(r);
	if (!r->shm && !(r->copy = malloc(cap_bytes))) {
		free(r);
		return NULL;
	}
	int before = raw_errors;
	xTitan3DCreateContextReq *req;
	LockDisplay(dpy);
	GetReq(Titan3DCreateContext, req);
	req->reqType = (CARD8)r->major;
	req->titanReqType = X_Titan3DCreateContext;
	req->context = (CARD32)(r->ctx = XAllocID(dpy));
	req->window = (CARD32)win;
	req->buffers = buffers;
	UnlockDisplay(dpy);
	SyncHandle();
	XSync(dpy, False);
	if (raw_errors != before) {
		fprintf(stderr, "t3d_raw: CreateContext failed\n");
		t3d_raw_close(r);
		return NULL;
	}
	return r;
}

void t3d_raw_close(t3d_raw *r)
{
	if (!r)
		return;
	if (r->ctx) {
		xTitan3DDestroyContextReq *req;
		Display *dpy = r->dpy;
		LockDisplay(dpy);
		GetReq(Titan3DDestroyContext, req);
		req->reqType = (CARD8)r->major;
		req->titanReqType = X_Titan3DDestroyContext;
		req->context = (CARD32)r->ctx;
		UnlockDisplay(dpy);
		SyncHandle();
	}
	if (r->shm) {
		XShmDetach(r->dpy, &r->seg);
		XSync(r->dpy, False);
		shmdt(r->seg.shmaddr);
	}
	free(r->copy);
	free(r);
}

bool t3d_raw_uses_shm(const t3d_raw *r)
{
	return r->shm;
}

bool t3d_raw_load(t3d_raw *r, const uint32_t *cmd, size_t nwords,
		  const void *data, size_t nbytes)
{
	size_t padded = (nbytes + 3) & ~(size_t)3;

	if (nwords * 4 + padded > r->cap)
		return false;
	uint8_t *dst = r->shm ? (uint8_t *)r->seg.shmaddr : r->copy;
	memcpy(dst, cmd, nwords * 4);
	if (nbytes)
		memcpy(dst + nwords * 4, data, nbytes);
	memset(dst + nwords * 4 + nbytes, 0, padded - nbytes);
	r->nwords = nwords;
	r->nbytes = nbytes;
	return true;
}

/* Submit: the words and data in the request itself */
static void submit_inline(t3d_raw *r, const void *cmd, size_t nwords,
			  const void *data, size_t nbytes)
{
	Display *dpy = r->dpy;
	xTitan3DSubmitReq *req;
	long extra = (long)(nwords + (nbytes + 3) / 4);

	LockDisplay(dpy);
	GetReq(Titan3DSubmit, req);
	req->reqType = (CARD8)r->major;
	req->titanReqType = X_Titan3DSubmit;
	req->context = (CARD32)r->ctx;
	req->numWords = (CARD32)nwords;
	req->numBytes = (CARD32)nbytes;
	SetReqLen(req, extra, extra);
	_XSend(dpy, cmd, (long)(nwords * 4));
	if (nbytes)
		_XSend(dpy, data, (long)nbytes);
	UnlockDisplay(dpy);
	SyncHandle();
}

void t3d_raw_submit(t3d_raw *r)
{
	if (!r->shm) {
		submit_inline(r, r->copy, r->nwords, r->copy + r->nwords * 4,
			      r->nbytes);
		return;
	}
	Display *dpy = r->dpy;
	xTitan3DSubmitShmReq *req;
	LockDisplay(dpy);
	GetReq(Titan3DSubmitShm, req);
	req->reqType = (CARD8)r->major;
	req->titanReqType = X_Titan3DSubmitShm;
	req->context = (CARD32)r->ctx;
	req->shmseg = (CARD32)r->seg.shmseg;
	req->cmdOffset = 0;
	req->numWords = (CARD32)r->nwords;
	req->dataOffset = (CARD32)(r->nwords * 4);
	req->numBytes = (CARD32)r->nbytes;
	UnlockDisplay(dpy);
	SyncHandle();
}

bool t3d_raw_finish(t3d_raw *r)
{
	tb_cmdbuf cb;
	Display *dpy = r->dpy;

	tb_cmdbuf_init(&cb);
	tb_emit_fence(&cb, ++r->fence);
	submit_inline(r, cb.cmd, cb.ncmd, NULL, 0);
	tb_cmdbuf_fini(&cb);

	xTitan3DQueryFenceReq *req;
	xTitan3DQueryFenceReply rep;
	LockDisplay(dpy);
	GetReq(Titan3DQueryFence, req);
	req->reqType = (CARD8)r->major;
	req->titanReqType = X_Titan3DQueryFence;
	req->context = (CARD32)r->ctx;
	Status ok = _XReply(dpy, (xReply *)&rep, 0, xTrue);
	UnlockDisplay(dpy);
	SyncHandle();
	return ok && rep.lastFence == r->fence && raw_errors == 0;
}

bool t3d_raw_stats(t3d_raw *r, uint64_t *out, int max, int *n, char *msg,
		   size_t msg_len)
{
	Display *dpy = r->dpy;
	xTitan3DGetContextStatisticsReq *req;
	xTitan3DGetContextStatisticsReply rep;

	LockDisplay(dpy);
	GetReq(Titan3DGetContextStatistics, req);
	req->reqType = (CARD8)r->major;
	req->titanReqType = X_Titan3DGetContextStatistics;
	req->context = (CARD32)r->ctx;
	uint32_t *buf = t3d_reply_read(dpy, (xReply *)&rep);
	if (!buf)
		return false;
	int nc = rep.numCounters;
	*n = nc < max ? nc : max;
	for (int i = 0; i < *n; i++)
		out[i] = (uint64_t)buf[2 * i] << 32 | buf[2 * i + 1];
	if (msg_len) {
		size_t ml = rep.messageLength;
		size_t words = rep.length;
		size_t avail = words * 4 > (size_t)nc * 8 ? words * 4 - (size_t)nc * 8 : 0;
		ml = ml < avail ? ml : avail;
		ml = ml < msg_len - 1 ? ml : msg_len - 1;
		memcpy(msg, (const char *)(buf + 2 * nc), ml);
		msg[ml] = '\0';
	}
	free(buf);
	return true;
}

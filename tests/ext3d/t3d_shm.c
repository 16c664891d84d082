/*
 * t3d_shm: TITAN-3D's shared-memory submission (§3: the command and data
 * buffers in system memory). A client attaches an MIT-SHM segment, puts a
 * command buffer and a data buffer in it and submits them with SubmitShm:
 * a DMA_WRITE from the segment's data draws an image into the window, a
 * DMA_READ reads it back into the segment, and the bytes read must be the
 * ones written; a DMA_READ reaching past the declared data bytes is
 * refused (BadPacket) and the segment past them stays untouched; a command
 * buffer past the segment's end gets BadValue.
 *
 *   t3d_shm DISPLAY
 *
 * Exit 0 when every check passes, 1 otherwise (each check printed).
 */
#define _POSIX_C_SOURCE 200809L
#include <X11/Xlib.h>
#include <X11/Xlibint.h>
#include <X11/extensions/XShm.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ipc.h>
#include <sys/shm.h>

#include "xopen.h"
#include "titan3dproto.h"
#include "titan/isa.h"

#define SEG_BYTES 65536
#define CMD_AT 0
#define DATA_AT 4096
#define IMG_W 16
#define IMG_H 8

static int ext_major, ext_error;
static int last_error, last_value;
static int failures, checks;

static int
on_error(Display *dpy, XErrorEvent *e)
{
	(void)dpy;
	last_error = e->error_code;
	last_value = (int)e->resourceid;
	return 0;
}

static void
check(bool ok, const char *what)
{
	printf("%s %s\n", ok ? "PASS" : "FAIL", what);
	failures += !ok;
	checks++;
}

static void
submit_shm(Display *dpy, XID ctx, ShmSeg seg, uint32_t cmd_off,
	   uint32_t nwords, uint32_t data_off, uint32_t nbytes)
{
	xTitan3DSubmitShmReq *req;

	LockDisplay(dpy);
	GetReq(Titan3DSubmitShm, req);
	req->reqType = (CARD8)ext_major;
	req->titanReqType = X_Titan3DSubmitShm;
	req->context = (CARD32)ctx;
	req->shmseg = (CARD32)seg;
	req->cmdOffset = cmd_off;
	req->numWords = nwords;
	req->dataOffset = data_off;
	req->numBytes = nbytes;
	UnlockDisplay(dpy);
	SyncHandle();
}

int
main(int argc, char **argv)
{
	Display *dpy;
	XShmSegmentInfo shm = { 0 };
	xTitan3DCreateContextReq *creq;
	uint32_t *cmd, img[IMG_W * IMG_H];
	uint8_t *data;
	Window win;
	XID ctx;
	int first_event, n = 0;
	bool same = true, untouched = true;

	if (argc != 2) {
		fprintf(stderr, "usage: t3d_shm DISPLAY\n");
		return 2;
	}
	dpy = xopen_retry(argv[1]);
	if (!dpy || !XQueryExtension(dpy, TITAN3D_NAME, &ext_major,
				      &first_event, &ext_error) ||
	    !XShmQueryExtension(dpy)) {
		fprintf(stderr, "t3d_shm: no display, TITAN-3D or MIT-SHM\n");
		return 1;
	}
	XSetErrorHandler(on_error);
	shm.shmid = shmget(IPC_PRIVATE, SEG_BYTES, IPC_CREAT | 0600);
	shm.shmaddr = shm.shmid >= 0 ? shmat(shm.shmid, NULL, 0) : (void *)-1;
	if (shm.shmaddr == (void *)-1) {
		perror("t3d_shm: shmget/shmat");
		return 1;
	}
	shm.readOnly = False;
	XShmAttach(dpy, &shm);
	shmctl(shm.shmid, IPC_RMID, NULL); /* gone when both detach */
	win = XCreateSimpleWindow(dpy, DefaultRootWindow(dpy), 20, 20, 64, 32,
				  0, 0, 0x0000ff);
	XMapWindow(dpy, win);
	ctx = XAllocID(dpy);
	LockDisplay(dpy);
	GetReq(Titan3DCreateContext, creq);
	creq->reqType = (CARD8)ext_major;
	creq->titanReqType = X_Titan3DCreateContext;
	creq->context = (CARD32)ctx;
	creq->window = (CARD32)win;
	creq->buffers = TITAN3D_BUFFER_BIT(TITAN3D_BUFFER_Z);
	UnlockDisplay(dpy);
	SyncHandle();
	XSync(dpy, False);
	check(last_error == 0, "a window, a context, a writable segment");

	cmd = (uint32_t *)(void *)((char *)shm.shmaddr + CMD_AT);
	data = (uint8_t *)shm.shmaddr + DATA_AT;
	memset(data, 0xa5, SEG_BYTES - DATA_AT);
	for (int i = 0; i < IMG_W * IMG_H; i++)
		img[i] = 0x00010203u * (uint32_t)(i + 1);
	memcpy(data, img, sizeof(img));
	/* DMA_WRITE the image at 4,4 of the window, DMA_READ it back after it */
	cmd[n++] = TB_HDR(TB_OP_DMA_WRITE, TB_DMA_2D_UNPACKED, TB_DMA_WORDS);
	cmd[n++] = 4; cmd[n++] = 4; cmd[n++] = IMG_W; cmd[n++] = IMG_H;
	cmd[n++] = 0; cmd[n++] = IMG_W * 4;
	cmd[n++] = TB_HDR(TB_OP_DMA_READ, TB_DMA_2D_UNPACKED, TB_DMA_WORDS);
	cmd[n++] = 4; cmd[n++] = 4; cmd[n++] = IMG_W; cmd[n++] = IMG_H;
	cmd[n++] = sizeof(img); cmd[n++] = IMG_W * 4;
	submit_shm(dpy, ctx, shm.shmseg, CMD_AT, (uint32_t)n, DATA_AT,
		   2 * sizeof(img));
	XSync(dpy, False);
	check(last_error == 0, "SubmitShm of a DMA_WRITE and a DMA_READ");
	for (int i = 0; i < IMG_W * IMG_H; i++) {
		uint32_t v;

		memcpy(&v, data + sizeof(img) + 4 * i, 4);
		same = same && (v & 0xffffff) == (img[i] & 0xffffff);
	}
	check(same, "the DMA_READ put the written image into the segment");
	for (size_t i = 2 * sizeof(img); i < SEG_BYTES - DATA_AT; i++)
		untouched = untouched && data[i] == 0xa5;
	check(untouched, "nothing written past the declared data bytes");

	/* a DMA_READ whose rows run past numBytes: refused, nothing written */
	n = 0;
	cmd[n++] = TB_HDR(TB_OP_DMA_READ, TB_DMA_2D_UNPACKED, TB_DMA_WORDS);
	cmd[n++] = 0; cmd[n++] = 0; cmd[n++] = 64; cmd[n++] = 32;
	cmd[n++] = 0; cmd[n++] = 64 * 4;
	last_error = 0;
	submit_shm(dpy, ctx, shm.shmseg, CMD_AT, (uint32_t)n, DATA_AT, 1024);
	XSync(dpy, False);
	check(last_error == ext_error + Titan3DBadPacket && last_value == 0,
	      "a DMA_READ past the declared bytes -> BadPacket at offset 0");
	untouched = true;
	for (size_t i = 2 * sizeof(img); i < SEG_BYTES - DATA_AT; i++)
		untouched = untouched && data[i] == 0xa5;
	check(untouched, "... and the segment past them untouched");

	/* the same past the declared bytes but inside the server's own copy:
	 * 3D points are copied after the client's data, so a DMA_READ just
	 * past numBytes lands in that copy; it must be refused too */
	n = 0;
	memset(data, 0xa5, SEG_BYTES - DATA_AT);
	for (int i = 0; i < 64; i++) {
		uint32_t pt[3] = { (uint32_t)(i % 32) | (uint32_t)(i / 32) << 16,
				   0, 0x00ff00 };

		memcpy(data + 12 * i, pt, sizeof(pt));
	}
	cmd[n++] = TB_HDR(TB_OP_DMA_WRITE, TB_DMA_3D_PHYSICAL, TB_DMA_WORDS);
	cmd[n++] = 0; cmd[n++] = 0; cmd[n++] = 64; cmd[n++] = 1;
	cmd[n++] = 0; cmd[n++] = 12;
	cmd[n++] = TB_HDR(TB_OP_DMA_READ, TB_DMA_2D_UNPACKED, TB_DMA_WORDS);
	cmd[n++] = 0; cmd[n++] = 0; cmd[n++] = 16; cmd[n++] = 4;
	cmd[n++] = 768; cmd[n++] = 64;
	last_error = 0;
	submit_shm(dpy, ctx, shm.shmseg, CMD_AT, (uint32_t)n, DATA_AT, 768);
	XSync(dpy, False);
	check(last_error == ext_error + Titan3DBadPacket && last_value == 28,
	      "a DMA_READ into the server's copy of 3D points -> BadPacket at offset 28");
	untouched = true;
	for (size_t i = 768; i < SEG_BYTES - DATA_AT; i++)
		untouched = untouched && data[i] == 0xa5;
	check(untouched, "... and the segment past the declared bytes untouched");

	/* a command buffer past the segment's end */
	last_error = 0;
	submit_shm(dpy, ctx, shm.shmseg, SEG_BYTES - 8, 16, DATA_AT, 0);
	XSync(dpy, False);
	check(last_error == BadValue, "a command buffer past the segment -> BadValue");

	XShmDetach(dpy, &shm);
	XSync(dpy, False);
	shmdt(shm.shmaddr);
	check(XPending(dpy) >= 0 && XNoOp(dpy) && XSync(dpy, False) == 1,
	      "the server still answers");
	XCloseDisplay(dpy);
	printf("%d passed, %d failed\n", checks - failures, failures);
	return failures ? 1 : 0;
}

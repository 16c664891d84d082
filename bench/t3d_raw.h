/*
 * The TITAN-3D requests bench/t3d_bench needs to resubmit command buffers
 * it built once (the paper's "standalone" column): a context of its own,
 * Submit or SubmitShm of a prepared buffer, QueryFence and
 * GetContextStatistics, spoken directly (proto/titan3dproto.h) rather
 * than through libtitan3d, whose API builds packets from vertices only.
 */
#ifndef BENCH_T3D_RAW_H
#define BENCH_T3D_RAW_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include <X11/Xlib.h>

typedef struct t3d_raw t3d_raw;

/* A context on window win with the TITAN3D_BUFFER_BIT set 'buffers';
 * NULL with a message on stderr. cap_bytes bounds the largest command
 * buffer plus data buffer (the shared memory segment's size). */
t3d_raw *t3d_raw_open(Display *dpy, Window win, uint32_t buffers,
		      size_t cap_bytes);
void t3d_raw_close(t3d_raw *r); /* accepts NULL */
bool t3d_raw_uses_shm(const t3d_raw *r);

/* Places a command buffer and its data where t3d_raw_submit sends them
 * from (the shared segment, or a copy for Submit). false if too big. */
bool t3d_raw_load(t3d_raw *r, const uint32_t *cmd, size_t nwords,
		  const void *data, size_t nbytes);
/* Sends the loaded buffer once (no round trip). */
void t3d_raw_submit(t3d_raw *r);
/* Sends a FENCE packet and waits for its QueryFence: every buffer sent
 * before it has run. false if the fence came back wrong or an X error
 * was reported for the context since t3d_raw_open. */
bool t3d_raw_finish(t3d_raw *r);

/* The context's counters (enum titan3d_ctx_stat order, count of them in
 * *n); the last refused packet's message into msg. */
bool t3d_raw_stats(t3d_raw *r, uint64_t *out, int max, int *n, char *msg,
		   size_t msg_len);

#endif

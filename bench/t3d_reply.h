/*
 * A TITAN-3D reply with a body of counters (GetStatistics,
 * GetContextStatistics), read the way both benchmarks spoke the
 * protocol directly (bench/t3d_raw.c, bench/t3d_mp_bench.c).
 */
#ifndef BENCH_T3D_REPLY_H
#define BENCH_T3D_REPLY_H

#include <stdint.h>

#include <X11/Xlibint.h>

/* With the display locked and the request sent: the reply into *rep and
 * its body (rep->generic.length words) into a malloc'ed buffer the
 * caller frees; NULL when no reply came or out of memory (the body is
 * then skipped). Unlocks the display either way. */
uint32_t *t3d_reply_read(Display *dpy, xReply *rep);

#endif

/*
 * The rows of the paper's Table 1 (stand-alone column) and the §5
 * post-rendering copy as workloads for the board: shared by
 * bench/board_bench (host and model rates) and tests/unit/test_model.c
 * (the model held within 10% of the paper).
 */
#ifndef BENCH_TABLE1_H
#define BENCH_TABLE1_H

#include "titan/cmdbuf.h"

enum t1_row {
	T1_POLYLINE, T1_AALINE, T1_TRIANGLE, T1_QUAD, T1_SPHERE, T1_CLEAR,
	T1_POSTCOPY, T1_POSTCOPY_CLIP, T1_ROWS
};

struct t1_result {
	const char *name;  /* polyline, aaline, ... */
	const char *unit;  /* "vectors/s", "pixels/s", ... */
	double count;      /* primitives (or pixels) drawn */
	double host_s;     /* host seconds for the submission */
	double model_s;    /* the cycle model's seconds */
	double paper;      /* Table 1 / §5 rate */
};

/* Builds row 'row' with n primitives (frames for clear and the copies)
 * on a board of its own, runs it once and fills r. Returns false with a
 * message on stderr if the board rejected a packet. */
bool t1_run(enum t1_row row, int n, struct t1_result *r);

#endif

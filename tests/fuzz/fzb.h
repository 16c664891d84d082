/*
 * The board fuzzer's shared parts (tests/fuzz/fzb_*.c): an input is a byte
 * string; fzb_run decodes it into a board configuration and a program of
 * actions (packet submissions, quadrant alloc / free / pin, host access,
 * video advance) and runs the program on two boards, the fast path and the
 * reference path, that must agree on every submission's result and, at
 * the end, on pixel memory and statistics. The same bytes always make the
 * same program, so a saved input replays exactly. The random driver
 * (fzb_main.c) and the libFuzzer target (fzb_libfuzzer.c) both feed it.
 */
#ifndef FZB_H
#define FZB_H

#include <stddef.h>
#include <stdint.h>

#include "titan/board.h"
#include "titan/cmdbuf.h"

/* Reads bytes off an input; past its end every read is 0, so any byte
 * string is a complete program. */
typedef struct fzb_in {
	const uint8_t *p;
	size_t n, pos;
} fzb_in;

uint8_t fzb_u8(fzb_in *in);
uint32_t fzb_u32(fzb_in *in);
int fzb_done(const fzb_in *in);

/* One submission: a command buffer and its data buffer, fixed sizes (a
 * packet that does not fit is not appended). */
#define FZB_MAX_WORDS 2048
#define FZB_MAX_DATA 8192
typedef struct fzb_buf {
	uint32_t cmd[FZB_MAX_WORDS];
	size_t ncmd;
	uint8_t data[FZB_MAX_DATA];
	size_t ndata;
} fzb_buf;

/* Appends one packet to buf, chosen by the input at one of four levels
 * of randomness: 0 well formed with small in-range parameters, 1 right
 * opcode and length with parameters at the edges and random flags, 2 right
 * opcode with a lying length, 3 random words. mix (0..3, from the input's
 * first byte) sets how often levels 1-3 come: from 1 packet in 64 to
 * more than half; with FZB_SPHERES or'ed in, SPHERE packets are made
 * (the board has the sphere's tables). */
#define FZB_SPHERES 4
void fzb_packet(fzb_in *in, fzb_buf *buf, int mix);

typedef struct fzb_result {
	uint64_t packets;     /* packets submitted (to each board) */
	uint64_t ran;         /* of those, the ones before a refused one */
	uint64_t submits;
	uint64_t refused;     /* submissions the boards refused (both alike) */
	int mismatch;         /* 1: the two paths disagreed */
	char why[256];        /* the disagreement, named */
} fzb_result;

/* Runs one input; returns 0, or 1 with res->why set when the paths
 * disagree (a crash or hang is the caller's to notice). */
int fzb_run(const uint8_t *data, size_t size, fzb_result *res);

#endif

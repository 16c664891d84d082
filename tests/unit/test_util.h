/*
 * Shared helpers of the hwemu unit tests: a board with an rgba (and
 * optionally z) quadrant bound to the DST/SRC/Z registers, submission that
 * fails the test with the board's own message, and pixel peeks.
 */
#ifndef TEST_UTIL_H
#define TEST_UTIL_H

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include "titan/board.h"
#include "titan/cmdbuf.h"

typedef struct tu_env {
	tb_board *b;
	int rgba, z;
	tb_cmdbuf cb;
} tu_env;

void tu_open(tu_env *t, enum tb_path path, bool with_z);
void tu_close(tu_env *t);
/* flushes t->cb; fails the test with the status message on error */
void tu_run(tu_env *t);
/* flushes t->cb expecting error err; returns the status */
tb_status tu_run_fail(tu_env *t, enum tb_error err);
uint32_t tu_px(tu_env *t, int quad, int x, int y);
uint8_t tu_tag(tu_env *t, int quad, int x, int y);
/* fills the whole quadrant's data plane with a deterministic pattern by
 * DMA (so no fallback is counted) */
void tu_pattern(tu_env *t, int quad, uint32_t seed);
uint32_t tu_hash(uint32_t x);

#endif

/* An independent Bresenham (the classic decision-variable loop, the minor
 * step when d > 0, or d >= 0 with on_zero); returns the pixel count and
 * stores up to max pixels. */
int tu_bres_pixels(int x0, int y0, int x1, int y1, bool on_zero,
		   int (*out)[2], int max);
/* The same line as a TB_OP_LINE packet (the mapping of docs/isa.md). */
void tu_emit_bres_line(tb_cmdbuf *cb, int x0, int y0, int x1, int y1,
		       bool on_zero);
/* The same as a line of a LINE list (tb_emit_line_join). */
void tu_emit_bres_line_join(tb_cmdbuf *cb, int x0, int y0, int x1, int y1,
			    bool on_zero);
/* The same with a line style's bits (TB_LINE_STYLE_BITS, STYLE_DOUBLE). */
void tu_emit_bres_line_styled(tb_cmdbuf *cb, int x0, int y0, int x1, int y1,
			      bool on_zero, uint32_t style);
/* A triangle (n = 3) or convex quad (n = 4) through v[], interior positive
 * whatever the winding, bbox = the vertices' extent; r/g/b/z per vertex
 * (colours 0..255, z 32-bit) interpolated over the first three vertices. */
void tu_emit_poly(tb_cmdbuf *cb, int n, const int v[][2], uint32_t flags,
		  const int rgb[][3], const uint32_t *z);
/* The same in the ISA 2 layout (TB_POLY_EXT) with a mode word: attr[a][k]
 * is attribute a (r, g, b, z, a) at vertex k, already scaled. */
void tu_emit_poly_ext(tb_cmdbuf *cb, int n, const int v[][2], uint32_t flags,
		      uint32_t mode, const int64_t attr[5][3]);

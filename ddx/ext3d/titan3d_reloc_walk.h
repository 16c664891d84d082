/*
 * The walk over one client buffer, shared by the files of TITAN-3D's packet
 * checker (titan3d_reloc.c, titan3d_reloc_2d.c, titan3d_reloc_3d.c): its
 * state, the helpers every packet family uses, and one checker per family.
 * Each checker returns false when it refused the packet (reloc_refuse).
 */
#ifndef TITAN3D_RELOC_WALK_H
#define TITAN3D_RELOC_WALK_H

#include "titan/board.h"
#include "titan3d_reloc.h"

#define LINE_MAX_COUNT 65536u /* longer than any line inside a quadrant */
#define LINFN_BOUND_AB (INT64_C(1) << 50) /* the board's bounds, docs/isa.md */
#define LINFN_BOUND_C (INT64_C(1) << 61)

typedef struct walk {
	t3d_reloc *r;
	const t3d_target *t;
	t3d_regs *regs;
	const uint32_t *p; /* the packet */
	uint32_t len, offset;
	bool ok;
	uint8_t *swapped; /* per data word: already in host order */
	size_t nwords;
	size_t ndata;     /* the client's bytes (DMA_READ writes only those) */
} walk;

/* the first refused packet: its message, the walk stops */
bool reloc_refuse(walk *w, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
bool reloc_need(walk *w, uint32_t words);
bool reloc_check_size(walk *w, int32_t wd, int32_t ht);
bool reloc_buffer_ok(walk *w, uint32_t b, const char *what);
/* a depth test or write asks for a Z buffer the context may lack */
bool reloc_depth_ok(walk *w, bool uses_z);

/* output packets, each marked with the client offset it came from */
uint32_t *reloc_emit(walk *w, uint32_t op, uint32_t flags, uint32_t len);
uint32_t *reloc_emit_boxed(walk *w, uint32_t words, const int32_t out[4]);

/* whether the board clips by the window's Id (WINDOW_ID is the window's) */
bool reloc_by_id(const walk *w);

/* clip k of reloc_nclips(): a clip box of the window, or its extent */
int reloc_nclips(const walk *w);
t3d_rect reloc_clip(const walk *w, int k);
bool reloc_clip_rect(const walk *w, const t3d_rect *c, int32_t x, int32_t y,
		     int32_t wd, int32_t ht, int32_t out[4], int32_t *dx,
		     int32_t *dy);
bool reloc_clipped_box(const walk *w, int k, int32_t out[4], int32_t *dx,
		       int32_t *dy);

/* linear functions: int64 low word first; moved to the screen */
int64_t reloc_get64(const uint32_t *q);
void reloc_put64(uint32_t *q, int64_t v);
bool reloc_move_linfn(walk *w, const uint32_t *in, uint32_t *out, int k);

/* the data buffer: words to host order once; rows a DMA_READ fills */
void reloc_swap_words(walk *w, uint64_t off, uint64_t bytes);
void reloc_record_read(walk *w, uint32_t off, uint32_t bytes);

/* titan3d_reloc_2d.c */
bool reloc_op_rect(walk *w, uint32_t words);
bool reloc_op_spans(walk *w);
bool reloc_op_line(walk *w);
bool reloc_op_bitmap(walk *w);
bool reloc_op_dma(walk *w);
bool reloc_op_copy(walk *w);
bool reloc_op_fence(walk *w);

/* titan3d_reloc_3d.c */
bool reloc_op_polygon(walk *w, int nedges);
bool reloc_op_polyline(walk *w);
bool reloc_op_sphere(walk *w);
bool reloc_op_compute(walk *w);
bool reloc_op_table_load(walk *w);

#endif

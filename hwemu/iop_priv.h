/*
 * The IOP's internal interface (§3.1): the state of one packet being
 * parsed, the checks every decoder shares (iop_check.c), and the decoders
 * of each instruction family (iop_regs.c, iop_draw2d.c, iop_poly.c,
 * iop_dma.c), quadrant binding (iop_quad.c) and the parse / validate /
 * dispatch loop (iop.c). A decoder checks its packet completely and fills
 * struct tb_instr; nothing takes effect before every check passed.
 */
#ifndef HWEMU_IOP_PRIV_H
#define HWEMU_IOP_PRIV_H

#include "board_priv.h"

struct iop {
	tb_board *b;
	const uint32_t *p; /* parameter words (after the header) */
	uint32_t len;
	uint8_t *data;
	size_t ndata;
	tb_status *st;
	struct tb_instr in;
	enum tb_error err;
};

/* ---- iop_check.c: the checks shared by the decoders ---- */

/* Records err and "packet N (OP) at offset 0xK: <detail>"; returns false. */
bool iop_fail(struct iop *c, enum tb_error err, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
static inline int32_t iop_sword(const struct iop *c, int k)
{
	return (int32_t)c->p[k];
}
bool iop_check_len(struct iop *c, uint32_t want);
bool iop_check_flags(struct iop *c, uint32_t allowed);
/* n list rectangles of 4 words from packet word first, each inside the
 * quadrant and of size >= 0 ("list rectangle k" otherwise); the rows of
 * the non-empty ones in *ymin..*ymax (ymax < ymin when none). */
bool iop_check_rect_list(struct iop *c, uint32_t first, uint32_t n,
			 int *ymin, int *ymax);
bool iop_check_rect(struct iop *c, const char *what, int32_t x, int32_t y,
		    int32_t w, int32_t h, tb_rect *out);
bool iop_check_data(struct iop *c, const char *what, uint64_t offset,
		    uint64_t bytes);
/* The quadrant register r names an allocated quadrant. */
bool iop_check_quad(struct iop *c, enum tb_reg r);
const char *iop_reg_name(uint32_t r);

/* ---- decoders, one family per file ---- */

bool iop_decode_load_reg(struct iop *c); /* iop_regs.c */
bool iop_decode_fence(struct iop *c);
bool iop_decode_video(struct iop *c);
void iop_apply_load_reg(struct iop *c);
void iop_run_video(struct iop *c, struct tb_exec *e);

bool iop_decode_fill(struct iop *c); /* iop_draw2d.c */
bool iop_decode_spans(struct iop *c);
bool iop_decode_line(struct iop *c);
bool iop_decode_bitmap(struct iop *c);
bool iop_decode_copy(struct iop *c);
bool iop_decode_clear(struct iop *c);

bool iop_decode_poly(struct iop *c, int nedges); /* iop_poly.c */
tb_linfn iop_read_linfn(const struct iop *c, int k);
bool iop_linfn_ok(struct iop *c, const tb_linfn *f, const char *what);

bool iop_decode_dma(struct iop *c); /* iop_dma.c */
/* Cycles of the IOPs and S_bus bytes for the packet's pixel data. */
void iop_account_data(struct iop *c, const struct tb_exec *e);
void iop_rows(tb_board *b, int y, int h, uint64_t words);

bool iop_decode_polyline(struct iop *c); /* iop_polyline.c */
bool iop_decode_sphere(struct iop *c); /* iop_sphere.c */
bool iop_decode_compute(struct iop *c); /* iop_compute.c */
bool iop_compute_reads_source(const struct tb_instr *in);
bool iop_decode_table_load(struct iop *c); /* iop_tables.c */
bool iop_decode_pattern(struct iop *c);
/* Checks that every table the instruction reads is loaded, pages its
 * quadrant in (busy) and fills e->tab. */
bool iop_bind_tables(struct iop *c, struct tb_exec *e);

/* ---- iop_prefetch.c: the host's look-ahead ---- */

/* Prefetches the pixel memory rows of the packet at cmd[off] (a hint). */
void iop_prefetch_next(const tb_board *b, const uint32_t *cmd, size_t ncmd,
		       size_t off);

/* ---- iop_quad.c: pixel logic state and quadrant binding ---- */

void iop_setup_pl(const tb_board *b, const struct tb_instr *in,
		  struct tb_pl *pl);
/* Checks, pages in and marks busy every quadrant the instruction uses and
 * points the pixel logic at their planes. */
bool iop_bind_quads(struct iop *c, struct tb_exec *e);
/* Tells the video block which rows the instruction may write. */
void iop_damage(tb_board *b, const struct tb_instr *in,
		const struct tb_pl *pl);

#endif

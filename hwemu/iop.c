/*
 * The graphics IO processors (§3, §3.1, Figure 4): the parse / validate /
 * dispatch loop. The IOPs read the command buffer packet by packet, hand
 * each to its family's decoder, which checks it completely before any of
 * it takes effect (iop_regs.c, iop_draw2d.c, iop_poly.c, iop_dma.c), bind
 * the quadrants it uses (iop_quad.c), charge their cycles (every IOP
 * parses every packet for the broadcast; pixel data moves on the IOP of
 * its scan line), and run the instruction's PCE chain (pce.c) on the
 * rendering path (render_fast.c or render_ref.c). A malformed packet
 * stops the buffer with an error naming the packet, its opcode and
 * offset; the packets before it have run and the board stays usable.
 * Approximates: the S_bus and the pixel buses are not timed; an IOP cycle
 * is one 32-bit word parsed or moved.
 */
#include <stdio.h>
#include <string.h>

#include "iop_priv.h"
#include "render_composite.h"

static const char *const op_names[TB_OP_COUNT] = {
	"NOP", "LOAD_REG", "FILL_RECT", "SPANS", "LINE", "TRIANGLE", "QUAD",
	"BITMAP", "COPY_AREA", "DMA_WRITE", "DMA_READ", "CLEAR", "FENCE",
	"VIDEO", "TABLE_LOAD", "SPHERE", "COMPUTE", "POLYLINE", "PATTERN",
	"DIAG", "COMPOSITE"
};

static const char *const err_names[TB_ERR_COUNT] = {
	"OK", "OPCODE", "LENGTH", "COORD", "DATA_REF", "REGISTER",
	"QUADRANT", "PARAM", "TABLE"
};

const char *tb_opcode_name(uint32_t opcode)
{
	return opcode < TB_OP_COUNT ? op_names[opcode] : "UNKNOWN";
}

const char *tb_error_name(enum tb_error error)
{
	return (unsigned)error < TB_ERR_COUNT ? err_names[error] : "UNKNOWN";
}

static bool decode(struct iop *c)
{
	switch (c->in.op) {
	case TB_OP_NOP: return true;
	case TB_OP_LOAD_REG: return iop_decode_load_reg(c);
	case TB_OP_FILL_RECT: return iop_decode_fill(c);
	case TB_OP_SPANS: return iop_decode_spans(c);
	case TB_OP_LINE: return iop_decode_line(c);
	case TB_OP_TRIANGLE: return iop_decode_poly(c, 3);
	case TB_OP_QUAD: return iop_decode_poly(c, 4);
	case TB_OP_BITMAP: return iop_decode_bitmap(c);
	case TB_OP_COPY_AREA: return iop_decode_copy(c);
	case TB_OP_DMA_WRITE:
	case TB_OP_DMA_READ: return iop_decode_dma(c);
	case TB_OP_CLEAR: return iop_decode_clear(c);
	case TB_OP_FENCE: return iop_decode_fence(c);
	case TB_OP_VIDEO: return iop_decode_video(c);
	case TB_OP_TABLE_LOAD: return iop_decode_table_load(c);
	case TB_OP_PATTERN: return iop_decode_pattern(c);
	case TB_OP_POLYLINE: return iop_decode_polyline(c);
	case TB_OP_SPHERE: return iop_decode_sphere(c);
	case TB_OP_COMPUTE: return iop_decode_compute(c);
	case TB_OP_COMPOSITE: return iop_decode_composite(c);
	}
	if (c->in.op < TB_OP_COUNT)
		return iop_fail(c, TB_ERR_OPCODE, "%s is not implemented on "
				"this board revision",
				tb_opcode_name(c->in.op));
	return iop_fail(c, TB_ERR_OPCODE, "unknown opcode 0x%02x", c->in.op);
}

/* A PATTERN list: each rectangle as a PATTERN packet of the list's
 * style, array, offset and repeat (only those fields copied: the whole
 * instruction per rectangle would cost more than its pixels). */
static void run_pattern_list(struct tb_exec *e)
{
	const struct tb_instr *in = e->in;
	struct tb_instr one;
	one.op = in->op;
	one.flags = in->flags & ~TB_PATTERN_LIST;
	one.index = in->index;
	one.offset = in->offset;
	one.u.pattern = in->u.pattern;
	one.u.pattern.list = NULL;
	one.u.pattern.n = 1;
	e->in = &one;
	for (uint32_t k = 0; k < in->u.pattern.n; k++) {
		const uint32_t *w = in->u.pattern.list + 4 * (size_t)k;
		one.u.pattern.rect = (tb_rect){ (int)w[0], (int)w[1],
						(int)w[2], (int)w[3] };
		if (one.u.pattern.rect.w > 0 && one.u.pattern.rect.h > 0)
			e->b->impl->pattern(e);
	}
	e->in = in;
}

static void execute(struct iop *c, struct tb_exec *e)
{
	tb_board *b = c->b;
	const struct tb_render_impl *impl = b->impl;
	const struct tb_instr *in = &c->in;
	if (!(in->op == TB_OP_VIDEO && in->flags == TB_VIDEO_POST_COPY))
		pce_begin(e); /* the post copy runs its own chain */
	switch (in->op) {
	case TB_OP_LOAD_REG: iop_apply_load_reg(c); break;
	case TB_OP_FENCE: b->fence = in->u.seq; break;
	case TB_OP_VIDEO: iop_run_video(c, e); break;
	case TB_OP_FILL_RECT:
		if (in->flags & TB_FILL_LIST) {
			for (uint32_t k = 0; k < in->u.fill.n; k++) {
				tb_rect r;
				fill_list_item(in, k, &r);
				impl->fill(e, &r, b->reg[TB_REG_FG]);
			}
		} else {
			impl->fill(e, &in->u.rect, b->reg[TB_REG_FG]);
		}
		break;
	case TB_OP_CLEAR:
		impl->fill(e, &in->u.rect, b->reg[TB_REG_BG]);
		break;
	case TB_OP_SPANS: impl->spans(e); break;
	case TB_OP_LINE: impl->line(e); break;
	case TB_OP_TRIANGLE:
	case TB_OP_QUAD: impl->polygon(e); break;
	case TB_OP_BITMAP: impl->bitmap(e); break;
	case TB_OP_COPY_AREA: impl->copy(e); break;
	case TB_OP_DMA_WRITE: impl->dma_write(e); break;
	case TB_OP_DMA_READ: impl->dma_read(e); break;
	case TB_OP_TABLE_LOAD:
		impl->table_load(e);
		if (in->u.table.kind == TB_TABLE_PATTERN)
			pattern_note_load(b, in->u.table.slot);
		tables_register(b, in);
		break;
	case TB_OP_PATTERN:
		pattern_note_use(b, in->u.pattern.slot);
		if (in->u.pattern.list)
			run_pattern_list(e);
		else
			impl->pattern(e);
		break;
	case TB_OP_POLYLINE: impl->polyline(e); break;
	case TB_OP_SPHERE: impl->sphere(e); break;
	case TB_OP_COMPUTE:
		compute_prepare(e);
		impl->compute(e);
		compute_finish(e);
		break;
	case TB_OP_COMPOSITE: composite_run(e); break;
	}
}

/* LOAD_REG and FENCE: the register PCE alone, no quadrant, table or
 * damage, so run_packet's general steps come down to these counts, the
 * same ones (tests/unit/test_model.c pins them): the packet's words on
 * every IOP, the register PCE's set-up plus a cycle a word on every IPE,
 * and the model's time from those. A small X request is mostly register
 * loads, and the general steps were most of its cost. */
static void run_register_packet(struct iop *c)
{
	tb_board *b = c->b;
	tb_stats *st = &b->stats;
	uint64_t exec = pce_setup_cycles(TB_PCE_REGISTER) + (uint64_t)c->len;
	for (int j = 0; j < TB_NUM_IOPS; j++)
		st->iop_cycles[j] += c->len;
	st->pce_runs[TB_PCE_REGISTER]++;
	for (int i = 0; i < TB_NUM_IPES; i++)
		st->ipe_cycles[i] += exec;
	if (c->in.op == TB_OP_LOAD_REG)
		iop_apply_load_reg(c);
	else
		b->fence = c->in.u.seq;
	model_charge(b, exec, c->len, (uint64_t)c->len * 4, c->len);
	st->instructions[c->in.op]++;
	st->packets++;
}

static bool run_packet(struct iop *c)
{
	tb_board *b = c->b;
	if (!decode(c))
		return false;
	if (c->in.op == TB_OP_LOAD_REG || c->in.op == TB_OP_FENCE) {
		run_register_packet(c);
		return true;
	}
	struct tb_exec e = { .b = b, .in = &c->in, .data = c->data,
			     .wdata = c->data, .ndata = c->ndata,
			     .words = c->len };
	iop_setup_pl(b, &c->in, &e.pl);
	if (!iop_bind_quads(c, &e)) {
		pixmem_release_busy(&b->pm);
		return false;
	}
	pce_chain_for(b, &c->in, &e.pl, &e.chain);
	iop_damage(b, &c->in, &e.pl);
	struct model_snap ms;
	model_begin(b, &ms);
	iop_account_data(c, &e);
	execute(c, &e);
	model_end(b, &ms, c->len);
	pixmem_release_busy(&b->pm);
	b->stats.instructions[c->in.op]++;
	b->stats.packets++;
	return true;
}

bool tb_submit(tb_board *board, const uint32_t *cmd, size_t ncmd,
	       void *data, size_t ndata, tb_status *status)
{
	engine_sync(board); /* after the queued buffers (engine_thread.c) */
	return iop_run(board, cmd, ncmd, data, ndata, status);
}

bool iop_run(tb_board *board, const uint32_t *cmd, size_t ncmd, void *data,
	     size_t ndata, tb_status *status)
{
	struct iop c = { .b = board, .data = data, .ndata = data ? ndata : 0,
			 .st = status };
	if (status)
		memset(status, 0, sizeof(*status));
	board->busy = true;
	size_t off = 0;
	uint32_t index = 0;
	bool ok = true;
	while (off < ncmd) {
		uint32_t h = cmd[off];
		/* the operands are set by decode for what each opcode reads
		 * (no memset of the whole union: it was a fifth of the cost of
		 * a small packet) */
		c.in.op = TB_HDR_OP(h);
		c.in.flags = TB_HDR_FLAGS(h);
		c.in.index = index;
		c.in.offset = (uint32_t)off;
		c.len = TB_HDR_LEN(h);
		c.p = cmd + off + 1;
		c.err = TB_OK;
		if (c.len == 0)
			ok = iop_fail(&c, TB_ERR_LENGTH, "length 0");
		else if (c.len > ncmd - off)
			ok = iop_fail(&c, TB_ERR_LENGTH, "length %u runs past "
				      "the end of the %zu-word buffer", c.len,
				      ncmd);
		else {
			iop_prefetch_next(board, cmd, ncmd, off + c.len);
			ok = run_packet(&c);
		}
		if (!ok)
			break;
		off += c.len;
		index++;
		pce_service_refresh(board); /* a PCE boundary */
	}
	board->busy = false;
	if (!ok) {
		board->stats.errors++;
		if (status) {
			status->error = c.err;
			status->packet_index = c.in.index;
			status->offset = c.in.offset;
			status->opcode = c.in.op;
		}
		return false;
	}
	if (status) {
		/* the count is packet_index; no message (formatting one was
		 * a percent of a small synchronous RENDER request) */
		status->packet_index = index;
		status->offset = (uint32_t)off;
	}
	return true;
}

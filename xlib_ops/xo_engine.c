/*
 * The host side of the command buffer (§3: "a scene is constructed by
 * generating a sequence of instructions stored in a command buffer"):
 * register loads through a cache, submission, read-back by IOP DMA, and
 * the PrepareAccess/FinishAccess bracket around host fallbacks.
 * Approximates nothing; errors from the board are logged, never fatal.
 */
#include "xo_priv.h"

#include "os.h"

/* XO_FLUSH_ALWAYS=1 in the environment submits after every op, so that a
 * difference that depends on how ops share a command buffer shows. */
Bool xo_flush_always;

static void forget_regs(xo_engine *eng)
{
	eng->xo_regs_valid = 0;
}

void xo_invalidate_regs(xo_engine *eng)
{
	forget_regs(eng);
	/* other submitters may have loaded tables of their own */
	xo_pattern_forget(eng);
}

void xo_reg(xo_engine *eng, enum tb_reg reg, uint32_t value)
{
	uint32_t bit = 1u << reg;

	if ((eng->xo_regs_valid & bit) && eng->xo_regs[reg] == value)
		return;
	tb_emit_reg_join(&eng->cb, reg, value);
	eng->xo_regs[reg] = value;
	eng->xo_regs_valid |= bit;
}

/* After the buffer went to the board: its errors, and the registers
 * forgotten. */
static void after_queue(xo_engine *eng)
{
	tb_status st;

	unsigned bad = tb_queue_errors(eng->board, &st);
	if (bad) {
		eng->submit_errors += bad;
		ErrorF("Xtitan: engine rejected a command buffer: %s "
		       "(%s, %llu so far)\n", st.message,
		       tb_error_name(st.error),
		       (unsigned long long)eng->submit_errors);
	}
	/* Other submitters (TITAN-3D, colormaps) may load registers
	 * between our buffers (they call xo_invalidate_regs when they
	 * may have loaded tables too). */
	forget_regs(eng);
}

void xo_flush(xo_engine *eng)
{
	xo_wid_sync(eng); /* the monitor shows tags: they must be current */
	/* the board runs it on its engine thread while dix goes on (§3);
	 * a buffer it refused is reported by a later flush */
	if (eng->cb.ncmd != 0)
		tb_cmdbuf_queue(&eng->cb, eng->board);
	after_queue(eng);
}

void xo_maybe_flush(xo_engine *eng)
{
	if (xo_flush_always || eng->cb.ncmd > XO_FLUSH_CMD_WORDS ||
	    eng->cb.ndata > XO_FLUSH_DATA_BYTES) {
		xo_flush(eng);
		return;
	}
	/* the buffer goes to the board as soon as the board is idle and
	 * the buffer is worth waking it for, so that the board runs beside
	 * dix rather than after it: x11perf reads a pixel back (GetImage)
	 * every few hundred requests, and each read-back waited for the
	 * board to run the whole batch. Pending tag writes are left
	 * for the next op or flush, which batch them. */
	if (eng->xo_wids && eng->xo_wids->ndirty)
		return;
	if (tb_cmdbuf_offer(&eng->cb, eng->board))
		after_queue(eng);
}

void xo_prepare_access(xo_engine *eng)
{
	xo_reqstats_fallback();
	if (eng->xo_access_depth++ == 0) {
		xo_flush(eng);
		/* waits for the engine and counts the fallback */
		(void)tb_prepare_access(eng->board, eng->rgba_quad);
	}
}

void xo_finish_access(xo_engine *eng)
{
	if (--eng->xo_access_depth == 0)
		tb_finish_access(eng->board, eng->rgba_quad);
}

void xo_begin(xo_engine *eng)
{
	if (eng->xo_wids && eng->xo_wids->ndirty)
		xo_wid_sync(eng);
	xo_reg(eng, TB_REG_DST_QUAD, (uint32_t)eng->rgba_quad);
	xo_reg(eng, TB_REG_SRC_QUAD, (uint32_t)eng->rgba_quad);
	xo_reg(eng, TB_REG_WRITE_EN, TB_WE_DATA);
	xo_reg(eng, TB_REG_CLIP_MODE, TB_CLIP_NONE);
	xo_reg(eng, TB_REG_ZFUNC, TB_Z_ALWAYS);
}

void xo_load_gc(xo_engine *eng, GCPtr gc)
{
	FbGCPrivPtr fp = fbGetGCPrivate(gc);

	xo_begin(eng);
	xo_pattern_op(eng);

	xo_reg(eng, TB_REG_FG, (uint32_t)fp->fg);
	xo_reg(eng, TB_REG_BG, (uint32_t)fp->bg);
	xo_reg(eng, TB_REG_PLANEMASK, (uint32_t)fp->pm);
	xo_reg(eng, TB_REG_ROP, gc->alu);
}

void xo_load_fg(xo_engine *eng, uint32_t fg)
{
	xo_reg(eng, TB_REG_FG, fg);
}

Bool xo_read_rect(xo_engine *eng, int x, int y, int w, int h, void *dst,
		  uint32_t stride)
{
	uint32_t cmd[5 + TB_DMA_WORDS];
	size_t n = 0;
	tb_status st;

	if (w <= 0 || h <= 0)
		return TRUE;
	xo_flush(eng);
	/* both quadrant registers in one packet */
	cmd[n++] = TB_HDR(TB_OP_LOAD_REG, 0, 5);
	cmd[n++] = TB_REG_SRC_QUAD;
	cmd[n++] = (uint32_t)eng->rgba_quad;
	cmd[n++] = TB_REG_DST_QUAD;
	cmd[n++] = (uint32_t)eng->rgba_quad;
	cmd[n++] = TB_HDR(TB_OP_DMA_READ, TB_DMA_2D_UNPACKED, TB_DMA_WORDS);
	cmd[n++] = (uint32_t)x;
	cmd[n++] = (uint32_t)y;
	cmd[n++] = (uint32_t)w;
	cmd[n++] = (uint32_t)h;
	cmd[n++] = 0;
	cmd[n++] = stride;
	if (!tb_submit(eng->board, cmd, n, dst, (size_t)stride * (h - 1) +
		       (size_t)w * 4, &st)) {
		eng->submit_errors++;
		ErrorF("Xtitan: DMA read of %dx%d at %d,%d failed: %s\n", w, h,
		       x, y, st.message);
		return FALSE;
	}
	tb_wait(eng->board);
	return TRUE;
}

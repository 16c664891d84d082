/*
 * The video section (§3, §3.3, §5): the integrated timing generator raising
 * refresh events at the configured rate, the draw-to-display "post
 * rendering area copy", and the monitor image scanned from display
 * quadrant 0 through the RAMDACs, the display pixel's tag choosing the
 * window's colormap table. Approximates: time is host time handed in by
 * tb_video_advance (the first call sets the phase); events are serviced at
 * the next PCE boundary, which is at once because tb_submit runs each
 * packet to completion.
 */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "board_priv.h"

void video_init(struct tb_video *v, double hz)
{
	memset(v, 0, sizeof(*v));
	v->mhz = (uint32_t)llround(hz * 1000.0);
	v->post_quad = -1;
}

/* Boundaries are counted exactly: event k falls at start + k / rate. */
bool video_set_rate_mhz(struct tb_video *v, uint32_t mhz)
{
	if (mhz < 1000 || mhz > 240000)
		return false;
	if (v->started) {
		/* rebase the phase on the last boundary passed */
		unsigned __int128 ps = (unsigned __int128)v->count * 1000000000000ull;
		v->start_ns += (uint64_t)((ps + v->mhz - 1) / v->mhz);
		v->count = 0;
	}
	v->mhz = mhz;
	return true;
}

unsigned tb_video_advance(tb_board *board, uint64_t now_ns)
{
	struct tb_video *v = &board->video;
	if (!v->started) {
		v->started = true;
		v->start_ns = now_ns;
		return 0;
	}
	if (now_ns <= v->start_ns)
		return 0;
	unsigned __int128 e = (unsigned __int128)(now_ns - v->start_ns) * v->mhz;
	uint64_t total = (uint64_t)(e / 1000000000000ull);
	if (total <= v->count)
		return 0;
	uint64_t n = total - v->count;
	v->count = total;
	if (n > 0x7fffffff)
		n = 0x7fffffff;
	v->pending += (unsigned)n;
	if (!board->busy)
		pce_service_refresh(board);
	return (unsigned)n;
}

void tb_video_set_auto_post(tb_board *board, int src_quad, bool enable)
{
	board->video.auto_post = enable && pixmem_valid(&board->pm, src_quad);
	board->video.post_quad = src_quad;
}

uint64_t tb_video_frame_count(const tb_board *board)
{
	return board->video.frames;
}

void video_post_copy(tb_board *b, const struct tb_plane *src, int sx, int sy,
		     int dx, int dy, int w, int h, unsigned times)
{
	struct tb_plane disp = pixmem_display(&b->pm);
	for (int r = 0; r < h; r++) {
		size_t so = (size_t)(sy + r) * TB_QUAD_W + (size_t)sx;
		size_t d = (size_t)(dy + r) * TB_QUAD_W + (size_t)dx;
		memcpy(disp.data + d, src->data + so, (size_t)w * 4);
		memcpy(disp.tags + d, src->tags + so, (size_t)w);
	}
	struct tb_instr in = { .op = TB_OP_VIDEO, .flags = TB_VIDEO_POST_COPY };
	struct tb_exec e = { .b = b, .in = &in };
	e.pl.rop = TB_ROP_COPY;
	e.pl.pm = 0xffffffffu;
	e.pl.we_data = e.pl.we_tag = e.pl.any_write = true;
	pce_chain_for(b, &in, &e.pl, &e.chain);
	for (unsigned t = 0; t < times; t++) {
		pce_begin(&e);
		pce_account_rows(&e, dx, dy, w, h, true);
		pce_account_rect_written(&e, dx, dy, w, h);
	}
}

void tb_video_scanout(tb_board *board, uint32_t *out, size_t stride)
{
	struct tb_plane disp = pixmem_display(&board->pm);
	for (int y = 0; y < board->cfg.height; y++) {
		const uint32_t *d = disp.data + (size_t)y * TB_QUAD_W;
		const uint8_t *t = disp.tags + (size_t)y * TB_QUAD_W;
		uint32_t *o = out + (size_t)y * stride;
		for (int x = 0; x < board->cfg.width; x++)
			o[x] = ramdac_lookup(&board->dac, d[x], t[x]);
	}
}

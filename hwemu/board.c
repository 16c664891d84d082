/*
 * The board: creation from a configuration, the register file's reset
 * state, and teardown (§3, Figure 3). All state lives in struct tb_board,
 * so several boards coexist in one process (the paper allows two per
 * system). Buffers queued with tb_cmdbuf_queue run on the board's engine
 * thread (engine_thread.c); tb_wait waits for them.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "board_priv.h"

void tb_errorf(char *err, size_t errlen, const char *fmt, ...)
{
	if (!err || errlen == 0)
		return;
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(err, errlen, fmt, ap);
	va_end(ap);
}

void tb_config_defaults(tb_config *cfg)
{
	cfg->vram = TB_VRAM_256K;
	cfg->width = TB_QUAD_W;
	cfg->height = TB_QUAD_H;
	cfg->refresh_hz = 60.0;
	cfg->path = TB_PATH_FAST;
	/* pixman style: an environment switch proves the paths agree */
	const char *p = getenv("TITAN_PATH");
	if (p && strcmp(p, "reference") == 0)
		cfg->path = TB_PATH_REFERENCE;
	else if (p && *p && strcmp(p, "fast") != 0)
		fprintf(stderr, "hwemu: TITAN_PATH=%s is not a path "
			"(fast or reference); using fast\n", p);
}

static void regs_reset(uint32_t *reg)
{
	memset(reg, 0, sizeof(uint32_t) * TB_REG_COUNT);
	reg[TB_REG_PLANEMASK] = 0xffffffffu;
	reg[TB_REG_ROP] = TB_ROP_COPY;
	reg[TB_REG_ZFUNC] = TB_Z_ALWAYS;
	reg[TB_REG_CLIP_MODE] = TB_CLIP_NONE;
	reg[TB_REG_WRITE_EN] = TB_WE_DATA;
	reg[TB_REG_CLEAR_Z] = 0xffffffffu;
}

tb_board *tb_board_create(const tb_config *cfg, char *err, size_t errlen)
{
	tb_config def;
	if (!cfg) {
		tb_config_defaults(&def);
		cfg = &def;
	}
	if (cfg->vram != TB_VRAM_256K && cfg->vram != TB_VRAM_1M) {
		tb_errorf(err, errlen, "unknown VRAM configuration %d",
			  (int)cfg->vram);
		return NULL;
	}
	if (cfg->width < 1 || cfg->height < 1 || cfg->width > TB_QUAD_W ||
	    cfg->height > TB_QUAD_H) {
		tb_errorf(err, errlen, "display %dx%d exceeds the board's "
			  "%dx%d quadrant", cfg->width, cfg->height,
			  TB_QUAD_W, TB_QUAD_H);
		return NULL;
	}
	if (!(cfg->refresh_hz >= 1.0 && cfg->refresh_hz <= 240.0)) {
		tb_errorf(err, errlen, "refresh rate %g Hz outside 1..240 Hz",
			  cfg->refresh_hz);
		return NULL;
	}
	if (cfg->path != TB_PATH_FAST && cfg->path != TB_PATH_REFERENCE) {
		tb_errorf(err, errlen, "unknown rendering path %d",
			  (int)cfg->path);
		return NULL;
	}
	tb_board *b = calloc(1, sizeof(*b));
	if (!b) {
		tb_errorf(err, errlen, "out of memory for the board");
		return NULL;
	}
	b->cfg = *cfg;
	b->impl = cfg->path == TB_PATH_REFERENCE ? &tb_render_ref
						 : &tb_render_fast;
	if (!pixmem_init(&b->pm, cfg->vram, err, errlen)) {
		free(b);
		return NULL;
	}
	if (!engine_init(b, err, errlen)) {
		pixmem_fini(&b->pm);
		free(b);
		return NULL;
	}
	regs_reset(b->reg);
	ramdac_init(&b->dac);
	video_init(&b->video, cfg->refresh_hz);
	return b;
}

void tb_board_destroy(tb_board *board)
{
	if (!board)
		return;
	engine_fini(board);
	pixmem_fini(&board->pm);
	free(board);
}

const tb_config *tb_board_config(const tb_board *board)
{
	return &board->cfg;
}

uint32_t tb_fence_value(const tb_board *board)
{
	engine_sync(board);
	return board->fence;
}

void tb_wait(tb_board *board)
{
	engine_sync(board);
	/* refresh events raised meanwhile are serviced now (board idle) */
	pce_service_refresh(board);
}

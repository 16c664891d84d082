/*
 * The compute phase (§2.4: "a graphic operation applies to all pixels of
 * the active scene bounding-box"): COMPUTE's per-pixel kernel. It fetches
 * the source (SRC_QUAD, system memory through the IOP's DMA, or the FG
 * register), applies the operation (compositing.c, ipe_mac.c,
 * multipass.c) to the destination word, and writes the result through
 * the pixel logic (clip mask and plane mask; the operation takes the
 * raster op's place). A SRC_QUAD source is read in full before the phase
 * writes (the IOP fifo's copy, as for COPY_AREA). Exact.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "board_priv.h"

void compute_prepare(struct tb_exec *e)
{
	const struct tb_instr *in = e->in;
	const tb_rect *r = &in->u.compute.rect;
	e->csrc = NULL;
	if (in->u.compute.src != TB_SRC_QUAD || !e->pl.src || r->w <= 0 ||
	    r->h <= 0)
		return;
	e->csrc = malloc((size_t)r->w * (size_t)r->h * 4);
	if (!e->csrc) {
		fprintf(stderr, "hwemu: out of memory for a COMPUTE source\n");
		abort();
	}
	for (int row = 0; row < r->h; row++)
		memcpy(e->csrc + (size_t)row * (size_t)r->w,
		       e->pl.src + (size_t)(in->u.compute.a1 + (uint32_t)row) *
					   TB_QUAD_W + in->u.compute.a0,
		       (size_t)r->w * 4);
}

void compute_finish(struct tb_exec *e)
{
	free(e->csrc);
	e->csrc = NULL;
}

static uint32_t source(const struct tb_exec *e, int x, int y)
{
	const struct tb_instr *in = e->in;
	const tb_rect *r = &in->u.compute.rect;
	int c = x - r->x, row = y - r->y;
	switch (in->u.compute.src) {
	case TB_SRC_QUAD:
		return e->csrc[(size_t)row * (size_t)r->w + (size_t)c];
	case TB_SRC_DATA:
		return dma_load32(e->data + in->u.compute.a0 +
				  (size_t)row * in->u.compute.a1 +
				  (size_t)c * 4);
	default:
		return e->b->reg[TB_REG_FG];
	}
}

bool compute_pixel(struct tb_exec *e, int x, int y)
{
	const struct tb_instr *in = e->in;
	size_t i = (size_t)y * TB_QUAD_W + (size_t)x;
	uint32_t arg = in->u.compute.arg, v;
	switch (in->flags) {
	case TB_COMPUTE_MAC:
		mac_accumulate(&e->buildup[i], &e->buildup2[i], arg,
			       source(e, x, y));
		return true;
	case TB_COMPUTE_NORMALISE:
		v = mac_normalise(e->buildup[i], e->buildup2[i]);
		break;
	case TB_COMPUTE_COMPOSITE:
		v = pd_composite(arg, source(e, x, y), e->pl.dst[i]);
		break;
	case TB_COMPUTE_MULTIPLY:
		v = px_multiply(source(e, x, y), e->pl.dst[i]);
		break;
	case TB_COMPUTE_ADD:
		v = px_add(source(e, x, y), e->pl.dst[i]);
		break;
	case TB_COMPUTE_MAX:
		v = px_max(source(e, x, y), e->pl.dst[i]);
		break;
	case TB_COMPUTE_ATTENUATE:
		v = pass_attenuate(e->pl.dst[i], arg);
		break;
	default: { /* CSG retain / remove */
		uint32_t d = e->pl.dst[i];
		bool flag = (d >> 24 & 1) != 0;
		bool kill = in->flags == TB_COMPUTE_CSG_RETAIN ? !flag : flag;
		v = (kill ? e->b->reg[TB_REG_BG] : d) & ~0x1000000u;
		bool w = pl_pixel(&e->pl, x, y, v, 0, 0);
		if (w && kill && e->pl.z)
			e->pl.z[i] = e->b->reg[TB_REG_CLEAR_Z];
		return w;
	}
	}
	return pl_pixel(&e->pl, x, y, v, 0, 0);
}

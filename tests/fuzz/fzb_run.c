/*
 * The board fuzzer's executor: decodes an input into a program (fzb.h)
 * and runs it on two boards of one VRAM configuration, the fast and the
 * reference path, action by action: submissions of up to 32 packets,
 * quadrant alloc / free / pin / unpin (so paging runs), host access with
 * host writes, video advance and auto post copy. Every action's result
 * must agree between the paths; at the end so must every allocated
 * quadrant's data and tags, the statistics, the fence and the monitor
 * image. Host time advances by at most 50 ms a step unless the
 * environment sets FZB_CLOCK_JUMPS=1 (then any 64-bit jump, issue 12's
 * refresh catch-up). FZB_VERBOSE set prints why each refused submission
 * was refused.
 * The input's first byte is the configuration: bit 0 VRAM 1M (else
 * 256K), bit 1 the screen's quadrant 0 pinned, bit 2 auto post copy of
 * quadrant 0, bits 3-4 the mix of malformed packets (fzb_packet), bit 5
 * the sphere's tables loaded.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fzb.h"

#define MAX_ACTIONS 1024
#define MAX_QUADS 34 /* ids tried: -1 .. 32 */

typedef struct pair {
	tb_board *b[2];
	fzb_result *res;
	uint64_t now;
	int clock_jumps;
	int mix; /* fzb_packet's mix: malformed share 0..3, FZB_SPHERES */
	int verbose;
} pair;

__attribute__((format(printf, 2, 3)))
static int fail(pair *p, const char *fmt, ...)
{
	va_list ap;

	if (!p->res->mismatch) {
		p->res->mismatch = 1;
		va_start(ap, fmt);
		vsnprintf(p->res->why, sizeof p->res->why, fmt, ap);
		va_end(ap);
	}
	return 1;
}

static int same(pair *p, const char *what, long long x, long long y)
{
	if (x == y)
		return 0;
	return fail(p, "%s: fast path %lld, reference path %lld", what, x, y);
}

static int act_submit(pair *p, fzb_in *in)
{
	static fzb_buf buf;
	static uint8_t data[2][FZB_MAX_DATA];
	tb_status st[2];
	bool ok[2];
	int n = 1 + fzb_u8(in) % 32;

	buf.ncmd = 0;
	buf.ndata = fzb_u8(in) % 64;
	for (size_t i = 0; i < buf.ndata; i++)
		buf.data[i] = fzb_u8(in);
	for (int i = 0; i < n; i++)
		fzb_packet(in, &buf, p->mix);
	for (int k = 0; k < 2; k++) {
		memcpy(data[k], buf.data, buf.ndata);
		memset(&st[k], 0, sizeof st[k]);
		ok[k] = tb_submit(p->b[k], buf.cmd, buf.ncmd, data[k],
				  buf.ndata, &st[k]);
	}
	p->res->packets += (uint64_t)n;
	p->res->ran += ok[0] ? (uint64_t)n : st[0].packet_index;
	p->res->submits++;
	p->res->refused += !ok[0];
	if (!ok[0] && p->verbose)
		fprintf(stderr, "fzb: submission %llu refused: %s\n",
			(unsigned long long)p->res->submits, st[0].message);
	if (same(p, "tb_submit result", ok[0], ok[1]))
		return 1;
	if (!ok[0] && (same(p, "status.error", st[0].error, st[1].error) ||
		       same(p, "status.packet_index", st[0].packet_index,
			    st[1].packet_index)))
		return 1;
	if (!ok[0] && strcmp(st[0].message, st[1].message))
		return fail(p, "status.message: fast \"%s\", reference \"%s\"",
			    st[0].message, st[1].message);
	if (memcmp(data[0], data[1], buf.ndata))
		return fail(p, "data buffer after DMA_READ differs (%zu "
			       "bytes)", buf.ndata);
	return 0;
}

static int act_quadrant(pair *p, fzb_in *in, uint8_t a)
{
	int q = (int)(fzb_u8(in) % MAX_QUADS) - 1;
	int r[2];

	if (a < 200) {
		int use = fzb_u8(in) % (TB_QUAD_USE_COUNT + 1);

		for (int k = 0; k < 2; k++)
			r[k] = tb_quadrant_alloc(p->b[k], (enum tb_quad_use)use,
						 q, NULL, 0);
		return same(p, "tb_quadrant_alloc", r[0], r[1]);
	}
	if (a < 212) {
		for (int k = 0; k < 2; k++)
			tb_quadrant_free(p->b[k], q);
		return 0;
	}
	for (int k = 0; k < 2; k++)
		r[k] = tb_quadrant_pin(p->b[k], q, a & 1);
	return same(p, "tb_quadrant_pin", r[0], r[1]);
}

/* tb_prepare_access, a few host writes, tb_finish_access */
static int act_access(pair *p, fzb_in *in)
{
	int q = (int)(fzb_u8(in) % MAX_QUADS) - 1;
	uint32_t *d[2];
	int nw = fzb_u8(in) % 8;

	for (int k = 0; k < 2; k++)
		d[k] = tb_prepare_access(p->b[k], q);
	if (same(p, "tb_prepare_access returned NULL", !d[0], !d[1]))
		return 1;
	for (int i = 0; i < nw; i++) {
		uint32_t at = fzb_u32(in) % (TB_QUAD_W * TB_QUAD_H);
		uint32_t v = fzb_u32(in);

		for (int k = 0; k < 2 && d[0]; k++)
			d[k][at] = v;
	}
	for (int k = 0; k < 2; k++)
		tb_finish_access(p->b[k], q);
	return 0;
}

static int act_video(pair *p, fzb_in *in, uint8_t a)
{
	unsigned r[2];

	if (a >= 250) {
		int q = (int)(fzb_u8(in) % MAX_QUADS) - 1;
		bool on = fzb_u8(in) & 1;

		for (int k = 0; k < 2; k++)
			tb_video_set_auto_post(p->b[k], q, on);
		return 0;
	}
	if (p->clock_jumps && fzb_u8(in) == 0)
		p->now += (uint64_t)fzb_u32(in) << 32 | fzb_u32(in);
	else
		p->now += fzb_u32(in) % 50000000u;
	for (int k = 0; k < 2; k++)
		r[k] = tb_video_advance(p->b[k], p->now);
	return same(p, "tb_video_advance events", r[0], r[1]);
}

/* one group of counters: the first that differs, named by group[index] */
static int same_counters(pair *p, const char *group, const uint64_t *a,
			 const uint64_t *b, int n)
{
	char what[64];

	for (int i = 0; i < n; i++) {
		if (a[i] == b[i])
			continue;
		snprintf(what, sizeof what, "stats.%s[%d]", group, i);
		return same(p, what, (long long)a[i], (long long)b[i]);
	}
	return 0;
}

static int compare_stats(pair *p)
{
	tb_stats s[2];

	tb_stats_get(p->b[0], &s[0]);
	tb_stats_get(p->b[1], &s[1]);
	return same_counters(p, "packets", &s[0].packets, &s[1].packets, 1) ||
	       same_counters(p, "errors", &s[0].errors, &s[1].errors, 1) ||
	       same_counters(p, "instructions (by opcode)", s[0].instructions,
			     s[1].instructions, TB_OP_COUNT) ||
	       same_counters(p, "pce_runs (enum tb_pce)", s[0].pce_runs,
			     s[1].pce_runs, TB_PCE_COUNT) ||
	       same_counters(p, "ipe_pixels", s[0].ipe_pixels,
			     s[1].ipe_pixels, TB_NUM_IPES) ||
	       same_counters(p, "ipe_cycles", s[0].ipe_cycles,
			     s[1].ipe_cycles, TB_NUM_IPES) ||
	       same_counters(p, "iop_cycles", s[0].iop_cycles,
			     s[1].iop_cycles, TB_NUM_IOPS) ||
	       same_counters(p, "dma_bytes_in", &s[0].dma_bytes_in,
			     &s[1].dma_bytes_in, 1) ||
	       same_counters(p, "dma_bytes_out", &s[0].dma_bytes_out,
			     &s[1].dma_bytes_out, 1) ||
	       same_counters(p, "page_ins", &s[0].page_ins, &s[1].page_ins, 1) ||
	       same_counters(p, "page_outs", &s[0].page_outs,
			     &s[1].page_outs, 1) ||
	       same_counters(p, "refresh_events", &s[0].refresh_events,
			     &s[1].refresh_events, 1) ||
	       same_counters(p, "fallbacks", &s[0].fallbacks,
			     &s[1].fallbacks, 1);
}

static int compare_planes(pair *p, int q)
{
	const uint32_t *d[2];
	const uint8_t *t[2];
	char what[64];

	for (int k = 0; k < 2; k++) {
		d[k] = tb_quadrant_data(p->b[k], q);
		t[k] = tb_quadrant_tags(p->b[k], q);
	}
	snprintf(what, sizeof what, "quadrant %d allocated", q);
	if (same(p, what, !!d[0], !!d[1]) || !d[0])
		return !!d[0] != !!d[1];
	for (size_t i = 0; i < (size_t)TB_QUAD_W * TB_QUAD_H; i++) {
		if (d[0][i] == d[1][i] && t[0][i] == t[1][i])
			continue;
		snprintf(what, sizeof what, "quadrant %d pixel (%zu,%zu)%s", q,
			 i % TB_QUAD_W, i / TB_QUAD_W,
			 d[0][i] != d[1][i] ? "" : " tag");
		return d[0][i] != d[1][i] ? same(p, what, d[0][i], d[1][i])
					  : same(p, what, t[0][i], t[1][i]);
	}
	return 0;
}

static int compare_end(pair *p)
{
	static uint32_t mon[2][TB_QUAD_W * TB_QUAD_H];

	if (compare_stats(p) ||
	    same(p, "tb_fence_value", tb_fence_value(p->b[0]),
		 tb_fence_value(p->b[1])))
		return 1;
	for (int q = 0; q < MAX_QUADS - 2; q++)
		if (compare_planes(p, q))
			return 1;
	for (int k = 0; k < 2; k++)
		tb_video_scanout(p->b[k], mon[k], TB_QUAD_W);
	if (memcmp(mon[0], mon[1], sizeof mon[0]))
		return fail(p, "monitor image differs");
	return 0;
}

static int run_actions(pair *p, fzb_in *in)
{
	for (int i = 0; i < MAX_ACTIONS && !fzb_done(in); i++) {
		uint8_t a = fzb_u8(in);
		int bad;

		if (a < 176)
			bad = act_submit(p, in);
		else if (a < 224)
			bad = act_quadrant(p, in, a);
		else if (a < 236)
			bad = act_access(p, in);
		else
			bad = act_video(p, in, a);
		if (bad)
			return 1;
	}
	return compare_end(p);
}

/* Quadrants 1-4 beside the screen's 0: depth (named by Z_QUAD), tables
 * (pattern slot 0 at the bottom right; with 'spheres' also the square
 * root and shading slot 0 beside it and XY2 over the whole quadrant, whose
 * 1.3 M pixels cost more than the rest of a typical input), and two
 * buildup quadrants (BUILDUP_QUAD, BUILDUP2_QUAD). */
static bool setup_quadrants(tb_board *b, bool spheres, char *err,
			    size_t errlen)
{
	/* pattern slot 0 (32 x 32), then the square root and shading tables
	 * (64 x 64 each, 16-bit entries) */
	static uint32_t data[32 * 32 + 2 * 4096];
	const uint32_t cmd[] = {
		TB_HDR(TB_OP_LOAD_REG, 0, 7), TB_REG_Z_QUAD, 1,
		TB_REG_BUILDUP_QUAD, 3, TB_REG_BUILDUP2_QUAD, 4,
		TB_HDR(TB_OP_TABLE_LOAD, TB_TABLE_PATTERN, TB_TABLE_LOAD_WORDS),
		0, 2, TB_QUAD_W - 32, TB_QUAD_H - 32, 0,
		/* the sphere's tables: from here on only with 'spheres' */
		TB_HDR(TB_OP_TABLE_LOAD, TB_TABLE_SQRT, TB_TABLE_LOAD_WORDS),
		0, 2, TB_QUAD_W - 160, TB_QUAD_H - 64, 4 * 32 * 32,
		TB_HDR(TB_OP_TABLE_LOAD, TB_TABLE_SHADING, TB_TABLE_LOAD_WORDS),
		0, 2, TB_QUAD_W - 224, TB_QUAD_H - 64, 4 * (32 * 32 + 4096),
		TB_HDR(TB_OP_TABLE_LOAD, TB_TABLE_XY2, TB_TABLE_LOAD_WORDS),
		0, 2, 0, 0, 0,
	};
	size_t ncmd = spheres ? sizeof cmd / sizeof cmd[0] : 7 + 6;
	tb_status st;

	for (uint32_t i = 0; i < 32 * 32; i++)
		data[i] = i * 2654435761u;
	for (uint32_t i = 0; i < 4096; i++) {
		data[32 * 32 + i] = (uint32_t)(sqrt((double)i / 4095) * 65535);
		data[32 * 32 + 4096 + i] = i * 16;
	}
	if (tb_quadrant_alloc(b, TB_QUAD_Z, 0, err, errlen) != 1 ||
	    tb_quadrant_alloc(b, TB_QUAD_TABLE, -1, err, errlen) != 2 ||
	    tb_quadrant_alloc(b, TB_QUAD_BUILDUP, -1, err, errlen) != 3 ||
	    tb_quadrant_alloc(b, TB_QUAD_BUILDUP, -1, err, errlen) != 4)
		return false;
	if (!tb_submit(b, cmd, ncmd, data, sizeof data, &st)) {
		snprintf(err, errlen, "%.120s", st.message);
		return false;
	}
	return true;
}

int fzb_run(const uint8_t *data, size_t size, fzb_result *res)
{
	fzb_in in = { data, size, 0 };
	const char *cj = getenv("FZB_CLOCK_JUMPS");
	uint8_t cfgbyte = fzb_u8(&in);
	pair p = { { NULL, NULL }, res, 0, cj && !strcmp(cj, "1"),
		   ((cfgbyte >> 3) & 3) | (cfgbyte & 0x20 ? FZB_SPHERES : 0),
		   getenv("FZB_VERBOSE") != NULL };
	int bad;

	memset(res, 0, sizeof *res);
	for (int k = 0; k < 2; k++) {
		tb_config cfg;
		char err[160];

		tb_config_defaults(&cfg);
		cfg.vram = cfgbyte & 1 ? TB_VRAM_1M : TB_VRAM_256K;
		cfg.path = k ? TB_PATH_REFERENCE : TB_PATH_FAST;
		p.b[k] = tb_board_create(&cfg, err, sizeof err);
		if (!p.b[k]) {
			fprintf(stderr, "fzb: tb_board_create: %s\n", err);
			abort();
		}
		/* the screen's quadrant, as the DDX has it: id 0, pinned */
		if (tb_quadrant_alloc(p.b[k], TB_QUAD_RGBA, -1, err,
				      sizeof err) != 0 ||
		    ((cfgbyte & 2) && !tb_quadrant_pin(p.b[k], 0, true))) {
			fprintf(stderr, "fzb: first quadrant: %s\n", err);
			abort();
		}
		if (cfgbyte & 4)
			tb_video_set_auto_post(p.b[k], 0, true);
		if (!setup_quadrants(p.b[k], cfgbyte & 0x20, err, sizeof err)) {
			fprintf(stderr, "fzb: setting up the quadrants: %s\n", err);
			abort();
		}
	}
	bad = run_actions(&p, &in);
	for (int k = 0; k < 2; k++)
		tb_board_destroy(p.b[k]);
	return bad;
}

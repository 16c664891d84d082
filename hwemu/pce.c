/*
 * PCE control (§3.3, Figure 7): every instruction is broken into pixel
 * control executables run through the six-stage pipeline adjustment ->
 * scan (+ attribute scan) -> draw_compute -> compositing -> patterning ->
 * memory_op, each stage looped (per pixel) or bypassed. The table below
 * gives, per instruction and options, the explicit PCE chain; each PCE has
 * a cycle cost, split into a once-per-instruction part that every IPE pays
 * (the instruction is broadcast to all twenty) and per-pixel parts paid by
 * the IPE that owns the pixel: per pixel scanned (the scan and attribute
 * stages) and per pixel drawn (the later stages). Video refresh events are
 * serviced at PCE boundaries by the refresh PCE.
 *
 * How the costs were derived is docs/cycle-model.md: per memory
 * mechanism (a page-mode write 2 cycles, a read 2, a read-modify-write 5
 * with the bus turnaround, a table read outside page mode 4, a MAC
 * multiply 1 per channel), one cycle per packet word each IPE parses in
 * broadcast mode, and small fixed set-ups per PCE. The board's time for a
 * packet (cycle_model.c) is the largest of the busiest IPE's cycles, the
 * pixel buses' and the S_bus's transfer times, as the two-deep
 * instruction queue overlaps them; bench/board_bench --table1 and
 * tests/unit/test_model.c hold Table 1 within 10%.
 * Approximates: stage overlap inside an IPE is folded into the per-pixel
 * figures; there is no simulated clock, only counts.
 */
#include "board_priv.h"

enum pce_stage {
	STAGE_ADJUST, STAGE_SCAN, STAGE_ATTR_SCAN, STAGE_DRAW_COMPUTE,
	STAGE_COMPOSITE, STAGE_PATTERN, STAGE_MEMOP, STAGE_CONTROL
};

static const struct {
	const char *name;
	enum pce_stage stage;
	uint16_t setup, per_scan, per_draw;
} pce_info[TB_PCE_COUNT] = {
	[TB_PCE_ADJUST_ID] = { "adjust_id", STAGE_ADJUST, 12, 0, 0 },
	[TB_PCE_SCAN_STAIRCASE] = { "scan_staircase", STAGE_SCAN, 12, 4, 0 },
	[TB_PCE_SCAN_BIDIRECT] = { "scan_bidirect", STAGE_SCAN, 24, 1, 0 },
	[TB_PCE_SCAN_LINE] = { "scan_line", STAGE_SCAN, 8, 1, 0 },
	[TB_PCE_ATTR_SCAN] = { "attr_scan", STAGE_ATTR_SCAN, 6, 1, 0 },
	[TB_PCE_DRAW_FLAT] = { "draw_flat", STAGE_DRAW_COMPUTE, 4, 0, 1 },
	[TB_PCE_DRAW_SHADED] = { "draw_shaded", STAGE_DRAW_COMPUTE, 8, 0, 2 },
	[TB_PCE_DRAW_COPY] = { "draw_copy", STAGE_DRAW_COMPUTE, 4, 0, 2 },
	[TB_PCE_DRAW_DMA] = { "draw_dma", STAGE_DRAW_COMPUTE, 4, 0, 2 },
	[TB_PCE_COMPOSITE] = { "composite", STAGE_COMPOSITE, 8, 0, 4 },
	[TB_PCE_PATTERN_STIPPLE] = { "pattern_stipple", STAGE_PATTERN, 6, 1,
				     0 },
	[TB_PCE_MEMOP_WRITE] = { "memop_write", STAGE_MEMOP, 2, 0, 2 },
	[TB_PCE_MEMOP_RMW] = { "memop_rmw", STAGE_MEMOP, 2, 0, 5 },
	[TB_PCE_MEMOP_ZTEST] = { "memop_ztest", STAGE_MEMOP, 2, 0, 4 },
	[TB_PCE_MEMOP_READ] = { "memop_read", STAGE_MEMOP, 2, 0, 3 },
	[TB_PCE_MEMOP_FLASH] = { "memop_flash", STAGE_MEMOP, 2, 0, 2 },
	[TB_PCE_VIDEO_REFRESH] = { "video_refresh", STAGE_CONTROL, 40, 0, 0 },
	[TB_PCE_REGISTER] = { "register", STAGE_CONTROL, 2, 0, 0 },
	/* ISA version 2 */
	[TB_PCE_TABLE_GEN] = { "table_gen", STAGE_DRAW_COMPUTE, 4, 0, 2 },
	[TB_PCE_PATTERN_TILE] = { "pattern_tile", STAGE_PATTERN, 6, 2, 0 },
	[TB_PCE_DRAW_PSEUDO] = { "draw_pseudo", STAGE_DRAW_COMPUTE, 8, 0, 6 },
	[TB_PCE_DRAW_TEXTURE] = { "draw_texture", STAGE_DRAW_COMPUTE, 8, 0,
				  12 },
	[TB_PCE_DRAW_LOOKUP2D] = { "draw_lookup2d", STAGE_DRAW_COMPUTE, 8, 0,
				   6 },
	[TB_PCE_DRAW_DEPTHCUE] = { "draw_depthcue", STAGE_DRAW_COMPUTE, 4, 0,
				   7 },
	[TB_PCE_DRAW_AALINE] = { "draw_aaline", STAGE_DRAW_COMPUTE, 40, 0, 10 },
	[TB_PCE_DRAW_SPHERE] = { "draw_sphere", STAGE_DRAW_COMPUTE, 8, 0, 14 },
	[TB_PCE_COMPUTE_MAC] = { "compute_mac", STAGE_DRAW_COMPUTE, 8, 0, 10 },
	[TB_PCE_COMPUTE_PASS] = { "compute_pass", STAGE_DRAW_COMPUTE, 4, 0, 1 },
	[TB_PCE_ATTR_TABLE] = { "attr_table", STAGE_ATTR_SCAN, 4, 4, 0 },
};

uint32_t pce_setup_cycles(enum tb_pce pce)
{
	return pce_info[pce].setup;
}

const char *tb_pce_name(enum tb_pce pce)
{
	if ((int)pce < 0 || pce >= TB_PCE_COUNT)
		return "unknown";
	return pce_info[pce].name;
}

static void chain_add(struct tb_pce_chain *c, enum tb_pce p)
{
	if (c->n < TB_PCE_CHAIN_MAX)
		c->pce[c->n++] = p;
	c->setup += pce_info[p].setup;
	c->per_scan += pce_info[p].per_scan;
	c->per_draw += pce_info[p].per_draw;
}

/* memory_op: a plain (page-mode) write unless the pixel logic must read
 * the destination word (raster op on d, partial plane mask, clip tag). */
static enum tb_pce memop_for(const struct tb_pl *pl)
{
	bool reads_dst = pl->rop != TB_ROP_CLEAR && pl->rop != TB_ROP_COPY &&
			 pl->rop != TB_ROP_COPY_INVERTED &&
			 pl->rop != TB_ROP_SET;
	if (pl->clip_dst || pl->clip_src || (pl->we_data && pl->over) ||
	    (pl->we_data && (reads_dst || pl->pm != 0xffffffffu)))
		return TB_PCE_MEMOP_RMW;
	return TB_PCE_MEMOP_WRITE;
}

/* draw_compute for a polygon: flat, shaded, or an ISA 2 shading mode
 * (each reads its tables from pixel memory) */
static enum tb_pce poly_draw_pce(const struct tb_instr *in)
{
	switch (TB_POLY_MODE_SHADE(in->u.poly.mode)) {
	case TB_SHADE_PSEUDO: return TB_PCE_DRAW_PSEUDO;
	case TB_SHADE_TEXTURE: return TB_PCE_DRAW_TEXTURE;
	case TB_SHADE_LOOKUP2D: return TB_PCE_DRAW_LOOKUP2D;
	}
	if (interp_is_flat(in) && !(in->u.poly.mode & TB_POLY_MODE_ALPHA))
		return TB_PCE_DRAW_FLAT;
	return TB_PCE_DRAW_SHADED;
}

/* The PCE table: instruction + options -> chain. Stages not named are
 * bypassed. ISA 2 adds TABLE_LOAD and PATTERN (SPHERE, COMPUTE, POLYLINE
 * and DIAG are still reserved). */
void pce_chain_for(const tb_board *b, const struct tb_instr *in,
		   const struct tb_pl *pl, struct tb_pce_chain *c)
{
	(void)b;
	c->n = 0;
	c->setup = c->per_scan = c->per_draw = 0;
	switch (in->op) {
	case TB_OP_LOAD_REG:
	case TB_OP_FENCE:
		chain_add(c, TB_PCE_REGISTER);
		break;
	case TB_OP_VIDEO:
		if (in->flags == TB_VIDEO_POST_COPY) {
			chain_add(c, TB_PCE_ADJUST_ID);
			chain_add(c, TB_PCE_SCAN_LINE);
			chain_add(c, TB_PCE_DRAW_COPY);
			chain_add(c, TB_PCE_MEMOP_WRITE);
		} else {
			chain_add(c, TB_PCE_REGISTER);
		}
		break;
	case TB_OP_FILL_RECT:
	case TB_OP_SPANS:
	case TB_OP_LINE:
		chain_add(c, TB_PCE_ADJUST_ID);
		chain_add(c, in->op == TB_OP_FILL_RECT ? TB_PCE_SCAN_BIDIRECT
			     : in->op == TB_OP_SPANS ? TB_PCE_SCAN_LINE
			     : TB_PCE_SCAN_STAIRCASE);
		chain_add(c, TB_PCE_DRAW_FLAT);
		/* a LINE list with styled lines (§4.4): the pattern word
		 * read per scanned pixel, charged to the list's every line */
		if (in->op == TB_OP_LINE && in->u.line.style_slots)
			chain_add(c, TB_PCE_PATTERN_TILE);
		chain_add(c, memop_for(pl));
		break;
	case TB_OP_TRIANGLE:
	case TB_OP_QUAD:
		chain_add(c, TB_PCE_ADJUST_ID);
		chain_add(c, TB_PCE_SCAN_BIDIRECT);
		chain_add(c, poly_draw_pce(in));
		if (pl->pass)
			chain_add(c, TB_PCE_COMPUTE_PASS);
		if (pl->over)
			chain_add(c, TB_PCE_COMPOSITE);
		if (pl->ztest)
			chain_add(c, TB_PCE_MEMOP_ZTEST);
		if (pl->pass == TB_PASS_PEEL) /* the buildup depth too */
			chain_add(c, TB_PCE_MEMOP_ZTEST);
		chain_add(c, pl->pass && pl->pass != TB_PASS_PEEL
				     ? TB_PCE_MEMOP_RMW : memop_for(pl));
		break;
	case TB_OP_BITMAP:
		chain_add(c, TB_PCE_ADJUST_ID);
		chain_add(c, TB_PCE_SCAN_LINE);
		chain_add(c, TB_PCE_ATTR_SCAN);
		chain_add(c, TB_PCE_DRAW_FLAT);
		chain_add(c, TB_PCE_PATTERN_STIPPLE);
		chain_add(c, memop_for(pl));
		break;
	case TB_OP_COPY_AREA:
		chain_add(c, TB_PCE_ADJUST_ID);
		chain_add(c, TB_PCE_SCAN_LINE);
		chain_add(c, TB_PCE_DRAW_COPY);
		chain_add(c, memop_for(pl));
		break;
	case TB_OP_DMA_WRITE:
		chain_add(c, TB_PCE_ADJUST_ID);
		chain_add(c, TB_PCE_SCAN_LINE);
		chain_add(c, TB_PCE_DRAW_DMA);
		if (in->u.dma.format == TB_DMA_2D_PACKED1)
			chain_add(c, TB_PCE_PATTERN_STIPPLE);
		if (pl->ztest)
			chain_add(c, TB_PCE_MEMOP_ZTEST);
		chain_add(c, memop_for(pl));
		break;
	case TB_OP_DMA_READ:
		chain_add(c, TB_PCE_ADJUST_ID);
		chain_add(c, TB_PCE_SCAN_LINE);
		chain_add(c, TB_PCE_MEMOP_READ);
		break;
	case TB_OP_CLEAR:
		chain_add(c, TB_PCE_ADJUST_ID);
		chain_add(c, TB_PCE_SCAN_BIDIRECT);
		if (in->flags & TB_CLEAR_COLOR)
			chain_add(c, TB_PCE_MEMOP_FLASH);
		if (in->flags & TB_CLEAR_DEPTH)
			chain_add(c, TB_PCE_MEMOP_FLASH);
		break;
	case TB_OP_TABLE_LOAD:
		chain_add(c, TB_PCE_ADJUST_ID);
		if (in->u.table.kind == TB_TABLE_XY2) {
			chain_add(c, TB_PCE_SCAN_BIDIRECT);
			chain_add(c, TB_PCE_TABLE_GEN);
		} else {
			chain_add(c, TB_PCE_SCAN_LINE);
			chain_add(c, TB_PCE_DRAW_DMA);
		}
		chain_add(c, TB_PCE_MEMOP_WRITE);
		break;
	case TB_OP_POLYLINE:
		chain_add(c, TB_PCE_ADJUST_ID);
		chain_add(c, TB_PCE_SCAN_STAIRCASE);
		chain_add(c, TB_PCE_DRAW_SHADED);
		if (TB_POLYLINE_STYLE_PSEUDO_OF(in->u.polyline.style))
			chain_add(c, TB_PCE_DRAW_PSEUDO);
		if (in->flags & TB_POLYLINE_AA)
			chain_add(c, TB_PCE_DRAW_AALINE);
		else if (in->flags & TB_POLYLINE_DEPTHCUE)
			chain_add(c, TB_PCE_DRAW_DEPTHCUE);
		if (in->flags & TB_POLYLINE_STYLE)
			chain_add(c, TB_PCE_PATTERN_TILE);
		if (pl->ztest)
			chain_add(c, TB_PCE_MEMOP_ZTEST);
		chain_add(c, memop_for(pl));
		break;
	case TB_OP_COMPUTE:
		chain_add(c, TB_PCE_ADJUST_ID);
		chain_add(c, TB_PCE_SCAN_LINE);
		if (in->u.compute.src == TB_SRC_DATA)
			chain_add(c, TB_PCE_DRAW_DMA);
		else if (in->u.compute.src == TB_SRC_QUAD)
			chain_add(c, TB_PCE_DRAW_COPY);
		else
			chain_add(c, TB_PCE_DRAW_FLAT);
		if (in->flags == TB_COMPUTE_MAC ||
		    in->flags == TB_COMPUTE_NORMALISE) {
			chain_add(c, TB_PCE_COMPUTE_MAC);
			if (in->flags == TB_COMPUTE_NORMALISE)
				chain_add(c, memop_for(pl));
		} else {
			chain_add(c, in->flags >= TB_COMPUTE_ATTENUATE
					     ? TB_PCE_COMPUTE_PASS
					     : TB_PCE_COMPOSITE);
			chain_add(c, TB_PCE_MEMOP_RMW); /* reads d */
		}
		break;
	case TB_OP_SPHERE:
		chain_add(c, TB_PCE_ADJUST_ID);
		chain_add(c, TB_PCE_SCAN_BIDIRECT);
		chain_add(c, TB_PCE_ATTR_TABLE); /* x^2 + y^2 read: in/out */
		if (in->flags & TB_SPHERE_SHADED)
			chain_add(c, TB_PCE_DRAW_SPHERE);
		else
			chain_add(c, TB_PCE_DRAW_FLAT);
		if (pl->ztest)
			chain_add(c, TB_PCE_MEMOP_ZTEST);
		chain_add(c, memop_for(pl));
		break;
	case TB_OP_COMPOSITE: /* ISA 3: one draw_compute per operand */
		chain_add(c, TB_PCE_ADJUST_ID);
		chain_add(c, TB_PCE_SCAN_LINE);
		for (int k = 0; k < 2; k++) {
			const struct tb_cmp_operand *o =
				k ? &in->u.composite.mask : &in->u.composite.src;
			if (o->kind == TB_CMP_DATA)
				chain_add(c, TB_PCE_DRAW_DMA);
			else if (o->kind == TB_CMP_QUAD)
				chain_add(c, TB_PCE_DRAW_COPY);
			else if (o->kind == TB_CMP_SOLID)
				chain_add(c, TB_PCE_DRAW_FLAT);
		}
		chain_add(c, TB_PCE_COMPOSITE);
		chain_add(c, TB_PCE_MEMOP_RMW); /* reads d */
		break;
	case TB_OP_PATTERN:
		chain_add(c, TB_PCE_ADJUST_ID);
		chain_add(c, TB_PCE_SCAN_BIDIRECT);
		chain_add(c, TB_PCE_ATTR_SCAN);
		chain_add(c, TB_PCE_DRAW_FLAT);
		chain_add(c, TB_PCE_PATTERN_TILE);
		chain_add(c, memop_for(pl));
		break;
	default:
		break; /* NOP: the IOP skips it */
	}
}

void pce_begin(struct tb_exec *e)
{
	tb_stats *st = &e->b->stats;
	/* a POLYLINE runs its chain once per segment, a LINE list once per
	 * line */
	uint64_t times = e->in->op == TB_OP_POLYLINE ? e->in->u.polyline.n
			 : e->in->op == TB_OP_LINE ? e->in->u.line.n : 1;
	for (int k = 0; k < e->chain.n; k++)
		st->pce_runs[e->chain.pce[k]] += times;
	/* broadcast mode (§3.1): each IPE parses the packet's parameters
	 * into its interpolators, a word a cycle */
	for (int i = 0; i < TB_NUM_IPES; i++)
		st->ipe_cycles[i] += e->chain.setup * times + e->words;
}

void pce_account_pixel(struct tb_exec *e, int x, int y, bool drawn,
		       bool written)
{
	int i = ipe_index(x, y);
	tb_stats *st = &e->b->stats;
	st->ipe_cycles[i] += e->chain.per_scan +
			     (drawn ? e->chain.per_draw : 0);
	if (written)
		st->ipe_pixels[i]++;
}

void pce_account_rows(struct tb_exec *e, int x, int y, int w, int h,
		      bool drawn)
{
	if (w <= 0 || h <= 0)
		return;
	tb_stats *st = &e->b->stats;
	uint64_t per = e->chain.per_scan + (drawn ? e->chain.per_draw : 0);
	unsigned cx[TB_IPE_COLS], cy[TB_IPE_ROWS];
	scan_counts_cols(x, w, cx);
	scan_counts_rows(y, h, cy);
	for (int j = 0; j < TB_IPE_ROWS; j++) {
		if (cy[j] == 0)
			continue;
		uint64_t *c = st->ipe_cycles + j * TB_IPE_COLS;
		uint64_t pj = per * cy[j];
		for (int i = 0; i < TB_IPE_COLS; i++)
			c[i] += pj * cx[i];
	}
}

void pce_account_row_drawn(struct tb_exec *e, int x, int y, int n)
{
	if (n <= 0)
		return;
	uint64_t *c = e->b->stats.ipe_cycles + (y & 3) * TB_IPE_COLS;
	unsigned cx[TB_IPE_COLS];
	scan_counts_cols(x, n, cx);
	for (int i = 0; i < TB_IPE_COLS; i++)
		c[i] += (uint64_t)cx[i] * e->chain.per_draw;
}

void pce_account_rect_written(struct tb_exec *e, int x, int y, int w, int h)
{
	if (w <= 0 || h <= 0)
		return;
	tb_stats *st = &e->b->stats;
	unsigned cx[TB_IPE_COLS], cy[TB_IPE_ROWS];
	scan_counts_cols(x, w, cx);
	scan_counts_rows(y, h, cy);
	for (int j = 0; j < TB_IPE_ROWS; j++) {
		if (cy[j] == 0)
			continue;
		uint64_t *p = st->ipe_pixels + j * TB_IPE_COLS;
		for (int i = 0; i < TB_IPE_COLS; i++)
			p[i] += (uint64_t)cy[j] * cx[i];
	}
}

void pce_account_span(struct tb_exec *e, int x, int y, int w, bool written)
{
	if (w <= 0)
		return;
	tb_stats *st = &e->b->stats;
	uint64_t per = e->chain.per_scan + e->chain.per_draw;
	unsigned cx[TB_IPE_COLS];
	scan_counts_cols(x, w, cx);
	int j = (y & 3) * TB_IPE_COLS;
	for (int i = 0; i < TB_IPE_COLS; i++) {
		st->ipe_cycles[j + i] += per * cx[i];
		if (written)
			st->ipe_pixels[j + i] += cx[i];
	}
}

void pce_account_written(struct tb_exec *e, int y,
			 const unsigned cnt[TB_IPE_COLS])
{
	tb_stats *st = &e->b->stats;
	int j = y & 3;
	for (int i = 0; i < TB_IPE_COLS; i++)
		st->ipe_pixels[j * TB_IPE_COLS + i] += cnt[i];
}

void pce_acc_scan_rect(struct pce_acc *a, int x, int y, int w, int h)
{
	if (w <= 0 || h <= 0)
		return;
	unsigned cx[TB_IPE_COLS], cy[TB_IPE_ROWS];
	scan_counts_cols(x, w, cx);
	scan_counts_rows(y, h, cy);
	for (int j = 0; j < TB_IPE_ROWS; j++)
		for (int i = 0; i < TB_IPE_COLS; i++)
			a->scanned[j * TB_IPE_COLS + i] += cy[j] * cx[i];
}

void pce_acc_flush(struct tb_exec *e, const struct pce_acc *a)
{
	tb_stats *st = &e->b->stats;
	uint64_t ps = e->chain.per_scan, pd = e->chain.per_draw;
	for (int i = 0; i < TB_NUM_IPES; i++) {
		st->ipe_cycles[i] += ps * a->scanned[i] + pd * a->drawn[i];
		st->ipe_pixels[i] += a->written[i];
	}
}

void pce_service_refresh(tb_board *b)
{
	struct tb_video *v = &b->video;
	if (v->pending == 0)
		return;
	unsigned n = v->pending;
	v->pending = 0;
	struct model_snap ms;
	model_begin(b, &ms);
	v->frames += n;
	b->stats.refresh_events += n;
	b->stats.pce_runs[TB_PCE_VIDEO_REFRESH] += n;
	for (int i = 0; i < TB_NUM_IPES; i++)
		b->stats.ipe_cycles[i] +=
			(uint64_t)n * pce_info[TB_PCE_VIDEO_REFRESH].setup;
	if (!v->auto_post || !pixmem_valid(&b->pm, v->post_quad) ||
	    !pixmem_page_in(b, v->post_quad, NULL, 0)) {
		model_end(b, &ms, 0);
		return;
	}
	if (b->pm.lq[v->post_quad].access > 0)
		video_damage_all(b); /* the host is writing it */
	struct tb_plane src = pixmem_plane(&b->pm, v->post_quad);
	/* every event copies; the copies after the first see the same draw
	 * buffer, so they are charged but not repeated */
	video_auto_post(b, &src, n);
	pixmem_release_busy(&b->pm);
	model_end(b, &ms, 0);
}

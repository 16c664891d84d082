/*
 * The reference rendering path (TITAN_PATH=reference): the board as the
 * paper describes it, one IPE at a time. Each of the 20 IPEs aligns its Id
 * to the corner of the bounding box the scan starts from (adjustment),
 * then visits only its own pixels (every fifth pixel of every fourth scan
 * line) in its scan mode: bi-direct (serpentine) for rectangles and
 * polygons, scan-line for copies, bitmaps and DMA, the staircase for lines.
 * Polygon interpolators start at the IPE's first pixel and step by 5A and
 * 4B. Each visited pixel goes through pl_pixel and is charged to its IPE.
 * Slow on purpose; it is the definition the fast path is tested against.
 * Approximates: the IPEs run one after another rather than in lockstep;
 * an area copy reads its whole source first (the data the IOP fifo would
 * carry), which is what the lockstep hardware's scan order guarantees.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "board_priv.h"

typedef void (*ref_pixel_fn)(struct tb_exec *e, int x, int y, void *ctx);

/* Every IPE's own pixels of r, starting from the corner given by xdir and
 * ydir; bidirect reverses the x direction on each scan line. */
static void ref_walk(struct tb_exec *e, const tb_rect *r, int xdir, int ydir,
		     bool bidirect, ref_pixel_fn fn, void *ctx)
{
	if (r->w <= 0 || r->h <= 0)
		return;
	int x1 = r->x + r->w - 1, y1 = r->y + r->h - 1;
	for (int j = 0; j < TB_IPE_ROWS; j++) {
		for (int i = 0; i < TB_IPE_COLS; i++) {
			int ys = scan_align(r->y, y1, TB_IPE_ROWS, j, ydir);
			int xs = scan_align(r->x, x1, TB_IPE_COLS, i, xdir);
			int xe = scan_align(r->x, x1, TB_IPE_COLS, i, -xdir);
			if (ys < r->y || ys > y1 || xs < r->x || xs > x1)
				continue; /* no pixel of this IPE */
			int xd = xdir;
			for (int y = ys; y >= r->y && y <= y1;
			     y += TB_IPE_ROWS * ydir) {
				for (int x = xs;; x += TB_IPE_COLS * xd) {
					fn(e, x, y, ctx);
					if (x == xe)
						break;
				}
				if (bidirect) {
					int t = xs;
					xs = xe;
					xe = t;
					xd = -xd;
				}
			}
		}
	}
}

static void fill_pixel(struct tb_exec *e, int x, int y, void *ctx)
{
	uint32_t colour = *(const uint32_t *)ctx;
	bool w = pl_pixel(&e->pl, x, y, colour, 0, e->pl.zconst);
	pce_account_pixel(e, x, y, true, w);
}

static void ref_fill(struct tb_exec *e, const tb_rect *r, uint32_t colour)
{
	/* spans use the scan-line mode, rectangles and clears bi-direct */
	bool bidirect = e->in->op != TB_OP_SPANS;
	ref_walk(e, r, 1, 1, bidirect, fill_pixel, &colour);
}

static void ref_spans(struct tb_exec *e)
{
	uint32_t fg = e->b->reg[TB_REG_FG];
	for (uint32_t k = 0; k < e->in->u.spans.n; k++) {
		const uint32_t *s = e->in->u.spans.xyw + 3 * k;
		tb_rect r = { (int)s[0], (int)s[1], (int)s[2], 1 };
		ref_fill(e, &r, fg);
	}
}

static void ref_line(struct tb_exec *e)
{
	uint32_t fg = e->b->reg[TB_REG_FG], bg = e->b->reg[TB_REG_BG];
	/* the lines of a TB_LINE_LIST one after the other, each as a LINE:
	 * every IPE walks the staircase; each draws the steps it owns, a
	 * styled line's where its pattern word says (line_style.c) */
	for (uint32_t n = 0; n < e->in->u.line.n; n++) {
		struct tb_instr one;
		line_list_item(e->in, n, &one);
		bool styled = (one.flags & TB_LINE_STYLE) != 0;
		const uint32_t *pat = styled ? line_style_base(e->b, one.flags)
					     : NULL;
		uint32_t rep = TB_LINE_STYLE_REPEAT(one.flags);
		uint32_t ph = TB_LINE_STYLE_PHASE(one.flags);
		for (int ipe = 0; ipe < TB_NUM_IPES; ipe++) {
			struct scan_stair st;
			scan_stair_init(&st, &one);
			for (uint32_t k = 0; k < one.u.line.count; k++) {
				if (ipe_index(st.x, st.y) == ipe) {
					uint32_t c = fg;
					bool d = true;
					if (styled) {
						uint32_t i = (ph + k) % rep;
						uint32_t p = pat[(i >> 5) *
								 TB_QUAD_W +
								 (i & 31)];
						c = p ? fg : bg;
						d = p || (one.flags &
							  TB_LINE_STYLE_DOUBLE);
					}
					bool w = d && pl_pixel(&e->pl, st.x,
							       st.y, c, 0, 0);
					pce_account_pixel(e, st.x, st.y, d, w);
				}
				scan_stair_step(&st);
			}
		}
	}
}

enum { RI_R = 4, RI_G, RI_B, RI_Z, RI_A, RI_COUNT };

static void ref_polygon(struct tb_exec *e)
{
	const struct tb_instr *in = e->in;
	const tb_rect *bb = &in->u.poly.bbox;
	if (bb->w <= 0 || bb->h <= 0)
		return;
	int n = in->u.poly.nedges;
	const tb_linfn *fn[RI_COUNT] = { NULL };
	for (int k = 0; k < n; k++)
		fn[k] = &in->u.poly.edge[k];
	fn[RI_R] = &in->u.poly.r;
	fn[RI_G] = &in->u.poly.g;
	fn[RI_B] = &in->u.poly.b;
	fn[RI_Z] = &in->u.poly.z;
	bool general = shade_general(in);
	if (general)
		fn[RI_A] = &in->u.poly.a;
	int x1 = bb->x + bb->w - 1, y1 = bb->y + bb->h - 1;
	for (int j = 0; j < TB_IPE_ROWS; j++) {
		for (int i = 0; i < TB_IPE_COLS; i++) {
			/* adjustment: Id alignment to the top-left corner */
			int ys = scan_align(bb->y, y1, TB_IPE_ROWS, j, 1);
			int xs = scan_align(bb->x, x1, TB_IPE_COLS, i, 1);
			int xe = scan_align(bb->x, x1, TB_IPE_COLS, i, -1);
			if (ys > y1 || xs > x1)
				continue;
			struct ipe_interp ip[RI_COUNT];
			for (int k = 0; k < RI_COUNT; k++)
				if (fn[k])
					interp_start(&ip[k], fn[k], xs, ys);
			int xd = 1;
			for (int y = ys; y <= y1; y += TB_IPE_ROWS) {
				for (int x = xs;; x += TB_IPE_COLS * xd) {
					int64_t ev[4];
					for (int k = 0; k < n; k++)
						ev[k] = ip[k].v;
					bool drawn = interp_drawable(ev, n,
								     in->flags);
					bool w = false;
					if (drawn) {
						uint32_t c = general
							? shade_pixel(e, ip[RI_R].v,
								      ip[RI_G].v,
								      ip[RI_B].v,
								      ip[RI_A].v)
							: interp_color(ip[RI_R].v) << 16 |
							  interp_color(ip[RI_G].v) << 8 |
							  interp_color(ip[RI_B].v);
						bool on = false;
						for (int k = 0; k < n; k++)
							on = on || ev[k] == 0;
						if (on && (in->u.poly.mode &
							   TB_POLY_MODE_ON_FG))
							c = e->b->reg[TB_REG_FG];
						w = pl_pixel(&e->pl, x, y, c, 0,
							     interp_depth(ip[RI_Z].v));
					}
					pce_account_pixel(e, x, y, drawn, w);
					if (x == xe)
						break;
					for (int k = 0; k < RI_COUNT; k++)
						if (fn[k])
							ip[k].v += xd * ip[k].a5;
				}
				/* bi-direct: down one interleaved line, back */
				for (int k = 0; k < RI_COUNT; k++)
					if (fn[k])
						ip[k].v += ip[k].b4;
				int t = xs;
				xs = xe;
				xe = t;
				xd = -xd;
			}
		}
	}
}

static void bitmap_pixel(struct tb_exec *e, int x, int y, void *ctx)
{
	(void)ctx;
	const struct tb_instr *in = e->in;
	const tb_rect *r = &in->u.bitmap.rect;
	const uint8_t *row = e->data + in->u.bitmap.offset +
			     (size_t)(y - r->y) * in->u.bitmap.stride;
	bool bit = dma_bit(row, in->u.bitmap.bitx + (uint32_t)(x - r->x),
			   (in->flags & TB_BITMAP_MSB_FIRST) != 0);
	bool drawn = bit || (in->flags & TB_BITMAP_OPAQUE);
	bool w = false;
	if (drawn)
		w = pl_pixel(&e->pl, x, y,
			     e->b->reg[bit ? TB_REG_FG : TB_REG_BG], 0, 0);
	pce_account_pixel(e, x, y, drawn, w);
}

static void ref_bitmap(struct tb_exec *e)
{
	ref_walk(e, &e->in->u.bitmap.rect, 1, 1, false, bitmap_pixel, NULL);
}

struct copy_snap {
	uint32_t *data;
	uint8_t *tags;
};

static void copy_pixel(struct tb_exec *e, int x, int y, void *ctx)
{
	const struct copy_snap *s = ctx;
	const tb_rect *d = &e->in->u.copy.dst;
	size_t k = (size_t)(y - d->y) * (size_t)d->w + (size_t)(x - d->x);
	bool w = pl_pixel(&e->pl, x, y, s->data[k], s->tags[k], 0);
	pce_account_pixel(e, x, y, true, w);
}

static void ref_copy(struct tb_exec *e)
{
	const struct tb_instr *in = e->in;
	const tb_rect *d = &in->u.copy.dst;
	if (d->w <= 0 || d->h <= 0)
		return;
	struct copy_snap s;
	size_t n = (size_t)d->w * (size_t)d->h;
	s.data = malloc(n * 4);
	s.tags = malloc(n);
	if (!s.data || !s.tags) {
		fprintf(stderr, "hwemu: out of memory in the reference area "
			"copy\n");
		abort();
	}
	for (int r = 0; r < d->h; r++) {
		size_t so = (size_t)(in->u.copy.sy + r) * TB_QUAD_W +
			    (size_t)in->u.copy.sx;
		memcpy(s.data + (size_t)r * d->w, e->pl.src + so,
		       (size_t)d->w * 4);
		memcpy(s.tags + (size_t)r * d->w, e->pl.stag + so,
		       (size_t)d->w);
	}
	int xdir, ydir;
	bool same = e->b->reg[TB_REG_SRC_QUAD] == e->b->reg[TB_REG_DST_QUAD];
	scan_copy_dirs(in, same, &xdir, &ydir);
	/* Id alignment at the corner the blitter starts from */
	ref_walk(e, d, xdir, ydir, false, copy_pixel, &s);
	free(s.data);
	free(s.tags);
}

static void dma_write_pixel(struct tb_exec *e, int x, int y, void *ctx)
{
	(void)ctx;
	const tb_rect *r = &e->in->u.dma.rect;
	uint32_t rgba, z;
	dma_fetch(e, y - r->y, x - r->x, &rgba, &z);
	bool w = pl_pixel(&e->pl, x, y, rgba, 0, z);
	pce_account_pixel(e, x, y, true, w);
}

static void dma_read_pixel(struct tb_exec *e, int x, int y, void *ctx)
{
	(void)ctx;
	const tb_rect *r = &e->in->u.dma.rect;
	size_t i = (size_t)y * TB_QUAD_W + (size_t)x;
	dma_store_pixel(e, y - r->y, x - r->x, e->pl.src[i],
			e->pl.z ? e->pl.z[i] : 0);
	pce_account_pixel(e, x, y, true, true);
}

/* 3D physical: each IPE takes the points that fall on its pixels, in
 * stream order. */
static void ref_points(struct tb_exec *e, bool write)
{
	for (int ipe = 0; ipe < TB_NUM_IPES; ipe++) {
		for (int k = 0; k < e->in->u.dma.rect.w; k++) {
			int x, y;
			uint32_t z, rgba;
			dma_point(e, (uint32_t)k, &x, &y, &z, &rgba);
			if (ipe_index(x, y) != ipe)
				continue;
			size_t i = (size_t)y * TB_QUAD_W + (size_t)x;
			bool w = true;
			if (write)
				w = pl_pixel(&e->pl, x, y, rgba, 0, z);
			else
				dma_store_point(e, (uint32_t)k, e->pl.z[i],
						e->pl.src[i]);
			pce_account_pixel(e, x, y, true, w);
		}
	}
}

static void ref_dma_write(struct tb_exec *e)
{
	if (e->in->u.dma.format == TB_DMA_3D_PHYSICAL)
		ref_points(e, true);
	else
		ref_walk(e, &e->in->u.dma.rect, 1, 1, false, dma_write_pixel,
			 NULL);
}

static void ref_dma_read(struct tb_exec *e)
{
	if (e->in->u.dma.format == TB_DMA_3D_PHYSICAL)
		ref_points(e, false);
	else
		ref_walk(e, &e->in->u.dma.rect, 1, 1, false, dma_read_pixel,
			 NULL);
}

/* TABLE_LOAD: a transfer into the table's footprint (scan-line mode), or
 * x^2 + y^2 of every pixel address computed by the IPE's MAC. */
static void table_pixel(struct tb_exec *e, int x, int y, void *ctx)
{
	(void)ctx;
	const tb_rect *fp = &e->in->u.table.fp;
	uint32_t v;
	if (e->in->u.table.kind == TB_TABLE_XY2)
		v = (uint32_t)x * (uint32_t)x + (uint32_t)y * (uint32_t)y;
	else
		v = tables_load_entry(e, (uint32_t)(y - fp->y) *
						 (uint32_t)fp->w +
					 (uint32_t)(x - fp->x));
	e->pl.dst[(size_t)y * TB_QUAD_W + (size_t)x] = v;
	pce_account_pixel(e, x, y, true, true);
}

static void ref_table_load(struct tb_exec *e)
{
	bool gen = e->in->u.table.kind == TB_TABLE_XY2;
	ref_walk(e, &e->in->u.table.fp, 1, 1, gen, table_pixel, NULL);
}

static void pattern_px(struct tb_exec *e, int x, int y, void *ctx)
{
	(void)ctx;
	uint32_t colour;
	bool drawn = pattern_pixel(e, x, y, &colour);
	bool w = drawn && pl_pixel(&e->pl, x, y, colour, 0, 0);
	pce_account_pixel(e, x, y, drawn, w);
}

static void ref_pattern(struct tb_exec *e)
{
	ref_walk(e, &e->in->u.pattern.rect, 1, 1, true, pattern_px, NULL);
}

/* POLYLINE: segment by segment (each is broadcast like an instruction),
 * every IPE visits its own pixels of each scan line's band. */
static void ref_polyline(struct tb_exec *e)
{
	const struct tb_instr *in = e->in;
	for (uint32_t k = 0; k < in->u.polyline.n; k++) {
		struct line_seg s;
		line_seg_read(in->u.polyline.seg +
				      k * TB_POLYLINE_SEG_WORDS_OF(in->flags),
			      in->flags, &s);
		const tb_rect *bb = &s.bbox;
		if (bb->w <= 0 || bb->h <= 0)
			continue;
		int y1 = bb->y + bb->h - 1;
		for (int j = 0; j < TB_IPE_ROWS; j++) {
			int ys = scan_align(bb->y, y1, TB_IPE_ROWS, j, 1);
			for (int y = ys; y <= y1; y += TB_IPE_ROWS) {
				int x0, x1;
				if (!line_row_span(e, &s, y, &x0, &x1))
					continue;
				for (int i = 0; i < TB_IPE_COLS; i++) {
					int xs = scan_align(x0, x1, TB_IPE_COLS,
							    i, 1);
					for (int x = xs; x <= x1;
					     x += TB_IPE_COLS) {
						uint32_t c, z;
						bool d = line_pixel(e, &s, x, y,
								    &c, &z);
						bool w = d && pl_pixel(&e->pl, x,
								       y, c, 0, z);
						pce_account_pixel(e, x, y, d, w);
					}
				}
			}
		}
	}
}

static void sphere_px(struct tb_exec *e, int x, int y, void *ctx)
{
	(void)ctx;
	uint32_t c, z;
	bool d = sphere_pixel(e, x, y, &c, &z);
	bool w = d && pl_pixel(&e->pl, x, y, c, 0, z);
	pce_account_pixel(e, x, y, d, w);
}

static void ref_sphere(struct tb_exec *e)
{
	ref_walk(e, &e->in->u.sphere.bbox, 1, 1, true, sphere_px, NULL);
}

static void compute_px(struct tb_exec *e, int x, int y, void *ctx)
{
	(void)ctx;
	bool w = compute_pixel(e, x, y);
	pce_account_pixel(e, x, y, true, w);
}

static void ref_compute(struct tb_exec *e)
{
	ref_walk(e, &e->in->u.compute.rect, 1, 1, false, compute_px, NULL);
}

const struct tb_render_impl tb_render_ref = {
	.name = "reference",
	.fill = ref_fill,
	.spans = ref_spans,
	.line = ref_line,
	.polygon = ref_polygon,
	.bitmap = ref_bitmap,
	.copy = ref_copy,
	.dma_write = ref_dma_write,
	.dma_read = ref_dma_read,
	.table_load = ref_table_load,
	.pattern = ref_pattern,
	.polyline = ref_polyline,
	.sphere = ref_sphere,
	.compute = ref_compute,
};

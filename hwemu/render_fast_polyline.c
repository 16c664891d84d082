/*
 * The fast path's POLYLINE (§4.1, §4.4): each segment's band a scan line
 * at a time (line_row_span), the seven linear functions (distance, the
 * two endpoint functions, r, g, b, z) evaluated once at the run's first
 * pixel and stepped by A per pixel, each pixel's draw_compute by
 * line_shade (ipe_line.c, the definition both paths use), and the drawn
 * runs through the pixel logic loop chosen once per packet (pl_span.c).
 * Why: seven multiply-add evaluations per pixel and a per-pixel pass
 * through every register flag of the pixel logic were most of a 10-pixel
 * vector's time. Counted per IPE in a local accumulator charged once.
 * Exact (tests/unit/test_paths.c).
 */
#include <string.h>

#include "board_priv.h"

static inline int64_t eval(const tb_linfn *f, int x, int y)
{
	return f->a * x + f->b * y + f->c;
}

/* Draws the pixels [k0, k) of the row held in colour / depth. */
static void flush_run(const struct tb_pl *pl, pl_span_fn span, int x0,
		      int y, int k0, int k, const uint32_t *colour,
		      const uint32_t *depth, unsigned cnt[TB_IPE_COLS])
{
	int x = x0 + k0, n = k - k0;
	if (span)
		span(pl, (size_t)y * TB_QUAD_W + (size_t)x, x % TB_IPE_COLS,
		     n, colour + k0, 0, depth + k0, cnt);
	else
		pl_row(pl, x, y, n, colour + k0, 0, NULL, depth + k0, cnt);
}

static void segment(struct tb_exec *e, const struct line_seg *s,
		    pl_span_fn span, struct pce_acc *acc)
{
	const struct tb_pl *pl = &e->pl;
	uint32_t colour[TB_QUAD_W], depth[TB_QUAD_W];
	for (int y = s->bbox.y; y < s->bbox.y + s->bbox.h; y++) {
		int x0, x1;
		if (!line_row_span(e, s, y, &x0, &x1))
			continue;
		int n = x1 - x0 + 1, j = (y & 3) * TB_IPE_COLS;
		unsigned cx[TB_IPE_COLS], cnt[TB_IPE_COLS] = { 0 };
		scan_counts_cols(x0, n, cx);
		for (int c = 0; c < TB_IPE_COLS; c++)
			acc->scanned[j + c] += cx[c];
		struct line_vals v = {
			eval(&s->d, x0, y), eval(&s->p0, x0, y),
			eval(&s->p1, x0, y), eval(&s->r, x0, y),
			eval(&s->g, x0, y), eval(&s->b, x0, y),
			eval(&s->z, x0, y)
		};
		int col = x0 % TB_IPE_COLS, k0 = -1;
		for (int k = 0; k < n; k++) {
			if (line_shade(e, &v, &colour[k], &depth[k])) {
				acc->drawn[j + col]++;
				if (k0 < 0)
					k0 = k;
			} else if (k0 >= 0) {
				flush_run(pl, span, x0, y, k0, k, colour, depth,
					  cnt);
				k0 = -1;
			}
			if (++col == TB_IPE_COLS)
				col = 0;
			v.d += s->d.a;
			v.p0 += s->p0.a;
			v.p1 += s->p1.a;
			v.r += s->r.a;
			v.g += s->g.a;
			v.b += s->b.a;
			v.z += s->z.a;
		}
		if (k0 >= 0)
			flush_run(pl, span, x0, y, k0, n, colour, depth, cnt);
		for (int c = 0; c < TB_IPE_COLS; c++)
			acc->written[j + c] += cnt[c];
	}
}

void fast_polyline(struct tb_exec *e)
{
	const struct tb_instr *in = e->in;
	struct pce_acc acc;
	memset(&acc, 0, sizeof(acc));
	pl_span_fn span = pl_span_choose(&e->pl, true, true);
	for (uint32_t k = 0; k < in->u.polyline.n; k++) {
		struct line_seg s;
		line_seg_read(in->u.polyline.seg +
				      k * TB_POLYLINE_SEG_WORDS_OF(in->flags),
			      in->flags, &s);
		segment(e, &s, span, &acc);
	}
	pce_acc_flush(e, &acc);
}

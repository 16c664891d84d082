/*
 * The fast path's SPHERE (§4.3): the bounding box a scan line at a time,
 * the x^2 + y^2 quadrant read along the row and h^2 = s - k Q with s
 * stepped by A per pixel; the inside pixels' depth and shading by
 * sphere_shade (ipe_sphere.c, the one definition both paths use) with
 * zc, N.L and N.H stepped too; each run of inside pixels through the
 * pixel logic loop chosen once per packet (pl_span.c). Why: the
 * reference path's per-pixel evaluation of five linear functions and a
 * table address (a divide) was the whole cost of a 10-pixel sphere.
 * Exact: the same pixels, values and statistics (tests/unit/test_paths.c).
 */
#include <string.h>

#include "board_priv.h"

static inline int64_t eval(const tb_linfn *f, int x, int y)
{
	return f->a * x + f->b * y + f->c;
}

/* One row of the box: inside[k], colour[k], depth[k] for x = x0 + k. */
static void sphere_row(const struct tb_exec *e, int x0, int y, int n,
		       bool *inside, uint32_t *colour, uint32_t *depth)
{
	const struct tb_instr *in = e->in;
	const struct tb_table_view *xy = &e->tab[0];
	bool shaded = (in->flags & TB_SPHERE_SHADED) != 0;
	bool spec = shaded && (in->flags & TB_SPHERE_SPECULAR);
	uint64_t k = in->u.sphere.k;
	int64_t s = eval(&in->u.sphere.s, x0, y), sa = in->u.sphere.s.a;
	int64_t zc = eval(&in->u.sphere.zc, x0, y), za = in->u.sphere.zc.a;
	int64_t nl = shaded ? eval(&in->u.sphere.nl, x0, y) : 0;
	int64_t nh = spec ? eval(&in->u.sphere.nh, x0, y) : 0;
	int64_t nla = shaded ? in->u.sphere.nl.a : 0;
	int64_t nha = spec ? in->u.sphere.nh.a : 0;
	/* the table word of pixel x0: entry i at (i / w, i mod w) of the
	 * footprint, stepped by one entry per pixel */
	uint32_t i = (uint32_t)(y * TB_QUAD_W + x0);
	uint32_t tr = i / xy->w, tc = i % xy->w;
	const uint32_t *tp = xy->base + (size_t)tr * TB_QUAD_W + tc;
	for (int j = 0; j < n; j++) {
		uint64_t q = *tp;
		int64_t h2 = s - (int64_t)((k * q) >> 16);
		inside[j] = h2 >= 0;
		if (h2 >= 0)
			sphere_shade(e, h2, zc, nl, nh, &colour[j], &depth[j]);
		s += sa;
		zc += za;
		nl += nla;
		nh += nha;
		if (++tc == xy->w) {
			tc = 0;
			tp += TB_QUAD_W - (xy->w - 1);
		} else {
			tp++;
		}
	}
}

void fast_sphere(struct tb_exec *e)
{
	const tb_rect *r = &e->in->u.sphere.bbox;
	const struct tb_pl *pl = &e->pl;
	struct pce_acc acc;
	memset(&acc, 0, sizeof(acc));
	if (r->w <= 0 || r->h <= 0)
		return;
	pce_acc_scan_rect(&acc, r->x, r->y, r->w, r->h);
	pl_span_fn span = pl_span_choose(pl, true, true);
	bool inside[TB_QUAD_W];
	uint32_t colour[TB_QUAD_W], depth[TB_QUAD_W];
	for (int y = r->y; y < r->y + r->h; y++) {
		sphere_row(e, r->x, y, r->w, inside, colour, depth);
		int j = (y & 3) * TB_IPE_COLS;
		unsigned cnt[TB_IPE_COLS] = { 0 };
		for (int k = 0; k < r->w;) {
			if (!inside[k]) {
				k++;
				continue;
			}
			int k0 = k;
			while (k < r->w && inside[k])
				k++;
			int x = r->x + k0, n = k - k0;
			unsigned cx[TB_IPE_COLS];
			scan_counts_cols(x, n, cx);
			for (int c = 0; c < TB_IPE_COLS; c++)
				acc.drawn[j + c] += cx[c];
			if (span)
				span(pl, (size_t)y * TB_QUAD_W + (size_t)x,
				     x % TB_IPE_COLS, n, colour + k0, 0,
				     depth + k0, cnt);
			else
				pl_row(pl, x, y, n, colour + k0, 0, NULL,
				       depth + k0, cnt);
		}
		for (int c = 0; c < TB_IPE_COLS; c++)
			acc.written[j + c] += cnt[c];
	}
	pce_acc_flush(e, &acc);
}

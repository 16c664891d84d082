/*
 * The fast path's TRIANGLE and QUAD (§2.1, §4.2): the drawable pixels of
 * each scan line of the bounding box as one run, found from the edge
 * functions, then the colour and depth of the run by adding A per pixel,
 * then the pixel logic over the run by a loop chosen once per packet
 * (pl_span.c). Exact, not approximate: the same set of pixels, colours,
 * depths and statistics as render_ref.c (tests/unit/test_paths.c).
 *
 * Why it is built this way: a 100-pixel triangle has ~15 rows of ~7
 * pixels, so per-row costs dominate. The row's run [x0, x1] comes from
 * solving each edge's inequality A x + B y + C >= t; that bound moves by
 * -B/A per row, stepped exactly as a quotient and remainder (one division
 * per edge per packet instead of one per edge per row). The pixels each
 * IPE owns in a run are a count on x mod 5, kept in a local accumulator
 * and charged once per packet. The rows' cache lines were prefetched
 * while the packet before ran (iop_prefetch.c).
 */
#include <stdint.h>
#include <string.h>

#include "board_priv.h"

/* The bound one edge puts on x as y steps: a > 0 gives x >= m, a < 0 gives
 * x <= -m, where m = ceil(N / |a|) and N = t - b y - c. N drops by b per
 * row; b = bq |a| + br with 0 <= br < |a|. rem = m |a| - N, 0 <= rem < |a|. */
struct edge_step {
	int64_t m, rem, bq, br, aa;
	int64_t b, c, t; /* a == 0: the row test b y + c >= t */
	int sign;        /* +1, -1, or 0 for a == 0 */
};

static int64_t floor_div(int64_t n, int64_t d) /* d > 0 */
{
	int64_t q = n / d;
	return (n % d != 0 && n < 0) ? q - 1 : q;
}

static void edge_start(struct edge_step *s, const tb_linfn *f, int64_t t,
		       int y)
{
	s->b = f->b;
	s->c = f->c;
	s->t = t;
	if (f->a == 0) {
		s->sign = 0;
		return;
	}
	s->sign = f->a > 0 ? 1 : -1;
	s->aa = f->a > 0 ? f->a : -f->a;
	int64_t n = t - (f->b * y + f->c);
	s->m = -floor_div(-n, s->aa); /* ceil(n / aa) */
	s->rem = s->m * s->aa - n;
	s->bq = floor_div(f->b, s->aa);
	s->br = f->b - s->bq * s->aa;
}

/* Branch-free: whether the remainder carries follows the edge's slope,
 * a pattern the host's branch predictor mostly loses. */
static inline void edge_next(struct edge_step *s)
{
	int64_t r = s->rem + s->br;
	int64_t carry = r >= s->aa;
	s->rem = r - (s->aa & -carry);
	s->m -= s->bq + carry;
}

/* The edges sorted by the bound they put on x: lower (a > 0), upper
 * (a < 0), or a row test (a == 0), so that the row loop has no branch
 * on the kind. */
struct poly_rows {
	int nl, nh, nf;
	struct edge_step lo[4], hi[4], flat[4];
};

static void rows_start(struct poly_rows *pr, const struct tb_instr *in,
		       int y)
{
	pr->nl = pr->nh = pr->nf = 0;
	for (int k = 0; k < in->u.poly.nedges; k++) {
		const tb_linfn *f = &in->u.poly.edge[k];
		/* set up in place: a copy of a struct just written field by
		 * field stalled on store forwarding */
		struct edge_step *s = f->a > 0   ? &pr->lo[pr->nl++]
				      : f->a < 0 ? &pr->hi[pr->nh++]
						 : &pr->flat[pr->nf++];
		edge_start(s, f, (in->flags & TB_POLY_ON_EDGE(k)) ? 0 : 1, y);
	}
}

/* The drawable run of row y within [lo, hi] (interp_row_span's answer);
 * then steps every edge to row y + 1. */
static inline bool rows_span(struct poly_rows *pr, int y, int lo, int hi,
			     int *x0, int *x1)
{
	int64_t l = lo, h = hi;
	for (int k = 0; k < pr->nl; k++) {
		l = pr->lo[k].m > l ? pr->lo[k].m : l;
		edge_next(&pr->lo[k]);
	}
	for (int k = 0; k < pr->nh; k++) {
		h = -pr->hi[k].m < h ? -pr->hi[k].m : h;
		edge_next(&pr->hi[k]);
	}
	bool any = true;
	for (int k = 0; k < pr->nf; k++)
		any &= pr->flat[k].b * y + pr->flat[k].c >= pr->flat[k].t;
	if (!any || l > h)
		return false;
	*x0 = (int)l;
	*x1 = (int)h;
	return true;
}

static uint32_t pack_rgb(uint32_t r, uint32_t g, uint32_t b)
{
	return r << 16 | g << 8 | b;
}

static inline int64_t eval(const tb_linfn *f, int x, int y)
{
	return f->a * x + f->b * y + f->c;
}

/* interp_color and interp_depth inlined into the run loops: >> of a
 * negative int64 is an arithmetic shift (floor division by 2^frac) on GCC
 * and Clang, which is what ipe_interp.c spells out portably */
static inline uint32_t colour8(int64_t v)
{
	int64_t c = v >> TB_COLOR_FRAC;
	return c < 0 ? 0 : c > 255 ? 255 : (uint32_t)c;
}

static inline uint32_t depth32(int64_t v)
{
	int64_t z = v >> TB_Z_FRAC;
	return z < 0 ? 0 : z > 0xffffffffll ? 0xffffffffu : (uint32_t)z;
}

/* Whether v (at a run's first pixel) and v + a (n - 1) (at its last) are
 * in [0, max): a linear function between them is too, so no pixel of the
 * run clamps and the run loops need no clamp (colours then fit 32 bits). */
static inline bool run_in_range(int64_t v, int64_t a, int n, int64_t max)
{
	int64_t w = v + a * (n - 1);
	return v >= 0 && v < max && w >= 0 && w < max;
}

/* The ISA 1 colours of a run: r, g, b at its first pixel, stepped. */
static void colour_run(const struct tb_instr *in, int x0, int y, int n,
		       uint32_t *colour)
{
	const tb_linfn *fr = &in->u.poly.r, *fg = &in->u.poly.g,
		       *fb = &in->u.poly.b;
	int64_t r = eval(fr, x0, y), g = eval(fg, x0, y), b = eval(fb, x0, y);
	const int64_t lim = (int64_t)1 << 24;
	if (run_in_range(r, fr->a, n, lim) && run_in_range(g, fg->a, n, lim) &&
	    run_in_range(b, fb->a, n, lim)) {
		/* 0 <= v < 2^24 everywhere in the box: 32-bit steps (their
		 * sums are exact mod 2^32 and land in range), and the
		 * channel is bits 16-23 of v */
		uint32_t r32 = (uint32_t)r, g32 = (uint32_t)g,
			 b32 = (uint32_t)b;
		uint32_t ra = (uint32_t)fr->a, ga = (uint32_t)fg->a,
			 ba = (uint32_t)fb->a;
		for (int k = 0; k < n; k++) {
			colour[k] = (r32 & 0xff0000u) | (g32 >> 8 & 0xff00u) |
				    b32 >> 16;
			r32 += ra;
			g32 += ga;
			b32 += ba;
		}
		return;
	}
	for (int k = 0; k < n; k++) {
		colour[k] = pack_rgb(colour8(r), colour8(g), colour8(b));
		r += fr->a;
		g += fg->a;
		b += fb->a;
	}
}

static void depth_run(const tb_linfn *fz, int x0, int y, int n,
		      uint32_t *depth)
{
	int64_t z = eval(fz, x0, y);
	if (run_in_range(z, fz->a, n, (int64_t)1 << 48)) {
		for (int k = 0; k < n; k++, z += fz->a)
			depth[k] = (uint32_t)(z >> TB_Z_FRAC);
		return;
	}
	for (int k = 0; k < n; k++, z += fz->a)
		depth[k] = depth32(z);
}

/* The run through the linear-source loop when no pixel of it clamps
 * (false: the caller makes the arrays instead). */
static bool lin_run(const struct tb_instr *in, const struct tb_pl *pl,
		    pl_span_lin_fn lin, const int64_t row[4], int x0, int y,
		    int n, unsigned cnt[TB_IPE_COLS])
{
	const tb_linfn *fr = &in->u.poly.r, *fg = &in->u.poly.g,
		       *fb = &in->u.poly.b, *fz = &in->u.poly.z;
	/* row[]: B y + C of r, g, b, z, stepped by B per row */
	int64_t r = row[0] + fr->a * x0, g = row[1] + fg->a * x0;
	int64_t b = row[2] + fb->a * x0, z = row[3] + fz->a * x0;
	const int64_t lim = (int64_t)1 << 24;
	if (!run_in_range(r, fr->a, n, lim) || !run_in_range(g, fg->a, n, lim) ||
	    !run_in_range(b, fb->a, n, lim) ||
	    !run_in_range(z, fz->a, n, (int64_t)1 << 48))
		return false;
	struct pl_lin_src src = {
		(uint32_t)r, (uint32_t)g, (uint32_t)b, (uint32_t)fr->a,
		(uint32_t)fg->a, (uint32_t)fb->a, z, fz->a
	};
	lin(pl, (size_t)y * TB_QUAD_W + (size_t)x0, x0 % TB_IPE_COLS, n, &src,
	    cnt);
	return true;
}

/* The ISA 2 shading modes (shade_pixel) for one run. */
static void general_run(const struct tb_exec *e, int x0, int y, int n,
			uint32_t *colour)
{
	const struct tb_instr *in = e->in;
	int64_t r = interp_eval(&in->u.poly.r, x0, y);
	int64_t g = interp_eval(&in->u.poly.g, x0, y);
	int64_t b = interp_eval(&in->u.poly.b, x0, y);
	int64_t a = interp_eval(&in->u.poly.a, x0, y);
	bool on_fg = (in->u.poly.mode & TB_POLY_MODE_ON_FG) != 0;
	for (int k = 0; k < n; k++) {
		colour[k] = on_fg && shade_on_edge(in, x0 + k, y)
				    ? e->b->reg[TB_REG_FG]
				    : shade_pixel(e, r, g, b, a);
		r += in->u.poly.r.a;
		g += in->u.poly.g.a;
		b += in->u.poly.b.a;
		a += in->u.poly.a.a;
	}
}

/* The drawable runs of the box's rows (rows_span's), nl lower and nh
 * upper bounds and no row tests; compiled for a triangle's two shapes
 * with the edges in registers (through pr, the steps were loads and
 * stores of memory, a third of a triangle's row). */
static inline __attribute__((always_inline)) int
collect_k(const struct poly_rows *pr, const tb_rect *bb,
	  struct pl_run *runs, int nl, int nh)
{
	struct edge_step l[3], h[3];
	for (int k = 0; k < nl; k++)
		l[k] = pr->lo[k];
	for (int k = 0; k < nh; k++)
		h[k] = pr->hi[k];
	int nr = 0;
	for (int y = bb->y; y < bb->y + bb->h; y++) {
		int64_t x0 = bb->x, x1 = bb->x + bb->w - 1;
		for (int k = 0; k < nl; k++) {
			x0 = l[k].m > x0 ? l[k].m : x0;
			edge_next(&l[k]);
		}
		for (int k = 0; k < nh; k++) {
			x1 = -h[k].m < x1 ? -h[k].m : x1;
			edge_next(&h[k]);
		}
		if (x0 <= x1)
			runs[nr++] = (struct pl_run){ y, (int32_t)x0,
						      (int32_t)(x1 - x0 + 1) };
	}
	return nr;
}

static int collect_1_2(const struct poly_rows *pr, const tb_rect *bb,
		       struct pl_run *runs)
{
	return collect_k(pr, bb, runs, 1, 2);
}

static int collect_2_1(const struct poly_rows *pr, const tb_rect *bb,
		       struct pl_run *runs)
{
	return collect_k(pr, bb, runs, 2, 1);
}

/* Any other set of edges (quads, row tests): rows_span itself. */
static int collect_any(struct poly_rows *pr, const tb_rect *bb,
		       struct pl_run *runs)
{
	int nr = 0;
	for (int y = bb->y; y < bb->y + bb->h; y++) {
		int x0, x1;
		if (rows_span(pr, y, bb->x, bb->x + bb->w - 1, &x0, &x1))
			runs[nr++] = (struct pl_run){ y, x0, x1 - x0 + 1 };
	}
	return nr;
}

/* Whether f lies in [lo, hi] at the box's four corners, so (a linear
 * function) at every pixel of the box. */
static bool box_within(const tb_linfn *f, const tb_rect *bb, int64_t lo,
		       int64_t hi)
{
	int x1 = bb->x + bb->w - 1, y1 = bb->y + bb->h - 1;
	int64_t v[4] = { eval(f, bb->x, bb->y), eval(f, x1, bb->y),
			 eval(f, bb->x, y1), eval(f, x1, y1) };
	for (int k = 0; k < 4; k++)
		if (v[k] < lo || v[k] > hi)
			return false;
	return true;
}

/* The host's vector loop for the whole packet (pl_span_avx2.c), when it
 * has one for this state and the colours fit its 32-bit lanes. */
static pl_poly_lin_fn poly_simd(const struct tb_instr *in,
				const struct tb_pl *pl)
{
	const tb_rect *bb = &in->u.poly.bbox;
	if (!box_within(&in->u.poly.r, bb, INT32_MIN, INT32_MAX) ||
	    !box_within(&in->u.poly.g, bb, INT32_MIN, INT32_MAX) ||
	    !box_within(&in->u.poly.b, bb, INT32_MIN, INT32_MAX))
		return NULL;
	return pl_poly_lin_simd(pl, !box_within(&in->u.poly.z, bb, 0,
						((int64_t)1 << 48) - 1));
}

void fast_polygon(struct tb_exec *e)
{
	const struct tb_instr *in = e->in;
	const tb_rect *bb = &in->u.poly.bbox;
	const struct tb_pl *pl = &e->pl;
	if (bb->w <= 0 || bb->h <= 0)
		return;
	bool general = shade_general(in);
	bool flat = interp_is_flat(in) && !general;
	bool need_z = pl->ztest || pl->we_z || pl->pass == TB_PASS_PEEL;
	uint32_t flat_colour = pack_rgb(interp_color(in->u.poly.r.c),
					interp_color(in->u.poly.g.c),
					interp_color(in->u.poly.b.c));
	pl_span_fn span = pl_span_choose(pl, !flat, need_z);
	pl_span_lin_fn lin = !flat && !general && need_z
			     ? pl_span_lin_choose(pl) : NULL;
	uint32_t colour[TB_QUAD_W], depth[TB_QUAD_W];
	struct pce_acc acc;
	struct run_counts rc;
	memset(&acc, 0, sizeof(acc));
	memset(&rc, 0, sizeof(rc));
	pce_acc_scan_rect(&acc, bb->x, bb->y, bb->w, bb->h);
	struct poly_rows pr;
	rows_start(&pr, in, bb->y);
	int lo = bb->x, hi = bb->x + bb->w - 1;
	const tb_linfn *attr[4] = { &in->u.poly.r, &in->u.poly.g,
				    &in->u.poly.b, &in->u.poly.z };
	pl_poly_lin_fn poly = lin ? poly_simd(in, pl) : NULL;
	if (poly) {
		/* the runs first, then all their pixels in one call */
		struct pl_run runs[TB_QUAD_H];
		int nr;
		if (pr.nf == 0 && pr.nl == 1 && pr.nh == 2)
			nr = collect_1_2(&pr, bb, runs);
		else if (pr.nf == 0 && pr.nl == 2 && pr.nh == 1)
			nr = collect_2_1(&pr, bb, runs);
		else
			nr = collect_any(&pr, bb, runs);
		const tb_linfn f[4] = { in->u.poly.r, in->u.poly.g,
					in->u.poly.b, in->u.poly.z };
		poly(pl, f, runs, nr, acc.drawn, acc.written);
		pce_acc_flush(e, &acc);
		return;
	}
	int64_t row[4];
	for (int k = 0; k < 4; k++)
		row[k] = attr[k]->b * bb->y + attr[k]->c;
	for (int y = bb->y; y < bb->y + bb->h;
	     y++, row[0] += attr[0]->b, row[1] += attr[1]->b,
	     row[2] += attr[2]->b, row[3] += attr[3]->b) {
		int x0, x1;
		if (!rows_span(&pr, y, lo, hi, &x0, &x1))
			continue;
		int n = x1 - x0 + 1, col = x0 % TB_IPE_COLS;
		run_count(&rc, y, x0, n);
		unsigned *cnt = acc.written + (y & 3) * TB_IPE_COLS;
		if (lin && lin_run(in, pl, lin, row, x0, y, n, cnt))
			continue;
		if (general)
			general_run(e, x0, y, n, colour);
		else if (!flat)
			colour_run(in, x0, y, n, colour);
		if (need_z)
			depth_run(&in->u.poly.z, x0, y, n, depth);
		const uint32_t *zs = need_z ? depth : NULL;
		if (span)
			span(pl, (size_t)y * TB_QUAD_W + (size_t)x0, col, n,
			     flat ? NULL : colour, flat_colour, zs, cnt);
		else
			pl_row(pl, x0, y, n, flat ? NULL : colour, flat_colour,
			       NULL, zs, cnt);
	}
	run_counts_add(&rc, acc.drawn);
	pce_acc_flush(e, &acc);
}

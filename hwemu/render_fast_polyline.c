/*
 * The fast path's POLYLINE (§4.1, §4.4): each segment's band a scan line
 * at a time (line_row_span's bounds, stepped per row without dividing),
 * the seven linear functions (distance, the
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
#include "line_shade.h"

static inline int64_t eval(const tb_linfn *f, int x, int y)
{
	return f->a * x + f->b * y + f->c;
}

/* line_row_span's answer row after row without its divisions: each
 * bound ceil(N / A) of the band's inequalities is stepped exactly as a
 * quotient m and remainder rem = m A - N (0 <= rem < A) while N moves by
 * D = dq A + dr (0 <= dr < A) per row. */
struct cstep {
	int64_t m, rem, dq, dr, aa;
};

static int64_t floor_div(int64_t n, int64_t d) /* d > 0 */
{
	int64_t q = n / d;
	return (n % d != 0 && n < 0) ? q - 1 : q;
}

static void cstep_init(struct cstep *c, int64_t n, int64_t dq, int64_t dr,
		       int64_t aa)
{
	c->aa = aa;
	c->m = -floor_div(-n, aa);
	c->rem = c->m * aa - n;
	c->dq = dq;
	c->dr = dr;
}

/* A pair of bounds whose numerators move by d and -d per row. */
static void cstep_pair(struct cstep *lo, int64_t nlo, struct cstep *hi,
		       int64_t nhi, int64_t d, int64_t aa)
{
	int64_t dq = floor_div(d, aa), dr = d - dq * aa;
	cstep_init(lo, nlo, dq, dr, aa);
	/* -d = (-dq - 1) aa + (aa - dr) when dr > 0 */
	if (dr)
		cstep_init(hi, nhi, -dq - 1, aa - dr, aa);
	else
		cstep_init(hi, nhi, -dq, 0, aa);
}

static inline void cstep_next(struct cstep *c)
{
	int64_t t = c->rem - c->dr, borrow = t < 0;
	c->rem = t + (c->aa & -borrow);
	c->m += c->dq + borrow;
}

/* The three functions' bounds on x: x >= lo[].m, x <= -hi[].m, or for a
 * function with A = 0 a test of the row. */
struct band_rows {
	int nb, nf;
	struct cstep lo[3], hi[3];
	struct { int64_t b, c, lo, hi; } flat[3];
};

static void band_start(const struct tb_exec *e, const struct line_seg *s,
		       int y, struct band_rows *br)
{
	int64_t lo[3], hi[3];
	const tb_linfn *f[3] = { &s->d, &s->p0, &s->p1 };
	line_band(e, s, lo, hi);
	br->nb = br->nf = 0;
	for (int k = 0; k < 3; k++) {
		int64_t kv = f[k]->b * y + f[k]->c, b = f[k]->b;
		if (f[k]->a == 0) {
			br->flat[br->nf].b = b;
			br->flat[br->nf].c = f[k]->c;
			br->flat[br->nf].lo = lo[k];
			br->flat[br->nf++].hi = hi[k];
			continue;
		}
		int n = br->nb++;
		if (f[k]->a > 0) /* ceil((lo - kv) / a) <= x <= floor((hi - kv) / a) */
			cstep_pair(&br->lo[n], lo[k] - kv, &br->hi[n],
				   kv - hi[k], -b, f[k]->a);
		else /* the same for -a, -kv, [-hi, -lo] */
			cstep_pair(&br->lo[n], kv - hi[k], &br->hi[n],
				   lo[k] - kv, b, -f[k]->a);
	}
}

static inline bool band_span(struct band_rows *br, int y, int64_t l,
			     int64_t h, int *x0, int *x1)
{
	for (int k = 0; k < br->nb; k++) {
		l = br->lo[k].m > l ? br->lo[k].m : l;
		h = -br->hi[k].m < h ? -br->hi[k].m : h;
		cstep_next(&br->lo[k]);
		cstep_next(&br->hi[k]);
	}
	bool any = true;
	for (int k = 0; k < br->nf; k++) {
		int64_t kv = br->flat[k].b * y + br->flat[k].c;
		any &= kv >= br->flat[k].lo && kv <= br->flat[k].hi;
	}
	if (!any || l > h)
		return false;
	*x0 = (int)l;
	*x1 = (int)h;
	return true;
}

/* Draws the pixels [k0, k) of the row held in colour / depth. */
static void flush_run(const struct tb_pl *pl, int x0, int y, int k0, int k,
		      const uint32_t *colour, const uint32_t *depth,
		      unsigned cnt[TB_IPE_COLS])
{
	int x = x0 + k0;
	pl_row(pl, x, y, k - k0, colour + k0, 0, NULL, depth + k0, cnt);
}

/* The segment's seven functions at pixel (x0, y), and one pixel on. */
static inline struct line_vals vals_at(const struct line_seg *s, int x0,
				       int y)
{
	return (struct line_vals){ eval(&s->d, x0, y), eval(&s->p0, x0, y),
				   eval(&s->p1, x0, y), eval(&s->r, x0, y),
				   eval(&s->g, x0, y), eval(&s->b, x0, y),
				   eval(&s->z, x0, y) };
}

static inline void vals_step(const struct line_seg *s, struct line_vals *v)
{
	v->d += s->d.a;
	v->p0 += s->p0.a;
	v->p1 += s->p1.a;
	v->r += s->r.a;
	v->g += s->g.a;
	v->b += s->b.a;
	v->z += s->z.a;
}

/* A segment's drawn pixels gathered for one pixel-logic call (a row of a
 * thin line is a pixel or two: a call per row was most of its cost). */
#define GATHER_MAX 2048

struct gathered {
	uint32_t idx[GATHER_MAX], colour[GATHER_MAX], depth[GATHER_MAX];
	uint8_t ipe[GATHER_MAX];
	int n;
};

static inline __attribute__((always_inline)) void
segment_gather(struct tb_exec *e, const struct line_seg *s,
	       pl_scatter_fn scatter, struct pce_acc *acc,
	       struct run_counts *rc, uint32_t flags, bool pseudo)
{
	const struct tb_pl *pl = &e->pl;
	struct gathered g;
	g.n = 0;
	struct band_rows br;
	band_start(e, s, s->bbox.y, &br);
	int64_t bl = s->bbox.x, bh = s->bbox.x + s->bbox.w - 1;
	for (int y = s->bbox.y; y < s->bbox.y + s->bbox.h; y++) {
		int x0, x1;
		if (!band_span(&br, y, bl, bh, &x0, &x1))
			continue;
		int n = x1 - x0 + 1, j = (y & 3) * TB_IPE_COLS;
		if (g.n + n > GATHER_MAX) {
			scatter(pl, g.idx, g.ipe, g.n, g.colour, g.depth,
				acc->written);
			g.n = 0;
		}
		run_count(rc, y, x0, n);
		struct line_vals v = vals_at(s, x0, y);
		uint32_t i = (uint32_t)y * TB_QUAD_W + (uint32_t)x0;
		int col = x0 % TB_IPE_COLS;
		for (int k = 0; k < n; k++, i++) {
			if (line_shade_k(e, &v, &g.colour[g.n], &g.depth[g.n],
					 flags, pseudo)) {
				acc->drawn[j + col]++;
				g.idx[g.n] = i;
				g.ipe[g.n++] = (uint8_t)(j + col);
			}
			if (++col == TB_IPE_COLS)
				col = 0;
			vals_step(s, &v);
		}
	}
	if (g.n)
		scatter(pl, g.idx, g.ipe, g.n, g.colour, g.depth, acc->written);
}

static inline __attribute__((always_inline)) void
segment_k(struct tb_exec *e, const struct line_seg *s, pl_scatter_fn scatter,
	  struct pce_acc *acc, struct run_counts *rc, uint32_t flags,
	  bool pseudo)
{
	const struct tb_pl *pl = &e->pl;
	if (s->bbox.w <= 0 || s->bbox.h <= 0)
		return;
	if (scatter) {
		segment_gather(e, s, scatter, acc, rc, flags, pseudo);
		return;
	}
	uint32_t colour[TB_QUAD_W], depth[TB_QUAD_W];
	struct band_rows br;
	band_start(e, s, s->bbox.y, &br);
	int64_t bl = s->bbox.x, bh = s->bbox.x + s->bbox.w - 1;
	for (int y = s->bbox.y; y < s->bbox.y + s->bbox.h; y++) {
		int x0, x1;
		if (!band_span(&br, y, bl, bh, &x0, &x1))
			continue;
		int n = x1 - x0 + 1, j = (y & 3) * TB_IPE_COLS;
		unsigned *cnt = acc->written + j;
		run_count(rc, y, x0, n);
		struct line_vals v = vals_at(s, x0, y);
		int col = x0 % TB_IPE_COLS, k0 = -1;
		for (int k = 0; k < n; k++) {
			if (line_shade_k(e, &v, &colour[k], &depth[k], flags,
					 pseudo)) {
				acc->drawn[j + col]++;
				if (k0 < 0)
					k0 = k;
			} else if (k0 >= 0) {
				flush_run(pl, x0, y, k0, k, colour, depth, cnt);
				k0 = -1;
			}
			if (++col == TB_IPE_COLS)
				col = 0;
			vals_step(s, &v);
		}
		if (k0 >= 0)
			flush_run(pl, x0, y, k0, n, colour, depth, cnt);
	}
}

/* The flags line_shade_k tests, and the sets compiled on their own: the
 * depth-cued and the depth-cued anti-aliased polylines of Table 1, and
 * plain and anti-aliased ones; any other set tests its flags per pixel. */
#define SHADE_FLAGS                                                          \
	(TB_POLYLINE_STYLE | TB_POLYLINE_AA | TB_POLYLINE_DEPTHCUE |          \
	 TB_POLYLINE_OUTLINE | TB_POLYLINE_AA_ALPHA)
typedef void (*segment_fn)(struct tb_exec *e, const struct line_seg *s,
			   pl_scatter_fn scatter, struct pce_acc *acc,
			   struct run_counts *rc);
#define SEGMENT_FN(name, flags)                                              \
	static void name(struct tb_exec *e, const struct line_seg *s,        \
			 pl_scatter_fn scatter, struct pce_acc *acc,         \
			 struct run_counts *rc)                              \
	{                                                                    \
		segment_k(e, s, scatter, acc, rc, flags, false);             \
	}
SEGMENT_FN(segment_plain, 0)
SEGMENT_FN(segment_depthcue, TB_POLYLINE_DEPTHCUE)
SEGMENT_FN(segment_aa, TB_POLYLINE_AA)
SEGMENT_FN(segment_aa_depthcue, TB_POLYLINE_AA | TB_POLYLINE_DEPTHCUE)

static void segment_any(struct tb_exec *e, const struct line_seg *s,
			pl_scatter_fn scatter, struct pce_acc *acc,
			struct run_counts *rc)
{
	segment_k(e, s, scatter, acc, rc, e->in->flags,
		  TB_POLYLINE_STYLE_PSEUDO_OF(e->in->u.polyline.style) != 0);
}

static segment_fn segment_for(const struct tb_instr *in)
{
	if (TB_POLYLINE_STYLE_PSEUDO_OF(in->u.polyline.style))
		return segment_any;
	switch (in->flags & SHADE_FLAGS) {
	case 0: return segment_plain;
	case TB_POLYLINE_DEPTHCUE: return segment_depthcue;
	case TB_POLYLINE_AA: return segment_aa;
	case TB_POLYLINE_AA | TB_POLYLINE_DEPTHCUE: return segment_aa_depthcue;
	}
	return segment_any;
}

void fast_polyline(struct tb_exec *e)
{
	const struct tb_instr *in = e->in;
	struct pce_acc acc;
	struct run_counts rc;
	memset(&acc, 0, sizeof(acc));
	memset(&rc, 0, sizeof(rc));
	/* the specialised states' pixel logic, chosen once; any other state
	 * goes through pl_row a run at a time */
	pl_scatter_fn scatter = pl_scatter_choose(&e->pl);
	segment_fn segment = segment_for(in);
	for (uint32_t k = 0; k < in->u.polyline.n; k++) {
		struct line_seg s;
		line_seg_read(in->u.polyline.seg +
				      k * TB_POLYLINE_SEG_WORDS_OF(in->flags),
			      in->flags, &s);
		segment(e, &s, scatter, &acc, &rc);
	}
	run_counts_add(&rc, acc.scanned);
	pce_acc_flush(e, &acc);
}

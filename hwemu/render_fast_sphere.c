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

/* The packet's constants of sphere_shade, the 64-wide tables addressed
 * by shift and mask (sphere_shade's result, without its per-pixel tests
 * of the flags and the table widths). */
struct sphere_k {
	const uint32_t *sqrt, *diff, *spec;
	int64_t zr, nlz, nhz;
	uint32_t c;
};

static inline uint32_t tab64(const uint32_t *base, uint32_t i)
{
	return base[(size_t)(i >> 6) * TB_QUAD_W + (i & 63)];
}

static inline uint32_t clamp4095(int64_t v)
{
	return v < 0 ? 0 : v > 4095 ? 4095 : (uint32_t)v;
}

static inline __attribute__((always_inline)) void
shade_k(const struct sphere_k *sk, int64_t h2, int64_t zc, int64_t nl,
	int64_t nh, uint32_t *colour, uint32_t *z, bool shaded, bool spec,
	bool sq)
{
	/* h2 >= 0: only the top clamp of sphere_shade's h2 >> 12 */
	int64_t hi = h2 >> 12;
	uint32_t nz = sq ? tab64(sk->sqrt, hi > 4095 ? 4095 : (uint32_t)hi) &
			   0xffffu
			 : 0;
	*z = interp_depth(zc - (int64_t)nz * sk->zr);
	if (!shaded) {
		*colour = sk->c;
		return;
	}
	/* >> of a negative int64 is an arithmetic shift on GCC and Clang:
	 * asr16 */
	uint64_t id = tab64(sk->diff,
			    clamp4095((nl + sk->nlz * (int64_t)nz) >> 16)) &
		      0xffffu;
	uint64_t is = spec ? tab64(sk->spec,
				   clamp4095((nh + sk->nhz * (int64_t)nz) >>
					     16)) & 0xffffu
			   : 0;
	uint64_t hl = 255 * is >> 16;
	uint64_t r = ((sk->c >> 16 & 0xff) * id >> 16) + hl;
	uint64_t g = ((sk->c >> 8 & 0xff) * id >> 16) + hl;
	uint64_t b = ((sk->c & 0xff) * id >> 16) + hl;
	*colour = (uint32_t)(r > 255 ? 255 : r) << 16 |
		  (uint32_t)(g > 255 ? 255 : g) << 8 |
		  (uint32_t)(b > 255 ? 255 : b);
}

/* One row of the box: inside[k], colour[k], depth[k] for x = x0 + k. */
static inline __attribute__((always_inline)) void
sphere_row_k(const struct tb_exec *e, const struct sphere_k *sk, int x0,
	     int y, int n, bool *inside, uint32_t *colour, uint32_t *depth,
	     bool shaded, bool spec, bool sq)
{
	const struct tb_instr *in = e->in;
	const struct tb_table_view *xy = &e->tab[0];
	uint64_t k = in->u.sphere.k;
	int64_t s = eval(&in->u.sphere.s, x0, y), sa = in->u.sphere.s.a;
	int64_t zc = eval(&in->u.sphere.zc, x0, y), za = in->u.sphere.zc.a;
	int64_t nl = shaded ? eval(&in->u.sphere.nl, x0, y) : 0;
	int64_t nh = spec ? eval(&in->u.sphere.nh, x0, y) : 0;
	int64_t nla = shaded ? in->u.sphere.nl.a : 0;
	int64_t nha = spec ? in->u.sphere.nh.a : 0;
	/* the table word of pixel x0: entry i at (i / w, i mod w) of the
	 * footprint, stepped by one entry per pixel; a footprint as wide
	 * as the quadrant (the x^2 + y^2 table) is one run of words */
	uint32_t i = (uint32_t)(y * TB_QUAD_W + x0);
	uint32_t tr = i / xy->w, tc = i % xy->w;
	const uint32_t *tp = xy->base + (size_t)tr * TB_QUAD_W + tc;
	bool flat_table = xy->w == TB_QUAD_W;
	for (int j = 0; j < n; j++) {
		uint64_t q = *tp;
		int64_t h2 = s - (int64_t)((k * q) >> 16);
		inside[j] = h2 >= 0;
		if (h2 >= 0)
			shade_k(sk, h2, zc, nl, nh, &colour[j], &depth[j],
				shaded, spec, sq);
		s += sa;
		zc += za;
		nl += nla;
		nh += nha;
		if (flat_table || ++tc != xy->w) {
			tp++;
		} else {
			tc = 0;
			tp += TB_QUAD_W - (xy->w - 1);
		}
	}
}

typedef void (*sphere_row_fn)(const struct tb_exec *e,
			      const struct sphere_k *sk, int x0, int y, int n,
			      bool *inside, uint32_t *colour, uint32_t *depth);
#define SPHERE_ROW(name, shaded, spec, sq)                                   \
	static void name(const struct tb_exec *e, const struct sphere_k *sk, \
			 int x0, int y, int n, bool *inside,                 \
			 uint32_t *colour, uint32_t *depth)                  \
	{                                                                    \
		sphere_row_k(e, sk, x0, y, n, inside, colour, depth, shaded, \
			     spec, sq);                                      \
	}
SPHERE_ROW(row_flat, false, false, false)
SPHERE_ROW(row_flat_sqrt, false, false, true)
SPHERE_ROW(row_diffuse, true, false, true)
SPHERE_ROW(row_specular, true, true, true)

/* The row loop for the packet's flags and tables, and its constants. */
static sphere_row_fn sphere_rows(const struct tb_exec *e, struct sphere_k *sk)
{
	const struct tb_instr *in = e->in;
	bool shaded = (in->flags & TB_SPHERE_SHADED) != 0;
	bool spec = shaded && (in->flags & TB_SPHERE_SPECULAR);
	*sk = (struct sphere_k){ e->tab[1].base, e->tab[2].base,
				 e->tab[3].base, in->u.sphere.zr,
				 in->u.sphere.nlz, in->u.sphere.nhz,
				 in->u.sphere.colour };
	/* the square-root and shading tables are 64 wide (tables.c) */
	for (int t = 1; t <= 3; t++)
		if (e->tab[t].base && e->tab[t].w != 64)
			return NULL;
	if (!shaded)
		return sk->sqrt ? row_flat_sqrt : row_flat;
	if (!sk->sqrt) /* bound whenever shading reads it (tables_used) */
		return NULL;
	return spec ? row_specular : row_diffuse;
}

/* Any other table geometry: sphere_shade itself per pixel. */
static void sphere_row(const struct tb_exec *e, int x0, int y, int n,
		       bool *inside, uint32_t *colour, uint32_t *depth)
{
	for (int j = 0; j < n; j++)
		inside[j] = sphere_pixel(e, x0 + j, y, &colour[j], &depth[j]);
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
	fast_sphere_fn simd = fast_sphere_simd(e);
	if (simd) {
		simd(e, &acc);
		pce_acc_flush(e, &acc);
		return;
	}
	pl_span_fn span = pl_span_choose(pl, true, true);
	bool inside[TB_QUAD_W];
	uint32_t colour[TB_QUAD_W], depth[TB_QUAD_W];
	struct sphere_k sk;
	sphere_row_fn row = sphere_rows(e, &sk);
	for (int y = r->y; y < r->y + r->h; y++) {
		if (row)
			row(e, &sk, r->x, y, r->w, inside, colour, depth);
		else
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

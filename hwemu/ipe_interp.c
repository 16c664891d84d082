/*
 * The IPE's linear function interpolators (§2.1, §3.3, Figure 6):
 * f(x, y) = A*x + B*y + C for up to four edges, r, g, b and z. Edge values
 * classify a pixel 'in' (f > 0), 'on' (f == 0) or 'out' (f < 0); colours
 * and depth are fixed point (>> 16) clamped to 8 and 32 bits. Exact: the
 * hardware's 46-bit depth interpolator is modelled as 64-bit arithmetic on
 * coefficients the IOP bounds (|A|, |B| <= 2^50, |C| <= 2^61), so stepping
 * by 5A / 4B (reference path) and evaluating per row (fast path) agree.
 */
#include "board_priv.h"

int64_t interp_eval(const tb_linfn *f, int x, int y)
{
	return f->a * x + f->b * y + f->c;
}

bool interp_drawable(const int64_t *ev, int nedges, uint32_t flags)
{
	for (int k = 0; k < nedges; k++) {
		if (ev[k] > 0)
			continue;
		if (ev[k] == 0 && (flags & TB_POLY_ON_EDGE(k)))
			continue;
		return false;
	}
	return true;
}

static int64_t floor_div(int64_t n, int64_t d) /* d > 0 */
{
	int64_t q = n / d;
	return (n % d != 0 && n < 0) ? q - 1 : q;
}

static int64_t ceil_div(int64_t n, int64_t d) /* d > 0 */
{
	int64_t q = n / d;
	return (n % d != 0 && n > 0) ? q + 1 : q;
}

bool interp_row_span(const struct tb_instr *in, int y, int lo, int hi,
		     int *x0, int *x1)
{
	int64_t l = lo, h = hi;
	for (int k = 0; k < in->u.poly.nedges && l <= h; k++) {
		const tb_linfn *e = &in->u.poly.edge[k];
		int64_t d = e->b * y + e->c;
		/* need a*x + d >= t: t = 0 when 'on' is drawable, else 1 */
		int64_t t = (in->flags & TB_POLY_ON_EDGE(k)) ? 0 : 1;
		if (e->a == 0) {
			if (d < t)
				return false;
		} else if (e->a > 0) {
			int64_t m = ceil_div(t - d, e->a);
			if (m > l)
				l = m;
		} else {
			int64_t m = floor_div(d - t, -e->a);
			if (m < h)
				h = m;
		}
	}
	if (l > h)
		return false;
	*x0 = (int)l;
	*x1 = (int)h;
	return true;
}

bool interp_is_flat(const struct tb_instr *in)
{
	const tb_linfn *c[3] = { &in->u.poly.r, &in->u.poly.g,
				 &in->u.poly.b };
	for (int k = 0; k < 3; k++)
		if (c[k]->a != 0 || c[k]->b != 0)
			return false;
	return true;
}

void interp_start(struct ipe_interp *p, const tb_linfn *f, int x, int y)
{
	p->v = interp_eval(f, x, y);
	p->a5 = f->a * TB_IPE_COLS;
	p->b4 = f->b * TB_IPE_ROWS;
}

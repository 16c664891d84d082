/*
 * Lines by the normalised edge function (§4.1, §4.4, Figure 10): the
 * distance function d = (A x + B y + C) / sqrt(A^2 + B^2) is the
 * perpendicular distance to the centre line, compared at each scan step
 * with the line width (1, 2 or 4 pixels, scaled by the major axis so that
 * every major-axis step gets that many pixels); two perpendicular edge
 * functions p0, p1 through the endpoints bound the segment. Colour and z
 * are interpolated along the line; depth cueing and anti-aliasing scale
 * the colour by one table in pixel memory indexed by z's high byte and the
 * distance to the centre line (1/16 pixel) as the low byte. In an AA
 * line's endpoint regions (a perpendicular function negative) the index
 * is a radial distance approximation, max + min/4 + min/8 of the two
 * distances; a polygon outline's corners (OUTLINE, Figure 11) take the
 * min / max of the two edges' distances instead. Line style reads row 0
 * of a pattern array at the position
 * along the line. Approximates: the scan visits the band |d| <= reach of
 * each scan line (what the staircase walks across the width); the paper
 * does not give its exact endpoint rule or index scales.
 */
#include "board_priv.h"
#include "line_shade.h"

static int64_t rd64(const uint32_t *w)
{
	return (int64_t)((uint64_t)w[0] | (uint64_t)w[1] << 32);
}

static void read_full(const uint32_t *w, struct line_seg *s)
{
	s->bbox = (tb_rect){ (int32_t)w[0], (int32_t)w[1], (int32_t)w[2],
			     (int32_t)w[3] };
	tb_linfn *f[7] = { &s->d, &s->p0, &s->p1, &s->r, &s->g, &s->b,
			   &s->z };
	for (int k = 0; k < 7; k++) {
		const uint32_t *p = w + 4 + k * TB_LINFN_WORDS;
		f[k]->a = rd64(p);
		f[k]->b = rd64(p + 2);
		f[k]->c = rd64(p + 4);
	}
}

/* COMPACT: the box packed in two words, d..b as int32 triples relative to
 * the box's corner, z in full */
static void read_compact(const uint32_t *w, struct line_seg *s)
{
	s->bbox = (tb_rect){ (int)(w[0] & 0xffff), (int)(w[0] >> 16),
			     (int)(w[1] & 0xffff), (int)(w[1] >> 16) };
	tb_linfn *f[6] = { &s->d, &s->p0, &s->p1, &s->r, &s->g, &s->b };
	for (int k = 0; k < 6; k++) {
		const uint32_t *p = w + 2 + 3 * k;
		f[k]->a = (int32_t)p[0];
		f[k]->b = (int32_t)p[1];
		f[k]->c = (int64_t)(int32_t)p[2] - f[k]->a * s->bbox.x -
			  f[k]->b * s->bbox.y;
	}
	const uint32_t *p = w + 2 + 18;
	s->z.a = rd64(p);
	s->z.b = rd64(p + 2);
	s->z.c = rd64(p + 4);
}

void line_seg_read(const uint32_t *w, uint32_t flags, struct line_seg *s)
{
	if (flags & TB_POLYLINE_COMPACT)
		read_compact(w, s);
	else
		read_full(w, s);
}

static int64_t div_floor(int64_t n, int64_t d) /* d > 0 */
{
	int64_t q = n / d;
	return (n % d != 0 && n < 0) ? q - 1 : q;
}

/* narrows [*l, *h] to the x with lo <= a x + k <= hi */
static void clip(int64_t *l, int64_t *h, int64_t a, int64_t k, int64_t lo,
		 int64_t hi)
{
	if (a == 0) {
		if (k < lo || k > hi)
			*h = *l - 1;
		return;
	}
	if (a < 0) {
		int64_t t = lo;
		a = -a;
		k = -k;
		lo = -hi;
		hi = -t;
	}
	int64_t x0 = -div_floor(-(lo - k), a), x1 = div_floor(hi - k, a);
	if (x0 > *l)
		*l = x0;
	if (x1 < *h)
		*h = x1;
}

static int64_t mag(int64_t v)
{
	return v < 0 ? -v : v;
}

/* half the line width in distance units: W / 2 times the major axis's
 * share of the normal (16.16), so a major-axis step has W pixels */
static int64_t half_width(const struct tb_exec *e, const struct line_seg *s)
{
	int64_t w = (int64_t)1 << TB_POLYLINE_WIDTH(e->in->flags);
	int64_t m = mag(s->d.a) > mag(s->d.b) ? mag(s->d.a) : mag(s->d.b);
	return w * m / 2;
}

void line_band(const struct tb_exec *e, const struct line_seg *s,
	       int64_t lo[3], int64_t hi[3])
{
	bool aa = (e->in->flags & TB_POLYLINE_AA) != 0;
	int64_t reach = aa ? e->in->u.polyline.filter : half_width(e, s);
	int64_t margin = aa ? e->in->u.polyline.filter : 0;
	/* aliased: -T <= d < T; AA: |d| <= F */
	lo[0] = -reach;
	hi[0] = aa ? reach : reach - 1;
	lo[1] = lo[2] = -margin;
	hi[1] = hi[2] = INT64_MAX / 4;
}

bool line_row_span(const struct tb_exec *e, const struct line_seg *s, int y,
		   int *x0, int *x1)
{
	const tb_rect *bb = &s->bbox;
	if (bb->w <= 0 || y < bb->y || y >= bb->y + bb->h)
		return false;
	int64_t l = bb->x, h = bb->x + bb->w - 1;
	int64_t lo[3], hi[3];
	line_band(e, s, lo, hi);
	clip(&l, &h, s->d.a, s->d.b * y + s->d.c, lo[0], hi[0]);
	clip(&l, &h, s->p0.a, s->p0.b * y + s->p0.c, lo[1], hi[1]);
	clip(&l, &h, s->p1.a, s->p1.b * y + s->p1.c, lo[2], hi[2]);
	if (l > h)
		return false;
	*x0 = (int)l;
	*x1 = (int)h;
	return true;
}

bool line_pixel(const struct tb_exec *e, const struct line_seg *s, int x,
		int y, uint32_t *colour, uint32_t *z)
{
	struct line_vals v = {
		interp_eval(&s->d, x, y), interp_eval(&s->p0, x, y),
		interp_eval(&s->p1, x, y), interp_eval(&s->r, x, y),
		interp_eval(&s->g, x, y), interp_eval(&s->b, x, y),
		interp_eval(&s->z, x, y)
	};
	return line_shade(e, &v, colour, z);
}

bool line_shade(const struct tb_exec *e, const struct line_vals *v,
		uint32_t *colour, uint32_t *z)
{
	return line_shade_k(e, v, colour, z, e->in->flags,
			    TB_POLYLINE_STYLE_PSEUDO_OF(e->in->u.polyline.style)
				    != 0);
}

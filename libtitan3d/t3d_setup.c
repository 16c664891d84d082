/*
 * Perspective divide, scaling, integer conversion and engine setup (§5's
 * last pipeline tasks; §2.1: "the linear function representation ...
 * reduces pipeline setup code"): clipped vertices become window-space
 * points with T3D_SUBPIXEL_BITS fractional bits, then a primitive becomes
 * what the board evaluates: a bounding box, edge functions positive inside
 * (tb_edge_through's convention, top-left rule for pixels exactly on an
 * edge) and linear functions for colour (8.16) and z (32.16). The
 * functions are fitted in double and rounded to the board's integers, so
 * a value at a pixel centre can differ from the exact interpolation by a
 * rounding step; gradients are capped at 2^48 per pixel (an edge-on
 * polygon's z) to respect the packet's bounds.
 */
#include <math.h>

#include "t3d_pipe.h"

#define COEF_CAP 281474976710656.0 /* 2^48 */

/* llround, inline for the values the pipeline meets: below 2^52 in
 * magnitude the conversion toward zero is exact and so is the fraction
 * v - i, and a fraction of one half or more rounds away from zero as
 * llround does (no v + 0.5, whose own rounding is wrong just below a
 * half). Larger values and NaN go to llround itself. */
static inline int64_t round_away(double v)
{
	if (!(fabs(v) < 4503599627370496.0)) /* 2^52 */
		return llround(v);
	int64_t i = (int64_t)v;
	double f = v - (double)i;
	return i + (f >= 0.5) - (f <= -0.5);
}

#ifdef __SSE2__
/* round_away of both lanes, when both are below 2^51 in magnitude (false
 * otherwise, NaN too: the caller then rounds them one by one). Adding
 * 1.5 * 2^52 rounds to the nearest integer, ties to even, exactly; v - r
 * is exact, and a tie that went toward zero (v - r = +1/2 with v > 0,
 * -1/2 with v < 0) moves one away from it. The sum's bits less the
 * constant's are the integer (two's complement); *rd, if asked for, the
 * same integer as a double. */
static inline __attribute__((always_inline))
bool round_away2(__m128d v, __m128i *ri, __m128d *rd)
{
	const __m128d big = _mm_set1_pd(6755399441055744.0); /* 1.5 * 2^52 */
	const __m128d lim = _mm_set1_pd(2251799813685248.0); /* 2^51 */
	const __m128d zero = _mm_setzero_pd();
	__m128d av = _mm_andnot_pd(_mm_set1_pd(-0.0), v);

	if (_mm_movemask_pd(_mm_cmplt_pd(av, lim)) != 3)
		return false;
	__m128d t = _mm_add_pd(v, big);
	__m128d r = _mm_sub_pd(t, big);
	__m128d d = _mm_sub_pd(v, r);
	__m128d up = _mm_and_pd(_mm_cmpeq_pd(d, _mm_set1_pd(0.5)),
				_mm_cmpgt_pd(v, zero));
	__m128d dn = _mm_and_pd(_mm_cmpeq_pd(d, _mm_set1_pd(-0.5)),
				_mm_cmplt_pd(v, zero));
	__m128i i = _mm_sub_epi64(_mm_castpd_si128(t), _mm_castpd_si128(big));
	/* a true mask is -1 */
	*ri = _mm_add_epi64(_mm_sub_epi64(i, _mm_castpd_si128(up)),
			    _mm_castpd_si128(dn));
	if (rd) {
		const __m128d one = _mm_set1_pd(1.0);
		*rd = _mm_sub_pd(_mm_add_pd(r, _mm_and_pd(up, one)),
				 _mm_and_pd(dn, one));
	}
	return true;
}

/* both lanes of v clamped to [lo, hi] as v < lo ? lo : v > hi ? hi : v
 * does it: MAXPD and MINPD return their second operand for a NaN, and
 * for equal zeros, so the operand order keeps the C expression's -0 and
 * NaN */
static inline __attribute__((always_inline))
__m128d clamp2(__m128d v, double lo, double hi)
{
	return _mm_min_pd(_mm_set1_pd(hi), _mm_max_pd(_mm_set1_pd(lo), v));
}
#endif

void t3d_project(const t3d_vport *vp, const t3d_cvert *c, t3d_svert *s)
{
	double w = c->clip[3] > 1e-300 ? c->clip[3] : 1e-300;
#ifdef __SSE2__
	{
		/* x and y side by side, each lane the scalar code's
		 * operations below in the same order: 1 - yn is 1 + -yn */
		__m128d n = _mm_div_pd(_mm_loadu_pd(c->clip), _mm_set1_pd(w));
		n = _mm_xor_pd(n, _mm_set_pd(-0.0, 0.0));
		__m128d a = _mm_mul_pd(_mm_add_pd(_mm_set1_pd(1.0), n),
				       _mm_loadu_pd(&vp->w));
		a = _mm_mul_pd(a, _mm_set1_pd(0.5));
		a = _mm_sub_pd(_mm_add_pd(_mm_loadu_pd(&vp->x), a),
			       _mm_set1_pd(0.5));
		a = _mm_mul_pd(clamp2(a, -(1 << 20), 1 << 20),
			       _mm_set1_pd(T3D_SUBPIXEL));
		__m128i xy;
		if (round_away2(a, &xy, NULL)) {
			s->x = (int32_t)_mm_cvtsi128_si32(xy);
			s->y = (int32_t)_mm_cvtsi128_si32(
				_mm_unpackhi_epi64(xy, xy));
		} else {
			double t[2];
			_mm_storeu_pd(t, a);
			s->x = (int32_t)round_away(t[0]);
			s->y = (int32_t)round_away(t[1]);
		}
		double zw = (c->clip[2] / w + 1) / 2 * T3D_Z_MAX;
		s->z = zw < 0 ? 0 : zw > T3D_Z_MAX ? T3D_Z_MAX : zw;
		_mm_storeu_pd(s->rgb, _mm_mul_pd(_mm_set1_pd(255.0),
				      clamp2(_mm_loadu_pd(c->rgb), 0, 1)));
		double v = c->rgb[2];
		s->rgb[2] = 255.0 * (v < 0 ? 0 : v > 1 ? 1 : v);
		s->w = w;
		s->uv[0] = c->uv[0];
		s->uv[1] = c->uv[1];
		s->alpha = 255.0 * (c->alpha < 0 ? 0 : c->alpha > 1 ? 1 :
				    c->alpha);
		return;
	}
#endif
	double xn = c->clip[0] / w, yn = c->clip[1] / w, zn = c->clip[2] / w;
	/* pixel i covers [i - 1/2, i + 1/2): its centre is the integer */
	double xw = vp->x + (xn + 1) * vp->w / 2 - 0.5;
	double yw = vp->y + (1 - yn) * vp->h / 2 - 0.5;
	double zw = (zn + 1) / 2 * T3D_Z_MAX;
	double lim = 1 << 20;

	xw = xw < -lim ? -lim : xw > lim ? lim : xw;
	yw = yw < -lim ? -lim : yw > lim ? lim : yw;
	s->x = (int32_t)round_away(xw * T3D_SUBPIXEL);
	s->y = (int32_t)round_away(yw * T3D_SUBPIXEL);
	s->z = zw < 0 ? 0 : zw > T3D_Z_MAX ? T3D_Z_MAX : zw;
	T3D_UNROLL
	for (int k = 0; k < 3; k++) {
		double v = c->rgb[k];
		s->rgb[k] = 255.0 * (v < 0 ? 0 : v > 1 ? 1 : v);
	}
	s->w = w;
	s->uv[0] = c->uv[0];
	s->uv[1] = c->uv[1];
	s->alpha = 255.0 * (c->alpha < 0 ? 0 : c->alpha > 1 ? 1 : c->alpha);
}

static inline tb_linfn edge_fn(int32_t x0, int32_t y0, int32_t x1,
			       int32_t y1)
{
	/* f at pixel (x, y) = dy (S x - x0) - dx (S y - y0), S the subpixel
	 * scale: tb_edge_through of the points scaled by S, times S */
	int64_t dx = (int64_t)x1 - x0, dy = (int64_t)y1 - y0;
	tb_linfn f = { dy * T3D_SUBPIXEL, -dx * T3D_SUBPIXEL,
		       dx * y0 - dy * x0 };
	return f;
}

tb_linfn t3d_edge_function(int32_t x0, int32_t y0, int32_t x1, int32_t y1)
{
	return edge_fn(x0, y0, x1, y1);
}

static int64_t cap(double v)
{
	if (v > COEF_CAP)
		v = COEF_CAP;
	if (v < -COEF_CAP)
		v = -COEF_CAP;
	return round_away(v);
}

/* what the linear functions of one triangle share: its vertices in
 * pixels relative to v0, and the determinant */
typedef struct tri_frame {
	double x0, y0, x10, y10, x20, y20, det;
} tri_frame;

static inline void frame(const t3d_svert *v0, const t3d_svert *v1,
			 const t3d_svert *v2, tri_frame *t)
{
	const double s = 1.0 / T3D_SUBPIXEL;
	t->x0 = v0->x * s;
	t->y0 = v0->y * s;
	t->x10 = (v1->x - v0->x) * s;
	t->y10 = (v1->y - v0->y) * s;
	t->x20 = (v2->x - v0->x) * s;
	t->y20 = (v2->y - v0->y) * s;
	t->det = t->x10 * t->y20 - t->x20 * t->y10;
}

static inline __attribute__((always_inline))
tb_linfn fit(const tri_frame *t, double val0, double val1, double val2,
	     double scale)
{
	double f0 = val0 * scale, f10 = (val1 - val0) * scale;
	double f20 = (val2 - val0) * scale;
	tb_linfn f;

	if (t->det == 0)
		return (tb_linfn){ 0, 0, round_away(f0) };
	f.a = cap((f10 * t->y20 - f20 * t->y10) / t->det);
	f.b = cap((t->x10 * f20 - t->x20 * f10) / t->det);
	f.c = round_away(f0 - (double)f.a * t->x0 - (double)f.b * t->y0);
	return f;
}

tb_linfn t3d_linear_function(const t3d_svert *v0, const t3d_svert *v1,
			     const t3d_svert *v2, const double val[3],
			     double scale)
{
	tri_frame t;

	frame(v0, v1, v2, &t);
	return fit(&t, val[0], val[1], val[2], scale);
}

/* twice the signed area in subpixel units; > 0 when the points go
 * clockwise on the y-down screen */
static int64_t cross(const t3d_svert *a, const t3d_svert *b,
		     const t3d_svert *c)
{
	return ((int64_t)b->x - a->x) * ((int64_t)c->y - a->y) -
	       ((int64_t)c->x - a->x) * ((int64_t)b->y - a->y);
}

static int ceil_div(int64_t n, int64_t d)
{
	return (int)(n >= 0 ? (n + d - 1) / d : -((-n) / d));
}

static int floor_div(int64_t n, int64_t d)
{
	return (int)(n >= 0 ? n / d : -((-n + d - 1) / d));
}

/* the bounding box of the pixel centres inside the points' extent,
 * cut to the window; false when empty */
static bool bbox(const t3d_vport *vp, const t3d_svert *v, int n,
		 t3d_poly_setup *out)
{
	int32_t minx = v[0].x, maxx = v[0].x, miny = v[0].y, maxy = v[0].y;

	for (int i = 1; i < n; i++) {
		minx = v[i].x < minx ? v[i].x : minx;
		maxx = v[i].x > maxx ? v[i].x : maxx;
		miny = v[i].y < miny ? v[i].y : miny;
		maxy = v[i].y > maxy ? v[i].y : maxy;
	}
	int x0 = ceil_div(minx, T3D_SUBPIXEL), x1 = floor_div(maxx, T3D_SUBPIXEL);
	int y0 = ceil_div(miny, T3D_SUBPIXEL), y1 = floor_div(maxy, T3D_SUBPIXEL);
	x0 = x0 < 0 ? 0 : x0;
	y0 = y0 < 0 ? 0 : y0;
	x1 = x1 >= vp->win_w ? vp->win_w - 1 : x1;
	y1 = y1 >= vp->win_h ? vp->win_h - 1 : y1;
	if (x1 < x0 || y1 < y0)
		return false;
	out->x = x0;
	out->y = y0;
	out->w = x1 - x0 + 1;
	out->h = y1 - y0 + 1;
	return true;
}

/* edges v[k] -> v[k+1], negated when the polygon winds the other way, and
 * the top-left rule: 'on' pixels belong to edges whose inside lies to
 * their right (A > 0) or, for horizontal edges, below (B > 0) */
static void edges(const t3d_svert *v, int n, bool negate, t3d_poly_setup *out)
{
	out->nedges = n;
	out->flags = 0;
	for (int k = 0; k < n; k++) {
		const t3d_svert *a = &v[k], *b = &v[k + 1 < n ? k + 1 : 0];
		tb_linfn e = edge_fn(a->x, a->y, b->x, b->y);
		if (negate) {
			e.a = -e.a;
			e.b = -e.b;
			e.c = -e.c;
		}
		if (e.a > 0 || (e.a == 0 && e.b > 0))
			out->flags |= TB_POLY_ON_EDGE(k);
		out->edge[k] = e;
	}
}

#ifdef __SSE2__
/* fit's functions for two attributes at once (lane by lane the same
 * operations in the same order) with scale 2^16; false when a value is
 * out of round_away2's range (the caller fits them one by one) */
static inline __attribute__((always_inline))
bool fit2(const tri_frame *t, __m128d a0, __m128d a1, __m128d a2,
	  tb_linfn *lo, tb_linfn *hi)
{
	const __m128d sc = _mm_set1_pd(1 << TB_COLOR_FRAC);
	const __m128d det = _mm_set1_pd(t->det);
	__m128d f0 = _mm_mul_pd(a0, sc);
	__m128d f10 = _mm_mul_pd(_mm_sub_pd(a1, a0), sc);
	__m128d f20 = _mm_mul_pd(_mm_sub_pd(a2, a0), sc);
	__m128d a = _mm_div_pd(_mm_sub_pd(_mm_mul_pd(f10, _mm_set1_pd(t->y20)),
					  _mm_mul_pd(f20, _mm_set1_pd(t->y10))),
			       det);
	__m128d b = _mm_div_pd(_mm_sub_pd(_mm_mul_pd(_mm_set1_pd(t->x10), f20),
					  _mm_mul_pd(_mm_set1_pd(t->x20), f10)),
			       det);
	__m128i ia, ib, ic;
	__m128d da, db;
	if (!round_away2(clamp2(a, -COEF_CAP, COEF_CAP), &ia, &da) ||
	    !round_away2(clamp2(b, -COEF_CAP, COEF_CAP), &ib, &db))
		return false;
	__m128d c = _mm_sub_pd(_mm_sub_pd(f0, _mm_mul_pd(da, _mm_set1_pd(t->x0))),
			       _mm_mul_pd(db, _mm_set1_pd(t->y0)));
	if (!round_away2(c, &ic, NULL))
		return false;
	int64_t A[2], B[2], C[2];
	_mm_storeu_si128((__m128i *)A, ia);
	_mm_storeu_si128((__m128i *)B, ib);
	_mm_storeu_si128((__m128i *)C, ic);
	*lo = (tb_linfn){ A[0], B[0], C[0] };
	*hi = (tb_linfn){ A[1], B[1], C[1] };
	return true;
}
#endif

/* colour and depth through one frame (t3d_linear_function's values) */
static void attributes(const t3d_svert *v0, const t3d_svert *v1,
		       const t3d_svert *v2, t3d_poly_setup *out)
{
	tb_linfn *c[3] = { &out->r, &out->g, &out->b };
	tri_frame t;

	frame(v0, v1, v2, &t);
	out->a = (tb_linfn){ 0, 0, 0 }; /* t3d_setup_alpha sets it */
#ifdef __SSE2__
	_Static_assert(TB_COLOR_FRAC == TB_Z_FRAC, "fit2's one scale");
	/* (z, r) and (g, b) */
	if (t.det != 0 &&
	    fit2(&t, _mm_set_pd(v0->rgb[0], v0->z), _mm_set_pd(v1->rgb[0], v1->z),
		 _mm_set_pd(v2->rgb[0], v2->z), &out->z, &out->r) &&
	    fit2(&t, _mm_loadu_pd(v0->rgb + 1), _mm_loadu_pd(v1->rgb + 1),
		 _mm_loadu_pd(v2->rgb + 1), &out->g, &out->b)) {
		T3D_UNROLL
		for (int k = 0; k < 3; k++)
			c[k]->c += 1 << (TB_COLOR_FRAC - 1);
		return;
	}
#endif
	T3D_UNROLL
	for (int k = 0; k < 3; k++) {
		*c[k] = fit(&t, v0->rgb[k], v1->rgb[k], v2->rgb[k],
			    1 << TB_COLOR_FRAC);
		c[k]->c += 1 << (TB_COLOR_FRAC - 1); /* the board floors */
	}
	out->z = fit(&t, v0->z, v1->z, v2->z, 1 << TB_Z_FRAC);
}

bool t3d_setup_triangle(const t3d_vport *vp, const t3d_svert v[3],
			t3d_poly_setup *out)
{
	int64_t area = cross(&v[0], &v[1], &v[2]);

	if (area == 0 || !bbox(vp, v, 3, out))
		return false;
	/* tb_edge_through is positive inside a counter-clockwise (on screen)
	 * triangle, where area < 0 */
	edges(v, 3, area > 0, out);
	attributes(&v[0], &v[1], &v[2], out);
	return true;
}

bool t3d_setup_texture(const t3d_vport *vp, const t3d_svert v[3],
		       t3d_poly_setup *out)
{
	double iw[3], m = 0, umax = 1;

	if (!t3d_setup_triangle(vp, v, out))
		return false;
	for (int i = 0; i < 3; i++) {
		if (v[i].uv[0] < 0 || v[i].uv[1] < 0 || !(v[i].w > 0))
			return false;
		iw[i] = 1 / v[i].w;
		m = iw[i] > m ? iw[i] : m;
		for (int k = 0; k < 2; k++)
			umax = v[i].uv[k] > umax ? v[i].uv[k] : umax;
	}
	/* the largest Q the inverse table resolves, or less so that U, V
	 * stay inside the board's 20 bits */
	double qmax = 4095.0 * 4096.0, ulim = 1048575.0 * 4096.0 / umax;
	qmax = (qmax < ulim ? qmax : ulim) * 0.999;
	double q[3], uq[3], vq[3];
	for (int i = 0; i < 3; i++) {
		q[i] = qmax * iw[i] / m;
		uq[i] = v[i].uv[0] * q[i];
		vq[i] = v[i].uv[1] * q[i];
	}
	tri_frame t;
	frame(&v[0], &v[1], &v[2], &t);
	out->r = fit(&t, uq[0], uq[1], uq[2], 1);
	out->g = fit(&t, vq[0], vq[1], vq[2], 1);
	out->b = fit(&t, q[0], q[1], q[2], 1);
	return true;
}

void t3d_setup_alpha(const t3d_svert v[3], t3d_poly_setup *out)
{
	tb_linfn *c[3] = { &out->r, &out->g, &out->b };
	tri_frame t;

	frame(&v[0], &v[1], &v[2], &t);
	out->a = fit(&t, v[0].alpha, v[1].alpha, v[2].alpha, 1 << TB_COLOR_FRAC);
	out->a.c += 1 << (TB_COLOR_FRAC - 1);
	/* premultiplied colours: c * alpha / 255 at each vertex */
	for (int k = 0; k < 3; k++) {
		double val[3];
		for (int i = 0; i < 3; i++)
			val[i] = v[i].rgb[k] * v[i].alpha / 255.0;
		*c[k] = fit(&t, val[0], val[1], val[2], 1 << TB_COLOR_FRAC);
		c[k]->c += 1 << (TB_COLOR_FRAC - 1);
	}
}

static bool fits(const tb_linfn *f, const t3d_svert *p, double want,
		 double tol)
{
	double x = (double)p->x / T3D_SUBPIXEL, y = (double)p->y / T3D_SUBPIXEL;
	return fabs((double)f->a * x + (double)f->b * y + (double)f->c -
		    want) <= tol;
}

bool t3d_setup_quad(const t3d_vport *vp, const t3d_svert v[4],
		    t3d_poly_setup *out)
{
	int64_t c[4];

	for (int k = 0; k < 4; k++)
		c[k] = cross(&v[k], &v[(k + 1) % 4], &v[(k + 2) % 4]);
	for (int k = 0; k < 4; k++)
		if (c[k] == 0 || (c[k] > 0) != (c[0] > 0))
			return false; /* not strictly convex */
	if (!bbox(vp, v, 4, out))
		return false;
	edges(v, 4, c[0] > 0, out);
	attributes(&v[0], &v[1], &v[2], out);
	/* the fourth vertex must lie on the planes fitted through three:
	 * within half a colour step and 2^-16 of the depth range */
	const tb_linfn *ch[3] = { &out->r, &out->g, &out->b };
	for (int k = 0; k < 3; k++)
		if (!fits(ch[k], &v[3], v[3].rgb[k] * 65536.0 + 32768.0, 32768.0))
			return false;
	return fits(&out->z, &v[3], v[3].z * 65536.0, 65536.0 * 65536.0);
}

void t3d_setup_line(const t3d_vport *vp, const t3d_svert *a,
		    const t3d_svert *b, double grow, tb_line_seg *out)
{
	const t3d_svert *p[2] = { a, b };
	int xy[2][2], rgb[2][3];
	uint32_t z[2];

	for (int i = 0; i < 2; i++) {
		int x = floor_div((int64_t)p[i]->x + T3D_SUBPIXEL / 2, T3D_SUBPIXEL);
		int y = floor_div((int64_t)p[i]->y + T3D_SUBPIXEL / 2, T3D_SUBPIXEL);
		xy[i][0] = x < 0 ? 0 : x >= vp->win_w ? vp->win_w - 1 : x;
		xy[i][1] = y < 0 ? 0 : y >= vp->win_h ? vp->win_h - 1 : y;
		for (int k = 0; k < 3; k++)
			rgb[i][k] = (int)round_away(p[i]->rgb[k]);
		z[i] = (uint32_t)round_away(p[i]->z);
	}
	tb_line_setup(out, xy[0][0], xy[0][1], xy[1][0], xy[1][1], grow,
		      rgb[0], rgb[1], z[0], z[1]);
	/* the box inside the window, not just the quadrant */
	int x1 = out->x + out->w - 1, y1 = out->y + out->h - 1;
	x1 = x1 >= vp->win_w ? vp->win_w - 1 : x1;
	y1 = y1 >= vp->win_h ? vp->win_h - 1 : y1;
	out->w = x1 - out->x + 1;
	out->h = y1 - out->y + 1;
}

void t3d_pixel_centre(const t3d_vport *vp, const t3d_svert *v, int xy[2])
{
	int x = floor_div((int64_t)v->x + T3D_SUBPIXEL / 2, T3D_SUBPIXEL);
	int y = floor_div((int64_t)v->y + T3D_SUBPIXEL / 2, T3D_SUBPIXEL);
	xy[0] = x < 0 ? 0 : x >= vp->win_w ? vp->win_w - 1 : x;
	xy[1] = y < 0 ? 0 : y >= vp->win_h ? vp->win_h - 1 : y;
}

void t3d_setup_outline(const t3d_vport *vp, const t3d_svert *o,
		       const t3d_svert *p, const t3d_svert *q,
		       const t3d_svert *r, double grow, tb_line_seg *out)
{
	int O[2], P[2], Q[2], R[2], rgb[3] = { 0, 0, 0 };
	tb_line_seg e;

	/* box, colour and depth as the line p -> q has them */
	t3d_setup_line(vp, p, q, grow, out);
	tb_linfn cap[2] = { out->p0, out->p1 }; /* its ends' perpendiculars */
	t3d_pixel_centre(vp, o, O);
	t3d_pixel_centre(vp, p, P);
	t3d_pixel_centre(vp, q, Q);
	t3d_pixel_centre(vp, r, R);
	tb_outline_setup(&e, O, P, Q, R, grow, rgb, 0);
	out->d = e.d;
	/* outside a corner the filter takes the larger distance, so what
	 * it draws reaches to where both edges are 'grow' away: beyond the
	 * vertex by grow / sin(half the angle). A corner sharper than 29
	 * degrees (four times grow, SVG's default miter limit) ends in its
	 * perpendicular instead, as a line end does: a square cap rather
	 * than a spike */
	int x0 = out->x, y0 = out->y, x1 = out->x + out->w - 1;
	int y1 = out->y + out->h - 1;
	const tb_linfn *adj[2] = { &e.p0, &e.p1 };
	tb_linfn *end[2] = { &out->p0, &out->p1 };
	const int *at[2] = { P, Q };
	for (int k = 0; k < 2; k++) {
		double a1 = e.d.a, b1 = e.d.b, a2 = adj[k]->a, b2 = adj[k]->b;
		double det = a1 * b2 - b1 * a2, g = -grow * 65536;
		/* the inward normals' dot product is -cos(corner angle) */
		bool sharp = a1 * a2 + b1 * b2 < -0.875 * 65536.0 * 65536.0;
		*end[k] = sharp ? cap[k] : *adj[k];
		if (sharp || fabs(det) < 1e-9 * 65536.0 * 65536.0)
			continue;
		/* the offset lines through the vertex's pixel centre */
		double dx = (g * b2 - b1 * g) / det, dy = (a1 * g - g * a2) / det;
		double len = hypot(dx, dy), lim = 4 * grow;
		if (len > lim) {
			dx *= lim / len;
			dy *= lim / len;
		}
		int cx = (int)floor(at[k][0] + dx), cy = (int)floor(at[k][1] + dy);
		x0 = cx < x0 ? cx : x0;
		y0 = cy < y0 ? cy : y0;
		x1 = cx + 1 > x1 ? cx + 1 : x1;
		y1 = cy + 1 > y1 ? cy + 1 : y1;
	}
	x0 = x0 < 0 ? 0 : x0;
	y0 = y0 < 0 ? 0 : y0;
	x1 = x1 >= vp->win_w ? vp->win_w - 1 : x1;
	y1 = y1 >= vp->win_h ? vp->win_h - 1 : y1;
	out->x = x0;
	out->y = y0;
	out->w = x1 - x0 + 1;
	out->h = y1 - y0 + 1;
}

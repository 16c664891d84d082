/*
 * The COMPOSITE kernel (ISA 3; §4.5 compositing, §3.3 PCE chain scan_line
 * -> draw_dma / draw_copy / draw_flat -> composite -> memop_rmw): each
 * destination pixel of the rectangle reads its source and mask operands
 * (solid, DATA rows brought by the IOP's DMA, or SRC_QUAD read in full
 * first, like an area copy, so overlap is correct in any scan order),
 * combines them with the destination word as pixman does
 * (compositing.c) and writes the result through the pixel logic's clip
 * mask. An X8R8G8B8 destination reads its bits 24-31 as 0xff (they are
 * written with the result's alpha, as pixman's fast paths write them),
 * except that OVER leaves a pixel whose mask is 0 as it is (the fast path
 * then does not even store it: most of a glyph or trapezoid mask).
 * Two implementations that must agree bit for bit: rows at a time, with
 * loops of their own for the operations text and fills use most (fast
 * path), and each IPE's own pixels (reference path). Exact.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render_composite.h"

#if defined(__SSE2__)
#include <emmintrin.h>

/* MUL_UN8 on 16-bit lanes: (t * 257) >> 16 equals (t + (t >> 8)) >> 8
 * for every t = c * a + 0x80 below 2^16 (checked over all of them) */
static inline __m128i mul16(__m128i x, __m128i a)
{
	__m128i t = _mm_add_epi16(_mm_mullo_epi16(x, a), _mm_set1_epi16(0x80));
	return _mm_mulhi_epu16(t, _mm_set1_epi16(0x101));
}

static inline __m128i alpha16(__m128i x) /* each pixel's alpha lane */
{
	x = _mm_shufflelo_epi16(x, _MM_SHUFFLE(3, 3, 3, 3));
	return _mm_shufflehi_epi16(x, _MM_SHUFFLE(3, 3, 3, 3));
}

/* Four pixels of OVER: v = s' + d (255 - sa'), s' = s IN the mask's
 * alpha (m NULL: none), as the scalar loop computes it. */
static inline void over4_ma(const uint32_t *d, __m128i sv, bool has_m,
			    __m128i ma, uint32_t xa, uint32_t *v)
{
	const __m128i z = _mm_setzero_si128();
	__m128i dv = _mm_or_si128(_mm_loadu_si128((const __m128i *)d),
				  _mm_set1_epi32((int)xa));
	__m128i slo = _mm_unpacklo_epi8(sv, z), shi = _mm_unpackhi_epi8(sv, z);
	if (has_m) { /* ma: the four mask alphas, one a 32-bit lane */
		if (_mm_movemask_epi8(_mm_cmpeq_epi32(ma, z)) == 0xffff) {
			/* no coverage (between a glyph's strokes): d as it
			 * is, not even stored again when v is d */
			if (v != d)
				_mm_storeu_si128((__m128i *)v, _mm_loadu_si128(
						 (const __m128i *)d));
			return;
		}
		/* full coverage of an opaque source: s (s * 255 is s, and
		 * d * (255 - 255) nothing), the inside of a filled shape */
		const __m128i a = _mm_set1_epi32((int)0xff000000u);
		__m128i full = _mm_and_si128(
			_mm_cmpeq_epi32(ma, _mm_set1_epi32(0xff)),
			_mm_cmpeq_epi32(_mm_and_si128(sv, a), a));
		if (_mm_movemask_epi8(full) == 0xffff) {
			_mm_storeu_si128((__m128i *)v, sv);
			return;
		}
		ma = _mm_or_si128(ma, _mm_slli_epi32(ma, 8));
		ma = _mm_or_si128(ma, _mm_slli_epi32(ma, 16));
		slo = mul16(slo, _mm_unpacklo_epi8(ma, z));
		shi = mul16(shi, _mm_unpackhi_epi8(ma, z));
	}
	const __m128i ff = _mm_set1_epi16(0xff);
	__m128i dlo = mul16(_mm_unpacklo_epi8(dv, z),
			    _mm_sub_epi16(ff, alpha16(slo)));
	__m128i dhi = mul16(_mm_unpackhi_epi8(dv, z),
			    _mm_sub_epi16(ff, alpha16(shi)));
	__m128i r = _mm_adds_epu8(_mm_packus_epi16(slo, shi),
				  _mm_packus_epi16(dlo, dhi));
	if (has_m) { /* a pixel without coverage keeps its word */
		__m128i none = _mm_cmpeq_epi32(ma, z);
		r = _mm_or_si128(_mm_and_si128(none, _mm_loadu_si128(
						 (const __m128i *)d)),
				 _mm_andnot_si128(none, r));
	}
	_mm_storeu_si128((__m128i *)v, r);
}

/* OVER through a8r8g8b8 mask pixels m (NULL: none) */
static inline void over4(const uint32_t *d, __m128i sv, const uint32_t *m,
			 uint32_t xa, uint32_t *v)
{
	over4_ma(d, sv, m != NULL,
		 m ? _mm_srli_epi32(_mm_loadu_si128((const __m128i *)m), 24)
		   : _mm_setzero_si128(), xa, v);
}

/* OVER through four a8 mask bytes m8, read as they are */
static inline void over4_a8(const uint32_t *d, __m128i sv, const uint8_t *m8,
			    uint32_t xa, uint32_t *v)
{
	const __m128i z = _mm_setzero_si128();
	uint32_t w;
	memcpy(&w, m8, 4);
	__m128i ma = _mm_unpacklo_epi16(
		_mm_unpacklo_epi8(_mm_cvtsi32_si128((int)w), z), z);
	over4_ma(d, sv, true, ma, xa, v);
}

/* Four pixels of component-alpha OVER: v = s m + d (255 - m sa) per
 * channel. */
static inline void over4_ca(const uint32_t *d, __m128i sv, const uint32_t *m,
			    uint32_t xa, uint32_t *v)
{
	const __m128i z = _mm_setzero_si128(), ff = _mm_set1_epi16(0xff);
	__m128i dv = _mm_or_si128(_mm_loadu_si128((const __m128i *)d),
				  _mm_set1_epi32((int)xa));
	__m128i mv = _mm_loadu_si128((const __m128i *)m);
	if (_mm_movemask_epi8(_mm_cmpeq_epi32(mv, z)) == 0xffff) {
		if (v != d) /* no coverage: d as it is */
			_mm_storeu_si128((__m128i *)v, _mm_loadu_si128(
					 (const __m128i *)d));
		return;
	}
	__m128i slo = _mm_unpacklo_epi8(sv, z), shi = _mm_unpackhi_epi8(sv, z);
	__m128i mlo = _mm_unpacklo_epi8(mv, z), mhi = _mm_unpackhi_epi8(mv, z);
	__m128i alo = mul16(mlo, alpha16(slo)), ahi = mul16(mhi, alpha16(shi));
	slo = mul16(slo, mlo);
	shi = mul16(shi, mhi);
	__m128i dlo = mul16(_mm_unpacklo_epi8(dv, z), _mm_sub_epi16(ff, alo));
	__m128i dhi = mul16(_mm_unpackhi_epi8(dv, z), _mm_sub_epi16(ff, ahi));
	__m128i r = _mm_adds_epu8(_mm_packus_epi16(slo, shi),
				  _mm_packus_epi16(dlo, dhi));
	__m128i none = _mm_cmpeq_epi32(mv, z); /* keeps its word */
	r = _mm_or_si128(_mm_and_si128(none, _mm_loadu_si128(
					 (const __m128i *)d)),
			 _mm_andnot_si128(none, r));
	_mm_storeu_si128((__m128i *)v, r);
}
#endif

struct opnd {
	const struct tb_cmp_operand *o;
	const uint8_t *data; /* DATA: the image's first row */
	const uint32_t *px;  /* QUAD: the image's first pixel */
	size_t pstride;      /* its words per row */
	uint32_t *copy;      /* the image read first, when it overlaps */
};

/* Whether the QUAD image may overlap what the packet writes: in the
 * same quadrant and meeting the rectangle. */
static bool overlaps(const struct tb_exec *e, const struct tb_cmp_operand *o)
{
	const tb_rect *r = &e->in->u.composite.rect;
	if (e->pl.src != e->pl.dst)
		return false;
	return (int64_t)o->a0 < r->x + r->w && r->x < (int64_t)o->a0 + o->w &&
	       (int64_t)o->a1 < r->y + r->h && r->y < (int64_t)o->a1 + o->h;
}

static void opnd_init(struct tb_exec *e, const struct tb_cmp_operand *o,
		      struct opnd *v)
{
	v->o = o;
	v->data = NULL;
	v->px = v->copy = NULL;
	v->pstride = 0;
	if (o->kind == TB_CMP_DATA) {
		v->data = e->data + o->a0;
	} else if (o->kind == TB_CMP_QUAD && !overlaps(e, o)) {
		/* nothing the packet writes: read in place */
		v->px = e->pl.src + (size_t)o->a1 * TB_QUAD_W + o->a0;
		v->pstride = TB_QUAD_W;
	} else if (o->kind == TB_CMP_QUAD) {
		v->copy = malloc((size_t)o->w * (size_t)o->h * 4);
		if (!v->copy) {
			fprintf(stderr, "hwemu: out of memory for a COMPOSITE "
				"operand\n");
			abort();
		}
		for (int row = 0; row < o->h; row++)
			memcpy(v->copy + (size_t)row * (size_t)o->w,
			       e->pl.src + (size_t)(o->a1 + (uint32_t)row) *
						   TB_QUAD_W + o->a0,
			       (size_t)o->w * 4);
		v->px = v->copy;
		v->pstride = (size_t)o->w;
	}
}

/* The operand's pixel at image coordinates (sx, sy), as a8r8g8b8. */
static uint32_t fetch(const struct opnd *v, int64_t sx, int64_t sy)
{
	const struct tb_cmp_operand *o = v->o;
	if (o->kind == TB_CMP_SOLID)
		return o->a0;
	if (o->repeat) {
		sx %= o->w;
		sy %= o->h;
		if (sx < 0)
			sx += o->w;
		if (sy < 0)
			sy += o->h;
	} else if (sx < 0 || sy < 0 || sx >= o->w || sy >= o->h) {
		return 0;
	}
	uint32_t p;
	if (o->kind == TB_CMP_QUAD) {
		p = v->px[(size_t)sy * v->pstride + (size_t)sx];
	} else {
		const uint8_t *row = v->data + (size_t)sy * o->a1;
		switch (o->fmt) {
		case TB_CFMT_A8:
			return (uint32_t)row[sx] << 24;
		case TB_CFMT_A1:
			return (row[sx >> 3] >> (sx & 7) & 1) ? 0xff000000u : 0;
		default:
			p = dma_load32(row + (size_t)sx * 4);
			break;
		}
	}
	return o->fmt == TB_CFMT_X8R8G8B8 ? p | 0xff000000u : p;
}

/* n pixels of an image row from pixel x0 on, as a8r8g8b8 */
static void convert(const struct opnd *v, int64_t sy, int64_t x0, int n,
		    uint32_t *out)
{
	const struct tb_cmp_operand *o = v->o;
	if (o->kind == TB_CMP_QUAD) {
		const uint32_t *p = v->px + (size_t)sy * v->pstride +
				    (size_t)x0;
		memcpy(out, p, (size_t)n * 4);
	} else {
		const uint8_t *row = v->data + (size_t)sy * o->a1;
		switch (o->fmt) {
		case TB_CFMT_A8: {
			int k = 0;
#if defined(__SSE2__)
			const __m128i z = _mm_setzero_si128();
			for (; k + 16 <= n; k += 16) { /* a << 24, 16 at once */
				__m128i a = _mm_loadu_si128(
					(const __m128i *)(const void *)(row + x0 + k));
				__m128i lo = _mm_unpacklo_epi8(z, a);
				__m128i hi = _mm_unpackhi_epi8(z, a);
				__m128i *q = (__m128i *)(void *)(out + k);
				_mm_storeu_si128(q, _mm_unpacklo_epi16(z, lo));
				_mm_storeu_si128(q + 1, _mm_unpackhi_epi16(z, lo));
				_mm_storeu_si128(q + 2, _mm_unpacklo_epi16(z, hi));
				_mm_storeu_si128(q + 3, _mm_unpackhi_epi16(z, hi));
			}
#endif
			for (; k < n; k++)
				out[k] = (uint32_t)row[x0 + k] << 24;
			return;
		}
		case TB_CFMT_A1:
			for (int k = 0; k < n;) {
				int64_t b = x0 + k;
				uint8_t byte = row[b >> 3];
				if ((b & 7) == 0 && k + 8 <= n) {
					/* a whole byte: eight pixels at once */
#if defined(__SSE2__)
					const __m128i lo = _mm_setr_epi32(1, 2, 4, 8);
					const __m128i hi = _mm_setr_epi32(16, 32, 64,
									  128);
					const __m128i a = _mm_set1_epi32(
						(int)0xff000000u);
					__m128i bb = _mm_set1_epi32(byte);
					__m128i *q = (__m128i *)(void *)(out + k);
					_mm_storeu_si128(q, _mm_and_si128(a,
						_mm_cmpeq_epi32(_mm_and_si128(bb, lo),
								lo)));
					_mm_storeu_si128(q + 1, _mm_and_si128(a,
						_mm_cmpeq_epi32(_mm_and_si128(bb, hi),
								hi)));
#else
					for (int i = 0; i < 8; i++)
						out[k + i] = (byte >> i & 1)
							     ? 0xff000000u : 0;
#endif
					k += 8;
					continue;
				}
				out[k++] = (byte >> (b & 7) & 1) ? 0xff000000u : 0;
			}
			return;
		default:
			memcpy(out, row + (size_t)x0 * 4, (size_t)n * 4);
			break;
		}
	}
	if (o->fmt == TB_CFMT_X8R8G8B8)
		for (int k = 0; k < n; k++)
			out[k] |= 0xff000000u;
}

/* n pixels of the operand's row for destination (x, y) on: the image's
 * row in runs (modulo its size with REPEAT, else 0 outside). */
static void fetch_row(const struct opnd *v, const tb_rect *r, int x, int y,
		      int n, uint32_t *out)
{
	const struct tb_cmp_operand *o = v->o;
	int64_t sx = (int64_t)o->ox + (x - r->x), sy = (int64_t)o->oy +
							(y - r->y);
	if (o->kind == TB_CMP_SOLID) {
		for (int k = 0; k < n; k++)
			out[k] = o->a0;
		return;
	}
	if (o->repeat) {
		sy %= o->h;
		if (sy < 0)
			sy += o->h;
		sx %= o->w;
		if (sx < 0)
			sx += o->w;
		if (o->w == 1) { /* a repeated column: one fetch */
			uint32_t c;
			convert(v, sy, 0, 1, &c);
			for (int k = 0; k < n; k++)
				out[k] = c;
			return;
		}
		for (int k = 0; k < n;) {
			int run = (int)(o->w - sx) < n - k ? (int)(o->w - sx)
							   : n - k;
			convert(v, sy, sx, run, out + k);
			k += run;
			sx = 0;
		}
		return;
	}
	if (sy < 0 || sy >= o->h || sx >= o->w || sx + n <= 0) {
		memset(out, 0, (size_t)n * 4);
		return;
	}
	int k0 = sx < 0 ? (int)-sx : 0;
	int k1 = sx + n > o->w ? (int)(o->w - sx) : n;
	memset(out, 0, (size_t)k0 * 4);
	convert(v, sy, sx + k0, k1 - k0, out + k0);
	memset(out + k1, 0, (size_t)(n - k1) * 4);
}

struct job {
	struct tb_exec *e;
	const tb_rect *r;
	unsigned op;
	bool x8, has_mask, ca;
	bool src_x8; /* the source's format is X8R8G8B8 */
	struct opnd src, mask;
};

static uint32_t pixel(const struct job *j, int x, int y)
{
	const tb_rect *r = j->r;
	const struct tb_cmp_operand *so = j->src.o, *mo = j->mask.o;
	uint32_t s = fetch(&j->src, (int64_t)so->ox + (x - r->x),
			   (int64_t)so->oy + (y - r->y));
	uint32_t m = j->has_mask
		     ? fetch(&j->mask, (int64_t)mo->ox + (x - r->x),
			     (int64_t)mo->oy + (y - r->y))
		     : 0;
	uint32_t d = j->e->pl.dst[(size_t)y * TB_QUAD_W + (size_t)x];
	/* OVER leaves a pixel without coverage as it is (bits 24-31 of an
	 * X8R8G8B8 destination too), as pixman's fast paths do */
	if (j->op == TB_RENDER_OVER && j->has_mask &&
	    (j->ca ? m == 0 : (m >> 24) == 0))
		return d;
	if (j->x8)
		d |= 0xff000000u;
	return render_combine(j->op, s, m, j->has_mask, j->ca, d);
}

#define ROW_MAX 256

/* The 32-bit pixel (sx, sy) of a 32-bit image where it can be read in
 * place, with *stride its words per row: a quadrant's, or the data
 * buffer's when its rows are 32-bit aligned (offset and stride are:
 * tb_data_alloc's offsets are); NULL for any other operand. */
static const uint32_t *px_in_place(const struct opnd *v, int64_t sx,
				   int64_t sy, size_t *stride)
{
	const struct tb_cmp_operand *o = v->o;
	if (o->kind == TB_CMP_QUAD) {
		*stride = v->pstride;
		return v->px + (size_t)sy * v->pstride + (size_t)sx;
	}
	if (o->kind == TB_CMP_DATA && ((uintptr_t)v->data & 3) == 0 &&
	    (o->a1 & 3) == 0) {
		*stride = o->a1 / 4;
		return (const uint32_t *)(const void *)(v->data +
							(size_t)sy * o->a1) +
		       (size_t)sx;
	}
	return NULL;
}

/* The operand's n pixels for destination (x, y) on, without a copy when
 * they are one run of 32-bit pixels inside the image (else fetched into
 * buf); NULL for a solid. raw_x8: an X8R8G8B8 run is returned in place
 * too, its bits 24-31 as stored (the caller sets them). */
static const uint32_t *row_of(const struct opnd *v, const tb_rect *r, int x,
			      int y, int n, uint32_t *buf, bool raw_x8)
{
	const struct tb_cmp_operand *o = v->o;
	if (o->kind == TB_CMP_SOLID)
		return NULL;
	int64_t sx = (int64_t)o->ox + (x - r->x), sy = (int64_t)o->oy +
							(y - r->y);
	bool inside = !o->repeat && sy >= 0 && sy < o->h && sx >= 0 &&
		      sx + n <= o->w;
	bool word = o->fmt == TB_CFMT_A8R8G8B8 ||
		    (raw_x8 && o->fmt == TB_CFMT_X8R8G8B8);
	size_t stride;
	const uint32_t *p = word && inside ? px_in_place(v, sx, sy, &stride)
					   : NULL;
	if (p)
		return p;
	fetch_row(v, r, x, y, n, buf);
	return buf;
}

/* The A8 operand's n bytes for destination (x, y) on when they are one
 * run inside the image, else NULL. */
static const uint8_t *a8_row(const struct opnd *v, const tb_rect *r, int x,
			     int y, int n)
{
	const struct tb_cmp_operand *o = v->o;
	int64_t sx = (int64_t)o->ox + (x - r->x), sy = (int64_t)o->oy +
							(y - r->y);
	if (o->repeat || sy < 0 || sy >= o->h || sx < 0 || sx + n > o->w)
		return NULL;
	return v->data + (size_t)sy * o->a1 + (size_t)sx;
}

/* The run's results v[0..n) from destination d[], sources s[] (NULL:
 * the solid sc; sa ORed into them, an X8R8G8B8 source's alpha when
 * row_of read it raw) and masks m[] (NULL: none; for OVER without
 * component alpha m8[], the A8 mask's bytes in place, instead); the operations text, fills
 * and copies use most have loops of their own, the others go pixel by
 * pixel through render_combine. */
static void combine_run(const struct job *j, const uint32_t *d,
			const uint32_t *s, uint32_t sc, uint32_t sa,
			const uint32_t *m, const uint8_t *m8, int n,
			uint32_t *v)
{
	uint32_t xa = j->x8 ? 0xff000000u : 0;
	switch (j->op) {
	case TB_RENDER_SRC:
		if (!m && !s) {
			for (int k = 0; k < n; k++)
				v[k] = sc;
			return;
		}
		if (!m) { /* a copy; sa sets an x8 source's alpha */
			int i = 0;
#if defined(__SSE2__)
			__m128i av = _mm_set1_epi32((int)sa);
			for (; i + 4 <= n; i += 4)
				_mm_storeu_si128((__m128i *)(v + i), _mm_or_si128(
					_mm_loadu_si128((const __m128i *)(s + i)),
					av));
#endif
			for (; i < n; i++)
				v[i] = s[i] | sa;
			return;
		}
		break;
	case TB_RENDER_OVER:
		if (j->ca) { /* subpixel text: the mask per channel */
			int i = 0;
#if defined(__SSE2__)
			for (; i + 4 <= n; i += 4)
				over4_ca(d + i,
					 s ? _mm_loadu_si128((const __m128i *)(s + i))
					   : _mm_set1_epi32((int)sc),
					 m + i, xa, v + i);
#endif
			for (int k = i; k < n; k++) {
				uint32_t mv = m[k], dv = d[k] | xa;
				if (mv == 0) {
					v[k] = d[k];
					continue;
				}
				uint32_t sv = s ? s[k] : sc;
				uint32_t ma = mul_1(mv, sv >> 24);
				v[k] = add_sat(mul_4(dv, ~ma), mul_4(sv, mv));
			}
			return;
		}
		int i = 0;
#if defined(__SSE2__)
		for (; i + 4 <= n; i += 4) {
			__m128i sv = s ? _mm_loadu_si128((const __m128i *)(s + i))
				       : _mm_set1_epi32((int)sc);
			if (m8)
				over4_a8(d + i, sv, m8 + i, xa, v + i);
			else
				over4(d + i, sv, m ? m + i : NULL, xa, v + i);
		}
#endif
		for (int k = i; k < n; k++) {
			uint32_t sv = s ? s[k] : sc, dv = d[k] | xa;
			if (m || m8) {
				uint32_t ma = m8 ? m8[k] : m[k] >> 24;
				if (ma == 0) {
					v[k] = d[k];
					continue;
				}
				if (ma != 0xff)
					sv = mul_1(sv, ma);
			}
			uint32_t ia = 255 - (sv >> 24);
			v[k] = ia == 0 ? sv
			       : ia == 255 ? add_sat(dv, sv)
			       : add_sat(mul_1(dv, ia), sv);
		}
		return;
	case TB_RENDER_ADD:
		if (j->ca)
			break;
		for (int k = 0; k < n; k++) {
			uint32_t sv = s ? s[k] : sc;
			if (m)
				sv = mul_1(sv, m[k] >> 24);
			v[k] = add_sat(d[k] | xa, sv);
		}
		return;
	default:
		break;
	}
	for (int k = 0; k < n; k++)
		v[k] = render_combine(j->op, s ? s[k] : sc, m ? m[k] : 0,
				      j->has_mask, j->ca, d[k] | xa);
}

/* The source's rows in place for the whole rectangle (first row and
 * words per row), when every row is one run of 32-bit pixels inside the
 * image. */
static const uint32_t *rows_in_place(const struct opnd *v, const tb_rect *r,
				     size_t *stride)
{
	const struct tb_cmp_operand *o = v->o;
	int64_t sx = o->ox, sy = o->oy;
	if (o->repeat || sx < 0 || sy < 0 || sx + r->w > o->w ||
	    sy + r->h > o->h ||
	    (o->fmt != TB_CFMT_A8R8G8B8 && o->fmt != TB_CFMT_X8R8G8B8))
		return NULL;
	return px_in_place(v, sx, sy, stride);
}

/* SRC without a mask from 32-bit rows in place under a plain store: each
 * row copied in one combine_run (an X8R8G8B8 source's alpha set to 0xff
 * on the way), with no operand fetch per 256-pixel run, and the pixels
 * counted once for the rectangle. The copies between windows and pixmaps
 * that RENDER clients make; false when the case is not this. */
static bool src_copy_rect(struct job *j, bool direct, struct pce_acc *acc)
{
	struct tb_exec *e = j->e;
	const tb_rect *r = j->r;
	size_t stride;
	if (!direct || j->op != TB_RENDER_SRC || j->has_mask ||
	    r->w <= 0 || r->h <= 0)
		return false;
	const uint32_t *s = rows_in_place(&j->src, r, &stride);
	if (!s)
		return false;
	uint32_t sa = j->src_x8 ? 0xff000000u : 0;
	uint32_t *d = e->pl.dst + (size_t)r->y * TB_QUAD_W + (size_t)r->x;
	for (int y = 0; y < r->h; y++, d += TB_QUAD_W, s += stride)
		combine_run(j, d, s, 0, sa, NULL, NULL, r->w, d);
	struct pce_acc all;
	memset(&all, 0, sizeof(all));
	pce_acc_scan_rect(&all, r->x, r->y, r->w, r->h);
	for (int k = 0; k < TB_NUM_IPES; k++)
		acc->written[k] += all.scanned[k];
	return true;
}

/* OVER of a solid through an A1 mask stored in place, n pixels from
 * bit bx of row on: a set bit is full coverage (the solid OVER the
 * pixel), a clear one leaves the pixel as it is, as combine_run does per
 * pixel with the bits widened; whole bytes of clear or set bits at once.
 * The 1-bit masks of non-anti-aliased trapezoids and text. */
static void over_a1_solid(uint32_t *d, const uint8_t *row, int64_t bx, int n,
			  uint32_t sc, uint32_t xa)
{
	uint32_t ia = 255 - (sc >> 24);
	for (int k = 0; k < n;) {
		int64_t b = bx + k;
		uint8_t byte = row[b >> 3];
		if ((b & 7) == 0 && k + 8 <= n && (byte == 0 || ia == 0)) {
			if (byte == 0xff)
				for (int i = 0; i < 8; i++)
					d[k + i] = sc;
			else if (byte != 0)
				for (int i = 0; i < 8; i++)
					if (byte >> i & 1)
						d[k + i] = sc;
			k += 8;
			continue;
		}
		if (byte >> (b & 7) & 1) {
			uint32_t dv = d[k] | xa;
			d[k] = ia == 0 ? sc
			       : ia == 255 ? add_sat(dv, sc)
			       : add_sat(mul_1(dv, ia), sc);
		}
		k++;
	}
}

/* Fast path: a scan line at a time, in runs of ROW_MAX pixels; with no
 * per-pixel test in the pixel logic the results are stored in place. */
static void run_fast(struct job *j)
{
	struct tb_exec *e = j->e;
	const tb_rect *r = j->r;
	uint32_t sb[ROW_MAX], mb[ROW_MAX], v[ROW_MAX];
	struct pce_acc acc;
	memset(&acc, 0, sizeof(acc));
	pce_account_rows(e, r->x, r->y, r->w, r->h, true);
	bool direct = pl_simple(&e->pl) && e->pl.we_data && !e->pl.we_tag &&
		      !e->pl.we_z;
	if (src_copy_rect(j, direct, &acc)) {
		pce_acc_flush(e, &acc);
		return;
	}
	uint32_t sc = j->src.o->a0;
	/* a plain copy sets an x8 source's alpha as it stores */
	bool raw_x8 = j->op == TB_RENDER_SRC && !j->has_mask;
	/* anti-aliased text and shapes: OVER through an a8 mask read as
	 * bytes, without widening it first */
	bool a8_over = j->op == TB_RENDER_OVER && !j->ca &&
		       j->mask.o->kind == TB_CMP_DATA &&
		       j->mask.o->fmt == TB_CFMT_A8;
	bool a1_over = direct && j->op == TB_RENDER_OVER && !j->ca &&
		       j->src.o->kind == TB_CMP_SOLID &&
		       j->mask.o->kind == TB_CMP_DATA &&
		       j->mask.o->fmt == TB_CFMT_A1 && !j->mask.o->repeat;
	uint32_t xa = j->x8 ? 0xff000000u : 0;
	for (int y = r->y; y < r->y + r->h; y++) {
		uint32_t *drow = e->pl.dst + (size_t)y * TB_QUAD_W;
		const struct tb_cmp_operand *mo = j->mask.o;
		int64_t msx = (int64_t)mo->ox, msy = (int64_t)mo->oy + (y - r->y);
		if (a1_over && msy >= 0 && msy < mo->h && msx >= 0 &&
		    msx + r->w <= mo->w) {
			over_a1_solid(drow + r->x,
				      j->mask.data + (size_t)msy * mo->a1, msx,
				      r->w, sc, xa);
			unsigned cnt[TB_IPE_COLS];
			scan_counts_cols(r->x, r->w, cnt);
			for (int i = 0; i < TB_IPE_COLS; i++)
				acc.written[(y & 3) * TB_IPE_COLS + i] += cnt[i];
			continue;
		}
		for (int x = r->x; x < r->x + r->w; x += ROW_MAX) {
			int n = r->x + r->w - x;
			if (n > ROW_MAX)
				n = ROW_MAX;
			const uint32_t *s = row_of(&j->src, r, x, y, n, sb,
						   raw_x8);
			const uint8_t *m8 = a8_over ? a8_row(&j->mask, r, x, y,
							     n)
						    : NULL;
			const uint32_t *m = j->has_mask && !m8
					    ? row_of(&j->mask, r, x, y, n, mb,
						     false)
					    : NULL;
			if (j->has_mask && !m && !m8) { /* a solid mask */
				for (int k = 0; k < n; k++)
					mb[k] = j->mask.o->a0;
				m = mb;
			}
			uint32_t sa = raw_x8 && j->src_x8 && s && s != sb
				      ? 0xff000000u : 0;
			unsigned cnt[TB_IPE_COLS] = { 0 };
			if (direct) {
				combine_run(j, drow + x, s, sc, sa, m, m8, n,
					    drow + x);
				scan_counts_cols(x, n, cnt);
			} else {
				combine_run(j, drow + x, s, sc, sa, m, m8, n, v);
				pl_row(&e->pl, x, y, n, v, 0, NULL, NULL, cnt);
			}
			for (int i = 0; i < TB_IPE_COLS; i++)
				acc.written[(y & 3) * TB_IPE_COLS + i] += cnt[i];
		}
	}
	pce_acc_flush(e, &acc);
}

/* Reference path: IPE (i, j) visits its own pixels, x mod 5 = i and
 * y mod 4 = j, of the rectangle (Id alignment to its corner). */
static void run_ref(struct job *j)
{
	struct tb_exec *e = j->e;
	const tb_rect *r = j->r;
	if (r->w <= 0 || r->h <= 0)
		return;
	for (int jj = 0; jj < TB_IPE_ROWS; jj++)
		for (int ii = 0; ii < TB_IPE_COLS; ii++) {
			int x0 = scan_align(r->x, r->x + r->w - 1, TB_IPE_COLS,
					    ii, 1);
			int y0 = scan_align(r->y, r->y + r->h - 1, TB_IPE_ROWS,
					    jj, 1);
			for (int y = y0; y < r->y + r->h; y += TB_IPE_ROWS)
				for (int x = x0; x < r->x + r->w;
				     x += TB_IPE_COLS) {
					bool w = pl_pixel(&e->pl, x, y,
							  pixel(j, x, y), 0, 0);
					pce_account_pixel(e, x, y, true, w);
				}
		}
}

/* The DATA operands' pixels move over the S_bus and through the IOP of
 * their scan line: charged as the destination rows they feed. */
static void account_data(struct tb_exec *e)
{
	const tb_rect *r = &e->in->u.composite.rect;
	const struct tb_cmp_operand *o[2] = { &e->in->u.composite.src,
					      &e->in->u.composite.mask };
	for (int k = 0; k < 2; k++) {
		if (o[k]->kind != TB_CMP_DATA || r->w == 0 || r->h == 0)
			continue;
		uint64_t row = composite_row_bytes(o[k]->fmt, r->w);
		iop_rows(e->b, r->y, r->h, (row + 3) / 4);
		e->b->stats.dma_bytes_in += row * (uint64_t)r->h;
	}
}

void composite_run(struct tb_exec *e)
{
	const struct tb_instr *in = e->in;
	struct job j = {
		.e = e,
		.r = &in->u.composite.rect,
		.op = in->flags,
		.x8 = in->u.composite.dfmt == TB_CFMT_X8R8G8B8,
		.has_mask = in->u.composite.mask.kind != TB_CMP_NONE,
		.ca = in->u.composite.ca,
		.src_x8 = in->u.composite.src.fmt == TB_CFMT_X8R8G8B8,
	};
	account_data(e);
	opnd_init(e, &in->u.composite.src, &j.src);
	opnd_init(e, &in->u.composite.mask, &j.mask);
	if (e->b->impl == &tb_render_ref)
		run_ref(&j);
	else
		run_fast(&j);
	free(j.src.copy);
	free(j.mask.copy);
}

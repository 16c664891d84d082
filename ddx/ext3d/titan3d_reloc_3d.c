/*
 * TITAN-3D's packet checker, the packets of the §4 functions: polygons with
 * their edge and attribute functions, POLYLINE (full and COMPACT),
 * SPHERE, COMPUTE and TABLE_LOAD; bounding boxes clipped, functions moved
 * to the screen (titan3d_reloc.c has the walk they share).
 */
#include <stdlib.h>
#include <string.h>

#include "titan3d_reloc_walk.h"

/* A PSEUDO_WID polygon (§4.2, the window's table) where the board cannot
 * see the window's Id (none, or a destination other than the window):
 * the table goes into the mode word, as its attribute entry would give. */
static bool pseudo_for_window(walk *w, uint32_t *mode)
{
	uint32_t m = *mode;

	if (!(m & TB_POLY_MODE_PSEUDO_WID) || reloc_by_id(w) ||
	    TB_POLY_MODE_SHADE(m) != TB_SHADE_PSEUDO || (m & 0xf0u))
		return true; /* the board resolves it, or names the error */
	if (w->t->pseudo < 0)
		return reloc_refuse(w, "PSEUDO_WID polygon: the window has 12-bit pseudo colour off (PseudoColorWindow)");
	*mode = (m & ~TB_POLY_MODE_PSEUDO_WID) |
		TB_POLY_MODE_PSEUDO_TABLE(w->t->pseudo);
	return true;
}

bool reloc_op_polygon(walk *w, int nedges)
{
	const uint32_t *p = w->p;
	uint32_t flags = TB_HDR_FLAGS(p[0]), mode;
	bool ext = flags & TB_POLY_EXT;
	uint32_t words = ext ? TB_POLY_EXT_WORDS(nedges) : TB_POLY_WORDS(nedges);
	uint32_t fn0 = ext ? 6 : 5, nfn = (uint32_t)nedges + (ext ? 5 : 4);
	uint32_t moved[(4 + 5) * TB_LINFN_WORDS];
	bool uses_z = w->regs->zfunc != TB_Z_ALWAYS ||
		(w->regs->write_en & TB_WE_Z);

	if (!reloc_need(w, words) || !reloc_check_size(w, (int32_t)p[3], (int32_t)p[4]) ||
	    !reloc_depth_ok(w, uses_z))
		return false;
	mode = ext ? p[5] : 0;
	for (uint32_t f = 0; f < nfn; f++)
		if (!reloc_move_linfn(w, p + fn0 + f * TB_LINFN_WORDS,
				moved + f * TB_LINFN_WORDS, (int)f))
			return false;
	if (ext && !pseudo_for_window(w, &mode))
		return false;
	for (int k = 0; k < reloc_nclips(w); k++) {
		int32_t out[4], dx, dy;
		uint32_t *q;

		if (!reloc_clipped_box(w, k, out, &dx, &dy))
			continue;
		q = reloc_emit_boxed(w, words, out);
		if (ext)
			q[5] = mode;
		memcpy(q + fn0, moved, nfn * TB_LINFN_WORDS * sizeof(*q));
	}
	return true;
}

/* ---- ISA 2 ---- */

/* The same for a POLYLINE's PSEUDO_WID style byte (§4.2, lines). */
static bool pseudo_line_for_window(walk *w, uint32_t *style)
{
	uint32_t s = *style;

	if (TB_POLYLINE_STYLE_PSEUDO_OF(s) != 2 || reloc_by_id(w))
		return true; /* the board resolves it, or names the error */
	if (w->t->pseudo < 0)
		return reloc_refuse(w, "PSEUDO_WID line: the window has 12-bit pseudo colour off (PseudoColorWindow)");
	*style = (s & 0x00ffffffu) | TB_POLYLINE_STYLE_PSEUDO |
		 TB_POLYLINE_STYLE_PSEUDO_TABLE(w->t->pseudo);
	return true;
}

/*
 * COMPACT segments: the box as x | y << 16 (window-relative, int16 each
 * from TITAN-3D clients) and w | h << 16, six int32 functions relative to
 * the box's corner (a clip that moves the corner by dx, dy adds
 * A dx + B dy to C), z an absolute int64 function.
 */
static bool reloc_op_polyline_compact(walk *w)
{
	const uint32_t *p = w->p;
	uint32_t flags = TB_HDR_FLAGS(p[0]), n = w->len >= 4 ? p[1] : 0;
	uint32_t style;

	if (w->len < 4 || n > (w->len - 4) / TB_POLYLINE_CSEG_WORDS ||
	    w->len != TB_POLYLINE_CWORDS(n))
		return reloc_refuse(w, "length %u: a COMPACT POLYLINE of %u segments takes %u words",
			      w->len, n, 4 + n * TB_POLYLINE_CSEG_WORDS);
	style = p[2];
	if (!pseudo_line_for_window(w, &style))
		return false;
	for (int k = 0; k < reloc_nclips(w); k++) {
		t3d_rect c = reloc_clip(w, k);
		uint32_t kept = 0, *q = NULL;
		size_t at = 0;

		for (uint32_t i = 0; i < n; i++) {
			const uint32_t *seg = p + 4 + i * TB_POLYLINE_CSEG_WORDS;
			int32_t out[4], dx, dy;
			uint32_t *o, zfn[TB_LINFN_WORDS];

			if (!reloc_clip_rect(w, &c, (int16_t)(seg[0] & 0xffff),
				       (int16_t)(seg[0] >> 16),
				       (int32_t)(seg[1] & 0xffff),
				       (int32_t)(seg[1] >> 16), out, &dx, &dy))
				continue;
			if (!reloc_move_linfn(w, seg + 2 + 18, zfn, 6))
				return false;
			if (!q) {
				q = reloc_emit(w, TB_OP_POLYLINE, flags, w->len);
				at = (size_t)(q - w->r->out.cmd);
				q[2] = style;
				q[3] = p[3];
			}
			q = w->r->out.cmd + at;
			o = q + 4 + kept * TB_POLYLINE_CSEG_WORDS;
			o[0] = (uint32_t)out[0] | (uint32_t)out[1] << 16;
			o[1] = (uint32_t)out[2] | (uint32_t)out[3] << 16;
			for (int f = 0; f < 6; f++) {
				int64_t A = (int32_t)seg[2 + 3 * f];
				int64_t B = (int32_t)seg[3 + 3 * f];
				int64_t C = (int32_t)seg[4 + 3 * f] + A * dx +
					B * dy;

				if (C > INT32_MAX || C < INT32_MIN)
					return reloc_refuse(w, "segment %u: function %d overflows 32 bits when clipped",
						      i, f);
				o[2 + 3 * f] = (uint32_t)A;
				o[3 + 3 * f] = (uint32_t)B;
				o[4 + 3 * f] = (uint32_t)(int32_t)C;
			}
			memcpy(o + 2 + 18, zfn, sizeof(zfn));
			kept++;
		}
		if (q) {
			q[0] = TB_HDR(TB_OP_POLYLINE, flags,
				      TB_POLYLINE_CWORDS(kept));
			q[1] = kept;
			w->r->out.ncmd = at + TB_POLYLINE_CWORDS(kept);
		}
	}
	return true;
}

bool reloc_op_polyline(walk *w)
{
	const uint32_t *p = w->p;
	uint32_t flags = TB_HDR_FLAGS(p[0]), n, *moved, style;
	bool uses_z = w->regs->zfunc != TB_Z_ALWAYS ||
		(w->regs->write_en & TB_WE_Z);

	if (!reloc_depth_ok(w, uses_z))
		return false;
	if (flags & TB_POLYLINE_COMPACT)
		return reloc_op_polyline_compact(w);
	if (w->len < 4)
		return reloc_refuse(w, "length %u: POLYLINE takes 4 + 46n words",
			      w->len);
	style = p[2];
	if (!pseudo_line_for_window(w, &style))
		return false;
	n = p[1];
	if (n > (w->len - 4) / TB_POLYLINE_SEG_WORDS ||
	    w->len != TB_POLYLINE_WORDS(n))
		return reloc_refuse(w, "length %u does not hold %u segments", w->len,
			      n);
	moved = malloc(((size_t)n + 1) * 7 * TB_LINFN_WORDS * sizeof(*moved));
	if (!moved)
		abort();
	for (uint32_t i = 0; i < n; i++) {
		const uint32_t *seg = p + 4 + i * TB_POLYLINE_SEG_WORDS;

		if (!reloc_check_size(w, (int32_t)seg[2], (int32_t)seg[3]))
			break;
		for (int f = 0; f < 7; f++)
			if (!reloc_move_linfn(w, seg + 4 + f * TB_LINFN_WORDS,
					moved + (i * 7 + f) * TB_LINFN_WORDS, f))
				break;
		if (!w->ok)
			break;
	}
	for (int k = 0; w->ok && k < reloc_nclips(w); k++) {
		t3d_rect c = reloc_clip(w, k);
		uint32_t kept = 0, *q = NULL;
		size_t at = 0;

		for (uint32_t i = 0; i < n; i++) {
			const uint32_t *seg = p + 4 + i * TB_POLYLINE_SEG_WORDS;
			int32_t out[4], dx, dy;
			uint32_t *o;

			if (!reloc_clip_rect(w, &c, (int32_t)seg[0], (int32_t)seg[1],
				       (int32_t)seg[2], (int32_t)seg[3], out,
				       &dx, &dy))
				continue;
			if (!q) {
				q = reloc_emit(w, TB_OP_POLYLINE, flags, w->len);
				at = (size_t)(q - w->r->out.cmd);
				q[2] = style;
				q[3] = p[3];
			}
			q = w->r->out.cmd + at;
			o = q + 4 + kept * TB_POLYLINE_SEG_WORDS;
			memcpy(o, out, sizeof(out));
			memcpy(o + 4, moved + i * 7 * TB_LINFN_WORDS,
			       7 * TB_LINFN_WORDS * sizeof(*o));
			kept++;
		}
		if (q) {
			q[0] = TB_HDR(TB_OP_POLYLINE, flags,
				      TB_POLYLINE_WORDS(kept));
			q[1] = kept;
			w->r->out.ncmd = at + TB_POLYLINE_WORDS(kept);
		}
	}
	free(moved);
	return w->ok;
}

/*
 * A sphere's s function is written against the x^2 + y^2 table at the
 * client's (window) coordinates; the table holds X^2 + Y^2 of quadrant
 * addresses, X = x + ox: x^2 + y^2 = Q - 2 ox X - 2 oy Y + ox^2 + oy^2, so
 * s gains k (2 ox X + 2 oy Y - ox^2 - oy^2) >> 16. Exact for integer k;
 * for a fractional k the split rounds differently from the IPEs' product
 * by at most one unit of h^2 (2^-24 of the radius squared).
 */
bool reloc_op_sphere(walk *w)
{
	const uint32_t *p = w->p;
	static const int fns[4] = { 7, 13, 20, 27 }; /* s, zc, nl, nh */
	uint32_t moved[4][TB_LINFN_WORDS];
	uint64_t k;
	__int128 ox = w->t->ox, oy = w->t->oy;
	int64_t sa, sb, sc;
	bool uses_z = w->regs->zfunc != TB_Z_ALWAYS ||
		(w->regs->write_en & TB_WE_Z);

	if (!reloc_need(w, TB_SPHERE_WORDS) ||
	    !reloc_check_size(w, (int32_t)p[3], (int32_t)p[4]) || !reloc_depth_ok(w, uses_z))
		return false;
	for (int f = 0; f < 4; f++)
		if (!reloc_move_linfn(w, p + fns[f], moved[f], f))
			return false;
	k = (uint64_t)p[5] | (uint64_t)p[6] << 32;
	if (k > (UINT64_C(1) << 48))
		return reloc_refuse(w, "sphere scale k out of range");
	sa = reloc_get64(moved[0]) + (int64_t)(((__int128)k * 2 * ox) >> 16);
	sb = reloc_get64(moved[0] + 2) + (int64_t)(((__int128)k * 2 * oy) >> 16);
	sc = reloc_get64(moved[0] + 4) -
		(int64_t)(((__int128)k * (ox * ox + oy * oy)) >> 16);
	reloc_put64(moved[0], sa);
	reloc_put64(moved[0] + 2, sb);
	reloc_put64(moved[0] + 4, sc);
	for (int c = 0; c < reloc_nclips(w); c++) {
		int32_t out[4], dx, dy;
		uint32_t *q;

		if (!reloc_clipped_box(w, c, out, &dx, &dy))
			continue;
		q = reloc_emit_boxed(w, TB_SPHERE_WORDS, out);
		for (int f = 0; f < 4; f++)
			memcpy(q + fns[f], moved[f], sizeof(moved[f]));
	}
	return true;
}

bool reloc_op_compute(walk *w)
{
	const uint32_t *p = w->p;
	uint32_t src = p[5];

	if (!reloc_need(w, TB_COMPUTE_WORDS) ||
	    !reloc_check_size(w, (int32_t)p[3], (int32_t)p[4]))
		return false;
	if (src >= TB_SRC_COUNT)
		return reloc_refuse(w, "unknown source %u", src);
	for (int k = 0; k < reloc_nclips(w); k++) {
		int32_t out[4], dx, dy;
		uint32_t *q;

		if (!reloc_clipped_box(w, k, out, &dx, &dy))
			continue;
		q = reloc_emit_boxed(w, TB_COMPUTE_WORDS, out);
		if (src == TB_SRC_QUAD) {
			q[6] = (uint32_t)((int32_t)p[6] + w->t->ox + dx);
			q[7] = (uint32_t)((int32_t)p[7] + w->t->oy + dy);
		} else if (src == TB_SRC_DATA) {
			q[6] = p[6] + (uint32_t)dy * p[7] + (uint32_t)dx * 4;
			for (int32_t row = 0; row < out[3]; row++)
				reloc_swap_words(w, (uint64_t)q[6] +
					   (uint64_t)row * p[7],
					   (uint64_t)out[2] * 4);
		}
	}
	return true;
}

/* Entries a table kind takes (isa.h, enum tb_table_kind): what a
 * TABLE_LOAD reads from the data buffer. */
static uint32_t reloc_table_entries(uint32_t kind, uint32_t slot)
{
	if (kind >= TB_TABLE_KIND_COUNT)
		return 0;
	switch (kind) {
	case TB_TABLE_XY2: return 0; /* computed by the IPEs */
	case TB_TABLE_DEPTHCUE:
	case TB_TABLE_LOOKUP2D: return 65536;
	case TB_TABLE_PATTERN: return 32 * 32;
	case TB_TABLE_TEXTURE: return slot == 0 ? 256 * 256 : 64 * 64;
	default: return 4096;
	}
}

size_t t3d_table_bytes(uint32_t kind, uint32_t slot)
{
	return (size_t)reloc_table_entries(kind, slot) * 4;
}

bool reloc_op_table_load(walk *w)
{
	const uint32_t *p = w->p;
	uint32_t kind = TB_HDR_FLAGS(p[0]), b = p[2], *q;
	uint64_t bytes;

	if (!reloc_need(w, TB_TABLE_LOAD_WORDS))
		return false;
	if (kind >= TB_TABLE_KIND_COUNT)
		return reloc_refuse(w, "unknown table kind %u", kind);
	if (b != TITAN3D_BUFFER_TABLE && b != TITAN3D_BUFFER_TABLE2 &&
	    b != TITAN3D_BUFFER_TEXTURE)
		return reloc_refuse(w, "tables go into the TABLE, TABLE2 or TEXTURE buffer, not buffer %u",
			      b);
	if (!reloc_buffer_ok(w, b, "TABLE_LOAD"))
		return false;
	bytes = (uint64_t)reloc_table_entries(kind, p[1]) * 4;
	if (bytes && (uint64_t)p[5] + bytes > w->nwords * 4)
		return reloc_refuse(w, "the table's %llu bytes at offset %u lie past the %zu-byte data buffer",
			      (unsigned long long)bytes, p[5], w->nwords * 4);
	reloc_swap_words(w, p[5], bytes);
	q = reloc_emit(w, TB_OP_TABLE_LOAD, kind, TB_TABLE_LOAD_WORDS);
	q[1] = p[1];
	q[2] = (uint32_t)w->t->quad[b];
	q[3] = p[3];
	q[4] = p[4];
	q[5] = p[5];
	w->r->tables_loaded = true;
	return true;
}


/*
 * The IOP's decoder of COMPOSITE (ISA 3; §4.5): operator, destination
 * rectangle and format, and the source and mask operands (solid, rows of
 * the data buffer reached by DMA, or a rectangle of SRC_QUAD), every
 * field checked before the packet takes effect. Exact.
 */
#include "render_composite.h"

static const char *const kind_names[] = { "NONE", "SOLID", "DATA", "QUAD" };

uint64_t composite_row_bytes(uint32_t fmt, int w)
{
	switch (fmt) {
	case TB_CFMT_A8: return (uint64_t)w;
	case TB_CFMT_A1: return ((uint64_t)w + 7) / 8;
	default: return 4 * (uint64_t)w;
	}
}

static bool decode_operand(struct iop *c, const char *what, uint32_t byte,
			   const uint32_t *p, struct tb_cmp_operand *o)
{
	if (byte & ~0x3fu)
		return iop_fail(c, TB_ERR_PARAM, "%s operand 0x%x has unknown "
				"bits", what, byte);
	o->kind = byte & 3u;
	o->fmt = byte >> 2 & 7u;
	o->repeat = (byte & TB_CMP_REPEAT) != 0;
	o->a0 = p[0];
	o->a1 = p[1];
	o->w = (int)(p[2] & 0xffffu);
	o->h = (int)(p[2] >> 16);
	o->ox = (int32_t)p[3];
	o->oy = (int32_t)p[4];
	if (o->fmt >= TB_CFMT_COUNT)
		return iop_fail(c, TB_ERR_PARAM, "%s format %u unknown", what,
				o->fmt);
	switch (o->kind) {
	case TB_CMP_NONE:
		return true;
	case TB_CMP_SOLID:
		if (o->fmt != TB_CFMT_A8R8G8B8)
			return iop_fail(c, TB_ERR_PARAM, "solid %s must be "
					"A8R8G8B8", what);
		return true;
	default:
		break;
	}
	if (o->w == 0 || o->h == 0)
		return iop_fail(c, TB_ERR_PARAM, "%s %s image %dx%d is empty",
				what, kind_names[o->kind], o->w, o->h);
	if (o->kind == TB_CMP_QUAD) {
		tb_rect r;
		if (o->fmt != TB_CFMT_A8R8G8B8 && o->fmt != TB_CFMT_X8R8G8B8)
			return iop_fail(c, TB_ERR_PARAM, "%s in pixel memory "
					"must be A8R8G8B8 or X8R8G8B8", what);
		return iop_check_rect(c, what, (int32_t)o->a0,
				      (int32_t)o->a1, o->w, o->h, &r);
	}
	uint64_t row = composite_row_bytes(o->fmt, o->w);
	if (o->h > 1 && o->a1 < row)
		return iop_fail(c, TB_ERR_PARAM, "%s stride %u below its "
				"%llu-byte rows", what, o->a1,
				(unsigned long long)row);
	return iop_check_data(c, what, o->a0,
			      (uint64_t)(o->h - 1) * o->a1 + row);
}

bool iop_decode_composite(struct iop *c)
{
	if (!iop_check_len(c, TB_COMPOSITE_WORDS))
		return false;
	if (c->in.flags >= TB_RENDER_OP_COUNT)
		return iop_fail(c, TB_ERR_PARAM, "unknown RENDER operator %u",
				c->in.flags);
	tb_rect *r = &c->in.u.composite.rect;
	if (!iop_check_rect(c, "rectangle", iop_sword(c, 0), iop_sword(c, 1),
			    iop_sword(c, 2), iop_sword(c, 3), r))
		return false;
	uint32_t f = c->p[4];
	if (f & ~(0x3u | 0xffffu << 8 | TB_COMPOSITE_CA))
		return iop_fail(c, TB_ERR_PARAM, "formats word 0x%x has "
				"unknown bits", f);
	c->in.u.composite.dfmt = f & 3u;
	if (c->in.u.composite.dfmt > TB_CFMT_X8R8G8B8)
		return iop_fail(c, TB_ERR_PARAM, "destination format %u is "
				"not a pixel memory format",
				c->in.u.composite.dfmt);
	c->in.u.composite.ca = (f & TB_COMPOSITE_CA) != 0;
	struct tb_cmp_operand *s = &c->in.u.composite.src;
	struct tb_cmp_operand *m = &c->in.u.composite.mask;
	if (!decode_operand(c, "source", f >> 8 & 0xffu, c->p + 5, s) ||
	    !decode_operand(c, "mask", f >> 16 & 0xffu, c->p + 10, m))
		return false;
	if (s->kind == TB_CMP_NONE)
		return iop_fail(c, TB_ERR_PARAM, "the source operand is NONE");
	if (c->in.u.composite.ca && m->kind == TB_CMP_NONE)
		return iop_fail(c, TB_ERR_PARAM, "component alpha without a "
				"mask");
	return true;
}

/*
 * The IOP's decoder of COMPUTE (ISA 2; §2.4, §4.5, §4.7-§4.10): the
 * operation, the rectangle, the source (a rectangle of SRC_QUAD, rows of
 * the data buffer, or FG) and the operation's argument, all checked
 * before the compute phase runs. Exact.
 */
#include "iop_priv.h"

bool iop_decode_compute(struct iop *c)
{
	if (!iop_check_len(c, TB_COMPUTE_WORDS))
		return false;
	uint32_t op = c->in.flags, src = c->p[4], a0 = c->p[5], a1 = c->p[6];
	uint32_t arg = c->p[7];
	if (op >= TB_COMPUTE_OP_COUNT)
		return iop_fail(c, TB_ERR_PARAM, "unknown COMPUTE operation %u",
				op);
	tb_rect *r = &c->in.u.compute.rect;
	if (!iop_check_rect(c, "rectangle", iop_sword(c, 0), iop_sword(c, 1),
			    iop_sword(c, 2), iop_sword(c, 3), r))
		return false;
	if (src >= TB_SRC_COUNT)
		return iop_fail(c, TB_ERR_PARAM, "unknown COMPUTE source %u",
				src);
	tb_rect sr;
	if (src == TB_SRC_QUAD &&
	    !iop_check_rect(c, "source", (int32_t)a0, (int32_t)a1, r->w, r->h,
			    &sr))
		return false;
	if (src == TB_SRC_DATA && r->w > 0 && r->h > 0 &&
	    !iop_check_data(c, "source pixels", a0,
			    (uint64_t)(r->h - 1) * a1 + 4 * (uint64_t)r->w))
		return false;
	if (op == TB_COMPUTE_COMPOSITE && arg >= TB_PD_COUNT)
		return iop_fail(c, TB_ERR_PARAM, "unknown Porter-Duff operator "
				"%u", arg);
	if (op == TB_COMPUTE_MAC && arg > 0xffff)
		return iop_fail(c, TB_ERR_PARAM, "MAC coefficient 0x%x beyond "
				"16 bits", arg);
	if (op == TB_COMPUTE_ATTENUATE && arg > 255)
		return iop_fail(c, TB_ERR_PARAM, "attenuation %u beyond 255",
				arg);
	c->in.u.compute.src = src;
	c->in.u.compute.a0 = a0;
	c->in.u.compute.a1 = a1;
	c->in.u.compute.arg = arg;
	return true;
}

/* Whether the COMPUTE operation reads its source. */
bool iop_compute_reads_source(const struct tb_instr *in)
{
	switch (in->flags) {
	case TB_COMPUTE_COMPOSITE: case TB_COMPUTE_MULTIPLY:
	case TB_COMPUTE_ADD: case TB_COMPUTE_MAX: case TB_COMPUTE_MAC:
		return true;
	}
	return false;
}

/*
 * The IOP's packet checks (§3.1), shared by every decoder: length, flags,
 * rectangles inside the quadrant, data-buffer references and quadrant
 * registers, each failing with a named error ("packet 2 (TRIANGLE) at
 * offset 0x8: bounding box 1200,0 100x10 beyond quadrant"). Exact: the
 * board checks a packet completely before any of it takes effect.
 */
#include <stdio.h>

#include "iop_priv.h"

static const char *const reg_names[TB_REG_COUNT] = {
	"FG", "BG", "PLANEMASK", "ROP", "ZFUNC", "CLIP_MODE", "WINDOW_ID",
	"SRC_ID", "WRITE_EN", "DST_QUAD", "SRC_QUAD", "Z_QUAD", "TAG",
	"CLEAR_Z", "BUILDUP_QUAD", "BUILDUP2_QUAD"
};

const char *iop_reg_name(uint32_t r)
{
	return r < TB_REG_COUNT ? reg_names[r] : "UNKNOWN";
}

bool iop_fail(struct iop *c, enum tb_error err, const char *fmt, ...)
{
	c->err = err;
	if (!c->st)
		return false;
	char detail[128];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(detail, sizeof(detail), fmt, ap);
	va_end(ap);
	snprintf(c->st->message, sizeof(c->st->message),
		 "packet %u (%s) at offset 0x%x: %s", c->in.index,
		 tb_opcode_name(c->in.op), c->in.offset, detail);
	return false;
}

bool iop_check_len(struct iop *c, uint32_t want)
{
	if (c->len == want)
		return true;
	return iop_fail(c, TB_ERR_LENGTH, "length %u, %s takes %u words",
			c->len, tb_opcode_name(c->in.op), want);
}

bool iop_check_flags(struct iop *c, uint32_t allowed)
{
	if ((c->in.flags & ~allowed) == 0)
		return true;
	return iop_fail(c, TB_ERR_PARAM, "unknown flags 0x%x",
			c->in.flags & ~allowed);
}

bool iop_check_rect(struct iop *c, const char *what, int32_t x, int32_t y,
		    int32_t w, int32_t h, tb_rect *out)
{
	if (w < 0 || h < 0)
		return iop_fail(c, TB_ERR_COORD, "%s %dx%d has a negative "
				"size", what, w, h);
	if (x < 0 || y < 0 || (int64_t)x + w > TB_QUAD_W ||
	    (int64_t)y + h > TB_QUAD_H)
		return iop_fail(c, TB_ERR_COORD, "%s %d,%d %dx%d beyond "
				"quadrant", what, x, y, w, h);
	out->x = x;
	out->y = y;
	out->w = w;
	out->h = h;
	return true;
}

bool iop_check_data(struct iop *c, const char *what, uint64_t offset,
		    uint64_t bytes)
{
	if (bytes == 0)
		return true;
	if (offset + bytes <= c->ndata && c->data)
		return true;
	return iop_fail(c, TB_ERR_DATA_REF, "%s bytes 0x%llx..0x%llx beyond "
			"the %zu-byte data buffer", what,
			(unsigned long long)offset,
			(unsigned long long)(offset + bytes - 1), c->ndata);
}

bool iop_check_quad(struct iop *c, enum tb_reg r)
{
	uint32_t q = c->b->reg[r];
	if (pixmem_valid(&c->b->pm, (int)q))
		return true;
	return iop_fail(c, TB_ERR_QUADRANT, "%s %u is not an allocated "
			"quadrant", iop_reg_name(r), q);
}

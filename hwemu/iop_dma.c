/*
 * The IOP's DMA side (§3.1, Figure 4): the decoder of DMA_WRITE and
 * DMA_READ in the four pixel formats (2D unpacked, 2D packed 8-bit and
 * 1-bit, 3D virtual, 3D physical), and the IOP cycles and S_bus bytes of
 * every packet's pixel data (DMA and bitmap rows, on the IOP of their scan
 * line, y mod 4). Approximates: an IOP cycle is one 32-bit word parsed or
 * moved; the S_bus itself is not timed here.
 */
#include "iop_priv.h"

static bool decode_dma_points(struct iop *c)
{
	tb_rect *r = &c->in.u.dma.rect;
	int32_t n = iop_sword(c, 2);
	if (n < 0 || iop_sword(c, 3) != 1)
		return iop_fail(c, TB_ERR_PARAM, "3D physical DMA takes w = "
				"points (>= 0) and h = 1, not %dx%d", n,
				iop_sword(c, 3));
	if (c->p[5] != 0 && c->p[5] < 12)
		return iop_fail(c, TB_ERR_PARAM, "3D physical point stride %u "
				"is below 12 bytes", c->p[5]);
	r->x = r->y = 0;
	r->w = n;
	r->h = 1;
	if (n == 0)
		return true;
	uint32_t ps = dma_point_stride(c->p[5]);
	if (!iop_check_data(c, "points", c->p[4],
			    (uint64_t)(n - 1) * ps + 12))
		return false;
	for (int32_t k = 0; k < n; k++) {
		uint32_t xy = dma_load32(c->data + c->p[4] + (size_t)k * ps);
		uint32_t x = xy & 0xffffu, y = xy >> 16;
		if (x >= TB_QUAD_W || y >= TB_QUAD_H)
			return iop_fail(c, TB_ERR_COORD, "point %d at %u,%u "
					"beyond quadrant", k, x, y);
	}
	return true;
}

bool iop_decode_dma(struct iop *c)
{
	if (!iop_check_len(c, TB_DMA_WORDS))
		return false;
	uint32_t fmt = c->in.flags;
	if (fmt >= TB_DMA_FORMAT_COUNT)
		return iop_fail(c, TB_ERR_PARAM, "unknown DMA format %u", fmt);
	c->in.u.dma.format = fmt;
	c->in.u.dma.offset = c->p[4];
	c->in.u.dma.stride = c->p[5];
	if (fmt == TB_DMA_3D_PHYSICAL)
		return decode_dma_points(c);
	tb_rect *r = &c->in.u.dma.rect;
	if (!iop_check_rect(c, "rectangle", iop_sword(c, 0), iop_sword(c, 1),
			    iop_sword(c, 2), iop_sword(c, 3), r))
		return false;
	if (r->w == 0 || r->h == 0)
		return true;
	if (c->in.op == TB_OP_DMA_READ && r->h > 1 &&
	    c->p[5] < dma_row_bytes(fmt, r->w))
		return iop_fail(c, TB_ERR_PARAM, "read rows of %llu bytes "
				"overlap at stride %u",
				(unsigned long long)dma_row_bytes(fmt, r->w),
				c->p[5]);
	return iop_check_data(c, "pixel data", c->p[4],
			      (uint64_t)(r->h - 1) * c->p[5] +
				      dma_row_bytes(fmt, r->w));
}

void iop_rows(tb_board *b, int y, int h, uint64_t words)
{
	if (h <= 0 || words == 0)
		return;
	unsigned cy[TB_IPE_ROWS]; /* an IOP per IPE row: y mod 4 */
	scan_counts_rows(y, h, cy);
	for (int j = 0; j < TB_NUM_IOPS; j++)
		b->stats.iop_cycles[j] += (uint64_t)cy[j] * words;
}

void iop_account_data(struct iop *c, const struct tb_exec *e)
{
	tb_board *b = c->b;
	tb_stats *st = &b->stats;
	for (int j = 0; j < TB_NUM_IOPS; j++)
		st->iop_cycles[j] += c->len; /* broadcast parse */
	const struct tb_instr *in = &c->in;
	if (in->op == TB_OP_BITMAP) {
		const tb_rect *r = &in->u.bitmap.rect;
		uint32_t first = in->u.bitmap.bitx / 8;
		uint64_t last = ((uint64_t)in->u.bitmap.bitx + r->w + 7) / 8;
		iop_rows(b, r->y, r->h, r->w ? (last - first + 3) / 4 : 0);
	}
	if (in->op == TB_OP_TABLE_LOAD && in->u.table.kind != TB_TABLE_XY2) {
		const tb_rect *fp = &in->u.table.fp;
		iop_rows(b, fp->y, fp->h, (uint64_t)fp->w);
		st->dma_bytes_in += (uint64_t)fp->w * (uint64_t)fp->h * 4;
	}
	if (in->op == TB_OP_COMPUTE && in->u.compute.src == TB_SRC_DATA &&
	    iop_compute_reads_source(in)) {
		const tb_rect *cr = &in->u.compute.rect;
		iop_rows(b, cr->y, cr->h, (uint64_t)cr->w);
		st->dma_bytes_in += (uint64_t)cr->w * (uint64_t)cr->h * 4;
	}
	if (in->op != TB_OP_DMA_WRITE && in->op != TB_OP_DMA_READ)
		return;
	const tb_rect *r = &in->u.dma.rect;
	bool write = in->op == TB_OP_DMA_WRITE;
	if (in->u.dma.format == TB_DMA_3D_PHYSICAL) {
		for (int k = 0; k < r->w; k++) {
			int x, y;
			uint32_t z, rgba;
			dma_point(e, (uint32_t)k, &x, &y, &z, &rgba);
			st->iop_cycles[y & 3] += 3;
		}
		st->dma_bytes_in += (uint64_t)r->w * (write ? 12 : 4);
		if (!write)
			st->dma_bytes_out += (uint64_t)r->w * 8;
		return;
	}
	uint64_t row = dma_row_bytes(in->u.dma.format, r->w);
	iop_rows(b, r->y, r->h, (row + 3) / 4);
	if (write)
		st->dma_bytes_in += row * (uint64_t)r->h;
	else
		st->dma_bytes_out += row * (uint64_t)r->h;
}

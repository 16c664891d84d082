/*
 * The IOP's DMA formats (§3.1): pixel data in the data buffer, mapped by
 * the command packet to quadrant space. Formats: 2D unpacked (a 32-bit word
 * per pixel), 2D packed (8-bit pixels four to a word, or 1-bit pixels LSB
 * first expanded to FG/BG), 3D virtual (z, rgba per pixel) and 3D physical
 * (xy, z, rgba per point). Words are host byte order. Approximates: the
 * four-channel DMA controller and its fifos are not timed, only the bytes
 * moved are counted (by the IOP, iop.c).
 */
#include <string.h>

#include "board_priv.h"

uint64_t dma_row_bytes(uint32_t format, int w)
{
	uint64_t n = (uint64_t)(w < 0 ? 0 : w);
	switch (format) {
	case TB_DMA_2D_UNPACKED: return n * 4;
	case TB_DMA_2D_PACKED8: return n;
	case TB_DMA_2D_PACKED1: return (n + 7) / 8;
	case TB_DMA_3D_VIRTUAL: return n * 8;
	case TB_DMA_3D_PHYSICAL: return n * 12;
	}
	return 0;
}

uint32_t dma_point_stride(uint32_t stride)
{
	return stride ? stride : 12;
}

uint32_t dma_load32(const uint8_t *p)
{
	uint32_t v;
	memcpy(&v, p, 4);
	return v;
}

void dma_store32(uint8_t *p, uint32_t v)
{
	memcpy(p, &v, 4);
}

bool dma_bit(const uint8_t *row, uint32_t bit, bool msb_first)
{
	uint8_t byte = row[bit >> 3];
	unsigned k = bit & 7;
	return ((msb_first ? byte >> (7 - k) : byte >> k) & 1) != 0;
}

static const uint8_t *row_ptr(const struct tb_exec *e, int r)
{
	return e->data + e->in->u.dma.offset +
	       (size_t)r * e->in->u.dma.stride;
}

void dma_fetch(const struct tb_exec *e, int r, int c, uint32_t *rgba,
	       uint32_t *z)
{
	const uint8_t *row = row_ptr(e, r);
	*z = 0;
	switch (e->in->u.dma.format) {
	case TB_DMA_2D_UNPACKED:
		*rgba = dma_load32(row + (size_t)c * 4);
		break;
	case TB_DMA_2D_PACKED8:
		*rgba = row[c];
		break;
	case TB_DMA_2D_PACKED1:
		*rgba = dma_bit(row, (uint32_t)c, false)
			? e->b->reg[TB_REG_FG] : e->b->reg[TB_REG_BG];
		break;
	case TB_DMA_3D_VIRTUAL:
		*z = dma_load32(row + (size_t)c * 8);
		*rgba = dma_load32(row + (size_t)c * 8 + 4);
		break;
	}
}

const uint32_t *dma_row_words(const struct tb_exec *e, int r)
{
	const uint8_t *row = row_ptr(e, r);
	if (e->in->u.dma.format != TB_DMA_2D_UNPACKED ||
	    ((uintptr_t)row & 3) != 0)
		return NULL;
	return (const uint32_t *)(const void *)row;
}

void dma_fetch_row(const struct tb_exec *e, int r, uint32_t *rgba,
		   uint32_t *z)
{
	const uint8_t *row = row_ptr(e, r);
	int w = e->in->u.dma.rect.w;
	uint32_t fg = e->b->reg[TB_REG_FG], bg = e->b->reg[TB_REG_BG];
	switch (e->in->u.dma.format) {
	case TB_DMA_2D_UNPACKED:
		memcpy(rgba, row, (size_t)w * 4);
		break;
	case TB_DMA_2D_PACKED8:
		for (int c = 0; c < w; c++)
			rgba[c] = row[c];
		break;
	case TB_DMA_2D_PACKED1:
		for (int c = 0; c < w; c++)
			rgba[c] = (row[c >> 3] >> (c & 7)) & 1 ? fg : bg;
		break;
	case TB_DMA_3D_VIRTUAL:
		for (int c = 0; c < w; c++) {
			z[c] = dma_load32(row + (size_t)c * 8);
			rgba[c] = dma_load32(row + (size_t)c * 8 + 4);
		}
		break;
	}
}

/* Readback: packed-8 keeps the low byte; packed-1 stores 1 where the pixel
 * has any bit under the plane mask set (a single-plane mask reads that
 * plane, as XYPixmap GetImage wants), leaving the other bits of a partial
 * byte alone. */
void dma_store_row(const struct tb_exec *e, int r, const uint32_t *rgba,
		   const uint32_t *z)
{
	uint8_t *row = e->wdata + e->in->u.dma.offset +
		       (size_t)r * e->in->u.dma.stride;
	int w = e->in->u.dma.rect.w;
	uint32_t pm = e->b->reg[TB_REG_PLANEMASK];
	switch (e->in->u.dma.format) {
	case TB_DMA_2D_UNPACKED:
		memcpy(row, rgba, (size_t)w * 4);
		break;
	case TB_DMA_2D_PACKED8:
		for (int c = 0; c < w; c++)
			row[c] = (uint8_t)rgba[c];
		break;
	case TB_DMA_2D_PACKED1:
		for (int c = 0; c < w; c++) {
			uint8_t bit = (uint8_t)(1u << (c & 7));
			if (rgba[c] & pm)
				row[c >> 3] |= bit;
			else
				row[c >> 3] &= (uint8_t)~bit;
		}
		break;
	case TB_DMA_3D_VIRTUAL:
		for (int c = 0; c < w; c++) {
			dma_store32(row + (size_t)c * 8, z[c]);
			dma_store32(row + (size_t)c * 8 + 4, rgba[c]);
		}
		break;
	}
}

void dma_store_pixel(const struct tb_exec *e, int r, int c, uint32_t rgba,
		     uint32_t z)
{
	uint8_t *row = e->wdata + e->in->u.dma.offset +
		       (size_t)r * e->in->u.dma.stride;
	switch (e->in->u.dma.format) {
	case TB_DMA_2D_UNPACKED:
		dma_store32(row + (size_t)c * 4, rgba);
		break;
	case TB_DMA_2D_PACKED8:
		row[c] = (uint8_t)rgba;
		break;
	case TB_DMA_2D_PACKED1: {
		uint8_t bit = (uint8_t)(1u << (c & 7));
		if (rgba & e->b->reg[TB_REG_PLANEMASK])
			row[c >> 3] |= bit;
		else
			row[c >> 3] &= (uint8_t)~bit;
		break;
	}
	case TB_DMA_3D_VIRTUAL:
		dma_store32(row + (size_t)c * 8, z);
		dma_store32(row + (size_t)c * 8 + 4, rgba);
		break;
	}
}

static const uint8_t *point_ptr(const struct tb_exec *e, uint32_t i)
{
	return e->data + e->in->u.dma.offset +
	       (size_t)i * dma_point_stride(e->in->u.dma.stride);
}

void dma_point(const struct tb_exec *e, uint32_t i, int *x, int *y,
	       uint32_t *z, uint32_t *rgba)
{
	const uint8_t *p = point_ptr(e, i);
	uint32_t xy = dma_load32(p);
	*x = (int)(xy & 0xffffu);
	*y = (int)(xy >> 16);
	*z = dma_load32(p + 4);
	*rgba = dma_load32(p + 8);
}

void dma_store_point(const struct tb_exec *e, uint32_t i, uint32_t z,
		     uint32_t rgba)
{
	uint8_t *p = e->wdata + (point_ptr(e, i) - e->data);
	dma_store32(p + 4, z);
	dma_store32(p + 8, rgba);
}

/*
 * Quadrant binding for a decoded instruction (§3.2): the pixel-logic state
 * it runs under (raster op, plane mask, clip mask, write enables,
 * visibility test), which quadrant registers it reads, the checks that
 * they name allocated quadrants (z never aliasing the colour quadrant),
 * paging them in and marking them busy for the packet, and the rows it
 * may write (for the post copy's bookkeeping). Approximates: paging costs
 * no cycles (pixmem.c).
 */
#include "iop_priv.h"

static bool is_3d(const struct tb_instr *in)
{
	if (in->op == TB_OP_TRIANGLE || in->op == TB_OP_QUAD ||
	    in->op == TB_OP_POLYLINE || in->op == TB_OP_SPHERE)
		return true;
	return (in->op == TB_OP_DMA_WRITE || in->op == TB_OP_DMA_READ) &&
	       (in->u.dma.format == TB_DMA_3D_VIRTUAL ||
		in->u.dma.format == TB_DMA_3D_PHYSICAL);
}

void iop_setup_pl(const tb_board *b, const struct tb_instr *in,
		  struct tb_pl *pl)
{
	const uint32_t *reg = b->reg;
	uint32_t we = reg[TB_REG_WRITE_EN];
	/* flags worked out in locals and stored once: reading back bytes
	 * just stored (any_write from we_*) stalled store forwarding */
	bool we_data = (we & TB_WE_DATA) != 0, we_tag = (we & TB_WE_TAG) != 0;
	bool we_z = false, ztest = false;
	unsigned rop = reg[TB_REG_ROP];
	uint32_t pm = reg[TB_REG_PLANEMASK], zconst = 0;
	if (in->op == TB_OP_TABLE_LOAD) {
		/* a table load is a transfer into memory: no pixel logic */
		rop = TB_ROP_COPY;
		pm = 0xffffffffu;
		we_data = true;
		we_tag = false;
	} else if (in->op == TB_OP_CLEAR) {
		bool colour = (in->flags & TB_CLEAR_COLOR) != 0;
		rop = TB_ROP_COPY;
		pm = 0xffffffffu;
		we_data = we_data && colour;
		we_tag = we_tag && colour;
		we_z = (in->flags & TB_CLEAR_DEPTH) != 0;
		zconst = reg[TB_REG_CLEAR_Z];
	} else if (is_3d(in) && in->op != TB_OP_DMA_READ) {
		we_z = (we & TB_WE_Z) != 0;
		ztest = reg[TB_REG_ZFUNC] != TB_Z_ALWAYS;
	} else if (in->op == TB_OP_COMPUTE) {
		rop = TB_ROP_COPY; /* the operation replaces the raster op */
	} else if (in->op == TB_OP_COMPOSITE) {
		rop = TB_ROP_COPY; /* RENDER has no raster op or plane mask */
		pm = 0xffffffffu;
	}
	unsigned pass = 0;
	if ((in->op == TB_OP_TRIANGLE || in->op == TB_OP_QUAD) &&
	    TB_POLY_MODE_PASS_OF(in->u.poly.mode) != TB_PASS_NONE) {
		pass = TB_POLY_MODE_PASS_OF(in->u.poly.mode);
		if (pass != TB_PASS_PEEL) {
			/* the pass writes only its count or flag */
			we_data = true;
			we_tag = we_z = false;
		}
	}
	*pl = (struct tb_pl){
		.rop = rop,
		.pm = pm,
		.clip_dst = in->op != TB_OP_TABLE_LOAD &&
			    (reg[TB_REG_CLIP_MODE] & TB_CLIP_DST) != 0,
		.clip_src = in->op == TB_OP_COPY_AREA &&
			    (reg[TB_REG_CLIP_MODE] & TB_CLIP_SRC) != 0,
		.wid = (uint8_t)reg[TB_REG_WINDOW_ID],
		.srcid = (uint8_t)reg[TB_REG_SRC_ID],
		.we_data = we_data,
		.we_tag = we_tag,
		.we_z = we_z,
		.any_write = we_data || we_tag || we_z,
		.tag = (uint8_t)reg[TB_REG_TAG],
		.ztest = ztest,
		.zfunc = reg[TB_REG_ZFUNC],
		.zconst = zconst,
		.pass = pass,
		.over = (in->op == TB_OP_TRIANGLE || in->op == TB_OP_QUAD) &&
			(in->u.poly.mode & TB_POLY_MODE_OVER) != 0,
	};
}

/* Which quadrant registers the instruction reads (the buildup ones in
 * buildup_quads). */
static void quads_used(const tb_board *b, const struct tb_instr *in,
		       const struct tb_pl *pl, bool *dst, bool *src, bool *z)
{
	*dst = *src = *z = false;
	switch (in->op) {
	case TB_OP_COMPUTE:
		*dst = in->flags != TB_COMPUTE_MAC;
		*src = in->u.compute.src == TB_SRC_QUAD &&
		       iop_compute_reads_source(in);
		/* CSG clears the depth of removed pixels with WRITE_EN Z */
		*z = (in->flags == TB_COMPUTE_CSG_RETAIN ||
		      in->flags == TB_COMPUTE_CSG_REMOVE) &&
		     (b->reg[TB_REG_WRITE_EN] & TB_WE_Z) != 0;
		break;
	case TB_OP_FILL_RECT: case TB_OP_SPANS: case TB_OP_LINE:
	case TB_OP_BITMAP: case TB_OP_DMA_WRITE:
	case TB_OP_TRIANGLE: case TB_OP_QUAD: case TB_OP_PATTERN:
	case TB_OP_POLYLINE: case TB_OP_SPHERE:
		*dst = true;
		*z = pl->ztest || pl->we_z;
		break;
	case TB_OP_COPY_AREA:
		*dst = *src = true;
		break;
	case TB_OP_COMPOSITE:
		*dst = true;
		*src = in->u.composite.src.kind == TB_CMP_QUAD ||
		       in->u.composite.mask.kind == TB_CMP_QUAD;
		break;
	case TB_OP_DMA_READ:
		*src = true;
		*z = is_3d(in);
		break;
	case TB_OP_CLEAR:
		*dst = pl->we_data || pl->we_tag || pl->clip_dst;
		*z = pl->we_z;
		break;
	case TB_OP_VIDEO:
		*src = in->flags == TB_VIDEO_POST_COPY;
		break;
	}
}

/* BUILDUP_QUAD (MAC, normalise, the PEEL pass's depth) and
 * BUILDUP2_QUAD (MAC, normalise). */
static void buildup_used(const struct tb_instr *in, bool *bu, bool *bu2)
{
	*bu = *bu2 = false;
	if (in->op == TB_OP_COMPUTE && (in->flags == TB_COMPUTE_MAC ||
					in->flags == TB_COMPUTE_NORMALISE))
		*bu = *bu2 = true;
	if ((in->op == TB_OP_TRIANGLE || in->op == TB_OP_QUAD) &&
	    TB_POLY_MODE_PASS_OF(in->u.poly.mode) == TB_PASS_PEEL)
		*bu = true;
}

static bool bind_buildup(struct iop *c, struct tb_exec *e)
{
	tb_board *b = c->b;
	bool bu, bu2;
	buildup_used(&c->in, &bu, &bu2);
	if ((bu && !iop_check_quad(c, TB_REG_BUILDUP_QUAD)) ||
	    (bu2 && !iop_check_quad(c, TB_REG_BUILDUP2_QUAD)))
		return false;
	uint32_t q1 = b->reg[TB_REG_BUILDUP_QUAD];
	uint32_t q2 = b->reg[TB_REG_BUILDUP2_QUAD];
	if (bu2 && q1 == q2)
		return iop_fail(c, TB_ERR_QUADRANT, "BUILDUP2_QUAD %u is also "
				"BUILDUP_QUAD", q2);
	char why[96];
	if (bu) {
		if (!pixmem_page_in(b, (int)q1, why, sizeof(why)))
			return iop_fail(c, TB_ERR_QUADRANT, "%s", why);
		e->buildup = pixmem_plane(&b->pm, (int)q1).data;
		e->pl.zpeel = e->buildup;
	}
	if (bu2) {
		if (!pixmem_page_in(b, (int)q2, why, sizeof(why)))
			return iop_fail(c, TB_ERR_QUADRANT, "%s", why);
		e->buildup2 = pixmem_plane(&b->pm, (int)q2).data;
	}
	return true;
}

bool iop_bind_quads(struct iop *c, struct tb_exec *e)
{
	tb_board *b = c->b;
	bool dst, src, z;
	quads_used(b, &c->in, &e->pl, &dst, &src, &z);
	if ((dst && !iop_check_quad(c, TB_REG_DST_QUAD)) ||
	    (src && !iop_check_quad(c, TB_REG_SRC_QUAD)) ||
	    (z && !iop_check_quad(c, TB_REG_Z_QUAD)))
		return false;
	uint32_t zq = b->reg[TB_REG_Z_QUAD];
	uint32_t aliased = c->in.op == TB_OP_DMA_READ ? b->reg[TB_REG_SRC_QUAD]
						      : b->reg[TB_REG_DST_QUAD];
	if (z && (dst || src) && zq == aliased)
		return iop_fail(c, TB_ERR_QUADRANT, "Z_QUAD %u is also the "
				"colour quadrant", zq);
	char why[96];
	const enum tb_reg regs[3] = { TB_REG_DST_QUAD, TB_REG_SRC_QUAD,
				      TB_REG_Z_QUAD };
	const bool want[3] = { dst, src, z };
	for (int k = 0; k < 3; k++)
		if (want[k] && !pixmem_page_in(b, (int)b->reg[regs[k]], why,
					       sizeof(why)))
			return iop_fail(c, TB_ERR_QUADRANT, "%s", why);
	if (dst) {
		struct tb_plane p = pixmem_plane(&b->pm,
						 (int)b->reg[TB_REG_DST_QUAD]);
		e->pl.dst = p.data;
		e->pl.dtag = p.tags;
	}
	if (src) {
		struct tb_plane p = pixmem_plane(&b->pm,
						 (int)b->reg[TB_REG_SRC_QUAD]);
		e->pl.src = p.data;
		e->pl.stag = p.tags;
	}
	if (z)
		e->pl.z = pixmem_plane(&b->pm, (int)zq).data;
	if (c->in.op == TB_OP_TABLE_LOAD) {
		int tq = c->in.u.table.quad;
		if (!pixmem_page_in(b, tq, why, sizeof(why)))
			return iop_fail(c, TB_ERR_QUADRANT, "%s", why);
		struct tb_plane p = pixmem_plane(&b->pm, tq);
		e->pl.dst = p.data;
		e->pl.dtag = p.tags;
	}
	if (c->in.op == TB_OP_LINE && c->in.u.line.style_slots) {
		enum tb_error err = line_style_bind(b, &c->in, why,
						    sizeof(why));
		if (err != TB_OK)
			return iop_fail(c, err, "%s", why);
	}
	return bind_buildup(c, e) && iop_bind_tables(c, e);
}

/* Rows of the destination (and z) quadrant the instruction may write,
 * for the host's post-copy bookkeeping (video_damage). */
static void written_rows(const struct tb_instr *in, int *y, int *h)
{
	const tb_rect *r = NULL;
	*y = 0;
	*h = 0;
	switch (in->op) {
	case TB_OP_FILL_RECT:
		if (in->flags & TB_FILL_LIST) {
			*y = in->u.fill.ymin;
			*h = in->u.fill.ymax - in->u.fill.ymin + 1;
			return;
		}
		r = &in->u.rect;
		break;
	case TB_OP_CLEAR: r = &in->u.rect; break;
	case TB_OP_SPANS:
		*y = in->u.spans.ymin;
		*h = in->u.spans.ymax - in->u.spans.ymin + 1;
		return;
	case TB_OP_LINE:
		*y = in->u.line.ymin;
		*h = in->u.line.ymax - in->u.line.ymin + 1;
		return;
	case TB_OP_POLYLINE:
		*y = in->u.polyline.ymin;
		*h = in->u.polyline.ymax - in->u.polyline.ymin + 1;
		return;
	case TB_OP_TRIANGLE: case TB_OP_QUAD: r = &in->u.poly.bbox; break;
	case TB_OP_BITMAP: r = &in->u.bitmap.rect; break;
	case TB_OP_COPY_AREA: r = &in->u.copy.dst; break;
	case TB_OP_PATTERN:
		if (in->u.pattern.list) {
			*y = in->u.pattern.ymin;
			*h = in->u.pattern.ymax - in->u.pattern.ymin + 1;
			return;
		}
		r = &in->u.pattern.rect;
		break;
	case TB_OP_SPHERE: r = &in->u.sphere.bbox; break;
	case TB_OP_COMPUTE: r = &in->u.compute.rect; break;
	case TB_OP_COMPOSITE: r = &in->u.composite.rect; break;
	case TB_OP_TABLE_LOAD: r = &in->u.table.fp; break;
	case TB_OP_DMA_WRITE:
		if (in->u.dma.format == TB_DMA_3D_PHYSICAL) {
			*h = TB_QUAD_H; /* points anywhere */
			return;
		}
		r = &in->u.dma.rect;
		break;
	default: return;
	}
	*y = r->y;
	*h = r->h;
}

void iop_damage(tb_board *b, const struct tb_instr *in,
		const struct tb_pl *pl)
{
	int y, h;
	written_rows(in, &y, &h);
	if (h <= 0)
		return;
	if (pl->dst)
		video_damage(b, in->op == TB_OP_TABLE_LOAD
				     ? in->u.table.quad
				     : (int)b->reg[TB_REG_DST_QUAD], y, h);
	if (pl->z && pl->we_z)
		video_damage(b, (int)b->reg[TB_REG_Z_QUAD], y, h);
	if (in->op == TB_OP_COMPUTE && in->flags == TB_COMPUTE_MAC) {
		video_damage(b, (int)b->reg[TB_REG_BUILDUP_QUAD], y, h);
		video_damage(b, (int)b->reg[TB_REG_BUILDUP2_QUAD], y, h);
	}
}

/*
 * Packing into packets and batching (§3: "a scene is constructed by
 * generating a sequence of instructions stored in a command buffer";
 * §5's "engine setup" ends here): set-up primitives become TRIANGLE /
 * QUAD / POLYLINE packets through hwemu's builders (titan/cmdbuf.h),
 * register loads are emitted only when the state a primitive needs
 * differs from what the buffer has loaded, and consecutive line segments
 * share one POLYLINE packet. Every buffer starts by loading all of the
 * state, so buffers are independent of what ran before them.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "t3d_pipe.h"

void t3d_pack_init(t3d_packer *p)
{
	memset(p, 0, sizeof(*p));
	tb_cmdbuf_init(&p->cb);
	p->want.zfunc = TB_Z_ALWAYS;
	p->want.write_en = TB_WE_DATA;
	p->want.clear_z = 0xffffffffu;
	p->want.z_buffer = -1;
	p->want.planemask = 0xffffffffu;
	p->want.buildup = p->want.buildup2 = -1;
	p->fresh = true;
}

void t3d_pack_fini(t3d_packer *p)
{
	tb_cmdbuf_fini(&p->cb);
	free(p->segs);
	p->segs = NULL;
}

void t3d_pack_reset(t3d_packer *p)
{
	tb_cmdbuf_reset(&p->cb);
	p->nsegs = 0;
	p->fresh = true;
}

static void load(t3d_packer *p, enum tb_reg reg, uint32_t want,
		 uint32_t *have)
{
	if (p->fresh || want != *have) {
		tb_emit_reg(&p->cb, reg, want);
		*have = want;
	}
}

void t3d_pack_state(t3d_packer *p)
{
	t3d_hwstate *w = &p->want, *h = &p->loaded;

	load(p, TB_REG_DST_QUAD, w->dst_buffer, &h->dst_buffer);
	load(p, TB_REG_SRC_QUAD, w->src_buffer, &h->src_buffer);
	if (p->fresh)
		tb_emit_reg(&p->cb, TB_REG_ROP, TB_ROP_COPY);
	load(p, TB_REG_PLANEMASK, w->planemask, &h->planemask);
	if (w->z_buffer >= 0)
		load(p, TB_REG_Z_QUAD, (uint32_t)w->z_buffer,
		     (uint32_t *)&h->z_buffer);
	if (w->buildup >= 0)
		load(p, TB_REG_BUILDUP_QUAD, (uint32_t)w->buildup,
		     (uint32_t *)&h->buildup);
	if (w->buildup2 >= 0)
		load(p, TB_REG_BUILDUP2_QUAD, (uint32_t)w->buildup2,
		     (uint32_t *)&h->buildup2);
	/* without a z buffer the board must neither test nor write z */
	uint32_t zf = w->z_buffer >= 0 ? w->zfunc : TB_Z_ALWAYS;
	uint32_t we = w->z_buffer >= 0 ? w->write_en : w->write_en & ~TB_WE_Z;
	load(p, TB_REG_ZFUNC, zf, &h->zfunc);
	load(p, TB_REG_WRITE_EN, we, &h->write_en);
	load(p, TB_REG_FG, w->fg, &h->fg);
	load(p, TB_REG_BG, w->bg, &h->bg);
	load(p, TB_REG_CLEAR_Z, w->clear_z, &h->clear_z);
	p->fresh = false;
}

void t3d_pack_polygon(t3d_packer *p, const t3d_poly_setup *s)
{
	t3d_pack_end_segments(p);
	t3d_pack_state(p);
	tb_emit_polygon(&p->cb, s->flags, s->x, s->y, s->w, s->h, s->edge,
			s->nedges, &s->r, &s->g, &s->b, &s->z);
}

void t3d_pack_polygon_ext(t3d_packer *p, const t3d_poly_setup *s,
			  uint32_t mode)
{
	t3d_pack_end_segments(p);
	t3d_pack_state(p);
	tb_emit_polygon_ext(&p->cb, s->flags, mode, s->x, s->y, s->w, s->h,
			    s->edge, s->nedges, &s->r, &s->g, &s->b, &s->z,
			    &s->a);
}

void t3d_pack_end_segments(t3d_packer *p)
{
	if (!p->nsegs)
		return;
	t3d_pack_state(p);
	tb_emit_polyline(&p->cb, p->seg_flags, p->seg_style, p->seg_filter,
			 p->segs, p->nsegs);
	p->nsegs = 0;
}

void t3d_pack_segment(t3d_packer *p, uint32_t flags, uint32_t filter,
		      const tb_line_seg *s)
{
	t3d_pack_segment_style(p, flags, 0, filter, s);
}

void t3d_pack_segment_style(t3d_packer *p, uint32_t flags, uint32_t style,
			    uint32_t filter, const tb_line_seg *s)
{
	if (p->nsegs && (flags != p->seg_flags || filter != p->seg_filter ||
			 style != p->seg_style ||
			 p->nsegs == T3D_MAX_SEGS_PER_PACKET))
		t3d_pack_end_segments(p);
	if (p->nsegs == p->segs_cap) {
		uint32_t cap = p->segs_cap ? p->segs_cap * 2 : 64;
		tb_line_seg *n = realloc(p->segs, cap * sizeof(*n));
		if (!n) {
			fprintf(stderr, "libtitan3d: out of memory\n");
			abort(); /* as the packet builders do */
		}
		p->segs = n;
		p->segs_cap = cap;
	}
	p->seg_flags = flags;
	p->seg_filter = filter;
	p->seg_style = style;
	p->segs[p->nsegs++] = *s;
}

void t3d_pack_clear(t3d_packer *p, bool color, bool depth, int x, int y,
		    int w, int h)
{
	uint32_t flags = (color ? TB_CLEAR_COLOR : 0) |
			 (depth && p->want.z_buffer >= 0 ? TB_CLEAR_DEPTH : 0);

	t3d_pack_end_segments(p);
	if (!flags)
		return;
	t3d_pack_state(p);
	/* CLEAR writes colour under WRITE_EN DATA: make sure it is on */
	if (color && !(p->loaded.write_en & TB_WE_DATA)) {
		p->loaded.write_en |= TB_WE_DATA;
		tb_emit_reg(&p->cb, TB_REG_WRITE_EN, p->loaded.write_en);
	}
	tb_emit_clear(&p->cb, flags, x, y, w, h);
}

void t3d_pack_copy_to_window(t3d_packer *p, uint32_t src, uint32_t window,
			     int x, int y, int w, int h)
{
	uint32_t dst = p->want.dst_buffer, src0 = p->want.src_buffer;
	uint32_t we = p->want.write_en, zf = p->want.zfunc;

	t3d_pack_end_segments(p);
	p->want.dst_buffer = window;
	p->want.src_buffer = src;
	p->want.write_en = TB_WE_DATA; /* a copy neither tests nor writes z */
	p->want.zfunc = TB_Z_ALWAYS;
	t3d_pack_state(p);
	tb_emit_copy_area(&p->cb, x, y, x, y, w, h);
	p->want.dst_buffer = dst;
	p->want.src_buffer = src0;
	p->want.write_en = we;
	p->want.zfunc = zf;
}

void t3d_pack_fence(t3d_packer *p, uint32_t seq)
{
	t3d_pack_end_segments(p);
	tb_emit_fence(&p->cb, seq);
}

void t3d_pack_table(t3d_packer *p, enum tb_table_kind kind, uint32_t slot,
		    int quad, int x, int y, const uint32_t *entries, size_t n)
{
	uint32_t off = entries ? tb_data_append(&p->cb, entries,
						n * sizeof(uint32_t)) : 0;

	t3d_pack_end_segments(p);
	tb_emit_table_load(&p->cb, kind, slot, quad, x, y, off);
}

int64_t t3d_linfn_eval(const tb_linfn *f, int x, int y, int frac)
{
	__extension__ typedef __int128 i128;
	i128 v = (i128)f->a * x + (i128)f->b * y + f->c;
	/* >> on a negative value: floor, as the board's shift */
	i128 d = (i128)1 << frac;
	i128 q = v >= 0 ? v / d : -((-v + d - 1) / d);
	return (int64_t)q;
}

/*
 * The IOP's decoders of the 2D instructions (§2.2, §4.4): FILL_RECT,
 * SPANS, LINE (the staircase walked once so that a line leaving the
 * quadrant is rejected undrawn), BITMAP, COPY_AREA and CLEAR. Each
 * checks the whole packet and records the rows it touches. Exact.
 */
#include "iop_priv.h"

bool iop_decode_fill(struct iop *c)
{
	return iop_check_len(c, 5) && iop_check_flags(c, 0) &&
	       iop_check_rect(c, "rectangle", iop_sword(c, 0),
			      iop_sword(c, 1), iop_sword(c, 2),
			      iop_sword(c, 3), &c->in.u.rect);
}

bool iop_decode_spans(struct iop *c)
{
	if (c->len < 2)
		return iop_check_len(c, 2);
	uint32_t n = c->p[0];
	if ((uint64_t)c->len != 2 + 3 * (uint64_t)n)
		return iop_fail(c, TB_ERR_LENGTH, "length %u, SPANS of %u "
				"spans takes %llu words", c->len, n,
				(unsigned long long)(2 + 3 * (uint64_t)n));
	if (!iop_check_flags(c, 0))
		return false;
	int ymin = TB_QUAD_H, ymax = -1;
	for (uint32_t k = 0; k < n; k++) {
		int32_t x = iop_sword(c, 1 + 3 * k), y = iop_sword(c, 2 + 3 * k);
		int32_t w = iop_sword(c, 3 + 3 * k);
		if (w < 0 || x < 0 || y < 0 || y >= TB_QUAD_H ||
		    (int64_t)x + w > TB_QUAD_W)
			return iop_fail(c, TB_ERR_COORD, "span %u (%d,%d "
					"width %d) beyond quadrant", k, x, y,
					w);
		ymin = y < ymin ? y : ymin;
		ymax = y > ymax ? y : ymax;
	}
	c->in.u.spans.ymin = ymin;
	c->in.u.spans.ymax = ymax;
	c->in.u.spans.xyw = c->p + 1;
	c->in.u.spans.n = n;
	return true;
}

bool iop_decode_line(struct iop *c)
{
	if (!iop_check_len(c, TB_LINE_WORDS) ||
	    !iop_check_flags(c, TB_LINE_XNEG | TB_LINE_YNEG |
					TB_LINE_YMAJOR | TB_LINE_STEP_ON_ZERO))
		return false;
	c->in.u.line.x = iop_sword(c, 0);
	c->in.u.line.y = iop_sword(c, 1);
	c->in.u.line.count = c->p[2];
	c->in.u.line.a = iop_sword(c, 3);
	c->in.u.line.b = iop_sword(c, 4);
	c->in.u.line.c = iop_sword(c, 5);
	uint32_t count = c->in.u.line.count;
	uint32_t major = (c->in.flags & TB_LINE_YMAJOR) ? TB_QUAD_H
							: TB_QUAD_W;
	if (count > major)
		return iop_fail(c, TB_ERR_COORD, "line of %u pixels beyond "
				"quadrant", count);
	/* a line leaving the quadrant is rejected before any of it is
	 * drawn: the staircase is monotone in x and y, so in closed form
	 * its first and last pixels bound it; otherwise it is walked */
	struct stair_form sf;
	if (count > 0 && scan_stair_closed(&c->in, &sf)) {
		bool ym = (c->in.flags & TB_LINE_YMAJOR) != 0;
		int sx = (c->in.flags & TB_LINE_XNEG) ? -1 : 1;
		int sy = (c->in.flags & TB_LINE_YNEG) ? -1 : 1;
		int64_t k = count - 1, m = scan_stair_minor_steps(&sf, k);
		int64_t x0 = c->in.u.line.x, y0 = c->in.u.line.y;
		int64_t x1 = x0 + sx * (ym ? m : k), y1 = y0 + sy * (ym ? k : m);
		if (x0 >= 0 && y0 >= 0 && x0 < TB_QUAD_W && y0 < TB_QUAD_H &&
		    x1 >= 0 && y1 >= 0 && x1 < TB_QUAD_W && y1 < TB_QUAD_H) {
			c->in.u.line.ymin = (int)(y0 < y1 ? y0 : y1);
			c->in.u.line.ymax = (int)(y0 < y1 ? y1 : y0);
			return true;
		}
		/* outside: the walk names the first pixel beyond */
	}
	struct scan_stair st;
	scan_stair_init(&st, &c->in);
	int ymin = TB_QUAD_H, ymax = -1;
	for (uint32_t k = 0; k < count; k++) {
		if (st.x < 0 || st.y < 0 || st.x >= TB_QUAD_W ||
		    st.y >= TB_QUAD_H)
			return iop_fail(c, TB_ERR_COORD, "line pixel %u at "
					"%d,%d beyond quadrant", k, st.x,
					st.y);
		ymin = st.y < ymin ? st.y : ymin;
		ymax = st.y > ymax ? st.y : ymax;
		scan_stair_step(&st);
	}
	c->in.u.line.ymin = ymin;
	c->in.u.line.ymax = ymax;
	return true;
}

bool iop_decode_bitmap(struct iop *c)
{
	if (!iop_check_len(c, TB_BITMAP_WORDS) ||
	    !iop_check_flags(c, TB_BITMAP_OPAQUE | TB_BITMAP_MSB_FIRST) ||
	    !iop_check_rect(c, "rectangle", iop_sword(c, 0), iop_sword(c, 1),
			    iop_sword(c, 2), iop_sword(c, 3),
			    &c->in.u.bitmap.rect))
		return false;
	c->in.u.bitmap.offset = c->p[4];
	c->in.u.bitmap.stride = c->p[5];
	c->in.u.bitmap.bitx = c->p[6];
	const tb_rect *r = &c->in.u.bitmap.rect;
	if (r->w == 0 || r->h == 0)
		return true;
	uint64_t row = ((uint64_t)c->p[6] + (uint64_t)r->w + 7) / 8;
	return iop_check_data(c, "bitmap", c->p[4],
			      (uint64_t)(r->h - 1) * c->p[5] + row);
}

bool iop_decode_copy(struct iop *c)
{
	tb_rect src = { 0, 0, 0, 0 };
	if (!iop_check_len(c, TB_COPY_WORDS) || !iop_check_flags(c, 0) ||
	    !iop_check_rect(c, "source", iop_sword(c, 0), iop_sword(c, 1),
			    iop_sword(c, 4), iop_sword(c, 5), &src) ||
	    !iop_check_rect(c, "destination", iop_sword(c, 2),
			    iop_sword(c, 3), iop_sword(c, 4), iop_sword(c, 5),
			    &c->in.u.copy.dst))
		return false;
	c->in.u.copy.sx = src.x;
	c->in.u.copy.sy = src.y;
	return true;
}

bool iop_decode_clear(struct iop *c)
{
	return iop_check_len(c, TB_CLEAR_WORDS) &&
	       iop_check_flags(c, TB_CLEAR_COLOR | TB_CLEAR_DEPTH) &&
	       iop_check_rect(c, "rectangle", iop_sword(c, 0),
			      iop_sword(c, 1), iop_sword(c, 2),
			      iop_sword(c, 3), &c->in.u.rect);
}

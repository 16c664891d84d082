/*
 * The IOP's decoders of the 2D instructions (§2.2, §4.4): FILL_RECT,
 * SPANS, LINE (the staircase walked once so that a line leaving the
 * quadrant is rejected undrawn), BITMAP, COPY_AREA and CLEAR. Each
 * checks the whole packet and records the rows it touches. Exact.
 */
#include <stdio.h>

#include "iop_priv.h"

bool iop_check_rect_list(struct iop *c, uint32_t first, uint32_t n,
			 int *ymin, int *ymax)
{
	*ymin = TB_QUAD_H;
	*ymax = -1;
	for (uint32_t k = 0; k < n; k++) {
		uint32_t i = first + 4 * k;
		int32_t x = iop_sword(c, i), y = iop_sword(c, i + 1);
		int32_t w = iop_sword(c, i + 2), h = iop_sword(c, i + 3);
		if (w < 0 || h < 0 || x < 0 || y < 0 ||
		    (int64_t)x + w > TB_QUAD_W || (int64_t)y + h > TB_QUAD_H)
			return iop_fail(c, TB_ERR_COORD, "list rectangle %u "
					"%d,%d %dx%d beyond quadrant or of "
					"negative size", k, x, y, w, h);
		if (w == 0 || h == 0)
			continue;
		*ymin = y < *ymin ? y : *ymin;
		*ymax = y + h - 1 > *ymax ? y + h - 1 : *ymax;
	}
	return true;
}

/* TB_FILL_LIST: every rectangle checked before any is drawn; the rows
 * touched are the union of theirs. */
static bool decode_fill_list(struct iop *c)
{
	if (c->len < 2)
		return iop_check_len(c, 2);
	uint32_t n = c->p[0];
	if (n == 0 || (uint64_t)c->len != TB_FILL_LIST_WORDS((uint64_t)n))
		return iop_fail(c, TB_ERR_LENGTH, "length %u, a FILL_RECT list "
				"of %u rectangles takes %llu words (n >= 1)",
				c->len, n, (unsigned long long)
				TB_FILL_LIST_WORDS((uint64_t)n));
	int ymin, ymax;
	if (!iop_check_rect_list(c, 1, n, &ymin, &ymax))
		return false;
	c->in.u.fill.list = c->p + 1;
	c->in.u.fill.n = n;
	c->in.u.fill.ymin = ymin;
	c->in.u.fill.ymax = ymax;
	return true;
}

/* Rectangle k of a FILL_RECT list (decoded: inside the quadrant). */
void fill_list_item(const struct tb_instr *in, uint32_t k, tb_rect *r)
{
	const uint32_t *w = in->u.fill.list + 4 * (size_t)k;
	r->x = (int)w[0];
	r->y = (int)w[1];
	r->w = (int)w[2];
	r->h = (int)w[3];
}

bool iop_decode_fill(struct iop *c)
{
	if (c->in.flags == TB_FILL_LIST)
		return decode_fill_list(c);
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

#define LINE_FLAGS (TB_LINE_XNEG | TB_LINE_YNEG | TB_LINE_YMAJOR | \
		    TB_LINE_STEP_ON_ZERO)

static void line_fields(struct tb_instr *in, uint32_t flags,
			const uint32_t *w)
{
	in->flags = flags;
	in->u.line.x = (int32_t)w[0];
	in->u.line.y = (int32_t)w[1];
	in->u.line.count = w[2];
	in->u.line.a = (int32_t)w[3];
	in->u.line.b = (int32_t)w[4];
	in->u.line.c = (int32_t)w[5];
}

void line_list_item(const struct tb_instr *in, uint32_t k,
		    struct tb_instr *out)
{
	if (!(in->flags & TB_LINE_LIST)) {
		*out = *in;
		return;
	}
	/* a line reads no other field: copying the whole instruction (256
	 * bytes) per line was a tenth of the board's time under -seg10 */
	out->op = in->op;
	out->index = in->index;
	out->offset = in->offset;
	out->u.line = in->u.line;
	const uint32_t *w = in->u.line.list + 7 * (size_t)k;
	line_fields(out, w[0], w + 1);
}

static bool check_line(struct iop *c, struct tb_instr *in, int item);

/* x-major lines up to this long have their rows bounded by the square of
 * their length (check_line) */
#define LINE_SQUARE_ROWS 32

/* The square of count pixels from (x0, y0) in the line's directions: when
 * both its corners are inside the quadrant, so is the line (each
 * staircase step moves the major axis one pixel and the minor one at most
 * one), and its rows lie in *lo..*hi. */
static bool line_square_inside(uint32_t flags, int64_t x0, int64_t y0,
			       uint32_t count, int *lo, int *hi)
{
	int64_t k = (int64_t)count - 1;
	int64_t x1 = x0 + ((flags & TB_LINE_XNEG) ? -k : k);
	int64_t y1 = y0 + ((flags & TB_LINE_YNEG) ? -k : k);
	if (!(x0 >= 0 && y0 >= 0 && x0 < TB_QUAD_W && y0 < TB_QUAD_H &&
	      x1 >= 0 && y1 >= 0 && x1 < TB_QUAD_W && y1 < TB_QUAD_H))
		return false;
	*lo = (int)(y0 < y1 ? y0 : y1);
	*hi = (int)(y0 < y1 ? y1 : y0);
	return true;
}

/* A list line's flags: the direction bits, and a line style (§4.4) with
 * its array, phase and repeat count; the arrays used gather in *slots. */
static bool check_style(struct iop *c, uint32_t k, uint32_t f,
			uint32_t *slots)
{
	uint32_t style = TB_LINE_STYLE | TB_LINE_STYLE_DOUBLE |
			 TB_LINE_STYLE_BITS(7, 1023, 1024);
	if (!(f & TB_LINE_STYLE) ? (f & ~LINE_FLAGS) != 0
				 : (f & ~(LINE_FLAGS | style)) != 0)
		return iop_fail(c, TB_ERR_PARAM, "line %u: flags 0x%x "
				"(XNEG, YNEG, YMAJOR, STEP_ON_ZERO, and "
				"the style bits with STYLE only)", k, f);
	if (!(f & TB_LINE_STYLE))
		return true;
	if (TB_LINE_STYLE_PHASE(f) >= TB_LINE_STYLE_REPEAT(f))
		return iop_fail(c, TB_ERR_PARAM, "line %u: style phase %u "
				"not below its repeat count %u", k,
				TB_LINE_STYLE_PHASE(f), TB_LINE_STYLE_REPEAT(f));
	*slots |= 1u << TB_LINE_STYLE_SLOT(f);
	return true;
}

/* TB_LINE_LIST: every line checked (as a LINE packet is) before any is
 * drawn; the rows touched are the union of theirs. */
static bool decode_line_list(struct iop *c)
{
	if (c->len < 2)
		return iop_check_len(c, 2);
	uint32_t n = c->p[0];
	if (n == 0 || (uint64_t)c->len != TB_LINE_LIST_WORDS((uint64_t)n))
		return iop_fail(c, TB_ERR_LENGTH, "length %u, a LINE list of "
				"%u lines takes %llu words (n >= 1)", c->len,
				n, (unsigned long long)TB_LINE_LIST_WORDS(
					(uint64_t)n));
	int ymin = TB_QUAD_H, ymax = -1;
	uint32_t slots = 0;
	const uint32_t *w = c->p + 1;
	for (uint32_t k = 0; k < n; k++, w += 7) {
		/* an unstyled short line inside the quadrant: check_line's
		 * square bound from the words (most lines of a list) */
		int lo, hi;
		if (!(w[0] & ~LINE_FLAGS) && w[3] - 1 < LINE_SQUARE_ROWS &&
		    line_square_inside(w[0], (int32_t)w[1], (int32_t)w[2], w[3],
				       &lo, &hi)) {
			ymin = lo < ymin ? lo : ymin;
			ymax = hi > ymax ? hi : ymax;
			continue;
		}
		if (!check_style(c, k, w[0], &slots))
			return false;
		struct tb_instr one;
		one.op = c->in.op;
		one.u.line = c->in.u.line;
		line_fields(&one, w[0], w + 1);
		if (!check_line(c, &one, (int)k))
			return false;
		if (one.u.line.count == 0)
			continue;
		ymin = one.u.line.ymin < ymin ? one.u.line.ymin : ymin;
		ymax = one.u.line.ymax > ymax ? one.u.line.ymax : ymax;
	}
	line_fields(&c->in, c->in.flags, c->p + 2);
	c->in.u.line.list = c->p + 1;
	c->in.u.line.n = n;
	c->in.u.line.style_slots = slots;
	c->in.u.line.ymin = ymin;
	c->in.u.line.ymax = ymax;
	return true;
}

bool iop_decode_line(struct iop *c)
{
	if (c->in.flags == TB_LINE_LIST)
		return decode_line_list(c);
	if (!iop_check_len(c, TB_LINE_WORDS) ||
	    !iop_check_flags(c, LINE_FLAGS))
		return false;
	line_fields(&c->in, c->in.flags, c->p);
	c->in.u.line.list = NULL;
	c->in.u.line.n = 1;
	c->in.u.line.style_slots = 0;
	return check_line(c, &c->in, -1);
}

/* One line's count and pixels inside the quadrant; sets its rows. In a
 * list (item >= 0) the messages name the line. */
static bool check_line(struct iop *c, struct tb_instr *in, int item)
{
	/* the name is formatted only for an error: snprintf for every line
	 * of a list was a sixth of the server's time under x11perf -seg10 */
	char who[24] = "line";
#define LINE_WHO() (item >= 0 ? (snprintf(who, sizeof(who), \
					  "list line %d", item), who) : who)
	uint32_t count = in->u.line.count;
	uint32_t major = (in->flags & TB_LINE_YMAJOR) ? TB_QUAD_H
						       : TB_QUAD_W;
	if (count > major)
		return iop_fail(c, TB_ERR_COORD, "%s of %u pixels beyond "
				"quadrant", LINE_WHO(), count);
	/* a line leaving the quadrant is rejected before any of it is
	 * drawn. Each staircase step moves the major axis one pixel and the
	 * minor one at most one, so the square of count pixels from the
	 * first one bounds the line: inside it, the line is, and a short
	 * x-major line's rows are taken as the square's (a few rows more
	 * damage at most) without the closed form's divide */
	bool ym = (in->flags & TB_LINE_YMAJOR) != 0;
	int64_t x0 = in->u.line.x, y0 = in->u.line.y;
	if (count > 0 && (ym || count <= LINE_SQUARE_ROWS) &&
	    line_square_inside(in->flags, x0, y0, count, &in->u.line.ymin,
			       &in->u.line.ymax))
		return true;
	/* the staircase is monotone in x and y, so in closed form its
	 * first and last pixels bound it; otherwise it is walked */
	struct stair_form sf;
	if (count > 0 && scan_stair_closed(in, &sf)) {
		int sx = (in->flags & TB_LINE_XNEG) ? -1 : 1;
		int sy = (in->flags & TB_LINE_YNEG) ? -1 : 1;
		int64_t k = count - 1, m = scan_stair_minor_steps(&sf, k);
		int64_t x1 = x0 + sx * (ym ? m : k), y1 = y0 + sy * (ym ? k : m);
		if (x0 >= 0 && y0 >= 0 && x0 < TB_QUAD_W && y0 < TB_QUAD_H &&
		    x1 >= 0 && y1 >= 0 && x1 < TB_QUAD_W && y1 < TB_QUAD_H) {
			in->u.line.ymin = (int)(y0 < y1 ? y0 : y1);
			in->u.line.ymax = (int)(y0 < y1 ? y1 : y0);
			return true;
		}
		/* outside: the walk names the first pixel beyond */
	}
	struct scan_stair st;
	scan_stair_init(&st, in);
	int ymin = TB_QUAD_H, ymax = -1;
	for (uint32_t k = 0; k < count; k++) {
		if (st.x < 0 || st.y < 0 || st.x >= TB_QUAD_W ||
		    st.y >= TB_QUAD_H)
			return iop_fail(c, TB_ERR_COORD, "%s pixel %u at "
					"%d,%d beyond quadrant", LINE_WHO(), k,
					st.x, st.y);
		ymin = st.y < ymin ? st.y : ymin;
		ymax = st.y > ymax ? st.y : ymax;
		scan_stair_step(&st);
	}
	in->u.line.ymin = ymin;
	in->u.line.ymax = ymax;
	return true;
#undef LINE_WHO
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

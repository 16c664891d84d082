/*
 * Bounding-box scan of the IPEs (§2.2, §3.3, Figure 2): Id alignment of an
 * IPE to its first pixel from any corner of the bounding box (the
 * adjustment stage), the staircase scan of lines, and the scan direction of
 * overlapped area copies. Interleave ownership: IPE (i, j) owns the pixels
 * with x mod 5 == i and y mod 4 == j. The bi-direct and scan-line orders
 * themselves are walked by render_ref.c; the fast path only needs the
 * counts, which are arithmetic on x mod 5 and y mod 4.
 */
#include "board_priv.h"

int scan_count_mod(int start, int n, int m, int r)
{
	if (n <= 0)
		return 0;
	int first = scan_align(start, 0, m, r, 1);
	int end = start + n;
	return first >= end ? 0 : (end - 1 - first) / m + 1;
}

int scan_align(int lo, int hi, int m, int r, int dir)
{
	if (dir > 0)
		return lo + ((r - lo % m) % m + m) % m;
	return hi - ((hi % m - r) % m + m) % m;
}

void scan_stair_init(struct scan_stair *st, const struct tb_instr *in)
{
	st->x = in->u.line.x;
	st->y = in->u.line.y;
	st->sx = (in->flags & TB_LINE_XNEG) ? -1 : 1;
	st->sy = (in->flags & TB_LINE_YNEG) ? -1 : 1;
	st->f = in->u.line.c;
	st->a = in->u.line.a;
	st->b = in->u.line.b;
	st->ymajor = (in->flags & TB_LINE_YMAJOR) != 0;
	st->on_zero = (in->flags & TB_LINE_STEP_ON_ZERO) != 0;
}

/* One staircase step: the major axis always, adding its increment; the
 * minor axis when f is then > 0 (>= 0 with STEP_ON_ZERO), adding its
 * increment. The host folds the step signs into A and B. */
void scan_stair_step(struct scan_stair *st)
{
	if (!st->ymajor) {
		st->x += st->sx;
		st->f += st->a;
		if (st->f > 0 || (st->on_zero && st->f == 0)) {
			st->y += st->sy;
			st->f += st->b;
		}
	} else {
		st->y += st->sy;
		st->f += st->b;
		if (st->f > 0 || (st->on_zero && st->f == 0)) {
			st->x += st->sx;
			st->f += st->a;
		}
	}
}

bool scan_stair_closed(const struct tb_instr *in, struct stair_form *sf)
{
	bool ymajor = (in->flags & TB_LINE_YMAJOR) != 0;
	int64_t c = in->u.line.c;
	sf->major = ymajor ? in->u.line.b : in->u.line.a;
	sf->minor = ymajor ? -(int64_t)in->u.line.a : -(int64_t)in->u.line.b;
	sf->thr = (in->flags & TB_LINE_STEP_ON_ZERO) ? -1 : 0;
	sf->c = c;
	/* after each step f stays in (thr - minor, thr]: at most one minor
	 * step per major step, and m_k = ceil((c + k major - thr) / minor) */
	return sf->minor > 0 && sf->major >= 0 && sf->major <= sf->minor &&
	       c <= sf->thr && c > sf->thr - sf->minor;
}

int64_t scan_stair_minor_steps(const struct stair_form *sf, int64_t k)
{
	int64_t num = sf->c + k * sf->major - sf->thr;
	return num <= 0 ? 0 : (num + sf->minor - 1) / sf->minor;
}

/* Like a blitter: scan away from the destination so that every source
 * pixel is read before the copy overwrites it. */
void scan_copy_dirs(const struct tb_instr *in, bool same_quad, int *dx,
		    int *dy)
{
	*dx = 1;
	*dy = 1;
	if (!same_quad)
		return;
	if (in->u.copy.dst.y > in->u.copy.sy)
		*dy = -1;
	if (in->u.copy.dst.x > in->u.copy.sx)
		*dx = -1;
}

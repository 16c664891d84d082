/*
 * The fast rendering path (the default): the functional result of the 20
 * IPEs computed a row or span at a time, with plain store loops for GXcopy
 * under a full plane mask and no clip (pixel_logic.c). Its statistics are
 * the same cycle model as the reference path's, counted arithmetically per
 * row (pixels per IPE in a run are a count on x mod 5) instead of per
 * pixel; a line (§2.2 staircase) counts its pixels per IPE in a local
 * array on x mod 5 and y mod 4 stepped with the walk. The Table 1
 * primitives have files of their own (render_fast_poly.c, _polyline.c,
 * _sphere.c), and the pixel logic under the common register states has
 * loops chosen once per packet (pl_span.c). Exact, by test:
 * tests/unit/test_paths.c compares it with render_ref.c over random
 * packets.
 */
#include <string.h>

#include "board_priv.h"

/* The value a fill stores into every pixel when the pixel logic is a
 * plain store into the data plane alone (GXcopy, clear, set or
 * copyInverted under a full plane mask, no test): false otherwise. */
static bool fill_store_value(const struct tb_pl *pl, uint32_t colour,
			     uint32_t *v)
{
	if (!pl_simple(pl) || !pl->we_data || pl->we_tag || pl->we_z ||
	    pl->pm != 0xffffffffu)
		return false;
	switch (pl->rop) {
	case TB_ROP_COPY: *v = colour; return true;
	case TB_ROP_CLEAR: *v = 0; return true;
	case TB_ROP_SET: *v = 0xffffffffu; return true;
	case TB_ROP_COPY_INVERTED: *v = ~colour; return true;
	}
	return false;
}

static void fast_fill(struct tb_exec *e, const tb_rect *r, uint32_t colour)
{
	const struct tb_pl *pl = &e->pl;
	bool per_pixel = pl->clip_dst || pl->ztest;
	uint32_t v;
	if (r->w > 0 && fill_store_value(pl, colour, &v)) {
		/* rows of stores: a small rectangle's rows cost no more than
		 * fb's (pl_row's checks per row were most of a 10x10 fill) */
		uint32_t *row = pl->dst + (size_t)r->y * TB_QUAD_W +
				(size_t)r->x;
		if (r->w == TB_QUAD_W) /* whole rows: one run */
			pl_fill_words(row, (size_t)r->w * (size_t)r->h, v);
		else
			for (int y = 0, w = r->w, h = r->h; y < h;
			     y++, row += TB_QUAD_W)
				pl_fill_words(row, (size_t)w, v);
		pce_account_rows(e, r->x, r->y, r->w, r->h, true);
		pce_account_rect_written(e, r->x, r->y, r->w, r->h);
		return;
	}
	for (int y = r->y; y < r->y + r->h; y++) {
		unsigned cnt[TB_IPE_COLS] = { 0 };
		pl_row(pl, r->x, y, r->w, NULL, colour, NULL, NULL,
		       per_pixel ? cnt : NULL);
		if (per_pixel)
			pce_account_written(e, y, cnt);
	}
	pce_account_rows(e, r->x, r->y, r->w, r->h, true);
	if (!per_pixel && pl->any_write)
		pce_account_rect_written(e, r->x, r->y, r->w, r->h);
}

/* How a line pixel reaches memory, fixed for the packet: a plain store
 * (GXcopy, full plane mask, data plane only), pl_put (no per-pixel test),
 * nothing (no plane written), or the full pl_pixel. */
enum line_mode { LINE_STORE, LINE_PUT, LINE_NONE, LINE_TEST };

/* The staircase of scan_stair_step with the pixel logic inlined. The
 * IPE of each pixel is tracked as x mod 5 and y mod 4 stepped along with
 * x and y (no division per pixel) and counted in a local array that is
 * charged once per packet. Always inlined with a constant mode so that
 * each mode gets its own loop. */
static inline __attribute__((always_inline)) void
line_walk(const struct tb_pl *pl, enum line_mode mode, uint32_t fg,
	  uint32_t flags, int x, int y, uint32_t count, int64_t a, int64_t b,
	  int64_t f, unsigned scanned[TB_NUM_IPES],
	  unsigned written[TB_NUM_IPES])
{
	int sx = (flags & TB_LINE_XNEG) ? -1 : 1;
	int sy = (flags & TB_LINE_YNEG) ? -1 : 1;
	int col = x % TB_IPE_COLS, row = y & 3;
	ptrdiff_t i = (ptrdiff_t)y * TB_QUAD_W + x;
	ptrdiff_t di_x = sx, di_y = (ptrdiff_t)sy * TB_QUAD_W;
	/* the minor axis steps when f > 0, or f >= 0 with STEP_ON_ZERO */
	int64_t thr = (flags & TB_LINE_STEP_ON_ZERO) ? -1 : 0;
	bool ymajor = (flags & TB_LINE_YMAJOR) != 0;
	for (uint32_t k = count; k > 0; k--) {
		int ipe = row * TB_IPE_COLS + col;
		scanned[ipe]++;
		switch (mode) {
		case LINE_STORE:
			pl->dst[i] = fg;
			break;
		case LINE_PUT:
			pl_put(pl, (size_t)i, fg);
			break;
		case LINE_NONE:
			break;
		case LINE_TEST:
			if (pl_pixel(pl, x, y, fg, 0, 0))
				written[ipe]++;
			break;
		}
		bool step_x, step_y;
		if (!ymajor) {
			f += a;
			step_x = true;
			step_y = f > thr;
			if (step_y)
				f += b;
		} else {
			f += b;
			step_y = true;
			step_x = f > thr;
			if (step_x)
				f += a;
		}
		if (step_x) {
			x += sx;
			i += di_x;
			col += sx;
			if (col == TB_IPE_COLS)
				col = 0;
			else if (col < 0)
				col = TB_IPE_COLS - 1;
		}
		if (step_y) {
			y += sy;
			i += di_y;
			row = (row + sy) & 3;
		}
	}
}

/* n pixels of column x from row ya down, stored (or through pl_put) and
 * counted per IPE in closed form: a y-major run of line_runs, or a
 * vertical list line. */
static inline __attribute__((always_inline)) void
line_column(const struct tb_pl *pl, bool store, uint32_t fg, int x, int ya,
	    int n, unsigned scanned[TB_NUM_IPES])
{
	size_t i = (size_t)ya * TB_QUAD_W + (size_t)x;
	for (int t = 0; t < n; t++, i += TB_QUAD_W) {
		if (store)
			pl->dst[i] = fg;
		else
			pl_put(pl, i, fg);
	}
	unsigned cy[TB_IPE_ROWS];
	scan_counts_rows(ya, n, cy);
	int col = x % TB_IPE_COLS;
	for (int k = 0; k < TB_IPE_ROWS; k++)
		scanned[k * TB_IPE_COLS + col] += cy[k];
}

/* The staircase in closed form (scan_stair_closed): the pixels with the
 * same number of minor steps form a run along the major axis, so a line
 * is drawn run by run with no decision per pixel. Run j + 1 starts at the
 * first k with C + k major - thr > j minor, i.e. at
 * floor((j minor + thr - C) / major) + 1, stepped by quotient and
 * remainder (one divide per packet). The pixels per IPE are counted per
 * run: x-major runs by run_count, y-major ones (a column) by their rows. */
static inline __attribute__((always_inline)) void
line_runs(struct tb_exec *e, const struct stair_form *sf, bool store,
	  uint32_t fg, unsigned scanned[TB_NUM_IPES])
{
	const struct tb_instr *in = e->in;
	const struct tb_pl *pl = &e->pl;
	bool ym = (in->flags & TB_LINE_YMAJOR) != 0;
	int sx = (in->flags & TB_LINE_XNEG) ? -1 : 1;
	int sy = (in->flags & TB_LINE_YNEG) ? -1 : 1;
	int64_t count = in->u.line.count;
	int64_t mlast = scan_stair_minor_steps(sf, count - 1);
	int x0 = in->u.line.x, y0 = in->u.line.y;
	/* mlast > 0 implies major > 0 */
	int64_t q = 0, r = 0, dq = 0, dr = 0;
	if (mlast > 0) {
		q = (sf->thr - sf->c) / sf->major;
		r = (sf->thr - sf->c) % sf->major;
		dq = sf->minor / sf->major;
		dr = sf->minor % sf->major;
	}
	struct run_counts rc;
	memset(&rc, 0, sizeof(rc));
	int64_t k0 = 0;
	for (int64_t j = 0; j <= mlast; j++) {
		int64_t k1 = j == mlast ? count : q + 1;
		int n = (int)(k1 - k0);
		if (!ym) {
			int y = y0 + sy * (int)j;
			int xa = sx > 0 ? x0 + (int)k0 : x0 - (int)k1 + 1;
			size_t i = (size_t)y * TB_QUAD_W + (size_t)xa;
			for (int t = 0; t < n; t++) {
				if (store)
					pl->dst[i + (size_t)t] = fg;
				else
					pl_put(pl, i + (size_t)t, fg);
			}
			run_count(&rc, y, xa, n);
		} else {
			int ya = sy > 0 ? y0 + (int)k0 : y0 - (int)k1 + 1;
			line_column(pl, store, fg, x0 + sx * (int)j, ya, n,
				    scanned);
		}
		k0 = k1;
		q += dq;
		r += dr;
		if (r >= sf->major) {
			q++;
			r -= sf->major;
		}
	}
	run_counts_add(&rc, scanned);
}

/* A styled line (line_style.c): the staircase walked with the style
 * sequence's index stepped along; scanned, drawn and written counted. */
static void line_walk_styled(struct tb_exec *e, enum line_mode mode,
			     struct pce_acc *acc)
{
	const struct tb_instr *in = e->in;
	const struct tb_pl *pl = &e->pl;
	uint32_t fg = e->b->reg[TB_REG_FG], bg = e->b->reg[TB_REG_BG];
	const uint32_t *pat = line_style_base(e->b, in->flags);
	uint32_t rep = TB_LINE_STYLE_REPEAT(in->flags);
	uint32_t i = TB_LINE_STYLE_PHASE(in->flags);
	bool dbl = (in->flags & TB_LINE_STYLE_DOUBLE) != 0;
	struct scan_stair st;
	scan_stair_init(&st, in);
	for (uint32_t k = in->u.line.count; k > 0; k--) {
		int ipe = (st.y & 3) * TB_IPE_COLS + st.x % TB_IPE_COLS;
		uint32_t p = pat[(i >> 5) * TB_QUAD_W + (i & 31)];
		if (++i == rep)
			i = 0;
		acc->scanned[ipe]++;
		if (p || dbl) {
			uint32_t c = p ? fg : bg;
			size_t at = (size_t)st.y * TB_QUAD_W + (size_t)st.x;
			acc->drawn[ipe]++;
			switch (mode) {
			case LINE_STORE:
				pl->dst[at] = c;
				acc->written[ipe]++;
				break;
			case LINE_PUT:
				pl_put(pl, at, c);
				acc->written[ipe]++;
				break;
			case LINE_NONE:
				break;
			case LINE_TEST:
				if (pl_pixel(pl, st.x, st.y, c, 0, 0))
					acc->written[ipe]++;
				break;
			}
		}
		scan_stair_step(&st);
	}
}

/* When a line goes run by run (line_runs) rather than pixel by pixel */
#define LINE_RUNS_MIN_PIXELS 24
#define LINE_RUNS_MIN_RUN 4

/* One line of the packet (e->in is that line). */
static void fast_line_one(struct tb_exec *e, enum line_mode mode,
			  uint32_t fg, struct pce_acc *acc)
{
	uint32_t count = e->in->u.line.count;
	if (count == 0)
		return;
	/* runs pay a divide per line and a run's bookkeeping per run: worth
	 * it for long lines of long runs (minor / major pixels a run) only;
	 * short or steep ones are walked */
	struct stair_form sf;
	if ((mode == LINE_STORE || mode == LINE_PUT) &&
	    count >= LINE_RUNS_MIN_PIXELS && scan_stair_closed(e->in, &sf) &&
	    sf.minor >= LINE_RUNS_MIN_RUN * sf.major) {
		if (mode == LINE_STORE)
			line_runs(e, &sf, true, fg, acc->scanned);
		else
			line_runs(e, &sf, false, fg, acc->scanned);
		return;
	}
	const struct tb_instr *in = e->in;
#define WALK(m) line_walk(&e->pl, m, fg, in->flags, in->u.line.x, \
			  in->u.line.y, count, in->u.line.a, in->u.line.b, \
			  in->u.line.c, acc->scanned, acc->written)
	switch (mode) {
	case LINE_STORE:
		WALK(LINE_STORE);
		break;
	case LINE_PUT:
		WALK(LINE_PUT);
		break;
	case LINE_NONE:
		WALK(LINE_NONE);
		break;
	case LINE_TEST:
		WALK(LINE_TEST);
		break;
	}
#undef WALK
}

/* A list line along an axis (the minor increment 0 and C at or below
 * the threshold, so the minor axis never steps): a row stored as a span
 * is, or a column, its pixels counted per IPE in closed form. False for
 * any other line. */
static inline __attribute__((always_inline)) bool
line_axis(const struct tb_pl *pl, bool store, uint32_t fg, uint32_t flags,
	  int x, int y, uint32_t count, int32_t a, int32_t b, int32_t c,
	  unsigned scanned[TB_NUM_IPES])
{
	int32_t thr = (flags & TB_LINE_STEP_ON_ZERO) ? -1 : 0;
	bool ym = (flags & TB_LINE_YMAJOR) != 0;
	if (c > thr || (ym ? b : a) != 0 || count == 0)
		return count == 0;
	int n = (int)count;
	if (!ym) {
		int x0 = (flags & TB_LINE_XNEG) ? x - n + 1 : x;
		size_t i = (size_t)y * TB_QUAD_W + (size_t)x0;
		if (store)
			pl_fill_words(pl->dst + i, (size_t)n, fg);
		else
			for (int t = 0; t < n; t++)
				pl_put(pl, i + (size_t)t, fg);
		unsigned cx[TB_IPE_COLS];
		scan_counts_cols(x0, n, cx);
		unsigned *row = scanned + (y & 3) * TB_IPE_COLS;
		for (int k = 0; k < TB_IPE_COLS; k++)
			row[k] += cx[k];
		return true;
	}
	line_column(pl, store, fg, x, (flags & TB_LINE_YNEG) ? y - n + 1 : y, n,
		    scanned);
	return true;
}

/* The lines of a TB_LINE_LIST, walked from the list's words: an
 * unstyled line short enough to be walked needs no instruction of its
 * own (building one per line, and the calls, were a third of the board's
 * time under x11perf -seg10). Always inlined with a constant mode. */
static inline __attribute__((always_inline)) void
line_list(struct tb_exec *e, enum line_mode mode, uint32_t fg,
	  struct pce_acc *acc, struct pce_acc *sty)
{
	const struct tb_instr *packet = e->in;
	const uint32_t *w = packet->u.line.list;
	bool runs = mode == LINE_STORE || mode == LINE_PUT;
	for (uint32_t k = 0; k < packet->u.line.n; k++, w += 7) {
		uint32_t flags = w[0], count = w[3];
		if (runs && !(flags & TB_LINE_STYLE) &&
		    line_axis(&e->pl, mode == LINE_STORE, fg, flags,
			      (int32_t)w[1], (int32_t)w[2], count,
			      (int32_t)w[4], (int32_t)w[5], (int32_t)w[6],
			      acc->scanned))
			continue;
		if (!(flags & TB_LINE_STYLE) &&
		    (!runs || count < LINE_RUNS_MIN_PIXELS)) {
			line_walk(&e->pl, mode, fg, flags, (int32_t)w[1],
				  (int32_t)w[2], count, (int32_t)w[4],
				  (int32_t)w[5], (int32_t)w[6], acc->scanned,
				  acc->written);
			continue;
		}
		struct tb_instr one;
		line_list_item(packet, k, &one);
		e->in = &one;
		if (flags & TB_LINE_STYLE) {
			if (count != 0)
				line_walk_styled(e, mode, sty);
		} else {
			fast_line_one(e, mode, fg, acc);
		}
		e->in = packet;
	}
}

/* LINE, and each line of a TB_LINE_LIST, with the pixel logic's mode
 * chosen once; the per-IPE counts charged once per packet. */
static void fast_line(struct tb_exec *e)
{
	const struct tb_pl *pl = &e->pl;
	uint32_t fg = e->b->reg[TB_REG_FG];
	struct pce_acc acc;
	memset(&acc, 0, sizeof(acc));
	enum line_mode mode;
	if (!pl_simple(pl))
		mode = LINE_TEST;
	else if (!pl->any_write)
		mode = LINE_NONE;
	else if (pl->we_data && !pl->we_tag && !pl->we_z &&
		 pl->rop == TB_ROP_COPY && pl->pm == 0xffffffffu)
		mode = LINE_STORE;
	else
		mode = LINE_PUT;
	const struct tb_instr *packet = e->in;
	struct pce_acc sty; /* the styled lines' own counts */
	if (packet->u.line.style_slots)
		memset(&sty, 0, sizeof(sty));
	if (!(packet->flags & TB_LINE_LIST)) {
		fast_line_one(e, mode, fg, &acc);
	} else {
		switch (mode) {
		case LINE_STORE:
			line_list(e, LINE_STORE, fg, &acc, &sty);
			break;
		case LINE_PUT:
			line_list(e, LINE_PUT, fg, &acc, &sty);
			break;
		case LINE_NONE:
			line_list(e, LINE_NONE, fg, &acc, &sty);
			break;
		case LINE_TEST:
			line_list(e, LINE_TEST, fg, &acc, &sty);
			break;
		}
	}
	/* every unstyled pixel is drawn; without a per-pixel test every one
	 * is written when any plane is */
	bool all_written = mode == LINE_STORE || mode == LINE_PUT;
	for (int k = 0; k < TB_NUM_IPES; k++) {
		acc.drawn[k] = acc.scanned[k];
		if (all_written)
			acc.written[k] = acc.scanned[k];
	}
	if (packet->u.line.style_slots)
		for (int k = 0; k < TB_NUM_IPES; k++) {
			acc.scanned[k] += sty.scanned[k];
			acc.drawn[k] += sty.drawn[k];
			acc.written[k] += sty.written[k];
		}
	pce_acc_flush(e, &acc);
}

/* SPANS: each span one row; the pixels of narrow spans go straight
 * through the pixel logic, wider ones as a run (pl_row). Every pixel of a
 * span is scanned and drawn; charged once per packet. */
static void fast_spans(struct tb_exec *e)
{
	const struct tb_pl *pl = &e->pl;
	uint32_t fg = e->b->reg[TB_REG_FG];
	bool simple = pl_simple(pl), put = simple && pl->any_write;
	uint32_t v;
	bool store = fill_store_value(pl, fg, &v);
	/* narrow: pixels of the spans drawn pixel by pixel (all written
	 * when put); the wide spans' counts go to acc directly */
	unsigned narrow[TB_NUM_IPES] = { 0 };
	struct pce_acc acc;
	memset(&acc, 0, sizeof(acc));
	const uint32_t *sp = e->in->u.spans.xyw;
	for (uint32_t k = 0; k < e->in->u.spans.n; k++, sp += 3) {
		int x = (int)sp[0], y = (int)sp[1], w = (int)sp[2];
		if (w <= 0)
			continue;
		int j = (y & 3) * TB_IPE_COLS;
		if (simple && w <= 4) {
			size_t i = (size_t)y * TB_QUAD_W + (size_t)x;
			int col = x % TB_IPE_COLS;
			for (int c = 0; c < w; c++) {
				if (store)
					pl->dst[i + (size_t)c] = v;
				else if (put)
					pl_put(pl, i + (size_t)c, fg);
				narrow[j + col]++;
				if (++col == TB_IPE_COLS)
					col = 0;
			}
			continue;
		}
		unsigned cx[TB_IPE_COLS], cnt[TB_IPE_COLS] = { 0 };
		scan_counts_cols(x, w, cx);
		if (store) { /* every pixel written */
			pl_fill_words(pl->dst + (size_t)y * TB_QUAD_W +
					      (size_t)x, (size_t)w, v);
			for (int i = 0; i < TB_IPE_COLS; i++) {
				acc.scanned[j + i] += cx[i];
				acc.written[j + i] += cx[i];
			}
			continue;
		}
		pl_row(pl, x, y, w, NULL, fg, NULL, NULL, cnt);
		for (int i = 0; i < TB_IPE_COLS; i++) {
			acc.scanned[j + i] += cx[i];
			acc.written[j + i] += cnt[i];
		}
	}
	for (int i = 0; i < TB_NUM_IPES; i++) {
		acc.scanned[i] += narrow[i];
		acc.drawn[i] = acc.scanned[i];
		if (put)
			acc.written[i] += narrow[i];
	}
	pce_acc_flush(e, &acc);
}

static inline bool bit_at(const uint8_t *bits, uint32_t b, bool msb)
{
	unsigned byte = bits[b >> 3], k = b & 7;
	return ((msb ? byte >> (7 - k) : byte >> k) & 1) != 0;
}

/* BITMAP: every pixel of the rectangle is scanned; opaque ones are all
 * drawn (FG or BG), transparent ones only where the bit is 1. */
static void fast_bitmap(struct tb_exec *e)
{
	const struct tb_instr *in = e->in;
	const tb_rect *r = &in->u.bitmap.rect;
	const struct tb_pl *pl = &e->pl;
	bool opaque = (in->flags & TB_BITMAP_OPAQUE) != 0;
	bool msb = (in->flags & TB_BITMAP_MSB_FIRST) != 0;
	bool simple = pl_simple(pl);
	uint32_t fg = e->b->reg[TB_REG_FG], bg = e->b->reg[TB_REG_BG];
	uint32_t bitx = in->u.bitmap.bitx;
	uint32_t src[TB_QUAD_W];
	struct pce_acc acc;
	if (r->w <= 0 || r->h <= 0)
		return;
	pce_account_rows(e, r->x, r->y, r->w, r->h, false);
	memset(&acc, 0, sizeof(acc));
	for (int row = 0; row < r->h; row++) {
		const uint8_t *bits = e->data + in->u.bitmap.offset +
				      (size_t)row * in->u.bitmap.stride;
		int y = r->y + row;
		int j = (y & 3) * TB_IPE_COLS;
		unsigned cnt[TB_IPE_COLS] = { 0 };
		if (opaque) {
			unsigned cx[TB_IPE_COLS];
			for (int c = 0; c < r->w; c++)
				src[c] = bit_at(bits, bitx + (uint32_t)c, msb)
					 ? fg : bg;
			pl_row(pl, r->x, y, r->w, src, 0, NULL, NULL, cnt);
			scan_counts_cols(r->x, r->w, cx);
			for (int i = 0; i < TB_IPE_COLS; i++) {
				acc.drawn[j + i] += cx[i];
				acc.written[j + i] += cnt[i];
			}
			continue;
		}
		/* 1 bits draw FG; 0 bits leave memory alone. LSB-first bits
		 * are taken 56 at a time and visited by their set bits. */
		size_t base = (size_t)y * TB_QUAD_W + (size_t)r->x;
		unsigned drawn[TB_IPE_COLS] = { 0 };
		for (int c0 = 0; c0 < r->w; c0 += 56) {
			int n = r->w - c0 < 56 ? r->w - c0 : 56;
			uint64_t word = 0;
			if (msb) {
				for (int k = 0; k < n; k++)
					word |= (uint64_t)bit_at(bits, bitx +
						(uint32_t)(c0 + k), true) << k;
			} else {
				uint32_t b = bitx + (uint32_t)c0;
				const uint8_t *p = bits + (b >> 3);
				unsigned sh = b & 7, nb = (sh + (unsigned)n + 7) / 8;
				for (unsigned k = 0; k < nb; k++)
					word |= (uint64_t)p[k] << (8 * k);
				word >>= sh;
				if (n < 64)
					word &= ((uint64_t)1 << n) - 1;
			}
			while (word) {
				int c = c0 + __builtin_ctzll(word);
				int col = (r->x + c) % TB_IPE_COLS;
				word &= word - 1;
				drawn[col]++;
				if (!simple) {
					if (pl_pixel(pl, r->x + c, y, fg, 0, 0))
						cnt[col]++;
				} else if (pl->any_write) {
					pl_put(pl, base + (size_t)c, fg);
					cnt[col]++;
				}
			}
		}
		for (int i = 0; i < TB_IPE_COLS; i++) {
			acc.drawn[j + i] += drawn[i];
			acc.written[j + i] += cnt[i];
		}
	}
	pce_acc_flush(e, &acc);
}

static void fast_copy(struct tb_exec *e)
{
	const struct tb_instr *in = e->in;
	const tb_rect *d = &in->u.copy.dst;
	const struct tb_pl *pl = &e->pl;
	bool same = e->b->reg[TB_REG_SRC_QUAD] == e->b->reg[TB_REG_DST_QUAD];
	int xdir, ydir;
	scan_copy_dirs(in, same, &xdir, &ydir);
	(void)xdir; /* a row is buffered when it overlaps itself */
	uint32_t row[TB_QUAD_W];
	uint8_t tags[TB_QUAD_W];
	bool per_pixel = pl->clip_dst || pl->clip_src;
	/* the clip mask's loop chosen once, not by pl_row per row */
	pl_span_fn span = per_pixel ? pl_span_choose(pl, true, false) : NULL;
	/* A row copied onto itself is buffered first, unless the store is
	 * memmove's (GXcopy, all planes: pl_row's plain store), which
	 * handles the overlap; only the per-pixel loop of pl_row reads the
	 * source tags. fb's copy is one memmove a row: two more copies of
	 * each row were half of a 100x100 copy's time. */
	bool plain = pl_simple(pl) && pl->rop == TB_ROP_COPY &&
		     pl->pm == 0xffffffffu;
	int shift = in->u.copy.sx - d->x;
	bool buffer = same && in->u.copy.sy == d->y && !plain &&
		      (shift < 0 ? -shift : shift) < d->w;
	bool buffer_tags = buffer && per_pixel && !span;
	for (int k = 0; k < d->h; k++) {
		int r = ydir > 0 ? k : d->h - 1 - k;
		size_t so = (size_t)(in->u.copy.sy + r) * TB_QUAD_W +
			    (size_t)in->u.copy.sx;
		const uint32_t *s = pl->src + so;
		const uint8_t *st = pl->stag + so;
		if (buffer) {
			memcpy(row, s, (size_t)d->w * 4);
			s = row;
		}
		if (buffer_tags) {
			memcpy(tags, st, (size_t)d->w);
			st = tags;
		}
		unsigned cnt[TB_IPE_COLS] = { 0 };
		if (span)
			span(pl, (size_t)(d->y + r) * TB_QUAD_W + (size_t)d->x,
			     d->x % TB_IPE_COLS, d->w, s, 0, NULL, cnt);
		else
			pl_row(pl, d->x, d->y + r, d->w, s, 0, st, NULL,
			       per_pixel ? cnt : NULL);
		if (per_pixel)
			pce_account_written(e, d->y + r, cnt);
	}
	pce_account_rows(e, d->x, d->y, d->w, d->h, true);
	if (!per_pixel && pl->any_write)
		pce_account_rect_written(e, d->x, d->y, d->w, d->h);
}

static void fast_points_write(struct tb_exec *e)
{
	for (int k = 0; k < e->in->u.dma.rect.w; k++) {
		int x, y;
		uint32_t z, rgba;
		dma_point(e, (uint32_t)k, &x, &y, &z, &rgba);
		bool w = pl_pixel(&e->pl, x, y, rgba, 0, z);
		pce_account_pixel(e, x, y, true, w);
	}
}

static void fast_dma_write(struct tb_exec *e)
{
	const tb_rect *r = &e->in->u.dma.rect;
	if (e->in->u.dma.format == TB_DMA_3D_PHYSICAL) {
		fast_points_write(e);
		return;
	}
	bool virt = e->in->u.dma.format == TB_DMA_3D_VIRTUAL;
	uint32_t rgba[TB_QUAD_W], z[TB_QUAD_W];
	const struct tb_pl *pl = &e->pl;
	bool per_pixel = pl->clip_dst || pl->ztest;
	for (int row = 0; row < r->h; row++) {
		const uint32_t *s = dma_row_words(e, row);
		if (!s) {
			dma_fetch_row(e, row, rgba, z);
			s = rgba;
		}
		unsigned cnt[TB_IPE_COLS] = { 0 };
		pl_row(pl, r->x, r->y + row, r->w, s, 0, NULL,
		       virt ? z : NULL, per_pixel ? cnt : NULL);
		if (per_pixel)
			pce_account_written(e, r->y + row, cnt);
	}
	pce_account_rows(e, r->x, r->y, r->w, r->h, true);
	if (!per_pixel && pl->any_write)
		pce_account_rect_written(e, r->x, r->y, r->w, r->h);
}

static void fast_dma_read(struct tb_exec *e)
{
	const tb_rect *r = &e->in->u.dma.rect;
	const struct tb_pl *pl = &e->pl;
	if (e->in->u.dma.format == TB_DMA_3D_PHYSICAL) {
		for (int k = 0; k < r->w; k++) {
			int x, y;
			uint32_t z, rgba;
			dma_point(e, (uint32_t)k, &x, &y, &z, &rgba);
			size_t i = (size_t)y * TB_QUAD_W + (size_t)x;
			dma_store_point(e, (uint32_t)k, pl->z[i], pl->src[i]);
			pce_account_pixel(e, x, y, true, true);
		}
		return;
	}
	for (int row = 0; row < r->h; row++) {
		size_t i = (size_t)(r->y + row) * TB_QUAD_W + (size_t)r->x;
		dma_store_row(e, row, pl->src + i, pl->z ? pl->z + i : NULL);
	}
	pce_account_rows(e, r->x, r->y, r->w, r->h, true);
	pce_account_rect_written(e, r->x, r->y, r->w, r->h);
}

/* TABLE_LOAD: the footprint's rows stored directly (a transfer, no pixel
 * logic), or x^2 + y^2 row by row. */
static void fast_table_load(struct tb_exec *e)
{
	const tb_rect *fp = &e->in->u.table.fp;
	bool gen = e->in->u.table.kind == TB_TABLE_XY2;
	for (int r = 0; r < fp->h; r++) {
		int y = fp->y + r;
		uint32_t *d = e->pl.dst + (size_t)y * TB_QUAD_W + (size_t)fp->x;
		uint32_t yy = (uint32_t)y * (uint32_t)y;
		uint32_t i0 = (uint32_t)r * (uint32_t)fp->w;
		for (int c = 0; c < fp->w; c++) {
			uint32_t x = (uint32_t)(fp->x + c);
			d[c] = gen ? x * x + yy
				   : tables_load_entry(e, i0 + (uint32_t)c);
		}
	}
	pce_account_rows(e, fp->x, fp->y, fp->w, fp->h, true);
	pce_account_rect_written(e, fp->x, fp->y, fp->w, fp->h);
}

/* PATTERN: each row's pattern words by pattern_row; tiled and opaque
 * stippled rows are drawn whole through pl_row, a transparent stipple's
 * non-zero words pixel by pixel (as BITMAP's 1 bits), counted per IPE
 * and charged once per packet. */
static void fast_pattern(struct tb_exec *e)
{
	const tb_rect *r = &e->in->u.pattern.rect;
	const struct tb_pl *pl = &e->pl;
	uint32_t flags = e->in->flags;
	uint32_t fg = e->b->reg[TB_REG_FG], bg = e->b->reg[TB_REG_BG];
	bool simple = pl_simple(pl);
	bool store = simple && pl->we_data && !pl->we_tag && !pl->we_z &&
		     pl->rop == TB_ROP_COPY && pl->pm == 0xffffffffu;
	uint32_t colour[TB_QUAD_W];
	struct pce_acc acc;
	/* the attribute scan's indices: reduced once, stepped a row */
	uint32_t ry = e->in->u.pattern.ry;
	uint32_t px0 = ((uint32_t)r->x + e->in->u.pattern.ox) %
		       e->in->u.pattern.rx;
	uint32_t py = ((uint32_t)r->y + e->in->u.pattern.oy) % ry;
	pce_account_rows(e, r->x, r->y, r->w, r->h,
			 flags != TB_PATTERN_STIPPLED);
	if (store && flags != TB_PATTERN_STIPPLED) {
		/* a plain store: one period of the row, then the row copied
		 * from itself in doubling pieces (every pixel written) */
		int per = (int)e->in->u.pattern.rx;
		per = per < r->w ? per : r->w;
		for (int y = r->y; y < r->y + r->h; y++) {
			uint32_t *d = pl->dst + (size_t)y * TB_QUAD_W +
				      (size_t)r->x;
			pattern_row(e, px0, py, per, d);
			if (++py == ry)
				py = 0;
			if (flags == TB_PATTERN_OPAQUE_STIPPLED)
				for (int k = 0; k < per; k++)
					d[k] = d[k] ? fg : bg;
			for (int n = per; n < r->w;) {
				int c = n < r->w - n ? n : r->w - n;
				memcpy(d + n, d, (size_t)c * 4);
				n += c;
			}
		}
		pce_account_rect_written(e, r->x, r->y, r->w, r->h);
		return;
	}
	memset(&acc, 0, sizeof(acc));
	for (int y = r->y; y < r->y + r->h; y++) {
		unsigned cnt[TB_IPE_COLS] = { 0 }, drawn[TB_IPE_COLS] = { 0 };
		int j = (y & 3) * TB_IPE_COLS;
		pattern_row(e, px0, py, r->w, colour);
		if (++py == ry)
			py = 0;
		if (flags == TB_PATTERN_OPAQUE_STIPPLED)
			for (int k = 0; k < r->w; k++)
				colour[k] = colour[k] ? fg : bg;
		if (flags != TB_PATTERN_STIPPLED) {
			pl_row(pl, r->x, y, r->w, colour, 0, NULL, NULL, cnt);
			for (int i = 0; i < TB_IPE_COLS; i++)
				acc.written[j + i] += cnt[i];
			continue;
		}
		size_t base = (size_t)y * TB_QUAD_W + (size_t)r->x;
		int col = r->x % TB_IPE_COLS;
		if (store) {
			uint32_t *d = pl->dst + base;
			for (int k = 0; k < r->w; k++) {
				if (colour[k]) {
					d[k] = fg;
					drawn[col]++;
				}
				if (++col == TB_IPE_COLS)
					col = 0;
			}
			for (int i = 0; i < TB_IPE_COLS; i++) {
				acc.drawn[j + i] += drawn[i];
				acc.written[j + i] += drawn[i];
			}
			continue;
		}
		for (int k = 0; k < r->w; k++) {
			if (colour[k]) {
				drawn[col]++;
				if (!simple) {
					if (pl_pixel(pl, r->x + k, y, fg, 0, 0))
						cnt[col]++;
				} else if (pl->any_write) {
					pl_put(pl, base + (size_t)k, fg);
					cnt[col]++;
				}
			}
			if (++col == TB_IPE_COLS)
				col = 0;
		}
		for (int i = 0; i < TB_IPE_COLS; i++) {
			acc.drawn[j + i] += drawn[i];
			acc.written[j + i] += cnt[i];
		}
	}
	pce_acc_flush(e, &acc);
}

/* COMPUTE: the kernel over the rectangle a scan line at a time. */
static void fast_compute(struct tb_exec *e)
{
	const tb_rect *r = &e->in->u.compute.rect;
	struct pce_acc acc;
	memset(&acc, 0, sizeof(acc));
	pce_account_rows(e, r->x, r->y, r->w, r->h, true);
	for (int y = r->y; y < r->y + r->h; y++) {
		int j = (y & 3) * TB_IPE_COLS, col = r->x % TB_IPE_COLS;
		for (int x = r->x; x < r->x + r->w; x++) {
			if (compute_pixel(e, x, y))
				acc.written[j + col]++;
			if (++col == TB_IPE_COLS)
				col = 0;
		}
	}
	pce_acc_flush(e, &acc);
}

const struct tb_render_impl tb_render_fast = {
	.name = "fast",
	.fill = fast_fill,
	.spans = fast_spans,
	.line = fast_line,
	.polygon = fast_polygon,
	.bitmap = fast_bitmap,
	.copy = fast_copy,
	.dma_write = fast_dma_write,
	.dma_read = fast_dma_read,
	.table_load = fast_table_load,
	.pattern = fast_pattern,
	.polyline = fast_polyline,
	.sphere = fast_sphere,
	.compute = fast_compute,
};

/*
 * The board's eight 32 x 32 pattern arrays (§4.4 "primitive patterning:
 * line style, tiles, and stipples are table oriented operations") as a
 * cache of the GCs' tiles, stipples and dash patterns. A pattern is known
 * by its contents (the words the array would hold), not by the pixmap:
 * fb draws into pixmaps without telling anyone, so each use compares the
 * pixmap's current pixels with the array's copy here. A hit costs the
 * board nothing; a miss loads the least recently used array by
 * TABLE_LOAD. The arrays live in a table quadrant of the server's own,
 * allocated at the first use (array k at (32 k, 0)).
 * The board counts loads, evictions and hits (tb_stats). Another
 * submitter (TITAN-3D) may load its own tables between our buffers, so
 * xo_invalidate_regs forgets the arrays too.
 */
#include "xo_priv.h"

#include <stdlib.h>
#include <string.h>

#define PAT_WORDS (TB_PATTERN_SIZE * TB_PATTERN_SIZE)

typedef struct xo_pat_slot {
	Bool valid;
	int kind, w, h; /* enum xo_pat_kind; a line style is w x 1 */
	uint64_t last_use;
	uint64_t gen; /* the load that filled it */
	/* a tile's w * h pixels row by row, a stipple's h rows of bits, a
	 * line style's w words */
	uint32_t key[PAT_WORDS];
} xo_pat_slot;

struct xo_patterns {
	int quad; /* the table quadrant; -1 before the first use */
	Bool failed; /* no quadrant could be had: patterns stay on the host */
	uint64_t clock, loads;
	xo_pat_slot slot[TB_PATTERN_SLOTS];
	/* where the data buffer holds the last large tile appended, for
	 * which pixmap and in which GC op (xo_pattern_op) */
	uint32_t big_off;
	size_t big_len;
	PixmapPtr big_pix;
	uint64_t big_op, op;
	/* the pixmap last looked up as a tile or stipple, in which op, and
	 * the array (and its load) that held it: within one op its pixels
	 * cannot change, so the rectangles of a request compare it once */
	struct {
		PixmapPtr pix;
		int kind, slot;
		uint64_t op, gen;
	} pix_memo;
	/* the last dash list looked up, so that the segments of a request
	 * do not rebuild its sequence each */
	struct {
		int ndash, slot, period;
		uint64_t gen;
		unsigned char dash[64];
	} dash_memo;
};

static struct xo_patterns *state(xo_engine *eng)
{
	struct xo_patterns *p = eng->xo_patterns;

	if (!p) {
		p = calloc(1, sizeof(*p));
		if (!p)
			return NULL;
		p->quad = -1;
		eng->xo_patterns = p;
	}
	return p;
}

/* The state with the arrays' quadrant, or NULL when there is none. */
static struct xo_patterns *patterns(xo_engine *eng)
{
	struct xo_patterns *p = state(eng);
	char err[128];

	if (!p)
		return NULL;
	if (p->quad < 0 && !p->failed) {
		p->quad = tb_quadrant_alloc(eng->board, TB_QUAD_TABLE, -1, err,
					    sizeof(err));
		if (p->quad < 0) {
			p->failed = TRUE;
			ErrorF("Xtitan: no table quadrant for the pattern "
			       "arrays (%s); tiles and stipples stay on the "
			       "host's path\n", err);
		}
	}
	return p->failed ? NULL : p;
}

void xo_pattern_forget(xo_engine *eng)
{
	struct xo_patterns *p = eng->xo_patterns;

	if (p)
		for (int k = 0; k < TB_PATTERN_SLOTS; k++)
			p->slot[k].valid = FALSE;
}

void xo_pattern_fini(xo_engine *eng)
{
	struct xo_patterns *p = eng->xo_patterns;

	if (!p)
		return;
	xo_flush(eng); /* the buffer may still name the quadrant */
	if (p->quad >= 0)
		tb_quadrant_free(eng->board, p->quad);
	free(p);
	eng->xo_patterns = NULL;
}

/* The array holding key (n words), loaded now when none does. */
static int lookup(xo_engine *eng, int kind, int w, int h,
		  const uint32_t *key, int n)
{
	struct xo_patterns *p = patterns(eng);
	int victim = 0;
	uint32_t *table;
	uint32_t off;

	if (!p)
		return -1;
	p->clock++;
	for (int k = 0; k < TB_PATTERN_SLOTS; k++) {
		xo_pat_slot *s = &p->slot[k];

		if (s->valid && s->kind == kind && s->w == w && s->h == h &&
		    memcmp(s->key, key, (size_t)n * 4) == 0) {
			s->last_use = p->clock;
			return k;
		}
		if (!s->valid || (p->slot[victim].valid &&
				  s->last_use < p->slot[victim].last_use))
			victim = k;
	}
	xo_pat_slot *s = &p->slot[victim];
	s->valid = TRUE;
	s->kind = kind;
	s->w = w;
	s->h = h;
	s->last_use = p->clock;
	s->gen = ++p->loads;
	memcpy(s->key, key, (size_t)n * 4);
	/* the array: a tile or stipple at P[r][c] (a stipple's 1 bits as
	 * words 1), a line style's word i at P[i / 32][i % 32]; the rest 0 */
	off = tb_data_alloc(&eng->cb, PAT_WORDS * 4, (void **)&table);
	for (int r = 0; r < h; r++) {
		uint32_t *d = table + (size_t)r * TB_PATTERN_SIZE;

		if (kind == XO_PAT_STIPPLE)
			for (int c = 0; c < w; c++)
				d[c] = key[r] >> c & 1;
		else if (kind == XO_PAT_TILE)
			memcpy(d, key + (size_t)r * w, (size_t)w * 4);
	}
	if (kind == XO_PAT_DASH)
		memcpy(table, key, (size_t)n * 4);
	tb_emit_table_load(&eng->cb, TB_TABLE_PATTERN, (uint32_t)victim,
			   p->quad, TB_PATTERN_SIZE * victim, 0, off);
	eng->xo_pattern_loads++;
	return victim;
}

/* The array of the op's last lookup when it is for pix as kind and the
 * array still holds what was found then; else -1. */
static int memo_slot(xo_engine *eng, PixmapPtr pix, int kind)
{
	struct xo_patterns *p = eng->xo_patterns;

	if (!p || p->pix_memo.pix != pix || p->pix_memo.kind != kind ||
	    p->pix_memo.op != p->op)
		return -1;
	xo_pat_slot *s = &p->slot[p->pix_memo.slot];
	if (!s->valid || s->gen != p->pix_memo.gen)
		return -1;
	s->last_use = ++p->clock;
	return p->pix_memo.slot;
}

static int memo_set(xo_engine *eng, PixmapPtr pix, int kind, int slot)
{
	struct xo_patterns *p = eng->xo_patterns;

	if (p && slot >= 0) {
		p->pix_memo.pix = pix;
		p->pix_memo.kind = kind;
		p->pix_memo.slot = slot;
		p->pix_memo.op = p->op;
		p->pix_memo.gen = p->slot[slot].gen;
	}
	return slot;
}

int xo_pattern_tile(xo_engine *eng, PixmapPtr pix)
{
	int w = pix->drawable.width, h = pix->drawable.height;
	uint32_t key[PAT_WORDS];
	int slot;

	if (w > TB_PATTERN_SIZE || h > TB_PATTERN_SIZE)
		return -1;
	if ((slot = memo_slot(eng, pix, XO_PAT_TILE)) >= 0)
		return slot;
	for (int r = 0; r < h; r++) {
		const uint8_t *row = (const uint8_t *)pix->devPrivate.ptr +
				     (size_t)r * pix->devKind;
		uint32_t *d = key + (size_t)r * w;

		/* a depth-8 tile's bytes widen to words (xo_depth8.c) */
		if (pix->drawable.bitsPerPixel == 8)
			for (int c = 0; c < w; c++)
				d[c] = row[c];
		else
			memcpy(d, row, (size_t)w * 4);
	}
	return memo_set(eng, pix, XO_PAT_TILE,
			lookup(eng, XO_PAT_TILE, w, h, key, w * h));
}

int xo_pattern_stipple(xo_engine *eng, PixmapPtr pix)
{
	int w = pix->drawable.width, h = pix->drawable.height;
	uint32_t key[PAT_WORDS];
	int slot;

	if (w > TB_PATTERN_SIZE || h > TB_PATTERN_SIZE)
		return -1;
	if ((slot = memo_slot(eng, pix, XO_PAT_STIPPLE)) >= 0)
		return slot;
	/* a row's bits, LSB first as fb keeps them (FbBits of a depth-1
	 * pixmap), masked to the width */
	for (int r = 0; r < h; r++) {
		const uint8_t *row = (const uint8_t *)pix->devPrivate.ptr +
				     (size_t)r * pix->devKind;
		uint32_t v = 0;

		for (int b = 0; b < (w + 7) / 8; b++)
			v |= (uint32_t)row[b] << (8 * b);
		key[r] = w == 32 ? v : v & ((1u << w) - 1);
	}
	return memo_set(eng, pix, XO_PAT_STIPPLE,
			lookup(eng, XO_PAT_STIPPLE, w, h, key, h));
}

int xo_pattern_dash(xo_engine *eng, GCPtr gc, int *period)
{
	FbGCPrivPtr fp = fbGetGCPrivate(gc);
	struct xo_patterns *p = eng->xo_patterns;
	uint32_t key[PAT_WORDS];
	/* fbDashInit's sequence from offset 0: an odd list's second round
	 * has the dashes' parities swapped */
	int len = (int)fp->dashLength * (gc->numInDashList & 1 ? 2 : 1);
	int nd = gc->numInDashList, n = 0, slot;
	Bool even = TRUE;

	if (len <= 0 || len > PAT_WORDS)
		return -1;
	if (p && p->dash_memo.ndash == nd &&
	    memcmp(p->dash_memo.dash, gc->dash, (size_t)nd) == 0) {
		xo_pat_slot *s = &p->slot[p->dash_memo.slot];

		if (s->valid && s->gen == p->dash_memo.gen) {
			s->last_use = ++p->clock;
			*period = p->dash_memo.period;
			return p->dash_memo.slot;
		}
	}
	while (n < len)
		for (int i = 0; i < gc->numInDashList && n < len; i++) {
			for (int k = 0; k < gc->dash[i]; k++)
				key[n++] = even;
			even = !even;
		}
	*period = len;
	slot = lookup(eng, XO_PAT_DASH, len, 1, key, len);
	p = eng->xo_patterns;
	if (slot >= 0 && nd <= (int)sizeof(p->dash_memo.dash)) {
		p->dash_memo.ndash = nd;
		memcpy(p->dash_memo.dash, gc->dash, (size_t)nd);
		p->dash_memo.slot = slot;
		p->dash_memo.period = len;
		p->dash_memo.gen = p->slot[slot].gen;
	}
	return slot;
}

/* The tile's rows as the data buffer holds them (tw words each, row by
 * row): the copy appended last when the buffer still holds exactly these
 * pixels there (compared, so a flush or a change of the pixmap since is
 * seen), else a new copy. */
uint32_t xo_pattern_tile_data(xo_engine *eng, PixmapPtr pix)
{
	struct xo_patterns *p = state(eng);
	int tw = pix->drawable.width, th = pix->drawable.height;
	size_t rowb = (size_t)tw * 4, len = rowb * th;
	const uint8_t *src = pix->devPrivate.ptr;
	uint32_t off;

	if (p && p->big_len == len && p->big_off + len <= eng->cb.ndata) {
		const uint8_t *d = eng->cb.data + p->big_off;
		int r = 0;

		/* within one op nothing draws into the tile; the buffer
		 * only grows (a flush empties it: ndata checked above) */
		if (p->big_pix == pix && p->big_op == p->op)
			return p->big_off;
		while (r < th && memcmp(d + r * rowb, src + (size_t)r *
					pix->devKind, rowb) == 0)
			r++;
		if (r == th) {
			p->big_pix = pix;
			p->big_op = p->op;
			return p->big_off;
		}
	}
	off = tb_data_append(&eng->cb, src, rowb);
	for (int r = 1; r < th; r++)
		(void)tb_data_append(&eng->cb, src + (size_t)r * pix->devKind,
				     rowb);
	if (p) {
		p->big_off = off;
		p->big_len = len;
		p->big_pix = pix;
		p->big_op = p->op;
	}
	return off;
}

void xo_pattern_op(xo_engine *eng)
{
	if (eng->xo_patterns)
		eng->xo_patterns->op++;
}

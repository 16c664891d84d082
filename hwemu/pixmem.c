/*
 * Pixel memory (§3.2, Figure 5): quadrants of 1280x1024 36-bit words, kept
 * as a 32-bit data plane and a tag plane. Physical quadrants 0-3 are the
 * draw buffer (2x2, 2560x2048); 4 is display quadrant 0 (scanned out) and,
 * with 1M VRAM, 5-7 are the other display quadrants, which the paper lets
 * the features use (180 vs 288 bits per pixel).
 *
 * Allocation is by logical quadrant. A z quadrant sits horizontally beside
 * its rgba quadrant (slots 2k and 2k+1) for 3D page-mode references. When
 * more logical quadrants are in use than physical ones exist, the least
 * recently used unpinned one is paged to system memory (§6, "context
 * switching overhead") and counted. Approximates: paging is instantaneous
 * and costs no cycles; only its count is reported.
 */
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>

#include "board_priv.h"

static const char *const use_names[TB_QUAD_USE_COUNT] = {
	"rgba", "z", "buildup", "table", "texture", "pixmap"
};

/* Host memory for a plane, aligned to 2 MB and offered to the kernel for
 * transparent huge pages: a primitive touches one 5 KB data row, one z
 * row and one tag row per scan line, each on its own 4 KB page, so with
 * small pages nearly every row of a small triangle was a TLB miss (the
 * larger part of the fast path's time on the Table 1 rows). Zeroed, like
 * calloc. */
#define PLANE_ALIGN ((size_t)2 << 20)

static void *plane_mem(size_t bytes)
{
	void *p = NULL;
	size_t sz = (bytes + PLANE_ALIGN - 1) / PLANE_ALIGN * PLANE_ALIGN;
	if (posix_memalign(&p, PLANE_ALIGN, sz) != 0)
		return NULL;
#ifdef MADV_HUGEPAGE
	madvise(p, sz, MADV_HUGEPAGE); /* advice only: may be refused */
#endif
	memset(p, 0, bytes);
	return p;
}

static bool plane_alloc(struct tb_plane *p)
{
	p->data = plane_mem(TB_QUAD_PIXELS * sizeof(uint32_t));
	p->tags = plane_mem(TB_QUAD_PIXELS);
	if (p->data && p->tags)
		return true;
	free(p->data);
	free(p->tags);
	p->data = NULL;
	p->tags = NULL;
	return false;
}

static void plane_free(struct tb_plane *p)
{
	free(p->data);
	free(p->tags);
	p->data = NULL;
	p->tags = NULL;
}

bool pixmem_init(struct tb_pixmem *pm, enum tb_vram vram, char *err,
		 size_t errlen)
{
	memset(pm, 0, sizeof(*pm));
	pm->nslots = vram == TB_VRAM_1M ? TB_PHYS_MAX : TB_PHYS_DISPLAY0 + 1;
	for (int s = 0; s < TB_PHYS_MAX; s++)
		pm->owner[s] = -1;
	for (int s = 0; s < pm->nslots; s++) {
		if (!plane_alloc(&pm->phys[s])) {
			pixmem_fini(pm);
			tb_errorf(err, errlen, "out of memory for pixel "
				  "memory quadrant %d", s);
			return false;
		}
	}
	for (int q = 0; q < TB_MAX_LOGICAL; q++)
		pm->lq[q].slot = -1;
	return true;
}

void pixmem_fini(struct tb_pixmem *pm)
{
	for (int s = 0; s < TB_PHYS_MAX; s++)
		plane_free(&pm->phys[s]);
	for (int q = 0; q < TB_MAX_LOGICAL; q++)
		plane_free(&pm->lq[q].back);
}

static bool slot_allocatable(const struct tb_pixmem *pm, int s)
{
	return s >= 0 && s < pm->nslots && s != TB_PHYS_DISPLAY0;
}

bool pixmem_valid(const struct tb_pixmem *pm, int quad)
{
	return quad >= 0 && quad < TB_MAX_LOGICAL && pm->lq[quad].used;
}

/* The quadrant quad must sit horizontally beside (z <-> rgba), or -1. */
static int aligned_mate(const struct tb_pixmem *pm, int quad)
{
	const struct tb_logical *l = &pm->lq[quad];
	if (l->use == TB_QUAD_Z)
		return pixmem_valid(pm, l->partner) ? l->partner : -1;
	if (l->use != TB_QUAD_RGBA)
		return -1;
	for (int q = 0; q < TB_MAX_LOGICAL; q++)
		if (pm->lq[q].used && pm->lq[q].use == TB_QUAD_Z &&
		    pm->lq[q].partner == quad)
			return q;
	return -1;
}

static bool evictable(const struct tb_pixmem *pm, int s)
{
	int o = pm->owner[s];
	if (o < 0)
		return true;
	const struct tb_logical *l = &pm->lq[o];
	return !l->pinned && l->access == 0 && !l->busy;
}

/* Picks the physical quadrant for quad: a free one if possible, else the
 * least recently used evictable one; -1 when none will do. */
static int choose_slot(const struct tb_pixmem *pm, int quad, bool may_evict)
{
	int mate = aligned_mate(pm, quad);
	if (mate >= 0 && pm->lq[mate].slot >= 0) {
		int s = pm->lq[mate].slot ^ 1;
		if (!slot_allocatable(pm, s))
			return -1;
		if (pm->owner[s] < 0 || (may_evict && evictable(pm, s)))
			return s;
		return -1;
	}
	/* rank: free slots first, rgba and z where the other half of the
	 * draw-buffer row is free, other uses where it is taken (keeping
	 * pairs free); then the least recently used evictable one */
	bool wants_pair = pm->lq[quad].use == TB_QUAD_RGBA ||
			  pm->lq[quad].use == TB_QUAD_Z;
	int best = -1, best_rank = 1 << 30;
	uint64_t best_stamp = UINT64_MAX;
	for (int s = 0; s < pm->nslots; s++) {
		if (!slot_allocatable(pm, s))
			continue;
		int m = s ^ 1;
		bool mate_ok = slot_allocatable(pm, m);
		bool mate_free = mate_ok && pm->owner[m] < 0;
		int rank;
		if (pm->owner[s] < 0 && wants_pair)
			rank = mate_free ? 0 : mate_ok ? 1 : 2;
		else if (pm->owner[s] < 0)
			rank = mate_free ? 1 : 0;
		else if (may_evict && evictable(pm, s))
			rank = 3;
		else
			continue;
		uint64_t stamp = pm->owner[s] < 0 ? 0
			: pm->lq[pm->owner[s]].stamp;
		if (rank < best_rank || (rank == best_rank &&
					 stamp < best_stamp)) {
			best = s;
			best_rank = rank;
			best_stamp = stamp;
		}
	}
	return best;
}

static bool page_out(tb_board *b, int s)
{
	struct tb_pixmem *pm = &b->pm;
	int o = pm->owner[s];
	if (o < 0)
		return true;
	struct tb_logical *l = &pm->lq[o];
	if (!l->back.data && !plane_alloc(&l->back))
		return false;
	memcpy(l->back.data, pm->phys[s].data, TB_QUAD_PIXELS * 4);
	memcpy(l->back.tags, pm->phys[s].tags, TB_QUAD_PIXELS);
	l->slot = -1;
	pm->owner[s] = -1;
	b->stats.page_outs++;
	return true;
}

static void place(struct tb_pixmem *pm, int quad, int s)
{
	struct tb_logical *l = &pm->lq[quad];
	if (l->back.data) {
		memcpy(pm->phys[s].data, l->back.data, TB_QUAD_PIXELS * 4);
		memcpy(pm->phys[s].tags, l->back.tags, TB_QUAD_PIXELS);
		plane_free(&l->back);
	} else {
		memset(pm->phys[s].data, 0, TB_QUAD_PIXELS * 4);
		memset(pm->phys[s].tags, 0, TB_QUAD_PIXELS);
	}
	l->slot = s;
	pm->owner[s] = quad;
}

static bool make_resident(tb_board *b, int quad, char *err, size_t errlen)
{
	struct tb_pixmem *pm = &b->pm;
	struct tb_logical *l = &pm->lq[quad];
	l->stamp = ++pm->clock;
	if (l->slot >= 0)
		return true;
	int s = choose_slot(pm, quad, true);
	if (s < 0) {
		int mate = aligned_mate(pm, quad);
		if (mate >= 0 && pm->lq[mate].slot >= 0)
			tb_errorf(err, errlen, "quadrant %d (%s) must sit "
				  "beside quadrant %d in physical quadrant "
				  "%d, which is pinned or in use", quad,
				  use_names[l->use], mate,
				  pm->lq[mate].slot ^ 1);
		else
			tb_errorf(err, errlen, "cannot page in quadrant %d: "
				  "every physical quadrant is pinned or in "
				  "use", quad);
		return false;
	}
	if (!page_out(b, s)) {
		tb_errorf(err, errlen, "out of system memory paging out "
			  "quadrant %d", pm->owner[s]);
		return false;
	}
	place(pm, quad, s);
	b->stats.page_ins++;
	return true;
}

bool pixmem_page_in(tb_board *b, int quad, char *err, size_t errlen)
{
	if (!pixmem_valid(&b->pm, quad)) {
		tb_errorf(err, errlen, "quadrant %d is not allocated", quad);
		return false;
	}
	if (!make_resident(b, quad, err, errlen))
		return false;
	struct tb_pixmem *pm = &b->pm;
	if (!pm->lq[quad].busy) {
		pm->lq[quad].busy = true;
		if (pm->nbusy < TB_BIND_MAX)
			pm->busy[pm->nbusy++] = quad;
		else
			pm->nbusy = TB_BIND_MAX + 1; /* untracked: release all */
	}
	return true;
}

void pixmem_release_busy(struct tb_pixmem *pm)
{
	if (pm->nbusy <= TB_BIND_MAX) {
		for (int k = 0; k < pm->nbusy; k++)
			pm->lq[pm->busy[k]].busy = false;
	} else {
		for (int q = 0; q < TB_MAX_LOGICAL; q++)
			pm->lq[q].busy = false;
	}
	pm->nbusy = 0;
}

struct tb_plane pixmem_plane(struct tb_pixmem *pm, int quad)
{
	struct tb_logical *l = &pm->lq[quad];
	if (l->slot >= 0)
		return pm->phys[l->slot];
	/* paged out: the system-memory copy (zeros until first written) */
	if (!l->back.data && !plane_alloc(&l->back)) {
		struct tb_plane none = { NULL, NULL };
		return none;
	}
	return l->back;
}

struct tb_plane pixmem_display(struct tb_pixmem *pm)
{
	return pm->phys[TB_PHYS_DISPLAY0];
}

int tb_quadrant_alloc(tb_board *board, enum tb_quad_use use, int partner,
		      char *err, size_t errlen)
{
	engine_sync(board);
	struct tb_pixmem *pm = &board->pm;
	if ((int)use < 0 || use >= TB_QUAD_USE_COUNT) {
		tb_errorf(err, errlen, "unknown quadrant use %d", (int)use);
		return -1;
	}
	if (use == TB_QUAD_Z) {
		if (!pixmem_valid(pm, partner) ||
		    pm->lq[partner].use != TB_QUAD_RGBA) {
			tb_errorf(err, errlen, "z quadrant partner %d is not "
				  "an allocated rgba quadrant", partner);
			return -1;
		}
		if (aligned_mate(pm, partner) >= 0) {
			tb_errorf(err, errlen, "rgba quadrant %d already has "
				  "a z quadrant", partner);
			return -1;
		}
	}
	int q = 0;
	while (q < TB_MAX_LOGICAL && pm->lq[q].used)
		q++;
	if (q == TB_MAX_LOGICAL) {
		tb_errorf(err, errlen, "all %d logical quadrants are "
			  "allocated", TB_MAX_LOGICAL);
		return -1;
	}
	struct tb_logical *l = &pm->lq[q];
	memset(l, 0, sizeof(*l));
	l->used = true;
	l->use = use;
	l->partner = use == TB_QUAD_Z ? partner : -1;
	l->slot = -1;
	/* a free physical quadrant if there is one; otherwise it starts in
	 * system memory and is paged in when a packet uses it */
	int s = choose_slot(pm, q, false);
	if (s >= 0 && pm->owner[s] < 0)
		place(pm, q, s);
	l->stamp = ++pm->clock;
	return q;
}

int tb_quadrant_alloc_display(tb_board *board, int buffer, char *err,
			      size_t errlen)
{
	engine_sync(board);
	struct tb_pixmem *pm = &board->pm;
	int s = TB_PHYS_DISPLAY0 + buffer;
	if (buffer < 1 || s >= pm->nslots) {
		tb_errorf(err, errlen, "display buffer %d does not exist with "
			  "%s VRAM", buffer, pm->nslots == TB_PHYS_MAX ? "1M"
			  : "256K");
		return -1;
	}
	int o = pm->owner[s];
	if (o >= 0 && !evictable(pm, s)) {
		tb_errorf(err, errlen, "display buffer %d holds quadrant %d "
			  "(%s), which is pinned or in use", buffer, o,
			  use_names[pm->lq[o].use]);
		return -1;
	}
	int q = tb_quadrant_alloc(board, TB_QUAD_PIXMAP, -1, err, errlen);
	if (q < 0)
		return -1;
	struct tb_logical *l = &pm->lq[q];
	if (l->slot >= 0) { /* placed in a free slot: move it */
		pm->owner[l->slot] = -1;
		l->slot = -1;
	}
	if (!page_out(board, s)) {
		tb_errorf(err, errlen, "out of system memory paging out "
			  "quadrant %d", pm->owner[s]);
		tb_quadrant_free(board, q);
		return -1;
	}
	place(pm, q, s);
	l->pinned = true;
	return q;
}

void tb_quadrant_free(tb_board *board, int quad)
{
	engine_sync(board);
	struct tb_pixmem *pm = &board->pm;
	if (!pixmem_valid(pm, quad))
		return;
	struct tb_logical *l = &pm->lq[quad];
	if (l->slot >= 0)
		pm->owner[l->slot] = -1;
	plane_free(&l->back);
	tables_forget_quad(board, quad);
	memset(l, 0, sizeof(*l));
	l->slot = -1;
	if (board->video.post_quad == quad)
		board->video.auto_post = false;
}

bool tb_quadrant_pin(tb_board *board, int quad, bool pin)
{
	engine_sync(board);
	struct tb_pixmem *pm = &board->pm;
	if (!pixmem_valid(pm, quad))
		return false;
	if (!pin) {
		pm->lq[quad].pinned = false;
		return true;
	}
	if (!make_resident(board, quad, NULL, 0))
		return false;
	pm->lq[quad].pinned = true;
	return true;
}

int tb_quadrant_count_physical(const tb_board *board)
{
	engine_sync(board);
	int n = 0;
	for (int s = 0; s < board->pm.nslots; s++)
		n += slot_allocatable(&board->pm, s);
	return n;
}

uint32_t *tb_prepare_access(tb_board *board, int quad)
{
	tb_wait(board); /* the queued buffers first (engine_thread.c) */
	board->stats.fallbacks++;
	video_damage(board, quad, 0, TB_QUAD_H); /* the host may write it */
	if (!pixmem_valid(&board->pm, quad) ||
	    !make_resident(board, quad, NULL, 0))
		return NULL;
	struct tb_logical *l = &board->pm.lq[quad];
	l->access++;
	return board->pm.phys[l->slot].data;
}

void tb_finish_access(tb_board *board, int quad)
{
	engine_sync(board);
	if (pixmem_valid(&board->pm, quad) && board->pm.lq[quad].access > 0)
		board->pm.lq[quad].access--;
	video_damage(board, quad, 0, TB_QUAD_H);
}

const uint32_t *tb_quadrant_data(tb_board *board, int quad)
{
	engine_sync(board); /* a snapshot sees every queued packet */
	if (!pixmem_valid(&board->pm, quad))
		return NULL;
	return pixmem_plane(&board->pm, quad).data;
}

const uint8_t *tb_quadrant_tags(tb_board *board, int quad)
{
	engine_sync(board);
	if (!pixmem_valid(&board->pm, quad))
		return NULL;
	return pixmem_plane(&board->pm, quad).tags;
}

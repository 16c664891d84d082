/*
 * The board's internal state and the interfaces between its blocks (Figure 3:
 * IOPs -> IPEs under PCE control -> pixel memory -> video -> RAMDACs).
 * Every block keeps its state in a plain struct inside tb_board, so a board
 * can be snapshot and compared and several boards can share a process.
 */
#ifndef HWEMU_BOARD_PRIV_H
#define HWEMU_BOARD_PRIV_H

#include <stdarg.h>
#include <wchar.h>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "titan/board.h"
#include "titan/cmdbuf.h"

/* A host cache hint into L2 (the look-ahead of iop_prefetch.c, whose
 * lines are needed a packet later; prefetcht0 measured slower): an
 * asm statement on x86, because GCC deletes a loop whose only statements
 * are __builtin_prefetch (it has no side effect to keep). */
static inline void host_prefetch(const void *p)
{
#if defined(__x86_64__) || defined(__i386__)
	__asm__ volatile("prefetcht1 %0" : : "m"(*(const char *)p));
#else
	__builtin_prefetch(p, 0, 3);
#endif
}

/* ---- pixel memory (pixmem.c, §3.2) ---- */

#define TB_QUAD_PIXELS ((size_t)TB_QUAD_W * TB_QUAD_H)
#define TB_MAX_LOGICAL 32  /* logical quadrants a board hands out */
#define TB_PHYS_DRAW 4     /* draw buffer: quadrants 0-3 (2x2) */
#define TB_PHYS_DISPLAY0 4 /* display buffer quadrant 0: scanned out */
#define TB_PHYS_MAX 8      /* 4 draw + up to 4 display */
#define TB_BIND_MAX 8      /* quadrants one packet may bind */

struct tb_plane {
	uint32_t *data; /* 32 data bits per word */
	uint8_t *tags;  /* the word's 4-bit tag */
};

struct tb_logical {
	bool used;
	enum tb_quad_use use;
	int partner;           /* TB_QUAD_Z: the rgba quadrant it aligns with */
	int slot;              /* physical quadrant, or -1 when paged out */
	struct tb_plane back;  /* system-memory copy; NULL planes = zeros */
	bool pinned;
	int access;            /* open tb_prepare_access calls */
	bool busy;             /* used by the packet being run */
	uint64_t stamp;        /* last use, for LRU eviction */
};

struct tb_pixmem {
	int nslots; /* 5 (256K VRAM) or 8 (1M VRAM) */
	struct tb_plane phys[TB_PHYS_MAX];
	int owner[TB_PHYS_MAX]; /* logical quadrant in each slot, or -1 */
	struct tb_logical lq[TB_MAX_LOGICAL];
	uint64_t clock;
	/* the quadrants marked busy by the packet being run: dst, src, z,
	 * buildup and the table quadrants it reads */
	int nbusy, busy[TB_BIND_MAX];
};

/* ---- RAMDACs and video (ramdac.c, video.c, §3) ---- */

struct tb_ramdac {
	uint8_t lut[3][TB_NUM_CMAPS][256]; /* channel r, g, b */
	uint8_t wid_table[TB_NUM_WIDS];    /* window Id -> colormap table */
	/* the rest of the window-Id attribute table (wid_attr.c) */
	uint8_t wid_format[TB_NUM_WIDS];   /* enum tb_pixel_format */
	uint8_t wid_byte[TB_NUM_WIDS];     /* INDEX8: which byte of the word */
	uint8_t wid_buffer[TB_NUM_WIDS];   /* display buffer scanned */
	uint8_t wid_right[TB_NUM_WIDS];    /* the right eye's (stereo mode) */
	/* 12-bit pseudo colour (§4.2): 0 off, else 0x10 | table 0..15 */
	uint8_t wid_pseudo[TB_NUM_WIDS];
};

struct tb_video {
	uint32_t mhz;      /* refresh rate in millihertz */
	bool stereo;       /* stereo mode: the right eye reads wid_right */
	bool started;
	uint64_t start_ns; /* phase: a refresh boundary */
	uint64_t count;    /* refresh boundaries passed since start_ns */
	uint64_t frames;   /* refresh events since creation */
	unsigned pending;  /* raised but not yet serviced */
	bool auto_post;
	int post_quad;
	/* Host bookkeeping, not board state: display rows [dirty_y0,
	 * dirty_y1) that may differ from post_quad's (written since the last
	 * auto post copy). The board copies the whole frame every refresh
	 * and is charged for it; the host skips copying rows that cannot
	 * have changed. */
	int dirty_y0, dirty_y1;
};

/* ---- decoded instructions (iop.c) ---- */

typedef struct tb_rect {
	int x, y, w, h;
} tb_rect;

struct tb_instr {
	uint32_t op, flags;
	uint32_t index, offset; /* packet index and word offset */
	union {
		tb_rect rect; /* FILL_RECT, CLEAR */
		struct {
			const uint32_t *list; /* n * (x, y, w, h) */
			uint32_t n;
			int ymin, ymax; /* rows touched (decode) */
		} fill; /* FILL_RECT with TB_FILL_LIST */
		struct {
			const uint32_t *xyw;
			uint32_t n;
			int ymin, ymax; /* rows touched (decode) */
		} spans;
		struct {
			int x, y;
			uint32_t count;
			int32_t a, b, c;
			int ymin, ymax; /* rows touched (decode) */
			/* TB_LINE_LIST: n lines of 7 words from list (the
			 * fields above: the first line's) */
			const uint32_t *list;
			uint32_t n;
			/* pattern arrays the list's styled lines read, a bit
			 * per slot (line_style.c) */
			uint32_t style_slots;
		} line;
		struct {
			tb_rect bbox;
			int nedges;
			uint32_t mode; /* ISA 2 mode word (0: ISA 1 layout) */
			tb_linfn edge[4], r, g, b, z, a;
		} poly;
		struct {
			tb_rect rect;
			uint32_t offset, stride, bitx;
		} bitmap;
		struct {
			int sx, sy;
			tb_rect dst;
		} copy;
		struct {
			tb_rect rect; /* 3D physical: w = points */
			uint32_t offset, stride, format;
		} dma;
		struct {
			uint32_t w[6];
		} video;
		uint32_t seq;
		struct {
			uint32_t kind, slot, offset;
			int quad;
			tb_rect fp; /* footprint in the quadrant */
		} table;
		struct {
			tb_rect rect; /* a list's: rectangle k's, as run */
			uint32_t slot, ox, oy, rx, ry;
			/* TB_PATTERN_LIST: n rectangles of 4 words, and
			 * the rows they touch */
			const uint32_t *list;
			uint32_t n;
			int ymin, ymax;
		} pattern;
		struct {
			tb_rect rect;
			uint32_t src, a0, a1, arg;
		} compute;
		struct {
			tb_rect rect;
			bool ca; /* component alpha */
			uint32_t dfmt;
			struct tb_cmp_operand {
				uint32_t kind, fmt, a0, a1;
				bool repeat;
				int w, h;
				int32_t ox, oy;
			} src, mask;
		} composite; /* COMPOSITE (render_composite.c) */
		struct {
			tb_rect bbox;
			uint64_t k;
			tb_linfn s, zc, nl, nh;
			uint32_t zr, colour, slots;
			int32_t nlz, nhz;
		} sphere;
		struct {
			const uint32_t *seg; /* first segment's words */
			uint32_t n, style, filter;
			int ymin, ymax;
		} polyline;
	} u;
};

struct tb_exec;

/* ---- draw_compute shading modes (ipe_shade.c, texture.c; §4.2, §4.6) ---- */

/* The pixel of a drawable polygon pixel of an ISA 2 (TB_POLY_EXT) packet
 * from its attribute interpolators' raw values r, g, b, a. */
uint32_t shade_pixel(const struct tb_exec *e, int64_t r, int64_t g,
		     int64_t b, int64_t a);
/* A drawable pixel on an edge (f == 0): ON_FG draws it in FG. */
bool shade_on_edge(const struct tb_instr *in, int x, int y);
/* Point-sampled perspective texel: U, V, Q raw interpolator values. */
uint32_t texture_sample(const struct tb_exec *e, int64_t u, int64_t v,
			int64_t q);
/* True when the packet needs shade_pixel (not the ISA 1 r, g, b pack). */
static inline bool shade_general(const struct tb_instr *in)
{
	return in->u.poly.mode != 0;
}

/* ---- lines by the normalised edge function (ipe_line.c, §4.1) ---- */

/* One POLYLINE segment, decoded from its words. */
struct line_seg {
	tb_rect bbox;
	tb_linfn d, p0, p1, r, g, b, z;
};
/* Segment words w of a packet with these flags (COMPACT or not). */
void line_seg_read(const uint32_t *w, uint32_t flags, struct line_seg *s);
/* The pixels of row y the segment's scan visits, [*x0, *x1]; false when
 * none (the band |d| <= reach, p0, p1 >= -margin, inside the bbox). */
bool line_row_span(const struct tb_exec *e, const struct line_seg *s, int y,
		   int *x0, int *x1);
/* The band line_row_span visits: lo[k] <= f_k(x, y) <= hi[k] for the
 * distance function (k = 0) and the two endpoint functions. */
void line_band(const struct tb_exec *e, const struct line_seg *s,
	       int64_t lo[3], int64_t hi[3]);
/* The draw_compute of one visited pixel: whether it is drawn, its colour
 * and depth. */
bool line_pixel(const struct tb_exec *e, const struct line_seg *s, int x,
		int y, uint32_t *colour, uint32_t *z);
/* The same from the seven functions' values at the pixel (the fast
 * path steps them along a row). */
struct line_vals {
	int64_t d, p0, p1, r, g, b, z;
};
bool line_shade(const struct tb_exec *e, const struct line_vals *v,
		uint32_t *colour, uint32_t *z);

/* ---- compute phases (compute.c, compositing.c, ipe_mac.c,
 * multipass.c; §2.4, §4.5, §4.7-§4.10) ---- */

/* One pixel of a COMPUTE packet: reads its source and destination words
 * and writes the result through the pixel logic; returns true when
 * written. */
bool compute_pixel(struct tb_exec *e, int x, int y);
/* Around a COMPUTE on either path: the SRC_QUAD source is read in full
 * first (like an area copy), so any overlap with what the phase writes
 * gives the same result in any scan order. */
void compute_prepare(struct tb_exec *e);
void compute_finish(struct tb_exec *e);
uint32_t pd_composite(unsigned op, uint32_t s, uint32_t d);
uint32_t px_multiply(uint32_t s, uint32_t d);
uint32_t px_add(uint32_t s, uint32_t d);
uint32_t px_max(uint32_t s, uint32_t d);
/* The MAC: 16-bit channels acc (r:g, b:a words) += coef * s. */
void mac_accumulate(uint32_t *rg, uint32_t *ba, uint32_t coef, uint32_t s);
uint32_t mac_normalise(uint32_t rg, uint32_t ba);
uint32_t pass_attenuate(uint32_t d, uint32_t factor);

/* ---- spheres (ipe_sphere.c, §4.3) ---- */

/* The draw_compute of one sphere pixel: whether it is inside, its colour
 * and depth (tables in e->tab: XY2, SQRT, diffuse, specular). */
bool sphere_pixel(const struct tb_exec *e, int x, int y, uint32_t *colour,
		  uint32_t *z);
/* The same for an inside pixel (h2 >= 0) from its interpolators' values
 * h2, zc, nl, nh (nl, nh only read when the packet shades, specular). */
void sphere_shade(const struct tb_exec *e, int64_t h2, int64_t zc,
		  int64_t nl, int64_t nh, uint32_t *colour, uint32_t *z);

/* ---- patterning (pattern.c, §2.2 attribute scan, §4.4) ---- */

/* The pattern word of pixel (x, y) of a PATTERN packet, and whether the
 * style draws it (with the colour it draws in *colour). */
bool pattern_pixel(const struct tb_exec *e, int x, int y, uint32_t *colour);
/* The pattern words of w pixels of row y from x of a PATTERN packet (the
 * attribute scan of one scan line), in p. */
/* w pattern words of a row from pattern column px and row py (already
 * reduced by the repeat counts: the fast path steps py row by row, no
 * divide a row). */
void pattern_row(const struct tb_exec *e, uint32_t px, uint32_t py, int w,
		 uint32_t *p);
/* The statistics of the pattern arrays as a cache: a TABLE_LOAD of array
 * slot (before the directory records it), a use of it. */
void pattern_note_load(tb_board *b, uint32_t slot);
void pattern_note_use(tb_board *b, uint32_t slot);

/* ---- line style (line_style.c, §4.4) ---- */

/* The styled lines' pattern arrays bound for a LINE list: each must be
 * loaded (else TB_ERR_TABLE) and its quadrant is paged in (else
 * TB_ERR_QUADRANT), with the reason in err; a use counted per array. */
enum tb_error line_style_bind(tb_board *b, const struct tb_instr *in,
			      char *err, size_t errlen);
/* The array a styled line (its flags word) reads: word i of its style
 * sequence is base[(i >> 5) * TB_QUAD_W + (i & 31)]. Bound first. */
const uint32_t *line_style_base(tb_board *b, uint32_t flags);

/* ---- pixel logic (pixel_logic.c, §3.3 "pixel logic") ---- */

struct tb_pl {
	uint32_t *dst;
	uint8_t *dtag;
	const uint32_t *src; /* SRC_QUAD planes (area copy) */
	const uint8_t *stag;
	uint32_t *z;         /* Z_QUAD data plane when z is used */
	unsigned rop;
	uint32_t pm;
	bool clip_dst, clip_src;
	uint8_t wid, srcid;
	bool we_data, we_tag, we_z, any_write;
	uint8_t tag;
	bool ztest;
	unsigned zfunc;
	uint32_t zconst; /* z written where no z array is given (CLEAR) */
	/* ISA 2 draw-phase operators (§4.7-§4.10): enum tb_pass_op, and
	 * for PEEL the buildup depth plane */
	unsigned pass;
	const uint32_t *zpeel;
	bool over; /* composite the source OVER the destination first */
};

#define PL_FILL_WMEMSET_WORDS 256
/* n words of v, 16 bytes a store (GCC left the plain loop scalar: a
 * 100-pixel fill ran at a quarter of fb's rate); long runs by the C
 * library's wmemset (wchar_t is 32 bits here), whose wide and streaming
 * stores a full-screen clear needs to keep up with memset. */
static inline void pl_fill_words(uint32_t *dp, size_t n, uint32_t v)
{
#if WCHAR_MAX == 0x7fffffff || WCHAR_MAX == 0xffffffffu
	if (n >= PL_FILL_WMEMSET_WORDS) {
		wmemset((wchar_t *)(void *)dp, (wchar_t)v, n);
		return;
	}
#endif
	size_t k = 0;
#ifdef __SSE2__
	__m128i x = _mm_set1_epi32((int)v);
	for (; k + 8 <= n; k += 8) {
		_mm_storeu_si128((__m128i *)(dp + k), x);
		_mm_storeu_si128((__m128i *)(dp + k + 4), x);
	}
	if (k + 4 <= n) {
		_mm_storeu_si128((__m128i *)(dp + k), x);
		k += 4;
	}
#endif
	for (; k < n; k++)
		dp[k] = v;
}

uint32_t pl_rop(unsigned rop, uint32_t s, uint32_t d);
/* pl_pixel for a pixel logic with no per-pixel test (no clip mask, no
 * visibility test), by index: the fast paths' inner loops. */
static inline void pl_put(const struct tb_pl *pl, size_t i, uint32_t s)
{
	if (pl->we_data) {
		uint32_t d = pl->dst[i];
		uint32_t v = pl->rop == TB_ROP_COPY ? s
			     : pl_rop(pl->rop, s, d);
		pl->dst[i] = (v & pl->pm) | (d & ~pl->pm);
	}
	if (pl->we_tag)
		pl->dtag[i] = pl->tag;
	if (pl->we_z)
		pl->z[i] = pl->zconst;
}
static inline bool pl_simple(const struct tb_pl *pl)
{
	return !pl->clip_dst && !pl->clip_src && !pl->ztest && !pl->pass &&
	       !pl->over;
}
bool pl_zpass(unsigned zfunc, uint32_t znew, uint32_t zold);
/* Full pixel logic for one pixel; returns true when it was written. */
bool pl_pixel(const struct tb_pl *pl, int x, int y, uint32_t s, uint8_t stag,
	      uint32_t z);
/* n pixels of row y from x: sources s[] (or sconst when s is NULL), source
 * tags stags[] (area copy), depths z[] (or pl->zconst when NULL). Adds the
 * pixels written by IPE column i to cnt[i] (cnt may be NULL when the
 * caller counts the run itself). */
void pl_row(const struct tb_pl *pl, int x, int y, int n, const uint32_t *s,
	    uint32_t sconst, const uint8_t *stags, const uint32_t *z,
	    unsigned cnt[TB_IPE_COLS]);
/* A specialised run of pixel logic with a per-pixel test (pl_span.c):
 * n pixels from word index base (IPE column col of the first), sources
 * s[] or sconst, depths z[] or pl->zconst; adds the written pixels per
 * column to cnt. Chosen once per packet by pl_span_choose, which returns
 * NULL for states it has no loop for (and for states with no per-pixel
 * test at all, which pl_row's store loops handle). */
typedef void (*pl_span_fn)(const struct tb_pl *pl, size_t base, int col,
			   int n, const uint32_t *s, uint32_t sconst,
			   const uint32_t *z, unsigned cnt[TB_IPE_COLS]);
pl_span_fn pl_span_choose(const struct tb_pl *pl, bool s_arr, bool z_arr);
/* The same states for pixels anywhere, in order (a polyline segment's
 * drawn pixels, a few per row): pixel k at word idx[k] of the planes, of
 * IPE ipe[k], colour s[k], depth z[k]; one call for many rows. NULL
 * where pl_span_choose(pl, true, true) is. */
typedef void (*pl_scatter_fn)(const struct tb_pl *pl, const uint32_t *idx,
			      const uint8_t *ipe, int n, const uint32_t *s,
			      const uint32_t *z,
			      unsigned written[TB_NUM_IPES]);
pl_scatter_fn pl_scatter_choose(const struct tb_pl *pl);
/* The same for the visibility-tested states with linear sources: the
 * colour of pixel k is bits 16-23 of r, g, b + k * ra, ga, ba (each in
 * [0, 2^24) over the run), its depth z + k * za >> 16 (in [0, 2^48)). */
struct pl_lin_src {
	uint32_t r, g, b, ra, ga, ba;
	int64_t z, za;
};
typedef void (*pl_span_lin_fn)(const struct tb_pl *pl, size_t base, int col,
			       int n, const struct pl_lin_src *src,
			       unsigned cnt[TB_IPE_COLS]);
pl_span_lin_fn pl_span_lin_choose(const struct tb_pl *pl);
/* pl_span_avx2.c: a polygon's runs (row y, first pixel x0, n pixels)
 * in the linear loops' states, eight pixels at a time, f[] the r, g, b, z
 * functions; the runs' pixels added to drawn[(y & 3) * 5 + x % 5], the
 * written ones to written[].
 * NULL where the host has no AVX2 (or TITAN_SIMD=0). The caller
 * guarantees that the state is one of pl_span_lin_choose's (it returned
 * non-NULL for pl), that r, g, b lie in int32 over every run, and z in
 * [0, 2^48) unless zclamp. */
struct pl_run {
	int32_t y, x0, n;
};
/* host_simd.c: whether the host's AVX2 loops run, and their per-IPE
 * counts: host_col_bits[c][m] is the eight-pixel mask m whose first pixel
 * is in IPE column c as five 12-bit counters (column i at bits 12 i), at
 * most 2 per column a mask, so a counter word takes HOST_COL_CHUNKS_MAX
 * masks before host_col_flush adds it to cnt[row * 5 + column]. */
bool host_avx2(void);
extern uint64_t host_col_bits[TB_IPE_COLS][256];
#define HOST_COL_CHUNKS_MAX 2047
void host_col_flush(uint64_t acc[TB_IPE_ROWS], unsigned *cnt);
typedef void (*pl_poly_lin_fn)(const struct tb_pl *pl, const tb_linfn f[4],
			       const struct pl_run *runs, int nruns,
			       unsigned *drawn, unsigned *written);
pl_poly_lin_fn pl_poly_lin_simd(const struct tb_pl *pl, bool zclamp);

/* ---- PCE control and the cycle model (pce.c, §3.3 Figure 7) ---- */

#define TB_PCE_CHAIN_MAX 10

struct tb_pce_chain {
	int n;
	enum tb_pce pce[TB_PCE_CHAIN_MAX];
	uint32_t setup;     /* cycles every IPE spends once */
	uint32_t per_scan;  /* cycles per own pixel scanned */
	uint32_t per_draw;  /* extra cycles per own pixel drawn */
};

/* ---- tables in pixel memory (tables.c, §3.2) ---- */

struct tb_table_geom {
	uint32_t slots;  /* slots of the kind */
	uint32_t w, h;   /* footprint in words */
	uint32_t bits;   /* entry width */
	const char *name;
};
/* NULL for an unknown kind; the geometry of slot (texture: 0 or 1..7) */
const struct tb_table_geom *table_geom(uint32_t kind, uint32_t slot);
struct tb_table_ent {
	bool loaded;
	int quad;
	int x, y;
};
struct tb_tables {
	struct tb_table_ent ent[TB_TABLE_KIND_COUNT][TB_TABLE_SLOTS_MAX];
};
/* A table bound for a packet: its origin word in the resident quadrant. */
struct tb_table_view {
	const uint32_t *base;
	uint32_t w, n; /* footprint width, entries */
};
static inline uint32_t table_at(const struct tb_table_view *t, uint32_t i)
{
	uint32_t w = t->w;
	if ((w & (w - 1)) == 0) { /* the 64- and 256-wide tables: no divide */
		unsigned sh = (unsigned)__builtin_ctz(w);
		return t->base[(size_t)(i >> sh) * TB_QUAD_W + (i & (w - 1))];
	}
	return t->base[(size_t)(i / w) * TB_QUAD_W + i % w];
}
#define TB_EXEC_TABLES 4 /* tables one instruction reads */
/* Forgets the tables of a freed quadrant. */
void tables_forget_quad(tb_board *b, int quad);
/* TABLE_LOAD's effect on the directory, once the entries are written. */
void tables_register(tb_board *b, const struct tb_instr *in);
/* Entry i of a TABLE_LOAD packet's data (host-order word). */
uint32_t tables_load_entry(const struct tb_exec *e, uint32_t i);

struct tb_exec {
	tb_board *b;
	const struct tb_instr *in;
	struct tb_pl pl;
	const uint8_t *data; /* data buffer */
	uint8_t *wdata;      /* same, writable (DMA read) */
	size_t ndata;
	struct tb_pce_chain chain;
	struct tb_table_view tab[TB_EXEC_TABLES]; /* as the op lists them */
	uint32_t *buildup;  /* BUILDUP_QUAD data plane when bound */
	uint32_t *buildup2; /* BUILDUP2_QUAD data plane when bound */
	uint32_t *csrc;     /* COMPUTE: the source rectangle, read first */
	uint32_t words;     /* packet length: the IPEs parse every word */
};

void pce_chain_for(const tb_board *b, const struct tb_instr *in,
		   const struct tb_pl *pl, struct tb_pce_chain *out);
/* The once-per-instruction cycles of one PCE. */
uint32_t pce_setup_cycles(enum tb_pce pce);
/* Runs the chain's per-instruction part: counts the PCE runs and charges
 * every IPE the setup cycles and one cycle per packet word parsed. */
void pce_begin(struct tb_exec *e);
/* The per-pixel part, two ways of counting the same model: */
void pce_account_pixel(struct tb_exec *e, int x, int y, bool drawn,
		       bool written);
void pce_account_rows(struct tb_exec *e, int x, int y, int w, int h,
		      bool drawn);
void pce_account_row_drawn(struct tb_exec *e, int x, int y, int n);
void pce_account_rect_written(struct tb_exec *e, int x, int y, int w, int h);
/* One row of w pixels scanned and drawn (and written, or not). */
void pce_account_span(struct tb_exec *e, int x, int y, int w, bool written);
void pce_account_written(struct tb_exec *e, int y,
			 const unsigned cnt[TB_IPE_COLS]);
/* Per-IPE counts gathered over a packet and charged once: cycles are
 * per_scan * scanned + per_draw * drawn, pixels the written count. The
 * sums are the same as charging pixel by pixel. */
struct pce_acc { /* unsigned: the pixel-logic runs' counter type */
	unsigned scanned[TB_NUM_IPES], drawn[TB_NUM_IPES],
		written[TB_NUM_IPES];
};
void pce_acc_flush(struct tb_exec *e, const struct pce_acc *a);
/* Adds every pixel of the rectangle to a->scanned (pce_account_rows
 * into the accumulator: one flush per packet instead of two passes over
 * the statistics). */
void pce_acc_scan_rect(struct pce_acc *a, int x, int y, int w, int h);
/* The pixels of the runs per IPE, without a per-row loop over the five
 * columns: the pixels of [0, x) column i owns are P(x, i) = x / 5 +
 * (x mod 5 > i), so a run [x0, x1] adds P(x1 + 1, i) - P(x0, i). Per IPE
 * row j the sums of x / 5 and the counts of each x mod 5 are kept for
 * the runs' ends and starts, and turned into counts once per packet. */
struct run_counts {
	int64_t q[TB_IPE_ROWS];                 /* sum of end/5 - start/5 */
	int hist[TB_IPE_ROWS][TB_IPE_COLS];     /* ends +1, starts -1 */
};

static inline void run_count(struct run_counts *rc, int y, int x0, int n)
{
	int j = y & 3, x1 = x0 + n;
	rc->q[j] += x1 / TB_IPE_COLS - x0 / TB_IPE_COLS;
	rc->hist[j][x1 % TB_IPE_COLS]++;
	rc->hist[j][x0 % TB_IPE_COLS]--;
}

static inline void run_counts_add(const struct run_counts *rc,
			   unsigned drawn[TB_NUM_IPES])
{
	for (int j = 0; j < TB_IPE_ROWS; j++) {
		/* column i gains the rows whose residue r > i */
		int64_t above = 0;
		for (int i = TB_IPE_COLS - 1; i >= 0; i--) {
			drawn[j * TB_IPE_COLS + i] += (unsigned)(rc->q[j] +
								 above);
			above += rc->hist[j][i];
		}
	}
}

/* Services pending video refresh events (a PCE boundary). */
void pce_service_refresh(tb_board *b);

/* ---- the cycle model's clock (cycle_model.c) ---- */

struct model_snap {
	uint64_t ipe[TB_NUM_IPES], iop[TB_NUM_IOPS], dma;
};
/* Around one packet (words long; 0 for a refresh service): adds its
 * time to stats.model_ps. */
void model_begin(const tb_board *b, struct model_snap *s);
void model_end(tb_board *b, const struct model_snap *s, uint32_t words);
/* One packet's time from its busiest IPE's cycles, busiest pixel bus's
 * words and S_bus bytes (what model_end measures from the snapshot). */
void model_charge(tb_board *b, uint64_t exec, uint64_t bus,
		  uint64_t sbus_bytes, uint32_t words);

/* ---- scanning and interpolation (ipe_scan.c, ipe_interp.c) ---- */

static inline int ipe_index(int x, int y)
{
	return (y & 3) * TB_IPE_COLS + x % TB_IPE_COLS;
}
/* Count of k in [start, start + n) with k mod m == r. */
int scan_count_mod(int start, int n, int m, int r);
/* The same for every r at once, by arithmetic: out[i] is the number of
 * pixels of the run [x, x + n) that IPE column i (x mod 5 == i) owns;
 * out[j] of scan lines [y, y + n) that IPE row j (y mod 4 == j) owns.
 * start >= 0, n >= 0. */
static inline void scan_counts_cols(int x, int n, unsigned out[TB_IPE_COLS])
{
	unsigned q = (unsigned)n / TB_IPE_COLS, r = (unsigned)n % TB_IPE_COLS;
	unsigned i = (unsigned)x % TB_IPE_COLS;
	for (int k = 0; k < TB_IPE_COLS; k++)
		out[k] = q;
	for (unsigned k = 0; k < r; k++) {
		out[i]++;
		if (++i == TB_IPE_COLS)
			i = 0;
	}
}
static inline void scan_counts_rows(int y, int n, unsigned out[TB_IPE_ROWS])
{
	unsigned q = (unsigned)n / TB_IPE_ROWS, r = (unsigned)n % TB_IPE_ROWS;
	unsigned j = (unsigned)y % TB_IPE_ROWS;
	for (int k = 0; k < TB_IPE_ROWS; k++)
		out[k] = q;
	for (unsigned k = 0; k < r; k++) {
		out[j]++;
		j = (j + 1) & 3;
	}
}
/* Id alignment: the first coordinate >= lo (dir > 0) or <= hi (dir < 0)
 * owned by interleave position r of period m. */
int scan_align(int lo, int hi, int m, int r, int dir);
/* Staircase scan of TB_OP_LINE: the k-th pixel, k from 0; state in *st. */
struct scan_stair {
	int x, y, sx, sy;
	int64_t f;
	int64_t a, b;
	bool ymajor, on_zero;
};
void scan_stair_init(struct scan_stair *st, const struct tb_instr *in);
void scan_stair_step(struct scan_stair *st);
/* The staircase in closed form, when the packet's A, B, C are a
 * Bresenham's (what every host line setup gives): with major / minor
 * the axes' increments as positive steps (minor > 0, 0 <= major <=
 * minor) and thr - minor < C <= thr, the k-th pixel lies k major steps
 * and scan_stair_minor_steps(k) minor steps from the first. False for
 * other packets, which are walked step by step. */
struct stair_form {
	int64_t major, minor, thr, c;
};
bool scan_stair_closed(const struct tb_instr *in, struct stair_form *sf);
int64_t scan_stair_minor_steps(const struct stair_form *sf, int64_t k);
/* Area copy direction (like a blitter): +1/-1 per axis. */
void scan_copy_dirs(const struct tb_instr *in, bool same_quad, int *dx,
		    int *dy);

int64_t interp_eval(const tb_linfn *f, int x, int y);
/* floor(v / 2^frac), spelled out (>> of a negative value is
 * implementation-defined in C) */
static inline int64_t interp_asr(int64_t v, int frac)
{
	return v >= 0 ? v >> frac : ~(~v >> frac);
}
/* >> TB_COLOR_FRAC, clamped 0..255; inline: every shaded pixel of both
 * paths calls it */
static inline uint32_t interp_color(int64_t v)
{
	int64_t c = interp_asr(v, TB_COLOR_FRAC);
	return c < 0 ? 0 : c > 255 ? 255 : (uint32_t)c;
}
/* >> TB_Z_FRAC, clamped 32 bits */
static inline uint32_t interp_depth(int64_t v)
{
	int64_t z = interp_asr(v, TB_Z_FRAC);
	return z < 0 ? 0 : z > 0xffffffffll ? 0xffffffffu : (uint32_t)z;
}
/* A pixel is drawable when every edge is 'in' or 'on' with its ON flag. */
bool interp_drawable(const int64_t *ev, int nedges, uint32_t flags);
/* The drawable pixels of row y as [*x0, *x1] within [lo, hi]; false when
 * none. The edges are linear, so the set is one interval. */
bool interp_row_span(const struct tb_instr *in, int y, int lo, int hi,
		     int *x0, int *x1);
bool interp_is_flat(const struct tb_instr *in);
/* An interpolator after Id alignment: value at the IPE's current pixel and
 * its interleaved steps 5A (next own pixel in x) and 4B (in y). */
struct ipe_interp {
	int64_t v, a5, b4;
};
void interp_start(struct ipe_interp *p, const tb_linfn *f, int x, int y);

/* ---- DMA formats (dma.c, §3.1) ---- */

/* bytes one row (or, 3D physical, all points) of the transfer needs */
uint64_t dma_row_bytes(uint32_t format, int w);
uint32_t dma_point_stride(uint32_t stride);
uint32_t dma_load32(const uint8_t *p);
void dma_store32(uint8_t *p, uint32_t v);
/* Source pixel c of row r for 2D formats and 3D virtual (rgba, z). */
void dma_fetch(const struct tb_exec *e, int r, int c, uint32_t *rgba,
	       uint32_t *z);
/* Row r of a 2D unpacked transfer as the data buffer holds it, when it is
 * word-aligned there (the row needs no unpacking: the pixel logic reads
 * it in place, one copy less), else NULL. */
const uint32_t *dma_row_words(const struct tb_exec *e, int r);
void dma_fetch_row(const struct tb_exec *e, int r, uint32_t *rgba,
		   uint32_t *z);
void dma_store_row(const struct tb_exec *e, int r, const uint32_t *rgba,
		   const uint32_t *z);
void dma_store_pixel(const struct tb_exec *e, int r, int c, uint32_t rgba,
		     uint32_t z);
void dma_point(const struct tb_exec *e, uint32_t i, int *x, int *y,
	       uint32_t *z, uint32_t *rgba);
void dma_store_point(const struct tb_exec *e, uint32_t i, uint32_t z,
		     uint32_t rgba);
/* Bitmap / packed-1 bit of source row r, column c. */
bool dma_bit(const uint8_t *row, uint32_t bit, bool msb_first);

/* ---- the two rendering paths (render_fast.c, render_ref.c) ---- */

struct tb_render_impl {
	const char *name;
	/* FILL_RECT, each span of SPANS, CLEAR: rect in pl's colour */
	void (*fill)(struct tb_exec *e, const tb_rect *r, uint32_t colour);
	void (*spans)(struct tb_exec *e); /* SPANS, in FG */
	void (*line)(struct tb_exec *e);
	void (*polygon)(struct tb_exec *e);
	void (*bitmap)(struct tb_exec *e);
	void (*copy)(struct tb_exec *e);
	void (*dma_write)(struct tb_exec *e);
	void (*dma_read)(struct tb_exec *e);
	/* ISA version 2 */
	void (*table_load)(struct tb_exec *e); /* into pl.dst */
	void (*pattern)(struct tb_exec *e);
	void (*polyline)(struct tb_exec *e);
	void (*sphere)(struct tb_exec *e);
	void (*compute)(struct tb_exec *e);
};

/* The fast path's parts in files of their own (render_fast_*.c). */
void fast_polygon(struct tb_exec *e);
void fast_sphere(struct tb_exec *e);
/* render_fast_sphere_avx2.c: a SPHERE packet's rows eight pixels at a
 * time into acc's drawn and written counts, NULL where the host has no
 * AVX2 or the state or tables are not the ones it takes */
typedef void (*fast_sphere_fn)(struct tb_exec *e, struct pce_acc *acc);
fast_sphere_fn fast_sphere_simd(const struct tb_exec *e);
void fast_polyline(struct tb_exec *e);

extern const struct tb_render_impl tb_render_fast;
extern const struct tb_render_impl tb_render_ref;

/* ---- pixmem.c ---- */

bool pixmem_init(struct tb_pixmem *pm, enum tb_vram vram, char *err,
		 size_t errlen);
void pixmem_fini(struct tb_pixmem *pm);
bool pixmem_valid(const struct tb_pixmem *pm, int quad);
/* Makes quad resident and busy for the current packet; counts paging. */
bool pixmem_page_in(tb_board *b, int quad, char *err, size_t errlen);
void pixmem_release_busy(struct tb_pixmem *pm);
struct tb_plane pixmem_plane(struct tb_pixmem *pm, int quad);
struct tb_plane pixmem_display(struct tb_pixmem *pm);

/* ---- ramdac.c / video.c ---- */

void ramdac_init(struct tb_ramdac *dac);
/* wid_attr.c: the window-Id attribute table */
void wid_attr_init(struct tb_ramdac *dac);
/* w: wid, table, format, byte, buffer (already range-checked) */
void wid_attr_load(struct tb_ramdac *dac, const uint32_t *w);
/* w: wid, on, table (already range-checked) */
void wid_attr_load_pseudo(struct tb_ramdac *dac, const uint32_t *w);
/* The pseudo-colour table window Id wid's entry selects, or -1 (off). */
int wid_attr_pseudo_table(const struct tb_ramdac *dac, unsigned wid);
uint32_t ramdac_lookup(const struct tb_ramdac *dac, uint32_t pixel,
		       uint8_t wid);
void video_init(struct tb_video *v, double hz);
bool video_set_rate_mhz(struct tb_video *v, uint32_t mhz);
/* The draw-to-display copy: src rect -> display quadrant 0 at dx, dy,
 * data and tags; runs its PCE chain 'times' times (the pixels once). */
void video_post_copy(tb_board *b, const struct tb_plane *src, int sx, int sy,
		     int dx, int dy, int w, int h, unsigned times);
/* The refresh events' full-frame post copy of post_quad ('times' events),
 * moving only the dirty rows. */
void video_auto_post(tb_board *b, const struct tb_plane *src, unsigned times);
/* Rows [y, y + h) of quad were (or may have been) written; display rows
 * [y, y + h) were written by another post copy; everything may differ. */
void video_damage(tb_board *b, int quad, int y, int h);
void video_damage_display(tb_board *b, int y, int h);
void video_damage_all(tb_board *b);

/* Line k of a LINE packet as a single-line instruction (flags and fields
 * from its words; for a plain LINE, the packet itself). */
void line_list_item(const struct tb_instr *in, uint32_t k,
		    struct tb_instr *out);

/* Rectangle k of a FILL_RECT list. */
void fill_list_item(const struct tb_instr *in, uint32_t k, tb_rect *r);

/* ---- the engine thread (engine_thread.c, §3 decoupling) ---- */

struct tb_engine;
bool engine_init(tb_board *b, char *err, size_t errlen);
void engine_fini(tb_board *b); /* runs what is queued, then stops */
/* Waits until every buffer queued by tb_cmdbuf_queue has run. Every
 * public entry point that reads or writes board state (pixel memory,
 * registers, tables, statistics, video, quadrants) calls it first; a new
 * host access to pixel memory must too, before it touches anything in
 * tb_board (the engine thread owns the board while buffers are queued).
 * Code inside the engine (the blocks below iop_run) must never call it,
 * nor any public tb_ function. */
void engine_sync(const tb_board *b);
/* The IOPs' parse / validate / dispatch loop over one buffer (iop.c), on
 * whichever thread owns the board: tb_submit after engine_sync, or the
 * engine thread. */
bool iop_run(tb_board *board, const uint32_t *cmd, size_t ncmd, void *data,
	     size_t ndata, tb_status *status);

/* ---- the board ---- */

struct tb_board {
	tb_config cfg;
	const struct tb_render_impl *impl;
	struct tb_pixmem pm;
	uint32_t reg[TB_REG_COUNT];
	struct tb_ramdac dac;
	struct tb_video video;
	tb_stats stats;
	uint32_t fence;
	bool busy; /* inside tb_submit */
	struct tb_tables tables; /* the table directory */
	struct tb_engine *engine; /* engine_thread.c */
	/* pattern arrays used since their last load (pattern.c) */
	bool pattern_used[TB_PATTERN_SLOTS];
};

void tb_errorf(char *err, size_t errlen, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));

#endif

/*
 * TITAN-3D's packet checker: a client's command buffer, in window
 * coordinates with buffer numbers for quadrants, turned into one the board
 * may run for that window (titan3d_reloc.c). X-free: it sees the window as
 * an origin and clip rectangles, the context as quadrant numbers.
 */
#ifndef TITAN3D_RELOC_H
#define TITAN3D_RELOC_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "titan/cmdbuf.h"
#include "titan3dproto.h"

/* The registers a client may load, as it last loaded them: restored
 * before each of its buffers, since other clients share the board. */
typedef struct t3d_regs {
	uint32_t fg, bg, planemask, rop, zfunc, write_en, clear_z;
	uint32_t buf[5]; /* DST, SRC, Z, BUILDUP, BUILDUP2: titan3d_buffer */
} t3d_regs;

void t3d_regs_init(t3d_regs *r);

typedef struct t3d_rect {
	int x1, y1, x2, y2; /* screen coordinates, x2/y2 exclusive */
} t3d_rect;

typedef struct t3d_target {
	int quad[TITAN3D_BUFFER_COUNT]; /* board quadrant per buffer, -1: none */
	int ox, oy;                     /* window origin on the screen */
	t3d_rect extent;                /* the window's inside, on the quadrant */
	/* with a window Id (>= 1) the board clips to the window (§4.4);
	 * else each packet is drawn once per clip box, clipped */
	int wid;
	/* the window's 12-bit pseudo-colour table (§4.2, PseudoColorWindow),
	 * -1 when off: loaded into the Id's attribute entry, or written into
	 * PSEUDO_WID polygons where the board cannot see the Id */
	int pseudo;
	const t3d_rect *boxes;
	int nboxes;
	bool swapped;      /* data words in the other byte order */
	bool allow_dma_read;
} t3d_target;

/* Where a DMA_READ wrote into the data buffer (copied back for SHM). */
typedef struct t3d_span {
	uint32_t offset, bytes;
} t3d_span;

typedef struct t3d_reloc {
	tb_cmdbuf out;          /* the board's buffer; data = client's + extras */
	uint32_t *src_offset;   /* per output packet: client byte offset */
	size_t nout, out_cap;
	t3d_span *reads;
	size_t nreads, reads_cap;
	bool tables_loaded; /* the buffer has TABLE_LOAD packets */
	/* the first refused packet */
	uint32_t err_offset;
	char err[192];
} t3d_reloc;

void t3d_reloc_init(t3d_reloc *r);
void t3d_reloc_fini(t3d_reloc *r);

/* Checks and rewrites cmd (ncmd words, already in host order) with its
 * data (ndata bytes, copied) for target t, starting from the registers in
 * regs (updated to the client's state after the last packet accepted).
 * Returns false at the first packet it refuses (err, err_offset set); the
 * packets before it are in r->out and should still run. */
bool t3d_reloc_run(t3d_reloc *r, const t3d_target *t, t3d_regs *regs,
		   const uint32_t *cmd, size_t ncmd, const void *data,
		   size_t ndata);

/* Bytes of entries a TABLE_LOAD of kind and slot reads. */
size_t t3d_table_bytes(uint32_t kind, uint32_t slot);

/* The client byte offset of the output packet the board refused. */
uint32_t t3d_reloc_client_offset(const t3d_reloc *r, uint32_t out_index);

#endif

/*
 * Packet builders: a growable command buffer and data buffer pair, the
 * system-memory side of §3 ("a scene is constructed by generating a
 * sequence of instructions stored in a command buffer"). Used by the DDX,
 * the TITAN-3D client library and the tests. Builders never fail silently:
 * allocation failure aborts with a message (the host is out of memory).
 */
#ifndef TITAN_CMDBUF_H
#define TITAN_CMDBUF_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "titan/board.h"

typedef struct tb_linfn {
	int64_t a, b, c; /* f(x, y) = (a*x + b*y + c) >> frac */
} tb_linfn;

typedef struct tb_cmdbuf {
	uint32_t *cmd;
	size_t ncmd, cmd_cap;     /* words */
	uint8_t *data;
	size_t ndata, data_cap;   /* bytes */
	/* tb_emit_span: the SPANS packet it may extend (its header's word
	 * offset), valid while it is still the buffer's last packet
	 * (ncmd == span_end) */
	size_t span_hdr, span_end;
	size_t line_hdr, line_end; /* the same for tb_emit_line_join */
	size_t fill_hdr, fill_end; /* and for tb_emit_fill_rect_join */
	size_t reg_hdr, reg_end;   /* and for tb_emit_reg_join */
	size_t pat_hdr, pat_end;   /* and for tb_emit_pattern_join */
} tb_cmdbuf;

void tb_cmdbuf_init(tb_cmdbuf *cb);
void tb_cmdbuf_fini(tb_cmdbuf *cb);
void tb_cmdbuf_reset(tb_cmdbuf *cb);
/* Submits and resets; returns tb_submit's result. */
bool tb_cmdbuf_flush(tb_cmdbuf *cb, tb_board *board, tb_status *status);
/* Hands cb's buffers to the board's engine thread and gives cb an empty
 * pair (double buffering, §3): returns at once unless the board still
 * holds two buffers. Errors come later from tb_queue_errors; DMA reads
 * into a queued data buffer are not seen by the caller. Every other
 * board call waits for the queued buffers first. */
bool tb_cmdbuf_queue(tb_cmdbuf *cb, tb_board *board);
/* tb_cmdbuf_queue when the board is idle and cb holds more than it would
 * run on the caller's thread: cb goes to the engine thread (true, cb
 * empty); otherwise nothing happens (false). Never waits. A host that
 * offers its buffer as it goes (after each request, say) keeps the board
 * running beside it instead of handing it everything at a read-back and
 * waiting for all of it. */
bool tb_cmdbuf_offer(tb_cmdbuf *cb, tb_board *board);

/* Appends n bytes to the data buffer (4-byte aligned); returns the offset
 * and, in *ptr, where to write them (valid until the next append). */
uint32_t tb_data_alloc(tb_cmdbuf *cb, size_t n, void **ptr);
uint32_t tb_data_append(tb_cmdbuf *cb, const void *src, size_t n);

/* One builder per opcode; each appends exactly one packet. */
/* A NOP of len words (1..65535, the IOPs skip it): padding. */
void tb_emit_nop(tb_cmdbuf *cb, uint32_t len);
void tb_emit_reg(tb_cmdbuf *cb, enum tb_reg reg, uint32_t value);
/* The same pair added to the buffer's last packet when that is a LOAD_REG
 * packet of tb_emit_reg_join's: a burst of register loads costs the board
 * one packet. */
void tb_emit_reg_join(tb_cmdbuf *cb, enum tb_reg reg, uint32_t value);
void tb_emit_fill_rect(tb_cmdbuf *cb, int x, int y, int w, int h);
/* The same rectangle added to the buffer's last packet when that is a
 * FILL_RECT list (TB_FILL_LIST) with room, else as a new list of one:
 * consecutive rectangles cost the board one instruction. */
void tb_emit_fill_rect_join(tb_cmdbuf *cb, int x, int y, int w, int h);
/* n spans of (x, y, w) triples */
void tb_emit_spans(tb_cmdbuf *cb, const int32_t *xyw, uint32_t n);
/* One span, added to the buffer's last packet when that is a SPANS packet
 * with room (so consecutive small fills cost the board one packet); the
 * same pixels as a FILL_RECT of height 1 in FG. */
void tb_emit_span(tb_cmdbuf *cb, int x, int y, int w);
/* n spans of one pixel from (x, y) down: a short vertical line, the same
 * as n tb_emit_span calls in one reservation. */
void tb_emit_span_column(tb_cmdbuf *cb, int x, int y, int n);
void tb_emit_line(tb_cmdbuf *cb, uint32_t flags, int x, int y, uint32_t count,
		  int32_t a, int32_t b, int32_t c);
/* The same line added to the buffer's last packet when that is a LINE
 * list (TB_LINE_LIST) with room, else as a new list of one: consecutive
 * lines cost the board one instruction. */
void tb_emit_line_join(tb_cmdbuf *cb, uint32_t flags, int x, int y,
		       uint32_t count, int32_t a, int32_t b, int32_t c);
void tb_emit_polygon(tb_cmdbuf *cb, uint32_t flags, int x, int y, int w,
		     int h, const tb_linfn *edges, int nedges,
		     const tb_linfn *r, const tb_linfn *g, const tb_linfn *b,
		     const tb_linfn *z);
/* ISA version 2: the TB_POLY_EXT layout with a mode word and the alpha
 * function a (NULL: zero). */
void tb_emit_polygon_ext(tb_cmdbuf *cb, uint32_t flags, uint32_t mode,
			 int x, int y, int w, int h, const tb_linfn *edges,
			 int nedges, const tb_linfn *r, const tb_linfn *g,
			 const tb_linfn *b, const tb_linfn *z,
			 const tb_linfn *a);
void tb_emit_bitmap(tb_cmdbuf *cb, uint32_t flags, int x, int y, int w, int h,
		    uint32_t offset, uint32_t stride, uint32_t bitx);
void tb_emit_copy_area(tb_cmdbuf *cb, int sx, int sy, int dx, int dy, int w,
		       int h);
void tb_emit_dma(tb_cmdbuf *cb, enum tb_opcode op, enum tb_dma_format fmt,
		 int x, int y, int w, int h, uint32_t offset, uint32_t stride);
void tb_emit_clear(tb_cmdbuf *cb, uint32_t flags, int x, int y, int w, int h);
void tb_emit_fence(tb_cmdbuf *cb, uint32_t seq);
/* ISA version 2: a compute phase over a rectangle (titan/isa.h). */
void tb_emit_compute(tb_cmdbuf *cb, enum tb_compute_op op, int x, int y,
		     int w, int h, enum tb_compute_src src, uint32_t a0,
		     uint32_t a1, uint32_t arg);
/* ISA version 2: a table's entries at offset in the data buffer (0 for
 * the generated TB_TABLE_XY2) into quadrant quad at x, y. */
void tb_emit_table_load(tb_cmdbuf *cb, enum tb_table_kind kind,
			uint32_t slot, int quad, int x, int y, uint32_t offset);
void tb_emit_pattern(tb_cmdbuf *cb, enum tb_pattern_style style, int x,
		     int y, int w, int h, uint32_t slot, uint32_t ox,
		     uint32_t oy, uint32_t rx, uint32_t ry);
/* The same rectangle added to the buffer's last packet when that is a
 * PATTERN list (TB_PATTERN_LIST) of the same style, array, offset and
 * repeat count with room, else as a new list of one. */
void tb_emit_pattern_join(tb_cmdbuf *cb, enum tb_pattern_style style, int x,
			  int y, int w, int h, uint32_t slot, uint32_t ox,
			  uint32_t oy, uint32_t rx, uint32_t ry);
void tb_emit_ramdac_store(tb_cmdbuf *cb, int channel, int table, int index,
			  uint32_t value);
void tb_emit_wid_select(tb_cmdbuf *cb, int wid, int table);
/* A whole window-Id attribute entry (TB_VIDEO_WID_ATTR). */
void tb_emit_wid_attr(tb_cmdbuf *cb, int wid, int table,
		      enum tb_pixel_format format, int byte, int buffer);
/* Window Id wid's 12-bit pseudo-colour register (§4.2): on with table
 * 0..15, or off; read by PSEUDO_WID polygons. */
void tb_emit_wid_pseudo(tb_cmdbuf *cb, int wid, bool on, int table);
void tb_emit_post_copy(tb_cmdbuf *cb, int sx, int sy, int dx, int dy, int w,
		       int h);

/* ISA version 2: one POLYLINE segment as the host sets it up (§4.1):
 * bounding box, normalised distance function, perpendicular endpoint
 * functions, colour and depth along the line. */
typedef struct tb_line_seg {
	int x, y, w, h;
	tb_linfn d, p0, p1, r, g, b, z;
} tb_line_seg;
/* The segment between pixel centres (x0, y0) and (x1, y1), both drawn,
 * colours rgb0 -> rgb1 (0..255) and depths z0 -> z1 along it; the box is
 * the endpoints' extent grown by 'grow' pixels (half the width, plus the
 * filter radius for AA), cut to the quadrant. */
void tb_line_setup(tb_line_seg *s, int x0, int y0, int x1, int y1,
		   double grow, const int rgb0[3], const int rgb1[3],
		   uint32_t z0, uint32_t z1);
/* A polygon edge for OUTLINE: the edge p -> q of a convex polygon whose
 * previous vertex is o and next is r, interior on the left of p -> q as
 * tb_edge_through has it (d positive inside, p0, p1 the adjacent edges o
 * -> p and q -> r); the box grown by 'grow'. */
void tb_outline_setup(tb_line_seg *s, const int o[2], const int p[2],
		      const int q[2], const int r[2], double grow,
		      const int rgb[3], uint32_t z);
void tb_emit_polyline(tb_cmdbuf *cb, uint32_t flags, uint32_t style,
		      uint32_t filter, const tb_line_seg *segs, uint32_t n);

/* ISA version 2: a SPHERE packet's fields (§4.3) and the host's setup of
 * a sphere of centre (cx, cy), radius r >= 1 pixel, centre depth zc and
 * depth radius zr (z = zc - N_z zr), unit light and half-way vectors l, h
 * (the terms are N.l and N.h with N = ((x - cx) / r, (y - cy) / r, N_z)),
 * diffuse and specular shading tables 0..15; the box is the disc's. */
typedef struct tb_sphere {
	int x, y, w, h;
	uint64_t k;
	tb_linfn s, zc, nl, nh;
	uint32_t zr;
	int32_t nlz, nhz;
	uint32_t colour, slots;
} tb_sphere;
void tb_sphere_setup(tb_sphere *sp, double cx, double cy, double r,
		     uint32_t zc, uint32_t zr, const double l[3],
		     const double h[3], uint32_t colour, int diffuse,
		     int specular);
void tb_emit_sphere(tb_cmdbuf *cb, uint32_t flags, const tb_sphere *sp);

/* Host-side setup helpers (the "pipeline code" of §5): the edge function
 * through two points, positive on the left of p0->p1 in screen space
 * (y down), and the linear function interpolating v0..v2 (already scaled
 * by 1<<frac) over a triangle. */
tb_linfn tb_edge_through(int x0, int y0, int x1, int y1);
tb_linfn tb_plane_through(const int xy[3][2], const int64_t v[3]);

/* ISA version 3: a RENDER composite (TB_OP_COMPOSITE, titan/isa.h) of
 * rectangle x, y, w, h of DST_QUAD in format dfmt, operands src and mask
 * (mask NULL: none; ca: its component alpha). cmdbuf_composite.c. */
typedef struct tb_cmp_image {
	enum tb_cmp_kind kind;
	enum tb_cmp_format fmt;
	bool repeat;
	uint32_t a0, a1; /* SOLID: pixel, 0; DATA: offset, stride; QUAD: x, y */
	int w, h;        /* the image's size (SOLID: 0, 0) */
	int32_t ox, oy;  /* the image pixel under the rectangle's corner */
} tb_cmp_image;
void tb_emit_composite(tb_cmdbuf *cb, enum tb_render_op op, int x, int y,
		       int w, int h, enum tb_cmp_format dfmt,
		       const tb_cmp_image *src, const tb_cmp_image *mask,
		       bool ca);
/* pixman's reduction of an operator when the source (source and mask)
 * or the destination is opaque (formats without alpha, solids of alpha
 * 0xffff): the same pixels, except for Saturate, which pixman computes
 * in floating point only when it is not reduced; a host that wants
 * pixman's pixels reduces before it emits. */
enum tb_render_op tb_composite_reduce(enum tb_render_op op, bool src_opaque,
				      bool dst_opaque);

#endif

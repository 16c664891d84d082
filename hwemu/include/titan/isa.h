/*
 * The board's instruction set (§3: "twenty compact high level graphics
 * instructions"), shared by the board, the DDX and the TITAN-3D client
 * library. docs/isa.md is the prose reference for every layout here.
 *
 * A packet is a header word followed by parameter words:
 *   header = opcode (bits 0-7) | flags (bits 8-15) | length (bits 16-31)
 * where length counts every word of the packet, header included.
 * Pixel data never sits in a packet: DMA and bitmap packets name a byte
 * offset and length in the separate data buffer (§3, "decoupling of
 * command and data buffers").
 *
 * Coordinates are quadrant-relative pixel addresses, 0 <= x < 1280,
 * 0 <= y < 1024; the quadrant is chosen by the DST_QUAD / SRC_QUAD / Z_QUAD
 * registers. Rectangles are x, y, w, h with w, h >= 0.
 */
#ifndef TITAN_ISA_H
#define TITAN_ISA_H

#include <stdint.h>

#define TB_QUAD_W 1280
#define TB_QUAD_H 1024
#define TB_IPE_COLS 5 /* x mod 5 */
#define TB_IPE_ROWS 4 /* y mod 4 */
#define TB_NUM_IPES (TB_IPE_COLS * TB_IPE_ROWS)
#define TB_NUM_IOPS 4 /* one per scan-line interleave (y mod 4) */
#define TB_NUM_WIDS 16 /* 4-bit tag: window Id */
#define TB_NUM_CMAPS 5 /* colormap tables per RAMDAC */
#define TB_TAG_MASK 0xfu

#define TB_HDR(op, flags, len) \
	((uint32_t)(op) | ((uint32_t)(flags) << 8) | ((uint32_t)(len) << 16))
#define TB_HDR_OP(h) ((h) & 0xffu)
#define TB_HDR_FLAGS(h) (((h) >> 8) & 0xffu)
#define TB_HDR_LEN(h) ((h) >> 16)

/* Opcodes. 0x00-0x13 are the twenty; unassigned ones are rejected. */
enum tb_opcode {
	TB_OP_NOP = 0x00,
	TB_OP_LOAD_REG = 0x01,  /* (reg, value) pairs */
	TB_OP_FILL_RECT = 0x02, /* x, y, w, h */
	TB_OP_SPANS = 0x03,     /* n, then n * (x, y, w) */
	TB_OP_LINE = 0x04,      /* staircase scan of an edge function */
	TB_OP_TRIANGLE = 0x05,  /* bbox + 3 edges + r, g, b, z */
	TB_OP_QUAD = 0x06,      /* bbox + 4 edges + r, g, b, z */
	TB_OP_BITMAP = 0x07,    /* stippled / opaque stippled bitmap */
	TB_OP_COPY_AREA = 0x08, /* area copy inside pixel memory */
	TB_OP_DMA_WRITE = 0x09, /* system memory -> pixel memory */
	TB_OP_DMA_READ = 0x0a,  /* pixel memory -> system memory */
	TB_OP_CLEAR = 0x0b,     /* colour and/or depth over a rectangle */
	TB_OP_FENCE = 0x0c,     /* sequence number */
	TB_OP_VIDEO = 0x0d,     /* RAMDAC / timing generator control */
	/* reserved for later issues: TABLE_LOAD, SPHERE, COMPUTE, ... */
	TB_OP_TABLE_LOAD = 0x0e,
	TB_OP_SPHERE = 0x0f,
	TB_OP_COMPUTE = 0x10,
	TB_OP_POLYLINE = 0x11,
	TB_OP_PATTERN = 0x12,
	TB_OP_DIAG = 0x13,
	TB_OP_COMPOSITE = 0x14, /* ISA 3: RENDER compositing (below) */
	TB_OP_COUNT = 0x15
};

/* Registers loaded by TB_OP_LOAD_REG. */
enum tb_reg {
	TB_REG_FG = 0,         /* foreground colour (32-bit pixel) */
	TB_REG_BG = 1,         /* background colour */
	TB_REG_PLANEMASK = 2,  /* 32-bit plane mask */
	TB_REG_ROP = 3,        /* 0..15, X11 GXclear..GXset numbering */
	TB_REG_ZFUNC = 4,      /* enum tb_zfunc */
	TB_REG_CLIP_MODE = 5,  /* enum tb_clip_mode */
	TB_REG_WINDOW_ID = 6,  /* registered destination window Id (0..15) */
	TB_REG_SRC_ID = 7,     /* source window Id for area-copy masking */
	TB_REG_WRITE_EN = 8,   /* TB_WE_* bits */
	TB_REG_DST_QUAD = 9,   /* logical quadrant drawn into */
	TB_REG_SRC_QUAD = 10,  /* logical quadrant copied/read from */
	TB_REG_Z_QUAD = 11,    /* logical quadrant holding z */
	TB_REG_TAG = 12,       /* tag value written when TB_WE_TAG is set */
	TB_REG_CLEAR_Z = 13,   /* depth written by TB_OP_CLEAR */
	/* ISA version 2 */
	TB_REG_BUILDUP_QUAD = 14, /* image buildup quadrant (§3.2, §4.7) */
	TB_REG_BUILDUP2_QUAD = 15, /* its second word: MAC channels b, a */
	TB_REG_COUNT = 16
};

/* X11 GC function numbering. */
enum tb_rop {
	TB_ROP_CLEAR = 0, TB_ROP_AND, TB_ROP_AND_REVERSE, TB_ROP_COPY,
	TB_ROP_AND_INVERTED, TB_ROP_NOOP, TB_ROP_XOR, TB_ROP_OR,
	TB_ROP_NOR, TB_ROP_EQUIV, TB_ROP_INVERT, TB_ROP_OR_REVERSE,
	TB_ROP_COPY_INVERTED, TB_ROP_OR_INVERTED, TB_ROP_NAND, TB_ROP_SET
};

/* Visibility test: new z compared with stored z. */
enum tb_zfunc {
	TB_Z_ALWAYS = 0, TB_Z_NEVER, TB_Z_LESS, TB_Z_LEQUAL,
	TB_Z_EQUAL, TB_Z_GEQUAL, TB_Z_GREATER, TB_Z_NOTEQUAL, TB_Z_COUNT
};

/* Clip mask (§4.4). */
enum tb_clip_mode {
	TB_CLIP_NONE = 0,    /* every pixel in the bounding box may be written */
	TB_CLIP_DST = 1,     /* destination tag must equal WINDOW_ID */
	TB_CLIP_SRC = 2,     /* (area copy) source tag must equal SRC_ID */
	TB_CLIP_BOTH = 3     /* both tests */
};

/* Write enables. */
#define TB_WE_DATA 0x1u /* 32 data bits */
#define TB_WE_TAG 0x2u  /* 4-bit tag written from TB_REG_TAG */
#define TB_WE_Z 0x4u    /* depth written to the Z quadrant */

/* TB_OP_FILL_RECT: x, y, w, h, the rectangle in FG. Flag LIST, a list of
 * rectangles in one packet (the X server's PolyFillRectangle: one
 * instruction's setup, register state and quadrant binding for many):
 *   n             rectangles, >= 1
 *   n * (x, y, w, h)
 * 2 + 4n words; the same pixels as n FILL_RECT packets in order; one
 * rectangle beyond the quadrant rejects the packet undrawn. */
#define TB_FILL_LIST 0x01u
#define TB_FILL_LIST_WORDS(n) (2u + 4u * (n))

/* TB_OP_LINE: words after header:
 *   x, y          first pixel
 *   count         number of pixels (>= 0)
 *   A, B, C       edge function f = A*x + B*y + C as int32, int32, int32
 *                 (C is f at the first pixel; A, B are its increments)
 * flags: TB_LINE_XNEG, TB_LINE_YNEG step directions, TB_LINE_YMAJOR,
 *   TB_LINE_STEP_ON_ZERO: minor step when f >= 0 rather than f > 0.
 * Staircase scan (§2.2): after each pixel, step the major axis and add its
 * increment; if f then calls for it, step the minor axis and add that one.
 * Precisely, with f = C at the first pixel (x, y), for each further pixel:
 *   x-major: x += sx; f += A; if (f > 0 || (STEP_ON_ZERO && f == 0))
 *            { y += sy; f += B; }
 *   y-major: y += sy; f += B; if (same test) { x += sx; f += A; }
 * sx, sy = -1 with XNEG / YNEG, else +1. A and B are added as given
 * whatever the direction (the host folds the signs in), so a Bresenham
 * loop "e += e1; if (e >= 0) { minor step; e += e3; }" is C = e,
 * major increment = e1, minor increment = e3, STEP_ON_ZERO. A line any of
 * whose pixels leaves the quadrant is rejected (TB_ERR_COORD) undrawn. */
#define TB_LINE_XNEG 0x01u
#define TB_LINE_YNEG 0x02u
#define TB_LINE_YMAJOR 0x04u
#define TB_LINE_STEP_ON_ZERO 0x08u
#define TB_LINE_WORDS 7
/* ISA 2: flag LIST, a list of lines in one packet (the X server's
 * PolySegment / PolyLine: one instruction's setup for many lines):
 *   n             lines, >= 1
 *   n * (flags, x, y, count, A, B, C)   each line as above, its own flags
 *                 (XNEG, YNEG, YMAJOR, STEP_ON_ZERO only)
 * 2 + 7n words; drawn in order, the same pixels as n LINE packets; one
 * line leaving the quadrant rejects the packet undrawn. */
#define TB_LINE_LIST 0x10u
#define TB_LINE_LIST_WORDS(n) (2u + 7u * (n))
/* A list line's flags word may also carry a line style (§4.4: "line
 * style ... table oriented"), the X server's dashes: with STYLE, pixel k
 * of the line (k = 0 at x, y) reads word i = (phase + k) % repeat of
 * pattern array slot, P[i / 32][i % 32] (the array as a sequence of 1024
 * words), and is drawn in FG where that word is not 0; elsewhere in BG
 * with STYLE_DOUBLE, or not at all. Slot 0..7 in bits 8-10, phase in bits
 * 11-20, repeat - 1 in bits 21-30 (repeat 1..1024, phase < repeat). */
#define TB_LINE_STYLE 0x20u
#define TB_LINE_STYLE_DOUBLE 0x40u
#define TB_LINE_STYLE_BITS(slot, phase, repeat) \
	(TB_LINE_STYLE | (uint32_t)(slot) << 8 | (uint32_t)(phase) << 11 | \
	 ((uint32_t)(repeat) - 1u) << 21)
#define TB_LINE_STYLE_SLOT(f) (((f) >> 8) & 7u)
#define TB_LINE_STYLE_PHASE(f) (((f) >> 11) & 1023u)
#define TB_LINE_STYLE_REPEAT(f) ((((f) >> 21) & 1023u) + 1u)

/* A linear function f(x, y) = (A*x + B*y + C) >> frac as three int64s,
 * each sent low word first. Edges use frac 0; colours 16 (8.16 value
 * clamped to 0..255); z uses 16 (32-bit z clamped to 0..0xffffffff). */
#define TB_LINFN_WORDS 6
#define TB_COLOR_FRAC 16
#define TB_Z_FRAC 16

/* TB_OP_TRIANGLE / TB_OP_QUAD: words after header:
 *   x, y, w, h                  bounding box
 *   edge[n] (n = 3 or 4)         linear functions, frac 0
 *   r, g, b, z                  linear functions (flat shading: A = B = 0)
 * flags: TB_POLY_ON_EDGE_k: pixels 'on' edge k (f == 0) are drawn;
 *   a pixel is drawn when every edge is 'in' (f > 0) or drawable 'on'. */
#define TB_POLY_ON_EDGE(k) (1u << (k))
/* packet length, header included like the other *_WORDS: 47 / 53 */
#define TB_POLY_WORDS(nedges) (5 + ((nedges) + 4) * TB_LINFN_WORDS)

/* ISA version 2: general attribute functions (§4.2, §4.6). With flag
 * TB_POLY_EXT the packet is
 *   x, y, w, h, mode, edge[n], r, g, b, z, a
 * (a: alpha / transmission, 8.16 like a colour), and the mode word says
 * how the draw_compute stage turns the attributes into a pixel:
 *   bits 0-1 shading: RGB (r, g, b as in ISA 1), PSEUDO (the r function's
 *            value >> 12, clamped 0..4095, indexes pseudo-colour table
 *            bits 4-7), TEXTURE (r, g, b evaluate u*q, v*q and q: the
 *            texel at u = U * INV[Q] >> 24, v = V * INV[Q] >> 24 with
 *            U, V, Q the values >> 12, Q clamped 1..4095, U, V clamped
 *            0..2^20 - 1, wrapped to the texture's size; texture slot in
 *            bits 8-10, INV the inverse table), LOOKUP2D (u = r >> 16,
 *            v = g >> 16 clamped 0..255 index the 2D lookup table at
 *            v << 8 | u)
 *   bit 12   ALPHA: the a function's 8-bit value is written to bits 24-31
 *            (texture: the texel's own bits 24-31 are kept without it)
 */
#define TB_POLY_EXT 0x80u
#define TB_POLY_EXT_WORDS(nedges) (6 + ((nedges) + 5) * TB_LINFN_WORDS)
enum tb_shade_mode {
	TB_SHADE_RGB = 0,
	TB_SHADE_PSEUDO = 1,
	TB_SHADE_TEXTURE = 2,
	TB_SHADE_LOOKUP2D = 3
};
#define TB_POLY_MODE_SHADE(m) ((m) & 3u)
#define TB_POLY_MODE_PSEUDO_TABLE(t) ((uint32_t)(t) << 4)  /* 0..15 */
#define TB_POLY_MODE_TEXTURE_SLOT(t) ((uint32_t)(t) << 8)  /* 0..7 */
#define TB_POLY_MODE_ALPHA 0x1000u
/* bit 2 ON_FG (§4.2): pixels 'on' an edge (f == 0 with its ON flag) are
 * drawn in FG, the 'in' ones shaded; bit 11 UV_OUT (§4.6, summed-area
 * texture): TEXTURE mode writes the perspective-divided u, v (U * INV[Q]
 * >> 24, V * INV[Q] >> 24, each clamped to 0..65535) as u | v << 16
 * instead of sampling, for the host to read back and filter */
#define TB_POLY_MODE_ON_FG 0x4u
/* bit 3 OVER (§4.5, an interpolated source): the shaded pixel, with its
 * alpha (ALPHA), is composited over the destination (Porter-Duff OVER)
 * where it passes the clip mask and visibility test */
#define TB_POLY_MODE_OVER 0x8u
#define TB_POLY_MODE_UV_OUT 0x800u
/* bits 13-15: the multi-pass draw-phase operator (§4.7, §4.9, §4.10),
 * applied where the pixel passes the clip mask and visibility test:
 *   COUNT_INC / COUNT_DEC  the depth count (bits 24-31, a signed 8-bit
 *                          count) + 1 / - 1; nothing else is written
 *   CSG_TOGGLE             the CSG flag (bit 24) inverted; nothing else
 *   PEEL                   also requires z > the BUILDUP_QUAD word (the
 *                          depth of the layer found by the previous draw
 *                          phase); then written as usual */
enum tb_pass_op {
	TB_PASS_NONE = 0,
	TB_PASS_COUNT_INC = 1,
	TB_PASS_COUNT_DEC = 2,
	TB_PASS_CSG_TOGGLE = 3,
	TB_PASS_PEEL = 4,
	TB_PASS_COUNT = 5
};
#define TB_POLY_MODE_PASS(op) ((uint32_t)(op) << 13)
#define TB_POLY_MODE_PASS_OF(m) (((m) >> 13) & 7u)
/* bit 16 PSEUDO_WID (§4.2, "sixteen unique color tables that are selected
 * on a per window basis"): with PSEUDO, the table is the one the window-Id
 * attribute entry of the WINDOW_ID register names (TB_VIDEO_WID_PSEUDO),
 * not bits 4-7 (which must be 0); TB_ERR_TABLE when that entry has 12-bit
 * pseudo colour off or its table is not loaded */
#define TB_POLY_MODE_PSEUDO_WID 0x10000u
#define TB_POLY_MODE_MASK 0x1ffffu
#define TB_INV_FRAC 24 /* inverse table entry i holds 2^24 / i */

/* TB_OP_BITMAP: words after header:
 *   x, y, w, h          destination rectangle
 *   offset              byte offset of the first source row in the data buffer
 *   stride              bytes per source row
 *   bitx                bit index of the first source pixel in each row
 * flags: TB_BITMAP_OPAQUE (0 bits draw BG), TB_BITMAP_MSB_FIRST. */
#define TB_BITMAP_OPAQUE 0x01u
#define TB_BITMAP_MSB_FIRST 0x02u
#define TB_BITMAP_WORDS 8

/* TB_OP_COPY_AREA: words after header: sx, sy, dx, dy, w, h.
 * Source is SRC_QUAD, destination DST_QUAD; any overlap is correct. */
#define TB_COPY_WORDS 7

/* TB_OP_DMA_WRITE / TB_OP_DMA_READ: words after header:
 *   x, y, w, h, offset, stride(bytes)
 * flags: format, enum tb_dma_format. 3D physical ignores x, y, w, h but
 * for w = number of points (h must be 1): each point is x|y<<16, z, rgba. */
enum tb_dma_format {
	TB_DMA_2D_UNPACKED = 0, /* 32-bit word per pixel, rgba */
	TB_DMA_2D_PACKED8 = 1,  /* 8-bit per pixel, 4 per word */
	TB_DMA_2D_PACKED1 = 2,  /* 1 bit per pixel (LSB first), FG/BG */
	TB_DMA_3D_VIRTUAL = 3,  /* 64 bits per pixel: z, rgba */
	TB_DMA_3D_PHYSICAL = 4, /* 96 bits per pixel: xy, z, rgba */
	TB_DMA_FORMAT_COUNT = 5
};
#define TB_DMA_WORDS 7

/* TB_OP_CLEAR: x, y, w, h; flags TB_CLEAR_COLOR (writes BG with WRITE_EN
 * data/tag honoured, no rop) and/or TB_CLEAR_DEPTH (writes CLEAR_Z). */
#define TB_CLEAR_COLOR 0x01u
#define TB_CLEAR_DEPTH 0x02u
#define TB_CLEAR_WORDS 5

/* TB_OP_FENCE: seq. */
#define TB_FENCE_WORDS 2

/* TB_OP_VIDEO: sub-operation in flags.
 *   TB_VIDEO_RAMDAC_STORE: channel(0..2), table(0..4), index(0..255), value
 *   TB_VIDEO_WID_SELECT:   wid(0..15), table(0..4)
 *   TB_VIDEO_POST_COPY:    sx, sy, dx, dy, w, h   (SRC_QUAD -> display 0)
 *   TB_VIDEO_REFRESH_RATE: millihertz
 *   TB_VIDEO_WID_ATTR:     wid(0..15), table(0..4), format (tb_pixel_format),
 *                          byte(0..3), display buffer(0..3)   (§3, §4.4)
 *   TB_VIDEO_WID_PSEUDO:   wid(0..15), on(0..1), pseudo-colour table(0..15):
 *                          the entry's 12-bit pseudo-colour register (§4.2),
 *                          read by PSEUDO_WID polygons; WID_ATTR leaves it */
enum tb_video_op {
	TB_VIDEO_RAMDAC_STORE = 0,
	TB_VIDEO_WID_SELECT = 1,
	TB_VIDEO_POST_COPY = 2,
	TB_VIDEO_REFRESH_RATE = 3,
	TB_VIDEO_WID_ATTR = 4,
	TB_VIDEO_WID_PSEUDO = 5,
	TB_VIDEO_OP_COUNT = 6
};

/* The window-Id attribute table's pixel formats: how the RAMDACs read a
 * display word whose tag is that Id. RGB24: each channel's byte indexes
 * its own RAMDAC; INDEX8: one byte (the entry's byte, 0 = bits 0-7)
 * indexes all three, a pseudo-colour pixel. */
enum tb_pixel_format {
	TB_PIXFMT_RGB24 = 0,
	TB_PIXFMT_INDEX8 = 1,
	TB_PIXFMT_COUNT = 2
};
#define TB_NUM_DISPLAY_BUFFERS 4 /* display quadrants with 1M VRAM (§3.2) */
/* WID_ATTR's display-buffer word: bits 0-1 the buffer both eyes (or, in
 * the stereo video mode, the left eye) read; with TB_WID_STEREO, bits 2-3
 * the right eye's buffer (§3: "stereo display modes") */
#define TB_WID_STEREO 0x10u
#define TB_WID_BUFFERS(left, right) \
	((uint32_t)(left) | (uint32_t)(right) << 2 | TB_WID_STEREO)

/* ---- ISA version 2: tables in pixel memory (§3.2, §4.1-§4.6) ----
 *
 * A table is addressed inside a quadrant: its entries occupy a footprint
 * of W x H words from an origin (x, y) of a TB_QUAD_TABLE (or, for
 * texture, TB_QUAD_TEXTURE) quadrant, entry i at (x + i % W, y + i / W),
 * so several tables share one quadrant. The board keeps a directory of
 * loaded tables (kind, slot -> quadrant, origin); an instruction that
 * reads a table not loaded is rejected (TB_ERR_TABLE).
 *
 * TB_OP_TABLE_LOAD: flags = kind; words after header:
 *   slot, quad, x, y, offset
 * The kind's entries (one 32-bit host-order word each, row by row of the
 * footprint) are read from the data buffer at offset and written to the
 * quadrant; each must fit the kind's entry width. TB_TABLE_XY2 is not
 * read from the data buffer (offset must be 0): the IPEs compute
 * x*x + y*y of every pixel address of the quadrant with their MAC
 * (origin 0, 0, the whole quadrant). */
enum tb_table_kind {
	TB_TABLE_INVERSE = 0,   /* 4096 x 32: 1/q for perspective (§4.6) */
	TB_TABLE_SQRT = 1,      /* 4096 x 16: square root (§4.3) */
	TB_TABLE_XY2 = 2,       /* the quadrant: x^2 + y^2 (§4.3) */
	TB_TABLE_POWER = 3,     /* 4096 x 16: power, specular (§3.2) */
	TB_TABLE_DEPTHCUE = 4,  /* 65536 x 8: z high byte, distance low (§4.1) */
	TB_TABLE_SHADING = 5,   /* 16 slots of 4096 x 16 (§4.3) */
	TB_TABLE_PSEUDO = 6,    /* 16 slots of 4096 x 24 (§4.2) */
	TB_TABLE_LOOKUP2D = 7,  /* 65536 x 24: 2D lookup (§4.6) */
	TB_TABLE_PATTERN = 8,   /* 8 slots of 32 x 32 x 32 (§4.4) */
	TB_TABLE_TEXTURE = 9,   /* slot 0: 256 x 256; 1..7: 64 x 64 (§4.6) */
	TB_TABLE_KIND_COUNT = 10
};
#define TB_TABLE_SLOTS_MAX 16
#define TB_TABLE_LOAD_WORDS 6

/* TB_OP_PATTERN (§4.4 primitive patterning): flags = fill style;
 * words after header:
 *   x, y, w, h          rectangle
 *   slot                pattern array 0..7 (TB_TABLE_PATTERN)
 *   ox | oy << 16       pattern offset, 0..31 each
 *   rx | ry << 16       repeat count (pattern period), 1..32 each
 * Pixel (x, y) takes pattern word p = P[(y + oy) % ry][(x + ox) % rx]
 * (the attribute scan). TILED draws p; STIPPLED draws FG where p != 0;
 * OPAQUE_STIPPLED draws FG where p != 0 and BG elsewhere. */
enum tb_pattern_style {
	TB_PATTERN_TILED = 0,
	TB_PATTERN_STIPPLED = 1,
	TB_PATTERN_OPAQUE_STIPPLED = 2,
	TB_PATTERN_STYLE_COUNT = 3
};
#define TB_PATTERN_WORDS 8
/* PATTERN list: flags = style | TB_PATTERN_LIST; words after header:
 *   n                   rectangles, n >= 1
 *   slot, ox | oy << 16, rx | ry << 16   as above, shared by all
 *   n * (x, y, w, h)
 * the same pixels as n PATTERN packets of that array, origin and repeat,
 * for one instruction (the X server's tiled and stippled PolyFillRect). */
#define TB_PATTERN_LIST 0x10u
#define TB_PATTERN_LIST_WORDS(n) (5u + 4u * (n))
#define TB_PATTERN_SLOTS 8 /* the eight 32 x 32 pattern arrays */
#define TB_PATTERN_SIZE 32

/* TB_OP_POLYLINE (ISA 2; §4.1, §4.4): depth-cued, wide, styled and
 * anti-aliased line segments; words after header:
 *   n                   segments
 *   style               0, or slot | offset << 8 | repeat << 16 with
 *                       flag STYLE (pattern array 0..7, 0..31, 1..32)
 *   filter              AA filter radius in pixels, 16.16 (0..4 << 16)
 *   n * segment:        x, y, w, h (bounding box, extended by the filter
 *                       for AA), then the linear functions
 *     d                 the normalised edge function: distance to the
 *                       centre line in pixels, 16.16 (A^2 + B^2 = 2^32)
 *     p0, p1            the perpendicular edge functions through the two
 *                       endpoints, positive towards the segment, 16.16
 *     r, g, b, z        colour (8.16) and depth (32.16) along the line
 * flags: width code bits 0-1 (0: 1 pixel, 1: 2, 2: 4), DEPTHCUE, AA,
 * AA_ALPHA (the intensity also written to bits 24-31), STYLE, COMPACT.
 * COMPACT segments (26 words, for vectors sent by the hundred thousand):
 *     x | y << 16, w | h << 16   bounding box
 *     d, p0, p1, r, g, b  A, B, C as three int32 words each, relative to
 *                         the box's corner: A (x - bx) + B (y - by) + C
 *     z                   as above (int64, 6 words) */
#define TB_POLYLINE_WIDTH(code) ((uint32_t)(code) & 3u)
#define TB_POLYLINE_DEPTHCUE 0x04u
#define TB_POLYLINE_AA 0x08u
#define TB_POLYLINE_AA_ALPHA 0x10u
#define TB_POLYLINE_STYLE 0x20u
#define TB_POLYLINE_SEG_WORDS (4 + 7 * TB_LINFN_WORDS)
#define TB_POLYLINE_WORDS(n) (4 + (n) * TB_POLYLINE_SEG_WORDS)
#define TB_POLYLINE_COMPACT 0x40u
/* OUTLINE (§4.2, Figure 11): the segment is a polygon edge; d is signed,
 * positive inside the polygon, and p0, p1 are the two adjacent edges'
 * normalised functions (positive inside) instead of perpendiculars. With
 * AA, near a corner (p = min(p0, p1)) the filter index is min(d, p)
 * where both are positive, max(-d, -p) where both are negative, |d|
 * where only d is negative, and the pixel is left to the adjacent edge
 * where only p is negative. */
#define TB_POLYLINE_OUTLINE 0x80u
/* The style word's top byte (ISA 2, §4.2: "polygon outline and line
 * drawing are identical and share the same level of functionality"): the
 * 12-bit pseudo-colour mode for lines, the colour entry r >> 12 (clamped
 * 0..4095) of a pseudo-colour table before depth cue and filter scale
 * it: PSEUDO (bit 24) with the table in bits 28-31, or PSEUDO_WID (bit 25,
 * bits 28-31 clear) with the table of WINDOW_ID's attribute entry. */
#define TB_POLYLINE_STYLE_PSEUDO (1u << 24)
#define TB_POLYLINE_STYLE_PSEUDO_WID (1u << 25)
#define TB_POLYLINE_STYLE_PSEUDO_TABLE(t) ((uint32_t)(t) << 28)
#define TB_POLYLINE_STYLE_PSEUDO_OF(style) ((style) >> 24)
#define TB_POLYLINE_CSEG_WORDS (2 + 6 * 3 + TB_LINFN_WORDS)
#define TB_POLYLINE_CWORDS(n) (4 + (n) * TB_POLYLINE_CSEG_WORDS)
/* words of one segment under the packet's flags */
#define TB_POLYLINE_SEG_WORDS_OF(flags) \
	(((flags) & TB_POLYLINE_COMPACT) ? TB_POLYLINE_CSEG_WORDS \
					 : TB_POLYLINE_SEG_WORDS)
/* TB_OP_COMPUTE (ISA 2; §2.4 compute phases, §4.5, §4.7-§4.10): an
 * operation over every pixel of a rectangle of DST_QUAD (through the clip
 * mask and plane mask); flags = operation; words after header:
 *   x, y, w, h      the rectangle (the active bounding box)
 *   src             source: TB_SRC_QUAD (SRC_QUAD at sx, sy), TB_SRC_DATA
 *                   (2D unpacked rows in the data buffer), TB_SRC_FG
 *   a0, a1          SRC_QUAD: sx, sy; DATA: offset, stride (bytes)
 *   arg             the operation's argument (below)
 * Channels are the four bytes of a pixel, alpha in bits 24-31. */
enum tb_compute_op {
	TB_COMPUTE_COMPOSITE = 0, /* Porter-Duff: arg = enum tb_pd_op */
	TB_COMPUTE_MULTIPLY = 1,  /* d = s * d / 255 (shaded texture) */
	TB_COMPUTE_ADD = 2,       /* d = min(255, s + d) (buildup add) */
	TB_COMPUTE_MAX = 3,       /* d = max(s, d) (ambient threshold) */
	TB_COMPUTE_MAC = 4,       /* buildup += arg (16-bit coefficient,
				   * 65535 = 1) * s: 16-bit channels r:g in
				   * BUILDUP_QUAD, b:a in BUILDUP2_QUAD */
	TB_COMPUTE_NORMALISE = 5, /* d = the buildup's 16-bit channels >> 8,
				   * rounded */
	TB_COMPUTE_ATTENUATE = 6, /* where the depth count (bits 24-31,
				   * signed) > 0: r, g, b *= arg / 255 */
	TB_COMPUTE_CSG_RETAIN = 7, /* pixels whose CSG flag (bit 24) is
				    * clear become BG (and CLEAR_Z in Z_QUAD
				    * with WRITE_EN Z); flags cleared */
	TB_COMPUTE_CSG_REMOVE = 8, /* the same for set flags */
	TB_COMPUTE_OP_COUNT = 9
};
enum tb_compute_src {
	TB_SRC_QUAD = 0, TB_SRC_DATA = 1, TB_SRC_FG = 2, TB_SRC_COUNT = 3
};
/* Porter-Duff operators on premultiplied 8-bit channels:
 * result = min(255, (s * Fs + d * Fd + 127) / 255) per channel. */
enum tb_pd_op {
	TB_PD_CLEAR = 0, TB_PD_SRC, TB_PD_DST, TB_PD_OVER, TB_PD_OVER_REVERSE,
	TB_PD_IN, TB_PD_IN_REVERSE, TB_PD_OUT, TB_PD_OUT_REVERSE, TB_PD_ATOP,
	TB_PD_ATOP_REVERSE, TB_PD_XOR, TB_PD_PLUS, TB_PD_COUNT
};
#define TB_COMPUTE_WORDS 9

/* TB_OP_SPHERE (ISA 2; §4.3, after Fuchs et al.): words after header:
 *   x, y, w, h      bounding box
 *   k (2 words)     uint64, 16 fractional bits: the MAC's scale of the
 *                   x^2 + y^2 table value Q
 *   s               linear function (frac 0): s - (k * Q >> 16) =
 *                   h^2 = 4096 * 2^12 * (1 - r^2 / R^2) inside
 *   zc              linear function (32.16): the depth of the centre plane
 *   zr              depth radius: z = zc - (N_z * zr >> 16)
 *   nl, nlz         diffuse term: idx = (nl + nlz * N_z) >> 16 (nl a
 *                   linear function, nlz int32)
 *   nh, nhz         specular term, the same way
 *   colour          base colour (x8r8g8b8)
 *   slots           diffuse shading table | specular table << 4
 * A pixel is in the sphere when s - (k * Q >> 16) >= 0 (Q the XY2 table at
 * its address); with SHADED or a depth test N_z = SQRT[clamp(h2 >> 12,
 * 0, 4095)] (16-bit, the square-root table); the colour is
 * c * SH[diffuse][idx_d] >> 16 (+ 255 * SH[specular][idx_s] >> 16 with
 * SPECULAR), clamped; without SHADED the base colour (a filled circle). */
#define TB_SPHERE_SHADED 0x01u
#define TB_SPHERE_SPECULAR 0x02u
#define TB_SPHERE_WORDS 36

#define TB_POLYLINE_STYLE_WORD(slot, offset, repeat) \
	((uint32_t)(slot) | (uint32_t)(offset) << 8 | (uint32_t)(repeat) << 16)

/* TB_OP_COMPOSITE (ISA version 3; §4.5 compositing, §2.3 generalized
 * alpha): X RENDER's Composite over a rectangle of DST_QUAD with pixman's
 * 8-bit arithmetic (docs/isa.md, docs/render.md). flags = operator,
 * enum tb_render_op; words after header:
 *   x, y, w, h      destination rectangle
 *   formats         bits 0-1 the destination's format (A8R8G8B8 or
 *                   X8R8G8B8: its bits 24-31 read as 0xff),
 *                   bits 8-15 the source operand, bits 16-23 the mask
 *                   operand (TB_COMPOSITE_OPERAND), bit 24 component
 *                   alpha (the mask's four channels)
 *   source          a0, a1, size, ox, oy (five words)
 *   mask            the same
 * An operand is an image of size = w | h << 16 pixels: SOLID (a0 the
 * premultiplied a8r8g8b8 value, the others 0), DATA (rows in the data
 * buffer: a0 byte offset, a1 stride in bytes) or QUAD (a rectangle of
 * SRC_QUAD at a0, a1; A8R8G8B8 / X8R8G8B8 only), read in full before the
 * packet writes. Destination pixel (x + i, y + j) reads the operand at
 * (ox + i, oy + j) (ox, oy signed): with REPEAT taken modulo the size,
 * else outside the image it is 0 (transparent). The mask operand may be
 * NONE. */
enum tb_render_op {
	TB_RENDER_CLEAR = 0, TB_RENDER_SRC, TB_RENDER_DST, TB_RENDER_OVER,
	TB_RENDER_OVER_REVERSE, TB_RENDER_IN, TB_RENDER_IN_REVERSE,
	TB_RENDER_OUT, TB_RENDER_OUT_REVERSE, TB_RENDER_ATOP,
	TB_RENDER_ATOP_REVERSE, TB_RENDER_XOR, TB_RENDER_ADD,
	TB_RENDER_SATURATE, TB_RENDER_OP_COUNT
};
enum tb_cmp_kind {
	TB_CMP_NONE = 0, TB_CMP_SOLID = 1, TB_CMP_DATA = 2, TB_CMP_QUAD = 3
};
enum tb_cmp_format {
	TB_CFMT_A8R8G8B8 = 0, /* 32 bits, alpha in bits 24-31 */
	TB_CFMT_X8R8G8B8 = 1, /* 32 bits, alpha 0xff */
	TB_CFMT_A8 = 2,       /* 8 bits: alpha only */
	TB_CFMT_A1 = 3,       /* 1 bit, LSB first: alpha 0 or 0xff */
	TB_CFMT_COUNT = 4
};
#define TB_CMP_REPEAT 0x20u
#define TB_COMPOSITE_OPERAND(kind, fmt, repeat) \
	((uint32_t)(kind) | (uint32_t)(fmt) << 2 | ((repeat) ? TB_CMP_REPEAT : 0))
#define TB_COMPOSITE_FORMATS(dst, src, mask, ca) \
	((uint32_t)(dst) | (uint32_t)(src) << 8 | (uint32_t)(mask) << 16 | \
	 ((ca) ? 1u << 24 : 0))
#define TB_COMPOSITE_CA (1u << 24)
#define TB_COMPOSITE_WORDS 16

#endif

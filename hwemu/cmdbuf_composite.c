/*
 * The COMPOSITE packet's builder (ISA 3, titan/isa.h; docs/isa.md): the
 * host's side of RENDER compositing on the board. Exact: the layout of
 * titan/isa.h.
 */
#include <stdio.h>
#include <stdlib.h>

#include "titan/cmdbuf.h"

/* n words at the end of cb's command buffer, grown like cmdbuf.c does */
static uint32_t *cmd_words(tb_cmdbuf *cb, size_t n)
{
	if (cb->ncmd + n > cb->cmd_cap) {
		size_t cap = cb->cmd_cap ? cb->cmd_cap : 256;
		while (cap < cb->ncmd + n)
			cap *= 2;
		uint32_t *q = realloc(cb->cmd, cap * sizeof(uint32_t));
		if (!q) {
			fprintf(stderr, "tb_cmdbuf: out of memory growing to "
				"%zu words\n", cap);
			abort();
		}
		cb->cmd = q;
		cb->cmd_cap = cap;
	}
	uint32_t *w = cb->cmd + cb->ncmd;
	cb->ncmd += n;
	return w;
}

static uint32_t operand_byte(const tb_cmp_image *o)
{
	return o ? TB_COMPOSITE_OPERAND(o->kind, o->fmt, o->repeat) : 0;
}

static void operand_words(uint32_t *w, const tb_cmp_image *o)
{
	if (!o) {
		w[0] = w[1] = w[2] = w[3] = w[4] = 0;
		return;
	}
	w[0] = o->a0;
	w[1] = o->a1;
	w[2] = ((uint32_t)o->w & 0xffffu) | (uint32_t)o->h << 16;
	w[3] = (uint32_t)o->ox;
	w[4] = (uint32_t)o->oy;
}

void tb_emit_composite(tb_cmdbuf *cb, enum tb_render_op op, int x, int y,
		       int w, int h, enum tb_cmp_format dfmt,
		       const tb_cmp_image *src, const tb_cmp_image *mask,
		       bool ca)
{
	uint32_t *p = cmd_words(cb, TB_COMPOSITE_WORDS);
	p[0] = TB_HDR(TB_OP_COMPOSITE, op, TB_COMPOSITE_WORDS);
	p[1] = (uint32_t)x;
	p[2] = (uint32_t)y;
	p[3] = (uint32_t)w;
	p[4] = (uint32_t)h;
	p[5] = TB_COMPOSITE_FORMATS(dfmt, operand_byte(src), operand_byte(mask),
				    ca);
	operand_words(p + 6, src);
	operand_words(p + 11, mask);
}

enum tb_render_op tb_composite_reduce(enum tb_render_op op, bool src_opaque,
				      bool dst_opaque)
{
	/* what each operator becomes with an opaque source, an opaque
	 * destination, or both (sa = 1 and / or da = 1 in its factors) */
	static const uint8_t table[TB_RENDER_OP_COUNT][3] = {
		[TB_RENDER_OVER] = { TB_RENDER_SRC, TB_RENDER_OVER,
				     TB_RENDER_SRC },
		[TB_RENDER_OVER_REVERSE] = { TB_RENDER_OVER_REVERSE,
					     TB_RENDER_DST, TB_RENDER_DST },
		[TB_RENDER_IN] = { TB_RENDER_IN, TB_RENDER_SRC, TB_RENDER_SRC },
		[TB_RENDER_IN_REVERSE] = { TB_RENDER_DST, TB_RENDER_IN_REVERSE,
					   TB_RENDER_DST },
		[TB_RENDER_OUT] = { TB_RENDER_OUT, TB_RENDER_CLEAR,
				    TB_RENDER_CLEAR },
		[TB_RENDER_OUT_REVERSE] = { TB_RENDER_CLEAR,
					    TB_RENDER_OUT_REVERSE,
					    TB_RENDER_CLEAR },
		[TB_RENDER_ATOP] = { TB_RENDER_IN, TB_RENDER_OVER,
				     TB_RENDER_SRC },
		[TB_RENDER_ATOP_REVERSE] = { TB_RENDER_OVER_REVERSE,
					     TB_RENDER_IN_REVERSE,
					     TB_RENDER_DST },
		[TB_RENDER_XOR] = { TB_RENDER_OUT, TB_RENDER_OUT_REVERSE,
				    TB_RENDER_CLEAR },
		[TB_RENDER_SATURATE] = { TB_RENDER_OVER_REVERSE, TB_RENDER_DST,
					 TB_RENDER_DST },
	};
	if ((unsigned)op >= TB_RENDER_OP_COUNT || (!src_opaque && !dst_opaque))
		return op;
	const uint8_t *row = table[op];
	if (row[0] == 0 && row[1] == 0 && row[2] == 0)
		return op; /* Clear, Src, Dst, Add: unchanged */
	return (enum tb_render_op)row[src_opaque && dst_opaque ? 2
				      : src_opaque		 ? 0
								 : 1];
}

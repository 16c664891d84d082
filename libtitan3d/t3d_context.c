/*
 * Connections and contexts (issue 8's "begin a context on a window"), the
 * sticky error of a context, and the points where batched packets leave
 * for the server: flush, finish (a FENCE the server reports through
 * QueryFence), read-back and statistics. A context's quadrants (§3.2) are
 * the server's to allocate and page; the library only names the buffers.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "t3d_ctx.h"
#include "titan3dproto.h"

t3d_conn *t3d_open(Display *dpy)
{
	t3d_conn *c = calloc(1, sizeof(*c));

	if (!c)
		return NULL;
	c->dpy = dpy;
	if (!dpy) {
		snprintf(c->msg, sizeof(c->msg), "no display");
		return c;
	}
	c->ok = t3d_wire_open(&c->w, dpy);
	if (!c->ok)
		snprintf(c->msg, sizeof(c->msg), "%s", c->w.msg);
	return c;
}

const char *t3d_conn_error(const t3d_conn *c)
{
	if (!c)
		return "out of memory";
	return c->msg[0] ? c->msg : NULL;
}

bool t3d_conn_uses_shm(const t3d_conn *c)
{
	return c && c->ok && c->w.shm;
}

void t3d_close(t3d_conn *c)
{
	if (!c)
		return;
	while (c->contexts)
		t3d_context_destroy(c->contexts);
	if (c->ok)
		t3d_wire_close(&c->w);
	free(c);
}

int t3d_fail(t3d_context *ctx, int code, const char *fmt, ...)
{
	va_list ap;

	if (ctx->err)
		return code;
	ctx->err = code;
	va_start(ap, fmt);
	vsnprintf(ctx->msg, sizeof(ctx->msg), fmt, ap);
	va_end(ap);
	return code;
}

const char *t3d_error_message(const t3d_context *ctx)
{
	return ctx ? ctx->msg : "no context";
}

int t3d_error(const t3d_context *ctx)
{
	return ctx ? ctx->err : T3D_EARG;
}

void t3d_clear_error(t3d_context *ctx)
{
	ctx->err = T3D_OK;
	ctx->msg[0] = 0;
}

static void defaults(t3d_context *ctx)
{
	for (int i = 0; i < 2; i++)
		t3d_mstack_init(&ctx->stack[i]);
	ctx->normal_dirty = true;
	t3d_lighting_init(&ctx->light, &ctx->mat);
	ctx->color[0] = ctx->color[1] = ctx->color[2] = 1;
	ctx->normal[2] = 1;
	ctx->poly_mode = T3D_FILL;
	ctx->line_width = 1;
	ctx->cue_front = 1;
	ctx->cue_back = 10;
	ctx->cue_far = 0.25;
	ctx->aa_radius = 1.5;
	ctx->table_dirty = true;
	ctx->tex_slot = -1;
	ctx->alpha = 1;
	ctx->shadow_light = -1;
	ctx->shadow_pass = -1;
	ctx->item_alpha = -1;
	t3d_pack_init(&ctx->pk);
	ctx->pk.want.dst_buffer = TITAN3D_BUFFER_WINDOW;
	ctx->pk.want.z_buffer = ctx->buffers & T3D_BUFFER_Z ?
					TITAN3D_BUFFER_Z : -1;
	ctx->pk.want.write_en = TB_WE_DATA;
}

t3d_context *t3d_context_create(t3d_conn *c, Window win, unsigned buffers)
{
	unsigned known = T3D_BUFFER_Z | T3D_BUFFER_BUILDUP | T3D_BUFFER_TABLE |
			 T3D_BUFFER_TEXTURE | T3D_BUFFER_BUILDUP2 |
			 T3D_BUFFER_TABLE2;

	if (!c || !c->ok)
		return NULL;
	if (buffers & ~known) {
		snprintf(c->msg, sizeof(c->msg), "unknown buffer bits 0x%x",
			 buffers & ~known);
		return NULL;
	}
	t3d_context *ctx = calloc(1, sizeof(*ctx));
	if (!ctx) {
		snprintf(c->msg, sizeof(c->msg), "out of memory");
		return NULL;
	}
	int rc = t3d_wire_create_context(&c->w, win, buffers, &ctx->xid);
	if (rc) {
		snprintf(c->msg, sizeof(c->msg), "%s", c->w.msg);
		free(ctx);
		return NULL;
	}
	/* the server accepted the window, so asking its size is safe */
	Window root;
	int x, y;
	unsigned w, h, bw, depth;
	if (!XGetGeometry(c->dpy, win, &root, &x, &y, &w, &h, &bw, &depth)) {
		t3d_wire_destroy_context(&c->w, ctx->xid);
		snprintf(c->msg, sizeof(c->msg), "window 0x%lx has no geometry",
			 win);
		free(ctx);
		return NULL;
	}
	ctx->conn = c;
	ctx->win = win;
	ctx->buffers = buffers;
	defaults(ctx);
	t3d_vport vp = { 0, 0, w, h, (int)w, (int)h };
	ctx->vp = vp;
	XWindowAttributes wa;
	if (XGetWindowAttributes(c->dpy, win, &wa) && wa.screen)
		t3d_table_layout(ctx, WidthOfScreen(wa.screen),
				 HeightOfScreen(wa.screen));
	else
		t3d_table_layout(ctx, TB_QUAD_W, TB_QUAD_H);
	ctx->next = c->contexts;
	c->contexts = ctx;
	c->msg[0] = 0;
	return ctx;
}

void t3d_context_destroy(t3d_context *ctx)
{
	if (!ctx)
		return;
	t3d_conn *c = ctx->conn;
	for (t3d_context **p = &c->contexts; *p; p = &(*p)->next)
		if (*p == ctx) {
			*p = ctx->next;
			break;
		}
	t3d_wire_destroy_context(&c->w, ctx->xid);
	t3d_pack_fini(&ctx->pk);
	free(ctx->lut);
	t3d_pseudo_free(ctx);
	t3d_summed_area_free(ctx);
	free(ctx);
}

int t3d_window_size(t3d_context *ctx, int w, int h)
{
	if (w <= 0 || h <= 0 || w > TB_QUAD_W || h > TB_QUAD_H)
		return t3d_fail(ctx, T3D_EARG, "window size %dx%d", w, h);
	ctx->vp.win_w = w;
	ctx->vp.win_h = h;
	return T3D_OK;
}

/* the message of a refused packet, from GetContextStatistics */
static int packet_error(t3d_context *ctx, const t3d_xerr *e)
{
	t3d_wire_stats st;
	char head[320];

	snprintf(head, sizeof(head), "%s", ctx->conn->w.msg);
	if (t3d_wire_context_stats(&ctx->conn->w, ctx->xid, &st) == T3D_OK &&
	    st.message[0])
		return t3d_fail(ctx, T3D_EPACKET, "%s: %s", head, st.message);
	return t3d_fail(ctx, T3D_EPACKET, "%s (offset 0x%lx)", head, e->value);
}

/* The error of an earlier buffer of this context that t3d_flush_full sent
 * without waiting, once a round trip has brought it. */
static int deferred_error(t3d_context *ctx)
{
	t3d_xerr e;
	int rc = t3d_wire_take_deferred(&ctx->conn->w, ctx->xid, &e);

	if (rc == T3D_EPACKET)
		return packet_error(ctx, &e);
	if (rc)
		return t3d_fail(ctx, rc, "%s", ctx->conn->w.msg);
	return T3D_OK;
}

int t3d_flush(t3d_context *ctx)
{
	t3d_packer *p = &ctx->pk;
	t3d_xerr e;

	if (ctx->in_begin)
		return t3d_fail(ctx, T3D_ESTATE, "t3d_flush inside t3d_begin");
	t3d_pack_end_segments(p);
	if (!p->cb.ncmd) {
		t3d_wire_settle(&ctx->conn->w);
		deferred_error(ctx);
		return ctx->err;
	}
	int rc = t3d_wire_submit(&ctx->conn->w, ctx->xid, p->cb.cmd, p->cb.ncmd,
				 p->cb.data, p->cb.ndata, &e);
	t3d_pack_reset(p);
	/* an earlier buffer's error first: it happened first */
	deferred_error(ctx);
	if (rc == T3D_EPACKET)
		return packet_error(ctx, &e);
	if (rc)
		return t3d_fail(ctx, rc, "%s", ctx->conn->w.msg);
	return ctx->err;
}

/* The batches of a long drawing go without a round trip each (the
 * application packs the next while the server runs this one); their
 * errors come back from a later call, at the latest t3d_flush or
 * t3d_finish, which wait. */
int t3d_flush_full(t3d_context *ctx)
{
	if (t3d_pack_bytes(&ctx->pk) < T3D_BATCH_BYTES)
		return T3D_OK;
	t3d_pack_end_segments(&ctx->pk);
	t3d_xerr e;
	int rc = t3d_wire_submit_async(&ctx->conn->w, ctx->xid,
				       ctx->pk.cb.cmd, ctx->pk.cb.ncmd,
				       ctx->pk.cb.data, ctx->pk.cb.ndata, &e);
	t3d_pack_reset(&ctx->pk);
	int prev = deferred_error(ctx);
	if (prev)
		return prev;
	if (rc == T3D_EPACKET)
		return packet_error(ctx, &e);
	if (rc)
		return t3d_fail(ctx, rc, "%s", ctx->conn->w.msg);
	return T3D_OK;
}

int t3d_finish(t3d_context *ctx)
{
	uint32_t last = 0;

	if (ctx->in_begin)
		return t3d_fail(ctx, T3D_ESTATE, "t3d_finish inside t3d_begin");
	ctx->fence_seq = ctx->fence_seq + 1 ? ctx->fence_seq + 1 : 1;
	t3d_pack_fence(&ctx->pk, ctx->fence_seq);
	int rc = t3d_flush(ctx);
	if (rc)
		return rc;
	rc = t3d_wire_query_fence(&ctx->conn->w, ctx->xid, &last);
	if (rc)
		return t3d_fail(ctx, rc, "%s", ctx->conn->w.msg);
	if (last != ctx->fence_seq)
		return t3d_fail(ctx, T3D_EXERROR, "fence %u not reached (the "
				"server reports %u)", ctx->fence_seq, last);
	return ctx->err;
}

int t3d_read_pixels(t3d_context *ctx, enum t3d_read_buffer buf, int x,
		    int y, int w, int h, uint32_t *out)
{
	int b = buf == T3D_READ_COLOR ? TITAN3D_BUFFER_WINDOW :
		buf == T3D_READ_DEPTH ? TITAN3D_BUFFER_Z :
		buf == T3D_READ_BACK ? TITAN3D_BUFFER_BUILDUP : -1;

	if (b < 0 || (b == TITAN3D_BUFFER_Z && !(ctx->buffers & T3D_BUFFER_Z)) ||
	    (b == TITAN3D_BUFFER_BUILDUP && !(ctx->buffers & T3D_BUFFER_BUILDUP)))
		return t3d_fail(ctx, T3D_EARG, "t3d_read_pixels: no such buffer");
	if (x < 0 || y < 0 || w < 0 || h < 0 || x + w > ctx->vp.win_w ||
	    y + h > ctx->vp.win_h || !out)
		return t3d_fail(ctx, T3D_EARG, "t3d_read_pixels: %dx%d at %d,%d "
				"outside the %dx%d window", w, h, x, y,
				ctx->vp.win_w, ctx->vp.win_h);
	int rc = t3d_finish(ctx);
	if (rc)
		return rc;
	rc = t3d_wire_read_pixels(&ctx->conn->w, ctx->xid, b, x, y, w, h, out);
	if (rc)
		return t3d_fail(ctx, rc, "%s", ctx->conn->w.msg);
	return T3D_OK;
}

int t3d_stats_get(t3d_context *ctx, t3d_stats *out)
{
	t3d_wire_stats st;

	memset(out, 0, sizeof(*out));
	int rc = t3d_wire_context_stats(&ctx->conn->w, ctx->xid, &st);
	if (rc)
		return t3d_fail(ctx, rc, "%s", ctx->conn->w.msg);
	uint64_t *dst[TITAN3D_CTX_STAT_COUNT] = {
		&out->submits, &out->shm_submits, &out->packets, &out->errors,
		&out->pixels, &out->cycles, &out->page_ins, &out->page_outs
	};
	for (int i = 0; i < TITAN3D_CTX_STAT_COUNT && i < st.ncounters; i++)
		*dst[i] = st.counter[i];
	out->buffers = st.buffers;
	out->last_error_offset = st.last_error_offset;
	snprintf(out->last_error, sizeof(out->last_error), "%s", st.message);
	out->triangles = ctx->n_tri;
	out->quads = ctx->n_quad;
	out->segments = ctx->n_seg;
	out->spheres = ctx->n_sphere;
	out->clipped = ctx->n_clipped;
	out->culled = ctx->n_culled;
	out->passes = ctx->n_passes;
	return T3D_OK;
}

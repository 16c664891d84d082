/*
 * What the multi-pass algorithms (§2.4, §4.7-§4.11) share: the compute
 * phases, clears and copies they run over the window's rectangle between
 * the context's buffers (window, Z, BUILDUP, BUILDUP2), each through the
 * packer so that register loads follow the state. Each helper leaves the
 * context's drawing state as it found it.
 */
#include "t3d_ctx.h"
#include "titan3dproto.h"

static void bind_buildup(t3d_context *ctx)
{
	if (ctx->buffers & T3D_BUFFER_BUILDUP)
		ctx->pk.want.buildup = TITAN3D_BUFFER_BUILDUP;
	if (ctx->buffers & T3D_BUFFER_BUILDUP2)
		ctx->pk.want.buildup2 = TITAN3D_BUFFER_BUILDUP2;
}

void t3d_mp_compute(t3d_context *ctx, enum tb_compute_op op,
		    enum tb_compute_src src, uint32_t src_buffer,
		    uint32_t dst_buffer, uint32_t arg)
{
	t3d_hwstate save = ctx->pk.want;

	t3d_pack_end_segments(&ctx->pk);
	ctx->pk.want.dst_buffer = dst_buffer;
	ctx->pk.want.src_buffer = src_buffer;
	bind_buildup(ctx);
	t3d_pack_state(&ctx->pk);
	tb_emit_compute(&ctx->pk.cb, op, 0, 0, ctx->vp.win_w, ctx->vp.win_h,
			src, 0, 0, arg);
	save.buildup = ctx->pk.want.buildup;
	save.buildup2 = ctx->pk.want.buildup2;
	ctx->pk.want = save;
}

void t3d_mp_clear(t3d_context *ctx, uint32_t buffer, bool color,
		  uint32_t bg, int z_buffer, uint32_t z)
{
	t3d_hwstate save = ctx->pk.want;

	t3d_pack_end_segments(&ctx->pk);
	ctx->pk.want.dst_buffer = buffer;
	ctx->pk.want.bg = bg;
	ctx->pk.want.clear_z = z;
	ctx->pk.want.planemask = 0xffffffffu;
	if (z_buffer >= 0)
		ctx->pk.want.z_buffer = z_buffer;
	t3d_pack_clear(&ctx->pk, color, z_buffer >= 0, 0, 0, ctx->vp.win_w,
		       ctx->vp.win_h);
	ctx->pk.want = save;
}

void t3d_mp_copy(t3d_context *ctx, uint32_t src, uint32_t dst)
{
	t3d_hwstate save = ctx->pk.want;

	ctx->pk.want.planemask = 0xffffffffu;
	t3d_pack_copy_to_window(&ctx->pk, src, dst, 0, 0, ctx->vp.win_w,
				ctx->vp.win_h);
	ctx->pk.want = save;
}

/*
 * CSG display (§4.10): a normalised CSG tree, a union of products, each
 * the intersection of some convex primitives minus others, displayed "as
 * a multi-stage rendering process where each stage is composed of four
 * phases", one stage per primitive X:
 *
 *  - first object draw: X's front faces (X intersected) or back faces (X
 *    subtracted) into the stage buffers, the window (flags in bits 24-31)
 *    with its depth in BUILDUP2 (the stage's own Z_QUAD), 256 z units
 *    nearer than drawn;
 *  - rest of objects draw: every other primitive Y of the product, front
 *    and back faces, toggles the CSG flag (CSG_TOGGLE) where it is in
 *    front of the stage depth: after both faces of a convex Y the flag is
 *    set exactly where X's surface lies inside Y;
 *  - boolean phase, after each Y: COMPUTE CSG_RETAIN (Y intersected) or
 *    CSG_REMOVE (Y subtracted) drops the pixels that fail, their stage
 *    depth set to the far value;
 *  - union phase: "a partial composite is being stored in the image
 *    buildup area": X is drawn again into BUILDUP (the composite's
 *    colour, its depth the Z buffer) with the two-depth test of the PEEL
 *    operator against the stage depth, so only the pixels that survived
 *    (stage depth 256 units nearer) and are nearer than the composite are
 *    written.
 *
 * The composite starts as the window's picture (copied into BUILDUP) and
 * its Z buffer, and BUILDUP is copied back to the window at the end, so
 * CSG objects mix with ordinary depth-buffered drawing and the window is
 * scratch for the stages meanwhile. Subtracted primitives' faces (the
 * cavity's walls) are lit from inside (two-sided lighting during their
 * union). Exact for convex primitives whose faces are counter-clockwise
 * seen from outside.
 */
#include "t3d_ctx.h"
#include "titan3dproto.h"

static void draw_prim(t3d_context *ctx, const t3d_csg_prim *p, int cull,
		      uint32_t pass)
{
	int cull0 = ctx->cull;
	ctx->cull = cull;
	ctx->pass_op = pass;
	p->draw(ctx, p->arg);
	ctx->pass_op = TB_PASS_NONE;
	ctx->cull = cull0;
}

static void stage(t3d_context *ctx, const t3d_csg_prim *prims, int n, int x)
{
	const t3d_csg_prim *X = &prims[x];
	const uint32_t far = 0xffffffffu;
	const uint32_t WIN = TITAN3D_BUFFER_WINDOW, BU = TITAN3D_BUFFER_BUILDUP;
	const uint32_t BU2 = TITAN3D_BUFFER_BUILDUP2;
	int faces = X->subtract ? T3D_CULL_FRONT : T3D_CULL_BACK;
	t3d_hwstate save = ctx->pk.want;

	/* first object draw */
	t3d_mp_clear(ctx, WIN, true, 0, (int)BU2, far);
	ctx->pk.want.dst_buffer = WIN;
	ctx->pk.want.z_buffer = (int)BU2;
	ctx->pk.want.zfunc = TB_Z_LESS;
	ctx->pk.want.write_en = TB_WE_DATA | TB_WE_Z;
	/* nearer by more than the rounding between a QUAD packet and two
	 * triangles of the same face, still far less than any gap between
	 * surfaces (2^-24 of the depth range) */
	ctx->z_offset = 256;
	draw_prim(ctx, X, faces, TB_PASS_NONE);
	ctx->z_offset = 0;
	/* rest of objects, each followed by its boolean phase */
	for (int y = 0; y < n; y++) {
		if (y == x || prims[y].product != X->product)
			continue;
		ctx->pk.want.write_en = TB_WE_DATA;
		draw_prim(ctx, &prims[y], T3D_CULL_NONE, TB_PASS_CSG_TOGGLE);
		ctx->pk.want.write_en = TB_WE_DATA | TB_WE_Z;
		ctx->pk.want.bg = 0;
		ctx->pk.want.clear_z = far;
		t3d_mp_compute(ctx, prims[y].subtract ? TB_COMPUTE_CSG_REMOVE :
				    TB_COMPUTE_CSG_RETAIN, TB_SRC_FG, 0, WIN, 0);
		t3d_maybe_flush(ctx);
	}
	/* union into the composite: the survivors, nearer than it */
	ctx->pk.want = save;
	ctx->pk.want.dst_buffer = BU;
	ctx->pk.want.buildup = (int)BU2;
	ctx->pk.want.zfunc = TB_Z_LESS;
	ctx->pk.want.write_en = TB_WE_DATA | TB_WE_Z;
	bool two = ctx->light.two_side;
	ctx->light.two_side = two || X->subtract;
	draw_prim(ctx, X, faces, TB_PASS_PEEL);
	ctx->light.two_side = two;
	int bu = ctx->pk.want.buildup, bu2 = ctx->pk.want.buildup2;
	ctx->pk.want = save;
	ctx->pk.want.buildup = bu;
	ctx->pk.want.buildup2 = bu2;
	ctx->n_passes++;
	t3d_maybe_flush(ctx);
}

int t3d_csg_scene(t3d_context *ctx, const t3d_csg_prim *prims, int n)
{
	unsigned need = T3D_BUFFER_Z | T3D_BUFFER_BUILDUP | T3D_BUFFER_BUILDUP2;

	if ((ctx->buffers & need) != need)
		return t3d_fail(ctx, T3D_ESTATE, "CSG needs T3D_BUFFER_Z, "
				"T3D_BUFFER_BUILDUP and T3D_BUFFER_BUILDUP2");
	if (!prims || n < 1)
		return t3d_fail(ctx, T3D_EARG, "t3d_csg_scene: %d primitives", n);
	for (int i = 0; i < n; i++)
		if (!prims[i].draw)
			return t3d_fail(ctx, T3D_EARG, "t3d_csg_scene: primitive "
					"%d has no draw function", i);
	if (ctx->in_begin || ctx->pk.want.dst_buffer != TITAN3D_BUFFER_WINDOW)
		return t3d_fail(ctx, T3D_ESTATE, "t3d_csg_scene inside "
				"t3d_begin or with the back buffer drawn");
	/* the composite begins as what the window shows */
	t3d_mp_copy(ctx, TITAN3D_BUFFER_WINDOW, TITAN3D_BUFFER_BUILDUP);
	for (int i = 0; i < n && !ctx->err; i++) {
		/* a product needs something to subtract from */
		bool any = false;
		for (int j = 0; j < n; j++)
			any |= prims[j].product == prims[i].product &&
			       !prims[j].subtract;
		if (any)
			stage(ctx, prims, n, i);
		if (ctx->in_begin)
			return t3d_fail(ctx, T3D_ESTATE, "a CSG primitive's draw "
					"function left a t3d_begin open");
	}
	t3d_mp_copy(ctx, TITAN3D_BUFFER_BUILDUP, TITAN3D_BUFFER_WINDOW);
	return t3d_flush(ctx);
}

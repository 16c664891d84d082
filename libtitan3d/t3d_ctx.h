/*
 * The library's connection and context records, shared by the API files
 * (t3d_context.c: connection, errors, submission, read-back; t3d_api.c:
 * state; t3d_prim.c: primitives; t3d_linetab.c: the line table).
 */
#ifndef T3D_CTX_H
#define T3D_CTX_H

#include "t3d_pipe.h"
#include "t3d_wire.h"
#include "titan3d.h"

#define T3D_BATCH_BYTES (1u << 20) /* flush a buffer beyond this */
#define T3D_OUTLINE_BIAS 1048576.0 /* 2^20 of the 2^32 depth range */

struct t3d_conn {
	Display *dpy;
	t3d_wire w;
	bool ok;
	char msg[320];
	t3d_context *contexts;
};

struct t3d_context {
	t3d_conn *conn;
	t3d_context *next;
	XID xid;
	Window win;
	unsigned buffers;
	int err;
	char msg[512];

	/* transformation */
	t3d_mstack stack[2];
	int mode;
	double normal_m[9];
	bool normal_dirty;
	t3d_vport vp;
	double jitter[2]; /* sub-pixel offset of an anti-aliasing pass */

	/* shading */
	t3d_light_model light;
	t3d_surface mat;
	bool lighting;
	t3d_light_cache light_cache; /* directional lights' unit vectors */

	/* current vertex attributes */
	double color[3], normal[3];

	/* primitive assembly */
	bool in_begin;
	int prim;
	t3d_cvert v[4];
	int nv;          /* vertices held in v */
	long count;      /* vertices since t3d_begin */
	t3d_cvert first; /* of a fan or a line loop */

	/* modes */
	unsigned poly_mode;
	bool flat;
	double outline_rgb[3];
	int cull;
	bool depth;
	int line_width;
	bool cue, aa;
	double cue_front, cue_back, cue_far, aa_radius;
	double cue_proj[4]; /* projection m10, m11, m14, m15 at t3d_depth_cue */
	bool table_dirty;
	/* where tables sit in the TABLE quadrant (t3d_sphere.c) */
	bool sphere_room;
	int xy2_buffer; /* TABLE, or TABLE2 when the context has it */
	int sph_x, sph_y, sph_dx, sph_dy, cue_x, cue_y;
	bool xy2_loaded, sqrt_loaded, shade_loaded;
	double shade_key[4];
	int inv_x, inv_y, lut_x, lut_y;
	bool lookup2d, lut_loaded;
	uint32_t *lut;         /* the application's table, for reloads */
	/* 12-bit pseudo colour (t3d_pseudo.c, §4.2): the application's
	 * tables (for reloads), which are on the board, the 4 x 4 block of
	 * 64 x 64 footprints in the TABLE quadrant, the mode */
	uint32_t *pseudo_tab[TB_TABLE_SLOTS_MAX];
	uint32_t pseudo_loaded;
	int pseudo_x, pseudo_y;
	bool pseudo;
	double index;
	/* summed-area texture (t3d_summed_area.c, §4.6): the image's
	 * summed-area tables in system memory and the pass being drawn */
	uint32_t *sat;
	int sat_w, sat_h;
	int sa_pass; /* T3D_SA_* */
	/* compositing (t3d_composite.c) */
	double alpha;
	bool blend;
	/* texture (t3d_texture.c) */
	double texcoord[2];
	int tex_slot;          /* enabled slot, -1: off */
	bool tex_loaded[8];
	bool inv_loaded;

	/* multi-pass draw phases (t3d_transparency.c, t3d_shadow.c,
	 * t3d_csg.c): the draw-phase operator every polygon carries */
	uint32_t pass_op;   /* enum tb_pass_op */
	bool pass_facing;   /* COUNT_INC on front faces, COUNT_DEC on back */
	bool pass_alpha;    /* premultiplied colour and alpha (ALPHA mode) */
	bool pass_opaque;   /* only opaque polygons: the transparency stages'
			     * depth bound (t3d_transparency.c) */
	uint32_t cur_pass;  /* the operator of the polygon being packed */
	uint64_t n_passes;  /* draw phases run by the multi-pass functions */
	int shadow_light;   /* the light whose volumes are drawn, or -1 */
	int shadow_pass;    /* the light of the shadow pass being drawn, -1 */
	int z_offset;       /* z units subtracted from polygons (CSG stage) */
	int item_alpha;     /* bits 24-31 of item-buffer polygons, or -1 */
	bool z_invert;      /* polygons' depth as ~z (back-to-front peeling) */

	t3d_packer pk;
	uint32_t fence_seq;
	uint64_t n_tri, n_quad, n_seg, n_sphere, n_clipped, n_culled;
};

/* the passes of t3d_summed_area_scene: shading, inverse mapping */
enum { T3D_SA_NONE = 0, T3D_SA_SHADE = 1, T3D_SA_UV = 2 };
void t3d_summed_area_free(t3d_context *ctx);
/* the mean texel of a box of the wrapped image (u0, v0 any, 1 <= wu <=
 * width, 1 <= wv <= height) */
uint32_t t3d_summed_area_box(const t3d_context *ctx, int u0, int v0, int wu,
			     int wv);
/* each pixel of a w x h u | v << 16 read-back filtered (0xffffffff where
 * there is no surface, and stays so) */
void t3d_summed_area_filter(const t3d_context *ctx, const uint32_t *uv,
			    int w, int h, uint32_t *out);

/* screen-space winding of a projected polygon: > 0 is a front face
 * (counter-clockwise in the y-up view, OpenGL's default) */
int64_t t3d_winding(const t3d_svert *v, int n);
/* a compute phase over the window's rectangle (t3d_multipass.c) */
void t3d_mp_compute(t3d_context *ctx, enum tb_compute_op op,
		    enum tb_compute_src src, uint32_t src_buffer,
		    uint32_t dst_buffer, uint32_t arg);
/* a CLEAR of a buffer's window rectangle: colour bg and / or depth z
 * in the buffer z_buffer (t3d_multipass.c) */
void t3d_mp_clear(t3d_context *ctx, uint32_t buffer, bool color,
		  uint32_t bg, int z_buffer, uint32_t z);
/* COPY_AREA of the window's rectangle between two buffers */
void t3d_mp_copy(t3d_context *ctx, uint32_t src, uint32_t dst);

/* records the first error of a context; returns code */
int t3d_fail(t3d_context *ctx, int code, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
/* sends the packed buffer when it has grown past T3D_BATCH_BYTES */
int t3d_flush_full(t3d_context *ctx);
/* inline: every vertex asks */
static inline int t3d_maybe_flush(t3d_context *ctx)
{
	if (t3d_pack_bytes(&ctx->pk) < T3D_BATCH_BYTES)
		return T3D_OK;
	return t3d_flush_full(ctx);
}
/* loads the depth-cue/filter table if its parameters changed */
int t3d_linetab_load(t3d_context *ctx);
/* loads the 2D lookup table again if the x^2+y^2 table overwrote it */
int t3d_lookup2d_ready(t3d_context *ctx);
/* loads the inverse table if it is not (or no longer) in place */
int t3d_texture_ready(t3d_context *ctx);
/* loads the pseudo-colour tables the x^2+y^2 table overwrote */
int t3d_pseudo_ready(t3d_context *ctx);
/* frees the pseudo-colour tables' copies */
void t3d_pseudo_free(t3d_context *ctx);
/* places the tables in the TABLE quadrant for a screen of this size */
void t3d_table_layout(t3d_context *ctx, int screen_w, int screen_h);

#endif

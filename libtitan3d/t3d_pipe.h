/*
 * The host pipeline of §5 as the library's private stages, in the order a
 * vertex meets them: transformation (t3d_matrix.c), shading (t3d_light.c),
 * clip test and clipping (t3d_clip.c), perspective divide, viewport
 * scaling, integer conversion and engine setup (t3d_setup.c), packing
 * into packets (t3d_pack.c). None of these stages knows X; the protocol is
 * t3d_wire.c and the API t3d_api.c. The unit tests call these directly.
 */
#ifndef T3D_PIPE_H
#define T3D_PIPE_H

#include <stdbool.h>
#include <stdint.h>

#include "titan/cmdbuf.h"
#include "titan/isa.h"

#ifdef __SSE2__
#include <emmintrin.h>
#endif

/* before the short fixed loops of the per-vertex path (channels, rows,
 * lights), which -O2 leaves rolled: their overhead was most of the work */
#define T3D_UNROLL _Pragma("GCC unroll 8")

/* ---- t3d_matrix.c: 4x4 matrices, column-major (m[col * 4 + row]) ---- */

#define T3D_STACK_DEPTH 32

void t3d_mat_identity(double m[16]);
/* out = a * b (out may alias a or b) */
void t3d_mat_mul(double out[16], const double a[16], const double b[16]);
void t3d_mat_translation(double m[16], double x, double y, double z);
/* rotation by deg degrees about the axis (x, y, z), right-handed */
bool t3d_mat_rotation(double m[16], double deg, double x, double y, double z);
void t3d_mat_scaling(double m[16], double x, double y, double z);
bool t3d_mat_frustum(double m[16], double l, double r, double b, double t,
		     double n, double f);
bool t3d_mat_perspective(double m[16], double fovy_deg, double aspect,
			 double n, double f);
bool t3d_mat_ortho(double m[16], double l, double r, double b, double t,
		   double n, double f);
bool t3d_mat_look_at(double m[16], const double eye[3],
		     const double center[3], const double up[3]);
/* out = m * in for a homogeneous point (out may alias in); inline, as
 * every vertex goes through it twice */
static inline void t3d_mat_apply(const double m[16], const double in[4],
				 double out[4])
{
#ifdef __SSE2__
	/* rows 0-1 and 2-3 two at a time: per row the same products summed
	 * in the same order as the loop below, so the same bits */
	__m128d x = _mm_set1_pd(in[0]), y = _mm_set1_pd(in[1]);
	__m128d z = _mm_set1_pd(in[2]), w = _mm_set1_pd(in[3]);
	__m128d r[2];
	for (int h = 0; h < 2; h++)
		r[h] = _mm_add_pd(_mm_add_pd(_mm_add_pd(
			_mm_mul_pd(_mm_loadu_pd(m + 2 * h), x),
			_mm_mul_pd(_mm_loadu_pd(m + 4 + 2 * h), y)),
			_mm_mul_pd(_mm_loadu_pd(m + 8 + 2 * h), z)),
			_mm_mul_pd(_mm_loadu_pd(m + 12 + 2 * h), w));
	_mm_storeu_pd(out, r[0]);
	_mm_storeu_pd(out + 2, r[1]);
#else
	double r[4];

	T3D_UNROLL
	for (int row = 0; row < 4; row++)
		r[row] = m[row] * in[0] + m[4 + row] * in[1] +
			 m[8 + row] * in[2] + m[12 + row] * in[3];
	T3D_UNROLL
	for (int row = 0; row < 4; row++)
		out[row] = r[row];
#endif
}
/* the inverse transpose of m's upper 3x3 (row-major n[row * 3 + col]),
 * which carries normals into eye space; false when m is singular */
bool t3d_mat_normal_matrix(const double m[16], double n[9]);

typedef struct t3d_mstack {
	double m[T3D_STACK_DEPTH][16];
	int top; /* index of the current matrix */
} t3d_mstack;

void t3d_mstack_init(t3d_mstack *s);
static inline double *t3d_mstack_top(t3d_mstack *s)
{
	return s->m[s->top];
}
bool t3d_mstack_push(t3d_mstack *s); /* false when full */
bool t3d_mstack_pop(t3d_mstack *s);  /* false when at the bottom */

/* ---- t3d_light.c: diffuse + specular shading at a vertex ---- */

#define T3D_MAX_LIGHTS 8

typedef struct t3d_lightsrc {
	bool on;
	bool point;         /* point light at pos, else directional */
	double pos[3];      /* eye space: position, or direction to light */
	double diffuse[3];  /* 0..1 per channel */
	double specular[3];
	double atten[3];    /* constant, linear, quadratic (point lights) */
} t3d_lightsrc;

typedef struct t3d_surface {
	double ambient[3], diffuse[3], specular[3], emission[3];
	double shininess;   /* Blinn-Phong exponent, 0..128 */
} t3d_surface;

typedef struct t3d_light_model {
	t3d_lightsrc light[T3D_MAX_LIGHTS];
	double ambient[3];  /* scene ambient */
	bool two_side;      /* flip normals that face away from the viewer */
} t3d_light_model;

void t3d_lighting_init(t3d_light_model *l, t3d_surface *m);
/* The colour (0..1 per channel, clamped) of a vertex at eye-space
 * position p with eye-space normal n (need not be unit length). */
void t3d_light_vertex(const t3d_light_model *l, const t3d_surface *m,
		      const double p[3], const double n[3], double rgb[3]);

/* What t3d_light_vertex derives from a light alone, kept between vertices:
 * a directional light's unit vector, remade when the bytes of its pos
 * differ from the copy it was made from (so any writer of the lights
 * keeps it right). Zeroed memory is an empty cache. */
typedef struct t3d_light_cache {
	double pos[T3D_MAX_LIGHTS][3]; /* the light's pos it was made from */
	double dir[T3D_MAX_LIGHTS][3];
	signed char state[T3D_MAX_LIGHTS]; /* 0 none, 1 made, -1 no length */
} t3d_light_cache;

/* t3d_light_vertex with the cache (NULL: none); the same colours */
void t3d_light_vertex_cached(const t3d_light_model *l, const t3d_surface *m,
			     t3d_light_cache *cache, const double p[3],
			     const double n[3], double rgb[3]);

/* ---- t3d_clip.c: the view volume -w <= x, y, z <= w ---- */

typedef struct t3d_cvert {
	double clip[4]; /* clip coordinates */
	double rgb[3];  /* 0..1 */
	double uv[2];   /* texture coordinates in texels */
	double alpha;   /* 0..1 (transmission, §2.3) */
} t3d_cvert;

#define T3D_CLIP_MAX_VERTS 16 /* a quad clipped by six planes: 10 */

/* bit k set when the point is outside plane k: -x, +x, -y, +y, -z (near),
 * +z (far); a NaN distance is outside */
static inline unsigned t3d_clip_code(const double c[4])
{
	return (unsigned)!(c[3] + c[0] >= 0) |
	       (unsigned)!(c[3] - c[0] >= 0) << 1 |
	       (unsigned)!(c[3] + c[1] >= 0) << 2 |
	       (unsigned)!(c[3] - c[1] >= 0) << 3 |
	       (unsigned)!(c[3] + c[2] >= 0) << 4 |
	       (unsigned)!(c[3] - c[2] >= 0) << 5;
}
/* Sutherland-Hodgman against the planes in codes; in has n <= 4 vertices,
 * out room for T3D_CLIP_MAX_VERTS; returns the output count (0: gone). */
int t3d_clip_polygon(const t3d_cvert *in, int n, t3d_cvert *out);
/* clips the segment in place; false when nothing is left */
bool t3d_clip_line(t3d_cvert *a, t3d_cvert *b);

/* ---- t3d_setup.c: divide, viewport, integer conversion, setup ---- */

#define T3D_SUBPIXEL_BITS 4
#define T3D_SUBPIXEL (1 << T3D_SUBPIXEL_BITS)
#define T3D_Z_MAX 4294967295.0 /* the board's 32-bit z */

typedef struct t3d_vport {
	double x, y, w, h; /* window-relative, y down */
	int win_w, win_h;  /* the window's size: bounding boxes stay inside */
} t3d_vport;

/* A vertex in window space: pixel centres are at integer coordinates
 * (the board evaluates its functions there); x, y in 1/T3D_SUBPIXEL
 * pixel, z 0 (near) .. T3D_Z_MAX (far), colour 0..255. */
typedef struct t3d_svert {
	int32_t x, y;
	double z;
	double rgb[3];
	double w;      /* clip w: 1/w is linear in screen space */
	double uv[2];  /* texels */
	double alpha;  /* 0..255 */
} t3d_svert;

/* Perspective divide and viewport scaling of a clipped vertex (w > 0). */
void t3d_project(const t3d_vport *vp, const t3d_cvert *c, t3d_svert *s);

/* One TRIANGLE or QUAD packet's contents. */
typedef struct t3d_poly_setup {
	int x, y, w, h;   /* bounding box, window-relative */
	int nedges;       /* 3 or 4 */
	tb_linfn edge[4]; /* frac 0, positive inside */
	uint32_t flags;   /* TB_POLY_ON_EDGE(k): the top-left rule */
	tb_linfn r, g, b, z;
	tb_linfn a;       /* alpha, ISA 2 layout only */
} t3d_poly_setup;

/* The edge function through two window-space points (1/T3D_SUBPIXEL
 * pixel), in pixel units at integer pixel addresses, with
 * tb_edge_through's sign: positive on the viewer's left of p0 -> p1. */
tb_linfn t3d_edge_function(int32_t x0, int32_t y0, int32_t x1, int32_t y1);
/* The linear function through three vertices with values val[k] * scale
 * (e.g. 1 << 16 for the board's 8.16 colours): alpha, u, v, colour, z. */
tb_linfn t3d_linear_function(const t3d_svert *v0, const t3d_svert *v1,
			     const t3d_svert *v2, const double val[3],
			     double scale);
/* false when the triangle covers no pixel centre of the window or is
 * degenerate; any winding */
bool t3d_setup_triangle(const t3d_vport *vp, const t3d_svert v[3],
			t3d_poly_setup *out);
/* A textured triangle (§4.6): edges as t3d_setup_triangle, and r, g, b
 * the board's U = u q, V = v q and Q = q, linear in screen space with
 * q = 1/w scaled so that Q >> 12 <= 4095 and U >> 12, V >> 12 < 2^20 (u,
 * v >= 0 in texels). false as t3d_setup_triangle, or when u or v is
 * negative. */
bool t3d_setup_texture(const t3d_vport *vp, const t3d_svert v[3],
		       t3d_poly_setup *out);
/* The alpha function (8.16, like a colour) of a set-up polygon, and its
 * colours premultiplied by alpha, for the OVER mode (§4.5). */
void t3d_setup_alpha(const t3d_svert v[3], t3d_poly_setup *out);
/* a convex planar quad whose colours and depth are one plane; false when
 * it is not (the caller draws two triangles) or covers nothing */
bool t3d_setup_quad(const t3d_vport *vp, const t3d_svert v[4],
		    t3d_poly_setup *out);
/* A POLYLINE segment between the pixel centres nearest a and b, colours
 * and depth interpolated, box grown by 'grow' pixels and kept inside the
 * window. */
void t3d_setup_line(const t3d_vport *vp, const t3d_svert *a,
		    const t3d_svert *b, double grow, tb_line_seg *out);
/* The pixel centre a line's end at v is drawn from (t3d_setup_line's
 * rounding, inside the window). */
void t3d_pixel_centre(const t3d_vport *vp, const t3d_svert *v, int xy[2]);
/* A polygon edge p -> q as a POLYLINE OUTLINE segment (§4.2, Figure 11):
 * d the edge's normalised function, positive inside, p0 and p1 the
 * adjacent edges o -> p and q -> r (positive inside), colour and depth
 * along p -> q, the vertices at their pixel centres as t3d_setup_line
 * puts them; the polygon counter-clockwise as a viewer sees it. */
void t3d_setup_outline(const t3d_vport *vp, const t3d_svert *o,
		       const t3d_svert *p, const t3d_svert *q,
		       const t3d_svert *r, double grow, tb_line_seg *out);

/* ---- t3d_pack.c: packets and batches ---- */

/* The registers a context's drawing depends on, loaded at the start of
 * every submitted buffer and whenever they change. */
typedef struct t3d_hwstate {
	uint32_t zfunc;    /* enum tb_zfunc */
	uint32_t write_en; /* TB_WE_* */
	uint32_t fg;
	uint32_t bg;
	uint32_t clear_z;
	uint32_t dst_buffer; /* enum titan3d_buffer numbers (proto/): WINDOW, */
	uint32_t src_buffer; /* or BUILDUP as the back buffer */
	int z_buffer;      /* Z, or -1 without a depth buffer; CSG's stage
			    * depth (t3d_csg.c) is a private BUILDUP2 */
	uint32_t planemask; /* the item buffers' 16-bit halves (§4.11) */
	int buildup, buildup2; /* BUILDUP_QUAD, BUILDUP2_QUAD, or -1 */
} t3d_hwstate;

typedef struct t3d_packer {
	tb_cmdbuf cb;
	t3d_hwstate want;   /* what the API asks for */
	t3d_hwstate loaded; /* what this buffer has loaded */
	bool fresh;         /* nothing loaded in this buffer yet */
	tb_line_seg *segs;  /* POLYLINE segments waiting for one packet */
	uint32_t nsegs, segs_cap, seg_flags, seg_filter;
	uint32_t seg_style; /* the POLYLINE style word (pseudo colour) */
} t3d_packer;

#define T3D_MAX_SEGS_PER_PACKET 256

void t3d_pack_init(t3d_packer *p);
void t3d_pack_fini(t3d_packer *p);
/* the buffer was submitted: empty it, load every register again */
void t3d_pack_reset(t3d_packer *p);
void t3d_pack_state(t3d_packer *p);
void t3d_pack_polygon(t3d_packer *p, const t3d_poly_setup *s);
/* the ISA 2 layout with a mode word (TB_POLY_EXT) and s->a */
void t3d_pack_polygon_ext(t3d_packer *p, const t3d_poly_setup *s,
			  uint32_t mode);
/* the same with a style word (the 12-bit pseudo-colour byte, §4.2) */
void t3d_pack_segment_style(t3d_packer *p, uint32_t flags, uint32_t style,
			    uint32_t filter, const tb_line_seg *s);
void t3d_pack_segment(t3d_packer *p, uint32_t flags, uint32_t filter,
		      const tb_line_seg *s);
void t3d_pack_end_segments(t3d_packer *p);
void t3d_pack_clear(t3d_packer *p, bool color, bool depth, int x, int y,
		    int w, int h);
void t3d_pack_fence(t3d_packer *p, uint32_t seq);
/* the rectangle of buffer src copied to the same place in the window
 * (the post rendering area copy of §5) */
void t3d_pack_copy_to_window(t3d_packer *p, uint32_t src, uint32_t window,
			     int x, int y, int w, int h);
/* a table's entries into the TABLE buffer at (x, y) */
void t3d_pack_table(t3d_packer *p, enum tb_table_kind kind, uint32_t slot,
		    int quad, int x, int y, const uint32_t *entries,
		    size_t n);
/* bytes a submission of the buffer would carry (inline: asked per vertex) */
static inline size_t t3d_pack_bytes(const t3d_packer *p)
{
	return p->cb.ncmd * 4 + p->cb.ndata +
	       (size_t)p->nsegs * TB_POLYLINE_SEG_WORDS * 4;
}

/* Evaluates a packed linear function at a pixel as the board does:
 * (a x + b y + c) >> frac (floor). For tests and read-back checks. */
int64_t t3d_linfn_eval(const tb_linfn *f, int x, int y, int frac);

#endif

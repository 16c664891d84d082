/*
 * libtitan3d: 3D drawing on Xtitan's emulated Stardent 3000 rendering
 * board through the TITAN-3D extension. The library is the host pipeline
 * of the paper's §5 (transformation, clip test, shading, perspective
 * divide, scaling, integer conversion, engine setup); the board evaluates
 * the edge and attribute functions it sets up (§2.1).
 *
 *   t3d_conn *c = t3d_open(dpy);
 *   t3d_context *ctx = t3d_context_create(c, win, T3D_BUFFER_Z);
 *   t3d_matrix_mode(ctx, T3D_PROJECTION);
 *   t3d_perspective(ctx, 45, 4.0 / 3, 1, 100);
 *   t3d_depth_test(ctx, true);
 *   t3d_clear(ctx, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0, 0, 0, 1);
 *   t3d_begin(ctx, T3D_TRIANGLES);
 *   t3d_color3f(ctx, 1, 0, 0); t3d_vertex3f(ctx, -1, -1, -5);
 *   ...
 *   t3d_end(ctx);
 *   if (t3d_finish(ctx) != T3D_OK)
 *           fprintf(stderr, "%s\n", t3d_error_message(ctx));
 *
 * Functions that can fail return T3D_OK (0) or a negative T3D_E* code and
 * keep a message (t3d_error_message, t3d_conn_error); the first error of a
 * context sticks until t3d_clear_error. Errors the X server reports for
 * the library's requests are caught, never passed to the application's
 * X error handler. One thread per Display, as with Xlib itself.
 */
#ifndef TITAN3D_H
#define TITAN3D_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include <X11/Xlib.h>

#ifdef __cplusplus
extern "C" {
#endif

enum t3d_status {
	T3D_OK = 0,
	T3D_ENOEXT = -1,     /* the display has no (usable) TITAN-3D */
	T3D_EXERROR = -2,    /* the server answered a request with an error */
	T3D_EPACKET = -3,    /* the server refused a packet */
	T3D_EARG = -4,       /* a bad argument */
	T3D_ESTATE = -5,     /* call out of order (e.g. t3d_end without begin) */
	T3D_ENOMEM = -6,
	T3D_ETOOBIG = -7     /* a buffer larger than the server takes */
};

/* Buffers a context can own beside its window (proto's titan3d_buffer). */
#define T3D_BUFFER_Z 0x2u       /* depth */
#define T3D_BUFFER_BUILDUP 0x4u /* image buildup */
#define T3D_BUFFER_TABLE 0x8u   /* tables: needed by depth-cued/AA lines */
#define T3D_BUFFER_TEXTURE 0x10u
#define T3D_BUFFER_BUILDUP2 0x20u /* the buildup's second word (§4.8) */
#define T3D_BUFFER_TABLE2 0x40u /* a second table quadrant: spheres' x^2+y^2
				 * table goes there, so spheres draw on a
				 * full 1280 x 1024 screen too */

typedef struct t3d_conn t3d_conn;
typedef struct t3d_context t3d_context;

/* The extension on a display: never NULL unless out of memory.
 * t3d_conn_error is why t3d_open or the last t3d_context_create failed,
 * NULL when the last of them succeeded. t3d_close destroys its contexts. */
t3d_conn *t3d_open(Display *dpy);
const char *t3d_conn_error(const t3d_conn *c);
bool t3d_conn_uses_shm(const t3d_conn *c);
void t3d_close(t3d_conn *c);

/* A context drawing into an InputOutput window with the buffers asked
 * for; NULL with the reason in t3d_conn_error. The viewport is the whole
 * window; after a resize call t3d_window_size (and t3d_viewport). */
t3d_context *t3d_context_create(t3d_conn *c, Window win, unsigned buffers);
int t3d_window_size(t3d_context *ctx, int w, int h);
void t3d_context_destroy(t3d_context *ctx); /* accepts NULL */
const char *t3d_error_message(const t3d_context *ctx); /* "" when none */
int t3d_error(const t3d_context *ctx);
void t3d_clear_error(t3d_context *ctx);

/* ---- transformation ---- */
enum t3d_matrix_mode { T3D_MODELVIEW = 0, T3D_PROJECTION = 1 };
int t3d_matrix_mode(t3d_context *ctx, enum t3d_matrix_mode mode);
void t3d_load_identity(t3d_context *ctx);
/* column-major 4x4, as glLoadMatrixd / glMultMatrixd */
void t3d_load_matrix(t3d_context *ctx, const double m[16]);
void t3d_mult_matrix(t3d_context *ctx, const double m[16]);
int t3d_perspective(t3d_context *ctx, double fovy_deg, double aspect,
		    double znear, double zfar);
int t3d_frustum(t3d_context *ctx, double l, double r, double b, double t,
		double n, double f);
int t3d_ortho(t3d_context *ctx, double l, double r, double b, double t,
	      double n, double f);
int t3d_look_at(t3d_context *ctx, double ex, double ey, double ez,
		double cx, double cy, double cz, double ux, double uy,
		double uz);
void t3d_translate(t3d_context *ctx, double x, double y, double z);
int t3d_rotate(t3d_context *ctx, double deg, double x, double y, double z);
void t3d_scale(t3d_context *ctx, double x, double y, double z);
int t3d_push_matrix(t3d_context *ctx);
int t3d_pop_matrix(t3d_context *ctx);
/* window-relative, y down from the top-left corner */
int t3d_viewport(t3d_context *ctx, int x, int y, int w, int h);

/* ---- shading ---- */
#define T3D_MAX_LIGHTS 8
void t3d_lighting(t3d_context *ctx, bool on);
/* position/direction in the current modelview's space (as glLightfv):
 * directional lights shine from (x, y, z) towards the origin */
int t3d_light_directional(t3d_context *ctx, int i, double x, double y,
			  double z);
int t3d_light_point(t3d_context *ctx, int i, double x, double y, double z,
		    double constant, double linear, double quadratic);
int t3d_light_color(t3d_context *ctx, int i, const double diffuse[3],
		    const double specular[3]);
int t3d_light_enable(t3d_context *ctx, int i, bool on);
void t3d_ambient(t3d_context *ctx, double r, double g, double b);
void t3d_two_side(t3d_context *ctx, bool on);
void t3d_material(t3d_context *ctx, const double ambient[3],
		  const double diffuse[3], const double specular[3],
		  double shininess);
/* t3d_color3f also sets the material's ambient and diffuse colour
 * (glColorMaterial's default); a later t3d_material overrides them */

/* ---- primitives ---- */
enum t3d_prim {
	T3D_TRIANGLES, T3D_TRIANGLE_STRIP, T3D_TRIANGLE_FAN,
	T3D_QUADS, T3D_QUAD_STRIP,
	T3D_LINES, T3D_LINE_STRIP, T3D_LINE_LOOP /* polylines */
};
int t3d_begin(t3d_context *ctx, enum t3d_prim prim);
void t3d_color3f(t3d_context *ctx, double r, double g, double b);
void t3d_normal3f(t3d_context *ctx, double x, double y, double z);
void t3d_vertex3f(t3d_context *ctx, double x, double y, double z);
int t3d_end(t3d_context *ctx);

/* polygons: fill, outline or both (Figure 9); outlines are POLYLINE
 * segments in the outline colour (fill+outline) or the vertex colours
 * (outline only), drawn slightly in front of the fill; anti-aliased with
 * t3d_line_antialias, by the corner rules of Figure 11 */
#define T3D_FILL 0x1u
#define T3D_OUTLINE 0x2u
int t3d_polygon_mode(t3d_context *ctx, unsigned mode);
void t3d_outline_color(t3d_context *ctx, double r, double g, double b);
/* flat shading: each polygon in its last vertex's colour, exactly (the
 * colour bytes of t3d_color3f(r / 255.0, ...) arrive unchanged: object
 * Ids for item buffers, §4.11) */
void t3d_shade_flat(t3d_context *ctx, bool on);
enum t3d_cull { T3D_CULL_NONE, T3D_CULL_BACK, T3D_CULL_FRONT };
void t3d_cull(t3d_context *ctx, enum t3d_cull cull);
/* lines (§4.1, §4.4): width 1, 2 or 4 pixels. Depth cue (§4.1): the
 * intensity falls linearly from 1 at eye distance 'front' to 'far' at
 * 'back' (distances along the view direction under the projection in
 * effect when called), through the board's depth-cue table. Anti-aliasing
 * (Figure 10): a filter of 'radius' pixels (0.5 < radius <= 4) in the
 * same table. Both need T3D_BUFFER_TABLE. */
int t3d_line_width(t3d_context *ctx, int width);
int t3d_depth_cue(t3d_context *ctx, bool on, double front, double back,
		  double far);
int t3d_line_antialias(t3d_context *ctx, bool on, double radius);

/* Spheres (§4.3): a shaded sphere of the current colour at (x, y, z) in
 * the modelview's space, lit by the first enabled light (diffuse and the
 * material's specular highlight), or a flat disc with lighting off. Needs
 * T3D_BUFFER_TABLE and a screen smaller than the board's 1280 x 1024
 * quadrant (the x^2+y^2 table fills the table buffer; the square-root and
 * shading tables go beside the screen). Spheres crossing the near plane
 * are not drawn. */
int t3d_sphere(t3d_context *ctx, double x, double y, double z,
	       double radius);

/* Texture (§4.6, point sampled, perspective-correct): an image of 32-bit
 * texels (0xAARRGGBB, row by row) into slot 0 (256 x 256) or 1-7 (64 x
 * 64); t3d_texture(ctx, slot) maps it onto the following polygons (-1:
 * off), t3d_texcoord2f gives each vertex's (s, t) in image units (0..1
 * across the image, >= 0, wrapping). The texel is the pixel: lighting
 * and vertex colours do not apply. Needs T3D_BUFFER_TEXTURE and
 * T3D_BUFFER_TABLE. */
int t3d_texture_image(t3d_context *ctx, int slot, const uint32_t *texels);
int t3d_texture(t3d_context *ctx, int slot);
void t3d_texcoord2f(t3d_context *ctx, double s, double t);
/* Summed-area texture (§4.6, "filtered texture using summed area lookup
 * in system memory"): t3d_summed_area_image keeps a w x h image (1..4096
 * each way, 0xAARRGGBB) as summed-area tables in system memory;
 * t3d_summed_area_scene(ctx, draw, arg) calls draw (which draws the scene
 * without clearing) twice: the shading pass, where polygons drawn after
 * t3d_texture(ctx, T3D_SUMMED_AREA) are shaded as untextured ones (lit,
 * coloured), and the inverse-mapping pass, where only those polygons are
 * drawn again, in the board's u, v output mode into the buildup buffer
 * (EQUAL depth test: the visible ones); then reads the coordinates back,
 * averages per pixel a box of the image as large as the pixel's
 * footprint (t3d_texcoord2f: 0..1 across the image, >= 0, wrapping) and
 * multiplies the window by it (a pixel multiply, §4.5). Needs the depth
 * test on, T3D_BUFFER_Z, T3D_BUFFER_BUILDUP and T3D_BUFFER_TABLE; outside
 * the scene function such polygons are drawn shaded only. */
#define T3D_SUMMED_AREA 8
int t3d_summed_area_image(t3d_context *ctx, int w, int h,
			  const uint32_t *texels);
int t3d_summed_area_scene(t3d_context *ctx,
			  void (*draw)(t3d_context *ctx, void *arg), void *arg);
/* 2D lookup (§4.6): with t3d_lookup2d on, each vertex's t3d_texcoord2f
 * (s, t), 0..1, are two scene attributes interpolated across the polygon
 * and looked up in a 256 x 256 colour table (entry t * 255 << 8 | s *
 * 255, 0xRRGGBB) loaded with t3d_lookup2d_table; needs T3D_BUFFER_TABLE. */
int t3d_lookup2d_table(t3d_context *ctx, const uint32_t *rgb);
int t3d_lookup2d(t3d_context *ctx, bool on);

/* 12-bit pseudo colour (§4.2), selected per window: up to 16 tables of
 * 4096 colours (0xRRGGBB) in the context's TABLE buffer
 * (t3d_pseudocolor_table, slot 0..15); t3d_pseudocolor_window sets the
 * window's table (-1: off) for every context drawing into it, kept while
 * the window lives (TITAN-3D 1.1); with t3d_pseudocolor on, polygons,
 * lines and outline-only outlines take each vertex's t3d_index1f
 * (0..4095), interpolated, as the index into the window's table (then
 * depth cue and anti-aliasing scale lines as usual): lighting and vertex
 * colours do
 * not apply, texture and 2D lookup take precedence. A polygon drawn while
 * the window's mode is off, or whose table this context did not load, is
 * refused (T3D_EPACKET). Needs T3D_BUFFER_TABLE. */
int t3d_pseudocolor_table(t3d_context *ctx, int slot, const uint32_t *rgb);
int t3d_pseudocolor_window(t3d_context *ctx, int slot);
int t3d_pseudocolor(t3d_context *ctx, bool on);
void t3d_index1f(t3d_context *ctx, double index);

/* Compositing (§4.5). t3d_blend: polygons that follow are composited
 * over the window's pixels (Porter-Duff OVER on premultiplied colours)
 * with the alpha of their vertices (t3d_alpha, 0..1, default 1), written
 * to the pixels' alpha byte too. t3d_composite_image: a w x h image of
 * premultiplied 0xAARRGGBB pixels from system memory composited with a
 * Porter-Duff operator onto the window at (x, y) (a compute phase, §2.4). */
enum t3d_composite_op {
	T3D_OP_CLEAR, T3D_OP_SRC, T3D_OP_DST, T3D_OP_OVER, T3D_OP_OVER_REVERSE,
	T3D_OP_IN, T3D_OP_IN_REVERSE, T3D_OP_OUT, T3D_OP_OUT_REVERSE,
	T3D_OP_ATOP, T3D_OP_ATOP_REVERSE, T3D_OP_XOR, T3D_OP_PLUS
};
void t3d_alpha(t3d_context *ctx, double a);
void t3d_blend(t3d_context *ctx, bool on);
int t3d_composite_image(t3d_context *ctx, int x, int y, int w, int h,
			const uint32_t *premultiplied, enum t3d_composite_op op);

/* ---- visibility, clear, completion ---- */
int t3d_depth_test(t3d_context *ctx, bool on);
#define T3D_CLEAR_COLOR 0x1u
#define T3D_CLEAR_DEPTH 0x2u
int t3d_clear(t3d_context *ctx, unsigned what, double r, double g, double b,
	      double depth);
/* sends what is batched and waits for the server to check it (one round
 * trip: a refused packet is reported here, as T3D_EPACKET) */
int t3d_flush(t3d_context *ctx);
/* sends and waits until the board ran it (a FENCE and QueryFence);
 * returns the first error of anything sent since the last finish */
int t3d_finish(t3d_context *ctx);

/* Double buffering: with T3D_BUFFER_BUILDUP, t3d_draw_buffer(T3D_BACK)
 * draws into the buildup quadrant at the window's place and t3d_swap
 * copies it into the window (an area copy, §5's post rendering copy: the
 * video path's POST_COPY is the server's) and flushes. */
enum t3d_draw_buffer { T3D_FRONT = 0, T3D_BACK = 1 };
int t3d_draw_buffer(t3d_context *ctx, enum t3d_draw_buffer buf);
int t3d_swap(t3d_context *ctx);

/* Full-scene anti-aliasing (§4.8): calls draw(ctx, arg) once per sample
 * (1, 4 or 8) with the viewport moved by the sample's sub-pixel offset
 * (t3d_antialias_offsets; draw clears and draws the whole scene each
 * time), accumulates each pass into the buildup buffers with the board's
 * MAC (a box filter) and normalises the sum into the window. Needs
 * T3D_BUFFER_BUILDUP and T3D_BUFFER_BUILDUP2; not with the back buffer. */
int t3d_antialias_scene(t3d_context *ctx, int samples,
			void (*draw)(t3d_context *ctx, void *arg), void *arg);
/* the samples' offsets in pixels (x right, y down) into out[samples][2] */
int t3d_antialias_offsets(int samples, double (*out)[2]);
/* The same with a filter kernel: grid x grid samples (1..8 each way)
 * evenly over a width x width pixel support (1..4), each draw phase
 * weighted by the kernel at its offset, the 16-bit coefficients
 * normalised to sum to 1 (65536). t3d_antialias_filter_weights gives the
 * offsets and coefficients it would use (grid * grid of each). */
enum t3d_filter { T3D_FILTER_BOX, T3D_FILTER_TENT, T3D_FILTER_GAUSSIAN };
int t3d_antialias_filter(t3d_context *ctx, enum t3d_filter f, double width,
			 int grid, void (*draw)(t3d_context *ctx, void *arg),
			 void *arg);
int t3d_antialias_filter_weights(enum t3d_filter f, double width, int grid,
				 double (*off)[2], uint32_t *weight);
/* The sub-pixel offset (pixels, x right, y down) the context's drawing is
 * moved by: inside an anti-aliasing draw callback, the sample's; set it
 * on another context drawing into the same window to anti-alias what
 * that one draws (the accumulating context needs only the buildups). */
void t3d_subpixel_offset(t3d_context *ctx, double dx, double dy);
void t3d_get_subpixel_offset(const t3d_context *ctx, double *dx, double *dy);

/* Transparency (§4.7): draw(ctx, arg) draws the scene (without
 * clearing) twice per layer (first its opaque polygons alone, the depth
 * bound of the layers); its surfaces carry the transmission set with
 * t3d_transmission (0 opaque, the default, .. 1 clear). Each draw phase
 * finds the next closest layer by the two-depth visibility test against
 * the previous layer's depth in the buildup buffer, and a shading
 * integration phase (the MAC's multiply by the light let through, the
 * pixel add) adds it into the second buildup word; the colour (r, g, b)
 * shows through what is left. Stops after max_layers (1..255) draw phases
 * or when one draws nothing: nothing behind the nearest opaque polygon is
 * a layer, so the phases are the transparent layers in front of the
 * opaque surfaces plus one (lines and spheres are neither layers nor
 * bounds). Needs T3D_BUFFER_Z, T3D_BUFFER_BUILDUP and
 * T3D_BUFFER_BUILDUP2; lighting, texture and the depth test as usual.
 * Returns the number of layers drawn (the statistics' passes), or a
 * negative T3D_E* code. */
int t3d_transparency_scene(t3d_context *ctx, int max_layers, double r,
			   double g, double b,
			   void (*draw)(t3d_context *ctx, void *arg), void *arg);
void t3d_transmission(t3d_context *ctx, double t);
/* The same for transparent surfaces over what the window and the Z
 * buffer already hold (an opaque scene drawn before, by any means):
 * draw(ctx, arg) draws only the transparent surfaces; layers are peeled
 * from the back, each composited over the window. Returns the layers. */
int t3d_transparency_over(t3d_context *ctx, int max_layers,
			  void (*draw)(t3d_context *ctx, void *arg), void *arg);

/* Shadows (§4.9) by shadow volumes, per light source: model(ctx, arg)
 * draws the scene (without clearing; lit as the context's lights say),
 * casters(ctx, arg) calls t3d_shadow_volume for each shadow caster; the
 * library runs, for each of lights 0..nlights-1, the model draw phase lit
 * by that light alone, the shadow draw phase (depth count + 1 on the
 * volumes' front faces, - 1 on their back faces, where they are in front
 * of the scene) and the intensity phase keeping `attenuation` of the
 * light where the count is positive; several lights add up in the buildup
 * buffer. T3D_SHADOW_AMBIENT: the ambient term is not shadowed but a
 * threshold (pixel max with the ambient-only image); T3D_SHADOW_SPECULAR:
 * the lights' specular term in a pass of its own, removed in shadow. The
 * eye must be outside every volume. Needs T3D_BUFFER_Z, and
 * T3D_BUFFER_BUILDUP with more than one light or an option. */
#define T3D_SHADOW_AMBIENT 0x1u
#define T3D_SHADOW_SPECULAR 0x2u
typedef struct t3d_shadow_params {
	int nlights;        /* 1..T3D_MAX_LIGHTS */
	double attenuation; /* 0..1: the light's share kept in shadow */
	unsigned flags;
	double clear[3];    /* the background colour */
} t3d_shadow_params;
int t3d_shadow_scene(t3d_context *ctx, const t3d_shadow_params *p,
		     void (*model)(t3d_context *ctx, void *arg),
		     void (*casters)(t3d_context *ctx, void *arg), void *arg);
/* inside the model callback: the light whose pass is being drawn
 * (0..nlights-1), or -1 in the ambient-only pass. With several lights
 * each pass adds up, so surfaces that do not depend on the lights
 * (emissive: lighting off, texture) are drawn in colour in one pass and
 * in black (for their depth) in the others, or at 1 / nlights of their
 * colour in each. */
int t3d_shadow_pass(const t3d_context *ctx);
/* the shadow volume of a closed triangle mesh (vertices in the current
 * modelview's space, triangles counter-clockwise seen from outside) for
 * the light being drawn: its silhouette extruded `extent` away from the
 * light, closed by the extruded faces that look away from it */
int t3d_shadow_volume(t3d_context *ctx, const double (*v)[3], int nv,
		      const int (*tri)[3], int ntri, double extent);

/* CSG display (§4.10) of a normalised CSG tree: the union of products,
 * each the intersection of its primitives that do not subtract, minus
 * those that do. A primitive is a closed convex polyhedron that draw(ctx,
 * arg) draws (triangles or quads counter-clockwise seen from outside,
 * without clearing). One four-phase stage per primitive (first object
 * draw, rest of objects draw with the CSG flags, boolean phase, union);
 * the composite builds up in BUILDUP (starting as a copy of the window)
 * and the Z buffer and is copied to the window at the end: depth-buffered
 * over what the window and Z buffer hold, like any other drawing (clear
 * them before for a scene of its own). Needs T3D_BUFFER_Z, T3D_BUFFER_BUILDUP
 * and T3D_BUFFER_BUILDUP2. */
typedef struct t3d_csg_prim {
	void (*draw)(t3d_context *ctx, void *arg);
	void *arg;
	bool subtract; /* a difference (else an intersection) in its product */
	int product;   /* which product (subtree of the union) */
} t3d_csg_prim;
int t3d_csg_scene(t3d_context *ctx, const t3d_csg_prim *prims, int n);

/* Radiosity (§4.11): the board renders hemi-cubes (128 x 128, the side
 * faces 128 x 64) as item buffers of flat-shaded patches carrying their
 * Ids, two hemi-cubes packed in the 16-bit halves of each word of a
 * 384 x 128 rectangle at the window's top-left (drawn over; the window
 * must be at least that big and the context needs T3D_BUFFER_Z), read
 * back over the S_bus; the host sums the delta form factors and solves
 * by progressive refinement. */
#define T3D_HEMICUBE_RES 128
typedef struct t3d_patch {
	double v[4][3];    /* a planar convex quad, counter-clockwise seen
			    * from the side it emits and receives on */
	double reflect[3]; /* reflectance per channel, 0..1 */
	double emit[3];    /* emitted radiosity */
	double rad[3];     /* the solution's radiosity */
	double unshot[3];  /* radiosity not yet shot */
} t3d_patch;
typedef struct t3d_radiosity_info {
	int shots;              /* patches shot */
	int hemicube_passes;    /* board passes (one or two hemi-cubes) */
	double emitted_power[3], unshot_power[3]; /* sum of radiosity x area */
	uint64_t cells;         /* hemi-cube cells read back */
	double readback_s;      /* host seconds of the read-backs */
	double solve_s;         /* host seconds of the whole solution */
} t3d_radiosity_info;
/* rad = unshot = emit */
void t3d_radiosity_init(t3d_patch *p, int n);
/* shoots until max_shots patches were shot or no patch has more unshot
 * power than threshold x the emitted power; info (may be NULL) says
 * how it went */
int t3d_radiosity_solve(t3d_context *ctx, t3d_patch *p, int n,
			int max_shots, double threshold,
			t3d_radiosity_info *info);
/* count (1 or 2) hemi-cubes at point[h] facing normal[h] in one board
 * pass: F[h][j] is patch j's form factor from that point; self[h] (or
 * NULL) a patch to leave out (the one the point lies on) */
int t3d_hemicube_form_factors(t3d_context *ctx, const t3d_patch *p, int n,
			      int count, const double (*point)[3],
			      const double (*normal)[3], const int *self,
			      double *const *F, t3d_radiosity_info *info);
/* the solution Gouraud shaded: colour = radiosity x exposure, vertex
 * values the mean of the coplanar patches sharing the vertex */
int t3d_radiosity_draw(t3d_context *ctx, const t3d_patch *p, int n,
		       double exposure);

/* ---- read-back and statistics ---- */
enum t3d_read_buffer { T3D_READ_COLOR = 0, T3D_READ_DEPTH = 1,
		       T3D_READ_BACK = 2 };
/* w * h words, row by row: pixels 0xAARRGGBB, or depth as stored;
 * window-relative rectangle inside the window; finishes first */
int t3d_read_pixels(t3d_context *ctx, enum t3d_read_buffer buf, int x,
		    int y, int w, int h, uint32_t *out);

typedef struct t3d_stats {
	uint64_t submits, shm_submits, packets, errors, pixels, cycles;
	uint64_t page_ins, page_outs;
	uint32_t buffers;         /* TITAN3D_BUFFER_BIT set of the context */
	uint32_t last_error_offset;
	char last_error[256];     /* the last refused packet's message */
	/* client side */
	uint64_t triangles, quads, segments, spheres, clipped, culled;
	uint64_t passes;          /* draw phases of the multi-pass functions */
} t3d_stats;
int t3d_stats_get(t3d_context *ctx, t3d_stats *out);

#ifdef __cplusplus
}
#endif

#endif

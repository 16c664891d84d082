/*
 * teapot: the Utah teapot in fill and in outline drawing mode, side by
 * side, as in the paper's Figure 9 (§4.2: "fill only, outline only, and
 * combined fill and outline"). The fill is Gouraud shaded from a
 * directional light with a specular highlight (§5's shading on the host,
 * linear colour functions on the board); the outline is POLYLINE segments
 * along every patch quad's edges. --mode fill|outline|both draws one
 * teapot in that mode instead; both is fill with black outlines.
 * --double draws each frame in the back buffer and swaps (an area copy);
 * --aa N (1, 4, 8) anti-aliases the whole scene in N passes (§4.8);
 * --smooth anti-aliases the outlines themselves (§4.2, Figure 11: the
 * corner rules of anti-aliased polygon outlines).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "demo.h"
#include "teapot.h"

#define GRID 8

static bezier_grid grids[TEAPOT_PATCHES];
static int npatches;

static void quads(t3d_context *c, bool normals)
{
	for (int p = 0; p < npatches; p++) {
		const bezier_grid *g = &grids[p];
		int n = g->n;
		t3d_begin(c, T3D_QUADS);
		for (int i = 0; i < n; i++)
			for (int j = 0; j < n; j++) {
				int idx[4] = { i * (n + 1) + j, (i + 1) * (n + 1) + j,
					       (i + 1) * (n + 1) + j + 1,
					       i * (n + 1) + j + 1 };
				for (int k = 0; k < 4; k++) {
					const double *v = g->pos[idx[k]];
					if (normals) {
						const double *nv = g->nrm[idx[k]];
						t3d_normal3f(c, nv[0], nv[1], nv[2]);
					}
					t3d_vertex3f(c, v[0], v[1], v[2]);
				}
			}
		t3d_end(c);
	}
}

static void camera(t3d_context *c, int x, int w, int h, double angle)
{
	t3d_viewport(c, x, 0, w, h);
	t3d_matrix_mode(c, T3D_PROJECTION);
	t3d_load_identity(c);
	t3d_perspective(c, 30, (double)w / h, 4, 30);
	t3d_matrix_mode(c, T3D_MODELVIEW);
	t3d_load_identity(c);
	t3d_look_at(c, 0, -11, 5.5, 0, 0, 1.4, 0, 0, 1);
	/* the light is fixed in the scene, the teapot turns */
	t3d_light_directional(c, 0, -3, -4, 6);
	t3d_rotate(c, angle, 0, 0, 1);
}

static void draw(t3d_context *c, unsigned mode, int x, int w, int h,
		 double angle)
{
	static const double spec[3] = { 0.6, 0.6, 0.6 };

	camera(c, x, w, h, angle);
	t3d_polygon_mode(c, mode);
	if (mode == T3D_OUTLINE) {
		t3d_lighting(c, false);
		t3d_color3f(c, 0.75, 0.85, 1.0);
		quads(c, false);
		return;
	}
	t3d_lighting(c, true);
	t3d_color3f(c, 0.85, 0.3, 0.18);
	t3d_material(c, NULL, NULL, spec, 40);
	t3d_outline_color(c, 0, 0, 0);
	quads(c, true);
}

typedef struct frame {
	unsigned mode;
	int w, h;
	double angle;
} frame;

static void scene(t3d_context *c, void *arg)
{
	const frame *fr = arg;

	t3d_clear(c, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0.08, 0.09, 0.14, 1);
	if (fr->mode) {
		draw(c, fr->mode, 0, fr->w, fr->h, fr->angle);
	} else {
		draw(c, T3D_FILL, 0, fr->w / 2, fr->h, fr->angle);
		draw(c, T3D_OUTLINE, fr->w / 2, fr->w - fr->w / 2, fr->h,
		     fr->angle);
	}
}

int main(int argc, char **argv)
{
	demo d;
	teapot_patch patches[TEAPOT_PATCHES];

	bool dbl = false, smooth = false;
	int aa = 0;
	for (int i = 1; i < argc; i++) {
		dbl = dbl || !strcmp(argv[i], "--double");
		smooth = smooth || !strcmp(argv[i], "--smooth");
		if (!strcmp(argv[i], "--aa") && i + 1 < argc)
			aa = atoi(argv[i + 1]);
	}
	if (dbl && aa) {
		fprintf(stderr, "teapot: --double and --aa both need the "
			"buildup buffer\n");
		return 2;
	}
	if (!demo_open(&d, "teapot", argc, argv, 800, 400, T3D_BUFFER_Z |
		       (dbl ? T3D_BUFFER_BUILDUP : 0) |
		       (smooth ? T3D_BUFFER_TABLE : 0) |
		       (aa ? T3D_BUFFER_BUILDUP | T3D_BUFFER_BUILDUP2 : 0)))
		return 1;
	unsigned mode = 0; /* side by side */
	for (int i = 1; i < d.argc; i++) {
		if (!strcmp(d.argv[i], "--double") ||
		    !strcmp(d.argv[i], "--smooth")) {
			continue;
		} else if (!strcmp(d.argv[i], "--aa") && i + 1 < d.argc) {
			i++;
			continue;
		} else if (!strcmp(d.argv[i], "--mode") && i + 1 < d.argc) {
			const char *m = d.argv[++i];
			mode = !strcmp(m, "fill") ? T3D_FILL :
			       !strcmp(m, "outline") ? T3D_OUTLINE :
			       !strcmp(m, "both") ? (T3D_FILL | T3D_OUTLINE) : 99;
		} else {
			mode = 99;
		}
		if (mode == 99) {
			fprintf(stderr, "teapot: options: --mode fill|outline|both "
				"--double --aa 1|4|8 --smooth\n");
			return 2;
		}
	}
	npatches = teapot_patches(patches);
	for (int p = 0; p < npatches; p++)
		if (!bezier_tessellate(&patches[p], GRID, &grids[p])) {
			fprintf(stderr, "teapot: out of memory\n");
			return 1;
		}
	t3d_context *c = d.ctx;
	if (dbl)
		t3d_draw_buffer(c, T3D_BACK);
	t3d_depth_test(c, true);
	if (smooth && t3d_line_antialias(c, true, 1.5) != T3D_OK) {
		fprintf(stderr, "teapot: %s\n", t3d_error_message(c));
		return demo_close(&d) | 1;
	}
	t3d_ambient(c, 0.15, 0.15, 0.15);
	t3d_light_enable(c, 0, true);
	for (long f = 0; demo_next(&d, f); f++) {
		frame fr = { mode, d.w, d.h, 30 + 4.0 * (double)f };
		if (aa)
			t3d_antialias_scene(c, aa, scene, &fr);
		else
			scene(c, &fr);
		if ((dbl ? t3d_swap(c) : t3d_finish(c)) != T3D_OK) {
			fprintf(stderr, "teapot: %s\n", t3d_error_message(c));
			break;
		}
	}
	for (int p = 0; p < npatches; p++)
		bezier_free(&grids[p]);
	return demo_close(&d);
}

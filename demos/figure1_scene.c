/*
 * The Figure 1 scene (figure1_scene.h), shared by demos/figure1 and
 * bench/t3d_mp_bench: its room, objects, texture and the drawing of one
 * anti-aliasing sample on the scene context. Not a model of anything in
 * the paper: the application side of the combined picture.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "figure1_scene.h"

#define LAMP_Z 2.95
/* the lamp's area light as four point lights at its corners, each a
 * quarter of it: where a caster hides all four the umbra, where it hides
 * some the penumbra (§4.9's volumes per light source, summed) */
#define LAMP_LIGHTS 4

static int room(t3d_patch *p)
{
	static const double white[3] = { 0.75, 0.75, 0.72 };
	static const double red[3] = { 0.75, 0.18, 0.12 };
	static const double blue[3] = { 0.2, 0.3, 0.75 };
	const struct { double o[3], e1[3], e2[3]; const double *rho; } f[6] = {
		{ { 0, 0, 0 }, { 4, 0, 0 }, { 0, 4, 0 }, white },
		{ { 0, 0, 3 }, { 0, 4, 0 }, { 4, 0, 0 }, white },
		{ { 0, 4, 0 }, { 4, 0, 0 }, { 0, 0, 3 }, white },
		{ { 0, 0, 0 }, { 0, 0, 3 }, { 4, 0, 0 }, white },
		{ { 0, 0, 0 }, { 0, 4, 0 }, { 0, 0, 3 }, red },
		{ { 4, 0, 0 }, { 0, 0, 3 }, { 0, 4, 0 }, blue } };
	int m = 0;
	for (int k = 0; k < 6; k++)
		for (int j = 0; j < FIG_NP; j++)
			for (int i = 0; i < FIG_NP; i++) {
				const double st[4][2] = { { i, j }, { i + 1, j },
							  { i + 1, j + 1 }, { i, j + 1 } };
				memset(&p[m], 0, sizeof(p[m]));
				for (int q = 0; q < 4; q++)
					for (int a = 0; a < 3; a++)
						p[m].v[q][a] = f[k].o[a] +
							(f[k].e1[a] * st[q][0] +
							 f[k].e2[a] * st[q][1]) / FIG_NP;
				memcpy(p[m].reflect, f[k].rho, sizeof(p[m].reflect));
				/* the lamp: the ceiling's two middle rows' middle */
				if (k == 1 && (i == 2 || i == 3) && (j == 2 || j == 3))
					p[m].emit[0] = p[m].emit[1] = p[m].emit[2] = 14;
				m++;
			}
	return m;
}

static void make_texture(uint32_t *t)
{
	/* planks with a dark frame */
	for (int v = 0; v < 256; v++)
		for (int u = 0; u < 256; u++) {
			int plank = v / 32, grain = (u * 7 + plank * 53) % 23;
			int r = 170 + grain - 10 * (plank & 1), g = 120 + grain / 2, b = 60;
			if (v % 32 < 2 || u < 10 || u > 245 || v < 10 || v > 245)
				r = 70, g = 45, b = 20;
			t[v * 256 + u] = (uint32_t)(r << 16 | g << 8 | b);
		}
}

static void crate(t3d_context *c, const mesh *m)
{
	/* the box mesh's six faces as quads (corner order of shapes.c) */
	static const int f[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 },
				     { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
				     { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
	t3d_texture(c, 0);
	for (int i = 0; i < 6; i++) {
		double p[4][3];
		for (int k = 0; k < 4; k++)
			memcpy(p[k], m->v[f[i][k]], sizeof(p[k]));
		texture_quad(c, p);
	}
	t3d_texture(c, -1);
}

static void model(t3d_context *c, void *arg)
{
	struct fig *g = arg;
	/* the room's radiosity, the lamp's light included, a quarter in each
	 * corner light's pass, so each light's shadow takes away its share;
	 * the crate's texel (not modulated by the board) in the first pass,
	 * black in the others where only its depth matters */
	t3d_radiosity_draw(c, g->patches, g->np, 1.0 / LAMP_LIGHTS);
	if (t3d_shadow_pass(c) <= 0) {
		crate(c, g->crate);
	} else {
		t3d_color3f(c, 0, 0, 0);
		mesh_draw(c, g->crate);
	}
	t3d_lighting(c, true);
	t3d_color3f(c, 0.95, 0.8, 0.3);
	mesh_draw(c, g->ball);
	t3d_lighting(c, false);
}

static void casters(t3d_context *c, void *arg)
{
	struct fig *g = arg;
	mesh_shadow(c, g->crate, 8);
	mesh_shadow(c, g->ball_shadow, 8);
}

static void glass(t3d_context *c, void *arg)
{
	struct fig *g = arg;
	double sway = 8 * sin(0.3 * (double)g->frame);
	static const double tint[2][3] = { { 0.2, 0.85, 0.4 }, { 0.9, 0.3, 0.8 } };
	static const double at[2][3] = { { 1.75, 3.3, 10 }, { 2.7, 1.25, 35 } };
	for (int i = 0; i < 2; i++) {
		t3d_push_matrix(c);
		t3d_translate(c, at[i][0], at[i][1], 0);
		t3d_rotate(c, at[i][2] + sway, 0, 0, 1);
		t3d_color3f(c, tint[i][0], tint[i][1], tint[i][2]);
		t3d_transmission(c, 0.55);
		pane_quad(c, -0.45, 0.45, 0.02, 1.45);
		t3d_pop_matrix(c);
	}
	t3d_transmission(c, 0);
}

void fig_sample(t3d_context *acc, void *arg)
{
	struct fig *g = arg;
	t3d_context *c = g->scene;
	double dx, dy;
	t3d_get_subpixel_offset(acc, &dx, &dy);
	t3d_subpixel_offset(c, dx, dy);
	t3d_shadow_params p = { .nlights = LAMP_LIGHTS, .attenuation = 0.45,
				.clear = { 0, 0, 0 } };
	t3d_shadow_scene(c, &p, model, casters, g);
	t3d_transparency_over(c, 4, glass, g);
	t3d_finish(c);
}

bool fig_init(struct fig *g, t3d_conn *conn, Window win, int shots,
	      t3d_radiosity_info *info)
{
	memset(g, 0, sizeof(*g));
	g->scene = t3d_context_create(conn, win, T3D_BUFFER_Z |
		T3D_BUFFER_BUILDUP | T3D_BUFFER_BUILDUP2 | T3D_BUFFER_TABLE |
		T3D_BUFFER_TEXTURE);
	if (!g->scene) {
		fprintf(stderr, "figure1: %s\n", t3d_conn_error(conn));
		return false;
	}
	t3d_context *c = g->scene;
	g->np = room(g->patches);
	g->crate = mesh_box(2.3, 3.1, 2.0, 2.8, 0, 0.8);
	g->ball = mesh_sphere(1.15, 2.3, 0.55, 0.55, 32, 64);
	/* the ball's volume from a slightly smaller copy: its own faceted
	 * terminator then does not shadow its lit side */
	g->ball_shadow = mesh_sphere(1.15, 2.3, 0.55, 0.53, 32, 64);
	uint32_t *tex = malloc(256 * 256 * sizeof(uint32_t));
	if (!tex)
		return false;
	make_texture(tex);
	t3d_radiosity_init(g->patches, g->np);
	bool ok = t3d_texture_image(c, 0, tex) == T3D_OK &&
		  t3d_radiosity_solve(c, g->patches, g->np, shots, 2e-4,
				      info) == T3D_OK;
	free(tex);
	if (!ok) {
		fprintf(stderr, "figure1: %s\n", t3d_error_message(c));
		return false;
	}
	t3d_matrix_mode(c, T3D_PROJECTION);
	t3d_perspective(c, 62, 4.0 / 3, 0.05, 20);
	t3d_matrix_mode(c, T3D_MODELVIEW);
	double amb[3] = { 0.25, 0.25, 0.25 }, spec[3] = { 0.5, 0.5, 0.5 };
	t3d_material(c, amb, NULL, spec, 40);
	return true;
}

void fig_frame(struct fig *g, long frame)
{
	t3d_context *c = g->scene;
	g->frame = frame;
	t3d_load_identity(c);
	t3d_look_at(c, 2, 0.05, 1.7, 2, 4, 1.0, 0, 0, 1);
	const double d[3] = { 0.3, 0.3, 0.3 }, sp[3] = { 0.15, 0.15, 0.15 };
	for (int i = 0; i < LAMP_LIGHTS; i++) {
		t3d_light_point(c, i, i & 1 ? 2.6 : 1.4, i & 2 ? 2.6 : 1.4, LAMP_Z,
				1, 0, 0.05);
		t3d_light_color(c, i, d, sp);
		t3d_light_enable(c, i, true);
	}
}

void fig_fini(struct fig *g)
{
	mesh_free(g->crate);
	mesh_free(g->ball);
	mesh_free(g->ball_shadow);
	t3d_context_destroy(g->scene);
	g->scene = NULL;
}

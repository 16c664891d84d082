/*
 * shadows: shadow volumes (§4.9). A box, a sphere and a column stand on
 * a checkered floor under a light circling above them; each caster's
 * silhouette is extruded away from the light into a volume whose front
 * and back faces count up and down per pixel, and the compute phase
 * dims the pixels inside. --lights 2 adds a second, fixed light (each
 * light's image summed in the buildup buffer), --ambient thresholds the
 * shadows by the ambient image (pixel max), --specular adds the
 * highlights in a pass of their own; --no-shadows draws the same passes
 * without volumes (the lit picture the shadows are cut from).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "demo.h"
#include "shapes.h"

struct scene {
	mesh *box, *ball, *column;
	mesh *ball_shadow; /* a slightly smaller ball: no self-shadowing
			    * of its faceted terminator */
};

static void model(t3d_context *c, void *arg)
{
	const struct scene *s = arg;
	static const double a[3] = { 0.85, 0.85, 0.8 }, b[3] = { 0.45, 0.5, 0.6 };
	floor_draw(c, -6, 6, -6, 6, 0, 12, a, b);
	t3d_color3f(c, 0.9, 0.35, 0.2);
	mesh_draw(c, s->box);
	t3d_color3f(c, 0.3, 0.55, 0.95);
	mesh_draw(c, s->ball);
	t3d_color3f(c, 0.4, 0.85, 0.35);
	mesh_draw(c, s->column);
}

static void no_casters(t3d_context *c, void *arg)
{
	(void)c;
	(void)arg;
}

static void casters(t3d_context *c, void *arg)
{
	const struct scene *s = arg;
	mesh_shadow(c, s->box, 30);
	mesh_shadow(c, s->ball_shadow, 30);
	mesh_shadow(c, s->column, 30);
}

int main(int argc, char **argv)
{
	demo d;
	bool shadows = true;
	t3d_shadow_params p = { .nlights = 1, .attenuation = 0.35,
				.clear = { 0.05, 0.06, 0.1 } };

	if (!demo_open(&d, "shadows", argc, argv, 640, 480, T3D_BUFFER_Z |
		       T3D_BUFFER_BUILDUP))
		return 1;
	for (int i = 1; i < d.argc; i++) {
		const char *a = d.argv[i];
		if (!strcmp(a, "--lights") && i + 1 < d.argc) {
			p.nlights = atoi(d.argv[++i]);
			if (p.nlights < 1 || p.nlights > 2) {
				fprintf(stderr, "shadows: 1 or 2 lights\n");
				return 2;
			}
		} else if (!strcmp(a, "--ambient")) {
			p.flags |= T3D_SHADOW_AMBIENT;
		} else if (!strcmp(a, "--specular")) {
			p.flags |= T3D_SHADOW_SPECULAR;
		} else if (!strcmp(a, "--no-shadows")) {
			shadows = false;
		} else {
			fprintf(stderr, "shadows: unknown option '%s' (--lights N "
				"--ambient --specular --no-shadows)\n", a);
			return 2;
		}
	}
	struct scene s = { mesh_box(-2.2, -0.8, -1.0, 0.4, 0, 1.4),
			   mesh_sphere(1.2, -0.6, 0.9, 0.9, 24, 48),
			   mesh_cylinder(0.2, 1.8, 0.35, 0, 2.6, 20),
			   mesh_sphere(1.2, -0.6, 0.9, 0.86, 24, 48) };
	t3d_context *c = d.ctx;
	t3d_matrix_mode(c, T3D_PROJECTION);
	t3d_perspective(c, 45, (double)d.w / d.h, 1, 60);
	t3d_matrix_mode(c, T3D_MODELVIEW);
	t3d_lighting(c, true);
	t3d_ambient(c, 0.25, 0.25, 0.3);
	const double white[3] = { 0.9, 0.9, 0.85 }, spec[3] = { 0.6, 0.6, 0.6 };
	const double blue[3] = { 0.35, 0.4, 0.6 };
	double shine[3] = { 0.5, 0.5, 0.5 };
	for (long f = 0; demo_next(&d, f); f++) {
		t3d_load_identity(c);
		t3d_look_at(c, 2.5, -9, 6.5, 0, 0, 0.8, 0, 0, 1);
		double a = 0.6 + 0.05 * (double)f;
		t3d_light_point(c, 0, 4.5 * cos(a), 4.5 * sin(a), 6, 1, 0, 0);
		t3d_light_color(c, 0, white, spec);
		t3d_light_enable(c, 0, true);
		t3d_light_point(c, 1, -5, -3, 7, 1, 0, 0);
		t3d_light_color(c, 1, blue, spec);
		t3d_light_enable(c, 1, p.nlights > 1);
		t3d_material(c, NULL, NULL, shine, 40);
		int rc = t3d_shadow_scene(c, &p, model,
					  shadows ? casters : no_casters, &s);
		if (rc != T3D_OK || t3d_finish(c) != T3D_OK) {
			fprintf(stderr, "shadows: %s\n", t3d_error_message(c));
			break;
		}
	}
	mesh_free(s.box);
	mesh_free(s.ball);
	mesh_free(s.column);
	mesh_free(s.ball_shadow);
	return demo_close(&d);
}

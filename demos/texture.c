/*
 * texture: a textured, perspective-correct scene (§4.6, point sampling,
 * local texture): a checkered floor running to the horizon and a turning
 * cube, both mapped from the board's 256 x 256 texture table through its
 * inverse table, so the squares shrink with distance instead of bending
 * as an affine mapping would make them. With --summed-area the same
 * scene in the summed-area mode (§4.6): the board writes the divided u, v,
 * the library filters the texture from its summed-area tables in system
 * memory and multiplies the shaded image by it, so the squares near the
 * horizon blend to their mean colour instead of shimmering.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "demo.h"
#include "shapes.h"

static void make_texture(uint32_t *t)
{
	for (int v = 0; v < 256; v++)
		for (int u = 0; u < 256; u++) {
			bool dark = ((u >> 5) ^ (v >> 5)) & 1;
			int r = dark ? 40 + u / 4 : 230, g = dark ? 60 : 200 - v / 3;
			int b = dark ? 120 + v / 3 : 90 + u / 3;
			/* a frame round each square */
			if ((u & 31) == 0 || (v & 31) == 0)
				r = g = b = 20;
			t[v * 256 + u] = (uint32_t)(r << 16 | g << 8 | b);
		}
}

static void cube(t3d_context *c)
{
	/* the six faces as corners of the unit cube, +-1 */
	static const int f[6][4] = { { 0, 1, 3, 2 }, { 4, 6, 7, 5 },
				     { 0, 4, 5, 1 }, { 2, 3, 7, 6 },
				     { 0, 2, 6, 4 }, { 1, 5, 7, 3 } };
	for (int i = 0; i < 6; i++) {
		double p[4][3];
		for (int k = 0; k < 4; k++) {
			int v = f[i][k];
			p[k][0] = v & 1 ? 1 : -1;
			p[k][1] = v & 2 ? 1 : -1;
			p[k][2] = v & 4 ? 1 : -1;
		}
		texture_quad(c, p);
	}
}

struct scene {
	long frame;
	int slot; /* the texture: 0, or T3D_SUMMED_AREA */
};

static void draw(t3d_context *c, void *arg)
{
	const struct scene *sc = arg;

	t3d_load_identity(c);
	t3d_look_at(c, 0, -5, 1.6, 0, 2, 0.6, 0, 0, 1);
	t3d_texture(c, sc->slot);
	/* the floor: 12 x 12 tiles, one texture repeat each (the board
	 * wraps the texture, but coordinates start at 0 for each tile) */
	for (int i = -6; i < 6; i++)
		for (int j = -2; j < 10; j++) {
			double p[4][3] = { { 2.0 * i, 2.0 * j, 0 },
					   { 2.0 * i + 2, 2.0 * j, 0 },
					   { 2.0 * i + 2, 2.0 * j + 2, 0 },
					   { 2.0 * i, 2.0 * j + 2, 0 } };
			texture_quad(c, p);
		}
	t3d_push_matrix(c);
	t3d_translate(c, 0, 2, 1.2);
	t3d_rotate(c, 20 + 3.0 * (double)sc->frame, 0, 0, 1);
	t3d_rotate(c, 30, 1, 0, 0);
	t3d_scale(c, 0.7, 0.7, 0.7);
	cube(c);
	t3d_pop_matrix(c);
	t3d_texture(c, -1);
}

int main(int argc, char **argv)
{
	demo d;
	bool summed = false;

	for (int i = 1; i < argc; i++)
		summed |= strcmp(argv[i], "--summed-area") == 0;
	if (!demo_open(&d, "texture", argc, argv, 640, 480, T3D_BUFFER_Z |
		       T3D_BUFFER_TABLE | T3D_BUFFER_TEXTURE |
		       (summed ? T3D_BUFFER_BUILDUP : 0)))
		return 1;
	if (d.argc > 1 + summed ||
	    (d.argc > 1 && strcmp(d.argv[1], "--summed-area"))) {
		fprintf(stderr, "texture: the one option is --summed-area\n");
		return 2;
	}
	uint32_t *tex = malloc(256 * 256 * sizeof(uint32_t));
	if (!tex)
		return 1;
	make_texture(tex);
	t3d_context *c = d.ctx;
	if ((summed ? t3d_summed_area_image(c, 256, 256, tex)
		    : t3d_texture_image(c, 0, tex)) != T3D_OK) {
		fprintf(stderr, "texture: %s\n", t3d_error_message(c));
		free(tex);
		return demo_close(&d) | 1;
	}
	free(tex);
	t3d_matrix_mode(c, T3D_PROJECTION);
	t3d_perspective(c, 50, (double)d.w / d.h, 0.5, 60);
	t3d_matrix_mode(c, T3D_MODELVIEW);
	t3d_depth_test(c, true);
	for (long f = 0; demo_next(&d, f); f++) {
		struct scene sc = { f, summed ? T3D_SUMMED_AREA : 0 };
		t3d_clear(c, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0.45, 0.6, 0.85, 1);
		/* the texel is the pixel in the point-sampled mode; the
		 * summed-area mode multiplies the shade (white) by it */
		t3d_color3f(c, 1, 1, 1);
		if (summed)
			t3d_summed_area_scene(c, draw, &sc);
		else
			draw(c, &sc);
		if (t3d_finish(c) != T3D_OK) {
			fprintf(stderr, "texture: %s\n", t3d_error_message(c));
			break;
		}
	}
	return demo_close(&d);
}

/*
 * radiosity: a Cornell-style room lit by global illumination (§4.11).
 * Walls (red left, green right, white elsewhere) and a block are cut
 * into patches; the board renders two hemi-cubes per pass as item
 * buffers of patch Ids, the host sums their delta form factors and
 * shoots the patches with the most unshot light (progressive
 * refinement), and the solution is drawn Gouraud shaded. The colour
 * bleeding of the walls onto the floor, ceiling and block is the
 * interreflection. --shots N (default 1000), --patches N per wall side
 * (default 8).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "demo.h"

static int add_face(t3d_patch *p, int m, const double o[3],
		    const double e1[3], const double e2[3], int n,
		    const double rho[3])
{
	for (int j = 0; j < n; j++)
		for (int i = 0; i < n; i++) {
			const double st[4][2] = { { i, j }, { i + 1, j },
						  { i + 1, j + 1 }, { i, j + 1 } };
			memset(&p[m], 0, sizeof(p[m]));
			for (int k = 0; k < 4; k++)
				for (int a = 0; a < 3; a++)
					p[m].v[k][a] = o[a] + (e1[a] * st[k][0] +
							       e2[a] * st[k][1]) / n;
			memcpy(p[m].reflect, rho, sizeof(p[m].reflect));
			m++;
		}
	return m;
}

/* the room 0..4 x 0..4 x 0..3 (faces inwards) and a block on the floor
 * (faces outwards); returns the patch count */
static int room(t3d_patch *p, int n)
{
	static const double white[3] = { 0.75, 0.75, 0.72 };
	static const double red[3] = { 0.75, 0.18, 0.12 };
	static const double green[3] = { 0.15, 0.6, 0.2 };
	static const double grey[3] = { 0.7, 0.7, 0.65 };
	const double X = 4, Y = 4, Z = 3;
	struct { double o[3], e1[3], e2[3]; const double *rho; } f[] = {
		{ { 0, 0, 0 }, { X, 0, 0 }, { 0, Y, 0 }, white },  /* floor */
		{ { 0, 0, Z }, { 0, Y, 0 }, { X, 0, 0 }, white },  /* ceiling */
		{ { 0, Y, 0 }, { X, 0, 0 }, { 0, 0, Z }, white },  /* back */
		{ { 0, 0, 0 }, { 0, 0, Z }, { X, 0, 0 }, white },  /* front */
		{ { 0, 0, 0 }, { 0, Y, 0 }, { 0, 0, Z }, red },    /* left */
		{ { X, 0, 0 }, { 0, 0, Z }, { 0, Y, 0 }, green },  /* right */
		/* the block x 2.2..3.2, y 1.8..2.8, z 0..1.4 */
		{ { 2.2, 1.8, 1.4 }, { 1, 0, 0 }, { 0, 1, 0 }, grey },
		{ { 2.2, 1.8, 0 }, { 1, 0, 0 }, { 0, 0, 1.4 }, grey },
		{ { 2.2, 2.8, 0 }, { 0, 0, 1.4 }, { 1, 0, 0 }, grey },
		{ { 2.2, 1.8, 0 }, { 0, 0, 1.4 }, { 0, 1, 0 }, grey },
		{ { 3.2, 1.8, 0 }, { 0, 1, 0 }, { 0, 0, 1.4 }, grey },
	};
	int m = 0;
	for (size_t k = 0; k < sizeof(f) / sizeof(f[0]); k++)
		m = add_face(p, m, f[k].o, f[k].e1, f[k].e2, k < 6 ? n : n / 2,
			     f[k].rho);
	/* the lamp: the ceiling's middle patches */
	int ceil0 = n * n;
	for (int j = 0; j < n; j++)
		for (int i = 0; i < n; i++) {
			t3d_patch *q = &p[ceil0 + j * n + i];
			double cx = (q->v[0][0] + q->v[2][0]) / 2;
			double cy = (q->v[0][1] + q->v[2][1]) / 2;
			if (fabs(cx - 2) < 0.6 && fabs(cy - 2) < 0.6)
				q->emit[0] = q->emit[1] = 24, q->emit[2] = 20;
		}
	return m;
}

int main(int argc, char **argv)
{
	demo d;
	int shots = 1000, n = 8;

	if (!demo_open(&d, "radiosity", argc, argv, 640, 480, T3D_BUFFER_Z))
		return 1;
	for (int i = 1; i < d.argc; i++) {
		if (!strcmp(d.argv[i], "--shots") && i + 1 < d.argc) {
			shots = atoi(d.argv[++i]);
		} else if (!strcmp(d.argv[i], "--patches") && i + 1 < d.argc) {
			n = atoi(d.argv[++i]);
			if (n < 2 || n > 24) {
				fprintf(stderr, "radiosity: 2..24 patches a side\n");
				return 2;
			}
		} else {
			fprintf(stderr, "radiosity: unknown option '%s' (--shots N "
				"--patches N)\n", d.argv[i]);
			return 2;
		}
	}
	t3d_patch *p = calloc((size_t)(6 * n * n + 5 * (n / 2) * (n / 2)),
			      sizeof(*p));
	if (!p)
		return 1;
	int np = room(p, n);
	t3d_context *c = d.ctx;
	t3d_radiosity_init(p, np);
	t3d_radiosity_info info;
	if (t3d_radiosity_solve(c, p, np, shots, 1e-4, &info) != T3D_OK) {
		fprintf(stderr, "radiosity: %s\n", t3d_error_message(c));
		free(p);
		return demo_close(&d) | 1;
	}
	printf("radiosity: %d patches, %d shots in %d board passes, %.2f s; "
	       "%.1f%% of the light unshot; read-back %.1f MCells/s\n", np,
	       info.shots, info.hemicube_passes, info.solve_s,
	       100 * info.unshot_power[0] / info.emitted_power[0],
	       info.cells / info.readback_s / 1e6);
	t3d_matrix_mode(c, T3D_PROJECTION);
	t3d_perspective(c, 62, (double)d.w / d.h, 0.05, 20);
	t3d_matrix_mode(c, T3D_MODELVIEW);
	t3d_depth_test(c, true);
	t3d_cull(c, T3D_CULL_BACK);
	for (long f = 0; demo_next(&d, f); f++) {
		t3d_clear(c, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0, 0, 0, 1);
		t3d_load_identity(c);
		double a = 0.08 * sin(0.2 * (double)f);
		t3d_look_at(c, 2 + 0.4 * sin(a), 0.05, 1.7, 2, 4, 1.25 + a, 0, 0, 1);
		t3d_radiosity_draw(c, p, np, 1.15);
		if (t3d_finish(c) != T3D_OK) {
			fprintf(stderr, "radiosity: %s\n", t3d_error_message(c));
			break;
		}
	}
	free(p);
	return demo_close(&d);
}

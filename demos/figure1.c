/*
 * figure1: the paper's Figure 1 kind of picture, every advanced
 * algorithm in one frame. A room lit by global illumination (§4.11: its
 * walls solved by board hemi-cubes and progressive refinement, drawn
 * Gouraud shaded), a procedurally textured crate (§4.6) and a lit ball
 * casting shadows of the ceiling lamp onto the floor (§4.9, shadow
 * volumes of four lights at the lamp's corners: umbra and penumbra),
 * two tinted glass panes (§4.7, peeled layer by layer over the opaque
 * scene), and the whole picture anti-aliased (§4.8): this demo's own
 * context on the window accumulates the scene context's frames
 * (figure1_scene.c), each drawn at one sub-pixel offset of the filter
 * kernel. --grid N (samples N x N, default 3), --no-aa.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "demo.h"
#include "figure1_scene.h"

int main(int argc, char **argv)
{
	demo d;
	int grid = 3;
	bool aa = true;

	if (!demo_open(&d, "figure1", argc, argv, 640, 480,
		       T3D_BUFFER_BUILDUP | T3D_BUFFER_BUILDUP2))
		return 1;
	for (int i = 1; i < d.argc; i++) {
		if (!strcmp(d.argv[i], "--grid") && i + 1 < d.argc) {
			grid = atoi(d.argv[++i]);
		} else if (!strcmp(d.argv[i], "--no-aa")) {
			aa = false;
		} else {
			fprintf(stderr, "figure1: unknown option '%s' (--grid N "
				"--no-aa)\n", d.argv[i]);
			return 2;
		}
	}
	static struct fig g;
	t3d_radiosity_info info;
	if (!fig_init(&g, d.conn, d.win, 500, &info)) {
		fig_fini(&g);
		return demo_close(&d) | 1;
	}
	printf("figure1: radiosity %d patches, %d shots in %d board passes\n",
	       g.np, info.shots, info.hemicube_passes);
	for (long f = 0; demo_next(&d, f); f++) {
		fig_frame(&g, f);
		int rc = T3D_OK;
		if (aa)
			rc = t3d_antialias_filter(d.ctx, T3D_FILTER_TENT, 2, grid,
						  fig_sample, &g);
		else
			fig_sample(d.ctx, &g);
		if (rc != T3D_OK || t3d_error(g.scene) ||
		    t3d_finish(d.ctx) != T3D_OK) {
			fprintf(stderr, "figure1: %s%s\n", t3d_error_message(d.ctx),
				t3d_error_message(g.scene));
			break;
		}
	}
	fig_fini(&g);
	return demo_close(&d);
}

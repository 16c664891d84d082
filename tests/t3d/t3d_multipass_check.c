/*
 * The multi-pass algorithms of §4.7-§4.11 on a running Xtitan
 * (tests/t3d/run), each against an image or value computed here
 * independently of libtitan3d: the blended colour of two overlapping
 * transparent quads from the transmission model, in either drawing
 * order; monotone coverage across an anti-aliased edge; a box's shadow
 * on a plane from the light's projection of its corners; the cavity of a
 * sphere minus a box at pixels and depths worked out from the geometry;
 * and the radiosity solution's form factors against the analytic ones
 * for parallel squares and its energy balance in a closed box. Prints
 * PASS/FAIL lines and "N passed, N failed"; exits 1 on any failure.
 */
#include <stdio.h>
#include <string.h>

#include "mp_check.h"

int main(int argc, char **argv)
{
	const char *display = NULL;
	const char *only = NULL;

	for (int i = 1; i + 1 < argc; i++)
		if (!strcmp(argv[i], "-display"))
			display = argv[++i];
		else if (!strcmp(argv[i], "--only"))
			only = argv[++i];
	Display *dpy = XOpenDisplay(display);
	if (!dpy) {
		fprintf(stderr, "cannot open display\n");
		return 2;
	}
	t3d_conn *conn = t3d_open(dpy);
	if (t3d_conn_error(conn)) {
		printf("FAIL t3d_open: %s\n0 passed, 1 failed\n",
		       t3d_conn_error(conn));
		return 1;
	}
	if (!only || !strcmp(only, "facing"))
		check_facing(dpy, conn);
	if (!only || !strcmp(only, "transparency"))
		check_transparency(dpy, conn);
	if (!only || !strcmp(only, "fsaa"))
		check_fsaa_edge(dpy, conn);
	if (!only || !strcmp(only, "shadows"))
		check_shadows(dpy, conn);
	if (!only || !strcmp(only, "shadows"))
		check_shadow_lights(dpy, conn);
	if (!only || !strcmp(only, "shadows"))
		check_shadow_specular(dpy, conn);
	if (!only || !strcmp(only, "csg"))
		check_csg(dpy, conn);
	if (!only || !strcmp(only, "radiosity"))
		check_radiosity(dpy, conn);
	if (!only || !strcmp(only, "errors"))
		check_errors(dpy, conn);
	t3d_close(conn);
	XCloseDisplay(dpy);
	printf("%d passed, %d failed\n", passed, failed);
	return failed ? 1 : 0;
}

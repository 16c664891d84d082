/*
 * t3d_mp_bench: the multi-pass algorithms of §4.7-§4.11 through
 * libtitan3d on a running Xtitan, for scripts/bench --3d. For each
 * algorithm a 640 x 480 scene like its demo's is drawn frame after frame
 * for about --ms milliseconds and it prints
 *
 *   mp NAME host_ms=T model_ms=T passes=N pixels=N page_ins=N
 *
 * the host's wall-clock time per frame (through t3d_finish), the cycle
 * model's time for the real board (the context's board cycles, the
 * busiest IPE's, at 40 MHz), the draw phases per frame, the pixels the
 * board wrote and the quadrants paged in (§6: more buffers than physical
 * quadrants). Radiosity's frame is one board pass of two hemi-cubes;
 * figure1's the demo's combined picture (3 x 3 samples, both contexts'
 * cycles and passes);
 * the hemi-cube read-back is measured on its own:
 *
 *   mp readback host_mcells=R model_mcells=R paper_mcells=64
 *
 * host: cells (two 16-bit cells a word) per second of ReadPixels of the
 * 384 x 128 item buffer; model: the cycle model's limits for the DMA
 * (the busiest IPE at 40 MHz, the busiest pixel bus at 64 MBytes/s, the
 * S_bus at 128 MBytes/s: GetStatistics' per-IPE and per-IOP cycles and
 * DMA bytes out) against the paper's 64 MCells/s.
 *
 *   t3d_mp_bench [-display NAME] [--ms N]
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <X11/Xlibint.h>

#include "figure1_scene.h"
#include "shapes.h"
#include "t3d_reply.h"
#include "titan3d.h"
#include "titan3dproto.h"

#define W 640
#define H 480
#define CLOCK_HZ 40e6

static double now_s(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + ts.tv_nsec * 1e-9;
}

struct scene {
	mesh *sphere, *box, *cyl, *cube;
	long frame;
	t3d_patch *patches;
	int np;
};

/* ---- the scenes ---- */

/* the checkered floor and the orange sphere every scene stands on */
static void floor_sphere(t3d_context *c, const struct scene *s)
{
	static const double a[3] = { 0.85, 0.85, 0.8 }, b[3] = { 0.25, 0.3, 0.4 };
	floor_draw(c, -5, 5, -5, 5, 0, 10, a, b);
	t3d_color3f(c, 1.0, 0.55, 0.1);
	mesh_draw(c, s->sphere);
}

static void glass(t3d_context *c, void *arg)
{
	const struct scene *s = arg;
	t3d_transmission(c, 0);
	floor_sphere(c, s);
	t3d_color3f(c, 0.9, 0.9, 1.0);
	t3d_transmission(c, 0.6);
	mesh_draw(c, s->cube);
	t3d_transmission(c, 0);
}

static void model(t3d_context *c, void *arg)
{
	const struct scene *s = arg;
	floor_sphere(c, s);
	t3d_color3f(c, 0.3, 0.5, 0.9);
	mesh_draw(c, s->box);
}

static void opaque(t3d_context *c, void *arg)
{
	t3d_clear(c, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0.05, 0.05, 0.1, 1);
	model(c, arg);
}

static void casters(t3d_context *c, void *arg)
{
	const struct scene *s = arg;
	mesh_shadow(c, s->sphere, 30);
	mesh_shadow(c, s->box, 30);
}

static void csg_sphere(t3d_context *c, void *arg)
{
	const struct scene *s = arg;
	t3d_color3f(c, 0.95, 0.7, 0.2);
	mesh_draw(c, s->sphere);
}

static void csg_cyl(t3d_context *c, void *arg)
{
	const struct scene *s = arg;
	t3d_color3f(c, 0.2, 0.8, 0.9);
	mesh_draw(c, s->cyl);
}

static void csg_box(t3d_context *c, void *arg)
{
	const struct scene *s = arg;
	t3d_color3f(c, 0.9, 0.3, 0.4);
	mesh_draw(c, s->box);
}

static void camera(t3d_context *c, long f)
{
	t3d_matrix_mode(c, T3D_PROJECTION);
	t3d_load_identity(c);
	t3d_perspective(c, 45, (double)W / H, 1, 40);
	t3d_matrix_mode(c, T3D_MODELVIEW);
	t3d_load_identity(c);
	double a = 0.4 + 0.01 * (double)f;
	t3d_look_at(c, 6.5 * sin(a), -6.5 * cos(a), 4.2, 0, 0, 0.9, 0, 0, 1);
	t3d_light_point(c, 0, 3, -2, 6, 1, 0, 0);
	t3d_light_enable(c, 0, true);
	t3d_lighting(c, true);
}

static int frame(t3d_context *c, const char *name, struct scene *s)
{
	camera(c, s->frame++);
	if (!strcmp(name, "transparency"))
		return t3d_transparency_scene(c, 6, 0.1, 0.1, 0.15, glass, s) < 0;
	if (!strcmp(name, "fsaa"))
		return t3d_antialias_filter(c, T3D_FILTER_TENT, 2, 4, opaque, s);
	if (!strcmp(name, "shadows")) {
		t3d_shadow_params p = { .nlights = 1, .attenuation = 0.35,
					.clear = { 0.05, 0.05, 0.1 } };
		return t3d_shadow_scene(c, &p, model, casters, s);
	}
	if (!strcmp(name, "csg")) {
		t3d_csg_prim pr[3] = { { csg_sphere, s, false, 0 },
				       { csg_cyl, s, true, 0 },
				       { csg_box, s, true, 0 } };
		t3d_depth_test(c, true);
		t3d_clear(c, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0.05, 0.05, 0.1, 1);
		return t3d_csg_scene(c, pr, 3);
	}
	/* radiosity: one board pass of two hemi-cubes at patches 0 and 1 */
	static double *F0;
	if (!F0)
		F0 = malloc((size_t)s->np * 2 * sizeof(double));
	double *F[2] = { F0, F0 + s->np }, pt[2][3], nn[2][3];
	int self[2] = { (int)(s->frame % s->np), (int)((s->frame + 7) % s->np) };
	for (int h = 0; h < 2; h++) {
		const t3d_patch *q = &s->patches[self[h]];
		double e1[3], e2[3];
		for (int k = 0; k < 3; k++) {
			pt[h][k] = (q->v[0][k] + q->v[1][k] + q->v[2][k] + q->v[3][k]) / 4;
			e1[k] = q->v[2][k] - q->v[0][k];
			e2[k] = q->v[3][k] - q->v[1][k];
		}
		nn[h][0] = e1[1] * e2[2] - e1[2] * e2[1];
		nn[h][1] = e1[2] * e2[0] - e1[0] * e2[2];
		nn[h][2] = e1[0] * e2[1] - e1[1] * e2[0];
	}
	return t3d_hemicube_form_factors(c, s->patches, s->np, 2,
					 (const double (*)[3])pt,
					 (const double (*)[3])nn, self, F, NULL);
}

/* a closed room of n x n patches a wall */
static int room(t3d_patch *p, int n)
{
	static const double f[6][3][3] = {
		{ { 0, 0, 0 }, { 4, 0, 0 }, { 0, 4, 0 } },
		{ { 0, 0, 3 }, { 0, 4, 0 }, { 4, 0, 0 } },
		{ { 0, 0, 0 }, { 0, 0, 3 }, { 4, 0, 0 } },
		{ { 0, 4, 0 }, { 4, 0, 0 }, { 0, 0, 3 } },
		{ { 0, 0, 0 }, { 0, 4, 0 }, { 0, 0, 3 } },
		{ { 4, 0, 0 }, { 0, 0, 3 }, { 0, 4, 0 } } };
	int m = 0;
	for (int k = 0; k < 6; k++)
		for (int j = 0; j < n; j++)
			for (int i = 0; i < n; i++) {
				const double st[4][2] = { { i, j }, { i + 1, j },
							  { i + 1, j + 1 }, { i, j + 1 } };
				memset(&p[m], 0, sizeof(p[m]));
				for (int q = 0; q < 4; q++)
					for (int a = 0; a < 3; a++)
						p[m].v[q][a] = f[k][0][a] +
							(f[k][1][a] * st[q][0] +
							 f[k][2][a] * st[q][1]) / n;
				m++;
			}
	return m;
}

/* ---- GetStatistics, for the read-back's cycle model ---- */

static bool board_stats(Display *dpy, int major, uint64_t *dma_out,
			uint64_t *ipe, int *nipe, uint64_t *iop, int *niop)
{
	xTitan3DGetStatisticsReq *req;
	xTitan3DGetStatisticsReply rep;

	LockDisplay(dpy);
	GetReq(Titan3DGetStatistics, req);
	req->reqType = (CARD8)major;
	req->titanReqType = X_Titan3DGetStatistics;
	req->screen = (CARD16)DefaultScreen(dpy);
	uint32_t *buf = t3d_reply_read(dpy, (xReply *)&rep);
	if (!buf)
		return false;
#define CTR(i) ((uint64_t)buf[2 * (i)] << 32 | buf[2 * (i) + 1])
	*dma_out = CTR(TITAN3D_STAT_DMA_BYTES_OUT);
	size_t at = (size_t)rep.numScalars + rep.numOpcodes + rep.numPces +
		    rep.numIpes; /* the per-IPE cycles follow the pixels */
	*nipe = rep.numIpes < 64 ? rep.numIpes : 64;
	*niop = rep.numIops < 16 ? rep.numIops : 16;
	for (int i = 0; i < *nipe; i++)
		ipe[i] = CTR(at + (size_t)i);
	for (int i = 0; i < *niop; i++)
		iop[i] = CTR(at + rep.numIpes + (size_t)i);
#undef CTR
	free(buf);
	return true;
}

static void readback(Display *dpy, t3d_context *c, double ms)
{
	int major, ev, err;
	if (!XQueryExtension(dpy, "TITAN-3D", &major, &ev, &err)) {
		printf("# no TITAN-3D for GetStatistics\n");
		return;
	}
	uint32_t *cells = malloc(384 * 128 * 4);
	uint64_t d0, d1, i0[64], i1[64], o0[16], o1[16];
	int ni, no;
	if (!cells || !board_stats(dpy, major, &d0, i0, &ni, o0, &no))
		return;
	long n = 0;
	double t0 = now_s(), t1;
	do {
		t3d_read_pixels(c, T3D_READ_COLOR, 0, 0, 384, 128, cells);
		n++;
		t1 = now_s();
	} while ((t1 - t0) * 1e3 < ms || n < 5);
	board_stats(dpy, major, &d1, i1, &ni, o1, &no);
	double ipe = 0, iop = 0;
	for (int i = 0; i < ni; i++)
		ipe = fmax(ipe, (double)(i1[i] - i0[i]));
	for (int i = 0; i < no; i++)
		iop = fmax(iop, (double)(o1[i] - o0[i]));
	double model = fmax(ipe / CLOCK_HZ, fmax(iop * 4 / 64e6,
					      (double)(d1 - d0) / 128e6));
	double ncells = (double)n * 384 * 128 * 2;
	printf("mp readback host_mcells=%.4g model_mcells=%.4g paper_mcells=64 "
	       "reads=%ld dma_bytes=%llu\n", ncells / (t1 - t0) / 1e6,
	       model > 0 ? ncells / model / 1e6 : 0, n,
	       (unsigned long long)(d1 - d0));
	free(cells);
}

int main(int argc, char **argv)
{
	double ms = 300;
	const char *display = NULL;
	for (int i = 1; i + 1 < argc; i++) {
		if (!strcmp(argv[i], "-display"))
			display = argv[++i];
		else if (!strcmp(argv[i], "--ms"))
			ms = atof(argv[++i]);
	}
	Display *dpy = XOpenDisplay(display);
	if (!dpy) {
		fprintf(stderr, "t3d_mp_bench: cannot open display\n");
		return 2;
	}
	XSetWindowAttributes a = { .background_pixel = 0,
				   .event_mask = StructureNotifyMask };
	Window win = XCreateWindow(dpy, DefaultRootWindow(dpy), 0, 0, W, H, 0,
				   24, InputOutput, CopyFromParent,
				   CWBackPixel | CWEventMask, &a);
	XMapWindow(dpy, win);
	XEvent e;
	do
		XNextEvent(dpy, &e);
	while (e.type != MapNotify);
	t3d_conn *conn = t3d_open(dpy);
	t3d_context *c = t3d_conn_error(conn) ? NULL :
		t3d_context_create(conn, win, T3D_BUFFER_Z | T3D_BUFFER_BUILDUP |
				   T3D_BUFFER_BUILDUP2);
	if (!c) {
		fprintf(stderr, "t3d_mp_bench: %s\n", t3d_conn_error(conn));
		return 1;
	}
	struct scene s = { mesh_sphere(0, 0, 0.9, 0.8, 16, 32),
			   mesh_box(-0.5, 1.6, -1.6, 0.3, 0.55, 2),
			   mesh_cylinder(0, 0, 0.4, -1, 3, 24),
			   mesh_box(-1.2, 1.2, -1.2, 1.2, 0.05, 2.0), 0, NULL, 0 };
	s.patches = calloc(6 * 8 * 8, sizeof(t3d_patch));
	s.np = room(s.patches, 8);
	printf("# %dx%d window; model: the context's board cycles (busiest IPE) "
	       "at 40 MHz\n", W, H);
	static const char *names[] = { "transparency", "fsaa", "shadows", "csg",
				       "radiosity" };
	for (size_t k = 0; k < sizeof(names) / sizeof(names[0]); k++) {
		t3d_stats st0, st1;
		if (frame(c, names[k], &s) || t3d_finish(c) != T3D_OK) {
			printf("# %s failed: %s\n", names[k], t3d_error_message(c));
			continue;
		}
		t3d_stats_get(c, &st0);
		long n = 0;
		double t0 = now_s(), t1;
		do {
			frame(c, names[k], &s);
			t3d_finish(c);
			n++;
			t1 = now_s();
		} while ((t1 - t0) * 1e3 < ms || n < 3);
		t3d_stats_get(c, &st1);
		printf("mp %s host_ms=%.4g model_ms=%.4g passes=%.4g pixels=%.4g "
		       "page_ins=%.4g frames=%ld\n", names[k], (t1 - t0) * 1e3 / n,
		       (double)(st1.cycles - st0.cycles) / CLOCK_HZ * 1e3 / n,
		       (double)(st1.passes - st0.passes) / n,
		       (double)(st1.pixels - st0.pixels) / n,
		       (double)(st1.page_ins - st0.page_ins) / n, n);
	}
	/* the Figure 1 scene: both contexts' board time and passes */
	static struct fig g;
	t3d_radiosity_info info;
	if (fig_init(&g, conn, win, 300, &info)) {
		t3d_stats a0, a1, b0, b1;
		long n = 0;
		t3d_stats_get(c, &a0);
		t3d_stats_get(g.scene, &b0);
		double t0 = now_s(), t1;
		do {
			fig_frame(&g, n);
			t3d_antialias_filter(c, T3D_FILTER_TENT, 2, 3, fig_sample, &g);
			t3d_finish(c);
			n++;
			t1 = now_s();
		} while ((t1 - t0) * 1e3 < ms || n < 3);
		t3d_stats_get(c, &a1);
		t3d_stats_get(g.scene, &b1);
		if (t3d_error(c) || t3d_error(g.scene))
			printf("# figure1 failed: %s%s\n", t3d_error_message(c),
			       t3d_error_message(g.scene));
		else
			printf("mp figure1 host_ms=%.4g model_ms=%.4g passes=%.4g "
			       "pixels=%.4g page_ins=%.4g frames=%ld\n",
			       (t1 - t0) * 1e3 / n,
			       (double)(a1.cycles - a0.cycles + b1.cycles - b0.cycles) /
				       CLOCK_HZ * 1e3 / n,
			       (double)(a1.passes - a0.passes + b1.passes - b0.passes) / n,
			       (double)(a1.pixels - a0.pixels + b1.pixels - b0.pixels) / n,
			       (double)(a1.page_ins - a0.page_ins + b1.page_ins -
					b0.page_ins) / n, n);
	}
	fig_fini(&g);
	readback(dpy, c, ms);
	t3d_close(conn);
	XCloseDisplay(dpy);
	return 0;
}

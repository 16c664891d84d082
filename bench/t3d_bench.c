/*
 * t3d_bench: Table 1 of the paper through the TITAN-3D extension of a
 * running Xtitan. For each row (depth-cued 10-pixel polylines, depth-cued
 * anti-aliased 10-pixel lines, 100-pixel smooth-shaded z-buffered
 * triangles and quads, 10-pixel spheres, clears of the screen) it prints
 * the host rate through libtitan3d's whole pipeline (system), the rate of
 * the same scene's packets built once and resubmitted (standalone), the
 * cycle model's rate for the real board (the standalone run's board
 * cycles, TITAN3D_CTX_CYCLES, at 40 MHz) and the paper's figure:
 *
 *   t3d NAME system=RATE standalone=RATE model=RATE paper=RATE unit=UNIT ...
 *
 * and, to check the work is the paper's, the pixels the board wrote per
 * primitive in one drawing with the depth test off (pixels_each=LIBRARY,
 * STANDALONE: the primitives' size on screen) and what the library sent
 * (lib_packets: QUAD packets, triangles, segments, spheres a drawing).
 *
 * Each measurement is calibrated to about --ms milliseconds, ends with a
 * fence (t3d_finish, or FENCE + QueryFence on the raw context) and is the
 * best of --best runs (default 3).
 *
 * With --server-pid (the server on this machine) it also prints the rates
 * per CPU second (cpu_standalone, cpu_system): what an idle machine would
 * give when the wall-clock rates suffer from other processes.
 *
 *   t3d_bench [-display NAME] [--ms N] [--best N] [--server-pid PID]
 *             [--rows polyline,...]
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include <X11/Xlib.h>

#include "t3d_raw.h"
#include "t3d_scene.h"
#include "titan3dproto.h"

#define CLOCK_HZ 40e6 /* the IPEs' clock (TB_IPE_CLOCK_HZ) */

/* each rate is the best of this many timed runs (--best): the machine is
 * shared, and the fastest run is the one least disturbed */
static int best_of = 3;

static double now_s(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + ts.tv_nsec * 1e-9;
}

/* CPU seconds used so far by the server (--server-pid; 0 without it)
 * and by this client: on a shared machine the rate per CPU second is the
 * rate an idle one would give, the wall-clock rate the one we got */
static int server_pid;

static double server_cpu_s(void)
{
	char path[64], buf[1024];
	if (!server_pid)
		return 0;
	snprintf(path, sizeof(path), "/proc/%d/stat", server_pid);
	FILE *f = fopen(path, "r");
	if (!f)
		return 0;
	size_t n = fread(buf, 1, sizeof(buf) - 1, f);
	fclose(f);
	buf[n] = '\0';
	/* after the command's closing parenthesis: state (field 3) ...
	 * utime and stime (fields 14 and 15) */
	char *p = strrchr(buf, ')');
	unsigned long ut = 0, st = 0;
	if (!p || sscanf(p + 2, "%*c %*d %*d %*d %*d %*d %*u %*u %*u %*u %*u "
			 "%lu %lu", &ut, &st) != 2)
		return 0;
	return (double)(ut + st) / (double)sysconf(_SC_CLK_TCK);
}

static double client_cpu_s(void)
{
	struct rusage ru;
	getrusage(RUSAGE_SELF, &ru);
	return ru.ru_utime.tv_sec + ru.ru_stime.tv_sec +
	       (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) * 1e-6;
}

/* one chunk of each row: enough work that a chunk takes a few ms */
static int chunk_items(enum t3d_row row)
{
	static const int n[ROW_COUNT] = {
		[ROW_POLYLINE] = 1000, [ROW_AALINE] = 5000,
		[ROW_TRIANGLE] = 5000, [ROW_QUAD] = 5000,
		[ROW_SPHERE] = 2000, [ROW_CLEAR] = 2,
	};
	return n[row];
}

struct result {
	double system, standalone, model, lib_model;
	/* rates per CPU second: standalone by the server's time, system by
	 * the busier of server and client (they pipeline on two cores) */
	double cpu_standalone, cpu_system;
	/* pixels written a primitive with the depth test off (coverage) */
	double lib_pixels, raw_pixels;
	uint64_t lib_quads, lib_triangles, lib_segments, lib_spheres;
	bool shm;
};

/* how many repetitions of something taking 'once' seconds fill 'ms' */
static long reps_for(double once, double ms)
{
	double r = once > 0 ? ms / 1e3 / once : 1;
	return r < 1 ? 1 : r > 1e6 ? 1000000 : (long)r;
}

static bool run_system(t3d_context *ctx, const struct t3d_scene *s,
		       double ms, struct result *r)
{
	t3d_stats a, b;
	if (t3d_scene_setup(ctx, s) != T3D_OK)
		goto fail;
	/* the first drawing also loads (or reloads) the context's tables */
	t3d_scene_draw(ctx, s);
	if (t3d_finish(ctx) != T3D_OK)
		goto fail;
	/* coverage (one drawing with the depth test off) and calibration */
	t3d_depth_test(ctx, false);
	t3d_stats_get(ctx, &a);
	double t0 = now_s();
	t3d_scene_draw(ctx, s);
	if (t3d_finish(ctx) != T3D_OK)
		goto fail;
	long reps = reps_for(now_s() - t0, ms);
	t3d_stats_get(ctx, &b);
	r->lib_pixels = (double)(b.pixels - a.pixels) / s->count;
	t3d_depth_test(ctx, true);
	t3d_stats_get(ctx, &a);
	double t = 1e30, sc0 = server_cpu_s(), cc0 = client_cpu_s();
	for (int k = 0; k < best_of; k++) {
		t0 = now_s();
		for (long i = 0; i < reps; i++)
			t3d_scene_draw(ctx, s);
		if (t3d_finish(ctx) != T3D_OK)
			goto fail;
		double tk = now_s() - t0;
		t = tk < t ? tk : t;
	}
	double sc = server_cpu_s() - sc0, cc = client_cpu_s() - cc0;
	t3d_stats_get(ctx, &b);
	r->system = s->count * reps / t;
	uint64_t runs = (uint64_t)reps * (uint64_t)best_of;
	double busier = sc > cc ? sc : cc;
	r->cpu_system = server_pid && busier > 0
			? s->count * (double)runs / busier : 0;
	double cyc = (double)(b.cycles - a.cycles);
	r->lib_model = cyc > 0 ? s->count * (double)runs / (cyc / CLOCK_HZ) : 0;
	r->lib_quads = (b.quads - a.quads) / runs;
	r->lib_triangles = (b.triangles - a.triangles) / runs;
	r->lib_segments = (b.segments - a.segments) / runs;
	r->lib_spheres = (b.spheres - a.spheres) / runs;
	return true;
fail:
	fprintf(stderr, "t3d_bench %s (system): %s\n", t3d_rows[s->row].name,
		t3d_error_message(ctx));
	t3d_clear_error(ctx);
	return false;
}

static bool raw_counters(t3d_raw *raw, uint64_t c[TITAN3D_CTX_STAT_COUNT])
{
	int n = 0;
	char msg[256];
	memset(c, 0, sizeof(uint64_t) * TITAN3D_CTX_STAT_COUNT);
	if (!t3d_raw_stats(raw, c, TITAN3D_CTX_STAT_COUNT, &n, msg, sizeof(msg)))
		return false;
	if (c[TITAN3D_CTX_ERRORS]) {
		fprintf(stderr, "t3d_bench: refused packet: %s\n", msg);
		return false;
	}
	return true;
}

/* sets the depth function on the raw context */
static bool load_zfunc(t3d_raw *raw, enum tb_zfunc f)
{
	tb_cmdbuf cb;
	tb_cmdbuf_init(&cb);
	tb_emit_reg(&cb, TB_REG_ZFUNC, (uint32_t)f);
	bool ok = t3d_raw_load(raw, cb.cmd, cb.ncmd, NULL, 0);
	tb_cmdbuf_fini(&cb);
	if (ok)
		t3d_raw_submit(raw);
	return ok && t3d_raw_finish(raw);
}

static bool run_standalone(Display *dpy, Window win, const struct t3d_scene *s,
			   double ms, struct result *r)
{
	tb_cmdbuf pre, cb;
	bool ok = false;
	t3d_raw *raw = NULL;
	uint64_t a[TITAN3D_CTX_STAT_COUNT], b[TITAN3D_CTX_STAT_COUNT];

	tb_cmdbuf_init(&pre);
	tb_cmdbuf_init(&cb);
	t3d_scene_build(s, &pre, &cb);
	size_t cap_pre = pre.ncmd * 4 + pre.ndata + 8;
	size_t cap_cb = cb.ncmd * 4 + cb.ndata + 8;
	raw = t3d_raw_open(dpy, win, TITAN3D_BUFFER_BIT(TITAN3D_BUFFER_Z) |
			   TITAN3D_BUFFER_BIT(TITAN3D_BUFFER_TABLE) |
			   TITAN3D_BUFFER_BIT(TITAN3D_BUFFER_TABLE2),
			   cap_pre > cap_cb ? cap_pre : cap_cb);
	if (!raw)
		goto out;
	r->shm = t3d_raw_uses_shm(raw);
	/* state and tables, once */
	if (!t3d_raw_load(raw, pre.cmd, pre.ncmd, pre.data, pre.ndata))
		goto out;
	t3d_raw_submit(raw);
	if (!t3d_raw_finish(raw) || !load_zfunc(raw, TB_Z_ALWAYS) ||
	    !t3d_raw_load(raw, cb.cmd, cb.ncmd, cb.data, cb.ndata))
		goto out;
	/* coverage: one submission with the depth test off */
	if (!raw_counters(raw, a))
		goto out;
	t3d_raw_submit(raw);
	if (!t3d_raw_finish(raw) || !raw_counters(raw, b))
		goto out;
	r->raw_pixels = (double)(b[TITAN3D_CTX_PIXELS] - a[TITAN3D_CTX_PIXELS]) /
			s->count;
	if (!load_zfunc(raw, TB_Z_LEQUAL) ||
	    !t3d_raw_load(raw, cb.cmd, cb.ncmd, cb.data, cb.ndata))
		goto out;
	double t0 = now_s();
	t3d_raw_submit(raw);
	if (!t3d_raw_finish(raw))
		goto out;
	long reps = reps_for(now_s() - t0, ms);
	if (!raw_counters(raw, a))
		goto out;
	double t = 1e30, sc0 = server_cpu_s();
	for (int k = 0; k < best_of; k++) {
		t0 = now_s();
		for (long i = 0; i < reps; i++)
			t3d_raw_submit(raw);
		if (!t3d_raw_finish(raw))
			goto out;
		double tk = now_s() - t0;
		t = tk < t ? tk : t;
	}
	double sc = server_cpu_s() - sc0;
	if (!raw_counters(raw, b))
		goto out;
	r->standalone = s->count * reps / t;
	r->cpu_standalone = sc > 0 ? s->count * (double)reps * best_of / sc : 0;
	double cyc = (double)(b[TITAN3D_CTX_CYCLES] - a[TITAN3D_CTX_CYCLES]);
	r->model = cyc > 0 ? s->count * (double)reps * best_of / (cyc / CLOCK_HZ)
		       : 0;
	ok = true;
out:
	if (!ok)
		fprintf(stderr, "t3d_bench %s (standalone): failed\n",
			t3d_rows[s->row].name);
	t3d_raw_close(raw);
	tb_cmdbuf_fini(&pre);
	tb_cmdbuf_fini(&cb);
	return ok;
}

static Window open_window(Display *dpy, int w, int h)
{
	XSetWindowAttributes at;
	at.background_pixel = BlackPixel(dpy, DefaultScreen(dpy));
	at.override_redirect = True;
	Window win = XCreateWindow(dpy, RootWindow(dpy, DefaultScreen(dpy)), 0,
				   0, (unsigned)w, (unsigned)h, 0, 24,
				   InputOutput, CopyFromParent,
				   CWBackPixel | CWOverrideRedirect, &at);
	XSelectInput(dpy, win, ExposureMask);
	XMapRaised(dpy, win);
	XEvent ev;
	do
		XNextEvent(dpy, &ev);
	while (ev.type != Expose);
	return win;
}

static void usage(void)
{
	fprintf(stderr, "usage: t3d_bench [-display NAME] [--ms N] "
		"[--best N] [--server-pid PID] [--rows NAME,...]\n");
	exit(2);
}

int main(int argc, char **argv)
{
	const char *display = NULL, *rows = NULL;
	double ms = 300;

	for (int i = 1; i < argc; i++) {
		if (!strcmp(argv[i], "-display") && i + 1 < argc)
			display = argv[++i];
		else if (!strcmp(argv[i], "--ms") && i + 1 < argc)
			ms = atof(argv[++i]);
		else if (!strcmp(argv[i], "--rows") && i + 1 < argc)
			rows = argv[++i];
		else if (!strcmp(argv[i], "--best") && i + 1 < argc)
			best_of = atoi(argv[++i]);
		else if (!strcmp(argv[i], "--server-pid") && i + 1 < argc)
			server_pid = atoi(argv[++i]);
		else
			usage();
	}
	if (!(ms > 0) || best_of < 1)
		usage();
	bool want[ROW_COUNT];
	for (int r = 0; r < ROW_COUNT; r++)
		want[r] = !rows;
	if (rows) {
		char *copy = strdup(rows), *save = NULL;
		for (char *t = strtok_r(copy, ",", &save); t;
		     t = strtok_r(NULL, ",", &save)) {
			int r = t3d_row_find(t);
			if (r < 0) {
				fprintf(stderr, "t3d_bench: no row '%s'\n", t);
				return 2;
			}
			want[r] = true;
		}
		free(copy);
	}
	Display *dpy = XOpenDisplay(display);
	if (!dpy) {
		fprintf(stderr, "t3d_bench: cannot open display %s\n",
			XDisplayName(display));
		return 2;
	}
	int w = DisplayWidth(dpy, DefaultScreen(dpy));
	int h = DisplayHeight(dpy, DefaultScreen(dpy));
	Window win = open_window(dpy, w, h);
	t3d_conn *c = t3d_open(dpy);
	t3d_context *ctx = t3d_context_create(c, win, T3D_BUFFER_Z |
					      T3D_BUFFER_TABLE |
					      T3D_BUFFER_TABLE2);
	if (!ctx) {
		fprintf(stderr, "t3d_bench: %s\n", t3d_conn_error(c));
		return 2;
	}
	printf("# window %dx%d, best of %d runs of %.0f ms, library %s shared "
	       "memory\n", w, h, best_of, ms,
	       t3d_conn_uses_shm(c) ? "with" : "without");
	int failed = 0;
	for (int row = 0; row < ROW_COUNT; row++) {
		if (!want[row])
			continue;
		struct t3d_scene s;
		struct result r = { 0 };
		if (!t3d_scene_make(&s, (enum t3d_row)row, chunk_items((enum t3d_row)row),
				    w, h)) {
			fprintf(stderr, "t3d_bench: out of memory\n");
			return 2;
		}
		bool ok = run_system(ctx, &s, ms, &r);
		ok = run_standalone(dpy, win, &s, ms, &r) && ok;
		failed += !ok;
		const struct t3d_row_info *ri = &t3d_rows[row];
		printf("t3d %s system=%.4g standalone=%.4g model=%.4g "
		       "paper=%.4g unit=%s cpu_system=%.4g cpu_standalone=%.4g "
		       "lib_model=%.4g paper_4p=%.4g "
		       "shm=%s chunk=%.0f pixels_each=%.3g,%.3g "
		       "lib_packets=quads:%llu,triangles:%llu,"
		       "segments:%llu,spheres:%llu\n",
		       ri->name, r.system, r.standalone, r.model, ri->paper,
		       ri->unit, r.cpu_system, r.cpu_standalone, r.lib_model,
		       ri->paper_sys4,
		       r.shm ? "yes" : "no", s.count, r.lib_pixels, r.raw_pixels,
		       (unsigned long long)r.lib_quads,
		       (unsigned long long)r.lib_triangles,
		       (unsigned long long)r.lib_segments,
		       (unsigned long long)r.lib_spheres);
		fflush(stdout);
		t3d_scene_free(&s);
	}
	t3d_context_destroy(ctx);
	t3d_close(c);
	XCloseDisplay(dpy);
	return failed ? 1 : 0;
}

/*
 * xdiff: the randomized differential test. Connects to two X servers (-a,
 * the reference, normally Debian's Xvfb; -b, the server under test, normally
 * Xtitan), draws the same random op sequence per seed on both and compares
 * the images (root GetImage over the window tree) and, op by op, the events
 * and errors each op produced. A mismatching seed is re-run comparing after
 * every op to name the first differing op; -minimize then drops earlier ops
 * that are not needed to reproduce it.
 * No paper section: this checks the "pixel-identical to the stock
 * Xvfb" requirement. Closing line: "N passed, N failed" (N counts seeds).
 */
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "xdiff.h"

#define DESC_LEN 8192

typedef struct options {
	const char *a, *b, *out, *seeds, *only;
	int ops;
	long from;
	bool step, minimize, bisect, verbose, list, save;
} options;

typedef struct result {
	bool mismatch;
	int op;          /* first differing op, -1: found only after the last op */
#define XD_OP_SETUP (-2) /* differs right after the scene was built */
	bool by_events;  /* the op's events/errors/GetImage data differed */
	char desc[DESC_LEN];
	xd_oplog la, lb;
	xd_diffstat st;
	xd_image ia, ib;
} result;

typedef struct totals {
	long ops, expose, gexpose, noexpose, errors, getimages;
} totals;

static xd_target A, B;
static totals tot;

/* What is running, for the report when a server dies mid-op. */
static struct {
	uint64_t seed;
	int op;
	const char *desc;
} now = { 0, -1, NULL };

static int passed, failed;

static int on_io_error(Display *dpy)
{
	const char *who = dpy == A.dpy ? "a" : dpy == B.dpy ? "b" : "?";
	printf("server %s (%s) died or closed the connection during seed %llu %s%d: %s\n", who,
	       DisplayString(dpy), (unsigned long long)now.seed, now.op >= 0 ? "op " : "scene setup ",
	       now.op >= 0 ? now.op : 0, now.op >= 0 && now.desc ? now.desc : "(building the scene)");
	printf("reproduce: xdiff -a A -b B -seeds %llu -list (the op above is the last one sent)\n",
	       (unsigned long long)now.seed);
	printf("before seed %llu: %d passed, %d failed\n", (unsigned long long)now.seed, passed, failed);
	fflush(stdout);
	_exit(2);
}

static void usage(void)
{
	fprintf(stderr,
		"usage: xdiff -a DISPLAY -b DISPLAY [-seeds SPEC] [-ops N] [-step] [-minimize] [-nobisect]\n"
		"             [-only OPS] [-out DIR] [-list] [-save] [-noborders] [-norender] [-depth 8] [-v]\n"
		"  -seeds SPEC  seeds to run: 7, 1-200, 1,5,9-12 (default 1-50)\n"
		"  -ops N       ops per seed (default 60)\n"
		"  -step        compare images after every op (slower; names the first differing op at once)\n"
		"  -nobisect    do not re-run a failing seed op by op to find the first differing op\n"
		"  -minimize    for a failing seed, also drop earlier ops not needed to reproduce it\n"
		"  -from N      skip the seeds below N (to resume after a server died)\n"
		"  -only OPS    run only these op indices of each seed, e.g. 3,17 or 0-17\n"
		"  -out DIR     where mismatch PNGs go (default xdiff-out)\n"
		"  -list        print every op's description as it runs\n"
		"  -save        also save the final image of every seed (DIR/seedN-a.png), to look at\n"
		"  -retries N   straight runs per prefix when bisecting an intermittent difference (default 4)\n"
		"  -noborders   force every window border width to 0 (to look past a known border bug)\n"
		"  -norender    no RENDER requests (the core op streams of before)\n"
		"  -depth 8     the 8-bit window category: 8-bit PseudoColor windows in an 8-bit frame,\n"
		"               colormap requests instead of RENDER (-a: Xvfb -screen 0 1280x1024x8)\n"
		"  -v           print a line per seed\n");
	exit(2);
}

/* Parses "1-5,9,12-13" into flags[0..n); false on bad input. */
static bool parse_list(const char *spec, bool *flags, long n, long *maxv)
{
	const char *s = spec;
	*maxv = -1;
	while (*s) {
		char *end;
		errno = 0;
		long lo = strtol(s, &end, 10), hi = lo;
		if (end == s || errno || lo < 0)
			return false;
		s = end;
		if (*s == '-') {
			hi = strtol(s + 1, &end, 10);
			if (end == s + 1 || errno || hi < lo)
				return false;
			s = end;
		}
		if (hi >= n)
			return false;
		for (long i = lo; i <= hi; i++)
			flags[i] = true;
		if (hi > *maxv)
			*maxv = hi;
		if (*s == ',')
			s++;
		else if (*s)
			return false;
	}
	return *maxv >= 0;
}

static void add_totals(const xd_oplog *l)
{
	tot.ops++;
	tot.expose += l->expose, tot.gexpose += l->gexpose, tot.noexpose += l->noexpose;
	tot.errors += l->errors, tot.getimages += l->getimages;
}

static bool capture_both(result *res)
{
	xd_image_free(&res->ia);
	xd_image_free(&res->ib);
	if (!xd_capture(&A, &res->ia) || !xd_capture(&B, &res->ib))
		exit(2);
	return xd_compare(&res->ia, &res->ib, &res->st) != 0;
}

/* Runs one seed on both targets. keep[i] selects ops (NULL: all). */
static void run_seed(uint64_t seed, int nops, const bool *keep, bool step, bool list, result *res)
{
	char desc_b[DESC_LEN];
	res->mismatch = false;
	res->op = -1;
	res->by_events = false;
	res->desc[0] = 0;
	now.seed = seed, now.op = -1, now.desc = res->desc;
	xd_scene_create(&A, seed);
	xd_scene_create(&B, seed);
	if (step && capture_both(res)) { /* the window tree itself differs */
		res->mismatch = true;
		res->op = XD_OP_SETUP;
		xd_scene_describe(&A, res->desc, sizeof res->desc);
	}
	for (int i = 0; i < nops && !res->mismatch; i++) {
		if (keep && !keep[i])
			continue;
		xd_rng ra = xd_rng_for(seed, (uint64_t)i), rb = ra;
		xd_log_reset(&A);
		xd_log_reset(&B);
		now.op = i;
		xd_op_run(&A, &ra, res->desc, sizeof res->desc);
		xd_op_run(&B, &rb, desc_b, sizeof desc_b);
		xd_sync_and_drain(&A);
		xd_sync_and_drain(&B);
		add_totals(&A.log);
		if (list)
			printf("  seed %llu op %d: %s\n", (unsigned long long)seed, i, res->desc);
		if (strcmp(res->desc, desc_b) != 0) {
			fprintf(stderr, "xdiff: internal error: op %d of seed %llu generated differently on a and b\n", i,
				(unsigned long long)seed);
			exit(2);
		}
		res->la = A.log, res->lb = B.log;
		if (A.log.digest != B.log.digest) {
			res->mismatch = res->by_events = true;
			res->op = i;
			capture_both(res);
		} else if (step && capture_both(res)) {
			res->mismatch = true;
			res->op = i;
		}
	}
	if (!res->mismatch && capture_both(res))
		res->mismatch = true; /* op stays -1: somewhere in the sequence */
	xd_scene_destroy(&A);
	xd_scene_destroy(&B);
}

static void print_log(const char *name, const xd_oplog *l)
{
	printf("    %s: Expose %d, GraphicsExpose %d, NoExpose %d, X errors %d, GetImage %d, digest %016llx\n", name,
	       l->expose, l->gexpose, l->noexpose, l->errors, l->getimages, (unsigned long long)l->digest);
}

static void report(const options *o, uint64_t seed, const char *what, const char *tag, const result *res)
{
	printf("seed %llu: MISMATCH%s", (unsigned long long)seed, what);
	if (res->op >= 0)
		printf(" at op %d: %s\n", res->op, res->desc);
	else if (res->op == XD_OP_SETUP)
		printf(" at scene setup, before op 0 (CreateWindow/MapWindow/PutImage of the scene): %s\n", res->desc);
	else
		printf(" after the last op (not bisected)\n");
	if (res->by_events) {
		printf("  events/errors/GetImage data differ:\n");
		print_log("a", &res->la);
		print_log("b", &res->lb);
	}
	if (res->st.ndiff) {
		printf("  first differing pixel (%d,%d)", res->st.fx, res->st.fy);
		if (res->st.fy >= XD_AREA_H) /* the rows below the area: pixmap, bitmap */
			printf(" (%s (%d,%d))", res->st.fx < XD_PIX24_W ? "pix24" : "bitmap",
			       res->st.fx < XD_PIX24_W ? res->st.fx : res->st.fx - XD_PIX24_W - 10,
			       res->st.fy - XD_AREA_H);
		printf(": a=0x%06x b=0x%06x; %ld pixels differ\n", res->st.va, res->st.vb, res->st.ndiff);
		char stem[128];
		if (res->op >= 0)
			snprintf(stem, sizeof stem, "seed%llu-op%d%s", (unsigned long long)seed, res->op,
				 tag);
		else
			snprintf(stem, sizeof stem, "seed%llu-%s", (unsigned long long)seed,
				 res->op == XD_OP_SETUP ? "setup" : "end");
		if (mkdir(o->out, 0777) != 0 && errno != EEXIST)
			fprintf(stderr, "xdiff: cannot create %s: %s\n", o->out, strerror(errno));
		else if (xd_save_pngs(o->out, stem, &res->ia, &res->ib))
			printf("  images: %s/%s-{a,b,diff}.png\n", o->out, stem);
	}
	fflush(stdout);
}

static void save_final(const options *o, uint64_t seed, const result *res)
{
	char path[4096];
	if (mkdir(o->out, 0777) != 0 && errno != EEXIST) {
		fprintf(stderr, "xdiff: cannot create %s: %s\n", o->out, strerror(errno));
		return;
	}
	snprintf(path, sizeof path, "%s/seed%llu-a.png", o->out, (unsigned long long)seed);
	xd_save_png(path, &res->ia);
}

/* Greedy delta debugging over the ops before the first differing one: drop
 * chunks (halving) while the seed still mismatches at its end. */
static void minimize(const options *o, uint64_t seed, int first)
{
	int n = first + 1;
	bool *keep = calloc((size_t)n, 1), *trial = calloc((size_t)n, 1);
	result *res = calloc(1, sizeof *res);
	if (!keep || !trial || !res) {
		fprintf(stderr, "xdiff: out of memory minimizing\n");
		exit(2);
	}
	for (int i = 0; i < n; i++)
		keep[i] = true;
	int tries = 0;
	for (int chunk = n / 2 > 0 ? n / 2 : 1;; chunk /= 2) {
		for (int start = first - 1; start >= 0; start -= chunk) {
			int lo = start - chunk + 1 < 0 ? 0 : start - chunk + 1;
			bool any = false;
			memcpy(trial, keep, (size_t)n);
			for (int i = lo; i <= start; i++)
				any |= trial[i], trial[i] = false;
			if (!any)
				continue;
			run_seed(seed, n, trial, false, false, res);
			tries++;
			if (res->mismatch)
				memcpy(keep, trial, (size_t)n);
		}
		if (chunk == 1)
			break;
	}
	char list[8192];
	size_t len = 0;
	int kept = 0;
	for (int i = 0; i < n && len < sizeof list - 16; i++)
		if (keep[i])
			len += (size_t)snprintf(list + len, sizeof list - len, "%s%d", kept++ ? "," : "", i);
	printf("  minimized (%d runs): %d of %d ops reproduce it: -seeds %llu -only %s\n", tries, kept, n,
	       (unsigned long long)seed, list);
	run_seed(seed, n, keep, true, true, res);
	if (res->mismatch) {
		char what[8300];
		snprintf(what, sizeof what, " (minimized, -only %s)", kept < 20 ? list : "...");
		report(o, seed, what, "-min", res);
	} else {
		printf("  (the minimized sequence did not reproduce in step mode)\n");
	}
	xd_image_free(&res->ia);
	xd_image_free(&res->ib);
	free(res);
	free(keep);
	free(trial);
}

/* Finds the shortest prefix of the seed's ops that differs when run
 * straight through (no compares in between), by binary search. The result
 * describes the prefix's last op. */
static int retries = 4;

/* A prefix "differs" if any of `retries` straight runs of it differs: the
 * difference this hunts is intermittent. */
static bool prefix_differs(uint64_t seed, int n, const bool *keep, result *res)
{
	for (int k = 0; k < retries; k++) {
		run_seed(seed, n, keep, false, false, res);
		if (res->mismatch)
			return true;
	}
	return false;
}

static bool bisect_prefix(int nops, const bool *keep, uint64_t seed, result *res)
{
	int lo = 0, hi = nops; /* prefix of hi ops differs (known), of lo ops not (assumed) */
	if (!prefix_differs(seed, hi, keep, res))
		return false;
	while (hi - lo > 1) {
		int mid = lo + (hi - lo) / 2;
		if (prefix_differs(seed, mid, keep, res))
			hi = mid;
		else
			lo = mid;
	}
	if (!prefix_differs(seed, hi, keep, res))
		return false;
	if (res->op < 0)
		res->op = hi - 1;
	return true;
}

/* The default root background (the weave) must match too; drawn once per
 * run, before the seeds give the root a solid colour. */
static bool check_root(const options *o)
{
	result res = { 0 };
	XClearWindow(A.dpy, A.root);
	XClearWindow(B.dpy, B.root);
	XSync(A.dpy, False);
	XSync(B.dpy, False);
	bool bad = capture_both(&res);
	if (bad) {
		snprintf(res.desc, sizeof res.desc, "default root background");
		res.op = 0;
		printf("root: MISMATCH in the default root background\n");
		report(o, 0, " (root background check, before any seed)", "-root", &res);
	}
	xd_image_free(&res.ia);
	xd_image_free(&res.ib);
	return !bad;
}

int main(int argc, char **argv)
{
	options o = { .seeds = "1-50", .ops = 60, .out = "xdiff-out", .bisect = true };
	for (int i = 1; i < argc; i++) {
		const char *a = argv[i];
		const char *v = i + 1 < argc ? argv[i + 1] : NULL;
		if (!strcmp(a, "-a") && v) o.a = v, i++;
		else if (!strcmp(a, "-b") && v) o.b = v, i++;
		else if (!strcmp(a, "-seeds") && v) o.seeds = v, i++;
		else if (!strcmp(a, "-ops") && v) o.ops = atoi(v), i++;
		else if (!strcmp(a, "-only") && v) o.only = v, i++;
		else if (!strcmp(a, "-from") && v) o.from = atol(v), i++;
		else if (!strcmp(a, "-out") && v) o.out = v, i++;
		else if (!strcmp(a, "-step")) o.step = true;
		else if (!strcmp(a, "-minimize")) o.minimize = true;
		else if (!strcmp(a, "-nobisect")) o.bisect = false;
		else if (!strcmp(a, "-list")) o.list = true;
		else if (!strcmp(a, "-save")) o.save = true;
		else if (!strcmp(a, "-noborders")) xd_no_borders = true;
		else if (!strcmp(a, "-norender")) xd_render = false;
		else if (!strcmp(a, "-depth") && v) xd_depth = atoi(v), i++;
		else if (!strcmp(a, "-retries") && v) retries = atoi(v) > 0 ? atoi(v) : 1, i++;
		else if (!strcmp(a, "-v")) o.verbose = true;
		else {
			fprintf(stderr, "xdiff: unknown or incomplete argument \"%s\"\n", a);
			usage();
		}
	}
	if (!o.a || !o.b) {
		fprintf(stderr, "xdiff: need both -a and -b\n");
		usage();
	}
	if (xd_depth != 24 && xd_depth != 8) {
		fprintf(stderr, "xdiff: -depth must be 24 (the default) or 8 (the 8-bit window category)\n");
		usage();
	}
	if (o.ops < 1 || o.ops > 100000) {
		fprintf(stderr, "xdiff: -ops must be 1..100000\n");
		usage();
	}
	enum { MAXSEED = 1000000 };
	bool *seeds = calloc(MAXSEED, 1);
	bool *keep = NULL;
	long maxseed, maxop;
	if (!seeds || !parse_list(o.seeds, seeds, MAXSEED, &maxseed)) {
		fprintf(stderr, "xdiff: bad -seeds \"%s\" (want e.g. 7, 1-200, 1,5,9-12; below %d)\n", o.seeds, MAXSEED);
		return 2;
	}
	if (o.only) {
		keep = calloc((size_t)o.ops, 1);
		if (!keep || !parse_list(o.only, keep, o.ops, &maxop)) {
			fprintf(stderr, "xdiff: bad -only \"%s\" (op indices below -ops %d)\n", o.only, o.ops);
			return 2;
		}
	}
	XSetIOErrorHandler(on_io_error);
	if (!xd_target_open(&A, "a", o.a) || !xd_target_open(&B, "b", o.b))
		return 2;

	/* the 8-bit category's servers have roots of different depths; the
	 * 24-bit category compares the root background */
	bool root_ok = xd_depth == 8 || check_root(&o);
	result *res = calloc(1, sizeof *res), *again = calloc(1, sizeof *again);
	if (!res || !again) {
		fprintf(stderr, "xdiff: out of memory\n");
		return 2;
	}
	for (long s = 0; s <= maxseed; s++) {
		if (!seeds[s] || s < o.from)
			continue;
		run_seed((uint64_t)s, o.ops, keep, o.step, o.list, res);
		if (o.save)
			save_final(&o, (uint64_t)s, res);
		if (!res->mismatch) {
			passed++;
			if (o.verbose)
				printf("seed %ld: ok\n", s);
			continue;
		}
		failed++;
		/* Re-run op by op: an image difference may start before the op
		 * whose events differ, or before the end. */
		if (!o.step && o.bisect) {
			run_seed((uint64_t)s, o.ops, keep, true, false, again);
			if (!again->mismatch) {
				printf("seed %ld: differs when run straight through but not when compared after every op "
				       "(ordering/timing-dependent, e.g. pixels read before the drawing finished); "
				       "bisecting by prefix\n", s);
				if (bisect_prefix(o.ops, keep, (uint64_t)s, again)) {
					report(&o, (uint64_t)s, " (prefix bisection, no per-op compares)", "-prefix", again);
				} else {
					printf("seed %ld: the prefix runs did not reproduce it: the server is not deterministic; "
					       "the straight run's result:\n", s);
					report(&o, (uint64_t)s, " (straight run, not reproduced)", "-straight", res);
				}
				continue;
			}
			result *t = res;
			res = again, again = t;
		}
		report(&o, (uint64_t)s, "", "", res);
		if (o.minimize && res->op >= 0)
			minimize(&o, (uint64_t)s, res->op);
	}
	printf("ops run: %ld; per server: %ld Expose, %ld GraphicsExpose, %ld NoExpose, %ld X errors, %ld GetImage\n",
	       tot.ops, tot.expose, tot.gexpose, tot.noexpose, tot.errors, tot.getimages);
	if (!root_ok)
		printf("the default root background differs (see above)\n");
	printf("%d passed, %d failed\n", passed, failed);
	xd_image_free(&res->ia);
	xd_image_free(&res->ib);
	xd_image_free(&again->ia);
	xd_image_free(&again->ib);
	free(res);
	free(again);
	free(seeds);
	free(keep);
	xd_target_close(&A);
	xd_target_close(&B);
	return failed || !root_ok ? 1 : 0;
}

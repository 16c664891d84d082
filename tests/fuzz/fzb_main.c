/*
 * fuzz_board: the board fuzzer's plain random driver (builds with gcc; the
 * libFuzzer target is fzb_libfuzzer.c). A worker process runs inputs
 * (random bytes, or a corpus file mutated) through fzb_run while this
 * process watches it: a worker that dies is a crash, one input running
 * longer than the hang limit is a hang; either way the input, kept in
 * memory shared with the worker, is saved and a new worker goes on.
 * A disagreement of the two paths is saved by the worker itself.
 *
 *   fuzz_board [-time SEC] [-count N] [-seed S] [-corpus DIR] [-out DIR]
 *              [-hang SEC]
 *   fuzz_board -replay FILE...     runs saved inputs in this process
 *
 * Saved inputs: OUT/crash-*.bin, hang-*.bin, mismatch-*.bin. The last
 * line reads "fuzz_board: I inputs, P packets (N run before a refusal;
 * S submissions, R refused), C crashes, H hangs, M mismatches"; exit
 * status 0 when all three are 0.
 */
#include <dirent.h>
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "fzb.h"

#define FZB_MAX_INPUT 65536
#define MAX_CORPUS 256

typedef struct shared {
	volatile int stop;
	volatile uint64_t inputs, packets, ran, submits, refused, mismatches;
	volatile uint64_t started_ms; /* 0: between inputs */
	volatile size_t len;
	uint8_t cur[FZB_MAX_INPUT];
} shared;

typedef struct opts {
	double time_s;
	uint64_t count, seed;
	const char *corpus, *out;
	double hang_s;
} opts;

typedef struct corpus {
	int n;
	size_t len[MAX_CORPUS];
	uint8_t *data[MAX_CORPUS];
} corpus;

static uint64_t now_ms(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (uint64_t)ts.tv_sec * 1000 + (uint64_t)ts.tv_nsec / 1000000;
}

static uint64_t rng(uint64_t *s)
{
	*s ^= *s >> 12;
	*s ^= *s << 25;
	*s ^= *s >> 27;
	return *s * 0x2545f4914f6cdd1dull;
}

static size_t read_file(const char *path, uint8_t *buf, size_t cap)
{
	FILE *f = fopen(path, "rb");
	size_t n;

	if (!f)
		return (size_t)-1;
	n = fread(buf, 1, cap, f);
	fclose(f);
	return n;
}

static void save(const char *dir, const char *kind, uint64_t n,
		 const uint8_t *buf, size_t len)
{
	char path[4096];
	FILE *f;

	snprintf(path, sizeof path, "%s/%s-%d-%llu.bin", dir, kind,
		 (int)getpid(), (unsigned long long)n);
	f = fopen(path, "wb");
	if (!f || fwrite(buf, 1, len, f) != len) {
		fprintf(stderr, "fuzz_board: cannot write %s: %s\n", path,
			strerror(errno));
	} else {
		fprintf(stderr, "fuzz_board: saved %s (%zu bytes); replay: "
			"fuzz_board -replay %s\n", path, len, path);
	}
	if (f)
		fclose(f);
}

static void load_corpus(corpus *c, const char *dir)
{
	DIR *d = dir ? opendir(dir) : NULL;
	struct dirent *e;

	c->n = 0;
	if (dir && !d) {
		fprintf(stderr, "fuzz_board: corpus %s: %s\n", dir,
			strerror(errno));
		exit(2);
	}
	while (d && (e = readdir(d)) && c->n < MAX_CORPUS) {
		char path[4096];
		uint8_t *buf;
		size_t n;

		if (e->d_name[0] == '.')
			continue;
		snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
		buf = malloc(FZB_MAX_INPUT);
		n = buf ? read_file(path, buf, FZB_MAX_INPUT) : (size_t)-1;
		if (n == (size_t)-1) {
			free(buf);
			continue;
		}
		c->data[c->n] = buf;
		c->len[c->n++] = n;
	}
	if (d)
		closedir(d);
}

/* fresh random bytes, or a corpus entry with a few bytes changed,
 * inserted, removed, or another entry's tail spliced in, then random
 * bytes appended */
static size_t make_input(uint64_t *s, const corpus *c, uint8_t *buf)
{
	size_t len;

	if (!c->n || rng(s) % 4 == 0) {
		len = 16 + rng(s) % (FZB_MAX_INPUT - 16);
		for (size_t i = 0; i < len; i++)
			buf[i] = (uint8_t)rng(s);
		return len;
	}
	int k = (int)(rng(s) % (uint64_t)c->n);
	len = c->len[k];
	memcpy(buf, c->data[k], len);
	for (int m = 1 + (int)(rng(s) % 8); m-- && len > 1;) {
		size_t at = rng(s) % len;

		switch (rng(s) % 4) {
		case 0:
			buf[at] = (uint8_t)rng(s);
			break;
		case 1:
			if (len < FZB_MAX_INPUT) {
				memmove(buf + at + 1, buf + at, len - at);
				buf[at] = (uint8_t)rng(s);
				len++;
			}
			break;
		case 2:
			memmove(buf + at, buf + at + 1, len - at - 1);
			len--;
			break;
		default: {
			int j = (int)(rng(s) % (uint64_t)c->n);
			size_t take = c->len[j] / 2;

			if (at + take > FZB_MAX_INPUT)
				take = FZB_MAX_INPUT - at;
			memcpy(buf + at, c->data[j] + c->len[j] - take, take);
			len = at + take > len ? at + take : len;
		}
		}
	}
	/* a longer program after the entry's: the board's creation and the
	 * final comparison cost as much as thousands of small packets */
	for (size_t more = rng(s) % (FZB_MAX_INPUT - len); more--;)
		buf[len++] = (uint8_t)rng(s);
	return len;
}

static void worker(shared *sh, const opts *o, uint64_t seed)
{
	corpus c;
	uint8_t buf[FZB_MAX_INPUT];

	load_corpus(&c, o->corpus);
	while (!sh->stop && (!o->count || sh->inputs < o->count)) {
		size_t len = make_input(&seed, &c, buf);
		fzb_result res;

		memcpy(sh->cur, buf, len);
		sh->len = len;
		sh->started_ms = now_ms();
		if (fzb_run(buf, len, &res)) {
			sh->mismatches++;
			fprintf(stderr, "fuzz_board: paths disagree: %s\n",
				res.why);
			save(o->out, "mismatch", sh->inputs, buf, len);
		}
		sh->started_ms = 0;
		sh->inputs++;
		sh->packets += res.packets;
		sh->ran += res.ran;
		sh->submits += res.submits;
		sh->refused += res.refused;
	}
	_exit(0);
}

static int run_random(const opts *o)
{
	shared *sh = mmap(NULL, sizeof *sh, PROT_READ | PROT_WRITE,
			  MAP_SHARED | MAP_ANONYMOUS, -1, 0);
	uint64_t t0 = now_ms(), crashes = 0, hangs = 0, workers = 0;

	if (sh == MAP_FAILED) {
		perror("fuzz_board: mmap");
		return 2;
	}
	memset(sh, 0, sizeof *sh);
	while (!sh->stop) {
		pid_t pid = fork();
		int status, done = 0;

		if (pid < 0) {
			perror("fuzz_board: fork");
			return 2;
		}
		if (pid == 0)
			worker(sh, o, o->seed * 0x9e3779b97f4a7c15ull + ++workers);
		workers++;
		while (!done) {
			uint64_t t = now_ms(), st = sh->started_ms;

			if (waitpid(pid, &status, WNOHANG) == pid) {
				done = 1;
				if (!WIFEXITED(status) || WEXITSTATUS(status)) {
					crashes++;
					fprintf(stderr, "fuzz_board: worker %s %d\n",
						WIFSIGNALED(status) ? "killed by signal"
								    : "exited with",
						WIFSIGNALED(status) ? WTERMSIG(status)
								    : WEXITSTATUS(status));
					save(o->out, "crash", crashes, sh->cur,
					     sh->len);
					sh->started_ms = 0;
				} else {
					sh->stop = 1;
				}
				continue;
			}
			if (st && t > st && (double)(t - st) > o->hang_s * 1000) {
				kill(pid, SIGKILL);
				waitpid(pid, &status, 0);
				hangs++;
				fprintf(stderr, "fuzz_board: input ran over %.0f s\n",
					o->hang_s);
				save(o->out, "hang", hangs, sh->cur, sh->len);
				sh->started_ms = 0;
				done = 1;
				continue;
			}
			if (o->time_s > 0 && (double)(t - t0) > o->time_s * 1000)
				sh->stop = 1;
			usleep(20000);
		}
		if (o->count && sh->inputs >= o->count)
			sh->stop = 1;
	}
	printf("fuzz_board: %llu inputs, %llu packets (%llu run before a "
	       "refusal; %llu submissions, %llu refused), %llu crashes, %llu "
	       "hangs, %llu mismatches, %.1f s\n",
	       (unsigned long long)sh->inputs, (unsigned long long)sh->packets,
	       (unsigned long long)sh->ran,
	       (unsigned long long)sh->submits, (unsigned long long)sh->refused,
	       (unsigned long long)crashes, (unsigned long long)hangs,
	       (unsigned long long)sh->mismatches,
	       (double)(now_ms() - t0) / 1000);
	return crashes || hangs || sh->mismatches ? 1 : 0;
}

static int run_replay(int n, char **files)
{
	static uint8_t buf[FZB_MAX_INPUT];
	int bad = 0;

	for (int i = 0; i < n; i++) {
		size_t len = read_file(files[i], buf, sizeof buf);
		fzb_result res;

		if (len == (size_t)-1) {
			fprintf(stderr, "fuzz_board: cannot read %s: %s\n",
				files[i], strerror(errno));
			return 2;
		}
		if (fzb_run(buf, len, &res)) {
			printf("%s: paths disagree: %s\n", files[i], res.why);
			bad = 1;
		} else {
			printf("%s: ok, %llu packets (%llu run) in %llu "
			       "submissions (%llu refused)\n", files[i],
			       (unsigned long long)res.packets,
			       (unsigned long long)res.ran,
			       (unsigned long long)res.submits,
			       (unsigned long long)res.refused);
		}
	}
	return bad;
}

static int usage(void)
{
	fprintf(stderr, "usage: fuzz_board [-time SEC] [-count N] [-seed S] "
		"[-corpus DIR] [-out DIR] [-hang SEC]\n"
		"       fuzz_board -replay FILE...\n");
	return 2;
}

static int number(const char *s, double *v)
{
	char *end;

	errno = 0;
	*v = strtod(s, &end);
	return !errno && end != s && !*end && *v >= 0;
}

int main(int argc, char **argv)
{
	opts o = { 30, 0, 1, NULL, ".", 10 };

	if (argc >= 2 && !strcmp(argv[1], "-replay"))
		return argc > 2 ? run_replay(argc - 2, argv + 2) : usage();
	for (int i = 1; i < argc; i += 2) {
		double v = 0;
		const char *a = argv[i], *val = i + 1 < argc ? argv[i + 1] : NULL;

		if (!val)
			return usage();
		if (!strcmp(a, "-corpus")) {
			o.corpus = val;
			continue;
		}
		if (!strcmp(a, "-out")) {
			o.out = val;
			continue;
		}
		if (!number(val, &v)) {
			fprintf(stderr, "fuzz_board: %s needs a number >= 0, "
				"not \"%s\"\n", a, val);
			return 2;
		}
		if (!strcmp(a, "-time"))
			o.time_s = v;
		else if (!strcmp(a, "-count"))
			o.count = (uint64_t)v;
		else if (!strcmp(a, "-seed"))
			o.seed = (uint64_t)v;
		else if (!strcmp(a, "-hang"))
			o.hang_s = v;
		else
			return usage();
	}
	if (o.time_s <= 0 && !o.count) {
		fprintf(stderr, "fuzz_board: give -time or -count a bound\n");
		return 2;
	}
	return run_random(&o);
}

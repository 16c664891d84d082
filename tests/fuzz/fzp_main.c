/*
 * fuzz_proto: the X protocol fuzzer. Connections in random byte order,
 * each sending batches made from one logged seed: core drawing requests
 * under a fresh random GC (fzp_core.c) and TITAN-3D requests with lying
 * lengths (fzp_ext.c). After each batch: a GetInputFocus round trip on
 * the connection (unless the batch slipped the request stream on purpose;
 * then, or when the server closed the connection, a new connection), and
 * the liveness check: a fresh connection must complete a round trip.
 *
 *   fuzz_proto -display D [-time SEC] [-batches N] [-seed S] [-log FILE]
 *   fuzz_proto -display D -replay SEED -order B|l [-upto N] [-trace]
 *
 * The log has one line per batch ("batch K conn C order B seed S"); a
 * batch replays from its seed and order; with -trace one request at a
 * time, each timed and followed by a round trip; -upto N sends only the
 * batch's first N requests that way and prints the last one's bytes (to
 * bisect which request a server log line follows). Exit 0; 3 when the server died
 * (crash), 4 when it stopped answering (hang), 2 on a usage or connection
 * error. The last line gives the counts.
 */
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "fzp.h"

typedef struct counts {
	unsigned long batches, requests, ext, closed, slipped, desync, conns;
	unsigned long dropped; /* liveness connections dropped at once */
} counts;

static double now_s(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + (double)ts.tv_nsec / 1e9;
}

static int connect_fresh(fzp_conn *c, const char *display, int msb)
{
	char err[256];

	if (!fzp_open(c, display, msb, err, sizeof err)) {
		fprintf(stderr, "fuzz_proto: %s\n", err);
		return 0;
	}
	fzp_setup_resources(c);
	c->titan_major = fzp_query_extension(c, "TITAN-3D");
	if (c->titan_major < 0) {
		fprintf(stderr, "fuzz_proto: no answer to QueryExtension\n");
		fzp_close(c);
		return 0;
	}
	return 1;
}

/* 0 alive; 3 the server accepts no connection; 4 it accepts one but
 * does not answer. Three tries: at once, after 0.2 s (the first
 * connection after a client closed mid-request is dropped by the
 * xorg-server's os layer, Xvfb's too), after 5 s more with 60 s to
 * answer (mi's wide arcs of 65535 pixels, or wide double-dashed
 * rectangles by the hundred, keep a sanitized server busy that long). */
static int liveness(const char *display, counts *n)
{
	static const unsigned wait_us[] = { 0, 200000, 5000000 };
	int rc = 3;

	for (int attempt = 0; attempt < 3; attempt++) {
		fzp_conn c;
		char err[256];

		usleep(wait_us[attempt]);
		if (!fzp_open(&c, display, 0, err, sizeof err)) {
			if (attempt)
				fprintf(stderr, "fuzz_proto: liveness: %s\n", err);
			else if (n)
				n->dropped++;
			/* refused: no server; accepted but silent: busy */
			rc = strstr(err, "cannot connect") ? 3 : 4;
			continue;
		}
		rc = fzp_sync(&c, attempt == 2 ? 60000 : 10000) == 1 ? 0 : 4;
		fzp_close(&c);
		if (!rc)
			return 0;
	}
	return rc;
}

/* Builds one batch into c->out; 1 when it slips the request stream. */
static int build(fzp_conn *c, uint64_t seed, counts *n)
{
	fzp_rng r = { seed | 1 };
	uint16_t seq0 = c->seq;
	int slipped = 0, next = (int)fzp_below(&r, 4);

	for (int part = 0; part < 3; part++) {
		fzp_core_batch(c, &r, 5 + (int)fzp_below(&r, 20));
		for (int k = 0; k < next; k++, n->ext++)
			slipped |= fzp_ext_request(c, &r);
		next = (int)fzp_below(&r, 4);
	}
	for (int k = 0; k < 16; k++) { /* NoOperation: fills a short slip */
		size_t at = fzp_begin(c, 127, 0);

		fzp_end(c, at, -1);
	}
	n->requests += (uint16_t)(c->seq - seq0);
	return slipped;
}

/* Builds and sends one batch; 1 when the connection stays in step. */
static int batch(fzp_conn *c, uint64_t seed, counts *n)
{
	int slipped = build(c, seed, n);

	if (fzp_flush(c) != 1) {
		n->closed++;
		return 0;
	}
	if (slipped) {
		n->slipped++;
		return 0;
	}
	switch (fzp_sync(c, 3000)) {
	case 1:
		return 1;
	case 0:
		n->desync++;
		return 0;
	default:
		n->closed++;
		return 0;
	}
}

/* The batch one request at a time, each followed by a round trip: the
 * time each took, and the one after which the server stops answering. */
static void trace(fzp_conn *c, uint64_t seed, int upto)
{
	counts n = { 0 };
	size_t len, starts[FZP_MAX_STARTS + 1];
	int nreq;
	uint8_t *copy;
	uint16_t seq0 = c->seq;

	build(c, seed, &n);
	c->seq = seq0; /* counted again as each request goes out */
	len = c->nout;
	nreq = c->nstarts;
	memcpy(starts, c->starts, sizeof(size_t) * (size_t)nreq);
	starts[nreq] = len;
	copy = malloc(len);
	if (!copy)
		return;
	memcpy(copy, c->out, len);
	c->nout = 0;
	c->nstarts = 0;
	if (upto > 0 && upto < nreq)
		nreq = upto;
	for (int i = 0; i < nreq; i++) {
		const uint8_t *q = copy + starts[i];
		double t = now_s();
		int r;

		for (size_t k = starts[i]; k < starts[i + 1]; k++)
			fzp_put8(c, copy[k]);
		c->seq++;
		r = fzp_sync(c, 60000);
		printf("request %d: opcode %d data %d length field %u, %zu bytes: "
		       "%s in %.3f s\n", i, q[0], q[1],
		       c->msb ? (unsigned)q[2] << 8 | q[3] : (unsigned)q[3] << 8 | q[2],
		       starts[i + 1] - starts[i],
		       r == 1 ? "answered" : r == 0 ? "NO ANSWER" : "connection closed",
		       now_s() - t);
		if (upto > 0 && i == nreq - 1) { /* the request, as sent */
			for (size_t k = starts[i]; k < starts[i + 1]; k++)
				printf("%02x%s", copy[k], (k - starts[i]) % 16 == 15 ||
				       k + 1 == starts[i + 1] ? "\n" : " ");
		}
		if (r != 1)
			break;
	}
	free(copy);
}

static uint64_t mix(uint64_t x)
{
	x ^= x >> 33;
	x *= 0xff51afd7ed558ccdull;
	x ^= x >> 33;
	x *= 0xc4ceb9fe1a85ec53ull;
	return x ^ (x >> 33);
}

static int run(const char *display, double time_s, unsigned long max_batches,
	       uint64_t seed, FILE *log)
{
	counts n = { 0 };
	fzp_conn c = { .fd = -1 };
	double t0 = now_s();
	int rc = 0;

	while ((time_s <= 0 || now_s() - t0 < time_s) &&
	       (!max_batches || n.batches < max_batches)) {
		uint64_t bseed = mix(seed * 0x9e3779b97f4a7c15ull + n.batches);
		double tb;
		int in_step;

		if (c.fd < 0) {
			/* the first connection after a slip may be dropped */
			int tries = 0;

			while (!connect_fresh(&c, display, (int)(bseed >> 63)) &&
			       ++tries < 3)
				usleep(200000);
			if (tries == 3) {
				rc = liveness(display, &n);
				if (!rc)
					fprintf(stderr, "fuzz_proto: the server answers "
						"but three connections failed\n");
				rc = rc ? rc : 2;
				break;
			}
			n.conns++;
		}
		fprintf(log, "batch %lu conn %lu order %c seed 0x%016llx\n",
			n.batches, n.conns, c.msb ? 'B' : 'l',
			(unsigned long long)bseed);
		fflush(log);
		n.batches++;
		tb = now_s();
		in_step = batch(&c, bseed, &n);
		if (!in_step)
			fzp_close(&c);
		rc = liveness(display, &n);
		fprintf(log, "batch %lu: %s, %.2f s with the liveness check\n",
			n.batches - 1, in_step ? "in step" : "new connection",
			now_s() - tb);
		if (rc) {
			fprintf(stderr, "fuzz_proto: server %s after batch %lu "
				"(order %c seed 0x%016llx); replay: fuzz_proto "
				"-display %s -replay 0x%016llx -order %c\n",
				rc == 3 ? "died" : "stopped answering",
				n.batches - 1, c.msb ? 'B' : 'l',
				(unsigned long long)bseed, display,
				(unsigned long long)bseed, c.msb ? 'B' : 'l');
			break;
		}
	}
	fzp_close(&c);
	printf("fuzz_proto: %lu batches, %lu requests (%lu TITAN-3D), %lu "
	       "connections (%lu closed by the server, %lu slipped on purpose, "
	       "%lu out of step; %lu liveness connections dropped at once), "
	       "%d crashes, %d hangs, %.1f s\n",
	       n.batches, n.requests, n.ext, n.conns, n.closed, n.slipped,
	       n.desync, n.dropped, rc == 3, rc == 4, now_s() - t0);
	return rc;
}

static int replay(const char *display, uint64_t seed, int msb, int stepwise,
		  int upto)
{
	fzp_conn c;
	counts n = { 0 };
	int ok = 0, rc;

	if (!connect_fresh(&c, display, msb))
		return 2;
	if (stepwise || upto > 0)
		trace(&c, seed, upto);
	else
		ok = batch(&c, seed, &n);
	fzp_close(&c);
	rc = liveness(display, NULL);
	printf("fuzz_proto: replayed seed 0x%016llx order %c: %lu requests, "
	       "connection %s, server %s\n", (unsigned long long)seed,
	       msb ? 'B' : 'l', n.requests, ok ? "in step" : "lost or slipped",
	       rc == 0 ? "alive" : rc == 3 ? "dead" : "not answering");
	return rc;
}

static int usage(void)
{
	fprintf(stderr, "usage: fuzz_proto -display D [-time SEC] [-batches N] "
		"[-seed S] [-log FILE]\n"
		"       fuzz_proto -display D -replay SEED -order B|l [-upto N] "
		"[-trace]\n");
	return 2;
}

int main(int argc, char **argv)
{
	const char *display = NULL, *logpath = NULL, *order = "l";
	const char *replay_seed = NULL;
	int stepwise = 0;
	double time_s = 30;
	unsigned long batches = 0, upto = 0;
	uint64_t seed = 1;
	FILE *log = stdout;
	int rc;

	signal(SIGPIPE, SIG_IGN);
	if (argc > 1 && !strcmp(argv[argc - 1], "-trace")) {
		stepwise = 1;
		argc--;
	}
	for (int i = 1; i < argc; i += 2) {
		const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
		char *end = NULL;

		if (!v)
			return usage();
		errno = 0;
		if (!strcmp(a, "-display"))
			display = v;
		else if (!strcmp(a, "-log"))
			logpath = v;
		else if (!strcmp(a, "-order"))
			order = v;
		else if (!strcmp(a, "-replay"))
			replay_seed = v;
		else if (!strcmp(a, "-time"))
			time_s = strtod(v, &end);
		else if (!strcmp(a, "-batches"))
			batches = strtoul(v, &end, 0);
		else if (!strcmp(a, "-seed"))
			seed = strtoull(v, &end, 0);
		else if (!strcmp(a, "-upto"))
			upto = strtoul(v, &end, 0);
		else
			return usage();
		if (end && (*end || end == v || errno)) {
			fprintf(stderr, "fuzz_proto: %s needs a number, not "
				"\"%s\"\n", a, v);
			return 2;
		}
	}
	if (!display || (strcmp(order, "B") && strcmp(order, "l")))
		return usage();
	if (replay_seed)
		return replay(display, strtoull(replay_seed, NULL, 0),
			      order[0] == 'B', stepwise, (int)upto);
	if (time_s <= 0 && !batches) {
		fprintf(stderr, "fuzz_proto: give -time or -batches a bound\n");
		return 2;
	}
	if (logpath && !(log = fopen(logpath, "w"))) {
		fprintf(stderr, "fuzz_proto: cannot write %s: %s\n", logpath,
			strerror(errno));
		return 2;
	}
	rc = run(display, time_s, batches, seed, log);
	if (log != stdout)
		fclose(log);
	return rc;
}

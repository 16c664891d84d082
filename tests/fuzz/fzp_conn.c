/*
 * The X protocol fuzzer's raw connection: the connection setup of X11R6
 * chapter 8 in either byte order over the display's Unix socket (TCP to
 * localhost for host:N), request encoding, reading what the server sends
 * (replies, events, errors) and a GetInputFocus round trip as the
 * liveness check.
 */
#include <arpa/inet.h>
#include <errno.h>
#include <netinet/in.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <time.h>
#include <unistd.h>

#include "fzp.h"

static int connect_display(const char *display, char *err, size_t errlen)
{
	const char *colon = strrchr(display, ':');
	int n = atoi(colon ? colon + 1 : display), fd;

	if (colon && colon != display) { /* host:N, localhost only */
		struct sockaddr_in sin = { .sin_family = AF_INET };

		sin.sin_port = htons((uint16_t)(6000 + n));
		sin.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
		fd = socket(AF_INET, SOCK_STREAM, 0);
		if (fd >= 0 && connect(fd, (struct sockaddr *)&sin, sizeof sin) == 0)
			return fd;
	} else {
		struct sockaddr_un sun = { .sun_family = AF_UNIX };

		snprintf(sun.sun_path, sizeof sun.sun_path, "/tmp/.X11-unix/X%d", n);
		fd = socket(AF_UNIX, SOCK_STREAM, 0);
		if (fd >= 0 && connect(fd, (struct sockaddr *)&sun, sizeof sun) == 0)
			return fd;
	}
	snprintf(err, errlen, "cannot connect to display %s: %s", display,
		 strerror(errno));
	if (fd >= 0)
		close(fd);
	return -1;
}

static int read_full(int fd, void *buf, size_t n, int timeout_ms)
{
	uint8_t *p = buf;

	while (n) {
		struct pollfd pfd = { fd, POLLIN, 0 };
		ssize_t r;

		if (poll(&pfd, 1, timeout_ms) <= 0)
			return 0;
		r = read(fd, p, n);
		if (r <= 0)
			return -1;
		p += r;
		n -= (size_t)r;
	}
	return 1;
}

static uint32_t get16(const fzp_conn *c, const uint8_t *p)
{
	return c->msb ? (uint32_t)p[0] << 8 | p[1] : (uint32_t)p[1] << 8 | p[0];
}

static uint32_t get32(const fzp_conn *c, const uint8_t *p)
{
	return c->msb ? get16(c, p) << 16 | get16(c, p + 2)
		      : get16(c, p + 2) << 16 | get16(c, p);
}

static int parse_setup(fzp_conn *c, const uint8_t *s, size_t n, char *err,
		       size_t errlen)
{
	size_t vlen, nfmt, off;

	if (n < 40) {
		snprintf(err, errlen, "setup reply of %zu bytes", n);
		return 0;
	}
	c->id_base = get32(c, s + 12);
	c->id_mask = get32(c, s + 16);
	vlen = get16(c, s + 24);
	c->max_req_words = get16(c, s + 26);
	nfmt = s[29];
	off = 40 + ((vlen + 3) & ~(size_t)3) + 8 * nfmt;
	if (off + 40 > n) {
		snprintf(err, errlen, "setup reply truncated before the screen");
		return 0;
	}
	c->root = get32(c, s + off);
	c->width = (uint16_t)get16(c, s + off + 20);
	c->height = (uint16_t)get16(c, s + off + 22);
	c->root_visual = get32(c, s + off + 32);
	c->root_depth = s[off + 38];
	c->next_id = 1;
	return 1;
}

int fzp_open(fzp_conn *c, const char *display, int msb, char *err,
	     size_t errlen)
{
	uint8_t req[12] = { msb ? 'B' : 'l', 0 }, head[8], *rest;
	size_t more;
	int ok;

	memset(c, 0, sizeof *c);
	c->msb = msb;
	c->fd = connect_display(display, err, errlen);
	if (c->fd < 0)
		return 0;
	req[msb ? 3 : 2] = 11; /* protocol 11.0, no authorization */
	if (write(c->fd, req, sizeof req) != (ssize_t)sizeof req ||
	    read_full(c->fd, head, 8, 10000) != 1) {
		snprintf(err, errlen, "display %s: no setup reply", display);
		close(c->fd);
		return 0;
	}
	more = 4 * (size_t)get16(c, head + 6);
	rest = malloc(8 + more);
	if (!rest) {
		snprintf(err, errlen, "out of memory for the setup reply");
		close(c->fd);
		return 0;
	}
	memcpy(rest, head, 8);
	ok = read_full(c->fd, rest + 8, more, 10000) == 1;
	if (ok && head[0] != 1) {
		snprintf(err, errlen, "display %s refused the connection: %.*s",
			 display, (int)(head[1] < more ? head[1] : more), rest + 8);
		ok = 0;
	} else if (ok) {
		ok = parse_setup(c, rest, 8 + more, err, errlen);
	} else {
		snprintf(err, errlen, "display %s: setup reply cut short", display);
	}
	free(rest);
	if (!ok)
		close(c->fd);
	return ok;
}

void fzp_close(fzp_conn *c)
{
	if (c->fd >= 0)
		close(c->fd);
	c->fd = -1;
	free(c->out);
	c->out = NULL;
	c->nout = c->cap = 0;
}

void fzp_put8(fzp_conn *c, uint32_t v)
{
	if (c->nout == c->cap) {
		size_t cap = c->cap ? 2 * c->cap : 65536;
		uint8_t *p = realloc(c->out, cap);

		if (!p) {
			fprintf(stderr, "fuzz_proto: out of memory\n");
			exit(2);
		}
		c->out = p;
		c->cap = cap;
	}
	c->out[c->nout++] = (uint8_t)v;
}

void fzp_put16(fzp_conn *c, uint32_t v)
{
	fzp_put8(c, c->msb ? v >> 8 : v);
	fzp_put8(c, c->msb ? v : v >> 8);
}

void fzp_put32(fzp_conn *c, uint32_t v)
{
	fzp_put16(c, c->msb ? v >> 16 : v);
	fzp_put16(c, c->msb ? v : v >> 16);
}

size_t fzp_begin(fzp_conn *c, int opcode, int data)
{
	size_t at = c->nout;

	if (c->nstarts < FZP_MAX_STARTS)
		c->starts[c->nstarts++] = at;
	fzp_put8(c, (uint32_t)opcode);
	fzp_put8(c, (uint32_t)data);
	fzp_put16(c, 0);
	return at;
}

void fzp_end(fzp_conn *c, size_t at, long lie)
{
	uint32_t words;

	while ((c->nout - at) & 3)
		fzp_put8(c, 0);
	words = lie >= 0 ? (uint32_t)lie : (uint32_t)((c->nout - at) / 4);
	c->out[at + 2] = (uint8_t)(c->msb ? words >> 8 : words);
	c->out[at + 3] = (uint8_t)(c->msb ? words : words >> 8);
	c->seq++;
}

int fzp_send(fzp_conn *c, size_t done, size_t to)
{
	while (done < to) {
		struct pollfd pfd = { c->fd, POLLOUT, 0 };
		ssize_t w;

		/* the server stops reading while it writes to us: keep
		 * draining its output so neither side blocks; -1 when it
		 * takes nothing for 2 s */
		if (fzp_drain(c) < 0)
			return 0;
		if (poll(&pfd, 1, 2000) <= 0)
			return -1;
		w = send(c->fd, c->out + done, to - done,
			 MSG_NOSIGNAL | MSG_DONTWAIT);
		if (w < 0 && errno == EAGAIN)
			continue;
		if (w <= 0)
			return 0;
		done += (size_t)w;
	}
	return 1;
}

int fzp_flush(fzp_conn *c)
{
	int r = fzp_send(c, 0, c->nout);

	c->nout = 0;
	c->nstarts = 0;
	return r;
}

int fzp_drain(fzp_conn *c)
{
	uint8_t buf[65536];

	for (;;) {
		struct pollfd pfd = { c->fd, POLLIN, 0 };
		ssize_t r;

		if (poll(&pfd, 1, 0) <= 0)
			return 0;
		r = read(c->fd, buf, sizeof buf);
		if (r <= 0)
			return -1;
	}
}

static long now_ms(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec * 1000L + ts.tv_nsec / 1000000;
}

/* reads packets until the reply to 'seq' (returning it in reply, 32
 * bytes, extra data dropped) */
static int await_reply(fzp_conn *c, uint16_t seq, uint8_t *reply,
		       int timeout_ms)
{
	long end = now_ms() + timeout_ms;

	for (;;) {
		long left = end - now_ms();
		uint8_t p[32];
		int r;

		if (left <= 0)
			return 0;
		r = read_full(c->fd, p, 32, (int)left);
		if (r != 1)
			return r;
		if (p[0] == 1) { /* a reply: drop its data */
			size_t more = 4 * (size_t)get32(c, p + 4);
			uint8_t junk[4096];

			while (more) {
				size_t k = more < sizeof junk ? more : sizeof junk;

				r = read_full(c->fd, junk, k, (int)left);
				if (r != 1)
					return r;
				more -= k;
			}
			if (get16(c, p + 2) == seq) {
				memcpy(reply, p, 32);
				return 1;
			}
		}
	}
}

int fzp_sync(fzp_conn *c, int timeout_ms)
{
	uint8_t reply[32];
	size_t at = fzp_begin(c, 43, 0); /* GetInputFocus */
	int r;

	fzp_end(c, at, -1);
	r = fzp_flush(c);
	if (r <= 0)
		return r == 0 ? -1 : 0;
	return await_reply(c, c->seq, reply, timeout_ms);
}

int fzp_query_extension(fzp_conn *c, const char *name)
{
	uint8_t reply[32];
	size_t n = strlen(name), at = fzp_begin(c, 98, 0); /* QueryExtension */
	int r;

	fzp_put16(c, (uint32_t)n);
	fzp_put16(c, 0);
	for (size_t i = 0; i < n; i++)
		fzp_put8(c, (uint8_t)name[i]);
	fzp_end(c, at, -1);
	if (fzp_flush(c) <= 0)
		return -1;
	r = await_reply(c, c->seq, reply, 10000);
	if (r != 1)
		return -1;
	return reply[8] ? reply[9] : 0;
}

uint32_t fzp_new_id(fzp_conn *c)
{
	uint32_t shift = 0;

	while (shift < 32 && !((c->id_mask >> shift) & 1))
		shift++;
	return c->id_base | ((c->next_id++ << shift) & c->id_mask);
}

/*
 * The X protocol fuzzer's shared parts (tests/fuzz/fzp_*.c): a raw
 * connection to an X server in either byte order (no Xlib, so requests can
 * lie), request encoding, and the request makers: core drawing with random
 * GC state and clip lists (fzp_core.c), TITAN-3D requests of every minor
 * opcode with lying lengths (fzp_ext.c). A batch is made from one seed, so
 * a logged seed replays the batch.
 */
#ifndef FZP_H
#define FZP_H

#include <stddef.h>
#include <stdint.h>

typedef struct fzp_conn {
	int fd;
	int msb;             /* 1: 'B' (MSB first), 0: 'l' */
	uint32_t id_base, id_mask, next_id;
	uint32_t root, root_visual;
	int root_depth;
	uint16_t width, height;
	uint32_t max_req_words;
	uint16_t seq;        /* sequence number of the last request sent */
	int titan_major;     /* TITAN-3D's major opcode, 0 when absent */
	/* resources made by fzp_setup_resources */
	uint32_t win, pix24, pix1, gc, gc1, font;
	uint32_t ctx;        /* the last TITAN-3D context created (0: none) */
	/* the request being built, and the batch it goes into */
	uint8_t *out;
	size_t nout, cap;
	/* where each request of c->out starts (the first FZP_MAX_STARTS) */
#define FZP_MAX_STARTS 1024
	size_t starts[FZP_MAX_STARTS];
	int nstarts;
} fzp_conn;

/* Opens display (":N" or "N"), byte order msb; 0 with a message in err. */
int fzp_open(fzp_conn *c, const char *display, int msb, char *err,
	     size_t errlen);
void fzp_close(fzp_conn *c);

/* Request encoding into c->out, in the connection's byte order. */
void fzp_put8(fzp_conn *c, uint32_t v);
void fzp_put16(fzp_conn *c, uint32_t v);
void fzp_put32(fzp_conn *c, uint32_t v);
/* starts a request: opcode, data byte, length (patched by fzp_end) */
size_t fzp_begin(fzp_conn *c, int opcode, int data);
/* pads to 4 bytes and writes the true length, or 'lie' words when
 * lie >= 0 (the bytes sent stay as built) */
void fzp_end(fzp_conn *c, size_t at, long lie);
/* Sends bytes [from, to) of c->out: 1 sent, 0 closed, -1 stuck. */
int fzp_send(fzp_conn *c, size_t from, size_t to);
/* Sends c->out: 1 sent, 0 the server closed the connection, -1 it
 * took nothing for 2 s. */
int fzp_flush(fzp_conn *c);
/* Reads and drops whatever the server sent, without blocking. */
int fzp_drain(fzp_conn *c);
/* A GetInputFocus round trip within timeout_ms: 1 answered, 0 timed out,
 * -1 connection closed. */
int fzp_sync(fzp_conn *c, int timeout_ms);
/* QueryExtension; the major opcode or 0 (-1: connection lost) */
int fzp_query_extension(fzp_conn *c, const char *name);
uint32_t fzp_new_id(fzp_conn *c);

/* deterministic random numbers for one batch */
typedef struct fzp_rng {
	uint64_t s;
} fzp_rng;
uint32_t fzp_rand(fzp_rng *r);
uint32_t fzp_below(fzp_rng *r, uint32_t n);
/* a coordinate: an int16 extreme or a small value near the window */
int fzp_coord(fzp_rng *r);

/* A window, two pixmaps (depth 24 and 1), the font "fixed". */
void fzp_setup_resources(fzp_conn *c);
/* A fresh GC with random state, then n random core drawing requests. */
void fzp_core_batch(fzp_conn *c, fzp_rng *r, int n);
/* One TITAN-3D request, any minor opcode, length true or lying; 1 when
 * its length does not match the bytes sent (the request stream slips, so
 * the sequence numbers that follow are the server's guess). */
int fzp_ext_request(fzp_conn *c, fzp_rng *r);

#endif

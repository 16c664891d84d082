/*
 * The engine thread: the board runs behind its command buffers, as the
 * paper's renderer is decoupled from the host pipeline (§3: the host
 * "generates a sequence of instructions stored in a command buffer" while
 * the engine executes the previous one). tb_cmdbuf_queue hands a filled
 * command/data buffer pair to the board's thread and gives the caller an
 * empty pair back at once (double buffering: the host fills one while the
 * board runs the other; at most ENGINE_DEPTH pairs wait or run, the host
 * waits beyond that).
 *
 * Every other entry point of the board's API first waits for the queued
 * buffers to finish (engine_sync): tb_submit, tb_wait, the statistics, the
 * quadrant and host-access calls, the video calls. So host access to pixel
 * memory always sees every packet queued before it, the statistics are
 * exact when read, and code that only uses the API needs no locking of
 * its own. The thread is started by the first queued buffer; a board only
 * ever driven by tb_submit never has one. A small buffer queued while the
 * board is idle runs at once on the host's thread (ENGINE_INLINE_WORDS).
 * TITAN_ENGINE_THREAD=0 in the
 * environment runs queued buffers at once on the caller's thread (the same
 * results; for measuring what the thread buys).
 *
 * Approximates: one thread runs all four IOPs and twenty IPEs in packet
 * order; a buffer that stops at a malformed packet is reported by
 * tb_queue_errors, not by tb_cmdbuf_queue's return.
 */
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "board_priv.h"

/* buffers queued or running at once (one runs while the next waits) */
#define ENGINE_DEPTH 2
/* A buffer this small, queued while the board is idle, runs at once on
 * the host's thread: waking the engine thread (a futex and a cache
 * migration, some microseconds) would cost more than the overlap buys. */
#define ENGINE_INLINE_WORDS 4096
/* ... unless its data buffer says it has many pixels to move (RENDER's
 * glyph and trapezoid masks, images): few packets, much work. */
#define ENGINE_INLINE_BYTES (64u << 10)

struct engine_job {
	uint32_t *cmd;
	size_t ncmd, cmd_cap;
	uint8_t *data;
	size_t ndata, data_cap;
};

struct tb_engine {
	pthread_mutex_t lock;
	pthread_cond_t work; /* a job queued, or stop */
	pthread_cond_t idle; /* a job finished */
	pthread_t thread;
	bool started, stop, inline_only;
	/* queued jobs, ring[head] runs first; pending counts the one being
	 * run until it has finished */
	struct engine_job ring[ENGINE_DEPTH];
	int head, pending;
	/* emptied buffer pairs for the next tb_cmdbuf_queue */
	struct engine_job spare[ENGINE_DEPTH + 1];
	int nspare;
	/* buffers that stopped at a malformed packet since the last
	 * tb_queue_errors, and the first one's status */
	unsigned errors;
	tb_status first_error;
	uint64_t queued, host_waits, inline_runs;
};

static void job_free(struct engine_job *j)
{
	free(j->cmd);
	free(j->data);
	memset(j, 0, sizeof(*j));
}

static void note_error(struct tb_engine *en, const tb_status *st)
{
	if (en->errors++ == 0)
		en->first_error = *st;
}

static void *engine_main(void *arg)
{
	tb_board *b = arg;
	struct tb_engine *en = b->engine;
	pthread_mutex_lock(&en->lock);
	for (;;) {
		while (en->pending == 0 && !en->stop)
			pthread_cond_wait(&en->work, &en->lock);
		if (en->pending == 0)
			break;
		struct engine_job *j = &en->ring[en->head];
		pthread_mutex_unlock(&en->lock);
		tb_status st;
		bool ok = iop_run(b, j->cmd, j->ncmd, j->data, j->ndata, &st);
		pthread_mutex_lock(&en->lock);
		if (!ok)
			note_error(en, &st);
		j->ncmd = j->ndata = 0;
		if (en->nspare < ENGINE_DEPTH + 1)
			en->spare[en->nspare++] = *j;
		else
			job_free(j);
		memset(j, 0, sizeof(*j));
		en->head = (en->head + 1) % ENGINE_DEPTH;
		/* atomic: tb_cmdbuf_offer reads it without the lock */
		__atomic_store_n(&en->pending, en->pending - 1,
				 __ATOMIC_RELAXED);
		pthread_cond_broadcast(&en->idle);
	}
	pthread_mutex_unlock(&en->lock);
	return NULL;
}

bool engine_init(tb_board *b, char *err, size_t errlen)
{
	struct tb_engine *en = calloc(1, sizeof(*en));
	if (!en) {
		tb_errorf(err, errlen, "out of memory for the engine queue");
		return false;
	}
	pthread_mutex_init(&en->lock, NULL);
	pthread_cond_init(&en->work, NULL);
	pthread_cond_init(&en->idle, NULL);
	const char *t = getenv("TITAN_ENGINE_THREAD");
	if (t && strcmp(t, "0") == 0)
		en->inline_only = true;
	else if (t && *t && strcmp(t, "1") != 0)
		fprintf(stderr, "hwemu: TITAN_ENGINE_THREAD=%s is not 0 or 1; "
			"using the engine thread\n", t);
	b->engine = en;
	return true;
}

void engine_fini(tb_board *b)
{
	struct tb_engine *en = b->engine;
	if (!en)
		return;
	if (en->started) {
		pthread_mutex_lock(&en->lock);
		en->stop = true;
		pthread_cond_signal(&en->work);
		pthread_mutex_unlock(&en->lock);
		pthread_join(en->thread, NULL); /* runs what was queued */
	}
	for (int k = 0; k < en->nspare; k++)
		job_free(&en->spare[k]);
	pthread_cond_destroy(&en->idle);
	pthread_cond_destroy(&en->work);
	pthread_mutex_destroy(&en->lock);
	free(en);
	b->engine = NULL;
}

void engine_sync(const tb_board *b)
{
	struct tb_engine *en = b->engine;
	/* started is only written by the host thread (the one queueing), so
	 * a board without a thread costs no lock here. The engine thread
	 * never calls the public API (the blocks call each other's internal
	 * functions), so it never waits for itself. */
	if (!en || !en->started)
		return;
	pthread_mutex_lock(&en->lock);
	while (en->pending > 0)
		pthread_cond_wait(&en->idle, &en->lock);
	pthread_mutex_unlock(&en->lock);
}

/* cb's buffers become job j; cb gets a spare pair (or none: it grows) */
static void hand_over(struct tb_engine *en, tb_cmdbuf *cb,
		      struct engine_job *j)
{
	j->cmd = cb->cmd;
	j->ncmd = cb->ncmd;
	j->cmd_cap = cb->cmd_cap;
	j->data = cb->data;
	j->ndata = cb->ndata;
	j->data_cap = cb->data_cap;
	struct engine_job s = { 0 };
	if (en->nspare > 0)
		s = en->spare[--en->nspare];
	cb->cmd = s.cmd;
	cb->cmd_cap = s.cmd_cap;
	cb->data = s.data;
	cb->data_cap = s.data_cap;
	tb_cmdbuf_reset(cb);
}

/* cb becomes the last queued job and the thread is told (lock held, a
 * slot free) */
static void queue_locked(struct tb_engine *en, tb_cmdbuf *cb)
{
	int slot = (en->head + en->pending) % ENGINE_DEPTH;
	hand_over(en, cb, &en->ring[slot]);
	__atomic_store_n(&en->pending, en->pending + 1, __ATOMIC_RELAXED);
	en->queued++;
	pthread_cond_signal(&en->work);
}

static bool start_thread(tb_board *b)
{
	struct tb_engine *en = b->engine;
	/* the host's signals (the X server's scheduler timer, SIGIO, ...)
	 * stay with the host's threads: the engine thread starts with all
	 * of them blocked */
	sigset_t all, old;
	sigfillset(&all);
	pthread_sigmask(SIG_SETMASK, &all, &old);
	int rc = pthread_create(&en->thread, NULL, engine_main, b);
	pthread_sigmask(SIG_SETMASK, &old, NULL);
	if (rc != 0) {
		fprintf(stderr, "hwemu: cannot start the engine thread; "
			"running command buffers on the host's thread\n");
		en->inline_only = true;
		return false;
	}
	/* named, so that top -H and perf tell the board from the server */
	pthread_setname_np(en->thread, "titan-engine");
	en->started = true;
	return true;
}

bool tb_cmdbuf_queue(tb_cmdbuf *cb, tb_board *board)
{
	struct tb_engine *en = board->engine;
	if (cb->ncmd == 0) {
		tb_cmdbuf_reset(cb);
		return true;
	}
	if (!en->started && !en->inline_only)
		start_thread(board);
	if (!en->started) {
		tb_status st;
		bool ok = iop_run(board, cb->cmd, cb->ncmd, cb->data,
				  cb->ndata, &st);
		if (!ok)
			note_error(en, &st);
		en->queued++;
		en->inline_runs++;
		tb_cmdbuf_reset(cb);
		return true;
	}
	pthread_mutex_lock(&en->lock);
	if (en->pending == 0 && cb->ncmd < ENGINE_INLINE_WORDS &&
	    cb->ndata < ENGINE_INLINE_BYTES) {
		/* idle: the host owns the board until it queues again */
		pthread_mutex_unlock(&en->lock);
		tb_status st;
		bool ok = iop_run(board, cb->cmd, cb->ncmd, cb->data,
				  cb->ndata, &st);
		pthread_mutex_lock(&en->lock);
		if (!ok)
			note_error(en, &st);
		en->queued++;
		en->inline_runs++;
		pthread_mutex_unlock(&en->lock);
		tb_cmdbuf_reset(cb);
		return true;
	}
	if (en->pending == ENGINE_DEPTH)
		en->host_waits++;
	while (en->pending == ENGINE_DEPTH)
		pthread_cond_wait(&en->idle, &en->lock);
	queue_locked(en, cb);
	pthread_mutex_unlock(&en->lock);
	return true;
}

bool tb_cmdbuf_offer(tb_cmdbuf *cb, tb_board *board)
{
	struct tb_engine *en = board->engine;
	/* what tb_cmdbuf_queue would run inline stays to grow: waking the
	 * thread for it costs more than the overlap buys */
	if ((cb->ncmd < ENGINE_INLINE_WORDS &&
	     cb->ndata < ENGINE_INLINE_BYTES) || en->inline_only)
		return false;
	/* a busy board is seen without the lock: the common case when the
	 * host outruns it costs a load a request. Only an idle board takes
	 * the buffer, so a busy one is not handed a small second job per
	 * request but the host's whole next buffer when it is done. */
	if (en->started && __atomic_load_n(&en->pending, __ATOMIC_RELAXED))
		return false;
	if (!en->started && !start_thread(board))
		return false;
	pthread_mutex_lock(&en->lock);
	bool idle = en->pending == 0;
	if (idle)
		queue_locked(en, cb);
	pthread_mutex_unlock(&en->lock);
	return idle;
}

unsigned tb_queue_errors(tb_board *board, tb_status *first)
{
	struct tb_engine *en = board->engine;
	bool locked = en->started;
	if (locked)
		pthread_mutex_lock(&en->lock);
	unsigned n = en->errors;
	if (n && first)
		*first = en->first_error;
	en->errors = 0;
	if (locked)
		pthread_mutex_unlock(&en->lock);
	return n;
}

void tb_queue_stats(tb_board *board, uint64_t *queued, uint64_t *inline_runs,
		    uint64_t *host_waits)
{
	struct tb_engine *en = board->engine;
	engine_sync(board);
	if (queued)
		*queued = en->queued;
	if (inline_runs)
		*inline_runs = en->inline_runs;
	if (host_waits)
		*host_waits = en->host_waits;
}

/*
 * The video output (§3, §3.3): a timer at the refresh rate drives the
 * board's timing generator (tb_video_advance), whose refresh events run the
 * post-rendering area copy from the rgba quadrant to the display buffer.
 * After a refresh that showed new work, the monitor image (display buffer
 * through the RAMDACs) is written to the -fbdir / -shmem XWD image.
 *
 * Approximates: the X server's timers have millisecond resolution and run
 * only between requests, so a refresh may come up to one request late; the
 * board counts each elapsed period as one event all the same.
 */
#ifdef HAVE_DIX_CONFIG_H
#include <dix-config.h>
#endif

#include <stdlib.h>
#include <time.h>

#include "os.h"

#include "titan.h"

uint64_t
titan_host_ns(void)
{
	struct timespec t;

	clock_gettime(CLOCK_MONOTONIC, &t);
	return (uint64_t)t.tv_sec * 1000000000u + (uint64_t)t.tv_nsec;
}

static uint64_t
period_ns(void)
{
	return (uint64_t)(1e9 / titan_opts.refresh_hz);
}

static uint64_t
video_now(titan_screen *ts)
{
	return titan_host_ns() - ts->t0_ns;
}

int
titan_monitor_width(const titan_screen *ts)
{
	if (titan_opts.stereo && titan_opts.stereo_view == TITAN_VIEW_BOTH)
		return 2 * ts->args.width;
	return ts->args.width;
}

/* The monitor image: one eye, or both side by side, left first. */
static void
scan_monitor(titan_screen *ts, uint32_t *out)
{
	size_t w = (size_t)ts->args.width;

	if (!titan_opts.stereo || titan_opts.stereo_view == TITAN_VIEW_LEFT) {
		tb_video_scanout_eye(ts->board, TB_EYE_LEFT, out, w);
	} else if (titan_opts.stereo_view == TITAN_VIEW_RIGHT) {
		tb_video_scanout_eye(ts->board, TB_EYE_RIGHT, out, w);
	} else {
		tb_video_scanout_eye(ts->board, TB_EYE_LEFT, out, 2 * w);
		tb_video_scanout_eye(ts->board, TB_EYE_RIGHT, out + w, 2 * w);
	}
}

/* Rewrites the XWD image when the display can have changed. */
static void
update_monitor(titan_screen *ts)
{
	tb_stats st;

	if (!ts->monitor.pixels)
		return;
	tb_stats_get(ts->board, &st);
	if (st.packets == ts->monitor_packets &&
	    ts->cmap_serial == ts->monitor_cmap_serial)
		return;
	scan_monitor(ts, ts->monitor.pixels);
	ts->monitor_packets = st.packets;
	ts->monitor_cmap_serial = ts->cmap_serial;
}

static CARD32
refresh(OsTimerPtr timer, CARD32 now, void *arg)
{
	titan_screen *ts = arg;
	uint64_t p = period_ns(), t, next;

	titan_stereo_refresh(ts);
	titan_engine_flush(ts);
	t = video_now(ts);
	if (tb_video_advance(ts->board, t))
		update_monitor(ts);
	next = (t / p + 1) * p;
	return (CARD32)((next - t + 999999) / 1000000);
}

void
titan_video_start(titan_screen *ts)
{
	/* the first frame shows the root window without waiting a period */
	ts->monitor_packets = UINT64_MAX;
	ts->refresh_timer = TimerSet(NULL, 0, 1, refresh, ts);
}

void
titan_video_stop(titan_screen *ts)
{
	TimerFree(ts->refresh_timer);
	ts->refresh_timer = NULL;
}

const uint32_t *
titan_video_snapshot(titan_screen *ts)
{
	size_t n = (size_t)titan_monitor_width(ts) * ts->args.height;

	titan_stereo_refresh(ts);
	titan_engine_flush(ts);
	if (tb_video_advance(ts->board, video_now(ts)))
		update_monitor(ts);
	if (!ts->scan)
		ts->scan = malloc(n * sizeof(*ts->scan));
	if (!ts->scan)
		return NULL;
	scan_monitor(ts, ts->scan);
	return ts->scan;
}

int
titan_video_wid_buffer(titan_screen *ts, int wid, WindowPtr win)
{
	if (!win || ts->wid_display_window[wid] != win)
		return 0;
	if (ts->wid_right_on[wid])
		return (int)TB_WID_BUFFERS(ts->wid_display[wid], 1);
	return ts->wid_display[wid];
}

void
titan_video_wid_given(titan_screen *ts, int wid)
{
	ts->wid_display[wid] = 0;
	ts->wid_right_on[wid] = false;
	ts->wid_display_window[wid] = NULL;
}

int
titan_video_display_quad(titan_screen *ts, int buffer)
{
	char err[256];

	if (ts->display_quad_made[buffer])
		return ts->display_quad[buffer];
	ts->display_quad[buffer] = tb_quadrant_alloc_display(ts->board, buffer,
							     err, sizeof(err));
	if (ts->display_quad[buffer] < 0) {
		/* tried again at the next use; said once */
		if (!ts->display_quad_failed[buffer])
			LogMessage(X_WARNING, "Xtitan: screen %d: display buffer %d: "
				   "%s\n", ts->index, buffer, err);
		ts->display_quad_failed[buffer] = true;
		return -1;
	}
	ts->display_quad_made[buffer] = true;
	return ts->display_quad[buffer];
}

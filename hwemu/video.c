/*
 * The video section (§3, §3.3, §5): the integrated timing generator raising
 * refresh events at the configured rate, the draw-to-display "post
 * rendering area copy", and the monitor image scanned from display
 * quadrant 0 through the RAMDACs, the display pixel's tag choosing the
 * window's colormap table. Approximates: time is host time handed in by
 * tb_video_advance (the first call sets the phase); events are serviced at
 * the next PCE boundary, which is at once because tb_submit runs each
 * packet to completion. The auto post copy of each refresh is charged
 * as the full frame the board copies, but the host moves only the rows
 * written since the last one (packets, VIDEO post copies over the
 * display, host access through tb_prepare_access): the other rows of the
 * display already hold the same words. The scanout reads each pixel's
 * word from the display buffer its tag's attribute entry selects (the
 * tag itself always from display buffer 0), and the post copy writes the
 * word into that buffer as well as into buffer 0 (docs/video.md). In the
 * stereo mode the right eye is scanned the same way through each entry's
 * right-eye buffer. Approximates stereo: the two fields of a frame are
 * not told apart in time; both eyes are scanned from the same state.
 */
#include <math.h>
#include <stdint.h>
#include <string.h>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "board_priv.h"

/* Host time the timing generator catches up on in refresh events; a
 * longer gap (a suspended host, a stepped clock) counts as one refresh,
 * so that catching up never costs more than one. */
#define VIDEO_MAX_CATCHUP_S 10

void video_init(struct tb_video *v, double hz)
{
	memset(v, 0, sizeof(*v));
	v->mhz = (uint32_t)llround(hz * 1000.0);
	v->post_quad = -1;
	v->dirty_y0 = 0;
	v->dirty_y1 = TB_QUAD_H;
}

void video_damage_display(tb_board *b, int y, int h)
{
	struct tb_video *v = &b->video;
	if (h <= 0)
		return;
	if (v->dirty_y0 >= v->dirty_y1) {
		v->dirty_y0 = y;
		v->dirty_y1 = y + h;
		return;
	}
	if (y < v->dirty_y0)
		v->dirty_y0 = y;
	if (y + h > v->dirty_y1)
		v->dirty_y1 = y + h;
}

void video_damage(tb_board *b, int quad, int y, int h)
{
	if (quad == b->video.post_quad)
		video_damage_display(b, y, h);
}

void video_damage_all(tb_board *b)
{
	b->video.dirty_y0 = 0;
	b->video.dirty_y1 = TB_QUAD_H;
}

/* Boundaries are counted exactly: event k falls at start + k / rate. */
bool video_set_rate_mhz(struct tb_video *v, uint32_t mhz)
{
	if (mhz < 1000 || mhz > 240000)
		return false;
	if (v->started) {
		/* rebase the phase on the last boundary passed */
		unsigned __int128 ps = (unsigned __int128)v->count * 1000000000000ull;
		v->start_ns += (uint64_t)((ps + v->mhz - 1) / v->mhz);
		v->count = 0;
	}
	v->mhz = mhz;
	return true;
}

unsigned tb_video_advance(tb_board *board, uint64_t now_ns)
{
	engine_sync(board); /* the engine thread's packets may set the rate */
	struct tb_video *v = &board->video;
	if (!v->started) {
		v->started = true;
		v->start_ns = now_ns;
		return 0;
	}
	if (now_ns <= v->start_ns)
		return 0;
	unsigned __int128 e = (unsigned __int128)(now_ns - v->start_ns) * v->mhz;
	uint64_t total = (uint64_t)(e / 1000000000000ull);
	if (total <= v->count)
		return 0;
	uint64_t n = total - v->count;
	v->count = total;
	if (n > (uint64_t)v->mhz * VIDEO_MAX_CATCHUP_S / 1000 + 1) {
		/* a host clock jump, not frames the board missed: the timing
		 * generator takes up its phase again now, for one refresh */
		v->start_ns = now_ns;
		v->count = 0;
		n = 1;
	}
	v->pending += (unsigned)n;
	if (!board->busy)
		pce_service_refresh(board);
	return (unsigned)n;
}

void tb_video_set_auto_post(tb_board *board, int src_quad, bool enable)
{
	engine_sync(board);
	board->video.auto_post = enable && pixmem_valid(&board->pm, src_quad);
	board->video.post_quad = src_quad;
	video_damage_all(board);
}

uint64_t tb_video_frame_count(const tb_board *board)
{
	engine_sync(board);
	return board->video.frames;
}

/* n bytes from s to d past the host's cache (the caller fences): the
 * display buffer is read again only by the monitor's scan-out, and a
 * full-frame post copy at every refresh through the cache evicted the
 * pixels and depths the engine draws into next. */
static void copy_streamed(void *d, const void *s, size_t n, bool stream)
{
#ifdef __SSE2__
	uint8_t *dp = d;
	const uint8_t *sp = s;
	size_t k = 0;
	if (!stream || ((uintptr_t)dp & 15)) {
		memcpy(d, s, n);
		return;
	}
	for (; k + 64 <= n; k += 64) {
		__m128i a = _mm_loadu_si128((const __m128i *)(sp + k));
		__m128i b = _mm_loadu_si128((const __m128i *)(sp + k + 16));
		__m128i c = _mm_loadu_si128((const __m128i *)(sp + k + 32));
		__m128i e = _mm_loadu_si128((const __m128i *)(sp + k + 48));
		_mm_stream_si128((__m128i *)(dp + k), a);
		_mm_stream_si128((__m128i *)(dp + k + 16), b);
		_mm_stream_si128((__m128i *)(dp + k + 32), c);
		_mm_stream_si128((__m128i *)(dp + k + 48), e);
	}
	memcpy(dp + k, sp + k, n - k);
#else
	memcpy(d, s, n);
#endif
}

static void copy_rows(tb_board *b, const struct tb_plane *src, int sx, int sy,
		      int dx, int dy, int w, int r0, int r1)
{
	struct tb_plane disp = pixmem_display(&b->pm);
	/* a window's few rows (a DBE swap's) stay in the cache */
	bool stream = (uint64_t)w * (uint64_t)(r1 - r0) * 4 >= (64u << 10);
	if (sx == 0 && dx == 0 && sy == dy && w == TB_QUAD_W) {
		/* whole rows: one run of words in each plane */
		size_t o = (size_t)(sy + r0) * TB_QUAD_W;
		size_t n = (size_t)(r1 - r0) * TB_QUAD_W;
		if (r1 > r0) {
			copy_streamed(disp.data + o, src->data + o, n * 4,
				      stream);
			copy_streamed(disp.tags + o, src->tags + o, n,
				      stream);
		}
	} else {
		for (int r = r0; r < r1; r++) {
			size_t so = (size_t)(sy + r) * TB_QUAD_W + (size_t)sx;
			size_t d = (size_t)(dy + r) * TB_QUAD_W + (size_t)dx;
			copy_streamed(disp.data + d, src->data + so,
				      (size_t)w * 4, stream);
			copy_streamed(disp.tags + d, src->tags + so,
				      (size_t)w, stream);
		}
	}
#ifdef __SSE2__
	if (stream)
		_mm_sfence(); /* the streamed stores before what reads them */
#endif
}

static void charge_post_copy(tb_board *b, int dx, int dy, int w, int h,
			     unsigned times);

/* The post copy writes a pixel's word into the display buffer its Id's
 * attribute entry selects as well as into display buffer 0 (which holds
 * every tag and is the default), so that drawing into a window whose Id
 * shows another buffer (the DDX's DBE flip) reaches the monitor at the
 * next refresh, like any window's (docs/video.md). */
static void mirror_rows(tb_board *b, int x0, int y0, int w, int r0, int r1)
{
	bool any = false;
	for (int k = 0; k < TB_NUM_WIDS; k++)
		if (b->dac.wid_buffer[k] != 0)
			any = true;
	if (!any)
		return;
	struct tb_plane disp = pixmem_display(&b->pm);
	for (int r = r0; r < r1; r++) {
		size_t o = (size_t)(y0 + r) * TB_QUAD_W + (size_t)x0;
		for (int x = 0; x < w; x++) {
			unsigned k = b->dac.wid_buffer[disp.tags[o + x] &
						       TB_TAG_MASK];
			int s = TB_PHYS_DISPLAY0 + (int)k;
			if (k != 0 && s < b->pm.nslots)
				b->pm.phys[s].data[o + x] = disp.data[o + x];
		}
	}
}

void video_post_copy(tb_board *b, const struct tb_plane *src, int sx, int sy,
		     int dx, int dy, int w, int h, unsigned times)
{
	copy_rows(b, src, sx, sy, dx, dy, w, 0, h);
	mirror_rows(b, dx, dy, w, 0, h);
	video_damage_display(b, dy, h);
	charge_post_copy(b, dx, dy, w, h, times);
}

void video_auto_post(tb_board *b, const struct tb_plane *src, unsigned times)
{
	struct tb_video *v = &b->video;
	int h = b->cfg.height;
	int r0 = v->dirty_y0 > 0 ? v->dirty_y0 : 0;
	int r1 = v->dirty_y1 < h ? v->dirty_y1 : h;
	copy_rows(b, src, 0, 0, 0, 0, b->cfg.width, r0, r1);
	mirror_rows(b, 0, 0, b->cfg.width, r0, r1);
	v->dirty_y0 = v->dirty_y1 = 0;
	/* the board copies every row of every event all the same */
	charge_post_copy(b, 0, 0, b->cfg.width, h, times);
}

static void charge_post_copy(tb_board *b, int dx, int dy, int w, int h,
			     unsigned times)
{
	struct tb_instr in = { .op = TB_OP_VIDEO, .flags = TB_VIDEO_POST_COPY };
	struct tb_exec e = { .b = b, .in = &in };
	e.pl.rop = TB_ROP_COPY;
	e.pl.pm = 0xffffffffu;
	e.pl.we_data = e.pl.we_tag = e.pl.any_write = true;
	pce_chain_for(b, &in, &e.pl, &e.chain);
	b->stats.post_copy_pixels += (uint64_t)w * (uint64_t)h * times;
	for (unsigned t = 0; t < times; t++) {
		pce_begin(&e);
		pce_account_rows(&e, dx, dy, w, h, true);
		pce_account_rect_written(&e, dx, dy, w, h);
	}
}

/* The display buffers the attribute table can select (§3.2: four display
 * quadrants with 1M VRAM, one with 256K; a buffer that does not exist
 * reads as zero words), and whether any Id selects one other than 0. */
static void display_buffers(tb_board *b, const uint8_t *sel,
			    const uint32_t **buf, bool *selects)
{
	for (int k = 0; k < TB_NUM_DISPLAY_BUFFERS; k++) {
		int s = TB_PHYS_DISPLAY0 + k;
		buf[k] = s < b->pm.nslots ? b->pm.phys[s].data : NULL;
	}
	*selects = false;
	for (int w = 0; w < TB_NUM_WIDS; w++)
		if (sel[w] != 0)
			*selects = true;
}

void tb_video_set_stereo(tb_board *board, bool on)
{
	engine_sync(board);
	board->video.stereo = on;
}

void tb_video_scanout(tb_board *board, uint32_t *out, size_t stride)
{
	tb_video_scanout_eye(board, TB_EYE_LEFT, out, stride);
}

void tb_video_scanout_eye(tb_board *board, enum tb_eye eye, uint32_t *out,
			  size_t stride)
{
	engine_sync(board); /* the display as every queued packet left it */
	struct tb_plane disp = pixmem_display(&board->pm);
	const uint32_t *buf[TB_NUM_DISPLAY_BUFFERS];
	bool selects = false;
	const uint8_t *sel = eye == TB_EYE_RIGHT && board->video.stereo
		? board->dac.wid_right : board->dac.wid_buffer;
	display_buffers(board, sel, buf, &selects);
	for (int y = 0; y < board->cfg.height; y++) {
		const uint32_t *d = disp.data + (size_t)y * TB_QUAD_W;
		const uint8_t *t = disp.tags + (size_t)y * TB_QUAD_W;
		uint32_t *o = out + (size_t)y * stride;
		if (!selects) {
			for (int x = 0; x < board->cfg.width; x++)
				o[x] = ramdac_lookup(&board->dac, d[x], t[x]);
			continue;
		}
		for (int x = 0; x < board->cfg.width; x++) {
			/* the tag (display buffer 0's) picks the buffer */
			unsigned b = sel[t[x] & TB_TAG_MASK];
			uint32_t w = b == 0 ? d[x] : buf[b] ?
				buf[b][(size_t)y * TB_QUAD_W + x] : 0;
			o[x] = ramdac_lookup(&board->dac, w, t[x]);
		}
	}
}

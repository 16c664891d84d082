/* Shared helpers of the hwemu unit tests (see test_util.h). */
#include <stdio.h>
#include <stdlib.h>

#include "test_util.h"

void tu_open(tu_env *t, enum tb_path path, bool with_z)
{
	tb_config cfg;
	char err[160];
	tb_config_defaults(&cfg);
	cfg.path = path;
	t->b = tb_board_create(&cfg, err, sizeof(err));
	if (!t->b)
		fail_msg("tb_board_create: %s", err);
	t->rgba = tb_quadrant_alloc(t->b, TB_QUAD_RGBA, -1, err, sizeof(err));
	assert_true(t->rgba >= 0);
	t->z = -1;
	if (with_z) {
		t->z = tb_quadrant_alloc(t->b, TB_QUAD_Z, t->rgba, err,
					 sizeof(err));
		assert_true(t->z >= 0);
	}
	tb_cmdbuf_init(&t->cb);
	tb_emit_reg(&t->cb, TB_REG_DST_QUAD, (uint32_t)t->rgba);
	tb_emit_reg(&t->cb, TB_REG_SRC_QUAD, (uint32_t)t->rgba);
	if (with_z)
		tb_emit_reg(&t->cb, TB_REG_Z_QUAD, (uint32_t)t->z);
	tu_run(t);
	tb_stats_reset(t->b);
}

void tu_close(tu_env *t)
{
	tb_cmdbuf_fini(&t->cb);
	tb_board_destroy(t->b);
	t->b = NULL;
}

void tu_run(tu_env *t)
{
	tb_status st;
	if (!tb_cmdbuf_flush(&t->cb, t->b, &st))
		fail_msg("submit failed: %s (%s)", st.message,
			 tb_error_name(st.error));
}

tb_status tu_run_fail(tu_env *t, enum tb_error err)
{
	tb_status st;
	bool ok = tb_cmdbuf_flush(&t->cb, t->b, &st);
	if (ok)
		fail_msg("submit succeeded, expected %s", tb_error_name(err));
	if (st.error != err)
		fail_msg("got %s (%s), expected %s", tb_error_name(st.error),
			 st.message, tb_error_name(err));
	return st;
}

uint32_t tu_px(tu_env *t, int quad, int x, int y)
{
	return tb_quadrant_data(t->b, quad)[(size_t)y * TB_QUAD_W + x];
}

uint8_t tu_tag(tu_env *t, int quad, int x, int y)
{
	return tb_quadrant_tags(t->b, quad)[(size_t)y * TB_QUAD_W + x];
}

uint32_t tu_hash(uint32_t x)
{
	x ^= x >> 16;
	x *= 0x7feb352du;
	x ^= x >> 15;
	x *= 0x846ca68bu;
	x ^= x >> 16;
	return x;
}

void tu_pattern(tu_env *t, int quad, uint32_t seed)
{
	tb_cmdbuf cb;
	tb_cmdbuf_init(&cb);
	uint32_t *px;
	uint32_t off = tb_data_alloc(&cb, TB_QUAD_W * 4 * 64, (void **)&px);
	tb_emit_reg(&cb, TB_REG_DST_QUAD, (uint32_t)quad);
	for (int y0 = 0; y0 < TB_QUAD_H; y0 += 64) {
		for (int k = 0; k < TB_QUAD_W * 64; k++)
			px[k] = tu_hash(seed * 7919u +
					(uint32_t)(y0 * TB_QUAD_W + k));
		tb_emit_dma(&cb, TB_OP_DMA_WRITE, TB_DMA_2D_UNPACKED, 0, y0,
			    TB_QUAD_W, 64, off, TB_QUAD_W * 4);
		tb_status st;
		if (!tb_cmdbuf_flush(&cb, t->b, &st))
			fail_msg("pattern: %s", st.message);
		off = tb_data_alloc(&cb, TB_QUAD_W * 4 * 64, (void **)&px);
		tb_emit_reg(&cb, TB_REG_DST_QUAD, (uint32_t)quad);
	}
	tb_cmdbuf_reset(&cb);
	tb_emit_reg(&cb, TB_REG_DST_QUAD, (uint32_t)t->rgba);
	tb_status st;
	if (!tb_cmdbuf_flush(&cb, t->b, &st))
		fail_msg("pattern: %s", st.message);
	tb_cmdbuf_fini(&cb);
}

int tu_bres_pixels(int x0, int y0, int x1, int y1, bool on_zero,
		   int (*out)[2], int max)
{
	int dx = abs(x1 - x0), dy = abs(y1 - y0);
	int sx = x1 >= x0 ? 1 : -1, sy = y1 >= y0 ? 1 : -1;
	bool xmaj = dx >= dy;
	int major = xmaj ? dx : dy, minor = xmaj ? dy : dx;
	int d = 2 * minor - major;
	int x = x0, y = y0, n = 0;
	for (int k = 0; k <= major; k++) {
		if (n < max) {
			out[n][0] = x;
			out[n][1] = y;
		}
		n++;
		if (d > 0 || (on_zero && d == 0)) {
			if (xmaj)
				y += sy;
			else
				x += sx;
			d -= 2 * major;
		}
		d += 2 * minor;
		if (xmaj)
			x += sx;
		else
			y += sy;
	}
	return n;
}

static void bres_line(tb_cmdbuf *cb, int x0, int y0, int x1, int y1,
		      bool on_zero, bool join, uint32_t style)
{
	void (*emit)(tb_cmdbuf *, uint32_t, int, int, uint32_t, int32_t,
		     int32_t, int32_t) = join ? tb_emit_line_join
					      : tb_emit_line;
	int dx = abs(x1 - x0), dy = abs(y1 - y0);
	uint32_t flags = (on_zero ? TB_LINE_STEP_ON_ZERO : 0) | style;
	if (x1 < x0)
		flags |= TB_LINE_XNEG;
	if (y1 < y0)
		flags |= TB_LINE_YNEG;
	if (dx >= dy) {
		/* f = d - 2*minor before each step: C = -major, the major
		 * increment 2*minor, the minor one -2*major */
		emit(cb, flags, x0, y0, (uint32_t)dx + 1, 2 * dy, -2 * dx,
		     -dx);
	} else {
		emit(cb, flags | TB_LINE_YMAJOR, x0, y0, (uint32_t)dy + 1,
		     -2 * dy, 2 * dx, -dy);
	}
}

void tu_emit_bres_line(tb_cmdbuf *cb, int x0, int y0, int x1, int y1,
		       bool on_zero)
{
	bres_line(cb, x0, y0, x1, y1, on_zero, false, 0);
}

void tu_emit_bres_line_join(tb_cmdbuf *cb, int x0, int y0, int x1, int y1,
			    bool on_zero)
{
	bres_line(cb, x0, y0, x1, y1, on_zero, true, 0);
}

void tu_emit_bres_line_styled(tb_cmdbuf *cb, int x0, int y0, int x1, int y1,
			      bool on_zero, uint32_t style)
{
	bres_line(cb, x0, y0, x1, y1, on_zero, true, style);
}

/* the edges through v[], interior positive, and the vertices' extent */
static void poly_edges(int n, const int v[][2], tb_linfn e[4], int box[4])
{
	int minx = v[0][0], maxx = minx, miny = v[0][1], maxy = miny;
	for (int k = 0; k < n; k++) {
		e[k] = tb_edge_through(v[k][0], v[k][1], v[(k + 1) % n][0],
				       v[(k + 1) % n][1]);
		minx = v[k][0] < minx ? v[k][0] : minx;
		maxx = v[k][0] > maxx ? v[k][0] : maxx;
		miny = v[k][1] < miny ? v[k][1] : miny;
		maxy = v[k][1] > maxy ? v[k][1] : maxy;
	}
	/* interior positive: flip when the third vertex is on the negative
	 * side of the first edge */
	int64_t s = e[0].a * v[2][0] + e[0].b * v[2][1] + e[0].c;
	if (s < 0)
		for (int k = 0; k < n; k++) {
			e[k].a = -e[k].a;
			e[k].b = -e[k].b;
			e[k].c = -e[k].c;
		}
	box[0] = minx;
	box[1] = miny;
	box[2] = maxx - minx + 1;
	box[3] = maxy - miny + 1;
}

static tb_linfn plane3(const int v[][2], const int64_t val[3])
{
	int xy[3][2];
	for (int k = 0; k < 3; k++) {
		xy[k][0] = v[k][0];
		xy[k][1] = v[k][1];
	}
	return tb_plane_through(xy, val);
}

void tu_emit_poly(tb_cmdbuf *cb, int n, const int v[][2], uint32_t flags,
		  const int rgb[][3], const uint32_t *z)
{
	tb_linfn e[4] = { { 0, 0, 0 } };
	int box[4];
	poly_edges(n, v, e, box);
	tb_linfn attr[4];
	for (int a = 0; a < 4; a++) {
		int64_t val[3];
		for (int k = 0; k < 3; k++)
			val[k] = a < 3 ? (int64_t)rgb[k][a] * 65536
				       : (int64_t)z[k] * 65536;
		attr[a] = plane3(v, val);
	}
	tb_emit_polygon(cb, flags, box[0], box[1], box[2], box[3], e, n,
			&attr[0], &attr[1], &attr[2], &attr[3]);
}

void tu_emit_poly_ext(tb_cmdbuf *cb, int n, const int v[][2], uint32_t flags,
		      uint32_t mode, const int64_t attr[5][3])
{
	tb_linfn e[4] = { { 0, 0, 0 } };
	int box[4];
	poly_edges(n, v, e, box);
	tb_linfn f[5];
	for (int a = 0; a < 5; a++)
		f[a] = plane3(v, attr[a]);
	tb_emit_polygon_ext(cb, flags, mode, box[0], box[1], box[2], box[3],
			    e, n, &f[0], &f[1], &f[2], &f[3], &f[4]);
}

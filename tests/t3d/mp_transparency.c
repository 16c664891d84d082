/*
 * Transparency (§4.7) against the transmission model: two overlapping
 * quads of known transmission in either order, one opaque, and glass
 * over an opaque scene already drawn.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mp_check.h"

/* ---- transparency (§4.7) ---- */

struct layer { double rgb[3], t, rect[4], z; };
struct tscene { struct layer l[2]; bool reversed; };

static void tdraw(t3d_context *c, void *arg)
{
	const struct tscene *s = arg;
	for (int i = 0; i < 2; i++) {
		const struct layer *l = &s->l[s->reversed ? 1 - i : i];
		t3d_color3f(c, l->rgb[0], l->rgb[1], l->rgb[2]);
		t3d_transmission(c, l->t);
		rect(c, l->rect[0], l->rect[1], l->rect[2], l->rect[3], l->z);
	}
	t3d_transmission(c, 0);
}

static bool in_rect(const double r[4], double x, double y)
{
	return x > r[0] + 2 && x < r[2] - 2 && y > r[1] + 2 && y < r[3] - 2;
}

/* front-to-back integration of the model: each layer reflects
 * c (1 - t) of what reaches it and lets t through */
static void model(const struct tscene *s, const double bg[3], double x,
		  double y, double out[3])
{
	double through = 1;
	int order[2] = { 0, 1 };
	if (s->l[1].z > s->l[0].z) { /* eye z: larger is nearer */
		order[0] = 1;
		order[1] = 0;
	}
	for (int k = 0; k < 3; k++)
		out[k] = 0;
	for (int i = 0; i < 2; i++) {
		const struct layer *l = &s->l[order[i]];
		if (!in_rect(l->rect, x, y))
			continue;
		for (int k = 0; k < 3; k++)
			out[k] += through * l->rgb[k] * (1 - l->t);
		through *= l->t;
	}
	for (int k = 0; k < 3; k++)
		out[k] += through * bg[k];
}

/* within 3 pixels of a pane's edge, where sampling is not exact */
static bool near_pane_edge(const struct tscene *s, double ox, double oy)
{
	for (int i = 0; i < 2; i++) {
		const double *r = s->l[i].rect;
		if (fabs(ox - r[0]) < 3 || fabs(ox - r[2]) < 3 ||
		    fabs(oy - r[1]) < 3 || fabs(oy - r[3]) < 3)
			return true;
	}
	return false;
}

/* pixel p at x, y more than 3 from the model's colour want in a channel:
 * counted in *bad, the first three printed */
static void check_model_pixel(uint32_t p, const double want[3], int x,
			      int y, int *bad)
{
	for (int k = 0; k < 3; k++)
		if (abs(chan(p, k) - (int)lround(255 * want[k])) > 3) {
			if ((*bad)++ < 3)
				printf("  pixel %d,%d %06x, want %.1f %.1f "
				       "%.1f\n", x, y, p & 0xffffff,
				       255 * want[0], 255 * want[1],
				       255 * want[2]);
			return;
		}
}

/* the two panes in front of an opaque wall covering the window, and a
 * third pane behind the wall, drawn in a mixed order */
static const double wall_rgb[3] = { 0.7, 0.7, 0.3 };

static void walled_draw(t3d_context *c, void *arg)
{
	t3d_color3f(c, 0.9, 0.9, 0.9);
	t3d_transmission(c, 0.5);
	rect(c, 20, 20, 300, 220, -9); /* behind the wall */
	t3d_transmission(c, 0);
	t3d_color3f(c, wall_rgb[0], wall_rgb[1], wall_rgb[2]);
	rect(c, 0, 0, W, H, -8);
	tdraw(c, arg);
}

/* §4.7's stages "until an opaque surface": the passes are the transparent
 * layers in front of the opaque wall (two) and the wall itself, none for
 * the pane behind it; the picture is the panes over the wall */
static void check_opaque_bound(t3d_context *c, struct tscene *s, uint32_t *px)
{
	s->reversed = false;
	s->l[1].t = 0.25;
	t3d_stats st0, st1;
	t3d_stats_get(c, &st0);
	int layers = t3d_transparency_scene(c, 8, 0, 0, 0, walled_draw, s);
	t3d_stats_get(c, &st1);
	int rc = layers >= 0 ? t3d_read_pixels(c, T3D_READ_COLOR, 0, 0, W, H,
					       px) : layers;
	int bad = 0, n = 0;
	for (int y = 0; y < H && rc == T3D_OK; y += 3)
		for (int x = 0; x < W; x += 3) {
			double ox = x + 0.5, oy = H - y - 0.5, want[3];
			if (near_pane_edge(s, ox, oy))
				continue;
			model(s, wall_rgb, ox, oy, want);
			n++;
			check_model_pixel(px[y * W + x], want, x, y, &bad);
		}
	uint64_t passes = st1.passes - st0.passes;
	result(rc == T3D_OK && bad == 0 && n > 1000 && layers == 3 &&
	       passes == 3, "transparency stops at the opaque surface: two "
	       "panes in front of an opaque wall and one behind it take %d "
	       "stages and %llu passes (want 2 transparent layers + 1 for the "
	       "wall = 3); %d samples within 3 of the panes over the wall "
	       "(%d wrong) (%s)", layers, (unsigned long long)passes, n, bad,
	       t3d_error_message(c));
}

void check_transparency(Display *dpy, t3d_conn *conn)
{
	Window w;
	t3d_context *c = window_context(dpy, conn, &w, 360, 40, "transparency",
					T3D_BUFFER_Z | T3D_BUFFER_BUILDUP |
					T3D_BUFFER_BUILDUP2);
	if (!c)
		return;
	ortho_setup(c);
	const double bg[3] = { 0.2, 0.6, 0.2 };
	struct tscene s = { .l = {
		{ { 0.9, 0.1, 0.1 }, 0.5, { 40, 40, 200, 160 }, -6 },
		{ { 0.1, 0.2, 0.9 }, 0.25, { 120, 80, 280, 200 }, -3 } } };
	for (int variant = 0; variant < 3; variant++) {
		s.reversed = variant == 1;
		if (variant == 2)
			s.l[1].t = 0; /* the front quad opaque */
		t3d_stats st0, st1;
		t3d_stats_get(c, &st0);
		int layers = t3d_transparency_scene(c, 8, bg[0], bg[1], bg[2],
						    tdraw, &s);
		t3d_stats_get(c, &st1);
		int rc = layers >= 0 ? t3d_read_pixels(c, T3D_READ_COLOR, 0, 0,
						       W, H, pix) : layers;
		int bad = 0, n = 0;
		for (int y = 0; y < H && rc == T3D_OK; y += 3)
			for (int x = 0; x < W; x += 3) {
				double ox = x + 0.5, oy = H - y - 0.5, want[3];
				if (near_pane_edge(&s, ox, oy))
					continue;
				model(&s, bg, ox, oy, want);
				n++;
				check_model_pixel(pix[y * W + x], want, x, y, &bad);
			}
		static const char *what[3] = { "back quad drawn first",
					       "front quad drawn first",
					       "the front quad opaque" };
		/* the opaque front quad bounds the stages: the back quad
		 * behind it is no layer, so one stage finds everything */
		int want = variant == 2 ? 1 : 2;
		result(rc == T3D_OK && bad == 0 && n > 1000 && layers == want &&
		       st1.passes - st0.passes == (uint64_t)want,
		       "transparency, %s: %d samples within 3 of the "
		       "transmission model (%d wrong), %d layers, %llu passes "
		       "counted (want %d) (%s)", what[variant], n, bad, layers,
		       (unsigned long long)(st1.passes - st0.passes), want,
		       t3d_error_message(c));
	}
	check_opaque_bound(c, &s, pix);
	/* over an opaque scene already drawn: glass between a far opaque
	 * wall (the "background") and a near opaque bar that hides it */
	const double wall[3] = { 0.7, 0.7, 0.3 };
	s.reversed = false;
	s.l[1].t = 0.25;
	t3d_depth_test(c, true);
	t3d_clear(c, T3D_CLEAR_COLOR | T3D_CLEAR_DEPTH, 0, 0, 0, 1);
	t3d_color3f(c, wall[0], wall[1], wall[2]);
	rect(c, 0, 0, W, H, -8);
	t3d_color3f(c, 1, 1, 1);
	rect(c, 150, 20, 180, 220, -1); /* nearer than both panes */
	int layers = t3d_transparency_over(c, 8, tdraw, &s);
	int rc = layers >= 0 ? t3d_read_pixels(c, T3D_READ_COLOR, 0, 0, W, H,
					       pix) : layers;
	int bad = 0, n = 0, hidden = 0;
	for (int y = 0; y < H && rc == T3D_OK; y += 3)
		for (int x = 0; x < W; x += 3) {
			double ox = x + 0.5, oy = H - y - 0.5, want[3];
			if (fabs(ox - 150) < 3 || fabs(ox - 180) < 3 ||
			    near_pane_edge(&s, ox, oy))
				continue;
			uint32_t p = pix[y * W + x];
			if (ox > 150 && ox < 180 && oy > 20 && oy < 220) {
				hidden++;
				if ((p & 0xffffff) != 0xffffff && bad++ < 3)
					printf("  pixel %d,%d under the near bar: %06x\n",
					       x, y, p & 0xffffff);
				continue;
			}
			model(&s, wall, ox, oy, want);
			n++;
			check_model_pixel(p, want, x, y, &bad);
		}
	result(rc == T3D_OK && bad == 0 && n > 1000 && hidden > 100 &&
	       layers == 2, "transparency over an opaque scene (peeled from "
	       "the back): %d samples within 3 of the model over the opaque "
	       "wall, %d under a nearer opaque bar untouched (%d wrong), %d "
	       "layers (%s)", n, hidden, bad, layers, t3d_error_message(c));
	t3d_depth_test(c, false);
	t3d_context_destroy(c);
	XDestroyWindow(dpy, w);
}

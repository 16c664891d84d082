/*
 * gl_bench: the Table 1 scenes of bench/t3d_scene.c drawn with OpenGL 1.x
 * through GLX (on the stock Xvfb with Mesa's llvmpipe: the rate a user
 * would get instead of Xtitan's board), glFinish-timed like t3d_bench:
 * the same projection, the same window-pixel vertices taken to eye space,
 * the same modes as near as fixed-function GL has them (depth cue as
 * linear fog to black, anti-aliasing as GL_LINE_SMOOTH with blending,
 * one directional light, diffuse only, on smooth-shaded z-buffered
 * polygons; clears of colour and depth). No spheres: GL has no sphere
 * primitive. Each row is timed in immediate mode (glBegin/glEnd, as
 * libtitan3d's API) and with vertex arrays (glDrawArrays).
 *
 *   gl_bench [-display NAME] [--ms N] [--best N] [--rows polyline,...]
 *   prints: gl NAME immediate=RATE arrays=RATE unit=UNIT covered=SHARE
 * (covered: the share of the window one drawing of the scene lights)
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <GL/gl.h>
#include <GL/glx.h>

#include "t3d_scene.h"

/* each rate is the best of this many timed runs (--best), as t3d_bench */
static int best_of = 3;

static double now_s(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static int chunk_items(enum t3d_row row)
{
	static const int n[ROW_COUNT] = {
		[ROW_POLYLINE] = 1000, [ROW_AALINE] = 5000,
		[ROW_TRIANGLE] = 5000, [ROW_QUAD] = 5000, [ROW_CLEAR] = 2,
	};
	return n[row];
}

static void setup(const struct t3d_scene *s)
{
	double n = T3D_SCENE_NEAR, f = T3D_SCENE_FAR, cot;
	cot = 1 / tan(T3D_SCENE_FOVY * M_PI / 360);
	double t = n / cot, r = t * s->w / s->h;

	glViewport(0, 0, s->w, s->h);
	glMatrixMode(GL_PROJECTION);
	glLoadIdentity();
	glFrustum(-r, r, -t, t, n, f);
	glMatrixMode(GL_MODELVIEW);
	glLoadIdentity();
	glEnable(GL_DEPTH_TEST);
	glDepthFunc(GL_LEQUAL);
	glShadeModel(GL_SMOOTH);
	glDisable(GL_LIGHTING);
	glDisable(GL_FOG);
	glDisable(GL_LINE_SMOOTH);
	glDisable(GL_BLEND);
	glLineWidth(1);
	if (s->row == ROW_POLYLINE || s->row == ROW_AALINE) {
		static const GLfloat black[4] = { 0, 0, 0, 1 };
		glEnable(GL_FOG);
		glFogi(GL_FOG_MODE, GL_LINEAR);
		glFogf(GL_FOG_START, 5);
		glFogf(GL_FOG_END, 10 / 0.9);
		glFogfv(GL_FOG_COLOR, black);
		if (s->row == ROW_AALINE) {
			glEnable(GL_LINE_SMOOTH);
			glEnable(GL_BLEND);
			glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
		}
	} else if (s->row == ROW_TRIANGLE || s->row == ROW_QUAD) {
		static const GLfloat dir[4] = { 0, 0, T3D_SCENE_LIGHT_Z, 0 };
		static const GLfloat white[4] = { 1, 1, 1, 1 };
		static const GLfloat zero[4] = { 0, 0, 0, 1 };
		static const GLfloat amb[4] = { 0.15f, 0.15f, 0.15f, 1 };
		glEnable(GL_LIGHTING);
		glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
		glLightfv(GL_LIGHT0, GL_POSITION, dir);
		glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
		glLightfv(GL_LIGHT0, GL_SPECULAR, zero);
		glEnable(GL_LIGHT0);
		glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, zero);
		glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
		glEnable(GL_COLOR_MATERIAL);
	}
}

/* the scene as arrays: eye positions, colours, normals */
struct arrays {
	GLfloat *pos, *rgb, *nrm;
	size_t n;
};

static bool make_arrays(const struct t3d_scene *s, struct arrays *a)
{
	a->n = (size_t)s->items * (size_t)s->per_item;
	if (!a->n)
		return true;
	a->pos = malloc(a->n * 3 * sizeof(GLfloat));
	a->rgb = malloc(a->n * 3 * sizeof(GLfloat));
	a->nrm = malloc(a->n * 3 * sizeof(GLfloat));
	if (!a->pos || !a->rgb || !a->nrm)
		return false;
	for (size_t i = 0; i < a->n; i++) {
		double e[3];
		t3d_scene_eye(s, &s->v[i], e);
		for (int k = 0; k < 3; k++) {
			a->pos[3 * i + k] = (GLfloat)e[k];
			a->rgb[3 * i + k] = (GLfloat)s->v[i].rgb[k];
			a->nrm[3 * i + k] = (GLfloat)s->v[i].n[k];
		}
	}
	return true;
}

static void free_arrays(struct arrays *a)
{
	free(a->pos);
	free(a->rgb);
	free(a->nrm);
}

static GLenum mode_of(enum t3d_row row)
{
	return row == ROW_POLYLINE ? GL_LINE_STRIP : row == ROW_AALINE ? GL_LINES
	     : row == ROW_TRIANGLE ? GL_TRIANGLES : GL_QUADS;
}

static void draw_immediate(const struct t3d_scene *s)
{
	if (s->row == ROW_CLEAR) {
		/* a glFinish after each clear: llvmpipe bins a clear as a
		 * per-tile command and keeps only the last of several clears
		 * before a flush, so unflushed clears would be counted as
		 * pixels it never wrote */
		for (int i = 0; i < s->items; i++) {
			glClearColor(0.1f * (i % 4), 0.2f, 0.3f, 1);
			glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
			glFinish();
		}
		return;
	}
	bool lit = s->row == ROW_TRIANGLE || s->row == ROW_QUAD;
	bool strips = s->row == ROW_POLYLINE;
	for (int i = 0; i < (strips ? s->items : 1); i++) {
		glBegin(mode_of(s->row));
		size_t from = strips ? (size_t)i * (size_t)s->per_item : 0;
		size_t to = strips ? from + (size_t)s->per_item
			    : (size_t)s->items * (size_t)s->per_item;
		for (size_t k = from; k < to; k++) {
			double e[3];
			t3d_scene_eye(s, &s->v[k], e);
			glColor3d(s->v[k].rgb[0], s->v[k].rgb[1], s->v[k].rgb[2]);
			if (lit)
				glNormal3d(s->v[k].n[0], s->v[k].n[1], s->v[k].n[2]);
			glVertex3d(e[0], e[1], e[2]);
		}
		glEnd();
	}
}

static void draw_arrays(const struct t3d_scene *s, const struct arrays *a)
{
	if (s->row == ROW_CLEAR) {
		draw_immediate(s);
		return;
	}
	bool lit = s->row == ROW_TRIANGLE || s->row == ROW_QUAD;
	glEnableClientState(GL_VERTEX_ARRAY);
	glEnableClientState(GL_COLOR_ARRAY);
	if (lit)
		glEnableClientState(GL_NORMAL_ARRAY);
	glVertexPointer(3, GL_FLOAT, 0, a->pos);
	glColorPointer(3, GL_FLOAT, 0, a->rgb);
	glNormalPointer(GL_FLOAT, 0, a->nrm);
	if (s->row == ROW_POLYLINE)
		for (int i = 0; i < s->items; i++)
			glDrawArrays(GL_LINE_STRIP, i * s->per_item, s->per_item);
	else
		glDrawArrays(mode_of(s->row), 0, (GLsizei)a->n);
	glDisableClientState(GL_VERTEX_ARRAY);
	glDisableClientState(GL_COLOR_ARRAY);
	glDisableClientState(GL_NORMAL_ARRAY);
}

/* the share of the window one drawing covers (after a clear to black):
 * evidence that Mesa drew the scene, for comparison with t3d_bench's
 * pixels_each */
static double coverage(const struct t3d_scene *s)
{
	size_t n = (size_t)s->w * (size_t)s->h, lit = 0;
	uint32_t *px = malloc(n * 4);
	if (!px)
		return -1;
	glClearColor(0, 0, 0, 0);
	glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
	draw_immediate(s);
	glFinish();
	glReadBuffer(GL_FRONT);
	glReadPixels(0, 0, s->w, s->h, GL_RGBA, GL_UNSIGNED_BYTE, px);
	for (size_t i = 0; i < n; i++)
		lit += (px[i] & 0x00ffffffu) != 0; /* little-endian RGBA bytes */
	free(px);
	return (double)lit / (double)n;
}

/* rate of one way of drawing, calibrated to about ms milliseconds */
static double timed(const struct t3d_scene *s, const struct arrays *a,
		    bool arrays, double ms)
{
	double t0 = now_s();
	if (arrays)
		draw_arrays(s, a);
	else
		draw_immediate(s);
	glFinish();
	double once = now_s() - t0;
	long reps = once > 0 ? (long)(ms / 1e3 / once) : 1;
	reps = reps < 1 ? 1 : reps;
	double best = 1e30;
	for (int k = 0; k < best_of; k++) {
		t0 = now_s();
		for (long i = 0; i < reps; i++) {
			if (arrays)
				draw_arrays(s, a);
			else
				draw_immediate(s);
		}
		glFinish();
		double t = now_s() - t0;
		best = t < best ? t : best;
	}
	return s->count * reps / best;
}

static void usage(void)
{
	fprintf(stderr, "usage: gl_bench [-display NAME] [--ms N] "
		"[--best N] [--rows NAME,...]\n");
	exit(2);
}

int main(int argc, char **argv)
{
	const char *display = NULL, *rows = NULL;
	double ms = 300;

	for (int i = 1; i < argc; i++) {
		if (!strcmp(argv[i], "-display") && i + 1 < argc)
			display = argv[++i];
		else if (!strcmp(argv[i], "--ms") && i + 1 < argc)
			ms = atof(argv[++i]);
		else if (!strcmp(argv[i], "--rows") && i + 1 < argc)
			rows = argv[++i];
		else if (!strcmp(argv[i], "--best") && i + 1 < argc)
			best_of = atoi(argv[++i]);
		else
			usage();
	}
	if (!(ms > 0) || best_of < 1)
		usage();
	Display *dpy = XOpenDisplay(display);
	if (!dpy) {
		fprintf(stderr, "gl_bench: cannot open display %s\n",
			XDisplayName(display));
		return 2;
	}
	int scr = DefaultScreen(dpy);
	int attr[] = { GLX_RGBA, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8,
		       GLX_BLUE_SIZE, 8, GLX_DEPTH_SIZE, 24, None };
	XVisualInfo *vi = glXChooseVisual(dpy, scr, attr);
	if (!vi) {
		attr[8] = 16;
		vi = glXChooseVisual(dpy, scr, attr);
	}
	if (!vi) {
		fprintf(stderr, "gl_bench: no GLX RGBA visual with depth\n");
		return 2;
	}
	int w = DisplayWidth(dpy, scr), h = DisplayHeight(dpy, scr);
	XSetWindowAttributes at;
	at.colormap = XCreateColormap(dpy, RootWindow(dpy, scr), vi->visual,
				      AllocNone);
	at.override_redirect = True;
	at.event_mask = ExposureMask;
	Window win = XCreateWindow(dpy, RootWindow(dpy, scr), 0, 0,
				   (unsigned)w, (unsigned)h, 0, vi->depth,
				   InputOutput, vi->visual,
				   CWColormap | CWOverrideRedirect | CWEventMask,
				   &at);
	XMapRaised(dpy, win);
	XEvent ev;
	do
		XNextEvent(dpy, &ev);
	while (ev.type != Expose);
	GLXContext glc = glXCreateContext(dpy, vi, NULL, True);
	if (!glc || !glXMakeCurrent(dpy, win, glc)) {
		fprintf(stderr, "gl_bench: no GLX context\n");
		return 2;
	}
	/* single-buffered drawing straight to the window, as t3d_bench */
	glDrawBuffer(GL_FRONT);
	const char *renderer = (const char *)glGetString(GL_RENDERER);
	printf("# window %dx%d, best of %d runs of %.0f ms, GL_RENDERER %s\n",
	       w, h, best_of, ms, renderer ? renderer : "?");
	for (int row = 0; row < ROW_COUNT; row++) {
		if (row == ROW_SPHERE)
			continue;
		if (rows) {
			const char *name = t3d_rows[row].name, *p = rows;
			size_t len = strlen(name);
			bool found = false;
			while ((p = strstr(p, name))) {
				if ((p == rows || p[-1] == ',') &&
				    (p[len] == ',' || !p[len]))
					found = true;
				p += len;
			}
			if (!found)
				continue;
		}
		struct t3d_scene s;
		struct arrays a = { 0 };
		if (!t3d_scene_make(&s, (enum t3d_row)row,
				    chunk_items((enum t3d_row)row), w, h) ||
		    !make_arrays(&s, &a)) {
			fprintf(stderr, "gl_bench: out of memory\n");
			return 2;
		}
		setup(&s);
		double cov = row == ROW_CLEAR ? 1 : coverage(&s);
		double im = timed(&s, &a, false, ms);
		double ar = timed(&s, &a, true, ms);
		printf("gl %s immediate=%.4g arrays=%.4g unit=%s covered=%.3f\n",
		       t3d_rows[row].name, im, ar, t3d_rows[row].unit, cov);
		fflush(stdout);
		free_arrays(&a);
		t3d_scene_free(&s);
	}
	glXMakeCurrent(dpy, None, NULL);
	glXDestroyContext(dpy, glc);
	XCloseDisplay(dpy);
	return 0;
}

/*
 * target: one X server under test: the connection, its core fonts, and the
 * log of what each op produced besides pixels (Expose, GraphicsExpose and
 * NoExpose events, X errors, GetImage data), folded into a digest so the two
 * servers can be compared op by op.
 * No paper section: this is test plumbing. The digest is FNV-1a over event
 * fields with drawable ids replaced by their table index (ids differ
 * between servers; indices do not).
 */
#include <stdlib.h>
#include <string.h>

#include "xdiff.h"

/* Core fonts drawn by the text ops: misc bitmap fonts, 75/100 dpi bitmap
 * fonts (one named with wildcards, so the server's font path order decides),
 * the cursor font and two 16-bit fonts. */
const char *const xd_font_names[XD_NFONT] = {
	"fixed",
	"6x13",
	"9x15",
	"-adobe-helvetica-medium-r-normal--12-120-75-75-p-67-iso8859-1",
	"-adobe-times-bold-r-normal--*-140-*-*-*-*-iso8859-1",
	"cursor",
	"-misc-fixed-medium-r-semicondensed--13-120-75-75-c-60-iso10646-1",
	"-jis-fixed-medium-r-normal--16-150-75-75-c-160-jisx0208.1983-0",
};

static xd_target *registered[2];

static xd_target *target_of(Display *dpy)
{
	for (int i = 0; i < 2; i++)
		if (registered[i] && registered[i]->dpy == dpy)
			return registered[i];
	return NULL;
}

/* Errors are part of the observable behaviour: both servers must raise the
 * same ones for the same op. */
static int on_error(Display *dpy, XErrorEvent *e)
{
	xd_target *t = target_of(dpy);
	if (!t)
		return 0;
	t->log.errors++;
	xd_log_fold(t, 0xe000u | e->error_code);
	xd_log_fold(t, ((uint64_t)e->request_code << 8) | e->minor_code);
	return 0;
}

bool xd_target_open(xd_target *t, const char *name, const char *display_name)
{
	memset(t, 0, sizeof *t);
	t->name = name;
	t->display_name = display_name;
	t->dpy = XOpenDisplay(display_name);
	if (!t->dpy) {
		fprintf(stderr, "xdiff: cannot open display %s (target %s)\n", display_name, name);
		return false;
	}
	t->screen = DefaultScreen(t->dpy);
	t->root = RootWindow(t->dpy, t->screen);
	t->visual = DefaultVisual(t->dpy, t->screen);
	t->depth = xd_depth;
	t->pixmask = (1UL << xd_depth) - 1;
	t->top = t->root;
	if (xd_depth == 8) {
		XVisualInfo vi;
		if (!XMatchVisualInfo(t->dpy, t->screen, 8, PseudoColor, &vi)) {
			fprintf(stderr, "xdiff: display %s has no 8-bit PseudoColor visual for -depth 8 "
				"(the stock Xvfb needs -screen 0 1280x1024x8)\n", display_name);
			return false;
		}
		t->visual = vi.visual;
	} else if (DefaultDepth(t->dpy, t->screen) != 24 || t->visual->class != TrueColor) {
		fprintf(stderr, "xdiff: display %s: default visual is depth %d class %d, need 24-bit TrueColor\n",
			display_name, DefaultDepth(t->dpy, t->screen), t->visual->class);
		return false;
	}
	if (DisplayWidth(t->dpy, t->screen) < XD_AREA_W || DisplayHeight(t->dpy, t->screen) < XD_AREA_H) {
		fprintf(stderr, "xdiff: display %s is smaller than the %dx%d test area\n", display_name,
			XD_AREA_W, XD_AREA_H);
		return false;
	}
	for (int i = 0; i < 2; i++)
		if (!registered[i]) {
			registered[i] = t;
			break;
		}
	XSetErrorHandler(on_error);
	/* No screen saver may draw over the area during a long run. */
	XSetScreenSaver(t->dpy, 0, 0, DontPreferBlanking, DontAllowExposures);
	for (int f = 0; f < XD_NFONT; f++) {
		t->fontinfo[f] = XLoadQueryFont(t->dpy, xd_font_names[f]);
		if (!t->fontinfo[f]) {
			fprintf(stderr, "xdiff: display %s: font \"%s\" not found\n", display_name, xd_font_names[f]);
			return false;
		}
		t->font[f] = t->fontinfo[f]->fid;
	}
	XSync(t->dpy, False);
	return true;
}

void xd_target_close(xd_target *t)
{
	if (!t->dpy)
		return;
	for (int f = 0; f < XD_NFONT; f++)
		if (t->fontinfo[f])
			XFreeFont(t->dpy, t->fontinfo[f]);
	XCloseDisplay(t->dpy);
	for (int i = 0; i < 2; i++)
		if (registered[i] == t)
			registered[i] = NULL;
	t->dpy = NULL;
}

void xd_log_reset(xd_target *t)
{
	memset(&t->log, 0, sizeof t->log);
	t->log.digest = 0xcbf29ce484222325ULL;
}

void xd_log_fold(xd_target *t, uint64_t v)
{
	for (int i = 0; i < 8; i++) {
		t->log.digest ^= (v >> (8 * i)) & 0xff;
		t->log.digest *= 0x100000001b3ULL;
	}
}

static int draw_index(const xd_target *t, Drawable d)
{
	for (int i = 0; i < XD_NDRAW; i++)
		if (t->draw[i] == d)
			return i;
	return -1;
}

const char *xd_draw_name(int d)
{
	static const char *const names[XD_NDRAW] = { "win0", "win1", "win2", "win3", "win4", "win5",
						     "pix24", "bitmap" };
	return d >= 0 && d < XD_NDRAW ? names[d] : "?";
}

static void fold_rect(xd_target *t, int x, int y, int w, int h)
{
	xd_log_fold(t, ((uint64_t)(uint16_t)x << 48) | ((uint64_t)(uint16_t)y << 32) |
			       ((uint64_t)(uint16_t)w << 16) | (uint16_t)h);
}

/* Waits until the server has done everything sent, then folds every event
 * it produced into the op's log. */
void xd_sync_and_drain(xd_target *t)
{
	XSync(t->dpy, False);
	while (XPending(t->dpy)) {
		XEvent ev;
		XNextEvent(t->dpy, &ev);
		switch (ev.type) {
		case Expose:
			t->log.expose++;
			xd_log_fold(t, 0x100 + draw_index(t, ev.xexpose.window));
			fold_rect(t, ev.xexpose.x, ev.xexpose.y, ev.xexpose.width, ev.xexpose.height);
			xd_log_fold(t, ev.xexpose.count);
			break;
		case GraphicsExpose:
			t->log.gexpose++;
			xd_log_fold(t, 0x200 + draw_index(t, ev.xgraphicsexpose.drawable));
			fold_rect(t, ev.xgraphicsexpose.x, ev.xgraphicsexpose.y, ev.xgraphicsexpose.width,
				  ev.xgraphicsexpose.height);
			xd_log_fold(t, ((uint64_t)ev.xgraphicsexpose.major_code << 32) | ev.xgraphicsexpose.count);
			break;
		case NoExpose:
			t->log.noexpose++;
			xd_log_fold(t, 0x300 + draw_index(t, ev.xnoexpose.drawable));
			xd_log_fold(t, ev.xnoexpose.major_code);
			break;
		default:
			break;
		}
	}
}

/*
 * Xtitan's command line: Xvfb's conventions (-screen, -pixdepths, -fbdir,
 * -shmem, -linebias, -blackpixel, -whitepixel, +/-render) plus the board's
 * own options (-vram, -refresh, -titanpath, -stereo, -stereo-view). The dix handles the rest (-ac,
 * -nolisten, -fp, ...). Screens the board cannot show are refused here,
 * before anything starts: the display is one 1280x1024 quadrant of 36-bit
 * words (§3.2) scanned as 24-bit colour through the RAMDACs (§3).
 */
#ifdef HAVE_DIX_CONFIG_H
#include <dix-config.h>
#endif

#include <ctype.h>
#include <stdarg.h>
#include <stdio.h>
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "os.h"
#include "opaque.h"

#include "titan.h"

titan_args titan_opts = {
	.vram = TB_VRAM_256K,
	.refresh_hz = 60.0,
	.path = TB_PATH_FAST,
	.monitor = TITAN_MONITOR_NONE,
	.render = true,
	.stereo_view = TITAN_VIEW_BOTH,
};

/* Xvfb's default screen; options given before any -screen change it, and
 * later -screen options start from it. */
static titan_screen_args template_screen = {
	.width = TITAN_DEFAULT_WIDTH,
	.height = TITAN_DEFAULT_HEIGHT,
	.depth = TITAN_DEPTH,
	.black_pixel = 0,
	.white_pixel = 1, /* as Xvfb; the TrueColor default map overrides it */
	.line_bias = 0,
};

static titan_screen_args *last_screen;

/* Stops the server before anything starts, naming the option and why. */
static void _X_NORETURN _X_ATTRIBUTE_PRINTF(1, 2)
bad_argument(const char *fmt, ...)
{
	char msg[512];
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(msg, sizeof(msg), fmt, ap);
	va_end(ap);
	FatalError("Xtitan: %s (Xtitan -help lists the options)\n", msg);
}

static long
parse_long(const char *opt, const char *s, long lo, long hi)
{
	char *end;
	long v;

	errno = 0;
	v = strtol(s, &end, 0);
	if (errno || end == s || *end || v < lo || v > hi)
		bad_argument("%s '%s': expected an integer in %ld..%ld", opt, s,
			     lo, hi);
	return v;
}

/* "-screen n WxHxD": refuses what the board cannot display, saying why. */
static void
parse_screen(const char *num, const char *geometry)
{
	int n = (int)parse_long("-screen", num, 0, 254);
	titan_screen_args *sa;
	int w, h, d;
	char tail;

	if (n >= TITAN_MAX_SCREENS)
		bad_argument("-screen %d: a Stardent 3000 holds at most %d "
			     "rendering boards, one per screen", n,
			     TITAN_MAX_SCREENS);
	if (sscanf(geometry, "%dx%dx%d%c", &w, &h, &d, &tail) != 3)
		bad_argument("-screen %s %s: expected WIDTHxHEIGHTxDEPTH",
			     num, geometry);
	if (w < 1 || h < 1 || w > TB_QUAD_W || h > TB_QUAD_H)
		bad_argument("-screen %d %s: %dx%d does not fit the board's "
			     "display, one quadrant of %dx%d pixels (§3.2)",
			     n, geometry, w, h, TB_QUAD_W, TB_QUAD_H);
	if (d != TITAN_DEPTH)
		bad_argument("-screen %d %s: depth %d: the board shows depth "
			     "24 only (8-bit red, green and blue through its "
			     "three RAMDACs; TrueColor and DirectColor "
			     "visuals)", n, geometry, d);
	while (titan_opts.num_screens <= n)
		titan_opts.screen[titan_opts.num_screens++] = template_screen;
	sa = &titan_opts.screen[n];
	sa->width = w;
	sa->height = h;
	sa->depth = d;
	last_screen = sa;
}

static titan_screen_args *
current_screen(void)
{
	return last_screen ? last_screen : &template_screen;
}

void
titan_args_finish(void)
{
	/* the right eye is a display quadrant of its own (§3.2) */
	if (titan_opts.stereo && titan_opts.vram != TB_VRAM_1M)
		bad_argument("-stereo needs -vram 1m: the right eye's display "
			     "buffer is one of the four display quadrants of "
			     "a 1M VRAM board");
	if (titan_opts.num_screens == 0) {
		titan_opts.screen[0] = template_screen;
		titan_opts.num_screens = 1;
	}
}

void
ddxUseMsg(void)
{
	ErrorF("-screen scrn WxHxD     set screen's width, height, depth "
	       "(at most %dx%d, depth 24; default %dx%dx24)\n",
	       TB_QUAD_W, TB_QUAD_H, TITAN_DEFAULT_WIDTH,
	       TITAN_DEFAULT_HEIGHT);
	ErrorF("-pixdepths list-of-int support given pixmap depths\n");
	ErrorF("+/-render              turn on/off RENDER extension support "
	       "(default on)\n");
	ErrorF("-linebias n            adjust thin line pixelization\n");
	ErrorF("-blackpixel n          pixel value for black\n");
	ErrorF("-whitepixel n          pixel value for white\n");
	ErrorF("-fbdir directory       write the monitor image as an XWD file "
	       "directory/Xvfb_screenN\n");
	ErrorF("-shmem                 put the monitor image in shared memory "
	       "(XWD layout)\n");
	ErrorF("-vram 256k|1m          board memory: 256k (1 display "
	       "quadrant, 180 bits/pixel) or 1m (4, 288 bits/pixel); "
	       "default 256k\n");
	ErrorF("-refresh HZ            video refresh rate, 1-1000 "
	       "(default 60)\n");
	ErrorF("-titanpath fast|reference  board emulation path (default "
	       "fast, or $TITAN_PATH)\n");
	ErrorF("-stereo                the stereo video mode (needs -vram 1m): "
	       "right-eye buffers per window (TITAN-STEREO)\n");
	ErrorF("-stereo-view left|right|both  what the monitor image shows "
	       "in the stereo mode (default both, side by side)\n");
}

int
ddxProcessArgument(int argc, char *argv[], int i)
{
	const char *a = argv[i];

#define NEED(n) do { if (i + (n) >= argc) \
		bad_argument("%s needs %s", a, (n) == 1 ? "an argument" \
			     : "two arguments"); } while (0)

	if (strcmp(a, "-screen") == 0) {
		NEED(2);
		parse_screen(argv[i + 1], argv[i + 2]);
		return 3;
	}
	if (strcmp(a, "-pixdepths") == 0) {
		int n = 1;

		NEED(1);
		while (i + n < argc && isdigit((unsigned char)argv[i + n][0])) {
			long d = parse_long(a, argv[i + n], 1, 32);

			titan_opts.pixmap_depths[d] = true;
			n++;
		}
		return n;
	}
	if (strcmp(a, "+render") == 0) {
		titan_opts.render = true;
		return 1;
	}
	if (strcmp(a, "-render") == 0) {
		titan_opts.render = false;
#ifdef COMPOSITE
		noCompositeExtension = TRUE; /* Composite needs RENDER */
#endif
		return 1;
	}
	if (strcmp(a, "-blackpixel") == 0) {
		NEED(1);
		current_screen()->black_pixel =
			(Pixel)parse_long(a, argv[i + 1], 0, 0xffffff);
		return 2;
	}
	if (strcmp(a, "-whitepixel") == 0) {
		NEED(1);
		current_screen()->white_pixel =
			(Pixel)parse_long(a, argv[i + 1], 0, 0xffffff);
		return 2;
	}
	if (strcmp(a, "-linebias") == 0) {
		NEED(1);
		current_screen()->line_bias =
			(unsigned)parse_long(a, argv[i + 1], 0, 0xff);
		return 2;
	}
	if (strcmp(a, "-fbdir") == 0) {
		NEED(1);
		titan_opts.fbdir = argv[i + 1];
		titan_opts.monitor = TITAN_MONITOR_FILE;
		return 2;
	}
	if (strcmp(a, "-shmem") == 0) {
		titan_opts.monitor = TITAN_MONITOR_SHM;
		return 1;
	}
	if (strcmp(a, "-vram") == 0) {
		NEED(1);
		if (strcasecmp(argv[i + 1], "256k") == 0)
			titan_opts.vram = TB_VRAM_256K;
		else if (strcasecmp(argv[i + 1], "1m") == 0)
			titan_opts.vram = TB_VRAM_1M;
		else
			bad_argument("-vram '%s': expected 256k or 1m",
				     argv[i + 1]);
		return 2;
	}
	if (strcmp(a, "-refresh") == 0) {
		char *end;
		double hz;

		NEED(1);
		errno = 0;
		hz = strtod(argv[i + 1], &end);
		if (errno || end == argv[i + 1] || *end || !(hz >= 1.0) ||
		    hz > 1000.0)
			bad_argument("-refresh '%s': expected a rate in Hz "
				     "from 1 to 1000", argv[i + 1]);
		titan_opts.refresh_hz = hz;
		return 2;
	}
	if (strcmp(a, "-stereo") == 0) {
		titan_opts.stereo = true;
		return 1;
	}
	if (strcmp(a, "-stereo-view") == 0) {
		NEED(1);
		if (strcmp(argv[i + 1], "left") == 0)
			titan_opts.stereo_view = TITAN_VIEW_LEFT;
		else if (strcmp(argv[i + 1], "right") == 0)
			titan_opts.stereo_view = TITAN_VIEW_RIGHT;
		else if (strcmp(argv[i + 1], "both") == 0)
			titan_opts.stereo_view = TITAN_VIEW_BOTH;
		else
			bad_argument("-stereo-view '%s': expected left, right "
				     "or both", argv[i + 1]);
		return 2;
	}
	if (strcmp(a, "-titanpath") == 0) {
		NEED(1);
		if (strcmp(argv[i + 1], "fast") == 0)
			titan_opts.path = TB_PATH_FAST;
		else if (strcmp(argv[i + 1], "reference") == 0)
			titan_opts.path = TB_PATH_REFERENCE;
		else
			bad_argument("-titanpath '%s': expected fast or "
				     "reference", argv[i + 1]);
		titan_opts.path_given = true;
		return 2;
	}
#undef NEED
	return 0;
}

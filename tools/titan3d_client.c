/*
 * TITAN-3D requests from a client (see titan3d_client.h): the wire side of
 * include/titan3dproto.h, with every reply checked against what the
 * request asked for before its data is used.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <X11/Xlibint.h>

#include "titan3d_client.h"

bool
titan3d_open(Display *dpy, int *major, int *version_major,
	     int *version_minor)
{
	int first_event, first_error;
	xTitan3DQueryVersionReq *req;
	xTitan3DQueryVersionReply rep;
	bool ok;

	if (!XQueryExtension(dpy, TITAN3D_NAME, major, &first_event,
			     &first_error)) {
		fprintf(stderr, "display %s has no %s extension (is it "
			"Xtitan?)\n", DisplayString(dpy), TITAN3D_NAME);
		return false;
	}
	LockDisplay(dpy);
	GetReq(Titan3DQueryVersion, req);
	req->reqType = *major;
	req->titanReqType = X_Titan3DQueryVersion;
	req->majorVersion = TITAN3D_MAJOR_VERSION;
	req->minorVersion = TITAN3D_MINOR_VERSION;
	ok = _XReply(dpy, (xReply *)&rep, 0, xTrue);
	UnlockDisplay(dpy);
	SyncHandle();
	if (!ok) {
		fprintf(stderr, "%s QueryVersion failed\n", TITAN3D_NAME);
		return false;
	}
	*version_major = rep.majorVersion;
	*version_minor = rep.minorVersion;
	return true;
}

static uint64_t
get64(const CARD32 *w)
{
	return ((uint64_t)w[0] << 32) | w[1];
}

bool
titan3d_get_stats(Display *dpy, int major, int screen, titan3d_stats *s)
{
	xTitan3DGetStatisticsReq *req;
	xTitan3DGetStatisticsReply rep;
	CARD32 *words = NULL;
	size_t n = 0;
	bool ok;

	memset(s, 0, sizeof(*s));
	LockDisplay(dpy);
	GetReq(Titan3DGetStatistics, req);
	req->reqType = major;
	req->titanReqType = X_Titan3DGetStatistics;
	req->screen = screen;
	ok = _XReply(dpy, (xReply *)&rep, 0, xFalse);
	if (ok) {
		n = (size_t)rep.numScalars + rep.numOpcodes + rep.numPces +
		    2u * rep.numIpes + rep.numIops;
		if (rep.length != 2 * n || rep.numScalars < TITAN3D_STAT_COUNT) {
			_XEatDataWords(dpy, rep.length);
			ok = false;
		} else {
			words = malloc(rep.length * 4u);
			s->all = malloc(n * sizeof(uint64_t));
			if (!words || !s->all) {
				_XEatDataWords(dpy, rep.length);
				ok = false;
			} else {
				_XRead(dpy, (char *)words, (long)rep.length * 4);
			}
		}
	}
	UnlockDisplay(dpy);
	SyncHandle();
	if (!ok) {
		fprintf(stderr, "%s GetStatistics failed or gave a malformed "
			"reply\n", TITAN3D_NAME);
		free(words);
		free(s->all);
		s->all = NULL;
		return false;
	}
	for (size_t i = 0; i < n; i++)
		s->all[i] = get64(words + 2 * i);
	free(words);
	s->num_scalars = rep.numScalars;
	s->num_opcodes = rep.numOpcodes;
	s->num_pces = rep.numPces;
	s->num_ipes = rep.numIpes;
	s->num_iops = rep.numIops;
	s->ipe_cols = rep.ipeCols;
	s->ipe_rows = rep.ipeRows;
	s->scalar = s->all;
	s->instructions = s->scalar + s->num_scalars;
	s->pce_runs = s->instructions + s->num_opcodes;
	s->ipe_pixels = s->pce_runs + s->num_pces;
	s->ipe_cycles = s->ipe_pixels + s->num_ipes;
	s->iop_cycles = s->ipe_cycles + s->num_ipes;
	return true;
}

void
titan3d_stats_free(titan3d_stats *s)
{
	free(s->all);
	memset(s, 0, sizeof(*s));
}

/* The reply's data is in our byte order (the server swaps it for clients
 * of the other order), and 4-byte aligned only: read by memcpy. */
static uint16_t
get16(const uint8_t *p)
{
	uint16_t v;

	memcpy(&v, p, 2);
	return v;
}

static uint64_t
get64p(const uint8_t *p)
{
	CARD32 w[2];

	memcpy(w, p, 8);
	return ((uint64_t)w[0] << 32) | w[1];
}

static void
copy_text(char *dst, size_t size, const uint8_t *src, size_t n)
{
	if (n >= size)
		n = size - 1;
	memcpy(dst, src, n);
	dst[n] = '\0';
}

/* Parses the reply's data (len bytes) into s; false when a count or a
 * length runs past it. */
static bool
parse_reqstats(const uint8_t *d, size_t len, int paths, titan3d_reqstats *s)
{
	size_t at = 0;

	for (int k = 0; k < s->num_rows; k++) {
		titan3d_reqrow *r = &s->rows[k];
		size_t n, need;

		if (len - at < sz_xTitan3DRequestCount)
			return false;
		r->major = d[at];
		r->minor = get16(d + at + 2);
		n = get16(d + at + 4);
		need = sz_xTitan3DRequestCount + 8u * paths + ((n + 3) & ~3u);
		if (len - at < need)
			return false;
		for (int c = 0; c < TITAN3D_PATH_COUNT; c++)
			r->count[c] = get64p(d + at + sz_xTitan3DRequestCount +
					     8 * c);
		copy_text(r->name, sizeof(r->name), d + at +
			  sz_xTitan3DRequestCount + 8u * paths, n);
		at += need;
	}
	for (int k = 0; k < s->num_reasons; k++) {
		titan3d_reason *r = &s->reasons[k];
		size_t n, need;

		if (len - at < sz_xTitan3DFallbackReason)
			return false;
		r->major = d[at];
		r->minor = get16(d + at + 2);
		n = get16(d + at + 4);
		need = sz_xTitan3DFallbackReason + ((n + 3) & ~3u);
		if (len - at < need)
			return false;
		r->count = get64p(d + at + 8);
		copy_text(r->text, sizeof(r->text), d + at +
			  sz_xTitan3DFallbackReason, n);
		at += need;
	}
	return at == len;
}

bool
titan3d_get_request_stats(Display *dpy, int major, int screen,
			  titan3d_reqstats *s)
{
	xTitan3DGetRequestStatisticsReq *req;
	xTitan3DGetRequestStatisticsReply rep;
	uint8_t *data = NULL;
	bool ok;

	memset(s, 0, sizeof(*s));
	LockDisplay(dpy);
	GetReq(Titan3DGetRequestStatistics, req);
	req->reqType = major;
	req->titanReqType = X_Titan3DGetRequestStatistics;
	req->screen = screen;
	ok = _XReply(dpy, (xReply *)&rep, 0, xFalse);
	if (ok) {
		data = malloc(rep.length * 4u + 1);
		s->rows = calloc(rep.numRequests + 1u, sizeof(*s->rows));
		s->reasons = calloc(rep.numReasons + 1u, sizeof(*s->reasons));
		if (!data || !s->rows || !s->reasons ||
		    rep.numPaths < TITAN3D_PATH_COUNT) {
			_XEatDataWords(dpy, rep.length);
			ok = false;
		} else {
			_XRead(dpy, (char *)data, (long)rep.length * 4);
		}
	}
	UnlockDisplay(dpy);
	SyncHandle();
	if (ok) {
		s->num_rows = rep.numRequests;
		s->num_reasons = rep.numReasons;
		ok = parse_reqstats(data, rep.length * 4u, rep.numPaths, s);
	}
	free(data);
	if (!ok) {
		fprintf(stderr, "%s GetRequestStatistics failed or gave a "
			"malformed reply\n", TITAN3D_NAME);
		titan3d_reqstats_free(s);
	}
	return ok;
}

void
titan3d_reqstats_free(titan3d_reqstats *s)
{
	free(s->rows);
	free(s->reasons);
	memset(s, 0, sizeof(*s));
}

bool
titan3d_reset_stats(Display *dpy, int major, int screen)
{
	xTitan3DResetStatisticsReq *req;

	LockDisplay(dpy);
	GetReq(Titan3DResetStatistics, req);
	req->reqType = major;
	req->titanReqType = X_Titan3DResetStatistics;
	req->screen = screen;
	UnlockDisplay(dpy);
	SyncHandle();
	XSync(dpy, False);
	return true;
}

bool
titan3d_get_monitor_rows(Display *dpy, int major, int screen, int first_row,
			 int num_rows, uint32_t *out, size_t out_words,
			 int *width, int *height)
{
	xTitan3DGetMonitorImageReq *req;
	xTitan3DGetMonitorImageReply rep;
	bool ok;

	LockDisplay(dpy);
	GetReq(Titan3DGetMonitorImage, req);
	req->reqType = major;
	req->titanReqType = X_Titan3DGetMonitorImage;
	req->screen = screen;
	req->firstRow = first_row;
	req->numRows = num_rows;
	ok = _XReply(dpy, (xReply *)&rep, 0, xFalse);
	if (ok) {
		size_t n = (size_t)rep.numRows * rep.width;

		if (rep.numRows != num_rows || rep.firstRow != first_row ||
		    rep.length != n || n > out_words) {
			_XEatDataWords(dpy, rep.length);
			ok = false;
		} else {
			_XRead(dpy, (char *)out, (long)(n * 4));
			*width = rep.width;
			*height = rep.height;
		}
	}
	UnlockDisplay(dpy);
	SyncHandle();
	if (!ok)
		fprintf(stderr, "%s GetMonitorImage rows %d..%d failed\n",
			TITAN3D_NAME, first_row, first_row + num_rows - 1);
	return ok;
}

int titan3d_common_arg(const char *prog, int argc, char **argv, int *i,
		       const char **display, int *screen)
{
	const char *a = argv[*i];
	char *end;

	if (*i + 1 >= argc ||
	    (strcmp(a, "-display") != 0 && strcmp(a, "-screen") != 0))
		return 0;
	if (a[1] == 'd') {
		*display = argv[++*i];
		return 1;
	}
	*screen = (int)strtol(argv[++*i], &end, 10);
	if (*end || *screen < 0 || end == argv[*i]) {
		fprintf(stderr, "%s: bad screen '%s'\n", prog, argv[*i]);
		return -1;
	}
	return 1;
}

Display *titan3d_connect(const char *prog, const char *display, int *screen,
			 int *major, int *version_major, int *version_minor)
{
	Display *dpy = XOpenDisplay(display);

	if (!dpy) {
		fprintf(stderr, "%s: cannot open display '%s'\n", prog,
			XDisplayName(display));
		return NULL;
	}
	if (*screen < 0)
		*screen = DefaultScreen(dpy);
	if (*screen >= ScreenCount(dpy)) {
		fprintf(stderr, "%s: display %s has no screen %d\n", prog,
			DisplayString(dpy), *screen);
		XCloseDisplay(dpy);
		return NULL;
	}
	if (!titan3d_open(dpy, major, version_major, version_minor)) {
		XCloseDisplay(dpy);
		return NULL;
	}
	return dpy;
}

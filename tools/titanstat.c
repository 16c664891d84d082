/*
 * titanstat: prints the statistics of a running Xtitan's board: packets
 * and instructions by opcode (§3), PCE runs (§3.3), pixels and cycles of
 * each IPE as the 5x4 matrix of the interleave (IPE (i,j) owns x mod 5 = i,
 * y mod 4 = j), cycles per IOP, DMA bytes, quadrant paging (§6), refresh
 * events and the fallback count (host accesses that bypassed the board);
 * then the X requests that drew, by type, as many as ran natively on the
 * board, through mi decomposition onto the board, by host fallback on
 * window pixels and by fb on pixmaps, with the RENDER fallbacks' reasons.
 *
 *   titanstat [-display name] [-screen n] [-reset]
 */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <X11/Xlib.h>

#include "titan/board.h"
#include "titan3d_client.h"

static void
usage(FILE *f)
{
	fprintf(f, "usage: titanstat [-display name] [-screen n] [-reset]\n"
		"  prints the board statistics of a running Xtitan and its X "
		"requests by type\n  and path; -reset zeroes them "
		"afterwards\n");
}

static void
print_matrix(const char *title, const uint64_t *v, int cols, int rows)
{
	printf("%s (IPE (i,j): x mod %d = i across, y mod %d = j down):\n",
	       title, cols, rows);
	printf("      ");
	for (int i = 0; i < cols; i++)
		printf(" %14s%d", "i=", i);
	printf("\n");
	for (int j = 0; j < rows; j++) {
		printf("  j=%d ", j);
		for (int i = 0; i < cols; i++)
			printf(" %15" PRIu64, v[j * cols + i]);
		printf("\n");
	}
}

static void
print_stats(const titan3d_stats *s)
{
	static const char *const scalar_names[TITAN3D_STAT_COUNT] = {
		[TITAN3D_STAT_PACKETS] = "packets",
		[TITAN3D_STAT_ERRORS] = "malformed packets",
		[TITAN3D_STAT_DMA_BYTES_IN] = "DMA bytes in (host -> pixel memory)",
		[TITAN3D_STAT_DMA_BYTES_OUT] = "DMA bytes out (pixel memory -> host)",
		[TITAN3D_STAT_PAGE_INS] = "quadrant page-ins",
		[TITAN3D_STAT_PAGE_OUTS] = "quadrant page-outs",
		[TITAN3D_STAT_REFRESH_EVENTS] = "refresh events",
		[TITAN3D_STAT_FALLBACKS] = "fallbacks (host access to window pixels)",
		[TITAN3D_STAT_SUBMIT_ERRORS] = "command buffers refused",
		[TITAN3D_STAT_FRAMES] = "video frames",
		[TITAN3D_STAT_DBE_SWAPS_COPY] = "DBE swaps by copy",
		[TITAN3D_STAT_POST_COPY_PIXELS] = "post-rendering copy pixels",
		[TITAN3D_STAT_DBE_SWAPS_SELECT] = "DBE swaps by display-buffer select",
		[TITAN3D_STAT_PATTERN_LOADS] = "pattern arrays loaded",
		[TITAN3D_STAT_PATTERN_EVICTIONS] = "pattern arrays replaced (evictions)",
		[TITAN3D_STAT_PATTERN_HITS] = "pattern array reuses (hits)",
	};
	uint64_t total = 0;

	for (int k = 0; k < TITAN3D_STAT_COUNT; k++)
		printf("%-42s %15" PRIu64 "\n", scalar_names[k], s->scalar[k]);
	/* times the refresh rate (-refresh HZ): the copy's pixels a second */
	if (s->scalar[TITAN3D_STAT_REFRESH_EVENTS])
		printf("%-42s %15" PRIu64 "\n",
		       "post-rendering copy pixels per refresh",
		       s->scalar[TITAN3D_STAT_POST_COPY_PIXELS] /
		       s->scalar[TITAN3D_STAT_REFRESH_EVENTS]);

	printf("\ninstructions by opcode:\n");
	for (int op = 0; op < s->num_opcodes; op++)
		printf("  0x%02x %-20s %15" PRIu64 "\n", op,
		       op < TB_OP_COUNT ? tb_opcode_name(op) : "?",
		       s->instructions[op]);

	printf("\nPCE runs (pixel control executables, §3.3):\n");
	for (int p = 0; p < s->num_pces; p++)
		printf("  %-25s %15" PRIu64 "\n",
		       p < TB_PCE_COUNT ? tb_pce_name(p) : "?",
		       s->pce_runs[p]);

	printf("\n");
	if (s->ipe_cols * s->ipe_rows == s->num_ipes) {
		print_matrix("pixels per IPE", s->ipe_pixels, s->ipe_cols,
			     s->ipe_rows);
		printf("\n");
		print_matrix("cycles per IPE", s->ipe_cycles, s->ipe_cols,
			     s->ipe_rows);
	}
	for (int k = 0; k < s->num_ipes; k++)
		total += s->ipe_pixels[k];
	printf("  pixels written by all IPEs: %" PRIu64 "\n", total);

	printf("\ncycles per IOP (scan-line interleave y mod %d):\n",
	       s->num_iops);
	for (int k = 0; k < s->num_iops; k++)
		printf("  IOP %d %15" PRIu64 "\n", k, s->iop_cycles[k]);
}

static const char *
row_name(const titan3d_reqstats *r, int major, int minor)
{
	for (int k = 0; k < r->num_rows; k++)
		if (r->rows[k].major == major && r->rows[k].minor == minor)
			return r->rows[k].name;
	return "?";
}

static void
print_requests(const titan3d_reqstats *r)
{
	printf("\nX requests that drew, by type (board: the board's own "
	       "packets; mi: decomposed by\nmi into drawing that ran on the "
	       "board; fallback: host fb/pixman on window pixels;\npixmap: fb "
	       "on pixmaps in system memory):\n");
	printf("  %-32s %12s %12s %12s %12s\n", "request", "board", "mi",
	       "fallback", "pixmap");
	for (int k = 0; k < r->num_rows; k++) {
		const titan3d_reqrow *w = &r->rows[k];

		printf("  %-32s %12" PRIu64 " %12" PRIu64 " %12" PRIu64
		       " %12" PRIu64 "\n", w->name,
		       w->count[TITAN3D_PATH_BOARD], w->count[TITAN3D_PATH_MI],
		       w->count[TITAN3D_PATH_FALLBACK],
		       w->count[TITAN3D_PATH_PIXMAP]);
	}
	if (r->num_reasons == 0)
		return;
	printf("\nRENDER fallback reasons (requests that had each):\n");
	for (int k = 0; k < r->num_reasons; k++)
		printf("  %-32s %12" PRIu64 "  %s\n",
		       row_name(r, r->reasons[k].major, r->reasons[k].minor),
		       r->reasons[k].count, r->reasons[k].text);
}

int
main(int argc, char **argv)
{
	const char *display = NULL;
	int screen = -1, major, vmaj, vmin;
	bool reset = false;
	titan3d_stats s;
	Display *dpy;

	for (int i = 1; i < argc; i++) {
		int common = titan3d_common_arg("titanstat", argc, argv, &i,
						&display, &screen);

		if (common < 0)
			return 2;
		if (common > 0)
			continue;
		if (strcmp(argv[i], "-reset") == 0) {
			reset = true;
		} else if (strcmp(argv[i], "-h") == 0 ||
			   strcmp(argv[i], "-help") == 0) {
			usage(stdout);
			return 0;
		} else {
			fprintf(stderr, "titanstat: unknown argument '%s'\n",
				argv[i]);
			usage(stderr);
			return 2;
		}
	}
	dpy = titan3d_connect("titanstat", display, &screen, &major, &vmaj,
			      &vmin);
	if (!dpy || !titan3d_get_stats(dpy, major, screen, &s))
		return 1;
	printf("%s %d.%d on %s, screen %d\n\n", TITAN3D_NAME, vmaj, vmin,
	       DisplayString(dpy), screen);
	print_stats(&s);
	titan3d_stats_free(&s);
	if (vmaj > 1 || (vmaj == 1 && vmin >= 1)) {
		titan3d_reqstats r;

		if (!titan3d_get_request_stats(dpy, major, screen, &r)) {
			XCloseDisplay(dpy);
			return 1;
		}
		print_requests(&r);
		titan3d_reqstats_free(&r);
	}
	if (reset)
		titan3d_reset_stats(dpy, major, screen);
	XCloseDisplay(dpy);
	return 0;
}

/*
 * bench_plot: the PNG bar plot of scripts/bench --3d. Reads one line per
 * Table 1 row on stdin,
 *
 *   NAME SYSTEM STANDALONE MODEL PAPER MESA   (MESA may be '-')
 *
 * and draws, per row, each rate divided by the paper's figure on a log
 * scale (0.1x .. 1000x), with the paper's 1x and the 20x target as lines.
 *
 *   bench_plot OUT.png < rows
 */
#include <math.h>
#include <png.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench_font.h"

#define W 960
#define H 540
#define MAX_ROWS 16
#define LOG_LO -1.0 /* 0.1x */
#define LOG_HI 3.0  /* 1000x */
#define LEFT 70
#define RIGHT 20
#define TOP 60
#define BOTTOM 70

static uint8_t img[H][W][3];

static void pixel(int x, int y, uint32_t rgb)
{
	if (x < 0 || y < 0 || x >= W || y >= H)
		return;
	img[y][x][0] = (uint8_t)(rgb >> 16);
	img[y][x][1] = (uint8_t)(rgb >> 8);
	img[y][x][2] = (uint8_t)rgb;
}

static void rect(int x, int y, int w, int h, uint32_t rgb)
{
	for (int j = y; j < y + h; j++)
		for (int i = x; i < x + w; i++)
			pixel(i, j, rgb);
}

/* text at (x, y), 'scale' pixels a font pixel */
static void text(int x, int y, const char *s, int scale, uint32_t rgb)
{
	for (; *s; s++, x += 6 * scale) {
		const uint8_t *g = bench_glyph(*s);
		for (int r = 0; r < 7; r++)
			for (int c = 0; c < 5; c++)
				if (g[r] & (0x10 >> c))
					rect(x + c * scale, y + r * scale, scale,
					     scale, rgb);
	}
}

static int text_width(const char *s, int scale)
{
	return (int)strlen(s) * 6 * scale;
}

static int y_of(double ratio)
{
	double l = log10(ratio);
	l = l < LOG_LO ? LOG_LO : l > LOG_HI ? LOG_HI : l;
	return TOP + (int)lround((LOG_HI - l) / (LOG_HI - LOG_LO) *
				 (H - TOP - BOTTOM));
}

static void hline(int y, uint32_t rgb, bool dashed)
{
	for (int x = LEFT; x < W - RIGHT; x++)
		if (!dashed || (x / 6) % 2 == 0)
			pixel(x, y, rgb);
}

static bool write_png(const char *path)
{
	FILE *f = fopen(path, "wb");
	if (!f)
		return false;
	png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL,
						  NULL, NULL);
	png_infop info = png ? png_create_info_struct(png) : NULL;
	if (!png || !info || setjmp(png_jmpbuf(png))) {
		png_destroy_write_struct(&png, &info);
		fclose(f);
		return false;
	}
	png_init_io(png, f);
	png_set_IHDR(png, info, W, H, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
		     PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
	png_write_info(png, info);
	for (int y = 0; y < H; y++)
		png_write_row(png, &img[y][0][0]);
	png_write_end(png, NULL);
	png_destroy_write_struct(&png, &info);
	return fclose(f) == 0;
}

int main(int argc, char **argv)
{
	static const struct {
		const char *label;
		uint32_t rgb;
	} series[4] = {
		{ "system (library)", 0x3b6fb6 },
		{ "standalone (prebuilt)", 0x2e9e48 },
		{ "cycle model", 0x8c8c8c },
		{ "mesa llvmpipe", 0xe08a1e },
	};
	char name[MAX_ROWS][32];
	double v[MAX_ROWS][4], paper[MAX_ROWS];
	int n = 0;
	char line[512];

	if (argc != 2) {
		fprintf(stderr, "usage: bench_plot OUT.png < rows\n");
		return 2;
	}
	while (n < MAX_ROWS && fgets(line, sizeof(line), stdin)) {
		char s[5][32];
		if (sscanf(line, "%31s %31s %31s %31s %31s %31s", name[n], s[0],
			   s[1], s[2], s[3], s[4]) != 6)
			continue;
		paper[n] = atof(s[3]);
		for (int k = 0; k < 3; k++)
			v[n][k] = atof(s[k]);
		v[n][3] = strcmp(s[4], "-") ? atof(s[4]) : 0;
		if (paper[n] > 0)
			n++;
	}
	if (!n) {
		fprintf(stderr, "bench_plot: no rows on stdin\n");
		return 1;
	}
	memset(img, 0xff, sizeof(img));
	text(LEFT, 14, "Table 1 rows: rate / paper standalone figure (log)", 2,
	     0x202020);
	/* grid and axis labels */
	static const double grid[] = { 0.1, 1, 10, 100, 1000 };
	for (size_t i = 0; i < sizeof(grid) / sizeof(grid[0]); i++) {
		char lab[16];
		snprintf(lab, sizeof(lab), "%gx", grid[i]);
		hline(y_of(grid[i]), grid[i] == 1 ? 0x000000 : 0xd0d0d0, false);
		text(LEFT - 8 - text_width(lab, 1), y_of(grid[i]) - 3, lab, 1,
		     0x202020);
	}
	hline(y_of(20), 0xd02020, true);
	text(LEFT + 4, y_of(20) - 10,
	     "20x target", 1, 0xd02020);
	/* bars */
	int gw = (W - LEFT - RIGHT) / n, bw = (gw - 20) / 4;
	for (int r = 0; r < n; r++) {
		int x0 = LEFT + r * gw + 10;
		for (int k = 0; k < 4; k++) {
			if (!(v[r][k] > 0))
				continue;
			int y = y_of(v[r][k] / paper[r]), y1 = y_of(1);
			int top = y < y1 ? y : y1, h = abs(y - y1);
			rect(x0 + k * bw, top, bw - 2, h ? h : 1, series[k].rgb);
		}
		text(x0 + (gw - 20 - text_width(name[r], 2)) / 2,
		     H - BOTTOM + 8, name[r], 2, 0x202020);
	}
	/* legend */
	int lx = LEFT;
	for (int k = 0; k < 4; k++) {
		rect(lx, H - 28, 12, 12, series[k].rgb);
		text(lx + 18, H - 26, series[k].label, 1, 0x202020);
		lx += 30 + text_width(series[k].label, 1);
	}
	text(lx, H - 26, "black line: paper (1x)", 1, 0x202020);
	if (!write_png(argv[1])) {
		fprintf(stderr, "bench_plot: cannot write %s\n", argv[1]);
		return 1;
	}
	return 0;
}

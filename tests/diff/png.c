/*
 * png: writes a 0x00RRGGBB image as an 8-bit RGB PNG with libpng.
 * No paper section: test output, so a human can look at a mismatch.
 */
#include <errno.h>
#include <png.h>
#include <stdlib.h>
#include <string.h>

#include "xdiff.h"

bool xd_write_png(const char *path, int w, int h, const uint32_t *px)
{
	FILE *f = fopen(path, "wb");
	if (!f) {
		fprintf(stderr, "xdiff: cannot write %s: %s\n", path, strerror(errno));
		return false;
	}
	png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
	png_infop info = png ? png_create_info_struct(png) : NULL;
	unsigned char *row = malloc((size_t)w * 3);
	if (!png || !info || !row || setjmp(png_jmpbuf(png))) {
		fprintf(stderr, "xdiff: libpng failed writing %s\n", path);
		png_destroy_write_struct(&png, &info);
		free(row);
		fclose(f);
		return false;
	}
	png_init_io(png, f);
	png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
		     PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
	png_write_info(png, info);
	for (int y = 0; y < h; y++) {
		for (int x = 0; x < w; x++) {
			uint32_t p = px[(size_t)y * w + x];
			row[3 * x] = (unsigned char)(p >> 16);
			row[3 * x + 1] = (unsigned char)(p >> 8);
			row[3 * x + 2] = (unsigned char)p;
		}
		png_write_row(png, row);
	}
	png_write_end(png, NULL);
	png_destroy_write_struct(&png, &info);
	free(row);
	if (fclose(f) != 0) {
		fprintf(stderr, "xdiff: error closing %s: %s\n", path, strerror(errno));
		return false;
	}
	return true;
}

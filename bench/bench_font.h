/*
 * A 5 x 7 bitmap font for the labels of bench/bench_plot's PNG: upper
 * case letters (lower case is drawn as upper), digits and a little
 * punctuation. Each glyph is 7 rows of 5 bits, the top row first, the
 * leftmost pixel in bit 4.
 */
#ifndef BENCH_FONT_H
#define BENCH_FONT_H

#include <stdint.h>

/* the glyph of c (a blank for characters it lacks) */
const uint8_t *bench_glyph(char c);

#endif

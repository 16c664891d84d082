/*
 * What the host's vector loops share (pl_span_avx2.c,
 * render_fast_sphere_avx2.c): whether the host has AVX2 (TITAN_SIMD=0 in
 * the environment says no, to compare with the scalar loops), and the
 * table that turns an eight-pixel write mask into the per-IPE-column
 * counts of the statistics.
 */
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "board_priv.h"

uint64_t host_col_bits[TB_IPE_COLS][256];

static pthread_once_t once = PTHREAD_ONCE_INIT;
static bool avx2;

static void col_bits_init(void)
{
	for (int c = 0; c < TB_IPE_COLS; c++)
		for (int m = 0; m < 256; m++) {
			uint64_t v = 0;
			for (int j = 0; j < 8; j++)
				if (m >> j & 1)
					v += (uint64_t)1
					     << (12 * ((c + j) % TB_IPE_COLS));
			host_col_bits[c][m] = v;
		}
}

static void simd_init(void)
{
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
	__builtin_cpu_init();
	const char *s = getenv("TITAN_SIMD");
	avx2 = __builtin_cpu_supports("avx2") && !(s && strcmp(s, "0") == 0);
#endif
	col_bits_init();
}

bool host_avx2(void)
{
	pthread_once(&once, simd_init);
	return avx2;
}

void host_col_flush(uint64_t acc[TB_IPE_ROWS], unsigned *cnt)
{
	for (int j = 0; j < TB_IPE_ROWS; j++) {
		for (int i = 0; i < TB_IPE_COLS; i++)
			cnt[j * TB_IPE_COLS + i] +=
				(unsigned)(acc[j] >> (12 * i) & 0xfff);
		acc[j] = 0;
	}
}

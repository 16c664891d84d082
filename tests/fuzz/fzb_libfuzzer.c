/*
 * The board fuzzer as a libFuzzer target (built only with clang, see
 * tests/fuzz/meson.build): each input goes through fzb_run, the same
 * decoder and two-path executor the random driver uses, so a libFuzzer
 * crash file replays with fuzz_board -replay. A disagreement of the fast
 * and reference paths aborts, which libFuzzer reports as a crash.
 */
#include <stdio.h>
#include <stdlib.h>

#include "fzb.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	fzb_result res;

	if (fzb_run(data, size, &res)) {
		fprintf(stderr, "fuzz_board: paths disagree: %s\n", res.why);
		abort();
	}
	return 0;
}

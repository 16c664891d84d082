/*
 * The X protocol fuzzer's TITAN-3D requests (proto/titan3dproto.h,
 * ddx/ext3d/): every minor opcode, the four defined and unassigned ones,
 * with fields at their edges (screen 0, 1, 65535; rows 0, 1023, 1024,
 * 65535) and lengths that lie in three ways: a length matching the bytes
 * sent but not the request (extra words, or the header alone), a length
 * that does not match the bytes sent (the stream slips by a few words
 * either way), and the lengths 0 (a BIG-REQUESTS length follows) and
 * 65535.
 */
#include "fzp.h"

#include "../../proto/titan3dproto.h"

static uint32_t field(fzp_rng *r)
{
	static const uint32_t v[] = { 0, 1, 2, 63, 64, 65, 1023, 1024, 1025,
				      32767, 32768, 65535 };

	return fzp_below(r, 3) ? fzp_below(r, 4)
			       : v[fzp_below(r, sizeof v / sizeof v[0])];
}

int fzp_ext_request(fzp_conn *c, fzp_rng *r)
{
	static const int words[TITAN3D_NUM_REQUESTS] = { 2, 2, 2, 3 };
	int minor = fzp_below(r, 4) ? (int)fzp_below(r, TITAN3D_NUM_REQUESTS)
				    : (int)fzp_below(r, 256);
	int n = minor < TITAN3D_NUM_REQUESTS ? words[minor] : 1 + (int)fzp_below(r, 4);
	uint32_t how = fzp_below(r, 16);
	size_t at;

	if (!c->titan_major)
		return 0;
	if (how >= 9 && how < 12) /* sent bytes and length agree, size wrong */
		n = fzp_below(r, 2) ? 1 : n + 1 + (int)fzp_below(r, 8);
	at = fzp_begin(c, c->titan_major, minor);
	for (int i = 1; i < n; i++) {
		fzp_put16(c, field(r));
		fzp_put16(c, field(r));
	}
	if (how < 12) {
		fzp_end(c, at, -1);
		return 0;
	}
	if (how < 15) { /* the stream slips */
		long lie = n + (fzp_below(r, 2) ? 1 : -1) * (1 + (long)fzp_below(r, 3));

		fzp_end(c, at, lie < 1 ? 1 : lie);
	} else {
		fzp_end(c, at, fzp_below(r, 2) ? 0 : 65535);
	}
	return 1;
}

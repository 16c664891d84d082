/*
 * The X protocol fuzzer's TITAN-3D requests (proto/titan3dproto.h,
 * ddx/ext3d/): every minor opcode, the defined ones and unassigned ones.
 * CreateContext on the connection's window (or another XID) with random
 * buffers, DestroyContext, Submit carrying board packets made by the board
 * fuzzer's packet maker (fzb_packet.c, all four levels) in the client's
 * byte order, SubmitShm naming no attached segment, QueryFence,
 * ReadPixels of any buffer at int16 extremes, the statistics and monitor
 * requests; fields at their edges (0, 1, 1023, 1024, 65535). Lengths lie
 * in three ways: a length matching the bytes sent but not the request
 * (extra words, or the header alone), a length that does not match the
 * bytes sent (the stream slips by a few words either way), and the lengths
 * 0 (a BIG-REQUESTS length follows) and 65535.
 */
#include "fzb.h"
#include "fzp.h"

#include "../../proto/titan3dproto.h"

static uint32_t field(fzp_rng *r)
{
	static const uint32_t v[] = { 0, 1, 2, 63, 64, 65, 1023, 1024, 1025,
				      32767, 32768, 65535 };

	return fzp_below(r, 3) ? fzp_below(r, 4)
			       : v[fzp_below(r, sizeof v / sizeof v[0])];
}

/* a context XID: mostly the connection's current one */
static uint32_t context(fzp_conn *c, fzp_rng *r)
{
	if (fzp_below(r, 8))
		return c->ctx;
	return fzp_below(r, 2) ? fzp_rand(r) : c->win;
}

/* Submit's body: context, numWords, numBytes, the words, the data */
static void submit(fzp_conn *c, fzp_rng *r)
{
	static uint8_t bytes[1024];
	static fzb_buf buf;
	fzb_in in = { bytes, 64 + fzp_below(r, sizeof bytes - 64), 0 };
	int npk = 1 + (int)fzp_below(r, 12), mix = (int)fzp_below(r, 8);

	for (size_t i = 0; i < in.n; i++)
		bytes[i] = (uint8_t)fzp_rand(r);
	buf.ncmd = 0;
	buf.ndata = fzp_below(r, 64);
	for (size_t i = 0; i < buf.ndata; i++)
		buf.data[i] = (uint8_t)fzp_rand(r);
	for (int i = 0; i < npk; i++)
		fzb_packet(&in, &buf, mix);
	fzp_put32(c, context(c, r));
	fzp_put32(c, (uint32_t)buf.ncmd);
	fzp_put32(c, (uint32_t)buf.ndata);
	for (size_t i = 0; i < buf.ncmd; i++)
		fzp_put32(c, buf.cmd[i]);
	for (size_t i = 0; i < buf.ndata; i++)
		fzp_put8(c, buf.data[i]);
}

/* the true body of each defined request (after the 4-byte header) */
static void body(fzp_conn *c, fzp_rng *r, int minor)
{
	switch (minor) {
	case X_Titan3DCreateContext:
		c->ctx = fzp_new_id(c);
		fzp_put32(c, c->ctx);
		fzp_put32(c, fzp_below(r, 8) ? c->win
			     : fzp_below(r, 2) ? c->pix24 : fzp_rand(r));
		fzp_put32(c, fzp_below(r, 4) ? fzp_below(r, 64) : fzp_rand(r));
		break;
	case X_Titan3DDestroyContext:
	case X_Titan3DQueryFence:
	case X_Titan3DGetContextStatistics:
		fzp_put32(c, context(c, r));
		break;
	case X_Titan3DSubmit:
		submit(c, r);
		break;
	case X_Titan3DSubmitShm:
		fzp_put32(c, context(c, r));
		for (int i = 0; i < 5; i++)
			fzp_put32(c, fzp_below(r, 2) ? field(r) : fzp_rand(r));
		break;
	case X_Titan3DReadPixels:
		fzp_put32(c, context(c, r));
		fzp_put16(c, fzp_below(r, TITAN3D_BUFFER_COUNT + 2));
		fzp_put16(c, 0);
		fzp_put16(c, (uint32_t)fzp_coord(r));
		fzp_put16(c, (uint32_t)fzp_coord(r));
		fzp_put16(c, fzp_below(r, 4) ? fzp_below(r, 64) : field(r));
		fzp_put16(c, fzp_below(r, 4) ? fzp_below(r, 64) : field(r));
		break;
	case X_Titan3DPseudoColorWindow:
		fzp_put32(c, context(c, r));
		fzp_put8(c, fzp_below(r, 3));
		fzp_put8(c, fzp_below(r, 20));
		fzp_put16(c, 0);
		break;
	case X_Titan3DGetMonitorImage:
		fzp_put16(c, field(r));
		fzp_put16(c, field(r));
		fzp_put16(c, field(r));
		fzp_put16(c, field(r));
		break;
	default: /* QueryVersion, Get/ResetStatistics: two CARD16 */
		fzp_put16(c, field(r));
		fzp_put16(c, field(r));
	}
}

int fzp_ext_request(fzp_conn *c, fzp_rng *r)
{
	int minor = fzp_below(r, 8) ? (int)fzp_below(r, TITAN3D_NUM_REQUESTS)
				    : (int)fzp_below(r, 256);
	uint32_t how = fzp_below(r, 16);
	size_t at, words;

	if (!c->titan_major)
		return 0;
	at = fzp_begin(c, c->titan_major, minor);
	if (minor < TITAN3D_NUM_REQUESTS)
		body(c, r, minor);
	else
		for (uint32_t i = fzp_below(r, 4); i--;)
			fzp_put32(c, fzp_rand(r));
	if (how >= 11 && how < 14) { /* bytes and length agree, size wrong */
		if (fzp_below(r, 2))
			c->nout = at + 4;
		else
			for (uint32_t i = 1 + fzp_below(r, 8); i--;)
				fzp_put32(c, fzp_rand(r));
	}
	if (how < 14) {
		fzp_end(c, at, -1);
		return 0;
	}
	while ((c->nout - at) & 3)
		fzp_put8(c, 0);
	words = (c->nout - at) / 4;
	if (how == 14) { /* the stream slips */
		long lie = (long)words + (fzp_below(r, 2) ? 1 : -1) *
					 (1 + (long)fzp_below(r, 3));

		fzp_end(c, at, lie < 1 ? 1 : lie);
	} else {
		fzp_end(c, at, fzp_below(r, 2) ? 0 : 65535);
	}
	return 1;
}

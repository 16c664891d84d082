/*
 * The board's statistics (§5): what the real engine would have done, per
 * IPE, per IOP and per PCE, beside what bypassed it (fallbacks). Counted by
 * the blocks as they run; this file only hands them out and zeroes them.
 * The video frame counter is not a statistic and survives a reset.
 */
#include <string.h>

#include "board_priv.h"

void tb_stats_get(const tb_board *board, tb_stats *out)
{
	engine_sync(board); /* exact: every queued packet counted */
	*out = board->stats;
}

void tb_stats_reset(tb_board *board)
{
	engine_sync(board);
	memset(&board->stats, 0, sizeof(board->stats));
}

/*
 * The cycle model's clock (§3, §3.1, §3.3, §5; docs/cycle-model.md): what
 * one packet costs the real board is the largest of three times that the
 * hardware overlaps:
 *   - execution: the busiest IPE's cycles for the packet's PCE chain
 *     (pce.c) at TB_IPE_CLOCK_HZ;
 *   - the pixel buses: every packet word is broadcast on all four buses
 *     and every pixel-data word moves on its scan line's bus, each bus at
 *     a quarter of the aggregate 256 MBytes/s;
 *   - the S_bus: the packet's words and its DMA bytes between system
 *     memory and the IOPs at 128 MBytes/s;
 * because the IPEs' two-deep instruction queue overlaps the next
 * packet's broadcast with the current one's execution, and pixel data
 * flows while the IPEs draw (data-dependent mode). The packets' times
 * add up. Approximates: the queue is taken as deep enough to hide the
 * shorter of the two times of every packet (it is two deep); refresh
 * service counts as execution.
 */
#include "board_priv.h"

#define PS_PER_IPE_CYCLE 25000u /* 40 MHz */

void model_begin(const tb_board *b, struct model_snap *s)
{
	const tb_stats *st = &b->stats;
	for (int i = 0; i < TB_NUM_IPES; i++)
		s->ipe[i] = st->ipe_cycles[i];
	for (int j = 0; j < TB_NUM_IOPS; j++)
		s->iop[j] = st->iop_cycles[j];
	s->dma = st->dma_bytes_in + st->dma_bytes_out;
}

void model_end(tb_board *b, const struct model_snap *s, uint32_t words)
{
	tb_stats *st = &b->stats;
	uint64_t exec = 0, bus = 0;
	for (int i = 0; i < TB_NUM_IPES; i++) {
		uint64_t d = st->ipe_cycles[i] - s->ipe[i];
		exec = d > exec ? d : exec;
	}
	for (int j = 0; j < TB_NUM_IOPS; j++) {
		uint64_t d = st->iop_cycles[j] - s->iop[j];
		bus = d > bus ? d : bus;
	}
	uint64_t sbus_bytes = (uint64_t)words * 4 +
			      (st->dma_bytes_in + st->dma_bytes_out - s->dma);
	model_charge(b, exec, bus, sbus_bytes, words);
}

void model_charge(tb_board *b, uint64_t exec, uint64_t bus,
		  uint64_t sbus_bytes, uint32_t words)
{
	tb_stats *st = &b->stats;
	/* ps: IPE cycles at 40 MHz; bus words of 4 bytes at 64 MB/s
	 * (62500 ps); S_bus bytes at 128 MB/s (7812.5 ps) */
	uint64_t t_exec = exec * PS_PER_IPE_CYCLE;
	uint64_t t_bus = bus * 62500u;
	uint64_t t_sbus = (sbus_bytes * 15625u + 1) / 2;
	uint64_t t = t_exec > t_bus ? t_exec : t_bus;
	st->model_ps += t > t_sbus ? t : t_sbus;
	st->cmd_words += words;
}

double tb_stats_model_seconds(const tb_stats *s)
{
	return (double)s->model_ps * 1e-12;
}

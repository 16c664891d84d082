/*
 * The IOP's control instructions (§3, §3.3): LOAD_REG (register pairs,
 * every pair checked before any is loaded), FENCE (a sequence number) and
 * VIDEO (RAMDAC entries, window-Id table selection, the post rendering
 * area copy of §5, the timing generator's rate). Exact; the registers are
 * a plain array in tb_board.
 */
#include "iop_priv.h"

static bool reg_value_ok(struct iop *c, uint32_t r, uint32_t v)
{
	uint32_t max;
	switch (r) {
	case TB_REG_ROP: max = 15; break;
	case TB_REG_ZFUNC: max = TB_Z_COUNT - 1; break;
	case TB_REG_CLIP_MODE: max = TB_CLIP_BOTH; break;
	case TB_REG_WINDOW_ID:
	case TB_REG_SRC_ID:
	case TB_REG_TAG: max = TB_NUM_WIDS - 1; break;
	case TB_REG_WRITE_EN: max = TB_WE_DATA | TB_WE_TAG | TB_WE_Z; break;
	case TB_REG_DST_QUAD:
	case TB_REG_SRC_QUAD:
	case TB_REG_Z_QUAD:
	case TB_REG_BUILDUP_QUAD:
	case TB_REG_BUILDUP2_QUAD:
		if (pixmem_valid(&c->b->pm, (int)v))
			return true;
		return iop_fail(c, TB_ERR_QUADRANT, "%s value %u is not an "
				"allocated quadrant", iop_reg_name(r), v);
	default: return true;
	}
	if (r == TB_REG_WRITE_EN ? (v & ~max) == 0 : v <= max)
		return true;
	return iop_fail(c, TB_ERR_REGISTER, "%s value %u out of range 0..%u",
			iop_reg_name(r), v, max);
}

bool iop_decode_load_reg(struct iop *c)
{
	if (c->len < 3 || (c->len - 1) % 2 != 0)
		return iop_fail(c, TB_ERR_LENGTH, "length %u, LOAD_REG takes "
				"1 + 2n words (register, value pairs)", c->len);
	if (!iop_check_flags(c, 0))
		return false;
	for (uint32_t k = 0; k + 1 < c->len; k += 2) {
		uint32_t r = c->p[k];
		if (r >= TB_REG_COUNT)
			return iop_fail(c, TB_ERR_REGISTER, "unknown register "
					"%u", r);
		if (!reg_value_ok(c, r, c->p[k + 1]))
			return false;
	}
	return true;
}

void iop_apply_load_reg(struct iop *c)
{
	for (uint32_t k = 0; k + 1 < c->len; k += 2)
		c->b->reg[c->p[k]] = c->p[k + 1];
}

bool iop_decode_fence(struct iop *c)
{
	if (!iop_check_len(c, TB_FENCE_WORDS) || !iop_check_flags(c, 0))
		return false;
	c->in.u.seq = c->p[0];
	return true;
}

bool iop_decode_video(struct iop *c)
{
	static const uint32_t lens[TB_VIDEO_OP_COUNT] = { 5, 3, 7, 2, 6, 4 };
	uint32_t sub = c->in.flags;
	if (sub >= TB_VIDEO_OP_COUNT)
		return iop_fail(c, TB_ERR_PARAM, "unknown VIDEO operation %u",
				sub);
	if (!iop_check_len(c, lens[sub]))
		return false;
	for (uint32_t k = 0; k + 1 < c->len; k++)
		c->in.u.video.w[k] = c->p[k];
	const uint32_t *w = c->in.u.video.w;
	tb_rect r;
	switch (sub) {
	case TB_VIDEO_RAMDAC_STORE:
		if (w[0] > 2 || w[1] >= TB_NUM_CMAPS || w[2] > 255 ||
		    w[3] > 255)
			return iop_fail(c, TB_ERR_PARAM, "RAMDAC store channel "
					"%u table %u index %u value %u out of "
					"range (0..2, 0..4, 0..255, 0..255)",
					w[0], w[1], w[2], w[3]);
		return true;
	case TB_VIDEO_WID_SELECT:
		if (w[0] >= TB_NUM_WIDS || w[1] >= TB_NUM_CMAPS)
			return iop_fail(c, TB_ERR_PARAM, "window Id %u -> "
					"table %u out of range (0..15, 0..4)",
					w[0], w[1]);
		return true;
	case TB_VIDEO_POST_COPY:
		return iop_check_rect(c, "source", (int32_t)w[0],
				      (int32_t)w[1], (int32_t)w[4],
				      (int32_t)w[5], &r) &&
		       iop_check_rect(c, "display rectangle", (int32_t)w[2],
				      (int32_t)w[3], (int32_t)w[4],
				      (int32_t)w[5], &r);
	case TB_VIDEO_REFRESH_RATE:
		if (w[0] < 1000 || w[0] > 240000)
			return iop_fail(c, TB_ERR_PARAM, "refresh rate %u mHz "
					"outside 1000..240000", w[0]);
		return true;
	case TB_VIDEO_WID_ATTR:
		if (w[0] >= TB_NUM_WIDS || w[1] >= TB_NUM_CMAPS ||
		    w[2] >= TB_PIXFMT_COUNT || w[3] > 3 ||
		    (w[4] >= TB_NUM_DISPLAY_BUFFERS &&
		     (w[4] & ~0xfu) != TB_WID_STEREO))
			return iop_fail(c, TB_ERR_PARAM, "window Id %u "
					"attributes table %u format %u byte %u "
					"buffer %u out of range (0..15, 0..4, "
					"0..%d, 0..3, 0..%d)", w[0], w[1], w[2],
					w[3], w[4], TB_PIXFMT_COUNT - 1,
					TB_NUM_DISPLAY_BUFFERS - 1);
		return true;
	case TB_VIDEO_WID_PSEUDO:
		if (w[0] >= TB_NUM_WIDS || w[1] > 1 ||
		    w[2] >= TB_TABLE_SLOTS_MAX)
			return iop_fail(c, TB_ERR_PARAM, "window Id %u 12-bit "
					"pseudo colour %u table %u out of range "
					"(0..15, 0..1, 0..15)", w[0], w[1],
					w[2]);
		return true;
	}
	return true;
}

void iop_run_video(struct iop *c, struct tb_exec *e)
{
	tb_board *b = c->b;
	const uint32_t *w = c->in.u.video.w;
	switch (c->in.flags) {
	case TB_VIDEO_RAMDAC_STORE:
		b->dac.lut[w[0]][w[1]][w[2]] = (uint8_t)w[3];
		break;
	case TB_VIDEO_WID_SELECT:
		b->dac.wid_table[w[0]] = (uint8_t)w[1];
		break;
	case TB_VIDEO_POST_COPY: {
		struct tb_plane src = { (uint32_t *)e->pl.src,
					(uint8_t *)e->pl.stag };
		video_post_copy(b, &src, (int)w[0], (int)w[1], (int)w[2],
				(int)w[3], (int)w[4], (int)w[5], 1);
		break;
	}
	case TB_VIDEO_REFRESH_RATE:
		video_set_rate_mhz(&b->video, w[0]);
		break;
	case TB_VIDEO_WID_ATTR:
		wid_attr_load(&b->dac, w);
		video_damage_all(b);
		break;
	case TB_VIDEO_WID_PSEUDO: /* a drawing attribute: no scanout change */
		wid_attr_load_pseudo(&b->dac, w);
		break;
	}
}

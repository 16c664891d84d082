/*
 * The Figure 1 scene: a radiosity-lit room (§4.11) with a textured crate
 * (§4.6) and a lit ball casting shadow volumes of the lamp's four corner
 * lights (§4.9: umbra and penumbra), glass panes
 * peeled over them (§4.7), drawn on a scene context of its own; each
 * call of fig_sample draws one sample at the sub-pixel offset of the
 * anti-aliasing context it is called for (§4.8).
 */
#ifndef FIGURE1_SCENE_H
#define FIGURE1_SCENE_H

#include "shapes.h"
#include "titan3d.h"

#define FIG_NP 6 /* patches a wall side */

struct fig {
	t3d_context *scene; /* Z, BUILDUP, BUILDUP2, TABLE, TEXTURE */
	t3d_patch patches[6 * FIG_NP * FIG_NP];
	int np;
	mesh *crate, *ball, *ball_shadow;
	long frame;
};

/* the scene context on win, its texture and its radiosity solution (up
 * to shots shots); false with a message on stderr */
bool fig_init(struct fig *g, t3d_conn *conn, Window win, int shots,
	      t3d_radiosity_info *info);
/* camera and lamp for a frame */
void fig_frame(struct fig *g, long frame);
/* t3d_antialias_filter's callback on the accumulating context acc (or
 * called directly without anti-aliasing) */
void fig_sample(t3d_context *acc, void *arg);
void fig_fini(struct fig *g);

#endif

/*
 * Clip test and clipping (§5, "clip test"; §2.1: the bounding box makes
 * the test cheap, so most primitives pass it whole): outcodes against the
 * six planes of the view volume -w <= x, y, z <= w in clip coordinates,
 * then Sutherland-Hodgman for the polygons that cross a plane and
 * parametric clipping for lines. Colours and texture coordinates are
 * interpolated linearly in clip space at the new vertices, as OpenGL does.
 */
#include <string.h>

#include "t3d_pipe.h"

/* distance to plane k, >= 0 inside */
static double plane_dist(const double c[4], int k)
{
	switch (k) {
	case 0: return c[3] + c[0];
	case 1: return c[3] - c[0];
	case 2: return c[3] + c[1];
	case 3: return c[3] - c[1];
	case 4: return c[3] + c[2];
	default: return c[3] - c[2];
	}
}

static void lerp(t3d_cvert *out, const t3d_cvert *a, const t3d_cvert *b,
		 double t)
{
	for (int k = 0; k < 4; k++)
		out->clip[k] = a->clip[k] + t * (b->clip[k] - a->clip[k]);
	for (int k = 0; k < 3; k++)
		out->rgb[k] = a->rgb[k] + t * (b->rgb[k] - a->rgb[k]);
	/* linear in clip space is perspective-correct after the divide */
	for (int k = 0; k < 2; k++)
		out->uv[k] = a->uv[k] + t * (b->uv[k] - a->uv[k]);
	out->alpha = a->alpha + t * (b->alpha - a->alpha);
}

static int clip_plane(const t3d_cvert *in, int n, t3d_cvert *out, int k)
{
	int m = 0;

	for (int i = 0; i < n; i++) {
		const t3d_cvert *a = &in[i], *b = &in[(i + 1) % n];
		double da = plane_dist(a->clip, k), db = plane_dist(b->clip, k);

		if (da >= 0)
			out[m++] = *a;
		if ((da >= 0) != (db >= 0) && m < T3D_CLIP_MAX_VERTS) {
			/* the crossing, computed from the inside vertex so
			 * that shared edges of neighbours clip alike */
			if (da >= 0)
				lerp(&out[m++], a, b, da / (da - db));
			else
				lerp(&out[m++], b, a, db / (db - da));
		}
	}
	return m;
}

int t3d_clip_polygon(const t3d_cvert *in, int n, t3d_cvert *out)
{
	unsigned all_or = 0, all_and = 0x3f;
	t3d_cvert tmp[T3D_CLIP_MAX_VERTS];

	if (n < 3 || n > 4)
		return 0;
	for (int i = 0; i < n; i++) {
		unsigned c = t3d_clip_code(in[i].clip);
		all_or |= c;
		all_and &= c;
	}
	if (all_and)
		return 0; /* wholly outside one plane */
	memcpy(out, in, (size_t)n * sizeof(*in));
	for (int k = 0; k < 6 && n > 0; k++) {
		if (!(all_or & (1u << k)))
			continue;
		n = clip_plane(out, n, tmp, k);
		memcpy(out, tmp, (size_t)n * sizeof(*out));
	}
	return n >= 3 ? n : 0;
}

bool t3d_clip_line(t3d_cvert *a, t3d_cvert *b)
{
	unsigned ca = t3d_clip_code(a->clip), cb = t3d_clip_code(b->clip);
	double t0 = 0, t1 = 1;

	if (ca & cb)
		return false;
	if (!(ca | cb))
		return true;
	for (int k = 0; k < 6; k++) {
		double da = plane_dist(a->clip, k), db = plane_dist(b->clip, k);

		if (da < 0 && db < 0)
			return false;
		if (da < 0) {
			double t = da / (da - db);
			if (t > t0)
				t0 = t;
		} else if (db < 0) {
			double t = da / (da - db);
			if (t < t1)
				t1 = t;
		}
	}
	if (t0 > t1)
		return false;
	t3d_cvert na, nb;
	lerp(&na, a, b, t0);
	lerp(&nb, a, b, t1);
	*a = na;
	*b = nb;
	return true;
}

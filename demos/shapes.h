/*
 * Closed meshes shared by the multi-pass demos (shadows, CSG,
 * transparency, figure1): vertices shared between faces (the shadow
 * volume's silhouette is found from shared edges), triangles
 * counter-clockwise seen from outside, and how to draw them lit; and
 * the floor and quads several demos draw.
 */
#ifndef SHAPES_H
#define SHAPES_H

#include "titan3d.h"

typedef struct mesh {
	int nv, nt;
	double (*v)[3];
	int (*t)[3];
	double centre[3]; /* smooth normals point away from it */
	bool smooth;      /* per-vertex normals (spheres, cylinder sides) */
} mesh;

/* an axis-aligned box x0..x1, y0..y1, z0..z1 */
mesh *mesh_box(double x0, double x1, double y0, double y1, double z0,
	       double z1);
/* a sphere as a latitude-longitude polyhedron */
mesh *mesh_sphere(double cx, double cy, double cz, double r, int nlat,
		  int nlon);
/* a cylinder about the z axis through (cx, cy), z0..z1, n sides */
mesh *mesh_cylinder(double cx, double cy, double r, double z0, double z1,
		    int n);
void mesh_free(mesh *m);
/* the triangles with normals (flat: the face's; smooth: from the
 * centre, radially in x, y for a cylinder's sides) */
void mesh_draw(t3d_context *c, const mesh *m);
/* the shadow volume of the mesh for the light being drawn */
void mesh_shadow(t3d_context *c, const mesh *m, double extent);
/* a w x h grid of quads over x0..x1, y0..y1 at height z, colours a and b
 * in a checkerboard, normal +z */
void floor_draw(t3d_context *c, double x0, double x1, double y0, double y1,
		double z, int n, const double a[3], const double b[3]);
/* a quad of corners p (counter-clockwise) with the whole texture on it,
 * texture coordinates 0..0.999 from p[0] */
void texture_quad(t3d_context *c, const double p[4][3]);
/* an upright quad in the plane y = 0, x0..x1, z0..z1 (the glass panes) */
void pane_quad(t3d_context *c, double x0, double x1, double z0, double z1);

#endif

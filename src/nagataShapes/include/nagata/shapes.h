/*
 * nagata/shapes.h - analytical surfaces (libnagataShapes): triangulations of
 * a sphere, a cylinder and a box with their exact normals, for the core's
 * tests, the benchmark and the tutorials' rigid tools.  Not part of the core:
 * memory exhaustion aborts.
 */
#ifndef NAGATA_SHAPES_H
#define NAGATA_SHAPES_H

#include <stddef.h>

#include "nagata/nagata.h"

typedef struct ng_shape
{
    size_t n_points, n_triangles;
    double *points;
    ng_index *triangles;
    double *normals;    /* exact unit normals, where the shape has them */
} ng_shape;

void ng_shape_free(ng_shape *m);

/* Icosahedron refined `level` times (20*4^level triangles), points on the
 * sphere of radius R about the origin, outward orientation. */
ng_shape ng_shape_sphere(int level, double radius);

/* Cylinder of radius R about the z axis, n_theta segments of the angle range
 * [theta0, theta0 + span] (a full circle when span = 2 pi: closed seam),
 * n_z rows of height dz from z = 0; each quad split along one diagonal;
 * normals point away from the axis (outward) unless inward is set. */
ng_shape ng_shape_cylinder(int n_theta, int n_z, double radius, double theta0,
                             double span, double dz, int inward);

/* Closed axis-aligned box [0,a]x[0,b]x[0,c], each face an n x n grid split in
 * two triangles per cell, outward. */
ng_shape ng_shape_box(int n, double a, double b, double c);

/* Irregular meshes: points moved along the exact surface by up to `jitter`
 * of the local spacing in each direction, uniform from `seed`; points on an
 * open boundary move along it only; a move that would leave a triangle with
 * less than a quarter of its area is drawn again.  Normals stay exact. */
void ng_shape_jitter_sphere(ng_shape *m, double radius, double jitter,
                            unsigned long long seed);
ng_shape ng_shape_cylinder_jittered(int n_theta, int n_z, double radius,
                                    double theta0, double span, double dz,
                                    int inward, double jitter,
                                    unsigned long long seed);

/* Torus about the z axis, tube centre radius big_r and tube radius small_r,
 * n_u x n_v quads split in two, outward, with the same jitter (0: regular). */
ng_shape ng_shape_torus(int n_u, int n_v, double big_r, double small_r,
                        double jitter, unsigned long long seed);

/* Wrap a test mesh as core input. */
ng_surface_input ng_shape_input(const ng_shape *m);

/* Uniform random number in [a, b) from a small, seeded generator. */
double ng_shape_random(unsigned long long *state, double a, double b);

#endif

/*
 * meshes.h - analytical test surfaces for the core's tests and benchmark:
 * triangulations of a sphere, a cylinder and planar/creased shapes, with
 * their exact normals.
 */
#ifndef NAGATA_TEST_MESHES_H
#define NAGATA_TEST_MESHES_H

#include <stddef.h>

#include "nagata/nagata.h"

typedef struct test_mesh
{
    size_t n_points, n_triangles;
    double *points;
    ng_index *triangles;
    double *normals;    /* exact unit normals, where the shape has them */
} test_mesh;

void test_mesh_free(test_mesh *m);

/* Icosahedron refined `level` times (20*4^level triangles), points on the
 * sphere of radius R about the origin, outward orientation. */
test_mesh test_mesh_sphere(int level, double radius);

/* Cylinder of radius R about the z axis, n_theta segments of the angle range
 * [theta0, theta0 + span] (a full circle when span = 2 pi: closed seam),
 * n_z rows of height dz from z = 0; each quad split along one diagonal;
 * normals point away from the axis (outward) unless inward is set. */
test_mesh test_mesh_cylinder(int n_theta, int n_z, double radius, double theta0,
                             double span, double dz, int inward);

/* Closed axis-aligned box [0,a]x[0,b]x[0,c], each face an n x n grid split in
 * two triangles per cell, outward. */
test_mesh test_mesh_box(int n, double a, double b, double c);

/* Wrap a test mesh as core input. */
ng_surface_input test_mesh_input(const test_mesh *m);

/* Build with the given model, weighting and config defaults otherwise;
 * aborts the test (cmocka fail) on error. */
ng_surface *test_mesh_build(const test_mesh *m, ng_surface_model model,
                            ng_normal_weighting normals);

/* Uniform random number in [a, b) from a small, seeded generator. */
double test_random(unsigned long long *state, double a, double b);

#endif

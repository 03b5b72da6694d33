/*
 * tests.h - the core's test groups (cmocka), run by main.c.
 */
#ifndef NAGATA_TESTS_H
#define NAGATA_TESTS_H

#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>

#include <cmocka.h>

#include "nagata/nagata.h"
#include "nagata/shapes.h"

/* Build a shape with the given model and weighting, defaults otherwise; a
 * failed build fails the test. */
ng_surface *test_build(const ng_shape *m, ng_surface_model model,
                       ng_normal_weighting normals);

/* Signed distance of x to the exact sphere (about the origin) and cylinder
 * (about the z axis) of radius r, positive outside. */
double test_sphere_gap(const double x[3], double r);
double test_cylinder_gap(const double x[3], double r);

/* Largest |gap| over an n x n sample of every patch of s: the surface's
 * interpolation error against the exact shape. */
double test_max_error(const ng_surface *s, double (*gap)(const double[3], double),
                      double r, int n);

int run_surface_tests(void);
int run_patch_tests(void);
int run_convergence_tests(void);
int run_project_tests(void);
int run_hardcase_tests(void);
int run_contact_tests(void);
int run_body_tests(void);
int run_normals_tests(void);

/* Figures a test measured, printed as "# name: value" lines (TAP comments),
 * so tests/Alltest and a reader see them. */
#define REPORT(...) (printf("# " __VA_ARGS__), printf("\n"), fflush(stdout))

#define TEST_PI 3.14159265358979323846

static inline double dot3(const double a[3], const double b[3])
{
    return a[0]*b[0] + a[1]*b[1] + a[2]*b[2];
}

static inline double norm3(const double a[3])
{
    return sqrt(dot3(a, a));
}

static inline double dist3(const double a[3], const double b[3])
{
    double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    return norm3(d);
}

#endif

/*
 * nagataShape - write an analytical test surface (libnagataShapes) as an OBJ
 * file with its exact vertex normals (vn), for cases and studies that need a
 * tool mesh that is not the tutorials' own: irregular cylinders, spheres and
 * tori, vertices on the exact surface.
 *
 * Usage
 *     nagataShape cylinder N_THETA N_Z RADIUS THETA0 SPAN DZ [options] > f.obj
 *     nagataShape sphere LEVEL RADIUS [options] > f.obj
 *     nagataShape torus N_U N_V BIG_R SMALL_R [options] > f.obj
 *   angles in degrees; options:
 *     -jitter J   move every point along the surface by up to J of the
 *                 spacing (default 0: regular)
 *     -seed S     random seed of the jitter (default 1)
 *     -inward     cylinder normals towards the axis
 *     -scale F    multiply every coordinate by F (default 1)
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nagata/shapes.h"

#define PI 3.14159265358979323846

static void usage(void)
{
    fprintf(stderr,
            "usage: nagataShape cylinder N_THETA N_Z RADIUS THETA0_DEG SPAN_DEG DZ [options]\n"
            "       nagataShape sphere LEVEL RADIUS [options]\n"
            "       nagataShape torus N_U N_V BIG_R SMALL_R [options]\n"
            "options: -jitter J (0) -seed S (1) -inward -scale F (1)\n");
    exit(1);
}

static double number(const char *text, const char *what)
{
    char *end;
    double x = strtod(text, &end);
    if (end == text || *end)
    {
        fprintf(stderr, "nagataShape: %s: '%s' is not a number\n", what, text);
        exit(1);
    }
    return x;
}

int main(int argc, char **argv)
{
    if (argc < 2)
    {
        usage();
    }
    const char *kind = argv[1];
    int n_args = !strcmp(kind, "cylinder") ? 6 : !strcmp(kind, "sphere") ? 2
               : !strcmp(kind, "torus") ? 4 : -1;
    if (n_args < 0 || argc < 2 + n_args)
    {
        usage();
    }
    double a[6];
    for (int i = 0; i < n_args; ++i)
    {
        a[i] = number(argv[2 + i], "argument");
    }
    double jitter = 0, scale = 1;
    unsigned long long seed = 1;
    int inward = 0;
    for (int i = 2 + n_args; i < argc; ++i)
    {
        if (!strcmp(argv[i], "-inward")) inward = 1;
        else if (i + 1 < argc && !strcmp(argv[i], "-jitter")) jitter = number(argv[++i], "-jitter");
        else if (i + 1 < argc && !strcmp(argv[i], "-seed")) seed = (unsigned long long)number(argv[++i], "-seed");
        else if (i + 1 < argc && !strcmp(argv[i], "-scale")) scale = number(argv[++i], "-scale");
        else usage();
    }
    ng_shape m;
    if (!strcmp(kind, "cylinder"))
    {
        m = ng_shape_cylinder_jittered((int)a[0], (int)a[1], a[2], a[3]*PI/180,
                                       a[4]*PI/180, a[5], inward, jitter, seed);
    }
    else if (!strcmp(kind, "sphere"))
    {
        m = ng_shape_sphere((int)a[0], a[1]);
        if (jitter > 0)
        {
            ng_shape_jitter_sphere(&m, a[1], jitter, seed);
        }
    }
    else
    {
        m = ng_shape_torus((int)a[0], (int)a[1], a[2], a[3], jitter, seed);
    }
    printf("# nagataShape");
    for (int i = 1; i < argc; ++i)
    {
        printf(" %s", argv[i]);
    }
    printf("\n# %zu points, %zu triangles\n", m.n_points, m.n_triangles);
    for (size_t i = 0; i < m.n_points; ++i)
    {
        const double *x = m.points + 3*i;
        printf("v %.17g %.17g %.17g\n", scale*x[0], scale*x[1], scale*x[2]);
    }
    for (size_t i = 0; i < m.n_points; ++i)
    {
        const double *n = m.normals + 3*i;
        printf("vn %.17g %.17g %.17g\n", n[0], n[1], n[2]);
    }
    for (size_t t = 0; t < m.n_triangles; ++t)
    {
        const ng_index *v = m.triangles + 3*t;
        printf("f %d//%d %d//%d %d//%d\n", v[0] + 1, v[0] + 1, v[1] + 1, v[1] + 1,
               v[2] + 1, v[2] + 1);
    }
    ng_shape_free(&m);
    return 0;
}

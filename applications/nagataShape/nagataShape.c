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
 *   angles in degrees.  The shapes: the cylinder about the z axis, its
 *   N_Z rows of height DZ from z = 0 up, N_THETA facets from THETA0 (from
 *   the x axis towards y) over SPAN; the sphere (an icosahedron refined
 *   LEVEL times) and the torus (about the z axis, in the xy plane) about
 *   the origin.  Normals (vn, exact) point outward: away from the axis,
 *   the centre, the tube's centre line; -inward turns the cylinder's.
 *   Options:
 *     -jitter J   move every point along the surface by up to J of the
 *                 spacing (default 0: regular)
 *     -seed S     random seed of the jitter (default 1)
 *     -inward     cylinder normals towards the axis
 *     -scale F    multiply every coordinate by F (default 1), first
 *     -rotate AX AY AZ DEG
 *                 turn by DEG degrees about the axis (AX AY AZ) through
 *                 the origin, right-handed, after -scale (normals too)
 *     -translate X Y Z
 *                 move by (X Y Z), last
 */
#include <math.h>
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
            "options: -jitter J (0) -seed S (1) -inward -scale F (1)\n"
            "         -rotate AX AY AZ DEG (about the axis through the origin)\n"
            "         -translate X Y Z (last)\n");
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
    double jitter = 0, scale = 1, axis[3] = {0, 0, 1}, angle = 0, shift[3] = {0, 0, 0};
    unsigned long long seed = 1;
    int inward = 0;
    for (int i = 2 + n_args; i < argc; ++i)
    {
        if (!strcmp(argv[i], "-inward")) inward = 1;
        else if (i + 1 < argc && !strcmp(argv[i], "-jitter")) jitter = number(argv[++i], "-jitter");
        else if (i + 1 < argc && !strcmp(argv[i], "-seed")) seed = (unsigned long long)number(argv[++i], "-seed");
        else if (i + 1 < argc && !strcmp(argv[i], "-scale")) scale = number(argv[++i], "-scale");
        else if (i + 4 < argc && !strcmp(argv[i], "-rotate"))
        {
            for (int k = 0; k < 3; ++k) axis[k] = number(argv[++i], "-rotate axis");
            angle = number(argv[++i], "-rotate angle")*PI/180;
        }
        else if (i + 3 < argc && !strcmp(argv[i], "-translate"))
        {
            for (int k = 0; k < 3; ++k) shift[k] = number(argv[++i], "-translate");
        }
        else usage();
    }
    double len = sqrt(axis[0]*axis[0] + axis[1]*axis[1] + axis[2]*axis[2]);
    if (!(len > 0))
    {
        fprintf(stderr, "nagataShape: -rotate: the axis (%g %g %g) is zero\n", axis[0], axis[1], axis[2]);
        return 1;
    }
    /* Rodrigues: R = cos I + sin [u]x + (1 - cos) u u^T */
    double u[3] = {axis[0]/len, axis[1]/len, axis[2]/len}, R[3][3];
    double c = cos(angle), sn = sin(angle);
    const double ux[3][3] = {{0, -u[2], u[1]}, {u[2], 0, -u[0]}, {-u[1], u[0], 0}};
    for (int r = 0; r < 3; ++r)
    {
        for (int k = 0; k < 3; ++k)
        {
            R[r][k] = (r == k ? c : 0) + sn*ux[r][k] + (1 - c)*u[r]*u[k];
        }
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
        double y[3];
        for (int r = 0; r < 3; ++r)
        {
            y[r] = scale*(R[r][0]*x[0] + R[r][1]*x[1] + R[r][2]*x[2]) + shift[r];
        }
        printf("v %.17g %.17g %.17g\n", y[0], y[1], y[2]);
    }
    for (size_t i = 0; i < m.n_points; ++i)
    {
        const double *n = m.normals + 3*i;
        double y[3];
        for (int r = 0; r < 3; ++r)
        {
            y[r] = R[r][0]*n[0] + R[r][1]*n[1] + R[r][2]*n[2];
        }
        printf("vn %.17g %.17g %.17g\n", y[0], y[1], y[2]);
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

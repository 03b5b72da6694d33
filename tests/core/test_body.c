/*
 * test_body.c - the body's side of the gap (body.h): face-centre offsets to
 * the smoothed boundary against analytic arcs, cylinders and spheres.
 */
#include <stdlib.h>
#include <string.h>

#include "tests.h"
#include "nagata/body.h"

/* A structured quad grid: n_u x n_v faces, points (n_u + 1) x (n_v + 1)
 * placed by place(u, v) for u, v in [0, 1], faces counter-clockwise in
 * (u, v) (outward when place's du x dv is). */
typedef struct grid
{
    size_t n_u, n_v;
    double *points;
    ng_index *start, *corners;
    ng_body_faces faces;
} grid;

static grid make_grid(size_t n_u, size_t n_v,
                      void (*place)(double u, double v, const void *, double x[3]),
                      const void *shape)
{
    grid g = {n_u, n_v, NULL, NULL, NULL, {0}};
    size_t np = (n_u + 1)*(n_v + 1), nf = n_u*n_v;
    g.points = malloc(3*np*sizeof *g.points);
    g.start = malloc((nf + 1)*sizeof *g.start);
    g.corners = malloc(4*nf*sizeof *g.corners);
    for (size_t j = 0; j <= n_v; ++j)
    {
        for (size_t i = 0; i <= n_u; ++i)
        {
            place((double)i/n_u, (double)j/n_v, shape, g.points + 3*(j*(n_u + 1) + i));
        }
    }
    for (size_t j = 0; j < n_v; ++j)
    {
        for (size_t i = 0; i < n_u; ++i)
        {
            size_t f = j*n_u + i, p = j*(n_u + 1) + i;
            g.start[f] = (ng_index)(4*f);
            ng_index *c = g.corners + 4*f;
            c[0] = (ng_index)p;
            c[1] = (ng_index)(p + 1);
            c[2] = (ng_index)(p + n_u + 2);
            c[3] = (ng_index)(p + n_u + 1);
        }
    }
    g.start[nf] = (ng_index)(4*nf);
    g.faces = (ng_body_faces){np, g.points, nf, g.start, g.corners};
    return g;
}

static void free_grid(grid *g)
{
    free(g->points);
    free(g->start);
    free(g->corners);
}

/* Centre of face f: corner mean plus its offset. */
static void smoothed_centre(const grid *g, const double *offsets, size_t f,
                            double x[3])
{
    memcpy(x, offsets + 3*f, 3*sizeof *x);
    for (int k = 0; k < 4; ++k)
    {
        const double *p = g->points + 3*g->corners[4*f + k];
        for (int c = 0; c < 3; ++c)
        {
            x[c] += 0.25*p[c];
        }
    }
}

/* The paper's 5.2 contactor bottom: an arc of the cylinder of radius R
 * about z over `span` (u), length 2 along z (v); outward is away from the
 * axis (u counter-clockwise seen from +z, v along +z).  Irregular: each interior point
 * moved along the arc by up to jitter of its spacing. */
typedef struct arc_shape
{
    double radius, span, jitter;
    unsigned long long skew;    /* 1: the jitter differs from row to row */
    unsigned long long seed;
    size_t n_u;
} arc_shape;

static void place_arc(double u, double v, const void *shape, double x[3])
{
    const arc_shape *a = shape;
    double du = 0;
    if (a->jitter > 0 && u > 0 && u < 1)
    {
        unsigned long long state = a->seed + (unsigned long long)(1e6*u) * 7919
                                 + (unsigned long long)(1e6*v) * 104729*a->skew;
        du = ng_shape_random(&state, -a->jitter, a->jitter)/a->n_u;
    }
    double t = a->span*(u + du - 0.5) - TEST_PI/2;
    x[0] = a->radius*cos(t);
    x[1] = a->radius*sin(t);
    x[2] = 2*v;
}

/* Largest |r - R|/R of the smoothed face centres of an arc grid. */
static double arc_centre_error(const arc_shape *a, size_t n_v, int open_fix,
                               double *flat_error)
{
    grid g = make_grid(a->n_u, n_v, place_arc, a);
    double *normals = malloc(3*g.faces.n_points*sizeof *normals);
    double *offsets = malloc(3*g.faces.n_faces*sizeof *offsets);
    if (open_fix)
    {
        assert_int_equal(ng_body_offsets(&g.faces, 60, NULL, normals, offsets), NG_OK);
    }
    else
    {
        assert_int_equal(ng_body_normal_sums(&g.faces, normals), NG_OK);
        for (size_t v = 0; v < g.faces.n_points; ++v)
        {
            double *n = normals + 3*v;
            double l = norm3(n);
            n[0] /= l;
            n[1] /= l;
            n[2] /= l;
        }
        assert_int_equal(ng_body_surface_offsets(&g.faces, normals, 60, NULL, offsets),
                         NG_OK);
    }
    double err = 0, flat = 0;
    for (size_t f = 0; f < g.faces.n_faces; ++f)
    {
        double x[3], zero[3] = {0, 0, 0};
        smoothed_centre(&g, offsets, f, x);
        err = fmax(err, fabs(hypot(x[0], x[1]) - a->radius)/a->radius);
        memcpy(offsets + 3*f, zero, sizeof zero);
        smoothed_centre(&g, offsets, f, x);
        flat = fmax(flat, fabs(hypot(x[0], x[1]) - a->radius)/a->radius);
    }
    if (flat_error)
    {
        *flat_error = flat;
    }
    free(normals);
    free(offsets);
    free_grid(&g);
    return err;
}

/* On a regular arc the smoothed centre is the midpoint of Nagata's
 * parabolic edge, whose radial error is (cos(t/2) + sec(t/2))/2 - 1 of R
 * for a facet angle t: the body's faces at every position, the open
 * boundary's included, once its normals are corrected. */
static void test_arc_centres_exact(void **state)
{
    (void)state;
    arc_shape a = {3.01, 39*TEST_PI/180, 0, 0, 0, 5};
    double flat;
    double err = arc_centre_error(&a, 5, 1, &flat);
    double t = a.span/a.n_u;
    double nagata = (cos(t/2) + 1/cos(t/2))/2 - 1;
    REPORT("arc, 5 faces over 39 deg: centre error %.3e R (Nagata edge %.3e R, flat %.3e R)",
           err, nagata, flat);
    assert_true(fabs(err - nagata) < 1e-12);
    assert_true(fabs(flat - (1 - cos(t/2))) < 1e-12);

    /* one face wide along z: the 2D patch (a row of faces over the empty
     * direction) gives the same */
    assert_true(fabs(arc_centre_error(&a, 1, 1, NULL) - nagata) < 1e-12);
}

/* Without the open-boundary correction the edge faces see the one-sided
 * normal, half a face's turn off: their centre error is of the order of the
 * flat chord's sagitta, not Nagata's. */
static void test_open_boundary_matters(void **state)
{
    (void)state;
    arc_shape a = {3.01, 39*TEST_PI/180, 0, 0, 0, 5};
    double err = arc_centre_error(&a, 5, 0, NULL);
    double t = a.span/a.n_u;
    REPORT("arc, one-sided open normals: centre error %.3e R", err);
    assert_true(err > 0.1*(1 - cos(t/2)));
}

/* Irregular arcs (interior points moved along the arc by up to 0.3 of the
 * spacing, three seeds): the error stays a small part of the flat
 * sagitta and converges under refinement. */
static void test_irregular_arc_converges(void **state)
{
    (void)state;
    for (unsigned long long seed = 1; seed <= 3; ++seed)
    {
        double prev = 0;
        for (size_t n = 5; n <= 20; n *= 2)
        {
            arc_shape a = {3.01, 39*TEST_PI/180, 0.3, 0, seed, n};
            double flat;
            double err = arc_centre_error(&a, 4, 1, &flat);
            REPORT("irregular arc seed %llu, %zu faces: centre error %.3e R, flat %.3e R",
                   seed, n, err, flat);
            assert_true(err < 0.01*flat);
            if (prev > 0)
            {
                assert_true(prev/err > 3);
            }
            prev = err;
        }
    }
}

/* Rows jittered independently: skewed, non-planar quads.  The Nagata quad
 * interpolates the edges; the twist of a skewed face is not an edge
 * property, so its centre keeps a few per cent of the flat sagitta. */
static void test_skewed_arc(void **state)
{
    (void)state;
    for (unsigned long long seed = 1; seed <= 3; ++seed)
    {
        arc_shape a = {3.01, 39*TEST_PI/180, 0.3, 1, seed, 5};
        double flat;
        double err = arc_centre_error(&a, 5, 1, &flat);
        REPORT("skewed arc seed %llu, 5 faces: centre error %.3e R, flat %.3e R",
               seed, err, flat);
        assert_true(err < 0.15*flat);
    }
}

/* Triangles: the smoothed centre is the Nagata triangle's centroid,
 * (eta, zeta) = (2/3, 1/3), as the core's own patch gives it with the same
 * normals. */
static void test_triangle_centre_is_nagata(void **state)
{
    (void)state;
    ng_shape m = ng_shape_sphere(2, 1.5);
    ng_surface_input in = ng_shape_input(&m);
    in.point_normals = m.normals;
    ng_surface_config cfg = ng_surface_config_default();
    cfg.normals = NG_NORMALS_SUPPLIED;
    ng_surface *s = NULL;
    assert_int_equal(ng_surface_build(&in, &cfg, &s, NULL), NG_OK);
    ng_index *start = malloc((m.n_triangles + 1)*sizeof *start);
    for (size_t t = 0; t <= m.n_triangles; ++t)
    {
        start[t] = (ng_index)(3*t);
    }
    ng_body_faces b = {m.n_points, m.points, m.n_triangles, start, m.triangles};
    double *offsets = malloc(3*m.n_triangles*sizeof *offsets);
    assert_int_equal(ng_body_surface_offsets(&b, m.normals, 60, NULL, offsets), NG_OK);
    double worst = 0;
    for (size_t t = 0; t < m.n_triangles; ++t)
    {
        double x[3], y[3];
        ng_patch_point(s, (ng_index)t, 2.0/3, 1.0/3, x);
        for (int c = 0; c < 3; ++c)
        {
            y[c] = offsets[3*t + c];
            for (int k = 0; k < 3; ++k)
            {
                y[c] += m.points[3*m.triangles[3*t + k] + c]/3;
            }
        }
        worst = fmax(worst, dist3(x, y));
    }
    REPORT("sphere, %zu triangles: smoothed centre vs Nagata patch %.3e", m.n_triangles, worst);
    assert_true(worst < 1e-14);
    free(offsets);
    free(start);
    ng_surface_destroy(s);
    ng_shape_free(&m);
}

/* Two flat quads folded at 90 degrees (a corner of the body inside one
 * patch): sharper than the feature angle, so each face keeps its own
 * normals and stays flat; above 90 degrees the fold is rounded. */
static void test_crease_keeps_faces_flat(void **state)
{
    (void)state;
    const double pts[] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0,
                          1, 0, -1, 1, 1, -1};
    const ng_index start[] = {0, 4, 8};
    const ng_index corners[] = {0, 1, 2, 3, 1, 4, 5, 2};
    ng_body_faces b = {6, pts, 2, start, corners};
    double offsets[6];
    assert_int_equal(ng_body_offsets(&b, 60, NULL, NULL, offsets), NG_OK);
    double crease = norm3(offsets) + norm3(offsets + 3);
    assert_int_equal(ng_body_offsets(&b, 120, NULL, NULL, offsets), NG_OK);
    double rounded = norm3(offsets);
    REPORT("90-degree fold: offsets %.3e with featureAngle 60, %.3e with 120",
           crease, rounded);
    assert_true(crease < 1e-15);
    assert_true(rounded > 0.01);
}

/* A processor may hold no face of the patch: nothing to do, no error; a
 * face of two corners is refused. */
static void test_empty_and_invalid(void **state)
{
    (void)state;
    const ng_index start[] = {0, 2};
    const ng_index corners[] = {0, 1};
    const double pts[] = {0, 0, 0, 1, 0, 0};
    ng_body_faces none = {0, NULL, 0, start, NULL};
    assert_int_equal(ng_body_offsets(&none, 60, NULL, NULL, NULL), NG_OK);
    ng_body_faces line = {2, pts, 1, start, corners};
    double offsets[3];
    assert_int_equal(ng_body_offsets(&line, 60, NULL, NULL, offsets), NG_ERR_INVALID);
    const double bad[] = {0, 0, 0, 1, 0, 0, NAN, 1, 0};
    const ng_index tri[] = {0, 1, 2};
    const ng_index tri_start[] = {0, 3};
    ng_body_faces nan = {3, bad, 1, tri_start, tri};
    assert_int_equal(ng_body_offsets(&nan, 60, NULL, NULL, offsets), NG_ERR_NONFINITE);
}

int run_body_tests(void)
{
    const struct CMUnitTest tests[] =
    {
        cmocka_unit_test(test_arc_centres_exact),
        cmocka_unit_test(test_open_boundary_matters),
        cmocka_unit_test(test_irregular_arc_converges),
        cmocka_unit_test(test_skewed_arc),
        cmocka_unit_test(test_triangle_centre_is_nagata),
        cmocka_unit_test(test_crease_keeps_faces_flat),
        cmocka_unit_test(test_empty_and_invalid),
    };
    return cmocka_run_group_tests_name("body", tests, NULL, NULL);
}

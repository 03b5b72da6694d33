/*
 * test_surface.c - validation of the caller's surface: each bad input gives
 * its status and names the first bad item; good input builds with the
 * expected edge, boundary and crease counts.
 */
#include <stdlib.h>
#include <string.h>

#include "tests.h"

/* Two triangles forming the unit square in z = 0, plus room to break it. */
static double square_points[5*3] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 2, 2, 2};
static const ng_index square_tris[2*3] = {0, 1, 2, 0, 2, 3};

static ng_status build_status(const double *points, size_t np, const ng_index *tris,
                              size_t nt, long *bad)
{
    ng_surface_input in = {np, points, nt, tris, NULL};
    ng_surface *s = (ng_surface *)0x1;
    ng_surface_info info;
    ng_status st = ng_surface_build(&in, NULL, &s, &info);
    assert_int_equal(st, info.status);
    if (st != NG_OK)
    {
        assert_null(s);
    }
    ng_surface_destroy(s);
    *bad = info.bad_item;
    return st;
}

static void test_valid_square(void **state)
{
    (void)state;
    ng_surface_input in = {4, square_points, 2, square_tris, NULL};
    ng_surface *s = NULL;
    ng_surface_info info;
    assert_int_equal(ng_surface_build(&in, NULL, &s, &info), NG_OK);
    assert_int_equal(info.n_edges, 5);
    assert_int_equal(info.n_boundary_edges, 4);
    assert_int_equal(info.n_crease_edges, 0);
    assert_int_equal(info.bad_item, -1);
    assert_int_equal(ng_surface_neighbour(s, 0, 2, NULL), 1);
    assert_int_equal(ng_surface_neighbour(s, 0, 0, NULL), -1);
    ng_surface_destroy(s);
}

static void test_nonfinite_point(void **state)
{
    (void)state;
    double p[12];
    memcpy(p, square_points, sizeof p);
    p[7] = NAN; /* point 2, y */
    long bad;
    assert_int_equal(build_status(p, 4, square_tris, 2, &bad), NG_ERR_NONFINITE);
    assert_int_equal(bad, 2);
    p[7] = INFINITY;
    assert_int_equal(build_status(p, 4, square_tris, 2, &bad), NG_ERR_NONFINITE);
    assert_int_equal(bad, 2);
}

static void test_index_out_of_range(void **state)
{
    (void)state;
    ng_index t[6] = {0, 1, 2, 0, 2, 4};
    long bad;
    assert_int_equal(build_status(square_points, 4, t, 2, &bad), NG_ERR_INDEX);
    assert_int_equal(bad, 1);
    t[5] = -1;
    assert_int_equal(build_status(square_points, 4, t, 2, &bad), NG_ERR_INDEX);
    assert_int_equal(bad, 1);
}

static void test_zero_area(void **state)
{
    (void)state;
    /* triangle 1 collinear: points 0, 1 and (2,0,0) */
    double p[15] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 2, 0, 0};
    ng_index t[6] = {0, 1, 2, 0, 1, 4};
    long bad;
    assert_int_equal(build_status(p, 5, t, 2, &bad), NG_ERR_ZERO_AREA);
    assert_int_equal(bad, 1);
    ng_index rep[6] = {0, 1, 2, 0, 2, 2}; /* repeated index */
    assert_int_equal(build_status(p, 5, rep, 2, &bad), NG_ERR_ZERO_AREA);
    assert_int_equal(bad, 1);
}

static void test_sliver_is_accepted(void **state)
{
    (void)state;
    /* aspect ratio 1e-8: thin, not zero; on either side of the zero-area
     * tolerance 1e-12 of (longest edge)^2: 1e-11 is accepted, 1e-13 not */
    double p[9] = {0, 0, 0, 1, 0, 0, 0.5, 1e-8, 0};
    ng_index t[3] = {0, 1, 2};
    long bad;
    assert_int_equal(build_status(p, 3, t, 1, &bad), NG_OK);
    p[7] = 1e-11;
    assert_int_equal(build_status(p, 3, t, 1, &bad), NG_OK);
    p[7] = 1e-13;
    assert_int_equal(build_status(p, 3, t, 1, &bad), NG_ERR_ZERO_AREA);
}

static void test_unused_point(void **state)
{
    (void)state;
    long bad;
    assert_int_equal(build_status(square_points, 5, square_tris, 2, &bad),
                     NG_ERR_UNUSED_POINT);
    assert_int_equal(bad, 4);
}

static void test_nonmanifold(void **state)
{
    (void)state;
    ng_index t[9] = {0, 1, 2, 0, 2, 3, 2, 0, 4}; /* edge 0-2 three times */
    long bad;
    assert_int_equal(build_status(square_points, 5, t, 3, &bad), NG_ERR_NONMANIFOLD);
    assert_int_equal(bad, 2);
}

static void test_orientation(void **state)
{
    (void)state;
    ng_index t[6] = {0, 1, 2, 0, 3, 2}; /* second triangle reversed */
    long bad;
    assert_int_equal(build_status(square_points, 4, t, 2, &bad), NG_ERR_ORIENTATION);
    assert_int_equal(bad, 1);
}

static void test_duplicate(void **state)
{
    (void)state;
    /* triangle 2 repeats triangle 0, in the same and in reversed order */
    ng_index same[9] = {0, 1, 2, 0, 2, 3, 1, 2, 0};
    ng_index reversed[9] = {0, 1, 2, 0, 2, 3, 2, 1, 0};
    ng_index *cases[2] = {same, reversed};
    for (int c = 0; c < 2; ++c)
    {
        ng_surface_input in = {4, square_points, 3, cases[c], NULL};
        ng_surface *s = NULL;
        ng_surface_info info;
        assert_int_equal(ng_surface_build(&in, NULL, &s, &info), NG_ERR_DUPLICATE);
        assert_int_equal(info.bad_item, 2);
        assert_int_equal(info.other_item, 0);
    }
}

/* The cylinder strip with triangles 3, 8 and 9 reversed (as CAD exports
 * sometimes write them): with orient_consistently it builds, 3 triangles
 * flipped, and every projection equals the clean surface's (a Nagata patch
 * does not depend on the order of its corners); without, it fails naming
 * triangle 3's piece.  With more than half the area reversed, the reversed
 * orientation wins: the three others flip and the gap changes sign. */
static void test_orient_consistently(void **state)
{
    (void)state;
    ng_shape m = ng_shape_cylinder(8, 2, 1.0, 0, 1.5, 0.5, 1);
    ng_surface *clean = test_build(&m, NG_MODEL_NAGATA, ng_surface_config_default().normals);
    ng_index *tris = malloc(3*m.n_triangles*sizeof *tris);
    memcpy(tris, m.triangles, 3*m.n_triangles*sizeof *tris);
    const size_t reversed[3] = {3, 8, 9};
    for (int r = 0; r < 3; ++r)
    {
        ng_index x = tris[3*reversed[r] + 1];
        tris[3*reversed[r] + 1] = tris[3*reversed[r] + 2];
        tris[3*reversed[r] + 2] = x;
    }
    ng_surface_input in = {m.n_points, m.points, m.n_triangles, tris, NULL};
    ng_surface_config cfg = ng_surface_config_default();
    ng_surface *s = NULL;
    ng_surface_info info;
    assert_int_equal(ng_surface_build(&in, &cfg, &s, &info), NG_ERR_ORIENTATION);
    assert_true(info.bad_item >= 0 && info.other_item >= 0);
    cfg.orient_consistently = 1;
    assert_int_equal(ng_surface_build(&in, &cfg, &s, &info), NG_OK);
    assert_int_equal(info.n_flipped_triangles, 3);
    unsigned long long seed = 7;
    double worst = 0;
    for (int i = 0; i < 2000; ++i)
    {
        double th = ng_shape_random(&seed, 0, 1.5), z = ng_shape_random(&seed, 0, 1);
        double r = ng_shape_random(&seed, 0.8, 1.2);
        double p[3] = {r*cos(th), r*sin(th), z};
        ng_projection a, b;
        ng_project_point(clean, p, HUGE_VAL, -1, NULL, &a);
        ng_project_point(s, p, HUGE_VAL, -1, NULL, &b);
        worst = fmax(worst, fabs(a.gap - b.gap));
        for (int k = 0; k < 3; ++k)
        {
            worst = fmax(worst, fabs(a.point[k] - b.point[k]));
            worst = fmax(worst, fabs(a.normal[k] - b.normal[k]));
        }
    }
    print_message("# reoriented cylinder strip: 3 triangles flipped, max difference"
                  " to the clean surface %.2e\n", worst);
    assert_true(worst < 1e-12);
    ng_surface_destroy(s);

    /* the majority wins: reverse all but triangles 3, 8 and 9 */
    for (size_t t = 0; t < m.n_triangles; ++t)
    {
        ng_index x = tris[3*t + 1];
        tris[3*t + 1] = tris[3*t + 2];
        tris[3*t + 2] = x;
    }
    assert_int_equal(ng_surface_build(&in, &cfg, &s, &info), NG_OK);
    assert_int_equal(info.n_flipped_triangles, 3);
    double p[3] = {0.9*cos(0.7), 0.9*sin(0.7), 0.5};
    ng_projection a, b;
    ng_project_point(clean, p, HUGE_VAL, -1, NULL, &a);
    ng_project_point(s, p, HUGE_VAL, -1, NULL, &b);
    assert_true(a.gap > 0.05 && fabs(a.gap + b.gap) < 1e-12);
    ng_surface_destroy(s);

    /* triangle 0 alone reversed: the search starts from it, yet it is the
     * minority and the one flipped */
    memcpy(tris, m.triangles, 3*m.n_triangles*sizeof *tris);
    ng_index x0 = tris[1];
    tris[1] = tris[2];
    tris[2] = x0;
    assert_int_equal(ng_surface_build(&in, &cfg, &s, &info), NG_OK);
    assert_int_equal(info.n_flipped_triangles, 1);
    ng_project_point(s, p, HUGE_VAL, -1, NULL, &b);
    assert_true(fabs(a.gap - b.gap) < 1e-12);
    ng_surface_destroy(s);
    free(tris);
    ng_surface_destroy(clean);
    ng_shape_free(&m);
}

/* A Moebius strip cannot be oriented: orient_consistently fails too. */
static void test_moebius_fails(void **state)
{
    (void)state;
    enum { N = 12 };
    double p[2*N*3];
    ng_index t[2*N*3];
    for (int i = 0; i < N; ++i)
    {
        double u = 2*acos(-1.0)*i/N, w = 0.3;
        for (int side = 0; side < 2; ++side)
        {
            double v = side ? w : -w;
            double *q = p + 3*(2*i + side);
            q[0] = (1 + v*cos(u/2))*cos(u);
            q[1] = (1 + v*cos(u/2))*sin(u);
            q[2] = v*sin(u/2);
        }
    }
    for (int i = 0; i < N; ++i)
    {
        /* the last quad joins column N-1 to column 0 with the sides swapped */
        ng_index a = 2*i, b = 2*i + 1;
        ng_index c = i + 1 < N ? 2*(i + 1) : 1, d = i + 1 < N ? 2*(i + 1) + 1 : 0;
        ng_index quad[6] = {a, c, d, a, d, b};
        memcpy(t + 6*i, quad, sizeof quad);
    }
    ng_surface_input in = {2*N, p, 2*N, t, NULL};
    ng_surface_config cfg = ng_surface_config_default();
    cfg.orient_consistently = 1;
    ng_surface *s = NULL;
    ng_surface_info info;
    assert_int_equal(ng_surface_build(&in, &cfg, &s, &info), NG_ERR_ORIENTATION);
    assert_null(s);
}

static void test_invalid_arguments(void **state)
{
    (void)state;
    ng_surface *s = NULL;
    ng_surface_input in = {4, square_points, 2, square_tris, NULL};
    ng_surface_config cfg = ng_surface_config_default();
    cfg.feature_angle = 190;
    assert_int_equal(ng_surface_build(&in, &cfg, &s, NULL), NG_ERR_INVALID);
    cfg = ng_surface_config_default();
    cfg.normals = NG_NORMALS_SUPPLIED; /* but no normals given */
    assert_int_equal(ng_surface_build(&in, &cfg, &s, NULL), NG_ERR_INVALID);
    assert_int_equal(ng_surface_build(NULL, NULL, &s, NULL), NG_ERR_INVALID);
    assert_null(s);
    /* more triangles than the hierarchy refers to: refused before the
     * arrays are read */
    ng_surface_input huge = {4, square_points, NG_MAX_TRIANGLES + 1, square_tris, NULL};
    ng_surface_info big;
    assert_int_equal(ng_surface_build(&huge, NULL, &s, &big), NG_ERR_TOO_LARGE);
    assert_int_equal(big.status, NG_ERR_TOO_LARGE);
    assert_null(s);
    double zero_normals[12] = {0};
    in.point_normals = zero_normals;
    ng_surface_info info;
    assert_int_equal(ng_surface_build(&in, &cfg, &s, &info), NG_ERR_DEGENERATE);
    assert_int_equal(info.bad_item, 0);
}

static void test_strerror(void **state)
{
    (void)state;
    for (int st = 0; st < NG_STATUS_COUNT; ++st)
    {
        assert_non_null(ng_strerror((ng_status)st));
        assert_string_not_equal(ng_strerror((ng_status)st), "unknown status");
    }
    assert_string_equal(ng_strerror((ng_status)999), "unknown status");
}

static void test_box_creases(void **state)
{
    (void)state;
    /* a closed cube: 12 cube edges of 3 mesh edges each are creases at 60 deg,
     * no boundary; with feature angle 180 nothing is a crease */
    ng_shape m = ng_shape_box(3, 1, 2, 3);
    ng_surface_input in = ng_shape_input(&m);
    ng_surface *s = NULL;
    ng_surface_info info;
    assert_int_equal(ng_surface_build(&in, NULL, &s, &info), NG_OK);
    assert_int_equal(info.n_boundary_edges, 0);
    assert_int_equal(info.n_crease_edges, 36);
    ng_surface_destroy(s);
    ng_surface_config cfg = ng_surface_config_default();
    cfg.feature_angle = 180;
    assert_int_equal(ng_surface_build(&in, &cfg, &s, &info), NG_OK);
    assert_int_equal(info.n_crease_edges, 0);
    ng_surface_destroy(s);
    ng_shape_free(&m);
}

static void test_input_is_copied(void **state)
{
    (void)state;
    ng_shape m = ng_shape_sphere(1, 1.0);
    ng_surface *s = test_build(&m, NG_MODEL_NAGATA, NG_NORMALS_ANGLE);
    double before[3], after[3];
    ng_patch_point(s, 3, 0.5, 0.25, before);
    for (size_t i = 0; i < 3*m.n_points; ++i)
    {
        m.points[i] = 1e9; /* the caller's arrays are the caller's */
    }
    ng_patch_point(s, 3, 0.5, 0.25, after);
    assert_memory_equal(before, after, sizeof before);
    ng_surface_destroy(s);
    ng_shape_free(&m);
}

/* The memory a surface reports grows with its triangles: every array it
 * holds is per point, per triangle or per edge (a closed mesh has 3/2 edges
 * and 1/2 point per triangle), so 4x the triangles is 4x the bytes, but for
 * the fixed header. */
static void test_bytes_per_triangle(void **state)
{
    (void)state;
    double per[2];
    for (int k = 0; k < 2; ++k)
    {
        ng_shape m = ng_shape_sphere(3 + k, 1.0);
        ng_surface *s = test_build(&m, NG_MODEL_NAGATA, NG_NORMALS_JET);
        per[k] = (double)ng_surface_bytes(s)/(double)m.n_triangles;
        ng_surface_destroy(s);
        ng_shape_free(&m);
    }
    REPORT("surface memory: %.1f bytes per triangle at 1280 triangles, %.1f at 5120",
           per[0], per[1]);
    assert_true(fabs(per[1]/per[0] - 1) < 3e-3);
}

int run_surface_tests(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_valid_square),
        cmocka_unit_test(test_nonfinite_point),
        cmocka_unit_test(test_index_out_of_range),
        cmocka_unit_test(test_zero_area),
        cmocka_unit_test(test_sliver_is_accepted),
        cmocka_unit_test(test_unused_point),
        cmocka_unit_test(test_nonmanifold),
        cmocka_unit_test(test_orientation),
        cmocka_unit_test(test_duplicate),
        cmocka_unit_test(test_orient_consistently),
        cmocka_unit_test(test_moebius_fails),
        cmocka_unit_test(test_invalid_arguments),
        cmocka_unit_test(test_strerror),
        cmocka_unit_test(test_box_creases),
        cmocka_unit_test(test_input_is_copied),
        cmocka_unit_test(test_bytes_per_triangle),
    };
    return cmocka_run_group_tests_name("surface", tests, NULL, NULL);
}

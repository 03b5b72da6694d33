/*
 * test_project.c - closest-point projection of random points near a sphere and
 * a cylinder, and the hierarchy against the brute-force reference.
 *
 * For every point: a face foot has P - x parallel to the normal to 1e-10
 * relative; an edge foot has P - x normal to the edge; no point of a dense
 * sample of the candidate patches is closer than the foot; the gap matches
 * the exact distance to the analytical surface within the surface's
 * interpolation error (measured on the same mesh, max over patch samples,
 * times 1.5 for the sampling).
 */
#include <stdlib.h>
#include <string.h>

#include "tests.h"

typedef double (*exact_gap)(const double p[3], double radius);

static double interpolation_error(const ng_surface *s, exact_gap gap, double r)
{
    return test_max_error(s, gap, r, 16);
}

/* Smallest distance from p to a 60 x 60 sample of patch t. */
static double sampled_distance(const ng_surface *s, ng_index t, const double p[3])
{
    const int n = 60;
    double best = HUGE_VAL;
    for (int i = 0; i <= n; ++i)
    {
        for (int j = 0; j <= i; ++j)
        {
            double x[3], r[3];
            ng_patch_point(s, t, (double)i/n, (double)j/n, x);
            for (int k = 0; k < 3; ++k) r[k] = p[k] - x[k];
            best = fmin(best, norm3(r));
        }
    }
    return best;
}

typedef struct sweep_result
{
    int points, face, edge, vertex, maxiter;
    double worst_parallel, worst_edge_kkt, worst_sample_gain, worst_gap_error;
    double interp_error, mean_iterations;
    int max_iterations;
} sweep_result;

static sweep_result project_sweep(const ng_surface *s, exact_gap gap, double r,
                                  void (*sample)(unsigned long long *, double[3]),
                                  int n_points, int n_dense)
{
    sweep_result res;
    memset(&res, 0, sizeof res);
    res.interp_error = interpolation_error(s, gap, r);
    unsigned long long rng = 12345;
    double h = ng_surface_length_scale(s);
    ng_index cand[512];
    long iters = 0;
    for (int i = 0; i < n_points; ++i)
    {
        double p[3];
        sample(&rng, p);
        ng_projection pr;
        ng_status st = ng_project_point(s, p, 0.3*r, -1, NULL, &pr);
        assert_true(st == NG_OK || st == NG_ERR_MAXITER);
        res.maxiter += st == NG_ERR_MAXITER;
        ++res.points;
        iters += pr.iterations;
        res.max_iterations = pr.iterations > res.max_iterations ? pr.iterations
                                                                 : res.max_iterations;
        /* the foot lies on its patch: 0 <= zeta <= eta <= 1 */
        assert_true(pr.zeta >= 0 && pr.zeta <= pr.eta && pr.eta <= 1);
        double d[3];
        for (int k = 0; k < 3; ++k) d[k] = p[k] - pr.point[k];
        double dist = norm3(d);
        assert_true(fabs(dist - pr.distance) <= 1e-14*r);
        if (pr.foot == NG_FOOT_FACE)
        {
            ++res.face;
            double c[3] = {d[1]*pr.normal[2] - d[2]*pr.normal[1],
                           d[2]*pr.normal[0] - d[0]*pr.normal[2],
                           d[0]*pr.normal[1] - d[1]*pr.normal[0]};
            res.worst_parallel = fmax(res.worst_parallel, norm3(c)/dist);
        }
        else if (pr.foot == NG_FOOT_EDGE)
        {
            ++res.edge;
            /* P - x normal to the edge curve's tangent at the foot */
            ng_patch_eval e;
            ng_patch_evaluate(s, pr.patch, pr.eta, pr.zeta, &e);
            double te[3];
            if (pr.zeta <= 0) memcpy(te, e.x_eta, sizeof te);
            else if (pr.eta >= 1) memcpy(te, e.x_zeta, sizeof te);
            else for (int k = 0; k < 3; ++k) te[k] = e.x_eta[k] + e.x_zeta[k];
            res.worst_edge_kkt = fmax(res.worst_edge_kkt,
                                      fabs(dot3(d, te))/(norm3(te)*dist));
        }
        else
        {
            ++res.vertex;
        }
        if (i < n_dense)
        {
            size_t nc = ng_query_patches(s, p, dist + 1e-9*h, NG_SEARCH_BVH, cand, 512);
            assert_true(nc <= 512);
            for (size_t c = 0; c < nc; ++c)
            {
                double sd = sampled_distance(s, cand[c], p);
                res.worst_sample_gain = fmax(res.worst_sample_gain, dist - sd);
            }
        }
        res.worst_gap_error = fmax(res.worst_gap_error, fabs(pr.gap - gap(p, r)));
    }
    res.mean_iterations = (double)iters/n_points;
    return res;
}

static void report_and_check(const char *name, const sweep_result *res, double r)
{
    REPORT("%s: %d points (%d face, %d edge, %d vertex feet), Newton mean %.2f max %d,"
           " %d not converged", name, res->points, res->face, res->edge, res->vertex,
           res->mean_iterations, res->max_iterations, res->maxiter);
    REPORT("%s: worst |(P-x) x n|/|P-x| = %.2e, worst edge (P-x).t = %.2e, "
           "sample closer by %.2e R", name, res->worst_parallel,
           res->worst_edge_kkt, res->worst_sample_gain/r);
    REPORT("%s: worst |gap - exact| = %.3e R, interpolation error %.3e R", name,
           res->worst_gap_error/r, res->interp_error/r);
    assert_int_equal(res->maxiter, 0);
    assert_true(res->worst_parallel < 1e-10);
    assert_true(res->worst_edge_kkt < 1e-10);
    assert_true(res->worst_sample_gain <= 1e-12*r);
    assert_true(res->worst_gap_error <= 1.5*res->interp_error);
}

static void sample_near_sphere(unsigned long long *rng, double p[3])
{
    double z = ng_shape_random(rng, -1, 1), phi = ng_shape_random(rng, 0, 2*TEST_PI);
    double rad = ng_shape_random(rng, 0.9, 1.1);
    double s = sqrt(1 - z*z);
    p[0] = rad*s*cos(phi);
    p[1] = rad*s*sin(phi);
    p[2] = rad*z;
}

static void sample_near_cylinder(unsigned long long *rng, double p[3])
{
    /* away from the open ends (z in [0, 2 pi/6]) */
    double th = ng_shape_random(rng, 0, 2*TEST_PI), rad = ng_shape_random(rng, 0.9, 1.1);
    p[0] = rad*cos(th);
    p[1] = rad*sin(th);
    p[2] = ng_shape_random(rng, 0.15, 2*TEST_PI/6 - 0.15);
}

/* The sweep on shape m with each surface setting: exact, angle and jet
 * normals on Nagata patches, and the arc model with jet normals. */
static void project_settings(const char *shape, const ng_shape *m, exact_gap gap,
                             void (*sample)(unsigned long long *, double[3]))
{
    const ng_normal_weighting kinds[4] = {NG_NORMALS_SUPPLIED, NG_NORMALS_ANGLE,
                                          NG_NORMALS_JET, NG_NORMALS_JET};
    const ng_surface_model models[4] = {NG_MODEL_NAGATA, NG_MODEL_NAGATA,
                                        NG_MODEL_NAGATA, NG_MODEL_ARC};
    const char *what[4] = {"exact normals", "angle normals", "jet normals", "arc model"};
    for (int k = 0; k < 4; ++k)
    {
        char name[64];
        snprintf(name, sizeof name, "%s, %s", shape, what[k]);
        ng_surface *s = test_build(m, models[k], kinds[k]);
        sweep_result res = project_sweep(s, gap, 1.0, sample, 4000, 400);
        report_and_check(name, &res, 1.0);
        ng_surface_destroy(s);
    }
}

/* Signed distance to the box [0,1]^3, positive outside. */
static double box_gap(const double p[3])
{
    double out = 0, in = -HUGE_VAL;
    for (int k = 0; k < 3; ++k)
    {
        double d = fmax(-p[k], p[k] - 1);
        out += d > 0 ? d*d : 0;
        in = fmax(in, d);
    }
    return out > 0 ? sqrt(out) : in;
}

/* Every path of ng_project_point, each with a count and its own check:
 *   a box of 4 x 4 cells a face (creases at its 90-degree edges, so its
 *   patches are flat): points outside it find face, edge and vertex feet
 *   and the exact distance to the box; an edge foot has P - x normal to the
 *   edge, a vertex foot is a corner;
 *   an open half tube: points beyond its straight sides and arc ends are
 *   beyond the boundary, with a positive gap;
 *   a sphere's centre (the focal point of every patch): gap -(1 - |P|)
 *   within the surface's interpolation error. */
static void test_projection_paths(void **state)
{
    (void)state;
    ng_shape box = ng_shape_box(4, 1, 1, 1);
    ng_surface *s = test_build(&box, NG_MODEL_NAGATA, NG_NORMALS_JET);
    unsigned long long rng = 99;
    int feet[3] = {0, 0, 0};
    double worst_gap = 0, worst_edge = 0, worst_corner = 0;
    for (int i = 0; i < 3000; ++i)
    {
        double p[3];
        do
        {
            for (int k = 0; k < 3; ++k) p[k] = ng_shape_random(&rng, -0.3, 1.3);
        } while (!(box_gap(p) > 1e-3));
        ng_projection pr;
        assert_int_equal(ng_project_point(s, p, 1.0, -1, NULL, &pr), NG_OK);
        ++feet[pr.foot];
        worst_gap = fmax(worst_gap, fabs(pr.gap - box_gap(p)));
        if (pr.foot == NG_FOOT_EDGE)
        {
            /* a box edge runs along the one axis on which x is inside (0, 1) */
            for (int k = 0; k < 3; ++k)
            {
                if (pr.point[k] > 1e-9 && pr.point[k] < 1 - 1e-9)
                {
                    worst_edge = fmax(worst_edge, fabs(p[k] - pr.point[k]));
                }
            }
        }
        else if (pr.foot == NG_FOOT_VERTEX)
        {
            double c = 0;
            for (int k = 0; k < 3; ++k) c = fmax(c, fmin(fabs(pr.point[k]), fabs(pr.point[k] - 1)));
            worst_corner = fmax(worst_corner, c);
        }
    }
    REPORT("box, 3000 points outside: %d face, %d edge, %d vertex feet; worst |gap - "
           "exact| %.1e, edge foot off the perpendicular %.1e, vertex foot off a corner %.1e",
           feet[NG_FOOT_FACE], feet[NG_FOOT_EDGE], feet[NG_FOOT_VERTEX], worst_gap,
           worst_edge, worst_corner);
    for (int f = 0; f < 3; ++f) assert_true(feet[f] >= 100);
    assert_true(worst_gap < 1e-13);
    assert_true(worst_edge < 1e-13);
    assert_true(worst_corner < 1e-13);
    ng_surface_destroy(s);
    ng_shape_free(&box);

    ng_shape tube = ng_shape_cylinder(12, 4, 1.0, 0, TEST_PI, 0.4, 0);
    s = test_build(&tube, NG_MODEL_NAGATA, NG_NORMALS_JET);
    int beyond = 0, tried = 0;
    for (int i = 0; i < 1000; ++i)
    {
        /* below the tube's straight sides (y < 0) or past its ends */
        double th = ng_shape_random(&rng, -0.5, TEST_PI + 0.5);
        double rad = ng_shape_random(&rng, 0.8, 1.2), z = ng_shape_random(&rng, -0.3, 1.9);
        double p[3] = {rad*cos(th), rad*sin(th), z};
        if (!(p[1] < -1e-3 || z < -1e-3 || z > 1.6 + 1e-3))
        {
            continue;
        }
        ++tried;
        ng_projection pr;
        assert_int_equal(ng_project_point(s, p, 1.0, -1, NULL, &pr), NG_OK);
        beyond += pr.beyond_boundary && pr.gap > 0;
    }
    REPORT("half tube, %d points past its open boundary: %d beyond it with a positive gap",
           tried, beyond);
    assert_true(tried >= 300);
    assert_int_equal(beyond, tried);
    ng_surface_destroy(s);
    ng_shape_free(&tube);

    ng_shape sph = ng_shape_sphere(2, 1.0);
    s = test_build(&sph, NG_MODEL_NAGATA, NG_NORMALS_JET);
    double err = test_max_error(s, test_sphere_gap, 1.0, 16), worst = 0;
    for (int i = 0; i < 300; ++i)
    {
        double p[3];
        for (int k = 0; k < 3; ++k) p[k] = ng_shape_random(&rng, -0.05, 0.05);
        ng_projection pr;
        assert_int_equal(ng_project_point(s, p, 2.0, -1, NULL, &pr), NG_OK);
        worst = fmax(worst, fabs(pr.gap - test_sphere_gap(p, 1.0)));
    }
    REPORT("sphere, 300 points within 0.05 of its centre: worst |gap - exact| %.2e, "
           "interpolation error %.2e", worst, err);
    assert_true(worst <= err);
    ng_surface_destroy(s);
    ng_shape_free(&sph);
}

static void test_project_sphere(void **state)
{
    (void)state;
    ng_shape m = ng_shape_sphere(3, 1.0);
    project_settings("sphere", &m, test_sphere_gap, sample_near_sphere);
    ng_shape_free(&m);
}

static void test_project_cylinder(void **state)
{
    (void)state;
    ng_shape m = ng_shape_cylinder(48, 8, 1.0, 0, 2*TEST_PI, 2*TEST_PI/48, 0);
    project_settings("cylinder", &m, test_cylinder_gap, sample_near_cylinder);
    ng_shape_free(&m);
}

static void test_warm_start(void **state)
{
    (void)state;
    /* queries in surface order, each warm-started from the previous foot's
     * patch (as a contact patch queries): the same feet as cold queries,
     * with fewer patches projected on (REPORT prints both counts: the warm
     * foot shrinks the search radius to its distance) */
    ng_shape m = ng_shape_sphere(4, 1.0);
    ng_surface *s = test_build(&m, NG_MODEL_NAGATA, NG_NORMALS_JET);
    double h = ng_surface_length_scale(s);
    long cold = 0, warm = 0;
    double worst = 0;
    ng_index last = -1;
    for (int i = 0; i < 2000; ++i)
    {
        double z = -0.95 + 1.9*i/2000.0, phi = 40*TEST_PI*i/2000.0, r = 1 + 0.3*h;
        double p[3] = {r*sqrt(1 - z*z)*cos(phi), r*sqrt(1 - z*z)*sin(phi), r*z};
        ng_projection a, b;
        ng_project_point(s, p, 2*h, -1, NULL, &a);
        ng_project_point(s, p, 2*h, last, NULL, &b);
        cold += a.patches_tested;
        warm += b.patches_tested;
        worst = fmax(worst, fabs(a.distance - b.distance));
        last = b.patch;
    }
    REPORT("warm start: %.2f patches per query against %.2f cold, feet equal to %.1e",
           (double)warm/2000, (double)cold/2000, worst);
    assert_true(worst <= 1e-14);
    assert_true(warm <= 0.98*cold);     /* a margin over the ratio of the counts REPORT prints */
    ng_surface_destroy(s);
    ng_shape_free(&m);
}

static void test_flat_projection_is_exact(void **state)
{
    (void)state;
    /* flat mode: the foot is the closest point of the flat triangles, found
     * without Newton iterations; check against the dense sample */
    ng_shape m = ng_shape_sphere(2, 1.0);
    ng_surface *s = test_build(&m, NG_MODEL_FLAT, NG_NORMALS_ANGLE);
    unsigned long long rng = 99;
    for (int i = 0; i < 300; ++i)
    {
        double p[3];
        sample_near_sphere(&rng, p);
        ng_projection pr;
        assert_int_equal(ng_project_point(s, p, 0.5, -1, NULL, &pr), NG_OK);
        assert_int_equal(pr.iterations, 0);
        /* the answer is the patch's own point and normal there, to the bit
         * (the search evaluates a flat winner from its corners) */
        ng_patch_eval e;
        ng_patch_evaluate(s, pr.patch, pr.eta, pr.zeta, &e);
        for (int k = 0; k < 3; ++k)
        {
            assert_true(pr.point[k] == e.x[k] && pr.normal[k] == e.normal[k]);
        }
        ng_index cand[256];
        size_t nc = ng_query_patches(s, p, pr.distance + 1e-9, NG_SEARCH_BVH, cand, 256);
        for (size_t c = 0; c < nc; ++c)
        {
            assert_true(sampled_distance(s, cand[c], p) >= pr.distance - 1e-12);
        }
    }
    ng_surface_destroy(s);
    ng_shape_free(&m);
}

static int same_candidates(const ng_surface *s, const double p[3], double radius)
{
    static ng_index a[4096], b[4096];
    size_t na = ng_query_patches(s, p, radius, NG_SEARCH_BVH, a, 4096);
    size_t nb = ng_query_patches(s, p, radius, NG_SEARCH_BRUTE_FORCE, b, 4096);
    return na == nb && na <= 4096 && memcmp(a, b, na*sizeof *a) == 0;
}

static void test_bvh_equals_brute_force(void **state)
{
    (void)state;
    /* 100000 random queries in and around a sphere of 5120 patches, radii
     * from 1e-3 to 0.5 R: identical candidate sets; projections agree */
    ng_shape m = ng_shape_sphere(4, 1.0);
    ng_surface *s = test_build(&m, NG_MODEL_NAGATA, NG_NORMALS_ANGLE);
    unsigned long long rng = 2024;
    int mismatches = 0;
    size_t total = 0;
    for (int i = 0; i < 100000; ++i)
    {
        double p[3] = {ng_shape_random(&rng, -1.3, 1.3), ng_shape_random(&rng, -1.3, 1.3),
                       ng_shape_random(&rng, -1.3, 1.3)};
        double radius = exp(ng_shape_random(&rng, log(1e-3), log(0.5)));
        mismatches += !same_candidates(s, p, radius);
        total += ng_query_patches(s, p, radius, NG_SEARCH_BVH, NULL, 0);
    }
    REPORT("BVH vs brute force: 100000 queries, %zu candidates in all, %d mismatches",
           total, mismatches);
    assert_int_equal(mismatches, 0);
    assert_true(total > 100000);

    ng_project_config brute = ng_project_config_default();
    brute.search = NG_SEARCH_BRUTE_FORCE;
    double worst = 0;
    for (int i = 0; i < 2000; ++i)
    {
        double p[3];
        sample_near_sphere(&rng, p);
        ng_projection a, b;
        ng_status sa = ng_project_point(s, p, 0.2, -1, NULL, &a);
        ng_status sb = ng_project_point(s, p, 0.2, -1, &brute, &b);
        assert_int_equal(sa, sb);
        worst = fmax(worst, fabs(a.gap - b.gap));
    }
    REPORT("BVH vs brute force projection: worst gap difference %.2e", worst);
    assert_true(worst < 1e-14);
    ng_surface_destroy(s);
    ng_shape_free(&m);
}

static void test_candidate_for_other_hierarchies(void **state)
{
    (void)state;
    /* ng_project_candidate, driven over every patch with the best so far
     * (as another hierarchy drives it), finds ng_project_point's distance,
     * and declines a patch that cannot beat the best */
    ng_shape m = ng_shape_sphere(2, 1.0);
    ng_surface *s = test_build(&m, NG_MODEL_NAGATA, NG_NORMALS_ANGLE);
    unsigned long long rng = 31;
    double worst = 0;
    int declined = 0;
    for (int i = 0; i < 300; ++i)
    {
        double p[3];
        sample_near_sphere(&rng, p);
        ng_projection pr;
        assert_int_equal(ng_project_point(s, p, 1.0, -1, NULL, &pr), NG_OK);
        double best = 1.0, best_st[2] = {0, 0};
        ng_index winner = -1;
        for (size_t t = 0; t < m.n_triangles; ++t)
        {
            double st[2];
            double d = ng_project_candidate(s, (ng_index)t, p, best, NULL, st);
            if (d < best)
            {
                best = d;
                winner = (ng_index)t;
                best_st[0] = st[0];
                best_st[1] = st[1];
            }
        }
        worst = fmax(worst, fabs(best - pr.distance));
        /* the winner's answer as ng_project_point gives it */
        ng_projection at;
        assert_int_equal(ng_projection_at(s, winner, p, best_st, NULL, &at), NG_OK);
        worst = fmax(worst, fabs(at.gap - pr.gap));
        worst = fmax(worst, fabs(at.normal[0] - pr.normal[0]) + fabs(at.normal[1] - pr.normal[1])
                            + fabs(at.normal[2] - pr.normal[2]));
        assert_int_equal(at.foot, pr.foot);
        double d = ng_project_candidate(s, pr.patch, p, 0.5*pr.distance, NULL, NULL);
        declined += d == HUGE_VAL;
    }
    REPORT("candidates over every patch: worst distance, gap or normal difference %.1e, %d of 300"
           " winners declined below half their distance", worst, declined);
    assert_true(worst == 0);
    assert_int_equal(declined, 300);
    ng_surface_destroy(s);
    ng_shape_free(&m);
}

static void test_far_beyond_single_precision(void **state)
{
    (void)state;
    /* points far beyond the hierarchy's single precision (1e20 and 1e39
     * from a unit sphere, the latter past FLT_MAX) with an unbounded radius:
     * a patch is still found, at |p| to double precision (every patch is
     * that far to round-off there, so which one wins, and its gap's sign,
     * are round-off) */
    ng_shape m = ng_shape_sphere(2, 1.0);
    ng_surface *s = test_build(&m, NG_MODEL_NAGATA, NG_NORMALS_ANGLE);
    double worst = 0;
    const double far[2] = {1e20, 1e39};
    for (int i = 0; i < 2; ++i)
    {
        double p[3] = {far[i]*0.6, far[i]*0.0, far[i]*0.8};
        ng_projection pr;
        assert_int_equal(ng_project_point(s, p, HUGE_VAL, -1, NULL, &pr), NG_OK);
        worst = fmax(worst, fabs(pr.distance - far[i])/far[i]);
        assert_true(pr.patch >= 0 && isfinite(pr.gap));
    }
    REPORT("points at 1e20 and 1e39: distance within %.1e of |p| (relative)", worst);
    assert_true(worst < 1e-15);
    ng_surface_destroy(s);
    ng_shape_free(&m);
}

static void test_radius_and_warm_start(void **state)
{
    (void)state;
    ng_shape m = ng_shape_sphere(3, 1.0);
    ng_surface *s = test_build(&m, NG_MODEL_NAGATA, NG_NORMALS_ANGLE);
    double far[3] = {3, 0, 0};
    ng_projection pr;
    /* nothing within 1: not found, finite, no patch tested */
    assert_int_equal(ng_project_point(s, far, 1.0, -1, NULL, &pr), NG_NOT_FOUND);
    assert_int_equal(pr.patch, -1);
    assert_true(pr.gap == 1.0 && pr.patches_tested == 0);
    /* within 2.5: found at distance ~2 */
    assert_int_equal(ng_project_point(s, far, 2.5, -1, NULL, &pr), NG_OK);
    assert_true(fabs(pr.gap - 2) < 1e-3);
    /* warm start from the answer: same answer, no more patches than cold */
    ng_projection cold, warm;
    double p[3] = {0.3, 0.5, 0.85};
    ng_project_point(s, p, 0.5, -1, NULL, &cold);
    ng_project_point(s, p, 0.5, cold.patch, NULL, &warm);
    assert_int_equal(warm.patch, cold.patch);
    assert_true(fabs(warm.gap - cold.gap) < 1e-15);
    assert_true(warm.patches_tested <= cold.patches_tested);
    REPORT("patches tested: cold %d, warm %d", cold.patches_tested, warm.patches_tested);
    /* invalid input: finite result, invalid status */
    double bad[3] = {NAN, 0, 0};
    assert_int_equal(ng_project_point(s, bad, 1.0, -1, NULL, &pr), NG_ERR_INVALID);
    assert_true(isfinite(pr.gap) && isfinite(pr.point[0]));
    assert_int_equal(ng_project_point(s, p, -1.0, -1, NULL, &pr), NG_ERR_INVALID);
    ng_surface_destroy(s);
    ng_shape_free(&m);
}

static void test_scale_invariance(void **state)
{
    (void)state;
    /* the same sphere and points scaled by 1e-6 and 1e6, and translated by
     * 1e6: gaps relative to the size agree (tolerances are relative); the
     * translated one within the round-off of coordinates of 1e6 */
    ng_shape m = ng_shape_sphere(3, 1.0);
    ng_surface *ref = test_build(&m, NG_MODEL_NAGATA, NG_NORMALS_ANGLE);
    const double scales[3] = {1e-6, 1e6, 1}, shifts[3] = {0, 0, 1e6};
    double worst[3] = {0, 0, 0};
    int iters_ref = 0, iters[3] = {0, 0, 0};
    for (int c = 0; c < 3; ++c)
    {
        ng_shape g = ng_shape_sphere(3, 1.0);
        for (size_t i = 0; i < 3*g.n_points; ++i)
        {
            g.points[i] = g.points[i]*scales[c] + shifts[c];
        }
        ng_surface *s = test_build(&g, NG_MODEL_NAGATA, NG_NORMALS_ANGLE);
        unsigned long long rng = 31;
        for (int i = 0; i < 2000; ++i)
        {
            double p[3], q[3];
            sample_near_sphere(&rng, p);
            for (int k = 0; k < 3; ++k)
            {
                q[k] = p[k]*scales[c] + shifts[c];
            }
            ng_projection a, b;
            assert_int_equal(ng_project_point(ref, p, 0.3, -1, NULL, &a), NG_OK);
            assert_int_equal(ng_project_point(s, q, 0.3*scales[c], -1, NULL, &b), NG_OK);
            worst[c] = fmax(worst[c], fabs(b.gap/scales[c] - a.gap));
            iters[c] += b.iterations;
            if (c == 0) iters_ref += a.iterations;
        }
        ng_surface_destroy(s);
        ng_shape_free(&g);
    }
    REPORT("scale invariance: |gap/scale - gap| up to %.2e (x1e-6), %.2e (x1e6), "
           "%.2e (+1e6); Newton iterations %d, %d, %d against %d",
           worst[0], worst[1], worst[2], iters[0], iters[1], iters[2], iters_ref);
    assert_true(worst[0] < 1e-12 && worst[1] < 1e-12);
    assert_true(worst[2] < 1e-8);
    ng_surface_destroy(ref);
    ng_shape_free(&m);
}

int run_project_tests(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_scale_invariance),
        cmocka_unit_test(test_projection_paths),
        cmocka_unit_test(test_project_sphere),
        cmocka_unit_test(test_project_cylinder),
        cmocka_unit_test(test_warm_start),
        cmocka_unit_test(test_flat_projection_is_exact),
        cmocka_unit_test(test_bvh_equals_brute_force),
        cmocka_unit_test(test_candidate_for_other_hierarchies),
        cmocka_unit_test(test_far_beyond_single_precision),
        cmocka_unit_test(test_radius_and_warm_start),
    };
    return cmocka_run_group_tests_name("project", tests, NULL, NULL);
}

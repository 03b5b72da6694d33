/*
 * test_hardcases.c - named hard cases of the projection (GSL's habit): a
 * point on an edge, on a vertex, beyond an open boundary, at the focal
 * point, on sliver triangles, next to near-antiparallel normals, at a crease,
 * on a patch whose parametrisation collapses.
 */
#include <stdlib.h>
#include <string.h>

#include "tests.h"

static void test_point_on_edge(void **state)
{
    (void)state;
    ng_shape m = ng_shape_sphere(2, 1.0);
    ng_surface *s = test_build(&m, NG_MODEL_NAGATA, NG_NORMALS_ANGLE);
    double worst_foot = 0, worst_dist = 0;
    for (ng_index t = 0; t < 40; ++t)
    {
        ng_patch_eval e;
        ng_patch_evaluate(s, t, 0.5, 0, &e); /* middle of edge t0-t1 */
        for (int k = 0; k < 2; ++k)
        {
            double off = k ? 0.01 : 0, p[3];
            for (int i = 0; i < 3; ++i) p[i] = e.x[i] + off*e.normal[i];
            ng_projection pr;
            assert_int_equal(ng_project_point(s, p, 0.2, -1, NULL, &pr), NG_OK);
            worst_foot = fmax(worst_foot, dist3(pr.point, e.x));
            worst_dist = fmax(worst_dist, fabs(pr.gap - off));
        }
    }
    REPORT("point on an edge: foot moved %.2e, |gap - offset| %.2e", worst_foot, worst_dist);
    /* the edge's middle is the foot of the points along its normal there,
     * to round-off */
    assert_true(worst_foot < 1e-15);
    assert_true(worst_dist < 1e-15);
    ng_surface_destroy(s);
    ng_shape_free(&m);
}

static void test_point_on_vertex(void **state)
{
    (void)state;
    ng_shape m = ng_shape_sphere(2, 1.0);
    ng_surface *s = test_build(&m, NG_MODEL_NAGATA, NG_NORMALS_SUPPLIED);
    double worst_foot = 0, worst_dist = 0;
    for (size_t v = 0; v < 60; ++v)
    {
        const double *x = m.points + 3*v, *n = m.normals + 3*v;
        double p[3] = {x[0] + 0.01*n[0], x[1] + 0.01*n[1], x[2] + 0.01*n[2]};
        ng_projection pr;
        assert_int_equal(ng_project_point(s, p, 0.2, -1, NULL, &pr), NG_OK);
        worst_foot = fmax(worst_foot, dist3(pr.point, x));
        worst_dist = fmax(worst_dist, fabs(pr.gap - 0.01));
        assert_int_equal(ng_project_point(s, x, 0.2, -1, NULL, &pr), NG_OK);
        assert_true(fabs(pr.gap) < 1e-14);
    }
    REPORT("point on a vertex: foot off the vertex by %.2e, |gap - 0.01| %.2e",
           worst_foot, worst_dist);
    assert_true(worst_foot < 1e-9);
    assert_true(worst_dist < 1e-12);
    ng_surface_destroy(s);
    ng_shape_free(&m);
}

/* The rigid exterior tube of the compressed-tube case: a 90 degree strip of
 * 40 facets, radius 65, one row of height 1, normals facing the axis. */
static ng_shape tube_strip(void)
{
    return ng_shape_cylinder(40, 1, 65.0, 0, TEST_PI/2, 1.0, 1);
}

/* Count points outside the tool (r < R, anywhere around the strip, also past
 * its ends) that read as penetrating. */
static int false_penetrations(const ng_surface *s, double *worst)
{
    unsigned long long rng = 77;
    int count = 0;
    *worst = 0;
    for (int i = 0; i < 20000; ++i)
    {
        double th = ng_shape_random(&rng, -20, 110)*TEST_PI/180;
        double r = ng_shape_random(&rng, 55, 65 - 1e-3);
        double p[3] = {r*cos(th), r*sin(th), ng_shape_random(&rng, -0.5, 1.5)};
        ng_projection pr;
        ng_status st = ng_project_point(s, p, 20, -1, NULL, &pr);
        assert_true(st == NG_OK || st == NG_NOT_FOUND);
        assert_true(isfinite(pr.gap));
        if (pr.gap < 0)
        {
            ++count;
            *worst = fmax(*worst, -pr.gap);
        }
    }
    return count;
}

static double max_coeff_ratio(const ng_surface *s, const ng_shape *m)
{
    double worst = 0;
    for (size_t t = 0; t < m->n_triangles; ++t)
    {
        for (int k = 0; k < 3; ++k)
        {
            double c[3];
            ng_surface_edge_coeff(s, (ng_index)t, k, c);
            const double *a = m->points + 3*m->triangles[3*t + k];
            const double *b = m->points + 3*m->triangles[3*t + (k + 1)%3];
            worst = fmax(worst, norm3(c)/dist3(a, b));
        }
    }
    return worst;
}

static void test_beyond_open_boundary(void **state)
{
    (void)state;
    ng_shape m = tube_strip();
    ng_surface_input in = ng_shape_input(&m);
    ng_surface_config cfg = ng_surface_config_default();
    ng_surface *s = NULL;

    /* the paper's equal weighting with one-sided boundary normals, for the record */
    cfg.normals = NG_NORMALS_EQUAL;
    cfg.boundary = NG_BOUNDARY_ONE_SIDED;
    assert_int_equal(ng_surface_build(&in, &cfg, &s, NULL), NG_OK);
    double worst_one_sided;
    int n_one_sided = false_penetrations(s, &worst_one_sided);
    REPORT("open strip, equal weights, one-sided boundary normals: max |c|/|d| %.3f, "
           "%d of 20000 points outside the tool read as penetrating (up to %.3g)",
           max_coeff_ratio(s, &m), n_one_sided, worst_one_sided);
    ng_surface_destroy(s);

    /* the default: angle weights, boundary normals extrapolated */
    assert_int_equal(ng_surface_build(&in, NULL, &s, NULL), NG_OK);
    double worst;
    int n = false_penetrations(s, &worst);
    double ratio = max_coeff_ratio(s, &m);
    REPORT("open strip, defaults: max |c|/|d| %.4f (arc: tan(1.125 deg) = %.4f), "
           "%d points read as penetrating", ratio, tan(1.125*TEST_PI/180), n);
    assert_int_equal(n, 0);
    assert_true(fabs(ratio - tan(1.125*TEST_PI/180)) < 1e-3);

    /* inside the tool within the strip: penetrating by R - r; past the ends
     * and inside the tool's radius: beyond the boundary, not penetrating */
    unsigned long long rng = 5;
    double worst_gap = 0;
    for (int i = 0; i < 2000; ++i)
    {
        double th = ng_shape_random(&rng, 1, 89)*TEST_PI/180, r = ng_shape_random(&rng, 65.01, 66);
        double p[3] = {r*cos(th), r*sin(th), ng_shape_random(&rng, 0.05, 0.95)};
        ng_projection pr;
        assert_int_equal(ng_project_point(s, p, 20, -1, NULL, &pr), NG_OK);
        assert_false(pr.beyond_boundary);
        worst_gap = fmax(worst_gap, fabs(pr.gap - (65 - r)));
        double q[3] = {r*cos(-th/10), r*sin(-th/10), p[2]};
        assert_int_equal(ng_project_point(s, q, 20, -1, NULL, &pr), NG_OK);
        assert_true(pr.beyond_boundary);
        assert_true(pr.gap > 0);
    }
    REPORT("open strip: worst |gap - (R - r)| inside the tool %.2e (R = 65)", worst_gap);
    assert_true(worst_gap < 1e-3);

    /* just past the open end th = 0, on the far side of the tool: the foot
     * is on the boundary edge and P - x leaves it outwards by 1e-5 of the
     * distance (above the 1e-6 slack): beyond the boundary, not penetrating */
    double dist = 0.5, out = 1e-5*dist, rr = 65 + dist;
    double q[3] = {rr, -out, 0.5};
    ng_projection pr;
    assert_int_equal(ng_project_point(s, q, 20, -1, NULL, &pr), NG_OK);
    REPORT("open strip: 1e-5 of the distance past the end: foot %d, beyond %d, gap %.3f",
           (int)pr.foot, pr.beyond_boundary, pr.gap);
    assert_true(pr.beyond_boundary);
    assert_true(pr.gap > 0);
    ng_surface_destroy(s);
    ng_shape_free(&m);
}

static void test_focal_point(void **state)
{
    (void)state;
    /* centre of a sphere, points of a cylinder's axis: every surface point
     * is (nearly) equally far; Newton's Hessian is singular there */
    ng_shape sph = ng_shape_sphere(2, 1.0);
    ng_surface *s = test_build(&sph, NG_MODEL_NAGATA, NG_NORMALS_ANGLE);
    double centre[3] = {0, 0, 0};
    ng_projection pr;
    ng_status st = ng_project_point(s, centre, 2.0, -1, NULL, &pr);
    REPORT("sphere centre: status %s, gap %.6f, %d iterations, %d patches",
           ng_strerror(st), pr.gap, pr.iterations, pr.patches_tested);
    assert_true(st == NG_OK);
    assert_true(isfinite(pr.gap) && fabs(pr.gap + 1) < 2e-3);
    ng_surface_destroy(s);
    ng_shape_free(&sph);

    ng_shape cyl = ng_shape_cylinder(32, 4, 1.0, 0, 2*TEST_PI, 0.2, 0);
    s = test_build(&cyl, NG_MODEL_NAGATA, NG_NORMALS_ANGLE);
    for (int i = 0; i <= 8; ++i)
    {
        double p[3] = {0, 0, 0.1*i};
        st = ng_project_point(s, p, 2.0, -1, NULL, &pr);
        assert_true(st == NG_OK);
        assert_true(isfinite(pr.gap) && fabs(pr.gap + 1) < 1e-3);
        assert_true(isfinite(pr.normal[0]) && fabs(norm3(pr.normal) - 1) < 1e-12);
    }
    ng_surface_destroy(s);
    ng_shape_free(&cyl);
}

/* Every patch of a closed surface projected on from points around it, most
 * of them beyond the focal points of the far patches (the Hessian of the
 * distance is indefinite there and nearly singular at a sphere's centre):
 * spheres of 20 and 320 triangles from inside, and an irregular torus of
 * 6 facets around its tube (saddles on its inner side, arc model) from
 * within 1.5 of its centre.  Each answer must be a local minimum of the
 * distance over its patch (no point within 1e-6 in (eta, zeta) inside the
 * domain is closer, at a vertex too) and Newton must converge. */
static double uniform(unsigned long long *seed)
{
    *seed = *seed*6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*seed >> 11)/9007199254740992.0;
}

static double local_excess(const ng_surface *s, ng_index t, const double p[3],
                           const ng_projection *pr)
{
    double best = pr->distance;
    for (int i = -3; i <= 3; ++i)
    {
        for (int j = -3; j <= 3; ++j)
        {
            double eta = pr->eta + 1e-6*i, zeta = pr->zeta + 1e-6*j, x[3];
            if (zeta < 0 || eta > 1 || zeta > eta)
            {
                continue;
            }
            ng_patch_point(s, t, eta, zeta, x);
            best = fmin(best, dist3(x, p));
        }
    }
    return pr->distance - best;
}

static void project_on_every_patch(ng_shape *m, ng_surface_model model,
                                   int n_points, double reach, const char *name)
{
    ng_surface *s = test_build(m, model, NG_NORMALS_JET);
    unsigned long long seed = 7;
    long queries = 0, iterations = 0, unconverged = 0;
    int most = 0;
    double excess = 0;
    for (int q = 0; q < n_points; ++q)
    {
        double d[3] = {uniform(&seed) - 0.5, uniform(&seed) - 0.5,
                       uniform(&seed) - 0.5};
        double r = reach*uniform(&seed)/norm3(d);
        double p[3] = {r*d[0], r*d[1], r*d[2]};
        for (size_t t = 0; t < m->n_triangles; ++t)
        {
            ng_projection pr;
            if (ng_project_on_patch(s, (ng_index)t, p, NULL, &pr) != NG_OK)
            {
                ++unconverged;
            }
            ++queries;
            iterations += pr.iterations;
            most = pr.iterations > most ? pr.iterations : most;
            excess = fmax(excess, local_excess(s, (ng_index)t, p, &pr));
        }
    }
    REPORT("%s, %s model, %ld projections on every patch: %ld unconverged, "
           "Newton mean %.2f max %d, largest excess over the patch's local "
           "minimum %.1e", name, model == NG_MODEL_ARC ? "arc" : "Nagata",
           queries, unconverged, (double)iterations/(double)queries, most, excess);
    assert_true(excess < 1e-12);
    assert_true(unconverged == 0);
    ng_surface_destroy(s);
    ng_shape_free(m);
}

static void test_every_patch_near_focal_points(void **state)
{
    (void)state;
    const ng_surface_model models[2] = {NG_MODEL_NAGATA, NG_MODEL_ARC};
    for (int k = 0; k < 2; ++k)
    {
        ng_shape m = ng_shape_sphere(0, 1.0);
        project_on_every_patch(&m, models[k], 50, 1.0, "sphere of 20 triangles");
        m = ng_shape_sphere(2, 1.0);
        project_on_every_patch(&m, models[k], 50, 1.0, "sphere of 320 triangles");
    }
    ng_shape t = ng_shape_torus(15, 6, 1.0, 0.4, 0.3, 1);
    project_on_every_patch(&t, NG_MODEL_ARC, 200, 1.5, "torus of 15 x 6 facets");
}

static void test_sliver_triangles(void **state)
{
    (void)state;
    /* unit square with a sliver (A, B, E), E 1e-7 above the middle of AB */
    double pts[15] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.5, 1e-7, 0};
    ng_index tris[12] = {0, 1, 4, 0, 4, 3, 4, 1, 2, 4, 2, 3};
    ng_surface_input in = {5, pts, 4, tris, NULL};
    ng_surface *s = NULL;
    ng_surface_info info;
    assert_int_equal(ng_surface_build(&in, NULL, &s, &info), NG_OK);
    unsigned long long rng = 3;
    double worst_gap = 0, worst_foot = 0;
    for (int i = 0; i < 5000; ++i)
    {
        /* half the points in the sliver's band, y in [0, 2e-7] */
        double p[3] = {ng_shape_random(&rng, 0, 1), ng_shape_random(&rng, 0, 2e-7),
                       ng_shape_random(&rng, -0.1, 0.1)};
        if (i%2)
        {
            p[1] = ng_shape_random(&rng, 0, 1);
        }
        ng_projection pr;
        assert_int_equal(ng_project_point(s, p, 1.0, -1, NULL, &pr), NG_OK);
        worst_gap = fmax(worst_gap, fabs(pr.gap - p[2]));
        /* between two patches equally close to round-off the foot is fixed
         * only to ~sqrt(eps)*gap along the surface */
        double foot = fabs(pr.point[0] - p[0]) + fabs(pr.point[1] - p[1]);
        worst_foot = fmax(worst_foot, foot/(fabs(p[2]) + 1e-12));
    }
    REPORT("sliver triangles (aspect 1e-7): worst gap error %.2e, foot error %.2e |gap|",
           worst_gap, worst_foot);
    assert_true(worst_gap < 1e-15);
    assert_true(worst_foot < 1e-7);
    ng_surface_destroy(s);
}

static void test_near_antiparallel_normals(void **state)
{
    (void)state;
    /* a strip whose supplied normals flip almost over between the two rows:
     * the guard must keep every patch finite and near its triangle */
    ng_shape m = ng_shape_cylinder(6, 1, 1.0, 0, 0.6, 0.3, 0);
    for (size_t v = 0; v < m.n_points; ++v)
    {
        double *n = m.normals + 3*v;
        if (m.points[3*v + 2] > 0.1)
        {
            /* top row: nearly reversed, a = -0.99995 against the bottom row */
            double tilt = acos(0.99995);
            double r[3] = {-n[0]*cos(tilt), -n[1]*cos(tilt), sin(tilt)};
            memcpy(n, r, sizeof r);
        }
    }
    ng_surface_input in = ng_shape_input(&m);
    ng_surface_config cfg = ng_surface_config_default();
    cfg.normals = NG_NORMALS_SUPPLIED;
    ng_surface *s = NULL;
    ng_surface_info info;
    assert_int_equal(ng_surface_build(&in, &cfg, &s, &info), NG_OK);
    REPORT("near-antiparallel normals: %zu of %zu edges guarded, max |c|/|d| %.3f",
           info.n_guarded_edges, info.n_edges, max_coeff_ratio(s, &m));
    assert_true(info.n_guarded_edges > 0);
    assert_true(max_coeff_ratio(s, &m) <= 1 + 1e-12);
    unsigned long long rng = 11;
    double worst = 0;
    for (int i = 0; i < 2000; ++i)
    {
        double th = ng_shape_random(&rng, -0.1, 0.7), r = ng_shape_random(&rng, 0.8, 1.2);
        double p[3] = {r*cos(th), r*sin(th), ng_shape_random(&rng, -0.1, 0.4)};
        ng_projection pr;
        ng_status st = ng_project_point(s, p, 1.0, -1, NULL, &pr);
        assert_true(st == NG_OK || st == NG_NOT_FOUND);
        assert_true(isfinite(pr.gap) && isfinite(pr.point[0]) && isfinite(pr.normal[2]));
        if (st == NG_OK)
        {
            worst = fmax(worst, local_excess(s, pr.patch, p, &pr));
        }
    }
    REPORT("near-antiparallel normals: largest excess over the foot patch's local "
           "minimum %.1e", worst);
    assert_true(worst < 1e-12);
    ng_surface_destroy(s);
    ng_shape_free(&m);
}

/* Signed distance to the box [0,1]x[0,2]x[0,3], positive outside. */
static double box_distance(const double p[3])
{
    const double hi[3] = {1, 2, 3};
    double out = 0, in = HUGE_VAL;
    int inside = 1;
    for (int k = 0; k < 3; ++k)
    {
        double d = p[k] < 0 ? -p[k] : (p[k] > hi[k] ? p[k] - hi[k] : 0);
        out += d*d;
        inside &= d == 0;
        in = fmin(in, fmin(p[k], hi[k] - p[k]));
    }
    return inside ? -in : sqrt(out);
}

static void test_crease(void **state)
{
    (void)state;
    /* a cube: at the default feature angle its 90 degree edges are creases,
     * each face keeps its own normal and stays exactly flat; without
     * creases the corners are rounded off */
    ng_shape m = ng_shape_box(4, 1, 2, 3);
    ng_surface_input in = ng_shape_input(&m);
    ng_surface *s = NULL;
    assert_int_equal(ng_surface_build(&in, NULL, &s, NULL), NG_OK);
    ng_surface_config smooth_cfg = ng_surface_config_default();
    smooth_cfg.feature_angle = 180;
    ng_surface *smooth = NULL;
    assert_int_equal(ng_surface_build(&in, &smooth_cfg, &smooth, NULL), NG_OK);
    unsigned long long rng = 8;
    double worst = 0, worst_smooth = 0;
    for (int i = 0; i < 5000; ++i)
    {
        double p[3] = {ng_shape_random(&rng, -0.3, 1.3), ng_shape_random(&rng, -0.3, 2.3),
                       ng_shape_random(&rng, -0.3, 3.3)};
        if (box_distance(p) < -0.25)
        {
            continue; /* deep inside: equidistant from several faces */
        }
        ng_projection pr;
        assert_int_equal(ng_project_point(s, p, 2.0, -1, NULL, &pr), NG_OK);
        worst = fmax(worst, fabs(pr.gap - box_distance(p)));
        assert_int_equal(ng_project_point(smooth, p, 2.0, -1, NULL, &pr), NG_OK);
        worst_smooth = fmax(worst_smooth, fabs(pr.gap - box_distance(p)));
    }
    REPORT("crease (cube): worst |gap - exact| %.2e with creases, %.2e without",
           worst, worst_smooth);
    assert_true(worst < 1e-12);
    assert_true(worst_smooth > 1e-2);
    ng_surface_destroy(s);
    ng_surface_destroy(smooth);
    ng_shape_free(&m);
}

static void test_crease_tangent_edges(void **state)
{
    (void)state;
    /* every edge of a sphere a crease (feature angle below the facet angle),
     * crease edges along the crease tangents: the two patches of each edge
     * share its curve (watertight) */
    ng_shape m = ng_shape_sphere(2, 1.0);
    ng_surface_input in = ng_shape_input(&m);
    ng_surface_config cfg = ng_surface_config_default();
    cfg.feature_angle = 1;
    cfg.crease_edges = NG_CREASE_TANGENT;
    ng_surface *s = NULL;
    ng_surface_info info;
    assert_int_equal(ng_surface_build(&in, &cfg, &s, &info), NG_OK);
    assert_int_equal(info.n_crease_edges, info.n_edges);
    const double side[3][2] = {{0.3, 0}, {1, 0.3}, {0.7, 0.7}};
    double worst = 0;
    for (size_t t = 0; t < m.n_triangles; ++t)
    {
        for (int k = 0; k < 3; ++k)
        {
            ng_index u = ng_surface_neighbour(s, (ng_index)t, k, NULL);
            double a[3];
            ng_patch_point(s, (ng_index)t, side[k][0], side[k][1], a);
            ng_projection pr;
            ng_project_on_patch(s, u, a, NULL, &pr);
            worst = fmax(worst, pr.distance);
        }
    }
    REPORT("tangent crease edges: neighbours' edge curves apart by %.2e", worst);
    assert_true(worst < 1e-12);
    ng_surface_destroy(s);
    ng_shape_free(&m);
}

/* Closest point of the parabola z = k x^2, y = 0, to p (1D Newton in x,
 * from x = p[0]). */
static double parabola_distance(double k, const double p[3], double *x_out)
{
    double x = p[0];
    for (int it = 0; it < 50; ++it)
    {
        double z = k*x*x - p[2];
        x -= ((x - p[0]) + 2*k*x*z)/(1 + 4*k*k*x*x + 2*k*z);
    }
    *x_out = x;
    double d[3] = {x - p[0], -p[1], k*x*x - p[2]};
    return norm3(d);
}

static void test_collapsed_parametrisation(void **state)
{
    (void)state;
    /* A triangle across the parabolic trough z = k x^2: corners A, E, B at
     * x = -1, 0, 1 on its cross-section y = 0, with the trough's normals
     * there.  Its three Nagata edges are pieces of the one parabola,
     * so the patch is that curve, x(eta, zeta) = P((eta + zeta)/2), x_eta =
     * x_zeta everywhere, although the flat triangle has area 1/4: Newton has
     * no 2D step.  Points 3-5: a good flat triangle at z = -1 below. */
    const double k = 0.25;
    double pts[18] = {-1, 0, k, 0, 0, 0, 1, 0, k,
                      -2, -2, -1, 2, -2, -1, 0, 3, -1};
    double normals[18] = {0};
    for (int v = 0; v < 3; ++v)
    {
        double x = pts[3*v], len = sqrt(1 + 4*k*k*x*x);
        normals[3*v] = -2*k*x/len;
        normals[3*v + 2] = 1/len;
        normals[9 + 3*v + 2] = 1;
    }
    ng_index tris[6] = {0, 1, 2, 3, 4, 5};
    ng_surface_config cfg = ng_surface_config_default();
    cfg.normals = NG_NORMALS_SUPPLIED;
    ng_surface_input in = {3, pts, 1, tris, normals};
    ng_surface *needle = NULL, *both = NULL;
    assert_int_equal(ng_surface_build(&in, &cfg, &needle, NULL), NG_OK);
    in.n_points = 6;
    in.n_triangles = 2;
    assert_int_equal(ng_surface_build(&in, &cfg, &both, NULL), NG_OK);

    double worst_sin = 0, worst_off = 0;
    for (int i = 0; i <= 8; ++i)
    {
        for (int j = 0; j <= i; ++j)
        {
            ng_patch_eval e;
            ng_patch_evaluate(needle, 0, i/8.0, j/8.0, &e);
            double c[3] = {e.x_eta[1]*e.x_zeta[2] - e.x_eta[2]*e.x_zeta[1],
                           e.x_eta[2]*e.x_zeta[0] - e.x_eta[0]*e.x_zeta[2],
                           e.x_eta[0]*e.x_zeta[1] - e.x_eta[1]*e.x_zeta[0]};
            worst_sin = fmax(worst_sin, norm3(c)/(norm3(e.x_eta)*norm3(e.x_zeta)));
            worst_off = fmax(worst_off, fabs(e.x[1]) + fabs(e.x[2] - k*e.x[0]*e.x[0]));
        }
    }

    /* on the collapsed patch alone: every field written (0xff elsewhere) */
    const double p[3] = {0.3, 0.7, 0.15};
    double x_true, d_true = parabola_distance(k, p, &x_true);
    ng_projection on, only, best[2][2];
    memset(&on, 0xff, sizeof on);
    ng_status st_on = ng_project_on_patch(needle, 0, p, NULL, &on);
    memset(&only, 0xff, sizeof only);
    ng_status st_only = ng_project_point(needle, p, 2.0, -1, NULL, &only);
    /* with the good patch within the radius, 1.15 from P, farther than the
     * collapsed patch's stop: by the hierarchy (which must not prune the
     * good patch by the collapsed one's distance) and by brute force,
     * without and with the collapsed patch as the warm start */
    ng_status st_best[2][2];
    for (int m = 0; m < 2; ++m)
    {
        ng_project_config pc = ng_project_config_default();
        pc.search = m ? NG_SEARCH_BRUTE_FORCE : NG_SEARCH_BVH;
        for (int w = 0; w < 2; ++w)
        {
            memset(&best[m][w], 0xff, sizeof best[m][w]);
            st_best[m][w] = ng_project_point(both, p, 2.0, w ? 0 : -1, &pc, &best[m][w]);
        }
    }
    REPORT("collapsed patch (parabola z = x^2/4): sin(x_eta, x_zeta) up to %.1e, "
           "%.1e off the parabola", worst_sin, worst_off);
    REPORT("collapsed patch: %s after %d iterations at x = %.6f, %.2e farther "
           "than the closest point x = %.6f; collapsed %d, gap %.4f",
           ng_strerror(st_on), on.iterations, on.point[0], on.distance - d_true,
           x_true, on.collapsed, on.gap);
    REPORT("collapsed patch the only candidate: %s, patch %d, collapsed %d",
           ng_strerror(st_only), (int)only.patch, only.collapsed);
    REPORT("with a good patch 1.15 below: winner (hierarchy, brute force) x (cold, "
           "warm on the collapsed one) patch %d %d %d %d, gap %.4f %.4f %.4f %.4f",
           (int)best[0][0].patch, (int)best[0][1].patch, (int)best[1][0].patch,
           (int)best[1][1].patch, best[0][0].gap, best[0][1].gap, best[1][0].gap,
           best[1][1].gap);

    assert_true(worst_sin < 1e-14);
    assert_true(worst_off < 1e-15);
    assert_true(on.distance - d_true > 1e-4);   /* the stop is not the minimum */
    assert_int_equal(st_on, NG_OK);
    assert_int_equal(on.collapsed, 1);
    assert_true(isfinite(on.gap) && isfinite(on.normal[0]));
    assert_int_equal(st_only, NG_OK);
    assert_int_equal(only.patch, 0);
    assert_int_equal(only.collapsed, 1);
    for (int m = 0; m < 2; ++m)
    {
        for (int w = 0; w < 2; ++w)
        {
            assert_int_equal(st_best[m][w], NG_OK);
            assert_int_equal(best[m][w].patch, 1);
            assert_int_equal(best[m][w].collapsed, 0);
            assert_true(fabs(best[m][w].gap - 1.15) < 1e-15);
        }
    }
    ng_surface_destroy(needle);
    ng_surface_destroy(both);
}

/* Signed distance to the solid cone of tip (0.5, 0, 0), base disc of radius
 * 0.5 at x = -0.5 (OpenFOAM's simpleShapes cone.stl), positive outside. */
static double cone_gap(const double x[3], double unused)
{
    (void)unused;
    double r = hypot(x[1], x[2]);
    double ex = -1, er = 0.5, len2 = ex*ex + er*er;
    double t = fmin(1, fmax(0, ((x[0] - 0.5)*ex + r*er)/len2));
    double slant = hypot(x[0] - 0.5 - t*ex, r - t*er);
    double base = hypot(x[0] + 0.5, r - fmin(r, 0.5));
    int inside = x[0] >= -0.5 && r <= 0.5*(0.5 - x[0]);
    return inside ? -fmin(slant, base) : fmin(slant, base);
}

/*
 * A CAD cone, meshed as simpleShapes' cone.stl is: the tip, 60 rim points,
 * 60 slivers from the tip and the base disc as a fan of 58 slivers.  The tip
 * is a point where the normals of the generators' triangles span 127
 * degrees, so the tip's one normal (the axis) disagrees with every edge
 * from it, and the rim is a crease.  Every model must stay within the flat
 * facets' own distance of the true cone (their chords inside it by the
 * 6-degree sagitta), and none may bulge out of it by more than a small part
 * of that.
 */
static void test_cad_cone(void **state)
{
    (void)state;
    enum { N = 60 };
    ng_shape m = {N + 1, 2*N - 2, malloc(3*(N + 1)*sizeof(double)),
                  malloc(3*(2*N - 2)*sizeof(ng_index)), NULL};
    m.points[0] = 0.5;
    m.points[1] = m.points[2] = 0;
    for (int i = 0; i < N; ++i)
    {
        double a = 2*TEST_PI*i/N;
        m.points[3*(i + 1)] = -0.5;
        m.points[3*(i + 1) + 1] = 0.5*cos(a);
        m.points[3*(i + 1) + 2] = 0.5*sin(a);
    }
    ng_index *t = m.triangles;
    for (int i = 0; i < N; ++i, t += 3)
    {
        t[0] = 0;
        t[1] = (ng_index)(1 + i);
        t[2] = (ng_index)(1 + (i + 1)%N);
    }
    for (int i = 1; i < N - 1; ++i, t += 3)
    {
        t[0] = 1;
        t[1] = (ng_index)(1 + (i + 1));
        t[2] = (ng_index)(1 + i);
    }
    double sagitta = 0.5*(1 - cos(TEST_PI/N));
    const ng_surface_model models[] = {NG_MODEL_FLAT, NG_MODEL_NAGATA, NG_MODEL_ARC};
    const char *names[] = {"flat", "nagata", "arc"};
    for (int k = 0; k < 3; ++k)
    {
        ng_surface *s = test_build(&m, models[k], NG_NORMALS_JET);
        double outside = 0, inside = 0;
        for (size_t p = 0; p < ng_surface_n_triangles(s); ++p)
        {
            for (int i = 0; i <= 16; ++i)
            {
                for (int j = 0; j <= i; ++j)
                {
                    double x[3];
                    ng_patch_point(s, (ng_index)p, i/16.0, j/16.0, x);
                    double g = cone_gap(x, 0);
                    outside = fmax(outside, g);
                    inside = fmax(inside, -g);
                }
            }
        }
        /* every model keeps the rim (a crease) and the generators (the
         * tip's normal disagrees with them) straight: the error left is
         * the rim's, which the straight-edge estimate must see */
        double estimate = ng_surface_straight_edge_error(s);
        REPORT("cone.stl-like cone, %s: %.2e outside, %.2e inside the cone (6-degree sagitta %.2e); "
               "straight-edge error estimate %.2e", names[k], outside, inside, sagitta, estimate);
        assert_true(inside < 1.01*sagitta);
        assert_true(outside < 0.01*sagitta);
        if (models[k] != NG_MODEL_FLAT)
        {
            assert_true(estimate > 0.9*inside && estimate < 1.5*inside);
        }
        ng_surface_destroy(s);
    }
    ng_shape_free(&m);
}

int run_hardcase_tests(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_point_on_edge),
        cmocka_unit_test(test_point_on_vertex),
        cmocka_unit_test(test_beyond_open_boundary),
        cmocka_unit_test(test_focal_point),
        cmocka_unit_test(test_every_patch_near_focal_points),
        cmocka_unit_test(test_sliver_triangles),
        cmocka_unit_test(test_near_antiparallel_normals),
        cmocka_unit_test(test_crease),
        cmocka_unit_test(test_crease_tangent_edges),
        cmocka_unit_test(test_cad_cone),
        cmocka_unit_test(test_collapsed_parametrisation),
    };
    return cmocka_run_group_tests_name("hard cases", tests, NULL, NULL);
}

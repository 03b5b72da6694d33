/*
 * test_contact.c - the contact law: penalty pressure, no tangential work
 * without friction, stick below the Coulomb limit, slip on it, history
 * carried onto a new tangent plane, a moving tool dragging; a face's mean
 * gap.
 */
#include "tests.h"

static const double up[3] = {0, 0, 1};

static void test_penalty_pressure(void **state)
{
    (void)state;
    ng_contact_law law = {1e3, 1e3, 0};
    double x[3] = {0, 0, 0};
    ng_contact_result r;
    assert_int_equal(ng_contact_evaluate(&law, -2e-3, up, x, NULL, &r), NG_OK);
    assert_true(r.active && !r.slipping);
    assert_true(fabs(r.pressure - 2.0) < 1e-15);
    assert_true(r.traction[2] == r.pressure && r.traction[0] == 0 && r.traction[1] == 0);
    assert_int_equal(ng_contact_evaluate(&law, 1e-3, up, x, NULL, &r), NG_OK);
    assert_true(!r.active && r.pressure == 0 && r.traction[2] == 0);
    assert_int_equal(ng_contact_evaluate(&law, 0.0, up, x, NULL, &r), NG_OK);
    assert_false(r.active);
}

static void test_frictionless_has_no_tangential_part(void **state)
{
    (void)state;
    ng_contact_law law = {1e3, 0, 0}; /* k_t unused without friction */
    ng_contact_history h = {{5, 0, 0}, {-1, 0, 0}};
    double x[3] = {1, 0, 0};
    ng_contact_result r;
    assert_int_equal(ng_contact_evaluate(&law, -1e-3, up, x, &h, &r), NG_OK);
    assert_true(r.traction_t[0] == 0 && r.traction_t[1] == 0 && r.traction_t[2] == 0);
}

static void test_stick_and_slip(void **state)
{
    (void)state;
    /* p = 1, mu = 0.5: limit 0.5; k_t = 100 */
    ng_contact_law law = {1e3, 100, 0.5};
    ng_contact_history h = {{0, 0, 0}, {0, 0, 0}};
    ng_contact_result r;
    double small[3] = {-1e-3, 0, 0}; /* slip 1e-3: trial 0.1 < 0.5: stick */
    assert_int_equal(ng_contact_evaluate(&law, -1e-3, up, small, &h, &r), NG_OK);
    assert_false(r.slipping);
    assert_true(fabs(r.traction_t[0] - 0.1) < 1e-15);
    double big[3] = {0, 0.02, 0};      /* trial -2 along y: slip at 0.5 */
    assert_int_equal(ng_contact_evaluate(&law, -1e-3, up, big, &h, &r), NG_OK);
    assert_true(r.slipping);
    assert_true(fabs(r.traction_t[1] + 0.5) < 1e-15 && r.traction_t[0] == 0);
    /* ratio tangential/normal = mu exactly when slipping */
    assert_true(fabs(fabs(r.traction_t[1])/r.pressure - 0.5) < 1e-15);
}

/* The return map's stiffness across the slip direction: the change of the
 * traction across the slip per unit of body motion across it, by central
 * differences, is k_t times across_stiffness, which is mu p/|t_trial| when
 * slipping (0.5/2 here) and 1 when sticking. */
static void test_across_stiffness(void **state)
{
    (void)state;
    ng_contact_law law = {1e3, 100, 0.5};
    ng_contact_history h = {{0, 0, 0}, {0, 0, 0}};
    const double h_fd = 1e-8;
    const double slips[2] = {0.02, 1e-3};     /* trial 2: slipping; 0.1: stuck */
    const double expected[2] = {0.25, 1};
    for (int k = 0; k < 2; ++k)
    {
        ng_contact_result r, rp, rm;
        double x[3] = {0, slips[k], 0}, xp[3] = {h_fd, slips[k], 0}, xm[3] = {-h_fd, slips[k], 0};
        assert_int_equal(ng_contact_evaluate(&law, -1e-3, up, x, &h, &r), NG_OK);
        assert_int_equal(ng_contact_evaluate(&law, -1e-3, up, xp, &h, &rp), NG_OK);
        assert_int_equal(ng_contact_evaluate(&law, -1e-3, up, xm, &h, &rm), NG_OK);
        double fd = -(rp.traction_t[0] - rm.traction_t[0])/(2*h_fd)/law.tangential_penalty;
        REPORT("%s: across_stiffness %.6f, central difference %.6f",
               r.slipping ? "slipping" : "sticking", r.across_stiffness, fd);
        assert_true(fabs(r.across_stiffness - expected[k]) < 1e-15);
        assert_true(fabs(fd - expected[k]) < 1e-6);
    }
    ng_contact_result r;
    double x[3] = {0, 0.02, 0};
    assert_int_equal(ng_contact_evaluate(&law, 1e-3, up, x, &h, &r), NG_OK);
    assert_true(r.across_stiffness == 0);                /* not in contact */
}

/* Within NG_SLIP_BAND of the limit a point keeps its last state: one that
 * slipped stays on the cone, one that stuck keeps its trial; beyond the band
 * on either side the cone decides. */
static void test_slip_band(void **state)
{
    (void)state;
    ng_contact_law law = {1e3, 100, 0.5};       /* p = 1: limit 0.5 */
    const double x[3] = {0, 0, 0};
    const double b = NG_SLIP_BAND;
    /* trial/limit, then whether it slips after sticking, after slipping */
    const double cases[4][3] = {{1 - 2*b, 0, 0}, {1 - 0.5*b, 0, 1},
                                {1 + 0.5*b, 0, 1}, {1 + 2*b, 1, 1}};
    for (int k = 0; k < 4; ++k)
    {
        for (int was = 0; was <= 1; ++was)
        {
            ng_contact_history h = {{0.5*cases[k][0], 0, 0}, {0, 0, 0}, was};
            ng_contact_result r;
            assert_int_equal(ng_contact_evaluate(&law, -1e-3, up, x, &h, &r), NG_OK);
            const int slips = (int)cases[k][1 + was];
            assert_int_equal(r.slipping, slips);
            assert_true(fabs(r.traction_t[0] - (slips ? 0.5 : 0.5*cases[k][0])) < 1e-15);
        }
    }
}

/* The explicit scheme's relaxed update: each part moves by omega of the
 * way, the pressure by K/(K + k) of the local step and the friction by
 * K/(K + k_t) while sticking, capped by mu p; the law's traction is its
 * fixed point, a released gap eases the pressure off without adhesion. */
static void test_relax_explicit(void **state)
{
    (void)state;
    ng_contact_law law = {3e3, 1e3, 0.5};
    const double K = 1e3, omega = 0.5, gap = -1e-3;       /* p_law = 3 */
    double told[3] = {0.2, 0, 1}, tlaw[3] = {1, 0, 0}, t[3];
    assert_int_equal(ng_contact_relax_explicit(&law, gap, up, K, omega, told, tlaw, 1, t), NG_OK);
    const double p = 1 + 0.5*0.25*(3 - 1);                /* K/(K + k) = 1/4 */
    assert_true(fabs(t[2] - p) < 1e-15);
    assert_true(fabs(t[0] - (0.2 + 0.5*0.5*(1 - 0.2))) < 1e-15); /* K/(K + k_t) = 1/2 */
    assert_int_equal(ng_contact_relax_explicit(&law, gap, up, K, omega, told, tlaw, 0, t), NG_OK);
    assert_true(fabs(t[0] - 0.6) < 1e-15);                /* slipping: omega */
    double big[3] = {100, 0, 0};
    assert_int_equal(ng_contact_relax_explicit(&law, gap, up, K, omega, told, big, 0, t), NG_OK);
    assert_true(fabs(t[0] - 0.5*p) < 1e-15);              /* capped at mu p */
    double over[3] = {1.8, 0, 0};                         /* 1.0: 1.6 mu p */
    assert_int_equal(ng_contact_relax_explicit(&law, gap, up, K, omega, told, over, 0, t), NG_OK);
    assert_true(fabs(t[0] - 0.5*p) < 1e-15);
    double fixed[3] = {1, 0, 3};
    assert_int_equal(ng_contact_relax_explicit(&law, gap, up, K, omega, fixed, tlaw, 0, t), NG_OK);
    assert_true(fabs(t[0] - 1) < 1e-15 && fabs(t[2] - 3) < 1e-15);
    double pressed[3] = {0, 0, 0.01};
    assert_int_equal(ng_contact_relax_explicit(&law, 1e-3, up, K, 1, pressed, tlaw, 0, t), NG_OK);
    assert_true(t[2] == 0 && t[0] == 0);                  /* opened: no adhesion */
    assert_int_equal(ng_contact_relax_explicit(&law, gap, up, 0, omega, told, tlaw, 0, t), NG_ERR_INVALID);
}

static void test_normal_motion_is_no_slip(void **state)
{
    (void)state;
    /* a point that moves along the normal as well as sideways: only the
     * tangential part of its motion is slip.  p = 1, k_t = 100: moving
     * (-1e-3, 0, 5e-3) against normal (0, 0, 1) sticks with traction
     * (0.1, 0, 0), tangent to the surface; counted whole, the motion would
     * give (0.1, 0, -0.5) */
    ng_contact_law law = {1e3, 100, 0.5};
    ng_contact_history h = {{0, 0, 0}, {0, 0, 0}};
    ng_contact_result r;
    double moved[3] = {-1e-3, 0, 5e-3};
    assert_int_equal(ng_contact_evaluate(&law, -1e-3, up, moved, &h, &r), NG_OK);
    assert_false(r.slipping);
    assert_true(fabs(r.traction_t[0] - 0.1) < 1e-15);
    assert_true(r.traction_t[1] == 0 && r.traction_t[2] == 0);
}

static void test_trial_on_the_cone_slips(void **state)
{
    (void)state;
    /* p = 1, mu = 0.5: limit 0.5.  A carried traction 2e-5 below the limit
     * of a point that slipped (a slid point that has not moved yet) is on
     * the cone: slipping, its traction put on the cone; 2e-3 below is
     * inside: sticking */
    ng_contact_law law = {1e3, 100, 0.5};
    double x[3] = {0, 0, 0};
    ng_contact_result r;
    ng_contact_history on = {{0.5*(1 - 2e-5), 0, 0}, {0, 0, 0}, 1};
    assert_int_equal(ng_contact_evaluate(&law, -1e-3, up, x, &on, &r), NG_OK);
    assert_true(r.slipping);
    assert_true(fabs(r.traction_t[0] - 0.5) < 1e-15);
    ng_contact_history inside = {{0.5*(1 - 2e-3), 0, 0}, {0, 0, 0}, 1};
    assert_int_equal(ng_contact_evaluate(&law, -1e-3, up, x, &inside, &r), NG_OK);
    assert_false(r.slipping);
    /* a zero trial (no history, no slip) sticks: no 0/0 */
    ng_contact_history none = {{0, 0, 0}, {0, 0, 0}};
    assert_int_equal(ng_contact_evaluate(&law, -1e-3, up, x, &none, &r), NG_OK);
    assert_false(r.slipping);
    assert_true(r.traction_t[0] == 0 && r.traction_t[1] == 0 && r.traction_t[2] == 0);
}

static void test_history_on_new_plane(void **state)
{
    (void)state;
    /* history traction 0.3 along x in the plane z = 0; the normal tilts by
     * 10 degrees about y: the carried traction keeps magnitude 0.3 and lies
     * in the new plane */
    ng_contact_law law = {1e3, 100, 1.0};
    ng_contact_history h = {{0.3, 0, 0}, {0, 0, 0}};
    double a = 10*TEST_PI/180, m[3] = {sin(a), 0, cos(a)}, x[3] = {0, 0, 0};
    ng_contact_result r;
    assert_int_equal(ng_contact_evaluate(&law, -1e-3, m, x, &h, &r), NG_OK);
    double tm = r.traction_t[0]*m[0] + r.traction_t[2]*m[2];
    double mag = sqrt(r.traction_t[0]*r.traction_t[0] + r.traction_t[2]*r.traction_t[2]);
    assert_true(fabs(tm) < 1e-15 && fabs(mag - 0.3) < 1e-15);
}

static void test_moving_tool_drags(void **state)
{
    (void)state;
    /* the body point fixed in space, the tool moved by +0.01 along x: in the
     * tool's frame the point moved by -0.01, so friction pulls it along +x */
    ng_contact_law law = {1e3, 100, 0.2};
    ng_contact_history h = {{0, 0, 0}, {0, 0, 0}};
    double in_tool_frame[3] = {-0.01, 0, 0};
    ng_contact_result r;
    assert_int_equal(ng_contact_evaluate(&law, -1e-3, up, in_tool_frame, &h, &r), NG_OK);
    assert_true(r.slipping && fabs(r.traction_t[0] - 0.2) < 1e-15);
}

/* The stick target: a tangential spring k_t anchored at the body point plus
 * stick_offset gives the trial traction there, and the law's traction at
 * any other stuck position x' (t = k_t (x + offset - x') in the tangent
 * plane), also on a tilted plane where the history is carried over; a
 * slipping point has none. */
static void test_stick_offset(void **state)
{
    (void)state;
    ng_contact_law law = {1e3, 100, 0.5};       /* p = 1: limit 0.5 */
    const double s = sin(0.1), c = cos(0.1);
    const double normals[2][3] = {{0, 0, 1}, {s, 0, c}};
    for (int k = 0; k < 2; ++k)
    {
        const double *m = normals[k];
        ng_contact_history h = {{0.2, 0, 0}, {0, 0, 0}, 0};
        const double x[3] = {1e-3, 5e-4, 0}, x2[3] = {1.2e-3, 6e-4, 0};
        ng_contact_result r, r2;
        assert_int_equal(ng_contact_evaluate(&law, -1e-3, m, x, &h, &r), NG_OK);
        assert_int_equal(ng_contact_evaluate(&law, -1e-3, m, x2, &h, &r2), NG_OK);
        assert_false(r.slipping || r2.slipping);
        double err = 0, err2 = 0, spring[3];
        for (int i = 0; i < 3; ++i)
        {
            spring[i] = law.tangential_penalty*(x[i] + r.stick_offset[i] - x2[i]);
        }
        const double sn = spring[0]*m[0] + spring[1]*m[1] + spring[2]*m[2];
        for (int i = 0; i < 3; ++i)
        {
            spring[i] -= sn*m[i];                       /* tangent plane */
        }
        for (int i = 0; i < 3; ++i)
        {
            err = fmax(err, fabs(law.tangential_penalty*r.stick_offset[i] - r.traction_t[i]));
            err2 = fmax(err2, fabs(spring[i] - r2.traction_t[i]));
        }
        REPORT("normal %d: k_t offset - t %.1e, spring at x' - t(x') %.1e", k, err, err2);
        assert_true(err < 2e-16 && err2 < 2e-16);
    }
    ng_contact_history h = {{0, 0, 0}, {0, 0, 0}, 0};
    const double far[3] = {0, 0.02, 0};
    ng_contact_result r;
    assert_int_equal(ng_contact_evaluate(&law, -1e-3, up, far, &h, &r), NG_OK);
    assert_true(r.slipping && r.stick_offset[0] == 0 && r.stick_offset[1] == 0
                && r.stick_offset[2] == 0);
}

static void test_invalid_law(void **state)
{
    (void)state;
    double x[3] = {0, 0, 0};
    ng_contact_result r;
    ng_contact_law bad[3] = {{0, 1, 0}, {1, 1, -0.1}, {1, 0, 0.3}};
    for (int i = 0; i < 3; ++i)
    {
        assert_int_equal(ng_contact_evaluate(&bad[i], -1, up, x, NULL, &r), NG_ERR_INVALID);
        assert_true(r.pressure == 0);
    }
    ng_contact_law law = {1, 1, 0};
    assert_int_equal(ng_contact_evaluate(&law, NAN, up, x, NULL, &r), NG_ERR_INVALID);
}

/* A skewed quad in the plane z = 0.1 x + 0.2 y and its area centroid (the fan from any
 * point of a planar polygon gives the same), and a gap linear on it */
static const double quad[4][3] = {{0, 0, 0}, {1.3, 0.1, 0.15}, {1.1, 0.9, 0.29}, {-0.2, 1.2, 0.22}};
static const double slope[3] = {0.8, -0.5, 0.1};

static double linear_gap(const double x[3], double level)
{
    return level + slope[0]*x[0] + slope[1]*x[1] + slope[2]*x[2];
}

static void quad_centroid(double c[3])
{
    double area = 0;
    c[0] = c[1] = c[2] = 0;
    for (int k = 1; k < 3; ++k)
    {
        double e0[3], e1[3], n[3];
        for (int d = 0; d < 3; ++d)
        {
            e0[d] = quad[k][d] - quad[0][d];
            e1[d] = quad[k + 1][d] - quad[0][d];
        }
        n[0] = e0[1]*e1[2] - e0[2]*e1[1];
        n[1] = e0[2]*e1[0] - e0[0]*e1[2];
        n[2] = e0[0]*e1[1] - e0[1]*e1[0];
        const double a = 0.5*sqrt(n[0]*n[0] + n[1]*n[1] + n[2]*n[2]);
        for (int d = 0; d < 3; ++d)
        {
            c[d] += a*(quad[0][d] + quad[k][d] + quad[k + 1][d])/3;
        }
        area += a;
    }
    for (int d = 0; d < 3; ++d)
    {
        c[d] /= area;
    }
}

/* The mean over the quad of x.H x, by the midpoints of a 400x400
 * subdivision of its triangles (0,1,2) and (0,2,3) */
static double quad_mean_by_sampling(const double H[3])
{
    const int m = 400;
    double sum = 0, total = 0;
    for (int t = 0; t < 2; ++t)
    {
        const double *a = quad[0], *b = quad[t + 1], *c = quad[t + 2];
        double e0[3], e1[3], n[3];
        for (int d = 0; d < 3; ++d)
        {
            e0[d] = b[d] - a[d];
            e1[d] = c[d] - a[d];
        }
        n[0] = e0[1]*e1[2] - e0[2]*e1[1];
        n[1] = e0[2]*e1[0] - e0[0]*e1[2];
        n[2] = e0[0]*e1[1] - e0[1]*e1[0];
        const double w = 0.5*sqrt(n[0]*n[0] + n[1]*n[1] + n[2]*n[2])/(m*m);
        for (int i = 0; i < m; ++i)
        {
            for (int j = 0; i + j < m; ++j)
            {
                for (int down = 0; down < 2 && !(down && i + j == m - 1); ++down)
                {
                    const double u = (i + (down ? 2.0 : 1.0)/3)/m, v = (j + (down ? 2.0 : 1.0)/3)/m;
                    double g = 0;
                    for (int d = 0; d < 3; ++d)
                    {
                        const double x = a[d] + u*e0[d] + v*e1[d];
                        g += H[d]*x*x;
                    }
                    sum += w*g;
                    total += w;
                }
            }
        }
    }
    return sum/total;
}

/* The mean gap over a face: a gap linear on a skewed quad in a tilted plane
 * gives its centroid's; a quadratic one is near its exact mean (exact on
 * parallelograms), where the centre alone errs by 0.093; bad input is
 * refused */
static void test_face_gap(void **state)
{
    (void)state;
    double centre[3], g[4], mean;
    quad_centroid(centre);
    for (int k = 0; k < 4; ++k)
    {
        g[k] = linear_gap(quad[k], 0.3);
    }
    assert_int_equal(ng_contact_face_gap(4, quad, centre, linear_gap(centre, 0.3), g, &mean),
                     NG_OK);
    assert_true(fabs(mean - linear_gap(centre, 0.3)) < 1e-14);
    const double H[3] = {0.5, 0.25, 0};
    for (int k = 0; k < 4; ++k)
    {
        g[k] = H[0]*quad[k][0]*quad[k][0] + H[1]*quad[k][1]*quad[k][1];
    }
    const double gc = H[0]*centre[0]*centre[0] + H[1]*centre[1]*centre[1];
    assert_int_equal(ng_contact_face_gap(4, quad, centre, gc, g, &mean), NG_OK);
    const double exact = quad_mean_by_sampling(H);
    REPORT("quadratic gap on a skewed quad: mean %.6f, exact %.6f, centre %.6f", mean, exact, gc);
    assert_true(fabs(mean - exact) < 1e-2 && exact - gc > 0.09);
    g[3] = NAN;
    assert_int_equal(ng_contact_face_gap(2, quad, centre, 0, g, &mean), NG_ERR_INVALID);
    assert_int_equal(ng_contact_face_gap(4, quad, centre, 0, g, &mean), NG_ERR_INVALID);
    const double line[3][3] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    g[3] = 0;
    assert_int_equal(ng_contact_face_gap(3, line, line[1], 0, g, &mean), NG_ERR_INVALID);
}

int run_contact_tests(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_penalty_pressure),
        cmocka_unit_test(test_frictionless_has_no_tangential_part),
        cmocka_unit_test(test_stick_and_slip),
        cmocka_unit_test(test_across_stiffness),
        cmocka_unit_test(test_slip_band),
        cmocka_unit_test(test_relax_explicit),
        cmocka_unit_test(test_normal_motion_is_no_slip),
        cmocka_unit_test(test_trial_on_the_cone_slips),
        cmocka_unit_test(test_history_on_new_plane),
        cmocka_unit_test(test_moving_tool_drags),
        cmocka_unit_test(test_stick_offset),
        cmocka_unit_test(test_invalid_law),
        cmocka_unit_test(test_face_gap),
    };
    return cmocka_run_group_tests_name("contact", tests, NULL, NULL);
}

/*
 * test_patch.c - Nagata patches interpolate their vertices with the vertex
 * normals as patch normals; planar patches are exactly flat; the edge
 * coefficient is exact on circular arcs and its guard bounds inconsistent
 * normals.
 */
#include <string.h>

#include "tests.h"

/* For every patch: x at the corners equals the vertices, and x_eta, x_zeta
 * are orthogonal to the corner normal at each corner (patch normal = vertex
 * normal).  Returns the worst |tangent.n|/|tangent|. */
static double check_interpolation(const ng_surface *s, const ng_shape *m)
{
    const double corners[3][2] = {{0, 0}, {1, 0}, {1, 1}};
    double worst = 0;
    for (size_t t = 0; t < m->n_triangles; ++t)
    {
        for (int k = 0; k < 3; ++k)
        {
            ng_patch_eval e;
            ng_patch_evaluate(s, (ng_index)t, corners[k][0], corners[k][1], &e);
            const double *v = m->points + 3*m->triangles[3*t + k];
            assert_true(dist3(e.x, v) <= 1e-15*4);
            double n[3];
            ng_surface_corner_normal(s, (ng_index)t, k, n);
            worst = fmax(worst, fabs(dot3(e.x_eta, n))/norm3(e.x_eta));
            worst = fmax(worst, fabs(dot3(e.x_zeta, n))/norm3(e.x_zeta));
            assert_true(dot3(e.normal, n) > 1 - 1e-12);
        }
    }
    return worst;
}

static void test_vertices_and_normals_sphere(void **state)
{
    (void)state;
    ng_shape m = ng_shape_sphere(2, 1.0);
    ng_normal_weighting kinds[3] = {NG_NORMALS_ANGLE, NG_NORMALS_EQUAL, NG_NORMALS_SUPPLIED};
    for (int i = 0; i < 3; ++i)
    {
        ng_surface *s = test_build(&m, NG_MODEL_NAGATA, kinds[i]);
        assert_int_equal(ng_surface_get_info(s)->n_guarded_edges, 0);
        double worst = check_interpolation(s, &m);
        REPORT("sphere, weighting %d: worst |x_a.n|/|x_a| at vertices %.2e", i, worst);
        assert_true(worst < 1e-12);
        ng_surface_destroy(s);
    }
    ng_shape_free(&m);
}

static void test_planar_patch_is_flat(void **state)
{
    (void)state;
    /* a jittered grid on a tilted plane: all computed normals agree, every
     * edge coefficient is zero and the patch is the flat triangle */
    unsigned long long rng = 7;
    const int n = 6;
    double pts[(n + 1)*(n + 1)*3];
    ng_index tris[2*n*n*3];
    const double e1[3] = {0.8, 0.0, 0.6}, e2[3] = {0.0, 1.0, 0.0};
    for (int j = 0; j <= n; ++j)
    {
        for (int i = 0; i <= n; ++i)
        {
            double u = i + (i > 0 && i < n ? ng_shape_random(&rng, -0.3, 0.3) : 0);
            double v = j + (j > 0 && j < n ? ng_shape_random(&rng, -0.3, 0.3) : 0);
            for (int k = 0; k < 3; ++k)
            {
                pts[3*(j*(n + 1) + i) + k] = 5 + u*e1[k] + v*e2[k];
            }
        }
    }
    int t = 0;
    for (int j = 0; j < n; ++j)
    {
        for (int i = 0; i < n; ++i)
        {
            ng_index a = j*(n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
            ng_index q[6] = {a, b, c, a, c, d};
            memcpy(tris + 6*t++, q, sizeof q);
        }
    }
    ng_surface_input in = {(n + 1)*(n + 1), pts, 2*n*n, tris, NULL};
    ng_surface *s = NULL;
    assert_int_equal(ng_surface_build(&in, NULL, &s, NULL), NG_OK);
    double worst = 0;
    for (ng_index p = 0; p < 2*n*n; ++p)
    {
        for (int k = 0; k < 3; ++k)
        {
            double c[3];
            ng_surface_edge_coeff(s, p, k, c);
            assert_true(norm3(c) == 0);
        }
        const double *a = pts + 3*tris[3*p], *b = pts + 3*tris[3*p + 1],
                     *c = pts + 3*tris[3*p + 2];
        for (double eta = 0; eta <= 1; eta += 0.125)
        {
            for (double zeta = 0; zeta <= eta; zeta += 0.125)
            {
                double x[3], flat[3];
                ng_patch_point(s, p, eta, zeta, x);
                for (int k = 0; k < 3; ++k)
                {
                    flat[k] = a[k]*(1 - eta) + b[k]*(eta - zeta) + c[k]*zeta;
                }
                worst = fmax(worst, dist3(x, flat));
            }
        }
    }
    REPORT("planar patch: max |x - flat| = %.2e", worst);
    assert_true(worst < 1e-14*10);
    ng_surface_destroy(s);
}

static void test_circular_arc(void **state)
{
    (void)state;
    /* an arc of 22.5 degrees on the unit circle: c normal to d with
     * |c| = tan(theta/2)|d|; the largest radial error, at the middle, is
     * (cos(theta/2) + sec(theta/2))/2 - 1 of R for the parabola and
     * 1 - cos(theta/2) for the chord */
    const double th = 22.5*TEST_PI/180;
    double x0[3] = {1, 0, 0}, x1[3] = {cos(th), sin(th), 0};
    double c[3];
    assert_int_equal(ng_edge_coeff(x0, x1, x0, x1, NULL, c), NG_EDGE_EXACT);
    double d[3] = {x1[0] - x0[0], x1[1] - x0[1], 0};
    assert_true(fabs(dot3(c, d)) < 1e-15);
    assert_true(fabs(norm3(c) - tan(th/2)*norm3(d)) < 1e-15);
    double worst = 0, worst_flat = 0;
    for (int i = 0; i <= 1000; ++i)
    {
        double t = i/1000.0, x[3], f[3];
        for (int k = 0; k < 3; ++k)
        {
            x[k] = x0[k] + (d[k] - c[k])*t + c[k]*t*t;
            f[k] = x0[k] + d[k]*t;
        }
        worst = fmax(worst, fabs(norm3(x) - 1));
        worst_flat = fmax(worst_flat, fabs(norm3(f) - 1));
    }
    REPORT("22.5 deg arc: Nagata %.3e R, chord %.3e R", worst, worst_flat);
    assert_true(fabs(worst - ((cos(th/2) + 1/cos(th/2))/2 - 1)) < 1e-12);
    assert_true(fabs(worst_flat - (1 - cos(th/2))) < 1e-12);
}

/* The raw Nagata formula, no guard, for comparison. */
static double raw_coeff_ratio(const double n0[3], const double n1[3], const double d[3])
{
    double a = dot3(n0, n1), den = 1 - a*a;
    double f0 = (dot3(n0, d) + a*dot3(n1, d))/den, f1 = (a*dot3(n0, d) + dot3(n1, d))/den;
    double c[3];
    for (int k = 0; k < 3; ++k)
    {
        c[k] = f0*n0[k] - f1*n1[k];
    }
    return norm3(c)/norm3(d);
}

static void check_guarded(const double n0[3], const double n1[3], const char *what)
{
    double x0[3] = {0, 0, 0}, x1[3] = {1, 0, 0}, d[3] = {1, 0, 0}, c[3];
    double raw = raw_coeff_ratio(n0, n1, d);
    ng_edge_guard g = ng_edge_coeff(x0, x1, n0, n1, NULL, c);
    REPORT("%s: a = %.6f, raw |c|/|d| = %.1f, guarded |c|/|d| = %.3f, c.d/|d|^2 = %.3f",
           what, dot3(n0, n1), raw, norm3(c), dot3(c, d));
    assert_true(raw > 30);
    assert_int_equal(g, NG_EDGE_LIMITED);
    assert_true(norm3(c) <= 1.0 + 1e-15);
    assert_true(fabs(dot3(c, d)) <= 0.5 + 1e-15);
    /* the curve runs forward: tangents d -+ c have positive components on d */
    assert_true(dot3(d, d) - dot3(c, d) > 0 && dot3(d, d) + dot3(c, d) > 0);
}

static void test_guard_near_parallel(void **state)
{
    (void)state;
    /* normals tilted off the edge normal (n.d != 0) and 0.99995 parallel */
    const double tilt = 0.3, phi = acos(0.99995);
    double n0[3] = {sin(tilt), 0, cos(tilt)};
    double n1[3] = {sin(tilt)*cos(phi), sin(tilt)*sin(phi), cos(tilt)};
    /* rotate n1 about z by phi keeps n0.n1 = cos^2 + sin^2 cos(phi): solve for
     * the angle giving a = 0.99995 exactly */
    double cphi = (0.99995 - cos(tilt)*cos(tilt))/(sin(tilt)*sin(tilt));
    n1[0] = sin(tilt)*cphi;
    n1[1] = sin(tilt)*sqrt(1 - cphi*cphi);
    assert_true(fabs(dot3(n0, n1) - 0.99995) < 1e-12);
    check_guarded(n0, n1, "near-parallel normals");
    double m1[3] = {-n1[0], -n1[1], -n1[2]};
    check_guarded(n0, m1, "near-antiparallel normals");
    /* exactly parallel: a straight edge */
    double x0[3] = {0, 0, 0}, x1[3] = {1, 0, 0}, c[3];
    assert_int_equal(ng_edge_coeff(x0, x1, n0, n0, NULL, c), NG_EDGE_PARALLEL);
    assert_true(norm3(c) == 0);
}

static void test_guard_limits_exactly(void **state)
{
    (void)state;
    /* n0 normal to the edge d = (1, 0, 0), n1 tilted by 10 degrees along it:
     * the raw coefficient is c = (a n0 - n1)/sin = (-1, 0, 0), all along d.
     * With the arc bound out of the way (max_arc_ratio 1e6) the tangential
     * limit leaves c.d = -max_tangent_ratio |d|^2 = -0.5 exactly; with the
     * defaults the arc bound binds first, |c| = 4 tan(5 deg) |d| */
    const double t = 10*TEST_PI/180;
    double x0[3] = {0, 0, 0}, x1[3] = {1, 0, 0}, n0[3] = {0, 0, 1};
    double n1[3] = {sin(t), 0, cos(t)}, c[3];
    ng_surface_config cfg = ng_surface_config_default();
    cfg.max_arc_ratio = 1e6;
    assert_int_equal(ng_edge_coeff(x0, x1, n0, n1, &cfg, c), NG_EDGE_LIMITED);
    REPORT("guard, tangential limit alone: c = (%.15f, %.1e, %.1e)", c[0], c[1], c[2]);
    assert_true(fabs(c[0] + 0.5) < 1e-14 && fabs(c[1]) < 1e-14 && fabs(c[2]) < 1e-14);
    assert_int_equal(ng_edge_coeff(x0, x1, n0, n1, NULL, c), NG_EDGE_LIMITED);
    REPORT("guard, defaults: |c| = %.15f, 4 tan(5 deg) = %.15f", norm3(c), 4*tan(t/2));
    assert_true(fabs(norm3(c) - 4*tan(t/2)) < 1e-14);
}

static void test_flat_model(void **state)
{
    (void)state;
    ng_shape m = ng_shape_sphere(1, 2.0);
    ng_surface *s = test_build(&m, NG_MODEL_FLAT, NG_NORMALS_ANGLE);
    double worst = 0;
    for (size_t t = 0; t < m.n_triangles; ++t)
    {
        const double *a = m.points + 3*m.triangles[3*t];
        const double *b = m.points + 3*m.triangles[3*t + 1];
        const double *c = m.points + 3*m.triangles[3*t + 2];
        double x[3], f[3];
        ng_patch_point(s, (ng_index)t, 0.7, 0.2, x);
        for (int k = 0; k < 3; ++k)
        {
            f[k] = a[k]*0.3 + b[k]*0.5 + c[k]*0.2;
        }
        worst = fmax(worst, dist3(x, f));
    }
    assert_true(worst < 1e-15*8);
    ng_surface_destroy(s);
    ng_shape_free(&m);
}

static void test_box_contains_patch(void **state)
{
    (void)state;
    ng_shape m = ng_shape_sphere(1, 1.0);
    ng_surface *s = test_build(&m, NG_MODEL_NAGATA, NG_NORMALS_ANGLE);
    for (size_t t = 0; t < m.n_triangles; ++t)
    {
        double lo[3], hi[3];
        ng_patch_box(s, (ng_index)t, lo, hi);
        for (double eta = 0; eta <= 1; eta += 0.05)
        {
            for (double zeta = 0; zeta <= eta + 1e-12; zeta += 0.05)
            {
                double x[3];
                ng_patch_point(s, (ng_index)t, eta, zeta, x);
                for (int k = 0; k < 3; ++k)
                {
                    assert_true(x[k] >= lo[k] - 1e-15 && x[k] <= hi[k] + 1e-15);
                }
            }
        }
    }
    ng_surface_destroy(s);
    ng_shape_free(&m);
}

static void test_max_normals_exact_on_sphere(void **state)
{
    (void)state;
    /* Max's weights give the exact normal at a point whose neighbours lie on
     * a sphere through it; angle weights do not on the irregular icosphere */
    ng_shape m = ng_shape_sphere(3, 2.0);
    double worst[2] = {0, 0};
    ng_normal_weighting kinds[2] = {NG_NORMALS_MAX, NG_NORMALS_ANGLE};
    for (int w = 0; w < 2; ++w)
    {
        ng_surface *s = test_build(&m, NG_MODEL_NAGATA, kinds[w]);
        for (size_t t = 0; t < m.n_triangles; ++t)
        {
            for (int k = 0; k < 3; ++k)
            {
                double n[3];
                ng_surface_corner_normal(s, (ng_index)t, k, n);
                const double *e = m.normals + 3*m.triangles[3*t + k];
                double d[3] = {n[0] - e[0], n[1] - e[1], n[2] - e[2]};
                worst[w] = fmax(worst[w], norm3(d));
            }
        }
        ng_surface_destroy(s);
    }
    REPORT("sphere normals: Max weights off by %.2e, angle weights by %.2e", worst[0], worst[1]);
    assert_true(worst[0] < 1e-12);
    assert_true(worst[1] > 1e-4);
    ng_shape_free(&m);
}

/* Derivatives against central differences (step h: truncation h^2 times
 * the third derivative, round-off 1e-16/h), both curved models on an
 * irregular sphere at interior points of every patch: first derivatives
 * from x, second from the first. */
static double derivative_error(const ng_surface *s, size_t n_triangles)
{
    const double h = 1e-5, at[3][2] = {{0.3, 0.1}, {0.7, 0.4}, {0.5, 0.45}};
    double worst = 0;
    for (size_t t = 0; t < n_triangles; ++t)
    {
        for (int k = 0; k < 3; ++k)
        {
            double u = at[k][0], v = at[k][1];
            ng_patch_eval e, ep, em, fp, fm;
            ng_patch_evaluate(s, (ng_index)t, u, v, &e);
            ng_patch_evaluate(s, (ng_index)t, u + h, v, &ep);
            ng_patch_evaluate(s, (ng_index)t, u - h, v, &em);
            ng_patch_evaluate(s, (ng_index)t, u, v + h, &fp);
            ng_patch_evaluate(s, (ng_index)t, u, v - h, &fm);
            for (int i = 0; i < 3; ++i)
            {
                double d[6] = {
                    e.x_eta[i] - (ep.x[i] - em.x[i])/(2*h),
                    e.x_zeta[i] - (fp.x[i] - fm.x[i])/(2*h),
                    e.x_eta_eta[i] - (ep.x_eta[i] - em.x_eta[i])/(2*h),
                    e.x_eta_zeta[i] - (fp.x_eta[i] - fm.x_eta[i])/(2*h),
                    e.x_eta_zeta[i] - (ep.x_zeta[i] - em.x_zeta[i])/(2*h),
                    e.x_zeta_zeta[i] - (fp.x_zeta[i] - fm.x_zeta[i])/(2*h)};
                for (int j = 0; j < 6; ++j)
                {
                    worst = fmax(worst, fabs(d[j]));
                }
            }
        }
    }
    return worst;
}

static void test_derivatives_match_differences(void **state)
{
    (void)state;
    ng_shape m = ng_shape_sphere(2, 1.0);
    ng_shape_jitter_sphere(&m, 1.0, 0.3, 1);
    ng_surface_model models[2] = {NG_MODEL_NAGATA, NG_MODEL_ARC};
    for (int k = 0; k < 2; ++k)
    {
        ng_surface *s = test_build(&m, models[k], NG_NORMALS_JET);
        double err = derivative_error(s, m.n_triangles);
        REPORT("%s patches: largest derivative - central difference %.2e",
               k ? "arc" : "Nagata", err);
        assert_true(err < 1e-8);
        ng_surface_destroy(s);
    }
    ng_shape_free(&m);
}

/*
 * A 2D tool: one row of quads on a circle of radius R about the z axis,
 * facets from th0 to th1 [deg] between heights z0 and z1, normals towards
 * the axis, each quad split along one diagonal (split 0 or 1) or the two in
 * turn (2); caps adds an end cap fanned from the axis at each height.  The
 * points are turned by rot (a row-major rotation) to put the extrusion off
 * the axes.
 */
typedef struct strip_mesh
{
    size_t n_points, n_triangles;
    double points[3*128];
    ng_index triangles[3*256];
} strip_mesh;

static void make_strip(strip_mesh *m, int n, double th0, double th1, double z0,
                       double z1, int split, int caps, const double rot[9])
{
    const double R = 64;
    m->n_points = 0;
    m->n_triangles = 0;
    for (int i = 0; i <= n; ++i)
    {
        double a = (th0 + (th1 - th0)*i/n)*TEST_PI/180;
        for (int k = 0; k < 2; ++k)
        {
            double x[3] = {R*cos(a), R*sin(a), k ? z1 : z0};
            double *p = m->points + 3*m->n_points++;
            for (int r = 0; r < 3; ++r) p[r] = rot[3*r]*x[0] + rot[3*r + 1]*x[1] + rot[3*r + 2]*x[2];
        }
    }
    for (int i = 0; i < n; ++i)
    {
        ng_index a0 = 2*i, a1 = 2*i + 1, b0 = 2*i + 2, b1 = 2*i + 3;
        ng_index q0[6] = {a0, b1, b0, a0, a1, b1}, q1[6] = {a0, a1, b0, a1, b1, b0};
        int s = split == 2 ? i%2 : split;
        memcpy(m->triangles + 3*m->n_triangles, s ? q1 : q0, sizeof q0);
        m->n_triangles += 2;
    }
    if (caps)
    {
        for (int k = 0; k < 2; ++k)
        {
            double x[3] = {0, 0, k ? z1 : z0};
            ng_index c = (ng_index)m->n_points;
            double *p = m->points + 3*m->n_points++;
            for (int r = 0; r < 3; ++r) p[r] = rot[3*r]*x[0] + rot[3*r + 1]*x[1] + rot[3*r + 2]*x[2];
            for (int i = 0; i < n; ++i)
            {
                ng_index *t = m->triangles + 3*m->n_triangles++;
                ng_index u = 2*i + k, v = 2*(i + 1) + k;
                t[0] = c;
                t[1] = k ? v : u;
                t[2] = k ? u : v;
            }
        }
    }
}

/* Largest |gap - delta|/R of points delta = 0.1 inside the strip's circle at
 * the height z (before rot), over the middle 60% of its angles. */
static double strip_gap_error(const ng_surface *s, double th0, double th1, double z,
                              const double rot[9])
{
    const double R = 64, delta = 0.1;
    double worst = 0;
    for (int j = 0; j <= 1000; ++j)
    {
        double a = (th0 + (th1 - th0)*(0.2 + 0.6*j/1000))*TEST_PI/180;
        double x[3] = {(R - delta)*cos(a), (R - delta)*sin(a), z}, p[3];
        for (int r = 0; r < 3; ++r) p[r] = rot[3*r]*x[0] + rot[3*r + 1]*x[1] + rot[3*r + 2]*x[2];
        ng_projection pr;
        assert_int_equal(ng_project_point(s, p, 10, -1, NULL, &pr), NG_OK);
        worst = fmax(worst, fabs(pr.gap - delta)/R);
    }
    return worst;
}

/* The arc model on a 2D tool (a strip extruded along e): the swept arc of
 * the profile, so the same surface whichever diagonal split each quad and
 * at every height, within the cubic's error of the circle, O(theta^6) R
 * (5.8e-9 R at 15 degrees); with end caps, and extruded off the axes.
 * Nagata's swept quadratic likewise (its error is the quadratic's).
 * Without the detection (extrusion_tol 0) the cubic triangle's centre
 * leaves 6e-7 R at 15 degrees, depending on the height, and end caps,
 * whose rims are straight creases, pull the strip off the circle by 3e-3 R. */
static void test_arc_swept_strips(void **state)
{
    (void)state;
    const double c = cos(0.3), sn = sin(0.3);
    const double identity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    const double turned[9] = {c, 0, sn, sn*sn, c, -sn*c, -sn*c, sn, c*c};
    const struct { int n; double th0, th1, z0, z1; } strips[2] = {
        {12, 0, 180, 0, 1}, {13, -4, 94, -1, 2}};
    for (int k = 0; k < 2; ++k)
    {
        double first = -1, spread = 0, worst = 0, unswept = 0, capped = 0;
        double nagata_lo = HUGE_VAL, nagata_hi = 0;
        for (int variant = 0; variant < 8; ++variant)
        {
            int split = variant%3, caps = variant >= 3 && variant < 6, off = variant >= 6;
            const double *rot = off ? turned : identity;
            strip_mesh m;
            make_strip(&m, strips[k].n, strips[k].th0, strips[k].th1, strips[k].z0,
                       strips[k].z1, split, caps, rot);
            ng_surface_input in = {m.n_points, m.points, m.n_triangles, m.triangles, NULL};
            ng_surface *nagata = NULL;
            assert_int_equal(ng_surface_build(&in, NULL, &nagata, NULL), NG_OK);
            for (int h = 0; h < 2; ++h)
            {
                double z = strips[k].z0 + (h ? 0.5 : 0.2)*(strips[k].z1 - strips[k].z0);
                double e = strip_gap_error(nagata, strips[k].th0, strips[k].th1, z, rot);
                nagata_lo = fmin(nagata_lo, e);
                nagata_hi = fmax(nagata_hi, e);
            }
            ng_surface_destroy(nagata);
            for (int detect = 1; detect >= 0; --detect)
            {
                ng_surface_config cfg = ng_surface_config_default();
                cfg.model = NG_MODEL_ARC;
                if (!detect) cfg.extrusion_tol = 0;
                ng_surface *s = NULL;
                ng_surface_info info;
                assert_int_equal(ng_surface_build(&in, &cfg, &s, &info), NG_OK);
                double axis[3] = {rot[2], rot[5], rot[8]};
                if (detect)
                {
                    assert_int_equal(info.n_extruded_triangles, 2*strips[k].n);
                    assert_true(fabs(dot3(info.extrusion, axis)) > 1 - 1e-12);
                }
                else
                {
                    assert_int_equal(info.n_extruded_triangles, 0);
                }
                for (int h = 0; h < 2; ++h)
                {
                    double z = strips[k].z0 + (h ? 0.5 : 0.2)*(strips[k].z1 - strips[k].z0);
                    double e = strip_gap_error(s, strips[k].th0, strips[k].th1, z, rot);
                    if (!detect)
                    {
                        if (caps) capped = fmax(capped, e);
                        else unswept = fmax(unswept, e);
                        continue;
                    }
                    if (first < 0) first = e;
                    spread = fmax(spread, fabs(e - first));
                    worst = fmax(worst, e);
                }
                ng_surface_destroy(s);
            }
        }
        double theta = (strips[k].th1 - strips[k].th0)/strips[k].n;
        REPORT("strip of %d facets of %.1f deg: swept arc error %.2e R, spread over splits, "
               "caps, heights and a turned axis %.2e R; cubic triangles %.2e R, "
               "with caps (straight crease rims) %.2e R",
               strips[k].n, theta, worst, spread, unswept, capped);
        /* Nagata's quadratic, swept: (cos(t/2) + sec(t/2))/2 - 1 of R at
         * the facets' middles, with caps too */
        double half = theta*TEST_PI/360, nagata_exact = (cos(half) + 1/cos(half))/2 - 1;
        REPORT("  Nagata: error %.4e R to %.4e R (its quadratic's %.4e R)",
               nagata_lo, nagata_hi, nagata_exact);
        assert_true(nagata_hi - nagata_lo < 1e-6*nagata_exact);
        assert_true(fabs(nagata_hi/nagata_exact - 1) < 0.02);
        /* theta^6 scaling of the 15-degree figure */
        double bound = 2.5e-8*pow(theta/15, 6);
        assert_true(worst < bound);
        assert_true(spread < 1e-3*bound);
        assert_true(unswept > 10*worst);
    }
    /* a closed surface is no strip */
    ng_shape sphere = ng_shape_sphere(2, 1.0);
    ng_surface *s = test_build(&sphere, NG_MODEL_ARC, NG_NORMALS_JET);
    assert_int_equal(ng_surface_get_info(s)->n_extruded_triangles, 0);
    ng_surface_destroy(s);
    ng_shape_free(&sphere);
}

/*
 * A CAD corner below the feature angle: two flat strips of 2 x 2 quads
 * (width x height) meeting at 50 degrees along the z axis, so that the normals along the
 * fold are averaged and tilt one end of each edge across it only.  Both
 * curved models round the fold; the arc model must do so no more than
 * Nagata does (its guarded quadratic where the tangents are 3x apart), in
 * the general path and in the swept one (the sheet is extruded along z).
 * Before the guard, arc left the facets by 10x Nagata's distance here.
 */
static double fold_distance(ng_surface_model model, double extrusion_tol,
                            double width, double height)
{
    double pts[3*15];
    ng_index tris[3*16];
    const double a = 50*TEST_PI/180;
    int np = 0, nt = 0;
    for (int i = 0; i < 5; ++i)         /* two facets each side of the fold */
    {
        for (int k = 0; k < 3; ++k)
        {
            double r = (i - 2)*width, *p = pts + 3*np++;
            p[0] = i <= 2 ? r : r*cos(a);
            p[1] = i <= 2 ? 0 : r*sin(a);
            p[2] = height*k;
        }
    }
    for (int i = 0; i < 4; ++i)         /* two rows of quads */
    {
        for (int k = 0; k < 2; ++k)
        {
            ng_index v00 = 3*i + k, v01 = v00 + 1, v10 = v00 + 3, v11 = v10 + 1;
            ng_index t[6] = {v00, v10, v11, v00, v11, v01};
            memcpy(tris + 3*nt, t, sizeof t);
            nt += 2;
        }
    }
    ng_surface_input in = {(size_t)np, pts, (size_t)nt, tris, NULL};
    ng_surface_config cfg = ng_surface_config_default();
    cfg.model = model;
    cfg.extrusion_tol = extrusion_tol;
    ng_surface *s = NULL, *flat = NULL;
    assert_int_equal(ng_surface_build(&in, &cfg, &s, NULL), NG_OK);
    cfg.model = NG_MODEL_FLAT;
    assert_int_equal(ng_surface_build(&in, &cfg, &flat, NULL), NG_OK);
    double worst = 0;
    for (ng_index t = 0; t < (ng_index)nt; ++t)
    {
        for (int i = 0; i <= 8; ++i)
        {
            for (int j = 0; j <= i; ++j)
            {
                double x[3];
                ng_patch_point(s, t, i/8.0, j/8.0, x);
                ng_projection pr;
                assert_int_equal(ng_project_point(flat, x, 1, t, NULL, &pr), NG_OK);
                worst = fmax(worst, pr.distance);
            }
        }
    }
    ng_surface_destroy(s);
    ng_surface_destroy(flat);
    return worst;
}

static void test_arc_cad_fold(void **state)
{
    (void)state;
    /* facets as wide as tall, and a letter's wall: 0.3 wide, 1 tall */
    const double sizes[2][2] = {{0.5, 0.5}, {0.3, 1.0}};
    for (int k = 0; k < 2; ++k)
    {
        double w = sizes[k][0], h = sizes[k][1];
        double nagata = fold_distance(NG_MODEL_NAGATA, 0, w, h);
        double arc = fold_distance(NG_MODEL_ARC, 0, w, h);
        double nagata_swept = fold_distance(NG_MODEL_NAGATA, 1e-5, w, h);
        double arc_swept = fold_distance(NG_MODEL_ARC, 1e-5, w, h);
        REPORT("50-degree fold below the feature angle, facets %.1f x %.1f, distance from "
               "the facets: Nagata %.3e, arc %.3e; swept Nagata %.3e, arc %.3e",
               w, h, nagata, arc, nagata_swept, arc_swept);
        assert_true(arc <= 1.5*nagata);
        assert_true(arc_swept <= 1.5*nagata_swept);
    }
}

int run_patch_tests(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_max_normals_exact_on_sphere),
        cmocka_unit_test(test_vertices_and_normals_sphere),
        cmocka_unit_test(test_planar_patch_is_flat),
        cmocka_unit_test(test_circular_arc),
        cmocka_unit_test(test_guard_near_parallel),
        cmocka_unit_test(test_guard_limits_exactly),
        cmocka_unit_test(test_flat_model),
        cmocka_unit_test(test_box_contains_patch),
        cmocka_unit_test(test_derivatives_match_differences),
        cmocka_unit_test(test_arc_swept_strips),
        cmocka_unit_test(test_arc_cad_fold),
    };
    return cmocka_run_group_tests_name("patch", tests, NULL, NULL);
}

/*
 * test_body.c - the body's side of the gap (body.h): face-centre offsets to
 * the smoothed boundary against analytic arcs, cylinders and spheres,
 * regular and irregular, open at the patch's outline or closed.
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

/*
 * The family the offsets are judged on: a patch of n_u x n_v quads, each
 * turning by `angle` [rad] in every curved direction, on
 *   ARC       a cylinder of radius R about z, one face along z (a 2D patch:
 *             every point on an open edge),
 *   CYLINDER  the same, n_v faces along z, each as long as it is wide,
 *   SPHERE    a sphere of radius R, longitude u and latitude v about the
 *             equator,
 * with the patch's outline open (a part of a larger body).  Irregular:
 * each point moved along the surface by up to `jitter` of the spacing in
 * each parameter, interior directions only (the outline stays a
 * parameter rectangle); `skew` 0 moves whole columns (the 5.2 contactor's
 * blockMesh arcs), 1 every point on its own (non-planar quads).
 */
typedef enum body_kind { ARC, CYLINDER, SPHERE } body_kind;

typedef struct body_shape
{
    body_kind kind;
    double radius, angle, jitter;
    int skew;
    unsigned long long seed;
    size_t n_u, n_v;
} body_shape;

static double jitter_of(const body_shape *a, double u, double v, int which)
{
    unsigned long long state = a->seed*1000003ULL + (unsigned long long)(1e6*u)*7919
                             + (unsigned long long)(a->skew ? 1e6*v : 0)*104729
                             + (unsigned long long)which*15485863ULL;
    return ng_shape_random(&state, -a->jitter, a->jitter);
}

static void place_body(double u, double v, const void *shape, double x[3])
{
    const body_shape *a = shape;
    if (a->jitter > 0 && u > 0 && u < 1)
    {
        u += jitter_of(a, u, v, 0)/a->n_u;
    }
    if (a->jitter > 0 && a->kind != ARC && v > 0 && v < 1)
    {
        v += jitter_of(a, v, u, 1)/a->n_v;
    }
    double t = a->angle*a->n_u*(u - 0.5) - TEST_PI/2;
    double along = a->angle*a->n_v*(v - 0.5);
    if (a->kind == SPHERE)
    {
        x[0] = a->radius*cos(along)*cos(t);
        x[1] = a->radius*cos(along)*sin(t);
        x[2] = a->radius*sin(along);
    }
    else
    {
        x[0] = a->radius*cos(t);
        x[1] = a->radius*sin(t);
        x[2] = a->radius*along;
    }
}

/* Signed distance of x to the shape, positive outside. */
static double body_gap(const body_shape *a, const double x[3])
{
    return a->kind == SPHERE ? test_sphere_gap(x, a->radius)
                             : test_cylinder_gap(x, a->radius);
}

typedef struct centre_error
{
    double error;   /* largest |gap| of the smoothed centres */
    double flat;    /* largest |gap| of the corner means: the sagitta */
} centre_error;

/* The body's point normals after `sweeps` sweeps of the staged open-point
 * correction, as the condition runs it (ng_body_offsets takes
 * NG_BODY_OPEN_SWEEPS; 0: Max's one-sided sums). */
static void staged_normals(const grid *g, int sweeps, double *normals)
{
    size_t n = g->faces.n_points;
    unsigned char *open = malloc(n);
    double *dirs = malloc(3*n*sizeof *dirs);
    double *eq = malloc(NG_BODY_OPEN_TERMS*n*sizeof *eq);
    assert_int_equal(ng_body_normal_sums(&g->faces, normals), NG_OK);
    for (size_t v = 0; v < n; ++v)
    {
        double *x = normals + 3*v, l = norm3(x);
        x[0] /= l;
        x[1] /= l;
        x[2] /= l;
    }
    assert_int_equal(ng_body_open_points(&g->faces, open), NG_OK);
    assert_int_equal(ng_body_outline_directions(&g->faces, normals, open, dirs), NG_OK);
    for (int k = 0; k < sweeps; ++k)
    {
        memset(eq, 0, NG_BODY_OPEN_TERMS*n*sizeof *eq);
        assert_int_equal(ng_body_open_equations(&g->faces, normals, open, dirs, eq), NG_OK);
        ng_body_open_tilt(n, eq, open, dirs, normals);
    }
    free(open);
    free(dirs);
    free(eq);
}

/* Smoothed centres of a grid with the body's own normals (all stages,
 * open_fix) or the one-sided sums (the open correction skipped). */
static centre_error grid_centre_error(const body_shape *a, int open_fix)
{
    grid g = make_grid(a->n_u, a->kind == ARC ? 1 : a->n_v, place_body, a);
    double *normals = malloc(3*g.faces.n_points*sizeof *normals);
    double *offsets = malloc(3*g.faces.n_faces*sizeof *offsets);
    if (open_fix)
    {
        assert_int_equal(ng_body_offsets(&g.faces, 60, normals, offsets), NG_OK);
    }
    else
    {
        staged_normals(&g, 0, normals);
        assert_int_equal(ng_body_surface_offsets(&g.faces, normals, 60, offsets), NG_OK);
    }
    centre_error e = {0, 0};
    for (size_t f = 0; f < g.faces.n_faces; ++f)
    {
        double x[3], zero[3] = {0, 0, 0};
        smoothed_centre(&g, offsets, f, x);
        e.error = fmax(e.error, fabs(body_gap(a, x)));
        memcpy(offsets + 3*f, zero, sizeof zero);
        smoothed_centre(&g, offsets, f, x);
        e.flat = fmax(e.flat, fabs(body_gap(a, x)));
    }
    free(normals);
    free(offsets);
    free_grid(&g);
    return e;
}

static const char *kind_name(body_kind k)
{
    return k == ARC ? "arc" : k == CYLINDER ? "cylinder" : "sphere";
}

/* Errors of the smoothed centres of shape a at face angles 30, 15 and 7.5
 * degrees (4, 8 and 16 faces each way), against the sagitta, and the
 * order of convergence from 15 to 7.5 degrees. */
static void centre_errors(body_shape a, const char *what, double rel[3], double *order)
{
    double err[3];
    for (int level = 0; level < 3; ++level)
    {
        a.n_u = a.n_v = (size_t)4 << level;
        a.angle = 30*TEST_PI/180/(1 << level);
        centre_error e = grid_centre_error(&a, 1);
        err[level] = e.error;
        rel[level] = e.error/e.flat;
    }
    *order = log2(err[1]/err[2]);
    REPORT("%s %s seed %llu: centre error %.2e, %.2e, %.2e of the sagitta at 30, 15, "
           "7.5-degree faces (order %.2f)", what, kind_name(a.kind), a.seed, rel[0], rel[1],
           rel[2], *order);
}

/*
 * Regular patches and patches irregular by whole rows and columns (the
 * 5.2 contactor's blockMesh arcs, graded meshes; three seeds): on arcs and
 * cylinders Max's sums are exact there, at the open outline once
 * corrected, and so is the centre, at every face angle from 5 to 30
 * degrees.  On spheres the outline's correction converges more slowly
 * (its Jacobi sweeps: exact after 30, 8e-5 of the sagitta at 15 degrees
 * after the ten it takes) and the columns' centres err by up to 4e-4.
 */
static void test_centres_exact_where_normals_are(void **state)
{
    (void)state;
    for (body_kind k = ARC; k <= SPHERE; ++k)
    {
        for (double deg = 5; deg <= 30; deg += 5)
        {
            body_shape a = {k, 3.01, deg*TEST_PI/180, 0, 0, 0, 5, 4};
            centre_error e = grid_centre_error(&a, 1);
            REPORT("regular %s, %2.0f-degree faces: centre error %.2e of the sagitta %.2e R",
                   kind_name(k), deg, e.error/e.flat, e.flat/a.radius);
            /* on the sphere the outline's correction, ten Jacobi sweeps,
             * leaves 2.7e-7 to 3.9e-7 deg^2 of the sagitta (fourth order),
             * 8e-5 at 15 degrees */
            assert_true(e.error < (k == SPHERE ? 1e-6*deg*deg : 1e-10)*e.flat);
        }
        for (unsigned long long seed = 1; seed <= 3; ++seed)
        {
            body_shape a = {k, 3.01, 0, 0.3, 0, seed, 0, 0};
            double rel[3], order;
            centre_errors(a, "irregular columns", rel, &order);
            if (k == SPHERE)
            {
                assert_true(rel[1] < 1e-3 && rel[2] < 1e-3);
            }
            else
            {
                assert_true(rel[0] < 1e-10);
                assert_true(rel[1] < 1e-10 && rel[2] < 1e-10);
            }
        }
    }
}

/* Without the open-boundary correction the outline's faces see one-sided
 * normals, half a face's turn off: their centres err by half the sagitta. */
static void test_open_boundary_matters(void **state)
{
    (void)state;
    for (body_kind k = ARC; k <= SPHERE; ++k)
    {
        body_shape a = {k, 3.01, 7.8*TEST_PI/180, 0, 0, 0, 5, 5};
        centre_error e = grid_centre_error(&a, 0);
        REPORT("regular %s, one-sided open normals: centre error %.3f of the sagitta",
               kind_name(k), e.error/e.flat);
        assert_true(e.error > 0.4*e.flat);
    }
}

/*
 * Every point moved on its own (skewed, non-planar quads; three seeds).
 * With exact normals the centres are exact (checked here); with the body's
 * own normals they are not: Max's sums are exact on spheres whatever the
 * points (the centres err by under 3e-4 of the sagitta, at the outline),
 * but on a cylinder meshed so they err by about a degree at 15-degree
 * faces, and the centres by 5-10% of the sagitta, hardly converging.
 * Measured as the limit it is; better normals for skewed body meshes are
 * still to come.
 */
static void test_skewed_centres(void **state)
{
    (void)state;
    for (unsigned long long seed = 1; seed <= 3; ++seed)
    {
        double rel[3], order;
        body_shape sphere = {SPHERE, 3.01, 0, 0.3, 1, seed, 0, 0};
        centre_errors(sphere, "skewed", rel, &order);
        assert_true(rel[1] < 1e-3 && rel[2] < 1e-3);
        body_shape cylinder = {CYLINDER, 3.01, 0, 0.3, 1, seed, 0, 0};
        centre_errors(cylinder, "skewed", rel, &order);
        assert_true(rel[1] < 0.3 && rel[2] < 0.3);

        cylinder.n_u = cylinder.n_v = 8;
        cylinder.angle = 15*TEST_PI/180;
        grid g = make_grid(8, 8, place_body, &cylinder);
        double *normals = malloc(3*g.faces.n_points*sizeof *normals);
        double *offsets = malloc(3*g.faces.n_faces*sizeof *offsets);
        for (size_t v = 0; v < g.faces.n_points; ++v)
        {
            const double *x = g.points + 3*v;
            double r = hypot(x[0], x[1]);
            normals[3*v] = x[0]/r;
            normals[3*v + 1] = x[1]/r;
            normals[3*v + 2] = 0;
        }
        assert_int_equal(ng_body_surface_offsets(&g.faces, normals, 60, offsets), NG_OK);
        double worst = 0;
        for (size_t f = 0; f < g.faces.n_faces; ++f)
        {
            double x[3];
            smoothed_centre(&g, offsets, f, x);
            worst = fmax(worst, fabs(body_gap(&cylinder, x)));
        }
        REPORT("skewed cylinder seed %llu, exact normals: centre error %.2e R", seed, worst);
        assert_true(worst < 1e-14*cylinder.radius);
        free(normals);
        free(offsets);
        free_grid(&g);
    }
}

/* An elliptic profile x = (2 cos t, sin t) extruded one face along z (a 2D
 * body's patch: every point open), irregular along the profile. */
static void place_ellipse_strip(double u, double v, const void *shape, double x[3])
{
    (void)shape;
    unsigned long long state = 77 + (unsigned long long)(1e6*u)*7919;
    double t = 1.2*(u + (u > 0 && u < 1 ? ng_shape_random(&state, -0.3, 0.3)/12 : 0)) - 2.2;
    x[0] = 2*cos(t);
    x[1] = sin(t);
    x[2] = 0.2*v;
}

/* On a strip one face wide no point but the strip's ends has an anchor
 * inside the patch, and the chain of outline edges along the profile
 * would set every point's tilt along it, which on a profile that is no
 * circle drifts from sweep to sweep.  The points along the profile are
 * tilted across it only (not at all: nothing anchors across a strip), so
 * the normals are the same after 3 sweeps as after 30, and along the
 * profile they are Max's, balanced there. */
static void test_strip_normals_settle(void **state)
{
    (void)state;
    grid g = make_grid(12, 1, place_ellipse_strip, NULL);
    size_t n = g.faces.n_points;
    double *a = malloc(3*n*sizeof *a), *b = malloc(3*n*sizeof *b), *max = malloc(3*n*sizeof *max);
    staged_normals(&g, 3, a);
    staged_normals(&g, 30, b);
    staged_normals(&g, 0, max);
    double drift = 0, moved = 0;
    for (size_t v = 0; v < n; ++v)
    {
        size_t i = v%13;
        drift = fmax(drift, dist3(a + 3*v, b + 3*v));
        if (i > 0 && i < 12)
        {
            moved = fmax(moved, dist3(a + 3*v, max + 3*v));
        }
    }
    REPORT("elliptic strip, 12 irregular faces: normals after 3 and 30 sweeps %.1e apart; "
           "along the profile %.1e from Max's", drift, moved);
    assert_true(drift < 1e-14);
    assert_true(moved < 1e-14);
    free(a);
    free(b);
    free(max);
    free_grid(&g);
}


/* Triangles: a closed sphere (no open edge) of icosahedral triangles, the
 * normals the body's own: every centre on the sphere. */
static void test_sphere_triangles_exact(void **state)
{
    (void)state;
    ng_shape m = ng_shape_sphere(2, 1.5);
    ng_index *start = malloc((m.n_triangles + 1)*sizeof *start);
    for (size_t t = 0; t <= m.n_triangles; ++t)
    {
        start[t] = (ng_index)(3*t);
    }
    ng_body_faces b = {m.n_points, m.points, m.n_triangles, start, m.triangles};
    double *offsets = malloc(3*m.n_triangles*sizeof *offsets);
    assert_int_equal(ng_body_offsets(&b, 60, NULL, offsets), NG_OK);
    double worst = 0, flat = 0;
    for (size_t t = 0; t < m.n_triangles; ++t)
    {
        double x[3], c[3] = {0, 0, 0};
        for (int k = 0; k < 3; ++k)
        {
            for (int d = 0; d < 3; ++d)
            {
                c[d] += m.points[3*m.triangles[3*t + k] + d]/3;
            }
        }
        for (int d = 0; d < 3; ++d)
        {
            x[d] = c[d] + offsets[3*t + d];
        }
        worst = fmax(worst, fabs(test_sphere_gap(x, 1.5)));
        flat = fmax(flat, fabs(test_sphere_gap(c, 1.5)));
    }
    REPORT("sphere, %zu triangles: centre error %.2e of the sagitta %.2e", m.n_triangles,
           worst/flat, flat);
    assert_true(worst < 1e-13*flat);
    free(offsets);
    free(start);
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
    assert_int_equal(ng_body_offsets(&b, 60, NULL, offsets), NG_OK);
    double crease = norm3(offsets) + norm3(offsets + 3);
    assert_int_equal(ng_body_offsets(&b, 120, NULL, offsets), NG_OK);
    double rounded = norm3(offsets);
    REPORT("90-degree fold: offsets %.3e with featureAngle 60, %.3e with 120",
           crease, rounded);
    assert_true(crease < 1e-15);
    assert_true(rounded > 0.01);
}

/* A processor may hold no face of the patch: nothing to do, no error; a
 * face of two corners, a non-finite point and a patch folded onto itself
 * are refused. */
static void test_empty_and_invalid(void **state)
{
    (void)state;
    const ng_index start[] = {0, 2};
    const ng_index corners[] = {0, 1};
    const double pts[] = {0, 0, 0, 1, 0, 0};
    ng_body_faces none = {0, NULL, 0, start, NULL};
    assert_int_equal(ng_body_offsets(&none, 60, NULL, NULL), NG_OK);
    ng_body_faces line = {2, pts, 1, start, corners};
    double offsets[3];
    assert_int_equal(ng_body_offsets(&line, 60, NULL, offsets), NG_ERR_INVALID);
    const double bad[] = {0, 0, 0, 1, 0, 0, NAN, 1, 0};
    const ng_index tri[] = {0, 1, 2};
    const ng_index tri_start[] = {0, 3};
    ng_body_faces nan = {3, bad, 1, tri_start, tri};
    assert_int_equal(ng_body_offsets(&nan, 60, NULL, offsets), NG_ERR_NONFINITE);
    /* a triangle and its reverse: every normal sum is zero, the serial
     * driver and the normalising stage the condition runs refuse alike */
    const double flat[] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const ng_index folded[] = {0, 1, 2, 0, 2, 1};
    const ng_index folded_start[] = {0, 3, 6};
    ng_body_faces fold = {3, flat, 2, folded_start, folded};
    double sums[9], two[6];
    assert_int_equal(ng_body_offsets(&fold, 60, NULL, two), NG_ERR_DEGENERATE);
    assert_int_equal(ng_body_normal_sums(&fold, sums), NG_OK);
    long at = 7;
    assert_int_equal(ng_body_normalise(3, sums, &at), NG_ERR_DEGENERATE);
    assert_int_equal(at, 0);
}

/* The samples near the corners (ng_body_face_samples) lie on the sphere or
 * the cylinder with exact normals, and stay there when the corners are
 * moved off it (as corners averaged from face centres are): every corner
 * moved inward along its normal by b leaves the samples within 0.05 b. */
static void test_face_samples_on_surface(void **state)
{
    (void)state;
    const body_kind kinds[] = {SPHERE, CYLINDER};
    for (int which = 0; which < 2; ++which)
    {
        body_shape a = {kinds[which], 2.0, 15*TEST_PI/180, 0.3, 1, 7, 6, 5};
        grid g = make_grid(a.n_u, a.n_v, place_body, &a);
        size_t np = g.faces.n_points, nf = g.faces.n_faces;
        double *normals = malloc(3*np*sizeof *normals);
        double *centres = malloc(3*nf*sizeof *centres);
        double *samples = malloc(3*4*nf*sizeof *samples);
        const double b = 1e-3*a.radius;
        for (int moved = 0; moved < 2; ++moved)
        {
            for (size_t p = 0; p < np; ++p)
            {
                double *x = g.points + 3*p, *n = normals + 3*p;
                memcpy(n, x, 3*sizeof *n);
                if (a.kind == CYLINDER)
                {
                    n[2] = 0;
                }
                const double r = norm3(n);
                for (int c = 0; c < 3; ++c)
                {
                    n[c] /= r;
                }
                for (int c = 0; c < 3 && moved; ++c)
                {
                    x[c] -= b*n[c];
                }
            }
            /* each face's centre on the surface, along its corner normals' sum */
            for (size_t f = 0; f < nf; ++f)
            {
                double axis[3] = {0, 0, 0}, mean[3] = {0, 0, 0};
                for (int k = 0; k < 4; ++k)
                {
                    for (int c = 0; c < 3; ++c)
                    {
                        axis[c] += normals[3*g.corners[4*f + k] + c];
                        mean[c] += 0.25*g.points[3*g.corners[4*f + k] + c];
                    }
                }
                const double l = norm3(axis);
                double *x = centres + 3*f, r = a.radius;
                if (a.kind == SPHERE)
                {
                    for (int c = 0; c < 3; ++c)
                    {
                        x[c] = r*axis[c]/l;
                    }
                }
                else
                {
                    x[0] = r*axis[0]/l;
                    x[1] = r*axis[1]/l;
                    x[2] = mean[2];
                }
            }
            assert_int_equal(ng_body_face_samples(&g.faces, normals, 60, centres, samples),
                             NG_OK);
            double worst = 0, corners = 0;
            for (size_t f = 0; f < nf; ++f)
            {
                for (int k = 0; k < 4; ++k)
                {
                    worst = fmax(worst, fabs(body_gap(&a, samples + 3*(4*f + k))));
                    corners = fmax(corners, fabs(body_gap(&a, g.points + 3*g.corners[4*f + k])));
                }
            }
            REPORT("%s, irregular 15-degree quads, corners %s: samples off the surface by %.2e R "
                   "(the corners by %.2e R)", kind_name(a.kind), moved ? "moved in by 1e-3 R" : "on it",
                   worst/a.radius, corners/a.radius);
            assert_true(worst < (moved ? 0.05*b : 1e-13*a.radius));
        }
        free(samples);
        free(centres);
        free(normals);
        free_grid(&g);
    }
}

int run_body_tests(void)
{
    const struct CMUnitTest tests[] =
    {
        cmocka_unit_test(test_centres_exact_where_normals_are),
        cmocka_unit_test(test_open_boundary_matters),
        cmocka_unit_test(test_skewed_centres),
        cmocka_unit_test(test_strip_normals_settle),
        cmocka_unit_test(test_sphere_triangles_exact),
        cmocka_unit_test(test_crease_keeps_faces_flat),
        cmocka_unit_test(test_empty_and_invalid),
        cmocka_unit_test(test_face_samples_on_surface),
    };
    return cmocka_run_group_tests_name("body", tests, NULL, NULL);
}

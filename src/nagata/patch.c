/*
 * patch.c - Nagata edge coefficients (with their guard), the arc model's
 * cubic edges and nets, patch polynomials, patch evaluation and control-net
 * boxes.
 */
#include <string.h>

#include "internal.h"

/*
 * The guard.  The edge curve x(t) = x0 + (d - c) t + c t^2 has tangents
 * d - c and d + c at its ends; it runs forward along the chord only while
 * |c.d| < |d|^2 and it stays near the chord while |c| is a fraction of |d|.
 * Consistent normals of a smooth surface give c nearly normal to d with
 * |c| = tan(theta/2)|d| for an arc of angle theta; inconsistent ones (normals
 * almost parallel but not normal to d, one-sided boundary normals) give
 * large c along d, since c ~ tilt/angle: normals that agree to a small angle
 * but tilt the same way along d by as much (estimation noise) give |c| of
 * the order of |d|, however small both are.  So the component of c along d is
 * limited to max_tangent_ratio*|d|, |c| to max_coeff_ratio*|d|, and |c| to
 * max_arc_ratio*tan(theta/2)*|d|, theta the angle between the end normals
 * (cos theta = a): an edge bends at most max_arc_ratio times as much as the
 * circular arc its normals span, so nearly parallel normals give a nearly
 * straight edge whatever their noise.  Returns whether c changed.
 */
static int guard_coeff(double c[3], const double d[3], double a,
                       const ng_surface_config *cfg)
{
    int changed = 0;
    double len = ng_norm(d);
    if (!(len > 0))
    {
        return 0;
    }
    double u[3] = {d[0]/len, d[1]/len, d[2]/len};
    double along = ng_dot(c, u), limit = cfg->max_tangent_ratio*len;
    if (fabs(along) > limit)
    {
        ng_axpy(c, (along > 0 ? limit : -limit) - along, u, c);
        changed = 1;
    }
    double mag = ng_norm(c), cap = cfg->max_coeff_ratio*len;
    if (a > -1 && a < 1)
    {
        /* tan(theta/2) = sqrt((1 - a)/(1 + a)) */
        cap = fmin(cap, cfg->max_arc_ratio*sqrt((1 - a)/(1 + a))*len);
    }
    if (mag > cap)
    {
        ng_scale(c, cap/mag);
        changed = 1;
    }
    return changed;
}

ng_edge_guard ng_edge_coeff(const double x0[3], const double x1[3],
                            const double n0[3], const double n1[3],
                            const ng_surface_config *config, double c[3])
{
    ng_surface_config def = ng_surface_config_default();
    const ng_surface_config *cfg = config ? config : &def;
    double d[3];
    ng_sub(x1, x0, d);
    double a = ng_dot(n0, n1);
    double den = 1 - a*a;
    if (!(den > 1e-14))
    {
        c[0] = c[1] = c[2] = 0;
        return NG_EDGE_PARALLEL;
    }
    double n0d = ng_dot(n0, d), n1d = ng_dot(n1, d);
    double f0 = (n0d + a*n1d)/den, f1 = (a*n0d + n1d)/den;
    for (int i = 0; i < 3; ++i)
    {
        c[i] = f0*n0[i] - f1*n1[i];
    }
    return guard_coeff(c, d, a, cfg) ? NG_EDGE_LIMITED : NG_EDGE_EXACT;
}

/*
 * Crease edge along the crease tangents (Nagata 2005, sec. 4): at each end
 * the curve must run along t = n_left x n_right.  With x'(0) = d - c = alpha
 * t0 and x'(1) = d + c = beta t1, 2d = alpha t0 + beta t1 (least squares for
 * alpha, beta) and c = (beta t1 - alpha t0)/2.  Straight when a tangent is
 * undefined.
 */
static int crease_tangent_coeff(const double d[3], const double t0in[3],
                                const double t1in[3], const ng_surface_config *cfg,
                                double c[3])
{
    double t0[3], t1[3];
    memcpy(t0, t0in, sizeof t0);
    memcpy(t1, t1in, sizeof t1);
    c[0] = c[1] = c[2] = 0;
    if (!(ng_normalise(t0) > 1e-8) || !(ng_normalise(t1) > 1e-8))
    {
        return 0;
    }
    if (ng_dot(t0, d) < 0)
    {
        ng_scale(t0, -1);
    }
    if (ng_dot(t1, d) < 0)
    {
        ng_scale(t1, -1);
    }
    double g01 = ng_dot(t0, t1), det = 1 - g01*g01;
    double r0 = 2*ng_dot(t0, d), r1 = 2*ng_dot(t1, d);
    if (!(det > 1e-12))
    {
        return 0; /* parallel tangents: a straight crease */
    }
    double alpha = (r0 - g01*r1)/det, beta = (r1 - g01*r0)/det;
    for (int i = 0; i < 3; ++i)
    {
        c[i] = 0.5*(beta*t1[i] - alpha*t0[i]);
    }
    /* the tangents' angle plays the normals' part in the arc bound */
    return guard_coeff(c, d, g01, cfg);
}

/*
 * Tangent of the arc model's edge at an end with normal n, the other end's
 * normal m: the chord d in n's tangent plane, its part along the bending
 * direction b (where m tilts to) lengthened by psi/sin(psi), psi the angle
 * between n and m.  On a circle that is the arc's tangent; on a helix about
 * a cylinder (a diagonal edge of a cylinder's triangulation) the chord's
 * projection bends too little, R sin(psi) for the arc length R psi across,
 * and the correction makes it the helix's tangent.
 */
static double arc_tangent(const double d[3], const double n[3], const double m[3],
                          double t[3])
{
    ng_axpy(d, -ng_dot(d, n), n, t);
    double b[3];
    ng_axpy(m, -ng_dot(m, n), n, b);
    double sin_psi = ng_normalise(b);
    if (sin_psi > 1e-8)
    {
        double psi = atan2(sin_psi, ng_dot(n, m)), along = ng_dot(t, b);
        ng_axpy(t, along*(psi/sin_psi - 1), b, t);
    }
    return ng_normalise(t);
}

ng_edge_guard ng_arc_handles(const double x0[3], const double x1[3],
                             const double n0[3], const double n1[3],
                             double h0[3], double h1[3])
{
    double d[3], t0[3], t1[3];
    ng_sub(x1, x0, d);
    double len = ng_norm(d);
    arc_tangent(d, n0, n1, t0);
    arc_tangent(d, n1, n0, t1);
    double c0 = ng_dot(t0, d)/len, c1 = ng_dot(t1, d)/len;
    if (!(c0 > 0.5) || !(c1 > 0.5))
    {
        for (int i = 0; i < 3; ++i)
        {
            h0[i] = d[i]/3;
            h1[i] = -d[i]/3;
        }
        return len > 0 ? NG_EDGE_LIMITED : NG_EDGE_EXACT;
    }
    double half = 0.5*(acos(fmin(1, c0)) + acos(fmin(1, c1)));
    double k = 2*len/(3*(1 + cos(half)));    /* |d|/(3 cos^2(theta/4)) */
    for (int i = 0; i < 3; ++i)
    {
        h0[i] = k*t0[i];
        h1[i] = -k*t1[i];
    }
    return NG_EDGE_EXACT;
}

/*
 * Arc-model crease edge along the crease tangents t0, t1 (n_left x n_right
 * at each end, either sign): handles along them, oriented along d, with the
 * arc length rule of ng_arc_handles for the angle they span; straight when a
 * tangent is undefined or steeper than 60 degrees to the chord.
 */
static int crease_tangent_handles(const double d[3], const double t0in[3],
                                  const double t1in[3], double h0[3], double h1[3])
{
    double t0[3], t1[3], len = ng_norm(d);
    memcpy(t0, t0in, sizeof t0);
    memcpy(t1, t1in, sizeof t1);
    double c0 = ng_normalise(t0) > 1e-8 ? ng_dot(t0, d)/len : 0;
    double c1 = ng_normalise(t1) > 1e-8 ? ng_dot(t1, d)/len : 0;
    if (!(fabs(c0) > 0.5) || !(fabs(c1) > 0.5))
    {
        for (int i = 0; i < 3; ++i)
        {
            h0[i] = d[i]/3;
            h1[i] = -d[i]/3;
        }
        return 1;
    }
    double half = 0.5*(acos(fmin(1, fabs(c0))) + acos(fmin(1, fabs(c1))));
    double k = 2*len/(3*(1 + cos(half)));
    for (int i = 0; i < 3; ++i)
    {
        h0[i] = (c0 > 0 ? k : -k)*t0[i];
        h1[i] = (c1 > 0 ? -k : k)*t1[i];
    }
    return 0;
}

/* The crease tangents n x n_other at both ends of side k of triangle t. */
static void crease_tangents(const ng_surface *s, size_t t, int k, double t0[3],
                            double t1[3])
{
    size_t h = 3*t + k;
    int kb = (k + 1)%3;
    ng_index u = s->neighbours[h];
    int ka = 0;
    while (ka < 3 && s->tris[3*u + ka] != s->tris[h])
    {
        ++ka;
    }
    int kub = 0;
    while (kub < 3 && s->tris[3*u + kub] != s->tris[3*t + kb])
    {
        ++kub;
    }
    ng_cross(s->corner_normals + 3*h, s->corner_normals + 9*u + 3*ka, t0);
    ng_cross(s->corner_normals + 9*t + 3*kb, s->corner_normals + 9*u + 3*kub, t1);
}

/*
 * The guard of an arc edge.  A circular arc leaves its chord at the same
 * angle at both ends, and a smooth convex curve at angles within a factor 2
 * of each other (2 where one end is straight); a cubic handle three times as
 * steep as the other, by more than NG_ARC_SKEW_FLOOR, comes from a normal
 * averaged across a corner of a CAD part below the feature angle, tilted at
 * one end of a straight edge only.  Such an edge is Nagata's guarded
 * quadratic, degree-raised: h0 = (d - c)/3, h1 = -(d + c)/3 (its guard
 * keeps that edge nearly straight).  The cubic arc would follow the tangents
 * it was given, and bulged OpenFOAM's opencfd_text by 11% of an edge off
 * its flat faces, where Nagata stays within 0.05%.  Returns whether it
 * changed the handles.
 */
static int guard_handles(const double x0[3], const double x1[3], const double n0[3],
                         const double n1[3], const ng_surface_config *cfg,
                         double h0[3], double h1[3])
{
    double c[3], d[3], len0 = ng_norm(h0), len1 = ng_norm(h1);
    ng_sub(x1, x0, d);
    double len = ng_norm(d);
    if (!(len0 > 0) || !(len1 > 0) || !(len > 0))
    {
        return 0;
    }
    double a0 = acos(fmax(-1, fmin(1, ng_dot(h0, d)/(len0*len))));
    double a1 = acos(fmax(-1, fmin(1, -ng_dot(h1, d)/(len1*len))));
    if (fmax(a0, a1) <= 3*fmin(a0, a1) + NG_ARC_SKEW_FLOOR)
    {
        return 0;
    }
    ng_edge_coeff(x0, x1, n0, n1, cfg, c);
    for (int i = 0; i < 3; ++i)
    {
        h0[i] = (d[i] - c[i])/3;
        h1[i] = -(d[i] + c[i])/3;
    }
    return 1;
}

/* Arc-model handles of the edge on side k of triangle t, stored from the
 * edge's lower point index. */
static void arc_handles_of_side(ng_surface *s, size_t t, int k)
{
    size_t h = 3*t + k;
    ng_index e = s->tri_edges[h];
    int kb = (k + 1)%3;
    ng_index a = s->tris[h], b = s->tris[3*t + kb];
    const double *x0 = s->points + 3*a, *x1 = s->points + 3*b;
    double h0[3], h1[3], d[3];
    int guarded = 0;
    ng_sub(x1, x0, d);
    s->edge_c[3*e] = s->edge_c[3*e + 1] = s->edge_c[3*e + 2] = 0;
    if (s->edge_flags[e] & NG_EDGE_CREASE)
    {
        if (s->config.crease_edges == NG_CREASE_TANGENT)
        {
            double t0[3], t1[3];
            crease_tangents(s, t, k, t0, t1);
            guarded = crease_tangent_handles(d, t0, t1, h0, h1);
        }
        else
        {
            for (int i = 0; i < 3; ++i)
            {
                h0[i] = d[i]/3;
                h1[i] = -d[i]/3;
            }
        }
    }
    else
    {
        const double *n0 = s->corner_normals + 3*h, *n1 = s->corner_normals + 9*t + 3*kb;
        guarded = ng_arc_handles(x0, x1, n0, n1, h0, h1) == NG_EDGE_LIMITED;
        guarded |= guard_handles(x0, x1, n0, n1, &s->config, h0, h1);
    }
    if (guarded)
    {
        s->edge_flags[e] |= NG_EDGE_GUARDED;
    }
    int lower_first = a < b;
    memcpy(s->edge_h + 6*e + (lower_first ? 0 : 3), h0, sizeof h0);
    memcpy(s->edge_h + 6*e + (lower_first ? 3 : 0), h1, sizeof h1);
}

/* Coefficient of the edge on side k of triangle t. */
static void edge_coeff_of_side(ng_surface *s, size_t t, int k)
{
    size_t h = 3*t + k;
    ng_index e = s->tri_edges[h];
    double *c = s->edge_c + 3*e;
    int kb = (k + 1)%3;
    const double *x0 = s->points + 3*s->tris[h];
    const double *x1 = s->points + 3*s->tris[3*t + kb];
    const double *n0 = s->corner_normals + 3*h;
    const double *n1 = s->corner_normals + 9*t + 3*kb;

    if (s->config.model == NG_MODEL_FLAT)
    {
        c[0] = c[1] = c[2] = 0;
        return;
    }
    if (s->edge_flags[e] & NG_EDGE_CREASE)
    {
        c[0] = c[1] = c[2] = 0;
        if (s->config.crease_edges == NG_CREASE_TANGENT)
        {
            double t0[3], t1[3], d[3];
            crease_tangents(s, t, k, t0, t1);
            ng_sub(x1, x0, d);
            if (crease_tangent_coeff(d, t0, t1, &s->config, c))
            {
                s->edge_flags[e] |= NG_EDGE_GUARDED;
            }
        }
        return;
    }
    if (ng_edge_coeff(x0, x1, n0, n1, &s->config, c) == NG_EDGE_LIMITED)
    {
        s->edge_flags[e] |= NG_EDGE_GUARDED;
    }
}

/* Exponents of (b1, b2, b3) of the arc net's entries (arc_net order). */
static const int arc_exponents[10][3] = {{3, 0, 0}, {0, 3, 0}, {0, 0, 3},
                                         {2, 1, 0}, {1, 2, 0}, {0, 2, 1},
                                         {0, 1, 2}, {1, 0, 2}, {2, 0, 1}, {1, 1, 1}};

static int arc_entry(int i, int j, int l)
{
    for (int c = 0; c < 10; ++c)
    {
        if (arc_exponents[c][0] == i && arc_exponents[c][1] == j && arc_exponents[c][2] == l)
        {
            return c;
        }
    }
    return -1;
}

/* The derivative of the cubic net at barycentric b along delta (sum 0),
 * without P111's part, and the factor of P111 in it. */
static void arc_derivative(const double net[30], const double b[3], const double delta[3],
                           double d[3], double *c111)
{
    d[0] = d[1] = d[2] = 0;
    *c111 = 0;
    static const int quad[6][3] = {{2, 0, 0}, {0, 2, 0}, {0, 0, 2}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}};
    for (int q = 0; q < 6; ++q)
    {
        const int *e = quad[q];
        double bern = (e[0] == 1 || e[1] == 1 || e[2] == 1 ? 2.0 : 1.0)
                    * pow(b[0], e[0])*pow(b[1], e[1])*pow(b[2], e[2]);
        for (int k = 0; k < 3; ++k)
        {
            int x[3] = {e[0], e[1], e[2]};
            ++x[k];
            int c = arc_entry(x[0], x[1], x[2]);
            double w = 3*bern*delta[k];
            if (c == 9)
            {
                *c111 += w;
            }
            else
            {
                ng_axpy(d, w, net + 3*c, d);
            }
        }
    }
}

/*
 * The centre point P111 from the edges' midpoint normals.  Along an edge the
 * patch's tangent plane is fixed at the ends (the corner normals) and free
 * inside; with PN's P111 alone the surface between the edges is off the
 * arc, which a shallow contact sees as a ripple of the pressure along a
 * cylinder.  Asking the cross-boundary tangent at each edge's midpoint to
 * be normal to n_mid = (n_a + n_b)/|n_a + n_b| (the arc's normal there,
 * which the neighbour across the edge shares) gives one linear condition on
 * P111 per edge, n_mid.(D + c P111) = 0, D and c from the net
 * (arc_derivative).  The three are solved in least squares together with
 * 1e-3 of |P111 - P_PN|^2: where the midpoint normals are nearly parallel (a
 * nearly flat patch) they fix the centre's height and PN its tangential
 * place.  Crease edges give no condition, nor do the edges the handles'
 * guard straightened: their end normals disagree with the chord (a cone's
 * generator from its tip, where the tip's normal is the axis), so their
 * mean is no normal of the surface, and asked of the patch it bulges the
 * triangle out between its straight edges (by 3.5% of the length of
 * OpenFOAM's simpleShapes cone).
 */
static void arc_midpoint_normals(const ng_surface *s, size_t t, double net[30])
{
    double M[3][3] = {{0}}, r[3] = {0, 0, 0}, weight = 0;
    int trusted = 0;
    for (int k = 0; k < 3; ++k)
    {
        if (s->edge_flags[s->tri_edges[3*t + k]] & (NG_EDGE_CREASE | NG_EDGE_GUARDED))
        {
            continue;
        }
        int a = k, bb = (k + 1)%3, c = (k + 2)%3;
        double n[3], beta[3] = {0, 0, 0}, delta[3] = {0, 0, 0}, d[3], c111;
        ng_axpy(s->corner_normals + 9*t + 3*a, 1, s->corner_normals + 9*t + 3*bb, n);
        if (!(ng_normalise(n) > 0))
        {
            continue;
        }
        beta[a] = beta[bb] = 0.5;
        delta[c] = 1;
        delta[a] = delta[bb] = -0.5;
        arc_derivative(net, beta, delta, d, &c111);
        /* n.(d + c111 P) = 0 */
        double target = -ng_dot(n, d)/c111, w = c111*c111;
        for (int i = 0; i < 3; ++i)
        {
            for (int j = 0; j < 3; ++j) M[i][j] += w*n[i]*n[j];
            r[i] += w*n[i]*target;
        }
        weight += w;
        ++trusted;
    }
    if (trusted < 2)
    {
        return; /* one edge's normal alone would tilt the patch about the others */
    }
    double eps = 1e-3*weight + 1e-300;
    for (int i = 0; i < 3; ++i)
    {
        M[i][i] += eps;
        r[i] += eps*net[27 + i];
    }
    /* solve the 3x3 system by Cramer's rule */
    double det = M[0][0]*(M[1][1]*M[2][2] - M[1][2]*M[2][1])
               - M[0][1]*(M[1][0]*M[2][2] - M[1][2]*M[2][0])
               + M[0][2]*(M[1][0]*M[2][1] - M[1][1]*M[2][0]);
    if (!(fabs(det) > 0))
    {
        return;
    }
    double x[3];
    for (int col = 0; col < 3; ++col)
    {
        double A[3][3];
        memcpy(A, M, sizeof A);
        for (int i = 0; i < 3; ++i) A[i][col] = r[i];
        x[col] = (A[0][0]*(A[1][1]*A[2][2] - A[1][2]*A[2][1])
                - A[0][1]*(A[1][0]*A[2][2] - A[1][2]*A[2][0])
                + A[0][2]*(A[1][0]*A[2][1] - A[1][1]*A[2][0]))/det;
    }
    /* a centre moved by more than a third of the triangle is not trusted */
    double move[3], size = 0;
    for (int k = 0; k < 3; ++k)
    {
        double e[3];
        ng_sub(net + 3*((k + 1)%3), net + 3*k, e);
        size = fmax(size, ng_norm(e));
    }
    ng_sub(x, net + 27, move);
    if (ng_norm(move) < size/3)
    {
        memcpy(net + 27, x, sizeof x);
    }
}

/*
 * Extruded surfaces.  A 2D tool is a profile curve extruded along the empty
 * direction e, usually written as one row of quads split in two triangles.
 * Every such triangle has a rung, two corners at one profile point B (an
 * edge along e), and a third corner at another profile point A; its exact
 * surface is the profile's arc from A to B swept along e,
 *     S(b) = C(u(b)) + w(b) e,
 * u = 0 at A's corner and 1 at B's, w the corners' heights x.e, C the cubic
 * of ng_arc_handles between A and B with the corner normals projected
 * normal to e.  C(u(b)) is a cubic in b, and its net is the blossom of C at
 * the corners' u: P_ijk = Q_(i u1 + j u2 + k u3) + ((i w1 + j w2 + k w3)/3) e,
 * Q0..Q3 C's net.  It does not depend on which diagonal split the quad:
 * both halves share the diagonal's curve, the rungs are straight, and the
 * patches along e share the profile.  (A cubic Bezier triangle with arc
 * edges and a least-squares centre departs from the swept arc inside the
 * triangle by 7e-7 of R at 15-degree facets, and ripples the pressure of a
 * plane-strain contact by up to 1%; the swept arc by the cubic's 1e-8.)
 * The surface counts as extruded along e when every triangle either has a
 * rung and corner normals within NG_EXTRUSION_NORMAL of normal to e, or lies
 * in a plane normal to e (an end cap, which keeps the usual net), and two or
 * more have rungs (one triangle has a rung along each of its sides), and
 * its normals are not all parallel (a plane has nothing to sweep); e is
 * taken from the edges of the first, the middle and the last triangle.
 */
static int strip_rung(const ng_surface *s, size_t t, const double e[3], double tol,
                      int *lone)
{
    double p[3][3], w[3];
    for (int k = 0; k < 3; ++k)
    {
        const double *x = s->points + 3*s->tris[3*t + k];
        w[k] = ng_dot(x, e);
        ng_axpy(x, -w[k], e, p[k]);
    }
    for (int k = 0; k < 3; ++k)
    {
        int i = (k + 1)%3, j = (k + 2)%3;
        double dij[3], dki[3];
        ng_sub(p[j], p[i], dij);
        ng_sub(p[i], p[k], dki);
        if (ng_norm(dij) <= tol && ng_norm(dki) > 100*tol)
        {
            *lone = k;
            return 1;
        }
    }
    return 0;
}

static int is_cap(const ng_surface *s, size_t t, const double e[3], double tol)
{
    double w0 = ng_dot(s->points + 3*s->tris[3*t], e);
    return fabs(ng_dot(s->points + 3*s->tris[3*t + 1], e) - w0) <= tol
        && fabs(ng_dot(s->points + 3*s->tris[3*t + 2], e) - w0) <= tol;
}

static void detect_extrusion(ng_surface *s)
{
    s->n_extruded = 0;
    memset(s->extrusion, 0, sizeof s->extrusion);
    if (s->n_tris == 0)
    {
        return;
    }
    double lo[3], hi[3], diag[3];
    ng_points_box(s, lo, hi);
    ng_sub(hi, lo, diag);
    double tol = s->config.extrusion_tol*ng_norm(diag);
    if (!(tol > 0))
    {
        return;
    }
    /* a plane has nothing to sweep */
    size_t nc = 3*s->n_tris, c;
    for (c = 1; c < nc; ++c)
    {
        if (ng_dot(s->corner_normals + 3*c, s->corner_normals) < 1 - 1e-12)
        {
            break;
        }
    }
    if (c == nc)
    {
        return;
    }
    size_t seeds[3] = {0, s->n_tris/2, s->n_tris - 1};
    for (int seed = 0; seed < 3; ++seed)
    {
        for (int k = 0; k < 3; ++k)
        {
            const ng_index *v = s->tris + 3*seeds[seed];
            double e[3];
            ng_sub(s->points + 3*v[(k + 1)%3], s->points + 3*v[k], e);
            if (!(ng_normalise(e) > 0))
            {
                continue;
            }
            size_t strips = 0, t;
            int lone;
            for (t = 0; t < s->n_tris; ++t)
            {
                if (strip_rung(s, t, e, tol, &lone))
                {
                    const double *n = s->corner_normals + 9*t;
                    if (fabs(ng_dot(n, e)) > NG_EXTRUSION_NORMAL
                     || fabs(ng_dot(n + 3, e)) > NG_EXTRUSION_NORMAL
                     || fabs(ng_dot(n + 6, e)) > NG_EXTRUSION_NORMAL)
                    {
                        break;
                    }
                    ++strips;
                }
                else if (!is_cap(s, t, e, tol))
                {
                    break;
                }
            }
            if (t == s->n_tris && strips > 1)
            {
                int big = 0;
                for (int i = 1; i < 3; ++i) big = fabs(e[i]) > fabs(e[big]) ? i : big;
                if (e[big] < 0)
                {
                    ng_scale(e, -1); /* reported with its largest component positive */
                }
                for (int i = 0; i < 3; ++i) e[i] += 0.0; /* and no -0 */
                memcpy(s->extrusion, e, sizeof e);
                s->n_extruded = strips;
                s->extrusion_tol = tol;
                return;
            }
        }
    }
}

/* The profile of strip triangle t of an extruded surface: the corners'
 * profile points p, heights w and profile parameters u (0 at the lone
 * corner A, 1 at the rung's B), B's profile point pb, and the unit profile
 * normals at A and B (the corner normals normal to e); 0 when t is no strip
 * triangle (an end cap) or a profile normal vanishes. */
typedef struct strip_profile
{
    int lone;
    double p[3][3], w[3], u[3], pb[3], na[3], nb[3];
} strip_profile;

static int profile_of(const ng_surface *s, size_t t, strip_profile *f)
{
    const double *e = s->extrusion;
    if (s->n_extruded == 0 || !strip_rung(s, t, e, s->extrusion_tol, &f->lone))
    {
        return 0;
    }
    double n[3][3];
    for (int k = 0; k < 3; ++k)
    {
        const double *x = s->points + 3*s->tris[3*t + k];
        const double *nk = s->corner_normals + 9*t + 3*k;
        f->w[k] = ng_dot(x, e);
        ng_axpy(x, -f->w[k], e, f->p[k]);
        ng_axpy(nk, -ng_dot(nk, e), e, n[k]);
        f->u[k] = k == f->lone ? 0 : 1;
    }
    int i = (f->lone + 1)%3, j = (f->lone + 2)%3;
    for (int c = 0; c < 3; ++c)
    {
        f->pb[c] = 0.5*(f->p[i][c] + f->p[j][c]);
        f->nb[c] = n[i][c] + n[j][c];
        f->na[c] = n[f->lone][c];
    }
    return ng_normalise(f->na) > 0 && ng_normalise(f->nb) > 0;
}

/* The cubic net Q0..Q3 of the profile's arc from A to B, guarded. */
static ng_edge_guard profile_arc(const ng_surface *s, const strip_profile *f,
                                 double q[4][3])
{
    double ha[3], hb[3];
    const double *pa = f->p[f->lone];
    ng_edge_guard g = ng_arc_handles(pa, f->pb, f->na, f->nb, ha, hb);
    if (guard_handles(pa, f->pb, f->na, f->nb, &s->config, ha, hb))
    {
        g = NG_EDGE_LIMITED;
    }
    memcpy(q[0], pa, sizeof q[0]);
    ng_axpy(pa, 1, ha, q[1]);
    ng_axpy(f->pb, 1, hb, q[2]);
    memcpy(q[3], f->pb, sizeof q[3]);
    return g;
}

/* The net of a strip triangle of an extruded surface (above); 0 when t is
 * none. */
static int extruded_net(const ng_surface *s, size_t t, double net[30])
{
    strip_profile f;
    if (!profile_of(s, t, &f))
    {
        return 0;
    }
    double q[4][3];
    profile_arc(s, &f, q);
    for (int c = 0; c < 10; ++c)
    {
        const int *x = arc_exponents[c];
        int m = (int)(x[0]*f.u[0] + x[1]*f.u[1] + x[2]*f.u[2]);
        double height = (x[0]*f.w[0] + x[1]*f.w[1] + x[2]*f.w[2])/3;
        ng_axpy(q[m], height, s->extrusion, net + 3*c);
    }
    /* the corners exactly where they are */
    for (int k = 0; k < 3; ++k)
    {
        memcpy(net + 3*k, s->points + 3*s->tris[3*t + k], 3*sizeof *net);
    }
    return 1;
}

/*
 * The edges of the strip triangles that run across the profile (all but
 * the rungs) follow the swept profile, whatever their flags: a rim edge
 * that is a crease against an end cap is the profile's arc in the cap's
 * plane, so the cap's patch meets the strip's, and Nagata's quadratic is
 * swept exactly (its diagonal's coefficient is the profile edge's; from the
 * corner normals themselves it is only while they are normal to e).  Arc:
 * the handles of the swept cubic Q(u) + w e along the side; Nagata: the
 * profile's coefficient (a quadratic's is the same read either way).
 */
static void sweep_strip_edges(ng_surface *s)
{
    for (size_t t = 0; t < s->n_tris; ++t)
    {
        strip_profile f;
        if (!profile_of(s, t, &f))
        {
            continue;
        }
        double q[4][3], c[3];
        ng_edge_guard g;
        if (s->config.model == NG_MODEL_ARC)
        {
            g = profile_arc(s, &f, q);
        }
        else
        {
            g = ng_edge_coeff(f.p[f.lone], f.pb, f.na, f.nb, &s->config, c);
        }
        for (int k = 0; k < 3; ++k)
        {
            int kb = (k + 1)%3;
            ng_index e = s->tri_edges[3*t + k];
            if (f.u[k] == f.u[kb])
            {
                /* the rung: straight, whatever its normals' tilts along e */
                double d[3];
                ng_sub(s->points + 3*s->tris[3*t + kb], s->points + 3*s->tris[3*t + k], d);
                memset(s->edge_c + 3*e, 0, 3*sizeof *s->edge_c);
                if (s->config.model == NG_MODEL_ARC)
                {
                    int lower_first = s->tris[3*t + k] < s->tris[3*t + kb];
                    for (int i = 0; i < 3; ++i)
                    {
                        s->edge_h[6*e + (lower_first ? 0 : 3) + i] = d[i]/3;
                        s->edge_h[6*e + (lower_first ? 3 : 0) + i] = -d[i]/3;
                    }
                }
                continue;
            }
            s->edge_flags[e] &= (unsigned char)~NG_EDGE_GUARDED;
            if (g == NG_EDGE_LIMITED)
            {
                s->edge_flags[e] |= NG_EDGE_GUARDED;
            }
            if (s->config.model != NG_MODEL_ARC)
            {
                memcpy(s->edge_c + 3*e, c, sizeof c);
                continue;
            }
            /* handles at the side's ends, from A's end (u = 0) to B's */
            int from_a = f.u[k] == 0;
            ng_index a = s->tris[3*t + (from_a ? k : kb)], b = s->tris[3*t + (from_a ? kb : k)];
            double dw = (from_a ? f.w[kb] - f.w[k] : f.w[k] - f.w[kb])/3, ha[3], hb[3];
            ng_sub(q[1], q[0], ha);
            ng_sub(q[2], q[3], hb);
            ng_axpy(ha, dw, s->extrusion, ha);
            ng_axpy(hb, -dw, s->extrusion, hb);
            memcpy(s->edge_h + 6*e + (a < b ? 0 : 3), ha, sizeof ha);
            memcpy(s->edge_h + 6*e + (a < b ? 3 : 0), hb, sizeof hb);
        }
    }
}

/*
 * The arc model's cubic Bezier triangle over barycentric (b1, b2, b3) =
 * (1 - eta, eta - zeta, zeta) of (x00, x10, x11):
 *     x = sum_{i+j+k=3} 3!/(i! j! k!) b1^i b2^j b3^k P_ijk.
 * Net order: P300 P030 P003 (the vertices), then per side k the two edge
 * points next to its first and its second point (P210 P120, P021 P012,
 * P102 P201), then P111.  The centre point starts as that of PN triangles
 * (Vlachos et al. 2001), P111 = E + (E - V)/2, E the mean of the six edge
 * points and V of the vertices, and is then corrected so that the patch's
 * tangent planes at the edge midpoints follow the edges' normals
 * (arc_midpoint_normals).
 */
static void arc_net(const ng_surface *s, size_t t, double net[30])
{
    if (extruded_net(s, t, net))
    {
        return;
    }
    for (int k = 0; k < 3; ++k)
    {
        ng_index a = s->tris[3*t + k], b = s->tris[3*t + (k + 1)%3];
        const double *h = s->edge_h + 6*s->tri_edges[3*t + k];
        const double *ha = h + (a < b ? 0 : 3), *hb = h + (a < b ? 3 : 0);
        memcpy(net + 3*k, s->points + 3*a, 3*sizeof *net);
        ng_axpy(s->points + 3*a, 1, ha, net + 9 + 6*k);
        ng_axpy(s->points + 3*b, 1, hb, net + 12 + 6*k);
    }
    for (int i = 0; i < 3; ++i)
    {
        double e = 0, v = 0;
        for (int k = 0; k < 6; ++k) e += net[9 + 3*k + i]/6;
        for (int k = 0; k < 3; ++k) v += net[3*k + i]/3;
        net[27 + i] = e + 0.5*(e - v);
    }
    arc_midpoint_normals(s, t, net);
}

/* Polynomials in (eta, zeta) up to total degree 3: p[a][b] of eta^a zeta^b. */
typedef double ng_poly3[4][4];

static void poly_mul(ng_poly3 a, ng_poly3 b, ng_poly3 out)
{
    ng_poly3 r = {{0}};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; i + j < 4; ++j)
            for (int k = 0; i + k < 4; ++k)
                for (int l = 0; j + l < 4 && i + j + k + l < 4; ++l)
                    r[i + k][j + l] += a[i][j]*b[k][l];
    memcpy(out, r, sizeof r);
}

/* Monomial coefficients (coeff layout) of the cubic net. */
static void arc_monomials(const double net[30], double *q)
{
    /* powers 0..3 of b1 = 1 - eta, b2 = eta - zeta, b3 = zeta */
    ng_poly3 pw[3][4] = {{{{0}}}};
    ng_poly3 base[3] = {{{1, 0}, {-1, 0}}, {{0, -1}, {1, 0}}, {{0, 1}, {0, 0}}};
    for (int v = 0; v < 3; ++v)
    {
        pw[v][0][0][0] = 1;
        for (int e = 1; e < 4; ++e)
        {
            poly_mul(pw[v][e - 1], base[v], pw[v][e]);
        }
    }
    static const int fact[4] = {1, 1, 2, 6};
    /* exponents of (b1, b2, b3) per net entry; side 2 runs x11 -> x00, so
     * its first edge point is the one next to x11 (P102) */
    static const int order[10][3] = {{3, 0, 0}, {0, 3, 0}, {0, 0, 3},
                                     {2, 1, 0}, {1, 2, 0}, {0, 2, 1},
                                     {0, 1, 2}, {1, 0, 2}, {2, 0, 1}, {1, 1, 1}};
    static const int slot[10][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}, {2, 0},
                                    {0, 2}, {3, 0}, {2, 1}, {1, 2}, {0, 3}};
    memset(q, 0, 30*sizeof *q);
    for (int c = 0; c < 10; ++c)
    {
        const int *e = order[c];
        ng_poly3 m;
        poly_mul(pw[0][e[0]], pw[1][e[1]], m);
        poly_mul(m, pw[2][e[2]], m);
        double f = 6.0/(fact[e[0]]*fact[e[1]]*fact[e[2]]);
        for (int s2 = 0; s2 < 10; ++s2)
        {
            double w = f*m[slot[s2][0]][slot[s2][1]];
            for (int i = 0; i < 3; ++i)
            {
                q[3*s2 + i] += w*net[3*c + i];
            }
        }
    }
}

/* The curve of every edge once, from the first triangle that has it: the
 * Nagata coefficient or the arc model's handles.  Bit 7 of edge_flags marks
 * the edges done and is cleared after. */
static void build_edge_curves(ng_surface *s)
{
    size_t nt = s->n_tris;
    unsigned char *done = s->edge_flags; /* reuse: bit 7 marks computed edges */
    for (size_t t = 0; t < nt; ++t)
    {
        for (int k = 0; k < 3; ++k)
        {
            ng_index e = s->tri_edges[3*t + k];
            if (!(done[e] & 0x80))
            {
                if (s->config.model == NG_MODEL_ARC)
                {
                    arc_handles_of_side(s, t, k);
                }
                else
                {
                    edge_coeff_of_side(s, t, k);
                }
                done[e] |= 0x80;
            }
        }
    }
    for (size_t e = 0; e < s->n_edges; ++e)
    {
        done[e] &= 0x7f;
    }
    sweep_strip_edges(s);
}

/*
 * The monomial coefficients of patch t.  Nagata (2005), with the edge
 * coefficients c1, c2, c3 of sides t0-t1, t1-t2, t0-t2:
 *     c00 = x00, c10 = x10 - x00 - c1, c01 = x11 - x10 + c1 - c3,
 *     c11 = c3 - c1 - c2, c20 = c1, c02 = c2;
 * the arc model's from its cubic net (arc_net, arc_monomials).
 */
static void patch_coefficients(ng_surface *s, size_t t)
{
    const ng_index *v = s->tris + 3*t;
    const double *x00 = s->points + 3*v[0];
    const double *x10 = s->points + 3*v[1];
    const double *x11 = s->points + 3*v[2];
    const double *c1 = s->edge_c + 3*s->tri_edges[3*t + 0];
    const double *c2 = s->edge_c + 3*s->tri_edges[3*t + 1];
    const double *c3 = s->edge_c + 3*s->tri_edges[3*t + 2];
    double *q = s->coeff + s->coeff_stride*t;
    if (s->config.model == NG_MODEL_ARC)
    {
        arc_net(s, t, s->net + 30*t);
        arc_monomials(s->net + 30*t, q);
    }
    else
    {
        for (int i = 0; i < 3; ++i)
        {
            q[0 + i] = x00[i];                              /* c00 */
            q[3 + i] = x10[i] - x00[i] - c1[i];             /* c10 */
            q[6 + i] = x11[i] - x10[i] + c1[i] - c3[i];     /* c01 */
            q[9 + i] = c3[i] - c1[i] - c2[i];               /* c11 */
            q[12 + i] = c1[i];                              /* c20 */
            q[15 + i] = c2[i];                              /* c02 */
        }
    }
}

/* The flat triangle's unit normal (flipped with flip_normals), the normal
 * of last resort of a collapsed patch, and the patch size: its longest
 * side. */
double ng_flat_normal(const ng_surface *s, ng_index t, double n[3])
{
    const double *x[3];
    ng_corners(s, t, x);
    double ab[3], ac[3];
    ng_sub(x[1], x[0], ab);
    ng_sub(x[2], x[0], ac);
    ng_cross(ab, ac, n);
    ng_normalise(n);
    if (s->config.flip_normals)
    {
        ng_scale(n, -1);
    }
    return ng_longest_edge(x);
}

static void flat_normal_and_size(ng_surface *s, size_t t)
{
    s->size[t] = ng_flat_normal(s, (ng_index)t, s->flat_normal + 3*t);
}

/* The box of patch t: that of its control net, which holds the patch
 * (the convex hull property of the Bezier form). */
void ng_net_box(const ng_surface *s, ng_index t, double lo[3], double hi[3])
{
    double cp[10][3];
    int n_cp = ng_patch_net(s, t, cp);
    for (int i = 0; i < 3; ++i)
    {
        lo[i] = hi[i] = cp[0][i];
        for (int k = 1; k < n_cp; ++k)
        {
            lo[i] = fmin(lo[i], cp[k][i]);
            hi[i] = fmax(hi[i], cp[k][i]);
        }
    }
}

void ng_build_patches(ng_surface *s)
{
    if (s->config.model != NG_MODEL_FLAT)
    {
        detect_extrusion(s);
    }
    build_edge_curves(s);
    for (size_t t = 0; t < s->n_tris; ++t)
    {
        patch_coefficients(s, t);
        flat_normal_and_size(s, t);
        ng_net_box(s, (ng_index)t, s->boxes + 6*t, s->boxes + 6*t + 3);
    }
}

int ng_patch_net(const ng_surface *s, ng_index t, double cp[10][3])
{
    if (s->net)
    {
        memcpy(cp, s->net + 30*(size_t)t, 30*sizeof **cp);
        return 10;
    }
    const ng_index *v = s->tris + 3*t;
    for (int k = 0; k < 3; ++k)
    {
        const double *a = s->points + 3*v[k], *b = s->points + 3*v[(k + 1)%3];
        const double *c = s->edge_c + 3*s->tri_edges[3*t + k];
        memcpy(cp[k], a, sizeof cp[k]);
        for (int i = 0; i < 3; ++i)
        {
            cp[3 + k][i] = 0.5*(a[i] + b[i]) - 0.5*c[i];
        }
    }
    return 6;
}

void ng_patch_point(const ng_surface *s, ng_index t, double eta, double zeta,
                    double x[3])
{
    ng_patch_point_at(s, t, eta, zeta, x);
}

/*
 * The error the smoothing leaves at the edges it keeps straight: a crease
 * edge, or one the guard straightened (arc) or bent less than its normals
 * ask (Nagata).  Where each side's corner normals are consistent with the
 * edge (within 30 degrees of normal to it) they still say how it bends: a
 * circular arc whose end normals lean along the unit chord u by n0.u and
 * n1.u turns by theta = asin(n0.u) - asin(n1.u), with the sagitta
 * |d| tan(theta/4)/2 (a cone's rim, 6-degree facets: 6.8e-4 of its radius).
 * Normals that lean further (a cone's tip, whose normal is its axis, on
 * the generators) say nothing of the edge.  The largest such sagitta less
 * the edge's own midpoint deviation, over both sides of every such edge.
 */
double ng_surface_straight_edge_error(const ng_surface *s)
{
    static const double mid[3][2] = {{0.5, 0}, {1, 0.5}, {0.5, 0.5}};
    double worst = 0;
    for (size_t t = 0; t < s->n_tris; ++t)
    {
        for (int k = 0; k < 3; ++k)
        {
            if (!(s->edge_flags[s->tri_edges[3*t + k]] & (NG_EDGE_CREASE | NG_EDGE_GUARDED)))
            {
                continue;
            }
            const double *x0 = s->points + 3*(size_t)s->tris[3*t + k];
            const double *x1 = s->points + 3*(size_t)s->tris[3*t + (k + 1)%3];
            const double *n0 = s->normals + 3*(size_t)s->corner_normal[3*t + k];
            const double *n1 = s->normals + 3*(size_t)s->corner_normal[3*t + (k + 1)%3];
            double d[3], u[3], chord[3], x[3], dev[3];
            ng_sub(x1, x0, d);
            memcpy(u, d, sizeof u);
            double len = ng_normalise(u), a0 = ng_dot(n0, u), a1 = ng_dot(n1, u);
            if (!(len > 0) || !(fabs(a0) < 0.5) || !(fabs(a1) < 0.5))
            {
                continue;
            }
            double theta = asin(a0) - asin(a1);
            ng_axpy(x0, 0.5, d, chord);
            ng_patch_point_at(s, (ng_index)t, mid[k][0], mid[k][1], x);
            ng_sub(x, chord, dev);
            worst = fmax(worst, 0.5*len*tan(0.25*fabs(theta)) - ng_norm(dev));
        }
    }
    return worst;
}

void ng_patch_point_at(const ng_surface *s, ng_index t, double eta, double zeta,
                       double x[3])
{
    const double *q = s->coeff + s->coeff_stride*t;
    for (int i = 0; i < 3; ++i)
    {
        x[i] = q[i] + eta*(q[3 + i] + eta*q[12 + i] + zeta*q[9 + i])
             + zeta*(q[6 + i] + zeta*q[15 + i]);
    }
    if (s->coeff_stride == 30)
    {
        for (int i = 0; i < 3; ++i)
        {
            x[i] += eta*eta*(eta*q[18 + i] + zeta*q[21 + i])
                  + zeta*zeta*(eta*q[24 + i] + zeta*q[27 + i]);
        }
    }
}

void ng_patch_derivatives(const ng_surface *s, ng_index t, double eta, double zeta,
                          ng_patch_eval *out)
{
    const double *q = s->coeff + s->coeff_stride*t;
    ng_patch_point_at(s, t, eta, zeta, out->x);
    for (int i = 0; i < 3; ++i)
    {
        out->x_eta[i] = q[3 + i] + q[9 + i]*zeta + 2*q[12 + i]*eta;
        out->x_zeta[i] = q[6 + i] + q[9 + i]*eta + 2*q[15 + i]*zeta;
        out->x_eta_eta[i] = 2*q[12 + i];
        out->x_eta_zeta[i] = q[9 + i];
        out->x_zeta_zeta[i] = 2*q[15 + i];
    }
    if (s->coeff_stride == 30)
    {
        /* + c30 eta^3 + c21 eta^2 zeta + c12 eta zeta^2 + c03 zeta^3 */
        for (int i = 0; i < 3; ++i)
        {
            double c30 = q[18 + i], c21 = q[21 + i], c12 = q[24 + i], c03 = q[27 + i];
            out->x_eta[i] += 3*c30*eta*eta + 2*c21*eta*zeta + c12*zeta*zeta;
            out->x_zeta[i] += c21*eta*eta + 2*c12*eta*zeta + 3*c03*zeta*zeta;
            out->x_eta_eta[i] += 6*c30*eta + 2*c21*zeta;
            out->x_eta_zeta[i] += 2*c21*eta + 2*c12*zeta;
            out->x_zeta_zeta[i] += 2*c12*eta + 6*c03*zeta;
        }
    }
}

void ng_patch_evaluate(const ng_surface *s, ng_index t, double eta, double zeta,
                       ng_patch_eval *out)
{
    ng_patch_evaluate_sized(s, t, eta, zeta,
                            s->recs ? s->recs[s->slot[t]].size : s->size[t], out);
}

/* The unit normal of out's tangents (flip applied), or the flat
 * triangle's where they are parallel to 1e-14 of size^2. */
static void set_normal(const ng_surface *s, ng_index t, double size, ng_patch_eval *out)
{
    ng_cross(out->x_eta, out->x_zeta, out->normal);
    double len = ng_normalise(out->normal);
    if (!(len > 1e-14*size*size))
    {
        ng_flat_normal(s, t, out->normal);
    }
    else if (s->config.flip_normals)
    {
        ng_scale(out->normal, -1);
    }
}

void ng_patch_evaluate_sized(const ng_surface *s, ng_index t, double eta, double zeta,
                             double size, ng_patch_eval *out)
{
    ng_patch_derivatives(s, t, eta, zeta, out);
    set_normal(s, t, size, out);
}

/* The flat model's coefficients are c00 = x00, c10 = x10 - x00, c01 = x11 -
 * x10 and zeros: the same sums as ng_patch_point_at's, from the corners. */
void ng_flat_evaluate(const ng_surface *s, ng_index t, const double *x[3], double eta,
                      double zeta, double size, ng_patch_eval *out)
{
    for (int i = 0; i < 3; ++i)
    {
        double c10 = x[1][i] - x[0][i], c01 = x[2][i] - x[1][i];
        out->x[i] = x[0][i] + eta*c10 + zeta*c01;
        out->x_eta[i] = c10;
        out->x_zeta[i] = c01;
        out->x_eta_eta[i] = out->x_eta_zeta[i] = out->x_zeta_zeta[i] = 0;
    }
    set_normal(s, t, size, out);
}

void ng_patch_box(const ng_surface *s, ng_index t, double lo[3], double hi[3])
{
    ng_net_box(s, t, lo, hi);
}

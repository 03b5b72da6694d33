/*
 * project.c - closest-point projection onto the Nagata surface.
 */
#include <float.h>
#include <string.h>

#include "internal.h"

#define NG_STACK_DEPTH 128

ng_project_config ng_project_config_default(void)
{
    ng_project_config c;
    c.search = NG_SEARCH_BVH;
    c.max_iterations = 30;
    c.step_tol = 1e-13;
    return c;
}

/* The three bounds of the domain 0 <= zeta <= eta <= 1, in (eta, zeta):
 * side 0 (t0-t1) zeta = 0, side 1 (t1-t2) eta = 1, side 2 (t0-t2) zeta = eta;
 * inward normals and tangents of each. */
static const double inward[3][2] = {{0, 1}, {-1, 0}, {1, -1}};
static const double along[3][2] = {{1, 0}, {0, 1}, {1, 1}};

static int on_bound(const double s[2], int k)
{
    switch (k)
    {
        case 0: return s[1] <= 0;
        case 1: return s[0] >= 1;
        default: return s[1] >= s[0];
    }
}

/* Snap a point that may have crossed a bound by round-off back into the
 * domain, onto the bound; a point merged onto the diagonal next to a vertex
 * lands on the vertex itself, so that both of its bounds count as reached
 * (else Newton may stop at the vertex with one of them still a descent). */
static void clamp_domain(double s[2])
{
    const double snap = 1e-14;
    if (s[0] > 1 - snap) s[0] = 1;
    if (s[1] < snap) s[1] = 0;
    if (s[1] > s[0] - snap)
    {
        double m = 0.5*(s[0] + s[1]);
        s[0] = s[1] = m < snap ? 0 : (m > 1 - snap ? 1 : m);
    }
}

/* Largest alpha in [0, 1] with s + alpha*d inside the domain (ratio test). */
static double max_step(const double s[2], const double d[2])
{
    double eta = s[0] + d[0], zeta = s[1] + d[1];
    if (zeta >= 0 && eta <= 1 && eta - zeta >= 0)
    {
        return 1; /* the full step stays inside: no ratio to take */
    }
    double alpha = 1;
    if (d[1] < 0) alpha = ng_min(alpha, -s[1]/d[1]);            /* zeta >= 0 */
    if (d[0] > 0) alpha = ng_min(alpha, (1 - s[0])/d[0]);       /* eta <= 1 */
    double gap = s[0] - s[1], rate = d[0] - d[1];             /* eta - zeta >= 0 */
    if (rate < 0) alpha = ng_min(alpha, -gap/rate);
    return alpha < 0 ? 0 : alpha;
}

/*
 * Closest point of the flat triangle (a, b, c) to p (Ericson, Real-Time
 * Collision Detection, 5.1.5: Voronoi regions of vertices, edges, face), as
 * (eta, zeta) = (v + w, w) for barycentric weights (u, v, w) of a, b, c.
 */
static void flat_closest(const double a[3], const double b[3], const double c[3],
                         const double p[3], double s[2])
{
    double ab[3], ac[3], ap[3], bp[3], cp[3];
    ng_sub(b, a, ab);
    ng_sub(c, a, ac);
    ng_sub(p, a, ap);
    double d1 = ng_dot(ab, ap), d2 = ng_dot(ac, ap);
    double v, w;
    if (d1 <= 0 && d2 <= 0) { s[0] = s[1] = 0; return; }
    ng_sub(p, b, bp);
    double d3 = ng_dot(ab, bp), d4 = ng_dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) { s[0] = 1; s[1] = 0; return; }
    double vc = d1*d4 - d3*d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0)
    {
        v = d1/(d1 - d3);
        s[0] = v; s[1] = 0;
        return;
    }
    ng_sub(p, c, cp);
    double d5 = ng_dot(ab, cp), d6 = ng_dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) { s[0] = s[1] = 1; return; }
    double vb = d5*d2 - d1*d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0)
    {
        w = d2/(d2 - d6);
        s[0] = s[1] = w;
        return;
    }
    double va = d3*d6 - d5*d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    {
        w = (d4 - d3)/((d4 - d3) + (d5 - d6));
        s[0] = 1; s[1] = w;
        return;
    }
    double denom = 1/(va + vb + vc);
    v = vb*denom;
    w = vc*denom;
    s[0] = v + w;
    s[1] = w;
    clamp_domain(s);
}

/*
 * The 2D Newton direction d from S_ab = r.x_ab on a distorted
 * parametrisation.  With J = [x_eta x_zeta] = QR (Gram-Schmidt) the Hessian
 * is H = R^T M R with
 *     M = I + R^-T S R^-1   (I - gap * shape operator, in an orthonormal
 *                            tangent basis: well conditioned even on slivers)
 * and g = R^T Q^T r, so the step is s = -R^-1 M^-1 Q^T r: the physical move
 * Q y is accurate however distorted the parametrisation.  M is shifted
 * where its smallest eigenvalue is below min_curv.  Returns 1, with d = 0,
 * where the parametrisation has collapsed (x_zeta parallel to x_eta, or
 * x_eta zero), else 0.
 */
static int distorted_direction(const ng_patch_eval *e, const double r[3],
                               const double S[3], double min_curv, double d[2])
{
    double q1[3], q2[3];
    memcpy(q1, e->x_eta, sizeof q1);
    double r11 = ng_normalise(q1);
    double r12 = ng_dot(q1, e->x_zeta);
    ng_axpy(e->x_zeta, -r12, q1, q2);
    double r22 = ng_normalise(q2);
    if (!(r11 > 0) || !(r22 > 1e-14*r11))
    {
        d[0] = d[1] = 0; /* collapsed parametrisation: no 2D step */
        return 1;
    }
    /* A = S R^-1, then M = I + R^-T A */
    double i11 = 1/r11, i12 = -r12/(r11*r22), i22 = 1/r22;
    double a11 = S[0]*i11, a12 = S[0]*i12 + S[1]*i22;
    double a21 = S[1]*i11, a22 = S[1]*i12 + S[2]*i22;
    double m11 = 1 + i11*a11;
    double m12 = i11*a12;
    double m22 = 1 + i12*a12 + i22*a22;
    (void)a21;
    /* the smallest eigenvalue is below min_curv when the characteristic
     * polynomial is negative there, or both eigenvalues are (their mean is
     * below it): only then is it computed */
    double tr = m11 + m22;
    double at_min = (m11 - min_curv)*(m22 - min_curv) - m12*m12;
    if (at_min < 0 || tr < 2*min_curv)
    {
        double disc = sqrt((m11 - m22)*(m11 - m22) + 4*m12*m12);
        double min_eig = 0.5*(tr - disc);
        if (min_eig < min_curv)
        {
            m11 += min_curv - min_eig;
            m22 += min_curv - min_eig;
        }
    }
    double b1 = -ng_dot(q1, r), b2 = -ng_dot(q2, r);
    double det = m11*m22 - m12*m12;
    double y1 = (m22*b1 - m12*b2)/det, y2 = (m11*b2 - m12*b1)/det;
    d[0] = i11*y1 + i12*y2;
    d[1] = i22*y2;
    return 0;
}

/*
 * Newton direction in the free subspace.  With S_ab = r.x_ab and the metric
 * G = J^T J of J = [x_eta x_zeta], the Hessian is H = G + S and the step
 * solves H d = -g, g = J^T r.  The eigenvalues of the pencil (H, G) are
 * those of M = I - gap * shape operator in an orthonormal tangent basis;
 * where the smallest is below min_curv (beyond focal points it is negative)
 * H is shifted by a multiple of G until it is min_curv (Levenberg); a
 * larger min_curv would also damp the exact Newton steps near focal points,
 * where M is small but positive, and turn their quadratic convergence
 * linear.  Solving with H squares the condition number of J's columns
 * scaled to unit length (Cramer's rule is indifferent to their lengths):
 * where they are nearly parallel (G's determinant below 1e-8 of its
 * diagonal's product, an angle below 1e-4) the step is taken through J's QR
 * factors instead (distorted_direction), which stay accurate on slivers.
 * With one active bound, the 1D Newton step along that edge.  Returns 1,
 * with d = 0, where the parametrisation has collapsed (x_zeta parallel to
 * x_eta, or x_eta zero: no 2D step), else 0.
 */
static int newton_direction(const ng_patch_eval *e, const double r[3],
                            const int active[3], int n_active, double d[2])
{
    const double min_curv = 1e-3;
    double S[3] = {ng_dot(r, e->x_eta_eta), ng_dot(r, e->x_eta_zeta),
                   ng_dot(r, e->x_zeta_zeta)};
    if (n_active == 1)
    {
        const double *u = along[active[0] ? 0 : (active[1] ? 1 : 2)];
        double t[3];
        for (int i = 0; i < 3; ++i)
        {
            t[i] = u[0]*e->x_eta[i] + u[1]*e->x_zeta[i];
        }
        double tt = ng_dot(t, t);
        double hu = tt + S[0]*u[0]*u[0] + 2*S[1]*u[0]*u[1] + S[2]*u[1]*u[1];
        hu = ng_max(hu, min_curv*tt);
        double step = -ng_dot(t, r)/hu;
        d[0] = step*u[0];
        d[1] = step*u[1];
        return 0;
    }
    double g11 = ng_dot(e->x_eta, e->x_eta), g12 = ng_dot(e->x_eta, e->x_zeta);
    double g22 = ng_dot(e->x_zeta, e->x_zeta), det_g = g11*g22 - g12*g12;
    if (!(det_g > 1e-8*g11*g22))
    {
        return distorted_direction(e, r, S, min_curv, d);
    }
    double h11 = g11 + S[0], h12 = g12 + S[1], h22 = g22 + S[2];
    /* the smallest eigenvalue is below min_curv when H - min_curv G is not
     * positive definite (its determinant, or its trace against G^-1,
     * negative); only then is it computed, from the pencil's
     * characteristic polynomial det_g l^2 - b l + det H */
    double a11 = h11 - min_curv*g11, a12 = h12 - min_curv*g12, a22 = h22 - min_curv*g22;
    if (a11*a22 - a12*a12 < 0 || g22*a11 - 2*g12*a12 + g11*a22 < 0)
    {
        double b = g11*h22 + g22*h11 - 2*g12*h12, det_h = h11*h22 - h12*h12;
        double disc = sqrt(ng_max(b*b - 4*det_g*det_h, 0));
        double min_eig = (b - disc)/(2*det_g);
        if (min_eig < min_curv)
        {
            double shift = min_curv - min_eig;
            h11 += shift*g11;
            h12 += shift*g12;
            h22 += shift*g22;
        }
    }
    double b1 = -ng_dot(e->x_eta, r), b2 = -ng_dot(e->x_zeta, r);
    double inv = 1/(h11*h22 - h12*h12);
    d[0] = (h22*b1 - h12*b2)*inv;
    d[1] = (h11*b2 - h12*b1)*inv;
    return 0;
}

static double dist2_at(const ng_surface *surf, ng_index t, const double s[2],
                       const double p[3])
{
    double x[3], r[3];
    ng_patch_point_at(surf, t, s[0], s[1], x);
    ng_sub(x, p, r);
    return ng_dot(r, r);
}

/* Fill out from the point s of patch t, whose record is rec. */
static void finish(const ng_surface *surf, ng_index t, const ng_patch_rec *rec,
                   const double s[2], const double p[3], double tol, ng_projection *out)
{
    ng_patch_eval e;
    if (surf->config.model == NG_MODEL_FLAT)
    {
        const double *x[3];
        ng_corners(surf, t, x);
        ng_flat_evaluate(surf, t, x, s[0], s[1], rec->size, &e);
    }
    else
    {
        ng_patch_evaluate_sized(surf, t, s[0], s[1], rec->size, &e);
    }
    double r[3];
    ng_sub(p, e.x, r);
    out->patch = t;
    out->eta = s[0];
    out->zeta = s[1];
    memcpy(out->point, e.x, sizeof out->point);
    memcpy(out->normal, e.normal, sizeof out->normal);
    out->distance = ng_norm(r);

    int bounds[3], n_on = 0;
    for (int k = 0; k < 3; ++k)
    {
        if (on_bound(s, k))
        {
            bounds[n_on++] = k;
        }
    }
    out->foot = n_on == 0 ? NG_FOOT_FACE : (n_on == 1 ? NG_FOOT_EDGE : NG_FOOT_VERTEX);

    /* beyond an open boundary: P lies off to the outside of a boundary edge
     * or boundary vertex the foot sits on */
    out->beyond_boundary = 0;
    double rn = ng_dot(r, e.normal);
    double slack = 1e-6*out->distance + tol;
    if (out->foot == NG_FOOT_EDGE && surf->neighbours[3*t + bounds[0]] < 0)
    {
        int k = bounds[0];
        double te[3], o[3];
        for (int i = 0; i < 3; ++i)
        {
            te[i] = along[k][0]*e.x_eta[i] + along[k][1]*e.x_zeta[i];
            o[i] = -(inward[k][0]*e.x_eta[i] + inward[k][1]*e.x_zeta[i]);
        }
        ng_axpy(o, -ng_dot(o, te)/ng_dot(te, te), te, o);
        ng_axpy(o, -ng_dot(o, e.normal), e.normal, o);
        if (ng_normalise(o) > 0 && ng_dot(r, o) > slack)
        {
            out->beyond_boundary = 1;
        }
    }
    else if (out->foot == NG_FOOT_VERTEX)
    {
        int corner = s[0] <= 0 ? 0 : (s[1] <= 0 ? 1 : 2);
        if (surf->point_on_boundary[surf->tris[3*t + corner]])
        {
            double tang[3];
            ng_axpy(r, -rn, e.normal, tang);
            out->beyond_boundary = ng_norm(tang) > slack;
        }
    }
    out->gap = (out->beyond_boundary || rn >= 0) ? out->distance : -out->distance;
}

/* The outcomes of one Newton iteration on a patch. */
enum
{
    NG_STEP_MOVED = 0,      /* moved by more than the tolerance */
    NG_STEP_CONVERGED,      /* moved by less: converged after this step */
    NG_STEP_STATIONARY,     /* not moved: a KKT vertex, or no descent left */
    NG_STEP_COLLAPSED       /* not moved: no 2D step on a collapsed patch */
};

/* The largest magnitude of the coordinates of p and of record r's
 * corners. */
static double coord_scale(const ng_patch_rec *r, const double p[3])
{
    return ng_max(ng_max(ng_max(fabs(p[0]), fabs(p[1])), fabs(p[2])), r->coord);
}

/* The convergence tolerance on patch r: step_tol times the patch size plus
 * the round-off of the coordinates (8 ulp of the largest of p and the
 * corners), which is also returned in *roundoff. */
static double patch_tolerance(const ng_patch_rec *r, const double p[3],
                              double step_tol, double *roundoff)
{
    *roundoff = 8*DBL_EPSILON*coord_scale(r, p);
    return step_tol*r->size + *roundoff;
}

/* The active bounds at s: those it sits on with the gradient g pointing
 * outward (g.inward > 0); flags in active[], returns their number. */
static int active_bounds(const double s[2], const double g[2], int active[3])
{
    int n_active = 0;
    for (int k = 0; k < 3; ++k)
    {
        if (on_bound(s, k)
         && g[0]*inward[k][0] + g[1]*inward[k][1] > 0)
        {
            active[k] = 1;
            ++n_active;
        }
    }
    return n_active;
}

/* The Newton direction d in the free subspace and its ratio-test step
 * alpha.  A direction blocked by a bound the point sits on (alpha = 0, d
 * pointing out through it) makes that bound active too, and the direction
 * is taken again in the smaller subspace; stops at two active bounds (a
 * vertex).  Returns newton_direction's collapsed flag. */
static int free_direction(const ng_patch_eval *e, const double r[3], const double s[2],
                          int active[3], int *n_active, double d[2], double *alpha)
{
    int collapsed = 0;
    while (*n_active < 2)
    {
        collapsed = newton_direction(e, r, active, *n_active, d);
        *alpha = max_step(s, d);
        if (*alpha > 0)
        {
            break;
        }
        int blocked = 0;
        for (int k = 0; k < 3; ++k)
        {
            if (!active[k] && on_bound(s, k)
             && d[0]*inward[k][0] + d[1]*inward[k][1] < 0)
            {
                active[k] = 1;
                ++*n_active;
                blocked = 1;
                break;
            }
        }
        if (!blocked)
        {
            break;
        }
    }
    return collapsed;
}

/* Backtracking (Armijo) along d from s: alpha halved, at most 60 times,
 * until f(trial) <= f0 + 1e-4 alpha slope plus the round-off allowance;
 * each trial point clamped into the domain.  The last trial is returned,
 * with its point and derivatives in *at (the full step's evaluation is the
 * next iteration's, which most steps take). */
static void armijo_step(const ng_surface *surf, ng_index t, const double p[3],
                        const double s[2], const double d[2], double alpha,
                        double slope, double f0, double roundoff, double trial[2],
                        ng_patch_eval *at)
{
    double allowance = -1; /* |r| roundoff + roundoff^2, r at s: when needed */
    int half = 0;
    for (; half < 60; ++half)
    {
        trial[0] = s[0] + alpha*d[0];
        trial[1] = s[1] + alpha*d[1];
        clamp_domain(trial);
        double f;
        if (half == 0)
        {
            ng_patch_derivatives(surf, t, trial[0], trial[1], at);
            double r[3];
            ng_sub(at->x, p, r);
            f = 0.5*ng_dot(r, r);
        }
        else
        {
            f = 0.5*dist2_at(surf, t, trial, p);
        }
        /* the allowance is not negative: f <= base decides it already
         * where it holds */
        double base = f0 + 1e-4*alpha*slope;
        if (f <= base)
        {
            break;
        }
        if (allowance < 0)
        {
            allowance = sqrt(2*f0)*roundoff + roundoff*roundoff;
        }
        if (f <= base + allowance)
        {
            break;
        }
        alpha *= 0.5;
    }
    if (half > 0)
    {
        ng_patch_derivatives(surf, t, trial[0], trial[1], at);
    }
}

/* One iteration of the constrained Newton method of ng_project_on_patch
 * from s (updated in place), whose point and derivatives are in *e (those
 * of the new s in *next when it moved): active bounds, the direction in the
 * free subspace, the line search, and the physical length of the move
 * compared with tol.  Returns an NG_STEP_ outcome. */
static int newton_iteration(const ng_surface *surf, ng_index t, const double p[3],
                            double roundoff, double tol, double s[2],
                            const ng_patch_eval *e, ng_patch_eval *next)
{
    double r[3];
    ng_sub(e->x, p, r);
    double g[2] = {ng_dot(e->x_eta, r), ng_dot(e->x_zeta, r)};

    int active[3] = {0, 0, 0};
    int n_active = active_bounds(s, g, active);
    double d[2] = {0, 0}, alpha = 0;
    int collapsed = free_direction(e, r, s, active, &n_active, d, &alpha);
    if (n_active >= 2)
    {
        return NG_STEP_STATIONARY; /* a vertex where both edges push outward */
    }
    if (collapsed)
    {
        return NG_STEP_COLLAPSED; /* d = 0 here is no sign of a minimum */
    }

    double slope = g[0]*d[0] + g[1]*d[1];
    if (!(slope < 0))
    {
        return NG_STEP_STATIONARY; /* no descent left: stationary to round-off */
    }
    double f0 = 0.5*ng_dot(r, r);
    double trial[2];
    armijo_step(surf, t, p, s, d, alpha, slope, f0, roundoff, trial, next);
    double move[3];
    for (int i = 0; i < 3; ++i)
    {
        move[i] = (trial[0] - s[0])*e->x_eta[i] + (trial[1] - s[1])*e->x_zeta[i];
    }
    s[0] = trial[0];
    s[1] = trial[1];
    return ng_dot(move, move) <= tol*tol ? NG_STEP_CONVERGED : NG_STEP_MOVED;
}

/* Newton iterations from s until converged, collapsed or max_iterations;
 * the iterations counted are those that took a line-search step.  Sets
 * out->iterations, out->collapsed and NG_ERR_MAXITER in out->status, and
 * returns the squared distance from p to the final point. */
static double newton_on_patch(const ng_surface *surf, ng_index t, const double p[3],
                              const ng_project_config *cfg, double roundoff,
                              double tol, double s[2], ng_projection *out)
{
    int converged = 0, it = 0;
    ng_patch_eval evals[2], *e = &evals[0], *next = &evals[1];
    ng_patch_derivatives(surf, t, s[0], s[1], e);
    for (; it < cfg->max_iterations && !converged; ++it)
    {
        int step = newton_iteration(surf, t, p, roundoff, tol, s, e, next);
        if (step == NG_STEP_MOVED || step == NG_STEP_CONVERGED)
        {
            ng_patch_eval *moved = next;
            next = e;
            e = moved;
        }
        if (step == NG_STEP_STATIONARY)
        {
            converged = 1;
            break;
        }
        if (step == NG_STEP_COLLAPSED)
        {
            out->collapsed = 1;
            break;
        }
        converged = step == NG_STEP_CONVERGED;
    }
    out->iterations = it;
    if (!converged && !out->collapsed)
    {
        out->status = NG_ERR_MAXITER;
    }
    double r[3];
    ng_sub(e->x, p, r);
    return ng_dot(r, r);
}

/*
 * Constrained Newton on one patch.  f(s) = |x(s) - P|^2/2 over the closed
 * triangle; gradient g_a = x_a.r and Hessian H_ab = x_a.x_b + x_ab.r with
 * r = x - P (for a foot point with gap g this is m_ab - g b_ab, the metric
 * minus gap times curvature: singular at focal points).  Each iteration:
 * bounds the point sits on whose gradient points outward are active; with
 * none, the 2x2 Newton step; with one, the 1D Newton step along that edge;
 * with two (a vertex) the KKT conditions hold and it stops.  A Hessian that
 * is not positive definite is shifted (Levenberg) until it is; the step is
 * clipped to the domain (ratio test) and halved until f decreases (Armijo,
 * with a round-off allowance).  Converged when the point moves by less than
 * step_tol*(patch size) plus the round-off of the coordinates.  Where
 * x_eta and x_zeta are parallel (a patch folded onto a curve) there is no 2D
 * step: it stops there, not converged, with out->collapsed set.
 * Flat patches: the flat closest point is exact, no iteration.
 */
ng_status ng_project_on_patch(const ng_surface *surf, ng_index t, const double p[3],
                              const ng_project_config *config, ng_projection *out)
{
    ng_project_config def = ng_project_config_default();
    const ng_project_config *cfg = config ? config : &def;
    const ng_patch_rec *r = &surf->recs[surf->slot[t]];
    double roundoff;
    double tol = patch_tolerance(r, p, cfg->step_tol, &roundoff);

    double s[2];
    const double *x[3];
    ng_corners(surf, t, x);
    flat_closest(x[0], x[1], x[2], p, s);
    out->status = NG_OK;
    out->iterations = 0;
    out->patches_tested = 1;
    out->collapsed = 0;

    if (surf->config.model != NG_MODEL_FLAT)
    {
        newton_on_patch(surf, t, p, cfg, roundoff, tol, s, out);
    }
    finish(surf, t, r, s, p, tol, out);
    return out->status;
}

/* Whether trial (within radius) beats the best so far: a patch that
 * collapsed beats none that did not, whatever the distances, since its point
 * is not known to be its closest and its normal is the flat triangle's. */
static int beats(const ng_projection *trial, double radius, int have,
                 const ng_projection *best)
{
    if (!(trial->distance <= radius))
    {
        return 0;
    }
    if (!have)
    {
        return 1;
    }
    if (trial->collapsed != best->collapsed)
    {
        return best->collapsed;
    }
    return trial->distance < best->distance;
}

static void not_found(const double p[3], double radius, ng_status status,
                      ng_projection *out)
{
    memset(out, 0, sizeof *out);
    out->status = status;
    out->patch = -1;
    memcpy(out->point, p, sizeof out->point);
    out->distance = out->gap = radius;
}

/* The state of a search for the closest patch: the best candidate so far
 * (valid once have is set; its patch, eta, zeta, distance, status,
 * iterations and collapsed flag: finish() fills the rest once, for the
 * winner), the distance that prunes the search (the radius, or the warm
 * patch's upper bound, while the best is collapsed or there is none), the
 * round-off allowed to the lower bounds, and the count of patches projected
 * on. */
typedef struct search_state
{
    const ng_surface *surf;
    const double *p;
    ng_local_point lp;        /* p in the surface's local frame */
    double radius;
    const ng_project_config *cfg;
    ng_projection best, trial;
    size_t best_j;            /* the best's test and record */
    int have, tested;
    double best_d, slack;
} search_state;

/* The distance from p to the flat triangle's point s, x its corners, the
 * point evaluated as the flat patch's polynomial is, c00 + eta c10 + zeta
 * c01 (c10 = x10 - x00, c01 = x11 - x10). */
static double flat_distance(const double *x[3], const double p[3], const double s[2])
{
    double d[3];
    for (int i = 0; i < 3; ++i)
    {
        d[i] = p[i] - (x[0][i] + s[0]*(x[1][i] - x[0][i]) + s[1]*(x[2][i] - x[1][i]));
    }
    return ng_norm(d);
}

/* Start loading the cache lines of bytes (> 0) from start: one every 64
 * bytes and the last one's. */
static inline void prefetch_lines(const void *start, size_t bytes)
{
    const char *c = start;
    for (size_t b = 0; b < bytes; b += 64)
    {
        __builtin_prefetch(c + b);
    }
    __builtin_prefetch(c + bytes - 1);
}

/* Start loading what finishing a flat answer on patch tri reads, while the
 * search goes on: its neighbours and its corners (through tris, and their
 * boundary flags). */
static inline void prefetch_finish(const ng_surface *surf, ng_index tri)
{
    __builtin_prefetch(surf->neighbours + 3*(size_t)tri);
    __builtin_prefetch(surf->tris + 3*(size_t)tri);
}

/*
 * Project on the patch of test and record j: from the flat triangle's
 * closest point, Newton on a curved patch, nothing more on a flat one (the
 * flat point is exact); keep it when it beats the best so far.  Before Newton, a second
 * lower bound: the patch lies within r->deviation of its flat triangle, so
 * it is no nearer to p than the flat distance less that, and less the flat
 * closest point's own round-off (r->flat_error relative to the coordinates'
 * magnitude): a patch it puts beyond the best so far is not projected on.
 */
static void project_candidate(search_state *q, size_t j)
{
    const double *p = q->p;
    const ng_patch_test *test = &q->surf->tests[j];
    ng_projection *tr = &q->trial;
    double s[2];
    const double *x[3];
    ng_test_corners(q->surf, test, x);
    flat_closest(x[0], x[1], x[2], p, s);
    tr->status = NG_OK;
    tr->iterations = 0;
    tr->collapsed = 0;
    tr->patch = test->tri;
    if (q->surf->config.model == NG_MODEL_FLAT)
    {
        tr->distance = flat_distance(x, p, s);
    }
    else
    {
        const ng_patch_rec *r = &q->surf->recs[j];
        if (r->deviation > 0)
        {
            double error = r->flat_error*(coord_scale(r, p) + r->size);
            if (flat_distance(x, p, s) - r->deviation - error > q->best_d + q->slack)
            {
                return;
            }
        }
        double roundoff, tol = patch_tolerance(r, p, q->cfg->step_tol, &roundoff);
        tr->distance = sqrt(newton_on_patch(q->surf, test->tri, p, q->cfg, roundoff, tol,
                                            s, tr));
    }
    tr->eta = s[0];
    tr->zeta = s[1];
    ++q->tested;
    if (beats(tr, q->radius, q->have, &q->best))
    {
        if (q->surf->config.model == NG_MODEL_FLAT) /* a curved one's Newton read them */
        {
            prefetch_finish(q->surf, test->tri);
        }
        q->best_j = j;
        q->best = *tr;
        q->best_d = tr->collapsed ? q->radius : tr->distance;
        q->have = 1;
    }
}

/* Whether a squared lower bound b2 of ng_patch_bound2 (-1: separated)
 * leaves the patch able to beat the best so far, to the round-off of the
 * coordinates and the margin of the single-precision bound. */
static int may_beat(const search_state *q, double b2)
{
    double d = q->best_d + q->slack + q->lp.margin;
    return b2 >= 0 && b2 <= d*d;
}

/* The paper's search: every patch whose box (its leaf's) and separating
 * axes come within the radius, projected on unless its lower bound exceeds
 * the best distance so far (ng_each_leaf's order, no pruning by the
 * hierarchy's inner nodes). */
static void brute_force_leaf(void *ctx, int32_t ref, float d2)
{
    search_state *q = ctx;
    double reach = ng_reach(&q->lp, q->best_d);
    if (d2 > reach*reach)
    {
        return;
    }
    size_t first = (size_t)NG_LEAF_FIRST(ref);
    for (size_t j = first; j < first + (size_t)NG_LEAF_COUNT(ref); ++j)
    {
        if (may_beat(q, ng_patch_bound2(q->surf, j, &q->lp, q->best_d)))
        {
            project_candidate(q, j);
        }
    }
}

static void search_brute_force(search_state *q)
{
    ng_each_leaf(q->surf, &q->lp, brute_force_leaf, q);
}

/*
 * Rejection before Newton, on the candidates of one leaf: each one's lower
 * bound (ng_patch_bound2), nearest bound first, each projected on unless its
 * bound has come to exceed the best distance so far.
 */
static void search_leaf(search_state *q, int32_t ref)
{
    size_t first = (size_t)NG_LEAF_FIRST(ref);
    const ng_patch_test *r = q->surf->tests + first;
    int idx[8];
    double bound2[8], d = q->best_d + q->slack + q->lp.margin;
    int n = ng_leaf_candidates(q->surf, ref, &q->lp, q->best_d, d*d, idx, bound2);
    for (int k = 0; k < n; ++k)
    {
        /* the corners of every candidate start loading before the first
         * is projected */
        for (int c = 0; c < 3; ++c)
        {
            __builtin_prefetch(q->surf->points + 3*(size_t)r[idx[k]].corner[c]);
        }
    }
    for (int k = 0; k < n; ++k)
    {
        if (may_beat(q, bound2[k]))
        {
            project_candidate(q, first + (size_t)idx[k]);
        }
    }
}

/* Start loading what a reference pushed on the stack will read: an inner
 * node's line, or a leaf's tests (a random query misses the cache at every
 * level; loads issued at push time overlap with the work on the nearer
 * child). */
static inline void prefetch(const ng_surface *surf, int32_t ref)
{
    if (ref >= 0)
    {
        __builtin_prefetch(&surf->nodes[ref]);       /* 128 bytes, aligned */
        __builtin_prefetch((const char *)&surf->nodes[ref] + 64);
        return;
    }
    size_t count = (size_t)NG_LEAF_COUNT(ref);
    prefetch_lines(surf->tests + NG_LEAF_FIRST(ref), count*sizeof *surf->tests);
    if (surf->config.model != NG_MODEL_FLAT) /* flat candidates read no record */
    {
        prefetch_lines(surf->recs + NG_LEAF_FIRST(ref), count*sizeof *surf->recs);
    }
}

/* The BVH search: depth-first, nearest child first; each reference is
 * pushed with its box's squared distance, computed once, and dropped when
 * popped if the best distance so far has shrunk below it. */
static void search_bvh(search_state *q)
{
    const ng_surface *surf = q->surf;
    const ng_local_point *lp = &q->lp;
    int32_t ref_stack[NG_QUERY_STACK];
    float d2_stack[NG_QUERY_STACK];
    size_t depth = 0;
    ref_stack[0] = surf->root;
    d2_stack[0] = 0; /* the root's box is tested by its node */
    depth = 1;
    while (depth)
    {
        --depth;
        double reach = ng_reach(lp, q->best_d);
        if (d2_stack[depth] > reach*reach)
        {
            continue;
        }
        int32_t ref = ref_stack[depth];
        if (ref < 0)
        {
            search_leaf(q, ref);
            continue;
        }
        const ng_bvh_node *node = &surf->nodes[ref];
        float d2[NG_WIDTH];
        double best2 = reach*reach;
        ng_node_dist2(node, lp, d2);
        /* the children within reach, farthest first on the stack */
        int order[NG_WIDTH], n = 0;
        for (int c = 0; c < NG_WIDTH; ++c)
        {
            if (d2[c] <= best2)
            {
                int k = n++;
                while (k > 0 && d2[order[k - 1]] < d2[c])
                {
                    order[k] = order[k - 1];
                    --k;
                }
                order[k] = c;
            }
        }
        for (int k = 0; k < n; ++k)
        {
            int c = order[k];
            prefetch(surf, node->child[c]);
            ref_stack[depth] = node->child[c];
            d2_stack[depth++] = d2[c];
        }
    }
}

/* An upper bound on the distance from p to patch t: that of the patch's
 * point at the flat triangle's closest point (Newton on t only descends
 * from there), widened by the slack. */
static double upper_bound(const search_state *q, ng_index t)
{
    double s[2];
    const double *x[3];
    ng_corners(q->surf, t, x);
    flat_closest(x[0], x[1], x[2], q->p, s);
    return sqrt(dist2_at(q->surf, t, s, q->p)) + q->slack;
}

/* A search for p within radius, nothing found yet: the slack of the
 * bounds is 16 ulp of the coordinates involved. */
static void start_search(search_state *q, const ng_surface *surf, const double p[3],
                         double radius, const ng_project_config *cfg)
{
    q->surf = surf;
    q->p = p;
    double pl[3];
    ng_to_local(surf, p, pl);
    q->lp = ng_local_point_of(surf, pl);
    q->radius = radius;
    q->cfg = cfg;
    q->have = 0;
    q->tested = 0;
    q->best_d = radius;
    q->slack = 16*DBL_EPSILON*(ng_max(ng_max(fabs(p[0]), fabs(p[1])), fabs(p[2])) + surf->coord);
}

double ng_project_candidate(const ng_surface *surf, ng_index t, const double p[3],
                            double best, const ng_project_config *config,
                            double st[2])
{
    ng_project_config def = ng_project_config_default();
    if (!surf || !p || t < 0 || (size_t)t >= surf->n_tris || !(best > 0))
    {
        return HUGE_VAL;
    }
    search_state q;
    start_search(&q, surf, p, best, config ? config : &def);
    size_t j = (size_t)surf->slot[t];
    if (!may_beat(&q, ng_patch_bound2(surf, j, &q.lp, best)))
    {
        return HUGE_VAL;
    }
    project_candidate(&q, j);
    if (!q.have)
    {
        return HUGE_VAL;
    }
    if (st)
    {
        st[0] = q.best.eta;
        st[1] = q.best.zeta;
    }
    return q.best.distance;
}

ng_status ng_projection_at(const ng_surface *surf, ng_index t, const double p[3],
                           const double st[2], const ng_project_config *config,
                           ng_projection *out)
{
    ng_project_config def = ng_project_config_default();
    const ng_project_config *cfg = config ? config : &def;
    if (!surf || !p || !st || !out || t < 0 || (size_t)t >= surf->n_tris)
    {
        return NG_ERR_INVALID;
    }
    double s[2] = {st[0], st[1]}, roundoff;
    const ng_patch_rec *r = &surf->recs[surf->slot[t]];
    finish(surf, t, r, s, p, patch_tolerance(r, p, cfg->step_tol, &roundoff), out);
    out->status = NG_OK;
    out->iterations = 0;
    out->patches_tested = 0;
    out->collapsed = 0;
    return NG_OK;
}

static void search(search_state *q)
{
    if (q->cfg->search == NG_SEARCH_BRUTE_FORCE)
    {
        search_brute_force(q);
    }
    else
    {
        search_bvh(q);
    }
}

ng_status ng_project_point(const ng_surface *surf, const double p[3], double radius,
                           ng_index warm_patch, const ng_project_config *config,
                           ng_projection *out)
{
    ng_project_config def = ng_project_config_default();
    const ng_project_config *cfg = config ? config : &def;
    if (!out)
    {
        return NG_ERR_INVALID;
    }
    if (!surf || !p || !isfinite(p[0]) || !isfinite(p[1]) || !isfinite(p[2])
     || !(radius > 0) || cfg->max_iterations < 0 || !(cfg->step_tol >= 0))
    {
        not_found(p && isfinite(p[0]) && isfinite(p[1]) && isfinite(p[2])
                  ? p : (const double[3]){0, 0, 0},
                  radius > 0 && isfinite(radius) ? radius : 0, NG_ERR_INVALID, out);
        return NG_ERR_INVALID;
    }

    search_state q;
    start_search(&q, surf, p, radius, cfg);

    /* A warm patch prunes the search from the start by its upper bound (it
     * is then found again in the search, at a distance within the bound);
     * should the answer be a collapsed patch, or none, farther candidates
     * pruned by that bound could have won: the search runs again from the
     * radius. */
    int done = 0;
    if (warm_patch >= 0 && (size_t)warm_patch < surf->n_tris)
    {
        double ub = upper_bound(&q, warm_patch);
        if (ub < radius)
        {
            q.best_d = ub;
            search(&q);
            done = q.have && !q.best.collapsed;
            q.have = done;
            q.best_d = done ? q.best_d : radius;
        }
    }
    if (!done)
    {
        search(&q);
    }
    if (!q.have)
    {
        not_found(p, radius, NG_NOT_FOUND, out);
        out->patches_tested = q.tested;
        return NG_NOT_FOUND;
    }
    double s[2] = {q.best.eta, q.best.zeta}, roundoff;
    const ng_patch_rec *r = &surf->recs[q.best_j];
    ng_patch_rec flat;
    if (surf->config.model == NG_MODEL_FLAT)
    {
        /* the scales from the corners, in cache, not the record */
        const double *x[3];
        ng_test_corners(surf, &surf->tests[q.best_j], x);
        ng_rec_scales(x, &flat.coord, &flat.size);
        r = &flat;
    }
    finish(surf, q.best.patch, r, s, p, patch_tolerance(r, p, cfg->step_tol, &roundoff),
           out);
    out->status = q.best.status;
    out->iterations = q.best.iterations;
    out->collapsed = q.best.collapsed;
    out->patches_tested = q.tested;
    return out->status;
}

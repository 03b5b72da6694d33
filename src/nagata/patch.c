/*
 * patch.c - Nagata edge coefficients (with their guard), patch polynomials,
 * patch evaluation and control-net boxes.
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
 * large c along d: 36-350 |d| was seen at |a| = 0.99995, and normals that
 * agree to 3e-4 rad but tilt the same way along d by 3e-4 (estimation noise)
 * give |c| = 2|d|, since c ~ tilt/angle.  So the component of c along d is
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
            /* the other side's corner normals at the same two points */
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
            double t0[3], t1[3], d[3];
            ng_cross(n0, s->corner_normals + 9*u + 3*ka, t0);
            ng_cross(n1, s->corner_normals + 9*u + 3*kub, t1);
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

void ng_build_patches(ng_surface *s)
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
                edge_coeff_of_side(s, t, k);
                done[e] |= 0x80;
            }
        }
    }
    for (size_t e = 0; e < s->n_edges; ++e)
    {
        done[e] &= 0x7f;
    }

    for (size_t t = 0; t < nt; ++t)
    {
        const ng_index *v = s->tris + 3*t;
        const double *x00 = s->points + 3*v[0];
        const double *x10 = s->points + 3*v[1];
        const double *x11 = s->points + 3*v[2];
        const double *c1 = s->edge_c + 3*s->tri_edges[3*t + 0];
        const double *c2 = s->edge_c + 3*s->tri_edges[3*t + 1];
        const double *c3 = s->edge_c + 3*s->tri_edges[3*t + 2];
        double *q = s->coeff + 18*t;
        for (int i = 0; i < 3; ++i)
        {
            q[0 + i] = x00[i];                                  /* c00 */
            q[3 + i] = x10[i] - x00[i] - c1[i];                 /* c10 */
            q[6 + i] = x11[i] - x10[i] + c1[i] - c3[i];         /* c01 */
            q[9 + i] = c3[i] - c1[i] - c2[i];                   /* c11 */
            q[12 + i] = c1[i];                                  /* c20 */
            q[15 + i] = c2[i];                                  /* c02 */
        }

        double ab[3], ac[3], bc[3], *n = s->flat_normal + 3*t;
        ng_sub(x10, x00, ab);
        ng_sub(x11, x00, ac);
        ng_sub(x11, x10, bc);
        ng_cross(ab, ac, n);
        ng_normalise(n);
        if (s->config.flip_normals)
        {
            ng_scale(n, -1);
        }
        s->size[t] = sqrt(fmax(ng_dot(ab, ab), fmax(ng_dot(ac, ac), ng_dot(bc, bc))));

        double *lo = s->boxes + 6*t, *hi = lo + 3;
        const double *cs[3] = {c1, c2, c3};
        const double *xs[3] = {x00, x10, x11};
        for (int i = 0; i < 3; ++i)
        {
            lo[i] = fmin(x00[i], fmin(x10[i], x11[i]));
            hi[i] = fmax(x00[i], fmax(x10[i], x11[i]));
            for (int k = 0; k < 3; ++k)
            {
                double cp = 0.5*(xs[k][i] + xs[(k + 1)%3][i]) - 0.5*cs[k][i];
                lo[i] = fmin(lo[i], cp);
                hi[i] = fmax(hi[i], cp);
            }
        }
    }
}

void ng_patch_point(const ng_surface *s, ng_index t, double eta, double zeta,
                    double x[3])
{
    const double *q = s->coeff + 18*t;
    for (int i = 0; i < 3; ++i)
    {
        x[i] = q[i] + eta*(q[3 + i] + eta*q[12 + i] + zeta*q[9 + i])
             + zeta*(q[6 + i] + zeta*q[15 + i]);
    }
}

void ng_patch_evaluate(const ng_surface *s, ng_index t, double eta, double zeta,
                       ng_patch_eval *out)
{
    const double *q = s->coeff + 18*t;
    ng_patch_point(s, t, eta, zeta, out->x);
    for (int i = 0; i < 3; ++i)
    {
        out->x_eta[i] = q[3 + i] + q[9 + i]*zeta + 2*q[12 + i]*eta;
        out->x_zeta[i] = q[6 + i] + q[9 + i]*eta + 2*q[15 + i]*zeta;
        out->x_eta_eta[i] = 2*q[12 + i];
        out->x_eta_zeta[i] = q[9 + i];
        out->x_zeta_zeta[i] = 2*q[15 + i];
    }
    ng_cross(out->x_eta, out->x_zeta, out->normal);
    double len = ng_normalise(out->normal);
    if (!(len > 1e-14*s->size[t]*s->size[t]))
    {
        memcpy(out->normal, s->flat_normal + 3*t, sizeof out->normal);
    }
    else if (s->config.flip_normals)
    {
        ng_scale(out->normal, -1);
    }
}

void ng_patch_box(const ng_surface *s, ng_index t, double lo[3], double hi[3])
{
    memcpy(lo, s->boxes + 6*t, 3*sizeof *lo);
    memcpy(hi, s->boxes + 6*t + 3, 3*sizeof *hi);
}

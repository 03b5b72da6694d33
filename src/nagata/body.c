/*
 * body.c - the deformable body's polygonal boundary smoothed like the tool:
 * point normals, open-boundary correction, face-centre offsets (body.h).
 */
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "nagata/body.h"

static ng_status check_body(const ng_body_faces *b)
{
    if (!b || (b->n_points && !b->points) || !b->face_start
        || (b->n_faces && !b->face_points))
    {
        return NG_ERR_INVALID;
    }
    for (size_t i = 0; i < 3*b->n_points; ++i)
    {
        if (!isfinite(b->points[i]))
        {
            return NG_ERR_NONFINITE;
        }
    }
    for (size_t f = 0; f < b->n_faces; ++f)
    {
        ng_index s = b->face_start[f], e = b->face_start[f + 1];
        if (e - s < 3)
        {
            return NG_ERR_INVALID;
        }
        for (ng_index k = s; k < e; ++k)
        {
            if (b->face_points[k] < 0 || (size_t)b->face_points[k] >= b->n_points)
            {
                return NG_ERR_INDEX;
            }
        }
    }
    return NG_OK;
}

static const double *corner_point(const ng_body_faces *b, ng_index s, ng_index n,
                                  ng_index k)
{
    return b->points + 3*(size_t)b->face_points[s + (k + n)%n];
}

/* The normal at corner k of the face starting at s: the point's, or the
 * face's own nf where the two differ by more than half the feature angle (a
 * crease of the body keeps its faces flat up to it). */
static const double *corner_normal(const ng_body_faces *b, const double *normals,
                                   const double nf[3], double crease_cos,
                                   ng_index s, ng_index k)
{
    const double *n = normals + 3*(size_t)b->face_points[s + k];
    return ng_dot(n, nf) < crease_cos ? nf : n;
}

/* Unit normal of face f by Newell's sum (any polygon, planar or not). */
static void face_normal(const ng_body_faces *b, size_t f, double n[3])
{
    ng_index s = b->face_start[f], m = b->face_start[f + 1] - s;
    n[0] = n[1] = n[2] = 0;
    for (ng_index k = 0; k < m; ++k)
    {
        const double *p = corner_point(b, s, m, k), *q = corner_point(b, s, m, k + 1);
        double c[3];
        ng_cross(p, q, c);
        n[0] += c[0];
        n[1] += c[1];
        n[2] += c[2];
    }
    ng_normalise(n);
}

/*
 * Max's weights (Max 1999): the corner's cross product e1 x e2 over
 * |e1|^2 |e2|^2, e1 and e2 its two edges, i.e. the face normal weighted by
 * sin(angle)/(|e1| |e2|).  Exact for points on a sphere (Max) and so on a
 * circular arc however the faces along it vary in size: the chords of an
 * arc turn by angles proportional to their lengths, which 1/|e| weights
 * balance.  Angle weights are exact only where the faces at a point are
 * alike; on a body meshed irregularly along an arc they are first order.
 */
ng_status ng_body_normal_sums(const ng_body_faces *b, double *sums)
{
    ng_status st = check_body(b);
    if (st != NG_OK || (b->n_points && !sums))
    {
        return st != NG_OK ? st : NG_ERR_INVALID;
    }
    if (b->n_points)
    {
        memset(sums, 0, 3*b->n_points*sizeof *sums);
    }
    for (size_t f = 0; f < b->n_faces; ++f)
    {
        ng_index s = b->face_start[f], m = b->face_start[f + 1] - s;
        for (ng_index k = 0; k < m; ++k)
        {
            const double *p = corner_point(b, s, m, k);
            double e1[3], e2[3], c[3];
            ng_sub(corner_point(b, s, m, k + 1), p, e1);
            ng_sub(corner_point(b, s, m, k - 1), p, e2);
            ng_cross(e1, e2, c);
            double l2 = ng_dot(e1, e1)*ng_dot(e2, e2);
            if (l2 > 0)
            {
                double *sum = sums + 3*(size_t)b->face_points[s + k];
                ng_axpy(sum, 1/l2, c, sum);
            }
        }
    }
    return NG_OK;
}

static int compare_edges(const void *a, const void *b)
{
    const ng_index *x = a, *y = b;
    return x[0] != y[0] ? (x[0] > y[0]) - (x[0] < y[0]) : (x[1] > y[1]) - (x[1] < y[1]);
}

ng_status ng_body_open_points(const ng_body_faces *b, unsigned char *open)
{
    ng_status st = check_body(b);
    if (st != NG_OK || (b->n_points && !open))
    {
        return st != NG_OK ? st : NG_ERR_INVALID;
    }
    size_t n_edges = (size_t)b->face_start[b->n_faces] - (size_t)b->face_start[0];
    ng_index *edges = malloc(2*(n_edges ? n_edges : 1)*sizeof *edges);
    if (!edges)
    {
        return NG_ERR_NOMEM;
    }
    size_t e = 0;
    for (size_t f = 0; f < b->n_faces; ++f)
    {
        ng_index s = b->face_start[f], m = b->face_start[f + 1] - s;
        for (ng_index k = 0; k < m; ++k)
        {
            ng_index p = b->face_points[s + k], q = b->face_points[s + (k + 1)%m];
            edges[2*e] = p < q ? p : q;
            edges[2*e + 1] = p < q ? q : p;
            ++e;
        }
    }
    qsort(edges, n_edges, 2*sizeof *edges, compare_edges);
    if (b->n_points)
    {
        memset(open, 0, b->n_points);
    }
    for (size_t i = 0; i < n_edges;)
    {
        size_t j = i + 1;
        while (j < n_edges && !compare_edges(edges + 2*i, edges + 2*j))
        {
            ++j;
        }
        if (j - i == 1)
        {
            open[edges[2*i]] = open[edges[2*i + 1]] = 1;
        }
        i = j;
    }
    free(edges);
    return NG_OK;
}

/* Add the arc condition of edge v->w to v's normal equations. */
static void add_arc_condition(const double *xv, const double *xw,
                              const double *nv, const double *nw, double eq[5])
{
    double d[3], t1[3], t2[3], sum[3];
    ng_sub(xw, xv, d);
    if (!(ng_normalise(d) > 0))
    {
        return;
    }
    ng_tangent_basis(nv, t1, t2);
    ng_axpy(nv, 1, nw, sum);
    double a0 = ng_dot(t1, d), a1 = ng_dot(t2, d), r = -ng_dot(sum, d);
    eq[0] += a0*a0;
    eq[1] += a0*a1;
    eq[2] += a1*a1;
    eq[3] += a0*r;
    eq[4] += a1*r;
}

/*
 * The outline's outward direction at each open point: the sum, over the
 * sides (p, q) of the faces with both points open, of the unit
 * (q - p) x n_mid, n_mid the points' mean normal (the face lies to the left
 * of p -> q, right-handed about its normal).  A side two faces share is
 * seen from them in opposite directions with the same normals, so the two
 * cancel, whether the faces are on one processor or on two: the sum over
 * processors is the serial sum, and only the outline's sides remain.
 */
ng_status ng_body_outline_directions(const ng_body_faces *b, const double *normals,
                                     const unsigned char *open, double *dirs)
{
    ng_status st = check_body(b);
    if (st != NG_OK || (b->n_points && (!normals || !open || !dirs)))
    {
        return st != NG_OK ? st : NG_ERR_INVALID;
    }
    if (b->n_points)
    {
        memset(dirs, 0, 3*b->n_points*sizeof *dirs);
    }
    for (size_t f = 0; f < b->n_faces; ++f)
    {
        ng_index s = b->face_start[f], m = b->face_start[f + 1] - s;
        for (ng_index k = 0; k < m; ++k)
        {
            ng_index p = b->face_points[s + k], q = b->face_points[s + (k + 1)%m];
            if (!open[p] || !open[q])
            {
                continue;
            }
            double d[3], mid[3], out[3];
            ng_sub(b->points + 3*(size_t)q, b->points + 3*(size_t)p, d);
            ng_axpy(normals + 3*(size_t)p, 1, normals + 3*(size_t)q, mid);
            ng_cross(d, mid, out);
            if (ng_normalise(out) > 0)
            {
                ng_axpy(dirs + 3*(size_t)p, 1, out, dirs + 3*(size_t)p);
                ng_axpy(dirs + 3*(size_t)q, 1, out, dirs + 3*(size_t)q);
            }
        }
    }
    return NG_OK;
}

/* Whether point w's summed normal may anchor an arc condition along the
 * unit direction u: w is inside the patch, or on its outline with u along
 * it (within asin(NG_BALANCED_SIN) = 37 degrees), where its normal sees
 * faces on both sides along u.  Decided from the open flags and outline
 * directions, which are the same on every processor. */
#define NG_BALANCED_SIN 0.6

/* An outline point whose two outline sides turn by under 2 acos(0.9) = 52
 * degrees is on a straight stretch: |the sum of their outward units| >
 * 2 NG_BODY_STRAIGHT. */
#define NG_BODY_STRAIGHT 0.9

static int anchors_along(const unsigned char *open, const double *dirs, size_t w,
                         const double u[3])
{
    if (!open[w])
    {
        return 1;
    }
    double len = ng_norm(dirs + 3*w);
    return len < 1e-6 || fabs(ng_dot(dirs + 3*w, u)) < NG_BALANCED_SIN*len;
}

ng_status ng_body_open_equations(const ng_body_faces *b, const double *normals,
                                 const unsigned char *open, const double *dirs,
                                 double *eq)
{
    ng_status st = check_body(b);
    if (st != NG_OK || (b->n_points && (!normals || !open || !dirs || !eq)))
    {
        return st != NG_OK ? st : NG_ERR_INVALID;
    }
    for (size_t f = 0; f < b->n_faces; ++f)
    {
        ng_index s = b->face_start[f], m = b->face_start[f + 1] - s;
        for (ng_index k = 0; k < m; ++k)
        {
            size_t v = (size_t)b->face_points[s + k];
            if (!open[v])
            {
                continue;
            }
            for (ng_index o = 1; o < m; ++o)
            {
                /* across the face (a quad's diagonal) only a point inside
                 * the patch anchors: an outline point's normal is balanced
                 * along the outline only, and a diagonal is not along it */
                size_t w = (size_t)b->face_points[s + (k + o)%m];
                if (open[w] && o != 1 && o != m - 1)
                {
                    continue;
                }
                double d[3];
                ng_sub(b->points + 3*w, b->points + 3*v, d);
                if (ng_normalise(d) > 0 && anchors_along(open, dirs, w, d))
                {
                    add_arc_condition(b->points + 3*v, b->points + 3*w,
                                      normals + 3*v, normals + 3*w, eq + NG_BODY_OPEN_TERMS*v);
                    eq[NG_BODY_OPEN_TERMS*v + 5] += !open[w];
                }
            }
        }
    }
    return NG_OK;
}

void ng_body_open_tilt(size_t n_points, const double *equations,
                       const unsigned char *open, const double *dirs, double *normals)
{
    for (size_t v = 0; v < n_points; ++v)
    {
        if (!open[v])
        {
            continue;
        }
        const double *e = equations + NG_BODY_OPEN_TERMS*v;
        double *n = normals + 3*v, t1[3], t2[3], x0, x1;
        ng_tangent_basis(n, t1, t2);
        double u0 = ng_dot(dirs + 3*v, t1), u1 = ng_dot(dirs + 3*v, t2);
        double len = sqrt(u0*u0 + u1*u1);
        if (!(e[5] > 0) && len > 2*NG_BODY_STRAIGHT)
        {
            /* no anchor inside the patch (a strip one face wide) on a
             * straight stretch of outline: the summed normal is balanced
             * along the outline and one-sided only along its outward
             * direction u, so the tilt is along u; the outline's chain of
             * edges, which alone would set the tilt along it, is left out
             * (on a profile that is no circle it drifts with the sweeps) */
            u0 /= len;
            u1 /= len;
            double muu = u0*u0*e[0] + 2*u0*u1*e[1] + u1*u1*e[2];
            if (!(muu > 1e-12*(e[0] + e[2]) + 1e-300))
            {
                continue;
            }
            double alpha = (u0*e[3] + u1*e[4])/muu;
            x0 = alpha*u0;
            x1 = alpha*u1;
        }
        else
        {
            /* a tiny ridge keeps a one-direction system from being
             * singular: the unseen direction is left untilted */
            double eps = 1e-9*(e[0] + e[2]) + 1e-300;
            double m00 = e[0] + eps, m11 = e[2] + eps, det = m00*m11 - e[1]*e[1];
            if (!(det > 0))
            {
                continue;
            }
            x0 = (m11*e[3] - e[1]*e[4])/det;
            x1 = (m00*e[4] - e[1]*e[3])/det;
        }
        if (!(x0*x0 + x1*x1 < 0.5))
        {
            continue;
        }
        for (int c = 0; c < 3; ++c)
        {
            n[c] += x0*t1[c] + x1*t2[c];
        }
        ng_normalise(n);
    }
}

/*
 * The face's smoothed centre, on the line through its corner mean c along N,
 * the normalised sum of its corner normals n_k.  Two points a, b of a
 * sphere or a cylinder, with their normals, satisfy (b - a).(n_a + n_b) = 0
 * exactly (the chord is perpendicular to the sum of the radii), and a
 * circular arc does to first order in general.  Asked of the centre
 * c + h N, whose normal is N, and corner k it gives
 *   h_k = (x_k - c).(N + n_k) / (1 + N.n_k),
 * the height at which the circle through x_k with normal n_k meets the
 * line; the centre takes the mean of the h_k.  On a sphere or a cylinder
 * the sum of the corner normals points from the axis through c, so with
 * exact normals every h_k is exact whatever the polygon: the error is the
 * normals' (Max's weights are exact on spheres).  Where N is tilted by e
 * from the true normal the h_k err by O(e |x_k - c|), but sum(x_k - c) = 0
 * cancels that in the mean, to O(e^2 h).  A corner more than 90 degrees
 * from N counts as at 90 (the denominator at least 1).
 */
ng_status ng_body_surface_offsets(const ng_body_faces *b, const double *normals,
                                  double feature_angle, double *offsets)
{
    ng_status st = check_body(b);
    if (st != NG_OK || (b->n_points && !normals) || (b->n_faces && !offsets)
        || !(feature_angle >= 0))
    {
        return st != NG_OK ? st : NG_ERR_INVALID;
    }
    double crease_cos = cos(0.5*feature_angle*NG_PI/180);
    for (size_t f = 0; f < b->n_faces; ++f)
    {
        double nf[3], mean[3] = {0, 0, 0}, axis[3] = {0, 0, 0};
        face_normal(b, f, nf);
        ng_index s = b->face_start[f], m = b->face_start[f + 1] - s;
        for (ng_index k = 0; k < m; ++k)
        {
            ng_axpy(mean, 1.0/m, corner_point(b, s, m, k), mean);
            ng_axpy(axis, 1, corner_normal(b, normals, nf, crease_cos, s, k), axis);
        }
        if (!(ng_normalise(axis) > 0))
        {
            memcpy(axis, nf, sizeof axis);
        }
        double h = 0;
        for (ng_index k = 0; k < m; ++k)
        {
            const double *nk = corner_normal(b, normals, nf, crease_cos, s, k);
            double r[3], sum[3];
            ng_sub(corner_point(b, s, m, k), mean, r);
            ng_axpy(axis, 1, nk, sum);
            h += ng_dot(r, sum)/ng_max(1 + ng_dot(axis, nk), 1);
        }
        double *off = offsets + 3*f;
        memcpy(off, axis, 3*sizeof *off);
        ng_scale(off, h/m);
    }
    return NG_OK;
}

/*
 * A circle through c with normal N reaches the normal n at the point
 * c + t - z N, t across N: on the circle of radius R, at angle a from c,
 * t = R sin a, z = R (1 - cos a) = R sin^2 a/(1 + cos a) = (t.n)/(1 + N.n).
 * A corner more than 90 degrees from N counts as at 90.
 */
ng_status ng_body_face_samples(const ng_body_faces *b, const double *normals,
                               double feature_angle, const double *surface_centres,
                               double *samples)
{
    ng_status st = check_body(b);
    if (st != NG_OK || (b->n_points && !normals)
        || (b->n_faces && (!surface_centres || !samples)) || !(feature_angle >= 0))
    {
        return st != NG_OK ? st : NG_ERR_INVALID;
    }
    double crease_cos = cos(0.5*feature_angle*NG_PI/180);
    for (size_t f = 0; f < b->n_faces; ++f)
    {
        double nf[3], axis[3] = {0, 0, 0};
        face_normal(b, f, nf);
        ng_index s = b->face_start[f], m = b->face_start[f + 1] - s;
        for (ng_index k = 0; k < m; ++k)
        {
            ng_axpy(axis, 1, corner_normal(b, normals, nf, crease_cos, s, k), axis);
        }
        if (!(ng_normalise(axis) > 0))
        {
            memcpy(axis, nf, sizeof axis);
        }
        const double *c = surface_centres + 3*f;
        for (ng_index k = 0; k < m; ++k)
        {
            const double *nk = corner_normal(b, normals, nf, crease_cos, s, k);
            double t[3];
            ng_sub(corner_point(b, s, m, k), c, t);
            ng_axpy(t, -ng_dot(t, axis), axis, t);
            double *out = samples + 3*(s + k);
            ng_axpy(c, 1, t, out);
            ng_axpy(out, -ng_dot(t, nk)/ng_max(1 + ng_dot(axis, nk), 1), axis, out);
        }
    }
    return NG_OK;
}

ng_status ng_body_normalise(size_t n_points, double *normals, long *bad)
{
    for (size_t v = 0; v < n_points; ++v)
    {
        if (!(ng_normalise(normals + 3*v) > 0))
        {
            *bad = (long)v;
            return NG_ERR_DEGENERATE;
        }
    }
    *bad = -1;
    return NG_OK;
}

ng_status ng_body_offsets(const ng_body_faces *b, double feature_angle,
                          double *normals, double *offsets)
{
    ng_status st = check_body(b);
    if (st != NG_OK || (b->n_faces && !offsets))
    {
        return st != NG_OK ? st : NG_ERR_INVALID;
    }
    size_t n = b->n_points;
    double *own = normals ? normals : malloc(3*(n ? n : 1)*sizeof *own);
    double *eq = malloc(NG_BODY_OPEN_TERMS*(n ? n : 1)*sizeof *eq);
    double *dirs = malloc(3*(n ? n : 1)*sizeof *dirs);
    unsigned char *open = malloc(n ? n : 1);
    if (!own || !eq || !dirs || !open)
    {
        st = NG_ERR_NOMEM;
    }
    long bad;
    if (st == NG_OK)
    {
        st = ng_body_normal_sums(b, own);
    }
    if (st == NG_OK)
    {
        st = ng_body_normalise(n, own, &bad);
    }
    if (st == NG_OK)
    {
        st = ng_body_open_points(b, open);
    }
    if (st == NG_OK)
    {
        st = ng_body_outline_directions(b, own, open, dirs);
    }
    for (int sweep = 0; st == NG_OK && sweep < NG_BODY_OPEN_SWEEPS; ++sweep)
    {
        memset(eq, 0, NG_BODY_OPEN_TERMS*n*sizeof *eq);
        st = ng_body_open_equations(b, own, open, dirs, eq);
        if (st == NG_OK)
        {
            ng_body_open_tilt(n, eq, open, dirs, own);
        }
    }
    if (st == NG_OK)
    {
        st = ng_body_surface_offsets(b, own, feature_angle, offsets);
    }
    if (own != normals)
    {
        free(own);
    }
    free(eq);
    free(dirs);
    free(open);
    return st;
}

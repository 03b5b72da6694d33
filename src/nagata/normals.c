/*
 * normals.c - the normal at every triangle corner.
 *
 * Around each point the incident triangles are split into smooth groups:
 * triangles joined across an edge that is not a crease (face normals within
 * the feature angle) belong together.  Each group's normal is the weighted
 * mean of its unit face normals (angle, equal or area weights), and every
 * corner of the group carries it; a point on a crease so has one normal per
 * smooth side (Nagata 2005, sec. 4).
 *
 * Open boundaries.  A point on an open boundary sees faces on one side only:
 * its weighted normal is tilted by about half a facet angle towards the
 * missing side.  Next to an interior neighbour with a true normal the edge
 * coefficient then becomes |c| ~ |d| along d (one tangent along the chord,
 * the other tilted) and the patch folds.  On a circle, and on any chord of a
 * sphere or cylinder, the true normals of the two ends satisfy
 *     n_v.d = -n_w.d,      d = x_w - x_v,
 * which is the condition for the Nagata edge curve to be a circular arc.  A
 * boundary group's normal is corrected in its tangent plane, n = n0 + delta,
 * delta the least-squares solution of delta.d_w = -(n0 + n_w).d_w over the
 * group's neighbours w (unit chords d_w) whose own normal can be trusted
 * along the chord: w has fan neighbours on both sides of it along d_w
 * (within 37 degrees).  A neighbour that is itself one-sided along the chord
 * (a boundary corner, or a boundary point seen across the boundary) would
 * pass its own tilt on.  This extrapolates the interior curvature to the
 * boundary and leaves flat boundaries untouched.
 */
#include <stdlib.h>
#include <string.h>

#include "internal.h"

static ng_index uf_find(ng_index *parent, ng_index i)
{
    while (parent[i] != i)
    {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    return i;
}

static void face_normal(const ng_surface *s, size_t t, double n[3], double *area2)
{
    const ng_index *v = s->tris + 3*t;
    double ab[3], ac[3];
    ng_sub(s->points + 3*v[1], s->points + 3*v[0], ab);
    ng_sub(s->points + 3*v[2], s->points + 3*v[0], ac);
    ng_cross(ab, ac, n);
    *area2 = ng_normalise(n);
}

/* The two edges leaving corner k of triangle t. */
static void corner_edges(const ng_surface *s, size_t t, int k, double e1[3],
                         double e2[3])
{
    const ng_index *v = s->tris + 3*t;
    const double *p = s->points + 3*v[k];
    ng_sub(s->points + 3*v[(k + 1)%3], p, e1);
    ng_sub(s->points + 3*v[(k + 2)%3], p, e2);
}

static double corner_angle(const ng_surface *s, size_t t, int k)
{
    double e1[3], e2[3], x[3];
    corner_edges(s, t, k, e1, e2);
    ng_cross(e1, e2, x);
    return atan2(ng_norm(x), ng_dot(e1, e2));
}

/* Max's weight (J. Graphics Tools 4(2), 1999) of corner k of triangle t:
 * (e1 x e2)/(|e1|^2 |e2|^2) = sin(alpha)/(|e1||e2|) times the unit face
 * normal; exact when the neighbours lie on a sphere through the point. */
static double max_weight(const ng_surface *s, size_t t, int k)
{
    double e1[3], e2[3], x[3];
    corner_edges(s, t, k, e1, e2);
    ng_cross(e1, e2, x);
    return ng_norm(x)/(ng_dot(e1, e1)*ng_dot(e2, e2));
}

static ng_status supplied_normals(ng_surface *s, const double *supplied, long *bad)
{
    for (size_t i = 0; i < s->n_points; ++i)
    {
        const double *n = supplied + 3*i;
        if (!isfinite(n[0]) || !isfinite(n[1]) || !isfinite(n[2]))
        {
            *bad = (long)i;
            return NG_ERR_NONFINITE;
        }
        if (!(ng_norm(n) > 0))
        {
            *bad = (long)i;
            return NG_ERR_DEGENERATE;
        }
    }
    for (size_t h = 0; h < 3*s->n_tris; ++h)
    {
        double *n = s->corner_normals + 3*h;
        memcpy(n, supplied + 3*s->tris[h], 3*sizeof *n);
        ng_normalise(n);
    }
    return NG_OK;
}

/* Whether point w's fan is balanced along the unit direction u. */
static int balanced_along(const ng_surface *s, const size_t *start,
                          const size_t *entries, size_t w, const double u[3])
{
    double lo = 0, hi = 0;
    for (size_t i = start[w]; i < start[w + 1]; ++i)
    {
        size_t t = entries[i]/3;
        int k = (int)(entries[i]%3);
        for (int o = 1; o <= 2; ++o)
        {
            ng_widen_cos_range(s->points + 3*s->tris[3*t + (k + o)%3], s->points + 3*w,
                               u, &lo, &hi);
        }
    }
    return ng_balanced(lo, hi);
}

/*
 * The normal equations of a boundary group's correction delta = x0 t1 +
 * x1 t2 in the tangent plane of its base normal n0 (file comment): one row
 * (t1.d, t2.d | -(n0 + n_w).d) per unit chord d from v to a neighbour w of
 * the group (root entry i) whose fan is balanced along d, accumulated as
 * m = (m00, m01, m11) and r = (r0, r1).
 */
static void chord_equations(const ng_surface *s, const size_t *start,
                            const size_t *entries, const ng_index *group,
                            size_t v, size_t i, const double *old,
                            const double t1[3], const double t2[3],
                            double m[3], double r[2])
{
    const double *n0 = old + 3*entries[i];
    double m00 = 0, m01 = 0, m11 = 0, r0 = 0, r1 = 0;
    for (size_t j = start[v]; j < start[v + 1]; ++j)
    {
        if (group[j] != group[i])
        {
            continue;
        }
        size_t t = entries[j]/3;
        int k = (int)(entries[j]%3);
        for (int o = 1; o <= 2; ++o)
        {
            int kw = (k + o)%3;
            size_t w = (size_t)s->tris[3*t + kw];
            const double *nw = old + 9*t + 3*kw;
            double d[3], sum[3];
            ng_sub(s->points + 3*w, s->points + 3*v, d);
            ng_normalise(d);
            if (!balanced_along(s, start, entries, w, d))
            {
                continue;
            }
            sum[0] = n0[0] + nw[0];
            sum[1] = n0[1] + nw[1];
            sum[2] = n0[2] + nw[2];
            double a0 = ng_dot(t1, d), a1 = ng_dot(t2, d);
            double b = -ng_dot(sum, d);
            m00 += a0*a0;
            m01 += a0*a1;
            m11 += a1*a1;
            r0 += a0*b;
            r1 += a1*b;
        }
    }
    m[0] = m00;
    m[1] = m01;
    m[2] = m11;
    r[0] = r0;
    r[1] = r1;
}

/* The corrected normal n = (n0 + x0 t1 + x1 t2)/|...|, (x0, x1) solving
 * the normal equations (m, r) regularised by 1e-9 of their trace; n0 where
 * they are singular or the correction is not a tilt (beyond ~35 degrees). */
static void tilted_normal(const double n0[3], const double t1[3], const double t2[3],
                          const double m[3], const double r[2], double n[3])
{
    double m00 = m[0], m01 = m[1], m11 = m[2], r0 = r[0], r1 = r[1];
    double eps = 1e-9*(m00 + m11) + 1e-300;
    m00 += eps;
    m11 += eps;
    double det = m00*m11 - m01*m01;
    memcpy(n, n0, 3*sizeof *n);
    if (det > 0)
    {
        double x0 = (m11*r0 - m01*r1)/det;
        double x1 = (m00*r1 - m01*r0)/det;
        /* a correction beyond ~35 degrees is not a tilt: keep n0 */
        if (x0*x0 + x1*x1 < 0.5)
        {
            for (int c = 0; c < 3; ++c)
            {
                n[c] += x0*t1[c] + x1*t2[c];
            }
            ng_normalise(n);
        }
    }
}

/*
 * One Jacobi sweep of the boundary correction over the corners listed in
 * fan (start/entries/group per point): reads old, writes new.
 */
static void boundary_sweep(const ng_surface *s, const size_t *start,
                           const size_t *entries, const ng_index *group,
                           const double *old, double *new_normals)
{
    for (size_t v = 0; v < s->n_points; ++v)
    {
        if (!s->point_on_boundary[v])
        {
            continue;
        }
        for (size_t i = start[v]; i < start[v + 1]; ++i)
        {
            /* the group's base normal (old value at this corner) */
            if (group[i] != (ng_index)(i - start[v]))
            {
                continue; /* one pass per group: its root entry */
            }
            const double *n0 = old + 3*entries[i];
            double t1[3], t2[3], m[3], r[2], n[3];
            ng_tangent_basis(n0, t1, t2);
            chord_equations(s, start, entries, group, v, i, old, t1, t2, m, r);
            tilted_normal(n0, t1, t2, m, r, n);
            for (size_t j = start[v]; j < start[v + 1]; ++j)
            {
                if (group[j] == group[i])
                {
                    memcpy(new_normals + 3*entries[j], n, sizeof n);
                }
            }
        }
    }
}

/* The weighted normal equations A (5 x 5, right-hand side in column 5) of
 * the quadratic fit of fit_normal: one row (u^2, u w, w^2, u, w | h) per
 * distinct neighbour q of the group (root) at v, at most 64, weighted by
 * 1/|q - v|^2, in the frame (t1, t2, n).  Returns the number of neighbours. */
static int fit_equations(const ng_surface *s, size_t v, const size_t *entries,
                         size_t first, size_t m, const ng_index *parent,
                         ng_index root, const double n[3], const double t1[3],
                         const double t2[3], double A[5][6])
{
    ng_index seen[64];
    int n_seen = 0;
    for (size_t j = 0; j < m; ++j)
    {
        if (parent[j] != root)
        {
            continue;
        }
        size_t t = entries[first + j]/3;
        int k = (int)(entries[first + j]%3);
        for (int o = 1; o <= 2; ++o)
        {
            ng_index q = s->tris[3*t + (k + o)%3];
            int dup = 0;
            for (int i = 0; i < n_seen; ++i)
            {
                dup |= seen[i] == q;
            }
            if (dup || n_seen == 64)
            {
                continue;
            }
            seen[n_seen++] = q;
            double d[3];
            ng_sub(s->points + 3*q, s->points + 3*v, d);
            double u = ng_dot(d, t1), w = ng_dot(d, t2), h = ng_dot(d, n);
            double wt = 1/ng_dot(d, d);
            double row[6] = {u*u, u*w, w*w, u, w, h};
            for (int r = 0; r < 5; ++r)
            {
                for (int c = 0; c < 6; ++c)
                {
                    A[r][c] += wt*row[r]*row[c];
                }
            }
        }
    }
    return n_seen;
}

/* Gaussian elimination with partial pivoting on the 5x5 normal equations
 * A (overwritten), then back substitution into x.  Returns 0 when a pivot
 * falls below 1e-12 of the diagonal's scale: the neighbours lie on a line
 * or a conic. */
static int solve_fit(double A[5][6], double x[5])
{
    for (int c = 0; c < 5; ++c)
    {
        int piv = c;
        for (int r = c + 1; r < 5; ++r)
        {
            if (fabs(A[r][c]) > fabs(A[piv][c])) piv = r;
        }
        if (!(fabs(A[piv][c]) > 1e-12*(fabs(A[0][0]) + fabs(A[2][2]) + fabs(A[3][3]))))
        {
            return 0;
        }
        for (int k = 0; k < 6; ++k)
        {
            double tmp = A[c][k]; A[c][k] = A[piv][k]; A[piv][k] = tmp;
        }
        for (int r = c + 1; r < 5; ++r)
        {
            double f = A[r][c]/A[c][c];
            for (int k = c; k < 6; ++k) A[r][k] -= f*A[c][k];
        }
    }
    for (int r = 4; r >= 0; --r)
    {
        double sum = A[r][5];
        for (int k = r + 1; k < 5; ++k) sum -= A[r][k]*x[k];
        x[r] = sum/A[r][r];
    }
    return 1;
}

/*
 * Normal from a quadratic fit (the osculating paraboloid): in the frame of
 * the weighted normal n0 at point v, the group's neighbours q are fitted by
 * h = a u^2 + b u w + c w^2 + d u + e w (u, w their tangent coordinates, h
 * their height along n0, weights 1/|q - v|^2) and the normal is that of the
 * fitted surface at v, (-d, -e, 1).  A weighted mean of face normals is
 * only first-order accurate on irregular triangulations (it sees the
 * triangles, not the surface); the fit is exact for quadrics through v and
 * second-order in general.  Needs five neighbours: fewer (open boundaries)
 * keep n0.
 */
static void fit_normal(const ng_surface *s, size_t v, const size_t *entries,
                       size_t first, size_t m, const ng_index *parent,
                       ng_index root, double n[3])
{
    double t1[3], t2[3], A[5][6] = {{0}};
    ng_tangent_basis(n, t1, t2);
    if (fit_equations(s, v, entries, first, m, parent, root, n, t1, t2, A) < 5)
    {
        return;
    }
    double x[5];
    if (!solve_fit(A, x))
    {
        return; /* neighbours on a line or a conic: keep n0 */
    }
    double fitted[3];
    for (int i = 0; i < 3; ++i)
    {
        fitted[i] = n[i] - x[3]*t1[i] - x[4]*t2[i];
    }
    /* a fit tilting the normal by more than 30 degrees is not trusted */
    if (ng_normalise(fitted) > 0 && ng_dot(fitted, n) > 0.866)
    {
        memcpy(n, fitted, 3*sizeof *n);
    }
}

/* ---- osculating jets ---- */


#define NG_JET_MAX_POINTS 96
#define NG_JET_MAX_TERMS 14
#define NG_JET_RINGS 3          /* rings of neighbours gathered */
#define NG_JET_MAX_ELEVATION 0.4226 /* sin 25 deg: the steepest chord used */
#define NG_JET_MIN_SPREAD 0.3   /* least eigenvalue ratio of a ring's directions */

/* Number of monomials u^i w^j with 1 <= i + j <= degree. */
static int jet_terms(int degree)
{
    return (degree + 1)*(degree + 2)/2 - 1;
}

/*
 * Weighted least squares min |W^(1/2) (A x - b)| by Householder QR (Golub
 * and Van Loan 5.3); A is m x n row-major (overwritten), m >= n.  Returns 0
 * when a diagonal of R falls below 1e-8 of the largest: the monomials are
 * then nearly dependent on these points and the degree is too high.
 */
static int least_squares(double *A, double *b, int m, int n, double *x)
{
    double rmax = 0;
    for (int k = 0; k < n; ++k)
    {
        double norm = 0;
        for (int i = k; i < m; ++i)
        {
            norm += A[i*n + k]*A[i*n + k];
        }
        norm = sqrt(norm);
        if (!(norm > 0))
        {
            return 0;
        }
        double alpha = A[k*n + k] > 0 ? -norm : norm;
        A[k*n + k] -= alpha;              /* v = a_k - alpha e_k, in place */
        double vv = 0;
        for (int i = k; i < m; ++i)
        {
            vv += A[i*n + k]*A[i*n + k];
        }
        /* the reflection of the columns right of k, row by row: each
         * column's sums in the same order as column by column, but the
         * columns independent in the inner loop (no chain of additions) */
        double g[NG_JET_MAX_TERMS];
        for (int j = k + 1; j < n; ++j) g[j] = 0;
        for (int i = k; i < m; ++i)
        {
            const double a = A[i*n + k], *row = A + i*n;
            for (int j = k + 1; j < n; ++j) g[j] += a*row[j];
        }
        for (int j = k + 1; j < n; ++j) g[j] *= 2/vv;
        for (int i = k; i < m; ++i)
        {
            const double a = A[i*n + k];
            double *row = A + i*n;
            for (int j = k + 1; j < n; ++j) row[j] -= g[j]*a;
        }
        double f = 0;
        for (int i = k; i < m; ++i) f += A[i*n + k]*b[i];
        f *= 2/vv;
        for (int i = k; i < m; ++i) b[i] -= f*A[i*n + k];
        A[k*n + k] = alpha;               /* R's diagonal */
        rmax = fmax(rmax, fabs(alpha));
    }
    for (int k = 0; k < n; ++k)
    {
        if (!(fabs(A[k*n + k]) > 1e-8*rmax))
        {
            return 0;
        }
    }
    for (int r = n - 1; r >= 0; --r)
    {
        double sum = b[r];
        for (int j = r + 1; j < n; ++j) sum -= A[r*n + j]*x[j];
        x[r] = sum/A[r*n + r];
    }
    return 1;
}

/*
 * The points of the smooth side of a corner group out to `rings` rings:
 * starting from the group's triangles, every point of a triangle in the set
 * adds the triangles of its own group that holds one of them, so a ring
 * never crosses a crease.  mark[t] == stamp flags triangles in the set,
 * point_mark[p] == stamp points already listed;
 * pts[0] is v, ring k (from 1) ends at pts[ring_end[k - 1]].  Returns the
 * number of points (at most NG_JET_MAX_POINTS).
 */
static int jet_neighbourhood(const ng_surface *s, const size_t *start,
                             const size_t *entries, const ng_index *group,
                             size_t v, ng_index root, int rings,
                             size_t *mark, size_t *point_mark, size_t stamp,
                             ng_index *pts, int *ring_end)
{
    int n = 1, done = 0;
    pts[0] = (ng_index)v;
    point_mark[v] = stamp;
    for (size_t i = start[v]; i < start[v + 1]; ++i)
    {
        if (group[i] == root)
        {
            mark[entries[i]/3] = stamp;
        }
    }
    for (int ring = 1; ring <= rings; ++ring)
    {
        int end = n;
        /* the points of the set's triangles, seen from the points so far */
        for (int p = done; p < end; ++p)
        {
            size_t q = (size_t)pts[p];
            for (size_t i = start[q]; i < start[q + 1]; ++i)
            {
                size_t t = entries[i]/3;
                if (mark[t] != stamp)
                {
                    continue;
                }
                for (int k = 0; k < 3; ++k)
                {
                    ng_index r = s->tris[3*t + k];
                    if (point_mark[r] != stamp && n < NG_JET_MAX_POINTS)
                    {
                        point_mark[r] = stamp;
                        pts[n++] = r;
                    }
                }
            }
        }
        done = end;
        ring_end[ring - 1] = n;
        if (ring == rings)
        {
            break;
        }
        /* grow the set by the groups of the new points that touch it */
        for (int p = done; p < n; ++p)
        {
            size_t q = (size_t)pts[p];
            for (size_t i = start[q]; i < start[q + 1]; ++i)
            {
                if (mark[entries[i]/3] != stamp)
                {
                    continue;
                }
                for (size_t j = start[q]; j < start[q + 1]; ++j)
                {
                    if (group[j] == group[i] && mark[entries[j]/3] != stamp)
                    {
                        mark[entries[j]/3] = stamp + 1; /* join after this pass */
                    }
                }
            }
            for (size_t i = start[q]; i < start[q + 1]; ++i)
            {
                if (mark[entries[i]/3] == stamp + 1) mark[entries[i]/3] = stamp;
            }
        }
    }
    return n;
}

/*
 * Normal of the osculating jet (Cazals and Pouget, CAGD 22:121, 2005): in
 * the frame (t1, t2, n) of the current normal n at v, the neighbours' heights
 * h over their tangent coordinates (u, w), all divided by their mean
 * distance rho, are fitted in weighted least squares by the polynomial
 *     h = sum_{1 <= i+j <= D} a_ij u^i w^j      (through v itself),
 * and the fitted surface's normal at v is (-a_10, -a_01, 1).  A degree-D
 * jet gives the normal to O(h^D) on any triangulation, where a weighted mean
 * of face normals is O(h) on irregular ones.
 *   Choices (tests/core/test_normals.c checks them on cylinders and spheres
 * with irregular points): three rings of neighbours, weights 1/|q - v|^4,
 * and beyond the first ring only chords within 25 degrees of the tangent
 * plane (a height function over a wider cone is steep, and on coarse meshes
 * the far rings spoil the fit).  A ring whose kept chords point only some
 * ways (their directions' moment matrix has an eigenvalue ratio below 0.3)
 * ends the neighbourhood: on a coarse cylinder such a ring keeps the flat
 * axial direction and loses the curved one, and the fit is worse than the
 * first ring's alone.  D is 4 when the points are at least 1.5 times the
 * terms, else lower down to 2, which needs five points (the quadratic fit of
 * one ring); a rank-deficient fit drops a degree, and below degree 2 n is
 * kept.  Refitted once in the frame of the first fit.  A fit tilting n by
 * more than 30 degrees is not trusted: n is kept.
 */
/*
 * The neighbours a jet fits, in the frame (t1, t2, n) at pts[0]: their
 * tangent coordinates and height, uwh, and their mean distance *rho; the
 * rings and the chords kept as described above.  Returns their number.
 */
static int jet_points(const ng_surface *s, const ng_index *pts,
                      const int *ring_end, const double n[3], const double t1[3],
                      const double t2[3], double uwh[][3], double *rho)
{
    const double *p0 = s->points + 3*pts[0];
    int m = 0;
    *rho = 0;
    for (int ring = 0, j = 1; ring < NG_JET_RINGS; ++ring)
    {
        int first = m;
        double ring_rho = 0, muu = 0, muw = 0, mww = 0;
        for (; j < ring_end[ring]; ++j)
        {
            double d[3];
            ng_sub(s->points + 3*pts[j], p0, d);
            double len = ng_norm(d), h = ng_dot(d, n);
            if (ring > 0 && fabs(h) > NG_JET_MAX_ELEVATION*len)
            {
                continue;
            }
            double u = ng_dot(d, t1), w = ng_dot(d, t2), uw2 = u*u + w*w;
            uwh[m][0] = u;
            uwh[m][1] = w;
            uwh[m][2] = h;
            muu += u*u/uw2;
            muw += u*w/uw2;
            mww += w*w/uw2;
            ring_rho += len;
            ++m;
        }
        /* the directions kept: eigenvalues of their moment matrix */
        double mean = 0.5*(muu + mww);
        double dev = sqrt(0.25*(muu - mww)*(muu - mww) + muw*muw);
        if (ring > 0 && !(mean - dev >= NG_JET_MIN_SPREAD*(mean + dev)))
        {
            m = first;      /* only some directions left: stop here */
            break;
        }
        *rho += ring_rho;
    }
    if (m > 0)
    {
        *rho /= m;
    }
    return m;
}

static void jet_normal(const ng_surface *s, const ng_index *pts,
                       const int *ring_end, double n[3])
{
    for (int pass = 0; pass < 2; ++pass)
    {
        double t1[3], t2[3], rho;
        double uwh[NG_JET_MAX_POINTS][3];
        ng_tangent_basis(n, t1, t2);
        int m = jet_points(s, pts, ring_end, n, t1, t2, uwh, &rho);
        if (m == 0)
        {
            return;
        }
        int degree = 4;
        while (degree > 2 && 2*m < 3*jet_terms(degree))
        {
            --degree;
        }
        if (m < jet_terms(2))
        {
            return;
        }
        int solved = 0;
        double x[NG_JET_MAX_TERMS];
        for (; degree >= 2 && !solved; --degree)
        {
            int nt = jet_terms(degree);
            double A[NG_JET_MAX_POINTS*NG_JET_MAX_TERMS], b[NG_JET_MAX_POINTS];
            for (int j = 0; j < m; ++j)
            {
                double u = uwh[j][0]/rho, w = uwh[j][1]/rho, h = uwh[j][2]/rho;
                double sw = 1/(u*u + w*w + h*h); /* squared: 1/|q - v|^4 */
                double *row = A + j*nt, pu[5] = {1, u, u*u, u*u*u, u*u*u*u};
                double pw[5] = {1, w, w*w, w*w*w, w*w*w*w};
                int c = 0;
                for (int k = 1; k <= degree; ++k)
                {
                    for (int i = 0; i <= k; ++i)
                    {
                        row[c++] = sw*pu[k - i]*pw[i];
                    }
                }
                b[j] = sw*h;
            }
            solved = least_squares(A, b, m, nt, x);
        }
        if (!solved)
        {
            return;
        }
        double fitted[3];
        for (int i = 0; i < 3; ++i)
        {
            fitted[i] = n[i] - x[0]*t1[i] - x[1]*t2[i];
        }
        if (!(ng_normalise(fitted) > 0) || ng_dot(fitted, n) < 0.866)
        {
            return;
        }
        memcpy(n, fitted, sizeof fitted);
    }
}

/* Replace every group normal by its jet normal (from the weighted ones). */
static ng_status jet_normals(ng_surface *s, const size_t *start,
                             const size_t *entries, const ng_index *group)
{
    size_t *mark = calloc(s->n_tris, sizeof *mark);
    size_t *point_mark = calloc(s->n_points, sizeof *point_mark);
    double *jet = malloc(3*3*s->n_tris*sizeof *jet);
    if (!mark || !point_mark || !jet)
    {
        free(mark);
        free(point_mark);
        free(jet);
        return NG_ERR_NOMEM;
    }
    memcpy(jet, s->corner_normals, 3*3*s->n_tris*sizeof *jet);
    size_t stamp = 1;
    ng_index pts[NG_JET_MAX_POINTS];
    for (size_t v = 0; v < s->n_points; ++v)
    {
        for (size_t i = start[v]; i < start[v + 1]; ++i)
        {
            if (group[i] != (ng_index)(i - start[v]))
            {
                continue; /* one fit per group: its root entry */
            }
            int ring_end[NG_JET_RINGS];
            jet_neighbourhood(s, start, entries, group, v, group[i],
                              NG_JET_RINGS, mark, point_mark, stamp, pts, ring_end);
            stamp += 2;
            double n[3];
            memcpy(n, s->corner_normals + 3*entries[i], sizeof n);
            jet_normal(s, pts, ring_end, n);
            for (size_t j = start[v]; j < start[v + 1]; ++j)
            {
                if (group[j] == group[i])
                {
                    memcpy(jet + 3*entries[j], n, sizeof n);
                }
            }
        }
    }
    memcpy(s->corner_normals, jet, 3*3*s->n_tris*sizeof *jet);
    free(mark);
    free(point_mark);
    free(jet);
    return NG_OK;
}

/* Crease flags on each interior edge whose faces' normals differ by more
 * than the feature angle, each edge once, from its lower triangle. */
static void mark_creases(ng_surface *s, const double *fn)
{
    size_t nh = 3*s->n_tris;
    double cos_feature = cos(s->config.feature_angle*NG_PI/180);
    for (size_t h = 0; h < nh; ++h)
    {
        ng_index u = s->neighbours[h];
        if (u > (ng_index)(h/3) && ng_dot(fn + 4*(h/3), fn + 4*u) < cos_feature)
        {
            s->edge_flags[s->tri_edges[h]] |= NG_EDGE_CREASE;
        }
    }
}

/* The fans of corners per point, in CSR form: the corners 3 t + k of point
 * v are entries[start[v] .. start[v + 1]). */
static ng_status build_fans(const ng_surface *s, size_t *start, size_t *entries)
{
    size_t np = s->n_points, nh = 3*s->n_tris;
    for (size_t h = 0; h < nh; ++h)
    {
        start[s->tris[h] + 1]++;
    }
    for (size_t i = 0; i < np; ++i)
    {
        start[i + 1] += start[i];
    }
    size_t *fill = malloc(np*sizeof *fill);
    if (!fill)
    {
        return NG_ERR_NOMEM;
    }
    memcpy(fill, start, np*sizeof *fill);
    for (size_t h = 0; h < nh; ++h)
    {
        entries[fill[s->tris[h]]++] = h;
    }
    free(fill);
    return NG_OK;
}

/* Point v's corners in groups (union-find, group[] the local root of each
 * entry): joined across the two non-crease sides at v of each triangle. */
static void group_corners(const ng_surface *s, size_t v, const size_t *start,
                          const size_t *entries, ng_index *group)
{
    size_t first = start[v], m = start[v + 1] - first;
    ng_index *parent = group + first;
    for (size_t i = 0; i < m; ++i)
    {
        parent[i] = (ng_index)i;
    }
    /* join across the two non-crease sides at v of each triangle */
    for (size_t i = 0; i < m; ++i)
    {
        size_t t = entries[first + i]/3;
        int k = (int)(entries[first + i]%3);
        int sides[2] = {k, (k + 2)%3};
        for (int q = 0; q < 2; ++q)
        {
            size_t h = 3*t + sides[q];
            ng_index u = s->neighbours[h];
            if (u < 0 || (s->edge_flags[s->tri_edges[h]] & NG_EDGE_CREASE))
            {
                continue;
            }
            for (size_t j = 0; j < m; ++j)
            {
                if (entries[first + j]/3 == (size_t)u)
                {
                    ng_index a = uf_find(parent, (ng_index)i);
                    ng_index b = uf_find(parent, (ng_index)j);
                    parent[a > b ? a : b] = a < b ? a : b;
                }
            }
        }
    }
    for (size_t i = 0; i < m; ++i)
    {
        parent[i] = uf_find(parent, (ng_index)i);
    }
}

/* Each of point v's groups gets the weighted mean of its faces' normals
 * (the weighting of the config; the fit refines it), written to its
 * corners; a degenerate mean leaves each corner its face's normal. */
static void group_normals(ng_surface *s, size_t v, const double *fn,
                          const size_t *start, const size_t *entries,
                          const ng_index *group)
{
    const ng_surface_config *cfg = &s->config;
    size_t first = start[v], m = start[v + 1] - first;
    const ng_index *parent = group + first;
    for (size_t i = 0; i < m; ++i)
    {
        if (parent[i] != (ng_index)i)
        {
            continue;
        }
        double n[3] = {0, 0, 0};
        for (size_t j = 0; j < m; ++j)
        {
            if (parent[j] != (ng_index)i)
            {
                continue;
            }
            size_t t = entries[first + j]/3;
            int k = (int)(entries[first + j]%3);
            double w = 1;
            if (cfg->normals == NG_NORMALS_ANGLE || cfg->normals == NG_NORMALS_FIT)
            {
                w = corner_angle(s, t, k);
            }
            else if (cfg->normals == NG_NORMALS_AREA)
            {
                w = fn[4*t + 3];
            }
            else if (cfg->normals == NG_NORMALS_MAX || cfg->normals == NG_NORMALS_JET)
            {
                w = max_weight(s, t, k);
            }
            ng_axpy(n, w, fn + 4*t, n);
        }
        int degenerate = !(ng_normalise(n) > 0);
        if (!degenerate && cfg->normals == NG_NORMALS_FIT)
        {
            fit_normal(s, v, entries, first, m, parent, (ng_index)i, n);
        }
        for (size_t j = 0; j < m; ++j)
        {
            if (parent[j] == (ng_index)i)
            {
                size_t h = entries[first + j];
                memcpy(s->corner_normals + 3*h, degenerate ? fn + 4*(h/3) : n,
                       3*sizeof *n);
            }
        }
    }
}

/* Open boundaries extrapolated from the interior: three sweeps, each from
 * the corner normals the last one left. */
static ng_status extrapolate_boundary(ng_surface *s, const size_t *start,
                                      const size_t *entries, const ng_index *group)
{
    size_t nh = 3*s->n_tris;
    double *scratch = malloc(nh*3*sizeof *scratch);
    if (!scratch)
    {
        return NG_ERR_NOMEM;
    }
    for (int sweep = 0; sweep < 3; ++sweep)
    {
        memcpy(scratch, s->corner_normals, nh*3*sizeof *scratch);
        boundary_sweep(s, start, entries, group, scratch, s->corner_normals);
    }
    free(scratch);
    return NG_OK;
}

ng_status ng_build_corner_normals(ng_surface *s, const double *supplied, long *bad)
{
    size_t nt = s->n_tris, np = s->n_points, nh = 3*nt;
    const ng_surface_config *cfg = &s->config;
    s->corner_normals = malloc(nh*3*sizeof *s->corner_normals);
    if (!s->corner_normals)
    {
        return NG_ERR_NOMEM;
    }
    if (cfg->normals == NG_NORMALS_SUPPLIED)
    {
        return supplied_normals(s, supplied, bad);
    }

    ng_status st = NG_OK;
    double *fn = malloc(nt*4*sizeof *fn);           /* unit normal, |cross| */
    size_t *start = calloc(np + 1, sizeof *start);
    size_t *entries = malloc(nh*sizeof *entries);   /* 3*t + k per point */
    ng_index *group = malloc(nh*sizeof *group);     /* local root per entry */
    if (!fn || !start || !entries || !group)
    {
        st = NG_ERR_NOMEM;
        goto done;
    }

    for (size_t t = 0; t < nt; ++t)
    {
        face_normal(s, t, fn + 4*t, fn + 4*t + 3);
    }

    mark_creases(s, fn);

    st = build_fans(s, start, entries);
    if (st != NG_OK)
    {
        goto done;
    }

    for (size_t v = 0; v < np; ++v)
    {
        group_corners(s, v, start, entries, group);
        group_normals(s, v, fn, start, entries, group);
    }

    if (cfg->normals == NG_NORMALS_JET)
    {
        st = jet_normals(s, start, entries, group);
        if (st != NG_OK)
        {
            goto done;
        }
    }
    if (cfg->boundary == NG_BOUNDARY_EXTRAPOLATE)
    {
        st = extrapolate_boundary(s, start, entries, group);
    }

done:
    free(fn);
    free(start);
    free(entries);
    free(group);
    return st;
}

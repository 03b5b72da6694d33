/*
 * internal.h - private layout of ng_surface and small vector helpers.
 * Not installed; only the .c files of src/nagata include it.
 */
#ifndef NAGATA_INTERNAL_H
#define NAGATA_INTERNAL_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#elif defined(__SSE__)
#include <xmmintrin.h>
#endif

#include "nagata/patch.h"
#include "nagata/project.h"
#include "nagata/surface.h"

#define NG_PI 3.14159265358979323846

enum ng_edge_flag
{
    NG_EDGE_BOUNDARY = 1,   /* one triangle only: open boundary */
    NG_EDGE_CREASE = 2,     /* face normals differ by more than the feature angle */
    NG_EDGE_GUARDED = 4     /* coefficient limited by the guard */
};

/* A child reference of the hierarchy: >= 0 an inner node, < 0 a leaf of
 * the patch records first .. first + count - 1 (count <= 7), coded as
 * -1 - (first << 3 | count). */
#define NG_LEAF_REF(first, count) (-1 - (((int32_t)(first) << 3) | (int32_t)(count)))
#define NG_LEAF_FIRST(ref) ((-1 - (ref)) >> 3)
#define NG_LEAF_COUNT(ref) ((-1 - (ref)) & 7)

/* An inner node of the hierarchy: the boxes of its (up to) four children,
 * by axis then child, in single precision in the surface's local frame
 * (coordinates minus s->origin, rounded outward), and their references; an
 * unused slot has an empty box (lo = +inf, hi = -inf), which no query
 * reaches, and an empty leaf as its reference.  128 bytes, two cache lines. */
#define NG_WIDTH 4
typedef struct ng_bvh_node
{
    _Alignas(16) float lo[3][NG_WIDTH], hi[3][NG_WIDTH];
    int32_t child[NG_WIDTH];
    int32_t pad[NG_WIDTH];
} ng_bvh_node;

/* A query's stack: at most NG_WIDTH - 1 pending siblings per level of a
 * hierarchy at most 128 deep. */
#define NG_QUERY_STACK 512

/* What the candidate test reads of one patch, in hierarchy (leaf) order,
 * in the surface's local frame (coordinates minus s->origin): the
 * separating axes of the test (the flat triangle's normal, then its three
 * in-plane edge normals), each as integers of NG_AXIS_SCALE per unit, with
 * the control net's interval along each (in those units), computed in
 * double on the integer axis and rounded outward to single precision, laid
 * out for four lanes; then what a patch that passes needs first: its
 * corners' points and its triangle (so that its corners load with no miss
 * in between).  72 bytes: a leaf's tests are read together. */
#define NG_AXIS_SCALE 32767
typedef struct ng_patch_test
{
    float axis_lo[4], axis_hi[4];
    int16_t axis[3][4];               /* component, then axis */
    ng_index corner[3];
    ng_index tri;
} ng_patch_test;

/* What Newton and the bound before it read of a curved patch that passed
 * the test, in the same order, rounded up to single precision: the largest
 * magnitude of the corners' coordinates and the patch size (of the Newton
 * tolerance); the patch's largest distance from its flat triangle and the
 * relative error of the flat closest point.  16 bytes; a flat search reads
 * none (its winner's scales come from the corners, ng_rec_scales). */
typedef struct ng_patch_rec
{
    float coord;
    float size;
    float deviation;
    float flat_error;
} ng_patch_rec;

struct ng_surface
{
    ng_surface_config config;
    ng_surface_info info;

    size_t n_points, n_tris, n_edges;
    double *points;           /* 3 per point */
    ng_index *tris;           /* 3 per triangle */
    double *corner_normals;   /* build only: 9 per triangle, the normal at
                                 each corner (then held as below) */
    uint32_t *corner_normal;  /* 3 per triangle: the corner's normal in
                                 normals[] */
    double *normals;          /* 3 per distinct corner normal of a point (one
                                 at a smooth point, one per side of a crease) */
    size_t n_normals;
    ng_index *tri_edges;      /* 3 per triangle: edge of side k (t_k, t_k+1) */
    ng_index *neighbours;     /* 3 per triangle: across side k, or -1 */
    unsigned char *edge_flags;
    double *edge_c;           /* 3 per edge: Nagata coefficient (0 when flat) */
    unsigned char *point_on_boundary;

    double *coeff;            /* coeff_stride per triangle: c00 c10 c01 c11 c20
                                 c02 (x = sum c_ij eta^i zeta^j), then c30 c21
                                 c12 c03 in the arc model */
    size_t coeff_stride;      /* 18, or 30 in the arc model */
    double *edge_h;           /* arc model, 6 per edge: the Bezier handles at
                                 the edge's lower and higher point index */
    double *net;              /* arc model, 30 per triangle: the cubic net
                                 (ng_arc_net order) */
    double extrusion[3];      /* arc model: the unit direction the surface is
                                 extruded along (patch.c), or 0 */
    double extrusion_tol;     /* the profile distance that is one point */
    size_t n_extruded;        /* its strip triangles (swept-arc nets), or 0 */
    double *flat_normal;      /* build only (freed once the hierarchy holds
                                 what it needs): 3 per triangle, unit, flip
                                 applied (ng_flat_normal computes one) */
    double *boxes;            /* build only: 6 per triangle, control-net box */
    double *size;             /* build only: 1 per triangle, longest edge */

    ng_bvh_node *nodes;       /* inner nodes, the root first */
    size_t n_nodes;
    int32_t root;             /* reference of the root (a leaf when small) */
    double origin[3];         /* of the nodes' local frame */
    double extent;            /* the surface box's largest side */
    double root_lo[3], root_hi[3]; /* the surface's box */
    double coord;             /* largest magnitude of the points' coordinates */
    ng_patch_test *tests;     /* one per patch, in leaf order */
    ng_patch_rec *recs;       /* one per patch, in leaf order */
    ng_index *slot;           /* per triangle: its record */
};

/* ---- scalars: fmin and fmax for numbers known not to be NaN, which the
 * compiler inlines (it calls libm for fmin's NaN rules) ---- */

static inline double ng_min(double a, double b)
{
    return b < a ? b : a;
}

static inline double ng_max(double a, double b)
{
    return b > a ? b : a;
}

/* ---- vectors ---- */

static inline double ng_dot(const double a[3], const double b[3])
{
    return a[0]*b[0] + a[1]*b[1] + a[2]*b[2];
}

static inline void ng_sub(const double a[3], const double b[3], double out[3])
{
    out[0] = a[0] - b[0];
    out[1] = a[1] - b[1];
    out[2] = a[2] - b[2];
}

static inline void ng_cross(const double a[3], const double b[3], double out[3])
{
    double x = a[1]*b[2] - a[2]*b[1];
    double y = a[2]*b[0] - a[0]*b[2];
    double z = a[0]*b[1] - a[1]*b[0];
    out[0] = x;
    out[1] = y;
    out[2] = z;
}

static inline double ng_norm(const double a[3])
{
    return sqrt(ng_dot(a, a));
}

/* out = a + s*b */
static inline void ng_axpy(const double a[3], double s, const double b[3],
                           double out[3])
{
    out[0] = a[0] + s*b[0];
    out[1] = a[1] + s*b[1];
    out[2] = a[2] + s*b[2];
}

static inline void ng_scale(double a[3], double s)
{
    a[0] *= s;
    a[1] *= s;
    a[2] *= s;
}

/* Normalise in place; returns the former length (a untouched when 0). */
static inline double ng_normalise(double a[3])
{
    double len = ng_norm(a);
    if (len > 0)
    {
        ng_scale(a, 1/len);
    }
    return len;
}

/* Tangent-plane basis (t1, t2) of unit n, right-handed with n. */
static inline void ng_tangent_basis(const double n[3], double t1[3], double t2[3])
{
    double a[3] = {1, 0, 0};
    if (fabs(n[0]) > 0.6)
    {
        a[0] = 0;
        a[1] = 1;
    }
    ng_cross(n, a, t1);
    ng_normalise(t1);
    ng_cross(n, t1, t2);
}

/* The range [lo, hi] of the cosines between neighbour directions q - w and a
 * unit direction u, widened by neighbour q; a point is balanced along u when
 * it has neighbours on both sides, each within acos(NG_BALANCED_COS) = 37
 * degrees of +-u (its summed normal is then symmetric along u). */
#define NG_BALANCED_COS 0.8
/* |n.e| of the corner normals of an extruded surface's strips at most
 * (patch.c): a profile tilted by more than 6 degrees out of the plane normal
 * to e is no 2D tool's */
#define NG_EXTRUSION_NORMAL 0.1
/* [rad] an arc edge whose end tangents leave the chord at angles a0, a1
 * with max > 3 min + NG_ARC_SKEW_FLOOR is no smooth curve's (patch.c) */
#define NG_ARC_SKEW_FLOOR 0.01

static inline void ng_widen_cos_range(const double q[3], const double w[3],
                                      const double u[3], double *lo, double *hi)
{
    double d[3];
    ng_sub(q, w, d);
    double len = ng_norm(d), c = len > 0 ? ng_dot(d, u)/len : 0;
    *lo = fmin(*lo, c);
    *hi = fmax(*hi, c);
}

static inline int ng_balanced(double lo, double hi)
{
    return lo < -NG_BALANCED_COS && hi > NG_BALANCED_COS;
}

static inline double ng_box_dist2(const double lo[3], const double hi[3],
                                  const double p[3])
{
    double d2 = 0;
    for (int i = 0; i < 3; ++i)
    {
        double d = p[i] < lo[i] ? lo[i] - p[i] : (p[i] > hi[i] ? p[i] - hi[i] : 0);
        d2 += d*d;
    }
    return d2;
}

/* A query point in the surface's local frame, in single precision (the
 * fourth lane 0), and the widening of the distances computed from it:
 * 1e-6 of the coordinates involved (the hierarchy's are within the
 * surface's extent of the origin), some eight float steps. */
typedef struct ng_local_point
{
    _Alignas(16) float f[4];
    double margin;
} ng_local_point;

static inline ng_local_point ng_local_point_of(const ng_surface *s, const double pl[3])
{
    /* beyond 1e18 (whose squares single precision still holds) a point is
     * clamped and its margin made infinite: every box and test then passes
     * and the exact projections decide */
    const double big = 1e18;
    ng_local_point q;
    for (int i = 0; i < 3; ++i)
    {
        q.f[i] = (float)(pl[i] < -big ? -big : (pl[i] > big ? big : pl[i]));
    }
    q.f[3] = 0;
    double m = ng_max(ng_max(fabs(pl[0]), fabs(pl[1])), fabs(pl[2]));
    q.margin = m > big ? HUGE_VAL : 1e-6*(m + s->extent);
    return q;
}

/* How far from q a box or a test must come to be within distance r of
 * the exact point: r widened by 1e-6 of itself (the tests' axes are unit
 * to single precision) and by the margin.  The same for the nodes and the
 * patches, so a patch the test passes is never behind a pruned node. */
static inline double ng_reach(const ng_local_point *q, double r)
{
    return r*(1 + 1e-6) + q->margin;
}

/* The squared distances from q to the boxes of the children of node, in
 * single precision, four at once where SSE is there.  Each distance is
 * within q->margin of the exact one: a caller prunes beyond the distance
 * it wants plus the margin. */
static inline void ng_node_dist2(const ng_bvh_node *node, const ng_local_point *q,
                                 float d2[NG_WIDTH])
{
#if defined(__SSE__) && NG_WIDTH == 4
    __m128 acc = _mm_setzero_ps(), zero = _mm_setzero_ps();
    for (int i = 0; i < 3; ++i)
    {
        __m128 p = _mm_set1_ps(q->f[i]);
        __m128 below = _mm_sub_ps(_mm_load_ps(node->lo[i]), p);
        __m128 above = _mm_sub_ps(p, _mm_load_ps(node->hi[i]));
        __m128 d = _mm_max_ps(_mm_max_ps(below, above), zero);
        acc = _mm_add_ps(acc, _mm_mul_ps(d, d));
    }
    _mm_storeu_ps(d2, acc);
#else
    for (int c = 0; c < NG_WIDTH; ++c)
    {
        d2[c] = 0;
    }
    for (int i = 0; i < 3; ++i)
    {
        for (int c = 0; c < NG_WIDTH; ++c)
        {
            float below = node->lo[i][c] - q->f[i], above = q->f[i] - node->hi[i][c];
            float d = below > above ? below : above;
            d = d > 0 ? d : 0;
            d2[c] += d*d;
        }
    }
#endif
}

/* ---- between the .c files: not exported from the library (calls among
 * the core's files are direct, not through the PLT) ---- */
#pragma GCC visibility push(hidden)

/* bvh.c: memory for an array the queries read at random, freed with
 * free(): 64-byte aligned and, on Linux, from 2 MiB pages (transparent huge
 * pages, asked for with madvise) when it spans at least two, so that a
 * random query misses the TLB far less often (8% on flat queries at 327680
 * triangles; the last page's unused part, under 2 MiB, is not counted in
 * ng_surface_bytes); NULL when out of memory. */
void *ng_query_alloc(size_t bytes);

/* patch.c: ng_patch_point, for the core's own calls. */
void ng_patch_point_at(const ng_surface *s, ng_index t, double eta, double zeta,
                       double x[3]);

/* normals.c: corner normals (crease-aware, boundary-corrected); needs
 * points, tris, tri_edges, neighbours, edge_flags set. */
ng_status ng_build_corner_normals(ng_surface *s, const double *supplied,
                                  long *bad_item);

/* patch.c: edge coefficients, patch polynomials, boxes. */
void ng_build_patches(ng_surface *s);

/* ng_patch_evaluate with the patch size (of its record) given. */
void ng_patch_evaluate_sized(const ng_surface *s, ng_index t, double eta, double zeta,
                             double size, ng_patch_eval *out);

/* ng_patch_evaluate_sized for the flat model, from the corners x of
 * patch t (no coefficients read). */
void ng_flat_evaluate(const ng_surface *s, ng_index t, const double *x[3], double eta,
                      double zeta, double size, ng_patch_eval *out);

/* ng_patch_evaluate but the normal (left unset): what Newton needs. */
void ng_patch_derivatives(const ng_surface *s, ng_index t, double eta, double zeta,
                          ng_patch_eval *out);

/* The corners of triangle t. */
static inline void ng_corners(const ng_surface *s, ng_index t, const double *x[3])
{
    const ng_index *v = s->tris + 3*(size_t)t;
    x[0] = s->points + 3*(size_t)v[0];
    x[1] = s->points + 3*(size_t)v[1];
    x[2] = s->points + 3*(size_t)v[2];
}

/* x in single precision, rounded up (a bound stays a bound). */
static inline float ng_round_up(double x)
{
    float f = (float)x;
    return f < x ? nextafterf(f, HUGE_VALF) : f;
}

/* The longest edge of the triangle with corners x. */
static inline double ng_longest_edge(const double *x[3])
{
    double ab[3], ac[3], bc[3];
    ng_sub(x[1], x[0], ab);
    ng_sub(x[2], x[0], ac);
    ng_sub(x[2], x[1], bc);
    return sqrt(ng_max(ng_dot(ab, ab), ng_max(ng_dot(ac, ac), ng_dot(bc, bc))));
}

/* The record's scales of the triangle with corners x, as fill_rec stores
 * them: the largest magnitude of their coordinates and the longest edge,
 * each rounded up to single precision (a flat query's winner computes
 * them from its corners rather than load its record). */
static inline void ng_rec_scales(const double *x[3], float *coord, float *size)
{
    double c = 0;
    for (int k = 0; k < 3; ++k)
    {
        for (int i = 0; i < 3; ++i)
        {
            c = ng_max(c, fabs(x[k][i]));
        }
    }
    *coord = ng_round_up(c);
    *size = ng_round_up(ng_longest_edge(x));
}

/* The corners of the patch of test r. */
static inline void ng_test_corners(const ng_surface *s, const ng_patch_test *r,
                                   const double *x[3])
{
    x[0] = s->points + 3*(size_t)r->corner[0];
    x[1] = s->points + 3*(size_t)r->corner[1];
    x[2] = s->points + 3*(size_t)r->corner[2];
}

/* patch.c: the unit normal (flip applied) and the longest edge of
 * triangle t. */
double ng_flat_normal(const ng_surface *s, ng_index t, double n[3]);

/* The box of the surface's points (surface.c). */
void ng_points_box(const ng_surface *s, double lo[3], double hi[3]);

/* The control net of patch t: 6 points (quadratic) or 10 (arc); returns
 * the count. */
int ng_patch_net(const ng_surface *s, ng_index t, double cp[10][3]);

/* bvh.c */
static inline void ng_to_local(const ng_surface *s, const double p[3], double pl[3])
{
    ng_sub(p, s->origin, pl);
}

ng_status ng_bvh_build(ng_surface *s);

/* The paper's candidate test but its box (the leaf's box is tested by the
 * search), shared by both search paths (no separating axis between the
 * control net of patch j, in leaf order, and the ball of radius about
 * q): -1 when the patch cannot come
 * within radius, else the square of a lower bound on the distance from q
 * to the patch plus q->margin (compare it with a distance widened by
 * q->margin). */
double ng_patch_bound2(const ng_surface *s, size_t j, const ng_local_point *q,
                       double radius);

/* The brute-force order: every leaf of the hierarchy, in the nodes' order,
 * with the squared distance from q to its box as ng_node_dist2 gives it (a
 * root leaf, which has no box, at 0): a patch is a candidate when its
 * leaf's box and its own test come within reach, so this visits the
 * hierarchy's candidates without its pruning by inner nodes (whose boxes
 * hold their leaves', to the same rounding). */
void ng_each_leaf(const ng_surface *s, const ng_local_point *q,
                  void (*visit)(void *ctx, int32_t ref, float d2), void *ctx);

/* The candidates of leaf ref that pass the test at radius with a squared
 * bound (as ng_patch_bound2's) at most limit2, nearest bound first, for
 * the point q: their
 * offsets from the leaf's first record in idx, their squared bounds in
 * bound2; returns the count. */
int ng_leaf_candidates(const ng_surface *s, int32_t ref, const ng_local_point *q,
                       double radius, double limit2, int idx[8], double bound2[8]);

/* patch.c: the box of patch t's control net. */
void ng_net_box(const ng_surface *s, ng_index t, double lo[3], double hi[3]);

#pragma GCC visibility pop

#endif

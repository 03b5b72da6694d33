/*
 * internal.h - private layout of ng_surface and small vector helpers.
 * Not installed; only the .c files of src/nagata include it.
 */
#ifndef NAGATA_INTERNAL_H
#define NAGATA_INTERNAL_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>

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

/* An inner node of the hierarchy: the boxes of its two children, in single
 * precision in the surface's local frame (coordinates minus s->origin,
 * rounded outward), and their references; 64 bytes, one cache line. */
typedef struct ng_bvh_node
{
    float lo[2][3], hi[2][3];
    int32_t child[2];
    int32_t pad[2];
} ng_bvh_node;

/* What a query reads of one patch, in hierarchy (leaf) order: its
 * control-net box; the separating axes of the candidate test (the flat
 * triangle's normal, then its three in-plane edge normals) with the
 * control net's interval along each; the flat triangle's corners (the
 * start of Newton), the largest magnitude of their coordinates and the
 * patch size (of the Newton tolerance); the patch's largest distance from
 * its flat triangle and the relative error of the flat closest point (the
 * bound before Newton); and the triangle it belongs to. */
typedef struct ng_patch_rec
{
    double lo[3], hi[3];
    double axis[4][3];
    double axis_lo[4], axis_hi[4];
    double corner[3][3];
    double coord;
    double size;
    double deviation;
    double flat_error;
    ng_index tri;
} ng_patch_rec;

struct ng_surface
{
    ng_surface_config config;
    ng_surface_info info;

    size_t n_points, n_tris, n_edges;
    double *points;           /* 3 per point */
    ng_index *tris;           /* 3 per triangle */
    double *corner_normals;   /* 9 per triangle: the normal at each corner */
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
    double *flat_normal;      /* 3 per triangle, unit, flip applied */
    double *boxes;            /* 6 per triangle: control-net box lo, hi (build
                                 only: freed once the hierarchy holds them) */
    double *size;             /* 1 per triangle: longest edge */

    ng_bvh_node *nodes;       /* inner nodes, the root first */
    size_t n_nodes;
    int32_t root;             /* reference of the root (a leaf when small) */
    double origin[3];         /* of the nodes' local frame */
    double root_lo[3], root_hi[3]; /* the surface's box */
    double coord;             /* largest magnitude of the points' coordinates */
    ng_patch_rec *recs;       /* one per patch, in leaf order */
    ng_index *slot;           /* per triangle: its record */
};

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

/* The squared distance from pl (in the local frame) to the box of child c
 * of node; plain comparisons, no libm calls. */
static inline double ng_node_dist2(const ng_bvh_node *node, int c, const double pl[3])
{
    double d2 = 0;
    for (int i = 0; i < 3; ++i)
    {
        double lo = node->lo[c][i], hi = node->hi[c][i];
        double d = pl[i] < lo ? lo - pl[i] : (pl[i] > hi ? pl[i] - hi : 0);
        d2 += d*d;
    }
    return d2;
}

/* ---- between the .c files ---- */

/* normals.c: corner normals (crease-aware, boundary-corrected); needs
 * points, tris, tri_edges, neighbours, edge_flags set. */
ng_status ng_build_corner_normals(ng_surface *s, const double *supplied,
                                  long *bad_item);

/* patch.c: edge coefficients, patch polynomials, boxes. */
void ng_build_patches(ng_surface *s);

/* The control net of patch t: 6 points (quadratic) or 10 (arc); returns
 * the count. */
int ng_patch_net(const ng_surface *s, ng_index t, double cp[10][3]);

/* bvh.c */
static inline void ng_to_local(const ng_surface *s, const double p[3], double pl[3])
{
    ng_sub(p, s->origin, pl);
}

ng_status ng_bvh_build(ng_surface *s);

/* The paper's candidate test, shared by both search paths: the patch's box
 * within radius of p and no separating axis between its control net and the
 * ball. */
int ng_patch_may_touch(const ng_patch_rec *r, const double p[3], double radius);

/* The same test, and a lower bound on the distance from p to the patch:
 * the squared bound, or -1 when the patch cannot come within radius. */
double ng_patch_bound2(const ng_patch_rec *r, const double p[3], double radius);

/* The candidates of leaf ref that pass the test at radius with a squared
 * bound at most limit2, nearest bound first: their offsets from the leaf's
 * first record in idx, their squared bounds in bound2; returns the count. */
int ng_leaf_candidates(const ng_surface *s, int32_t ref, const double p[3],
                       double radius, double limit2, int idx[8], double bound2[8]);

#endif

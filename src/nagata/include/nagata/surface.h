/*
 * nagata/surface.h - a rigid triangulated surface smoothed by Nagata patches.
 *
 * ng_surface_build copies the caller's points and triangles, validates them,
 * computes vertex normals (split at creases), the edges (Nagata coefficients,
 * guarded, or the arc model's cubic handles), one patch per triangle and the
 * search hierarchy.  The
 * surface is then immutable: every query on a const surface is reentrant.
 *
 * Patch parametrisation (Nagata 2005, CAGD 22:327), triangle (x00,x10,x11) =
 * (points[t0], points[t1], points[t2]), domain 0 <= zeta <= eta <= 1:
 *   x(eta,zeta) = c00 + c10 eta + c01 zeta + c11 eta zeta + c20 eta^2 + c02 zeta^2
 * Edge eta (zeta = 0) is t0->t1, edge eta = 1 is t1->t2, edge zeta = eta is
 * t0->t2.  The patch normal x_eta x x_zeta points to the side from which the
 * triangle (t0,t1,t2) is seen counter-clockwise (right-hand rule), reversed
 * when flip_normals is set.
 */
#ifndef NAGATA_SURFACE_H
#define NAGATA_SURFACE_H

#include <stddef.h>
#include <stdint.h>

#include "nagata/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef int32_t ng_index;

typedef struct ng_surface ng_surface;

typedef enum ng_surface_model
{
    NG_MODEL_NAGATA = 0,    /* quadratic Nagata patches */
    NG_MODEL_FLAT,          /* the same patches with zero edge coefficients */
    NG_MODEL_ARC            /* cubic Bezier triangles whose edges follow
                               circular arcs (patch.c): error O(theta^6) R
                               on an arc of facet angle theta, Nagata's
                               O(theta^4) R; not in the paper */
} ng_surface_model;

typedef enum ng_normal_weighting
{
    NG_NORMALS_ANGLE = 0,   /* face normals weighted by the corner angle */
    NG_NORMALS_EQUAL,       /* mean of the unit face normals (the paper) */
    NG_NORMALS_AREA,        /* face normals weighted by the face area */
    NG_NORMALS_SUPPLIED,    /* the caller's point normals, no crease splitting */
    NG_NORMALS_MAX,         /* Max's weights sin(a)/(|e1||e2|): exact on spheres */
    NG_NORMALS_FIT,         /* quadratic fit of the neighbours, from angle
                               weights (normals.c): order 4 on irregular
                               meshes where weighted means give order 2 */
    NG_NORMALS_JET          /* osculating jet of degree up to 4 over up to
                               three rings of neighbours (normals.c): order
                               4 on irregular meshes, crease-aware (default) */
} ng_normal_weighting;

typedef enum ng_crease_edges
{
    NG_CREASE_STRAIGHT = 0, /* a crease edge is a straight segment (default) */
    NG_CREASE_TANGENT       /* a crease edge follows the crease tangents n_l x n_r */
} ng_crease_edges;

typedef enum ng_boundary_normals
{
    NG_BOUNDARY_EXTRAPOLATE = 0, /* open-boundary vertex normals corrected from the
                                    interior so that every edge is a circular arc
                                    to first order (default) */
    NG_BOUNDARY_ONE_SIDED        /* plain weighting of the faces present (folds
                                    patches next to the boundary; for comparison) */
} ng_boundary_normals;

typedef struct ng_surface_config
{
    ng_surface_model model;          /* default NG_MODEL_NAGATA */
    ng_normal_weighting normals;     /* default NG_NORMALS_JET */
    ng_boundary_normals boundary;    /* default NG_BOUNDARY_EXTRAPOLATE */
    ng_crease_edges crease_edges;    /* default NG_CREASE_STRAIGHT */
    double feature_angle;            /* [deg] in [0,180]: an edge whose face normals
                                        differ by more is a crease; default 60 */
    int flip_normals;                /* default 0 */

    /* Guard of the edge coefficient c of an edge d = x1 - x0 (see patch.c):
     * the component of c along d is limited to max_tangent_ratio*|d| (keeps the
     * edge curve from looping back: it needs |c.d| < |d|^2) and |c| to
     * max_coeff_ratio*|d|.  A circular arc of opening angle theta has c
     * normal to d and |c| = tan(theta/2)|d|: the default 1 keeps arcs up to 90
     * degrees per edge untouched. */
    double max_tangent_ratio;        /* default 0.5 */
    double max_coeff_ratio;          /* default 1.0 */
    /* Last, |c| is limited to max_arc_ratio*tan(theta/2)*|d|, theta the
     * angle between the end normals: nearly parallel normals make a nearly
     * straight edge, however their small tilts disagree.  (The default
     * leaves room for the estimation error of smooth normals, which bends
     * an edge a few times as much as the arc; noisy nearly parallel normals
     * exceed it by orders of magnitude.) */
    double max_arc_ratio;            /* default 4.0 */

    /* A triangle whose |cross product| is below zero_area_tol*(longest edge)^2
     * has zero area (slivers above it are accepted). */
    double zero_area_tol;            /* default 1e-12 */

    /* The arc model sweeps the profile's arc along e when the surface is
     * extruded along e (every triangle has two corners at one point of the
     * profile, or is an end cap normal to e: a 2D tool, patch.c): points
     * closer than extrusion_tol*(box diagonal) across e are one profile
     * point.  0 turns the detection off. */
    double extrusion_tol;            /* default 1e-5 */

    /* Triangles oriented against their neighbours (CAD exports) are flipped
     * to agree with them, the orientation holding the larger area winning in
     * each connected piece, and counted in info.n_flipped_triangles; 0 fails
     * with NG_ERR_ORIENTATION instead.  A piece that cannot be oriented (a
     * Moebius strip) fails either way. */
    int orient_consistently;         /* default 0 */
} ng_surface_config;

/* The most triangles a surface holds: the search hierarchy refers to its
 * leaves in 27 bits.  ng_surface_build checks it first (NG_ERR_TOO_LARGE). */
#define NG_MAX_TRIANGLES (((size_t)1 << 27) - 1)

/* The caller's surface; arrays are copied, the caller keeps ownership. */
typedef struct ng_surface_input
{
    size_t n_points;
    const double *points;            /* 3*n_points coordinates */
    size_t n_triangles;
    const ng_index *triangles;       /* 3*n_triangles point indices */
    const double *point_normals;     /* 3*n_points, required with
                                        NG_NORMALS_SUPPLIED, ignored otherwise */
} ng_surface_input;

/* What the build found.  On failure, status says what is wrong and
 * bad_item which item: the point (NONFINITE, UNUSED_POINT, DEGENERATE), the
 * triangle (INDEX, ZERO_AREA, NONMANIFOLD, ORIENTATION, DUPLICATE) or -1;
 * other_item the triangle it conflicts with (the one it duplicates, the
 * neighbour across the edge) or -1.  Indices count from 0. */
typedef struct ng_surface_info
{
    ng_status status;
    long bad_item;
    long other_item;
    size_t n_flipped_triangles;      /* with orient_consistently */
    size_t n_edges;
    size_t n_boundary_edges;
    size_t n_crease_edges;
    size_t n_guarded_edges;          /* edges whose coefficient the guard limited */
    double mean_edge_length;
    double bbox_diagonal;
    double bbox_lo[3], bbox_hi[3];   /* the points' box */
    double extrusion[3];             /* arc model: the unit direction the surface
                                        is extruded along, or 0 (extrusion_tol) */
    size_t n_extruded_triangles;     /* its triangles with a swept-arc patch */
} ng_surface_info;

/* Whether the triangle (a, b, c) has zero area in the sense of the build:
 * |(b - a) x (c - a)| <= zero_area_tol (longest edge)^2 (NaN counts as zero). */
int ng_triangle_zero_area(const double a[3], const double b[3],
                          const double c[3], double zero_area_tol);

/* Defaults as documented above. */
ng_surface_config ng_surface_config_default(void);

/* Build a surface.  config NULL means defaults; info may be NULL.  On success
 * *out is a new surface (free with ng_surface_destroy) and NG_OK is returned;
 * on failure *out is NULL and the status (also in info) names the problem. */
ng_status ng_surface_build(const ng_surface_input *input,
                           const ng_surface_config *config,
                           ng_surface **out, ng_surface_info *info);

void ng_surface_destroy(ng_surface *surface);

size_t ng_surface_n_points(const ng_surface *surface);
size_t ng_surface_n_triangles(const ng_surface *surface);
const ng_surface_config *ng_surface_get_config(const ng_surface *surface);
const ng_surface_info *ng_surface_get_info(const ng_surface *surface);

/* Bytes held by the surface, hierarchy included. */
size_t ng_surface_bytes(const ng_surface *surface);

/* Coordinates of point p (3 doubles, the surface's own). */
const double *ng_surface_point(const ng_surface *surface, ng_index p);

/* Point index triple of triangle t. */
void ng_surface_triangle(const ng_surface *surface, ng_index t, ng_index idx[3]);

/* Normal used at corner k (0..2) of triangle t (unit; crease-aware). */
void ng_surface_corner_normal(const ng_surface *surface, ng_index t, int k,
                              double normal[3]);

/* Neighbour of triangle t across its edge k (0: t0-t1, 1: t1-t2, 2: t2-t0),
 * or -1 on an open boundary.  *crease (may be NULL) tells whether that edge
 * is a crease. */
ng_index ng_surface_neighbour(const ng_surface *surface, ng_index t, int k,
                              int *crease);

/* Edge coefficient vector of edge k of triangle t (zero in the flat and arc
 * models). */
void ng_surface_edge_coeff(const ng_surface *surface, ng_index t, int k,
                           double c[3]);

/* Length scale of the surface: the mean edge length. */
double ng_surface_length_scale(const ng_surface *surface);

#ifdef __cplusplus
}
#endif

#endif

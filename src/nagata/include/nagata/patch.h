/*
 * nagata/patch.h - Nagata edge curves and patch evaluation.
 */
#ifndef NAGATA_PATCH_H
#define NAGATA_PATCH_H

#include "nagata/surface.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Value and derivatives of one patch at (eta, zeta). */
typedef struct ng_patch_eval
{
    double x[3];         /* point */
    double x_eta[3];     /* dx/deta */
    double x_zeta[3];    /* dx/dzeta */
    double x_eta_eta[3]; /* second derivatives (constant per quadratic patch) */
    double x_eta_zeta[3];
    double x_zeta_zeta[3];
    double normal[3];    /* unit normal (flip_normals applied); the flat
                            triangle's normal where x_eta x x_zeta vanishes */
} ng_patch_eval;

/* Outcome of the edge-coefficient guard. */
typedef enum ng_edge_guard
{
    NG_EDGE_EXACT = 0,      /* the Nagata coefficient, untouched */
    NG_EDGE_PARALLEL,       /* normals (anti)parallel to round-off: c = 0 */
    NG_EDGE_LIMITED         /* c limited by max_tangent_ratio / max_coeff_ratio */
} ng_edge_guard;

/* Nagata edge coefficient for the edge x0->x1 with unit normals n0, n1
 * (Nagata 2005, eq. 11):
 *   c = [(n0.d + a n1.d) n0 - (a n0.d + n1.d) n1] / (1 - a^2),  d = x1 - x0,
 *   a = n0.n1,
 * so that the curve x(t) = x0 + (d - c) t + c t^2 is orthogonal to n0 at x0
 * and to n1 at x1.  c does not depend on the direction of the edge.  The
 * guard of the config (max_tangent_ratio, max_coeff_ratio) is applied; the
 * return value says whether it acted. */
ng_edge_guard ng_edge_coeff(const double x0[3], const double x1[3],
                            const double n0[3], const double n1[3],
                            const ng_surface_config *config, double c[3]);

/* Arc-model edge x0->x1 with unit normals n0, n1: the cubic Bezier edge
 * x0, x0 + h0, x1 + h1, x1.  Each handle lies along the chord's projection
 * onto its end's tangent plane, t0 and t1, with the length of the Bezier
 * arc of the angle theta the two tangents span about the chord (theta =
 * angle(t0, d) + angle(t1, d)):
 *     |h| = |d| / (3 cos^2(theta/4)),
 * which is (4/3) R tan(theta/4) on a circle of radius R, the cubic that
 * meets the arc at its middle (radial error 2.7e-4 R at 90 degrees, O(theta^6)).
 * Where the chord is steeper than 60 degrees to a tangent plane (normals that
 * do not belong to this edge) the edge is the straight one (h0 = d/3 =
 * -h1): the return value says NG_EDGE_LIMITED then. */
ng_edge_guard ng_arc_handles(const double x0[3], const double x1[3],
                             const double n0[3], const double n1[3],
                             double h0[3], double h1[3]);

/* The error the smoothing leaves at the edges it keeps straight (creases,
 * guarded edges): over both sides of each, the sagitta of the circular arc
 * its corner normals span across it, |d| tan(theta/4)/2, less the edge's own
 * midpoint deviation; the largest, >= 0 (patch.c).  Comparing surface
 * models cannot see it: they all keep such an edge straight. */
double ng_surface_straight_edge_error(const ng_surface *surface);

/* Evaluate patch t at (eta, zeta) (any values; the patch domain is
 * 0 <= zeta <= eta <= 1). */
void ng_patch_evaluate(const ng_surface *surface, ng_index t,
                       double eta, double zeta, ng_patch_eval *out);

/* Only the point of patch t at (eta, zeta). */
void ng_patch_point(const ng_surface *surface, ng_index t,
                    double eta, double zeta, double x[3]);

/* Bounding box of patch t: the box of its Bezier control net, which
 * contains the patch (quadratic: the three vertices and the edge control
 * points mid - c/2; arc: the ten cubic control points). */
void ng_patch_box(const ng_surface *surface, ng_index t,
                  double lo[3], double hi[3]);

#ifdef __cplusplus
}
#endif

#endif

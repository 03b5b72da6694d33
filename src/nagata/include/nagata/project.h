/*
 * nagata/project.h - search and closest-point projection onto the surface.
 *
 * Candidates: the patches whose Bezier control net can come within the search
 * radius r of P, found through the bounding-volume hierarchy built with the
 * surface, or (reference path) by the paper's brute force: every patch's
 * axis-aligned box (that of the hierarchy's leaf holding it, a few
 * patches), then a separating-axis test of the control net against the
 * ball of radius r around P.  Both paths give the same candidates.
 *
 * Projection: on each candidate the constrained minimum of |x(eta,zeta) - P|^2
 * over the closed triangle by Newton (2x2 Hessian m_ab - g b_ab of the
 * distance function, Levenberg-regularised where it is not positive, i.e.
 * near focal points), started from the flat projection; a step leaving the
 * triangle is clipped and the search continues along the edge and vertex
 * (bound-constrained active set).  Candidates are visited nearest box first
 * and pruned once a lower bound of their distance (their leaf's box, the slabs of
 * their control net along the flat triangle's normal and edge normals, and
 * the flat triangle's distance less the patch's largest deviation from it)
 * is farther than the best point found, so the minimum over candidates
 * wins, far patches cost nothing and only the winner's normal and gap are
 * evaluated.
 */
#ifndef NAGATA_PROJECT_H
#define NAGATA_PROJECT_H

#include "nagata/surface.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum ng_search_method
{
    NG_SEARCH_BVH = 0,      /* bounding-volume hierarchy (default) */
    NG_SEARCH_BRUTE_FORCE   /* the paper's box + separating-axis test on every patch
                               (the box of its leaf) */
} ng_search_method;

typedef enum ng_foot_location
{
    NG_FOOT_FACE = 0,       /* inside a patch: P - x is along the normal */
    NG_FOOT_EDGE,           /* on a patch edge */
    NG_FOOT_VERTEX          /* on a patch vertex */
} ng_foot_location;

typedef struct ng_project_config
{
    ng_search_method search; /* default NG_SEARCH_BVH */
    int max_iterations;      /* Newton iterations per patch, default 30 */
    /* Newton stops when the step moves the point by less than
     * step_tol * (patch size) and the gradient is below the same scale. */
    double step_tol;         /* default 1e-13 */
} ng_project_config;

typedef struct ng_projection
{
    ng_status status;        /* NG_OK, NG_ERR_MAXITER (best point so far is
                                returned), NG_NOT_FOUND, NG_ERR_INVALID */
    ng_index patch;          /* -1 when not found */
    double eta, zeta;        /* local coordinates on the patch */
    double point[3];         /* closest point x */
    double normal[3];        /* unit surface normal at x (flip_normals applied) */
    double distance;         /* |P - x| */
    /* Signed gap: +distance on the side the normals face, -distance behind.
     * A point beyond an open boundary of the surface (foot on a boundary edge
     * or vertex, P off to the outside) is never penetrating: gap = +distance
     * and beyond_boundary is set.  When not found: distance = gap = radius. */
    double gap;
    int beyond_boundary;
    ng_foot_location foot;
    int iterations;          /* Newton iterations on the winning patch */
    int patches_tested;      /* candidate patches projected on */
    /* 1 when Newton stopped on a collapsed parametrisation: at the point
     * x_eta is zero or the part of x_zeta normal to it is below 1e-14 |x_eta|
     * (the patch folded onto a curve there), so there is no 2D step, the
     * point is not known to be the closest on the patch and the normal is
     * unreliable (the flat triangle's where x_eta x x_zeta vanishes).  The
     * status is then NG_OK (not NG_ERR_MAXITER: iterating cannot help).
     * ng_project_point prefers any patch within the radius that did not
     * collapse, however much farther, and returns a collapsed one (with
     * this flag set) only when no other candidate is within the radius.
     * 0 otherwise, and when not found. */
    int collapsed;
} ng_projection;

ng_project_config ng_project_config_default(void);

/* Closest point of the surface to p within radius (> 0; HUGE_VAL allowed).
 * warm_patch >= 0 is tried first (the last known patch of this point), -1
 * for none.  config NULL means defaults.  Returns out->status; the result is
 * always finite. */
ng_status ng_project_point(const ng_surface *surface, const double p[3],
                           double radius, ng_index warm_patch,
                           const ng_project_config *config,
                           ng_projection *out);

/* Constrained closest point on one patch only (used by ng_project_point;
 * public for tests).  Fills out as ng_project_point would for a surface of
 * this single patch. */
ng_status ng_project_on_patch(const ng_surface *surface, ng_index t,
                              const double p[3],
                              const ng_project_config *config,
                              ng_projection *out);

/* One candidate of a search run by another hierarchy (nagataBench drives
 * it from Embree's): the distance from p to patch t when the patch can come
 * nearer than best (> 0), as ng_project_point's own search projects a
 * candidate (the candidate test and lower bounds, then Newton from the flat
 * closest point), else HUGE_VAL; the point's (eta, zeta) in st when not
 * NULL.  config NULL means defaults. */
double ng_project_candidate(const ng_surface *surface, ng_index t, const double p[3],
                            double best, const ng_project_config *config,
                            double st[2]);

/* The answer for p at the point st = (eta, zeta) of patch t, as
 * ng_project_point fills it for its winner (point, normal, distance, gap,
 * foot, beyond_boundary; status NG_OK, no iterations or patches counted):
 * for the winner of a search run with ng_project_candidate.  NG_ERR_INVALID
 * for a patch out of range. */
ng_status ng_projection_at(const ng_surface *surface, ng_index t, const double p[3],
                           const double st[2], const ng_project_config *config,
                           ng_projection *out);

/* All patches whose control net can come within radius of p, in increasing
 * patch order: writes up to capacity indices to patches and returns the total
 * count (which may exceed capacity).  method selects the hierarchy or the
 * brute-force reference. */
size_t ng_query_patches(const ng_surface *surface, const double p[3],
                        double radius, ng_search_method method,
                        ng_index *patches, size_t capacity);

#ifdef __cplusplus
}
#endif

#endif

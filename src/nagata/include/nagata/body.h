/*
 * nagata/body.h - the deformable body's side of the gap: where its polygonal
 * boundary really is.
 *
 * A finite-volume boundary face is flat, so on a curved body its centre lies
 * inside the body's true surface by the chord's sagitta, which on a coarse
 * mesh is of the order of the contact's overlap itself (the paper's 5.2
 * contactor).  These routines smooth the body's boundary the way the tool
 * is smoothed, to the same order: point normals from the faces, corrected
 * at open edges, and the offset from each face's corner mean to the point
 * of the smoothed surface above it.
 *
 * The faces are polygons with any number of corners (2D: the quads across
 * the empty direction; 3D: quads, triangles, polyhedral faces), ordered so
 * that the right-hand rule gives the outward normal (OpenFOAM's boundary
 * faces are).  The work is split in stages so that a caller running in
 * parallel can sum the per-point values over processors between them:
 *
 *   ng_body_normal_sums      per point, Max-weighted face normals     (sum)
 *   ng_body_normalise        the sums to unit normals
 *   ng_body_open_points      which points lie on an open edge         (serial)
 *   ng_body_outline_directions  the outline's outward directions      (sum)
 *   ng_body_open_equations   open-boundary tilt equations, per point  (sum)
 *   ng_body_open_tilt        solve them: corrected open-point normals
 *   ng_body_surface_offsets  per face, the offset to its smoothed centre
 *   ng_body_face_samples     per corner, the smoothed surface near it
 *
 * ng_body_offsets runs them all for one processor's faces (serial).
 */
#ifndef NAGATA_BODY_H
#define NAGATA_BODY_H

#include <stddef.h>

#include "nagata/status.h"
#include "nagata/surface.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The body's boundary faces; arrays are the caller's (read only). */
typedef struct ng_body_faces
{
    size_t n_points;
    const double *points;        /* 3 per point */
    size_t n_faces;
    const ng_index *face_start;  /* n_faces + 1 offsets into face_points */
    const ng_index *face_points; /* the corners of face f are
                                    face_points[face_start[f] .. face_start[f+1]) */
} ng_body_faces;

/* Numbers per point of the open-boundary equations: m00 m01 m11 r0 r1 of
 * the normal equations and the number of anchors inside the patch. */
#define NG_BODY_OPEN_TERMS 6

/* Number of sweeps of the open-boundary correction (Jacobi: each reads the
 * normals of the sweep before; its error falls linearly, to 8e-5 of the
 * sagitta after ten on a sphere patch's outline at 15-degree faces). */
#define NG_BODY_OPEN_SWEEPS 10

/* Sum, into sums (3 per point, zeroed first), each face's normal with
 * Max's weight at the point, sin(angle)/(|e1| |e2|) (exact on spheres and
 * arcs however the faces vary in size).  NG_ERR_NONFINITE for a
 * non-finite point, NG_ERR_INDEX for a corner out of range, NG_ERR_INVALID
 * for a face of fewer than 3 corners. */
ng_status ng_body_normal_sums(const ng_body_faces *body, double *sums);

/* Normalise the summed normals in place (3 per point): NG_ERR_DEGENERATE,
 * *bad the point, where a sum is zero (faces folded flat onto each other
 * cancel; summed over processors first). */
ng_status ng_body_normalise(size_t n_points, double *normals, long *bad);

/* open[p] = 1 where point p lies on an edge of exactly one face (the body
 * boundary's open edge, where the normal sums are one-sided), else 0.  For
 * one processor's faces; in parallel an edge is open only if no processor
 * has a second face on it, which the caller decides. */
ng_status ng_body_open_points(const ng_body_faces *body, unsigned char *open);

/* The outline's outward direction at each open point (3 per point, not
 * unit; summed over processors it is the serial one: the sides a processor
 * boundary opens cancel, body.c).  normals: unit, 3 per point; open from
 * ng_body_open_points, or its parallel equivalent. */
ng_status ng_body_outline_directions(const ng_body_faces *body, const double *normals,
                                     const unsigned char *open, double *dirs);

/*
 * The open-boundary correction.  An open point's summed normal sees the
 * faces on one side only: first-order wrong (half a face's turn on a curved
 * body).  On a smooth surface each edge v->w is a circular arc to first
 * order, so (n_v + n_w).d = 0 with d the unit edge direction.  The open
 * point's normal n0 is tilted, n = n0 + x0 t1 + x1 t2 (t1, t2 a tangent
 * basis of n0), to satisfy this in least squares over the other corners w
 * of its faces (a quad's diagonal too: on a regular patch it pins the tilt
 * along the outline, which the outline's own chain of edges leaves free),
 * each once per face and only where w's own normal is balanced along d: w
 * inside the patch, or on the outline with d within 37 degrees of it (dirs,
 * from ng_body_outline_directions, summed; an open point whose outline
 * directions cancel, |dirs| < 1e-6, counts as balanced).  Adds m00 m01 m11
 * r0 r1 of the normal equations and the number of anchors inside the patch
 * into equations (NG_BODY_OPEN_TERMS per point; zero them before the first
 * face).  normals: unit, 3 per point.  Every input is the same on every
 * processor, so the equations summed over processors are the serial ones.
 */
ng_status ng_body_open_equations(const ng_body_faces *body,
                                 const double *normals,
                                 const unsigned char *open, const double *dirs,
                                 double *equations);

/* Solve the summed equations and tilt the open points' normals (a tilt
 * beyond about 35 degrees is no tilt: the normal is kept).  A point with no
 * anchor inside the patch (a strip one face wide) on a straight stretch of
 * the outline (dirs) is tilted along the outline's outward direction only:
 * its summed normal is balanced along the outline, and the chain of
 * outline edges alone would let it drift with the sweeps. */
void ng_body_open_tilt(size_t n_points, const double *equations,
                       const unsigned char *open, const double *dirs, double *normals);

/*
 * Offset of each face's true (smoothed) centre from the mean c of its
 * corners, into offsets (3 per face): h N, along the normalised sum N of
 * the corner normals, with h the mean over the corners k of
 *   (x_k - c).(N + n_k) / (1 + N.n_k),
 * where the circle through corner k with its normal meets that line
 * (body.c derives it).  Exact on spheres, cylinders and circular arcs for
 * any polygon whose corner normals are exact there.  At each corner the
 * normal is the point's (unit, from the stages above), or the face's own
 * where the two differ by more than half the feature angle [deg] (a crease
 * of the body keeps its faces flat up to it).  NG_ERR_INVALID for a
 * negative feature angle, and as ng_body_normal_sums for the faces.
 */
ng_status ng_body_surface_offsets(const ng_body_faces *body,
                                  const double *normals, double feature_angle,
                                  double *offsets);

/*
 * Points of the smoothed surface near each face's corners, at which a gap
 * varies over the face: for corner k, with N the normalised sum of the
 * corner normals (as ng_body_surface_offsets takes them, a crease's corner
 * its face's normal) and t_k the part of x_k - c_f across N, c_f the face's
 * smoothed centre (surface_centres, 3 per face),
 *   s_k = c_f + t_k - (t_k.n_k)/(1 + N.n_k) N,
 * where the circle through c_f with normal N reaches normal n_k (body.c).
 * Exact on spheres and cylinders with exact normals; the heights come from
 * normals, not from the corners' positions, so corners that are averages of
 * face centres (off a curved surface by about h^2 curvature/8) leave them
 * unchanged to that order.  samples: 3 per corner, in face_start's layout.
 * Errors as ng_body_surface_offsets.
 */
ng_status ng_body_face_samples(const ng_body_faces *body, const double *normals,
                               double feature_angle, const double *surface_centres,
                               double *samples);

/* All stages for one processor's faces: normals (3 per point, may be NULL)
 * and offsets (3 per face).  NG_ERR_DEGENERATE where a point's normal sum
 * is zero. */
ng_status ng_body_offsets(const ng_body_faces *body, double feature_angle,
                          double *normals, double *offsets);

#ifdef __cplusplus
}
#endif

#endif

/*
 * nagata/contact.h - the contact law at one evaluation point: penalty normal
 * pressure and Coulomb friction with a return mapping.
 *
 * Units are the caller's: tractions in [stress] (or stress/density, as
 * OpenFOAM's solidDisplacementFoam works), lengths in [length], penalties in
 * [stress/length].  The normal m is the rigid surface's unit normal at the
 * foot point, pointing to the side where the gap is positive (the body's
 * side); tractions are those the tool exerts on the body.
 */
#ifndef NAGATA_CONTACT_H
#define NAGATA_CONTACT_H

#include "nagata/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Relative band about the Coulomb limit mu p in which a point keeps the state
 * of its last evaluation: one that slipped keeps slipping, its traction on
 * the cone, down to (1 - NG_SLIP_BAND) mu p; one that stuck (or a first
 * evaluation) keeps sticking, its traction the trial, up to
 * (1 + NG_SLIP_BAND) mu p.  Without the band a point whose trial hovers at
 * the limit (a carried traction matches mu p only to the outer iterations'
 * tolerance; a tiny step after sliding) flips between stick and slip from
 * one outer iteration to the next and the iterations never settle.  The
 * traction is off the cone by at most this fraction of mu p. */
#define NG_SLIP_BAND 1e-3

typedef struct ng_contact_law
{
    double penalty;             /* normal penalty k_n > 0: p = k_n max(0, -gap) */
    double tangential_penalty;  /* k_t > 0: stick stiffness against slip */
    double friction;            /* Coulomb mu >= 0; 0 = frictionless, no tangential work */
} ng_contact_law;

/* What the point carries from the last converged step. */
typedef struct ng_contact_history
{
    double traction_t[3];       /* tangential traction then */
    double position[3];         /* the body point then, in the rigid surface's frame */
    int slipping;               /* whether it slipped at its last evaluation
                                   (NG_SLIP_BAND); 0 for a first one */
} ng_contact_history;

typedef struct ng_contact_result
{
    int active;                 /* gap < 0: in contact */
    int slipping;               /* on the Coulomb cone (NG_SLIP_BAND; active, friction > 0) */
    double pressure;            /* p >= 0 */
    double traction_t[3];       /* tangential traction, in the tangent plane of m */
    double traction[3];         /* p m + traction_t */
    /* The return map's stiffness across the slip direction, as a fraction
     * of k_t: mu p/|t_trial| when slipping (the traction turns with the
     * trial, whose length is |t_trial|), 1 when sticking, 0 when not
     * active or frictionless.  A slip far beyond the cone hardly turns the
     * traction; a slip that has just reached it turns it as a stick would. */
    double across_stiffness;
    /* The tangential slip since the last converged step and the history
     * traction carried onto the current tangent plane (friction > 0 and a
     * history given; zero otherwise): t_trial = history_t - k_t slip. */
    double slip[3];
    double history_t[3];
    /* Where a sticking point is held (friction > 0, not slipping): its
     * tangential displacement plus this offset, -slip + history_t/k_t.  A
     * tangential spring k_t anchored there gives t_trial at the current
     * position, and the trial's response to any other one: the implicit
     * (Robin) form of the stick.  Zero otherwise. */
    double stick_offset[3];
} ng_contact_result;

/*
 * Contact traction at a point with signed gap `gap`, surface normal m, the
 * body point's current position in the surface frame, and its history.
 *
 * Normal: p = k_n max(0, -gap).
 * Tangential (friction > 0 and active): the history traction is carried onto
 * the current tangent plane (its tangential part rescaled to its former
 * magnitude), the trial traction is that minus k_t times the tangential slip
 * since the last converged step (measured in the surface frame, so a moving
 * tool drags), and the return mapping projects it onto the cone:
 *   |t_trial| <= mu p: stick, t = t_trial;  else slip, t = mu p t_trial/|t_trial|,
 * with the edge moved by NG_SLIP_BAND to keep the point's last state.
 * With friction 0, or when not active, traction_t = 0 and no tangential work
 * is done.  history may be NULL (no slip history: a first contact).
 * Returns NG_ERR_INVALID (and a zero result) for a bad law or non-finite
 * input.
 */
ng_status ng_contact_evaluate(const ng_contact_law *law, double gap,
                              const double m[3], const double position[3],
                              const ng_contact_history *history,
                              ng_contact_result *out);

/*
 * One update of the explicit scheme (the paper's relaxed traction) at an
 * active point: the traction t_old of the last outer iteration moves towards
 * the contact law's, each part relaxed by the point's local (Jacobi)
 * response.  A traction change dt moves the point by about dt/K (K the
 * body's local stiffness), so the update that would satisfy p = k_n (-gap)
 * locally is p_old + K/(K + k_n) (k_n (-gap) - p_old); omega times that,
 * kept non-negative (no adhesion).  The tangential part moves towards the
 * law's tangential traction t_law by omega, and by omega K/(K + k_t) while
 * sticking, capped by mu p.  Returns NG_ERR_INVALID (t_new zero) for a bad
 * law or non-finite input.
 */
ng_status ng_contact_relax_explicit(const ng_contact_law *law, double gap,
                                    const double m[3], double K, double omega,
                                    const double t_old[3], const double t_law[3],
                                    int sticking, double t_new[3]);

/*
 * The mean gap over a polygonal face of n >= 3 corners, from the gap at its
 * centre (its area centroid) and at a sample of the body's surface near
 * each corner (ng_body_face_samples): (2/3) g_centre + (1/3) sum w_k g_k,
 * w_k = (A_(k-1) + A_k)/2A with A_k the area of the fan triangle (centre,
 * corner k, corner k + 1), the mean of the midpoint rule and of the gap
 * linear on the fan triangles, exact for quadratic gaps on parallelograms
 * (contact.c); a gap linear over the face gives its centre's.  As the
 * penalty's argument it is the face's weak
 * non-penetration (a constant pressure per face, as mortar methods take
 * it): a face crossed by the contact's edge is pressed by the overlap of
 * its covered part less the gap of the rest, which moves smoothly with the
 * mesh, where the centre's gap alone switches the face on where the edge
 * passes its centre.  The samples must lie on the body's surface: corners
 * averaged from face centres lie off a curved one by about h^2 curvature/8,
 * which the penalty turns into a force error of that over the overlap.
 * NG_ERR_INVALID (*mean_gap 0) for n < 3, non-finite input or a face of
 * zero area.
 */
ng_status ng_contact_face_gap(int n, const double (*corners)[3],
                              const double centre[3], double gap_centre,
                              const double *gap_samples, double *mean_gap);

#ifdef __cplusplus
}
#endif

#endif

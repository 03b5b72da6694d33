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

/* Relative distance below the Coulomb limit mu p within which a trial
 * traction counts as on the cone, slipping: a carried traction matches its
 * limit only to the outer iterations' tolerance */
#define NG_CONE_TOLERANCE 1e-4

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
} ng_contact_history;

typedef struct ng_contact_result
{
    int active;                 /* gap < 0: in contact */
    int slipping;               /* on the Coulomb cone, to NG_CONE_TOLERANCE (active, friction > 0) */
    double pressure;            /* p >= 0 */
    double traction_t[3];       /* tangential traction, in the tangent plane of m */
    double traction[3];         /* p m + traction_t */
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
 *   |t_trial| <= mu p: stick, t = t_trial;  else slip, t = mu p t_trial/|t_trial|.
 * With friction 0, or when not active, traction_t = 0 and no tangential work
 * is done.  history may be NULL (no slip history: a first contact).
 * Returns NG_ERR_INVALID (and a zero result) for a bad law or non-finite
 * input.
 */
ng_status ng_contact_evaluate(const ng_contact_law *law, double gap,
                              const double m[3], const double position[3],
                              const ng_contact_history *history,
                              ng_contact_result *out);

#ifdef __cplusplus
}
#endif

#endif

/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Class
    Foam::nagataFaceLaw

Description
    The contact law on a patch's faces for one outer iteration: the adapter
    from the patch's fields to the core's ng_contact_evaluate (contact.c,
    the one contact law: penalty pressure, Coulomb return map against the
    transported friction history, stick target) and back, in the tool's
    frame for the friction history.

    Faces that stick (with friction) are held at the core's stick target,
    D_t - slip + t_history/kt, where the trial traction stays the traction:
    an implicit scheme sets a Robin condition there like the normal one (an
    explicit stick spring kt would need a relaxation factor below the body's
    stiffness over kt).  Faces that slip carry mu p along the slip direction
    e, and the traction turns with the slip across it by the return map's
    stiffness kAcross = kt mu p/|t_trial|, which an implicit scheme holds
    like a stick (explicit, a spring that stiff would amplify each outer
    iteration's error by about kAcross/K).

    The friction history: the slip is measured from where the body point was
    at the end of the last step, in contact then or not (a first contact
    sticks where it touched in this step, not wherever the iteration has got
    to: anchored to the current iterate, the tangential condition would be a
    relaxation of factor 1/(1 + k/K), which crawls at high penalties); the
    traction history is that step's, zero if it was not in contact.

SourceFiles
    nagataFaceLaw.C

\*---------------------------------------------------------------------------*/

#ifndef nagataFaceLaw_H
#define nagataFaceLaw_H

#include "fvPatch.H"
#include "vectorField.H"
#include "boolList.H"
#include "septernion.H"
#include "nagataContactState.H"
#include "nagata/nagata.h"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Per-face stiffnesses of the body and the contact (per density, as
//- solidDisplacementFoam's D equation)
struct nagataStiffness
{
    scalarField rho;            //- density
    scalarField twoMuLambda;    //- 2 mu + lambda
    scalarField h;              //- cell size normal to the face
    scalarField k;              //- normal penalty
    scalarField kt;             //- stick stiffness
};


/*---------------------------------------------------------------------------*\
                         Class nagataFaceLaw Declaration
\*---------------------------------------------------------------------------*/

class nagataFaceLaw
{
public:

    // Public Data (per face, per density; zero on inactive faces)

        //- Normal and tangential traction
        vectorField tN, tT;

        //- In contact and not slipping (frictionless: every active face)
        boolList sticking;

        //- With friction, sticking: held in the tangent plane at stickTarget
        boolList held;
        vectorField stickTarget;

        //- With friction, slipping: the slip direction and the stiffness
        //- across it
        vectorField slipDir;
        scalarField kAcross;


    // Constructors

        //- Evaluate the law on the active faces of state (its slipping
        //- flags are updated): gaps, unit normals (global frame), body
        //- points (tool frame), D on the faces; the tool moved by motion.
        //- FatalError naming the face when the core finds no traction
        //- (a non-finite gap or penalty: the solution has diverged)
        nagataFaceLaw
        (
            const fvPatch& patch,
            nagataContactState& state,
            const scalarField& gap,
            const vectorField& m,
            const vectorField& pos,
            const vectorField& D0,
            const nagataStiffness& s,
            const scalar frictionCoeff,
            const septernion& motion
        );


private:

    // Private Member Functions

        //- Face i's friction history, in the tool's frame
        static ng_contact_history history
        (
            const nagataContactState& state,
            const label i,
            const septernion& motion,
            const scalar rho
        );

        //- Face i's result, back in the global frame
        void store
        (
            const label i,
            const ng_contact_result& res,
            const vector& m,
            const vector& D0,
            const scalar kt,
            const bool frictional,
            const septernion& motion
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //

/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Class
    Foam::nagataContactState

Description
    The contact state of a patch's faces: patch fields, mapped with the
    patch (decomposePar, reconstructPar, topology changes) and written with
    D, so that a restart continues where the run stopped.

    Written as contactTraction, contactTangentialTraction, contactActive
    (0 or 1), contactPosition (once known), contactSurfaceFingerprint (the
    tool's, once known) and, with friction, contactSlipping.  The friction history (the last converged step) is
    committed at the start of each time step and not written: the written
    current fields are the next step's history.

SourceFiles
    nagataContactState.C

\*---------------------------------------------------------------------------*/

#ifndef nagataContactState_H
#define nagataContactState_H

#include "vectorField.H"
#include "nagataActiveSet.H"
#include "word.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class dictionary;

/*---------------------------------------------------------------------------*\
                     Class nagataContactState Declaration
\*---------------------------------------------------------------------------*/

class nagataContactState
{
public:

    // Public Data

        //- Contact traction on the body [Pa]
        vectorField traction;

        //- Its tangential part [Pa], current iteration
        vectorField tractionT;

        //- The body point in the tool's frame, current iteration
        vectorField position;

        //- The faces in contact
        nagataActiveSet active;

        //- Friction: 1 where the face slipped at its last evaluation
        //- (it keeps slipping within NG_SLIP_BAND of the cone)
        labelField slipping;

        //- Friction history: the last converged step
        vectorField tractionTOld;
        vectorField positionOld;
        labelField activeOld;

        //- The gap of the last outer iteration (not written)
        scalarField gap;

        //- position holds the body points (read, or set by the condition)
        bool positionKnown;

        //- The fingerprint of the surface the state was computed against
        //- (nagataRigidSurface::fingerprint), empty before a run's first
        //- iteration; written, so that a restart can tell a changed tool
        word surfaceFingerprint;


    // Constructors

        //- No contact, n faces
        explicit nagataContactState(const label n);

        //- Mapped
        nagataContactState(const nagataContactState&, const fvPatchFieldMapper&);


    // Member Functions

        //- Read what a run wrote (the fields it finds in dict)
        void read(const dictionary& dict, const label n);

        //- A new time step: the current state becomes the history
        void commit();

        void autoMap(const fvPatchFieldMapper&);

        void rmap(const nagataContactState&, const labelList&);

        //- Write the fields (contactSlipping only with friction)
        void write(Ostream& os, const bool frictional) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //

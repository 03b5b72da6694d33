/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Class
    Foam::nagataExplicitScheme

Description
    contactScheme explicit: the paper's relaxed traction, a pure Neumann
    condition.  Each active face moves its traction towards the law's by
    the core's ng_contact_relax_explicit,
        p += rf K/(K + k) (k (-gap) - p),   K = (2mu+lambda) deltaCoeffs,
    rf times the update that would settle the face if only the face moved
    (a traction change dt moves the face by about dt/K); friction likewise,
    by K/(K + kt) while sticking, capped by mu p.  The gap reacts to a
    traction change by the body's global compliance, larger than the local
    one: stable for rf below about twice their ratio (small on a thin body),
    the same rf for every penalty.  rf starts at relaxationFactor each step
    and is halved whenever the normal force oscillates with a growing
    amplitude.  Active faces follow the linear law also where the gap has
    just opened (the hysteresis holds them): the pressure then eases off
    smoothly instead of dropping, kept non-negative (no adhesion); released
    faces, and faces beyond the search radius, ease off by relaxationFactor
    per outer iteration.

SourceFiles
    nagataExplicitScheme.C

\*---------------------------------------------------------------------------*/

#ifndef nagataExplicitScheme_H
#define nagataExplicitScheme_H

#include "nagataContactScheme.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class nagataExplicitScheme Declaration
\*---------------------------------------------------------------------------*/

class nagataExplicitScheme
:
    public nagataContactScheme
{
public:

    //- Runtime type information
    TypeName("explicit");


    // Constructors

        explicit nagataExplicitScheme(const dictionary&)
        {}

        virtual autoPtr<nagataContactScheme> clone() const
        {
            return autoPtr<nagataContactScheme>(new nagataExplicitScheme(*this));
        }


    // Member Functions

        //- Small: the stable factor is the body's local over its global
        //- compliance; halved from here when it oscillates
        virtual scalar defaultRelaxationFactor() const
        {
            return 0.01;
        }

        virtual bool relaxes(const nagataContactSettings&) const
        {
            return true;
        }

        virtual tmp<vectorField> apply
        (
            const iteration& it,
            nagataFaceLaw& law,
            nagataRelaxation& relaxation,
            directionMixedFvPatchVectorField& patchField
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //

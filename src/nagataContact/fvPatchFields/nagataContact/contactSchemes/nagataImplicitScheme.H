/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Class
    Foam::nagataImplicitScheme

Description
    contactScheme implicit (the default): an active face is a Robin
    condition of the penalty k in the tool's normal direction m, through
    directionMixed,
        valueFraction = f m m,  f = k/(k + K),  K = (2mu+lambda) deltaCoeffs
        refValue      = D_b - gap m        (the displacement closing the gap)
        refGrad       = (t_tangential - S)/(2mu+lambda)
    with S the explicit part of the traction, exactly as tractionDisplacement
    sets it; inactive faces are traction free.  With friction, a sticking
    face is a Robin condition of kt in its tangent plane, held at the law's
    stick target, a slipping face one of kAcross across its slip direction;
    the sliding faces' explicit friction is relaxed by the relaxation factor,
    halved (not below half of relaxationFactor) while the sliding friction
    oscillates with a growing amplitude: a fixed factor can let sliding and
    sticking faces cycle without converging, and without a floor every
    contact change, read as an oscillation, would halve it again.

SourceFiles
    nagataImplicitScheme.C

\*---------------------------------------------------------------------------*/

#ifndef nagataImplicitScheme_H
#define nagataImplicitScheme_H

#include "nagataContactScheme.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class nagataImplicitScheme Declaration
\*---------------------------------------------------------------------------*/

class nagataImplicitScheme
:
    public nagataContactScheme
{
    // Private Member Functions

        //- Relax the sliding faces' friction traction towards the last
        //- iteration's, and watch its oscillation
        void relaxSlidingFriction
        (
            const iteration& it,
            nagataFaceLaw& law,
            nagataRelaxation& relaxation
        ) const;

        //- Whether an active face held by the hysteresis (gap >= 0) is
        //- closing, by its step since the last iteration
        static bool closing(const iteration& it, const label i, const scalar K);


public:

    //- Runtime type information
    TypeName("implicit");

    //- The sliding friction's relaxation factor is halved down to this
    //- fraction of relaxationFactor
    static const scalar slidingRelaxationFloor;


    // Constructors

        explicit nagataImplicitScheme(const dictionary&)
        {}

        virtual autoPtr<nagataContactScheme> clone() const
        {
            return autoPtr<nagataContactScheme>(new nagataImplicitScheme(*this));
        }


    // Member Functions

        virtual scalar defaultRelaxationFactor() const
        {
            return 0.5;
        }

        virtual bool relaxes(const nagataContactSettings& settings) const
        {
            return settings.frictional();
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

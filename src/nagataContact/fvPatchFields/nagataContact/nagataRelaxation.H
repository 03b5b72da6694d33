/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Class
    Foam::nagataRelaxation

Description
    The relaxation factor of a contact scheme's explicit traction: it
    starts at relaxationFactor each time step and is halved, not below a
    floor, whenever the relaxed force oscillates with a growing amplitude.

    A factor above the stability limit of the relaxed iteration shows as a
    change dF of the relaxed force F (summed over the processors) that
    changes sign and grows from one outer iteration to the next.  Changes
    below relaxationNoise of the force are round-off and the solver's own
    noise near convergence.  The floor exists because a face entering or
    leaving contact also makes such a change.

SourceFiles
    nagataRelaxation.C

\*---------------------------------------------------------------------------*/

#ifndef nagataRelaxation_H
#define nagataRelaxation_H

#include "scalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class nagataRelaxation Declaration
\*---------------------------------------------------------------------------*/

class nagataRelaxation
{
    // Private Data

        //- The relaxed force's last change
        scalar forceChange_;

        //- The factor
        scalar omega_;


public:

    //- Force changes below this fraction of the force are noise
    static const scalar relaxationNoise;


    // Constructors

        explicit nagataRelaxation(const scalar factor)
        :
            forceChange_(0),
            omega_(factor)
        {}


    // Member Functions

        //- The factor now
        scalar factor() const
        {
            return omega_;
        }

        //- A new time step: start again at factor
        void reset(const scalar factor)
        {
            omega_ = factor;
            forceChange_ = 0;
        }

        //- The patch changed (mapping): forget the last change
        void forget()
        {
            forceChange_ = 0;
        }

        //- One outer iteration's change dF of the relaxed force F (this
        //- processor's parts; reduced here): halve the factor, not below
        //- floor, when the force oscillates with a growing amplitude
        void watch(scalar dF, scalar F, const scalar floor);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //

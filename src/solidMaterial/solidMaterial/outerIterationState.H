/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Class
    Foam::outerIterationState

Description
    What a boundary condition carries from one outer iteration of the solid
    solver to the next beyond its face values and coefficients: lists that
    an accelerated outer loop (finiteStrainDisplacementFoam's anderson)
    combines with D, so that the next iteration starts from one consistent
    state.  nagataContact's is its relaxed sliding-friction traction.

\*---------------------------------------------------------------------------*/

#ifndef outerIterationState_H
#define outerIterationState_H

#include "vectorField.H"
#include "UPtrList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class outerIterationState
{
public:

    virtual ~outerIterationState() = default;

    //- The lists carried to the next outer iteration, one value per face
    virtual UPtrList<vectorField> iterationState() = 0;

    //- Whether the condition's last update switched a discrete state (the
    //- contact's active set, a face's stick or slip): the iteration's map
    //- changed, and an accelerator's history of the old one is dropped
    virtual bool switched() const = 0;
};

} // End namespace Foam

#endif

// ************************************************************************* //

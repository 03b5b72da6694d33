/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Namespace
    Foam::nagataSolverFields

Description
    What the condition reads of the solver, in one place: the material
    (mechanicalProperties, rho, E, nu, as solidDisplacementFoam registers
    them), the stiffnesses it derives from it, and the explicit part of the
    boundary traction, n.sigmaD - (2mu+lambda) snGrad(D) (thermal stress
    included), exactly as tractionDisplacement takes it.

SourceFiles
    nagataSolverFields.C

\*---------------------------------------------------------------------------*/

#ifndef nagataSolverFields_H
#define nagataSolverFields_H

#include "fvPatchFields.H"
#include "nagataFaceLaw.H"
#include "nagataContactSettings.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace nagataSolverFields
{

    //- FatalError unless the solver provides what the condition reads
    //- (solidDisplacementFoam does; field is the condition's field)
    void check(const fvPatchVectorField& field);

    //- The material and penalty stiffnesses on the patch's faces
    nagataStiffness stiffness
    (
        const fvPatch& patch,
        const nagataContactSettings& settings
    );

    //- The explicit part of the traction, per density, for field's snGrad
    tmp<vectorField> explicitTraction
    (
        const fvPatchVectorField& field,
        const scalarField& twoMuLambda
    );

} // End namespace nagataSolverFields
} // End namespace Foam

#endif

// ************************************************************************* //

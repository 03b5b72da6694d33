/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Namespace
    Foam::nagataSolverFields

Description
    What the condition reads of the solver, in one place: the material
    (mechanicalProperties, rho, E, nu, as solidDisplacementFoam registers
    them), the stiffnesses it derives from it, and the explicit part of the
    boundary traction, n.S - (2mu+lambda) snGrad(D), exactly as the
    solver's tractionDisplacement takes it.

    The solver's formulation is found from the stress it registers:
    - sigmaD (solidDisplacementFoam, finiteStrainDisplacementFoam's
      linearElastic): small strain, S = sigmaD (thermal stress included);
    - PD (finiteStrainDisplacementFoam's neoHookean): total Lagrangian finite
      strain, S = PD, the first Piola-Kirchhoff stress, so n.S is the
      traction per undeformed area.  The contact pressure p = k (-gap) acts
      on the deformed area da; by Nanson's formula n da = J F^-T N dA the
      traction per undeformed area is p (da/dA) m, da/dA = J |F^-T N|, F
      from the solver's registered gradD at the faces (F = I + gradD^T: its
      tangential part the cell's, its normal part the face's snGrad).  The
      penalties k and kt are scaled by da/dA: every traction of the contact
      law is then per undeformed area, as the D equation's.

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

    //- How the solver's equation of D is written
    enum class formulation { smallStrain, finiteStrain };

    //- The solver's formulation; FatalError unless it provides what the
    //- condition reads (field is the condition's field)
    formulation check(const fvPatchVectorField& field);

    //- The material and penalty stiffnesses on the patch's faces (finite
    //- strain: the penalties per undeformed area)
    nagataStiffness stiffness
    (
        const fvPatch& patch,
        const nagataContactSettings& settings,
        const formulation form
    );

    //- The explicit part of the traction, per density, for field's snGrad
    tmp<vectorField> explicitTraction
    (
        const fvPatchVectorField& field,
        const scalarField& twoMuLambda,
        const formulation form
    );

    //- da/dA of the patch's faces, deformed over undeformed area, from
    //- the registered gradD (finite strain)
    tmp<scalarField> areaRatio(const fvPatch& patch);

} // End namespace nagataSolverFields
} // End namespace Foam

#endif

// ************************************************************************* //

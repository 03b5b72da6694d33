/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Namespace
    Foam::nagataSolverFields

Description
    What the condition reads of the solver: the material and the explicit
    part of the boundary traction from solidMaterial (the library the
    solver's tractionDisplacement uses too), the contact stiffnesses it
    derives from them.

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
#include "solidMaterial.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace nagataSolverFields
{

    //- The solver's registered material (solidMaterial); FatalError
    //- unless the solver provides what the condition reads (field is the
    //- condition's field)
    const solidMaterial& check(const fvPatchVectorField& field);

    //- The material and penalty stiffnesses on the patch's faces (finite
    //- strain: the penalties per undeformed area, by the Nanson factor)
    nagataStiffness stiffness
    (
        const fvPatch& patch,
        const nagataContactSettings& settings,
        const solidMaterial& material
    );

} // End namespace nagataSolverFields
} // End namespace Foam

#endif

// ************************************************************************* //

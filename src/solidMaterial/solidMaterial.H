/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Namespace
    Foam::solidMaterial

Description
    The solid's material as the solvers hold it, in one place for the
    solver, its tractionDisplacement and the nagataContact condition:
    - Lame's coefficients from E and nu (per density, as
      solidDisplacementFoam divides E by rho), lambda switched by
      planeStress;
    - the formulation, from the stress the solver registers: sigmaD (small
      strain: solidDisplacementFoam, finiteStrainDisplacementFoam's
      linearElastic) or PD with gradD (total Lagrangian finite strain);
    - a patch's rho and implicit stiffness 2 mu + lambda, from the
      registered rho, E, nu and mechanicalProperties' planeStress;
    - the explicit part of a boundary traction, n.S - (2 mu + lambda)
      snGrad(D), with S the stress in divergence form (sigmaD, less the
      thermal stress when thermalStress is on; or PD).

SourceFiles
    solidMaterial.C

\*---------------------------------------------------------------------------*/

#ifndef solidMaterial_H
#define solidMaterial_H

#include "fvPatchFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace solidMaterial
{
    //- How the solver's equation of D is written: neither registered stress,
    //- or both, is none
    enum class formulation { none, smallStrain, finiteStrain };

    //- The formulation, from the stress registered in db
    formulation find(const objectRegistry& db);

    //- Shear modulus E/(2 (1 + nu)) (volScalarField or scalarField)
    template<class FieldType>
    tmp<FieldType> shearModulus(const FieldType& E, const FieldType& nu)
    {
        return E/(2.0*(1.0 + nu));
    }

    //- Lame's lambda, nu E/((1 + nu)(1 - 2 nu)), or in plane stress
    //- nu E/((1 + nu)(1 - nu))
    template<class FieldType>
    tmp<FieldType> lameLambda
    (
        const FieldType& E,
        const FieldType& nu,
        const bool planeStress
    )
    {
        return
            planeStress
          ? tmp<FieldType>(nu*E/((1.0 + nu)*(1.0 - nu)))
          : tmp<FieldType>(nu*E/((1.0 + nu)*(1.0 - 2.0*nu)));
    }

    //- A patch's density and 2 mu + lambda per density, from the
    //- registered rho, E (times rho), nu and mechanicalProperties
    void patchStiffness
    (
        const fvPatch& patch,
        scalarField& rho,
        scalarField& twoMuLambda
    );

    //- The traction n.S of the stress in divergence form on the patch,
    //- per density
    tmp<vectorField> stressTraction
    (
        const fvPatch& patch,
        const formulation form
    );

    //- The explicit part of field's boundary traction, per density:
    //- n.S - twoMuLambda snGrad(field), the plain snGrad of the face values
    tmp<vectorField> explicitTraction
    (
        const fvPatchVectorField& field,
        const scalarField& twoMuLambda,
        const formulation form
    );

} // End namespace solidMaterial
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //

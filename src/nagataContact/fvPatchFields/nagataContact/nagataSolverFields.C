/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "nagataSolverFields.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

const Foam::solidMaterial& Foam::nagataSolverFields::check
(
    const fvPatchVectorField& field
)
{
    const objectRegistry& db = field.db();
    const word& patchName = field.patch().name();
    if (field.internalField().name() == "Dcorr")
    {
        FatalErrorInFunction
            << "nagataContact on patch " << patchName << " of field "
            << "Dcorr: solidEquilibriumDisplacementFoam solves for a"
            << " displacement correction, which nagataContact does not"
            << " support: use solidDisplacementFoam or"
            << " finiteStrainDisplacementFoam"
            << exit(FatalError);
    }
    const solidMaterial* material =
        solidMaterial::lookup(field.patch().boundaryMesh().mesh());
    if (!material)
    {
        FatalErrorInFunction
            << "nagataContact on patch " << patchName << " of field "
            << field.internalField().name() << " needs mechanicalProperties,"
            << " rho, E, nu and either sigmaD (small strain) or PD and gradD"
            << " (finite strain), which this solver does not provide: use"
            << " solidDisplacementFoam or finiteStrainDisplacementFoam"
            << exit(FatalError);
    }
    return *material;
}


// The material's rho and K = 2 mu + lambda, the solver's own
// (solidMaterial); h is the size of the patch cells normal to the face,
// twice the distance from the cell centre to the face
Foam::nagataStiffness Foam::nagataSolverFields::stiffness
(
    const fvPatch& patch,
    const nagataContactSettings& settings,
    const solidMaterial& material
)
{
    const scalarField& rho = material.rho().boundaryField()[patch.index()];
    const scalarField& twoMuLambda = material.K().boundaryField()[patch.index()];
    const scalarField h(2/patch.deltaCoeffs());
    const scalarField k
    (
        settings.penaltyFactor > 0
      ? scalarField(settings.penaltyFactor/rho)
      : scalarField(settings.penaltyScale*twoMuLambda/h)
    );
    const scalarField kt
    (
        min(k, settings.tangentialPenaltyScale*twoMuLambda/h)
    );
    if (material.form() == solidMaterial::formulation::finiteStrain)
    {
        const scalarField a(material.nansonFactor(patch));
        return nagataStiffness{rho, twoMuLambda, h, a*k, a*kt};
    }
    return nagataStiffness{rho, twoMuLambda, h, k, kt};
}


// ************************************************************************* //

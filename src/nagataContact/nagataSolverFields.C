/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "nagataSolverFields.H"
#include "volFields.H"
#include "IOdictionary.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::nagataSolverFields::formulation Foam::nagataSolverFields::check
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
    const formulation form = solidMaterial::find(db);
    if
    (
        !db.foundObject<IOdictionary>("mechanicalProperties")
     || !db.foundObject<volScalarField>("rho")
     || form == formulation::none
    )
    {
        FatalErrorInFunction
            << "nagataContact on patch " << patchName << " of field "
            << field.internalField().name() << " needs mechanicalProperties,"
            << " rho, E, nu and either sigmaD (small strain) or PD and gradD"
            << " (finite strain), which this solver does not provide: use"
            << " solidDisplacementFoam or finiteStrainDisplacementFoam"
            << exit(FatalError);
    }
    return form;
}


// The material's rho and 2 mu + lambda (solidMaterial); h is the size of
// the patch cells normal to the face, twice the distance from the cell
// centre to the face
Foam::nagataStiffness Foam::nagataSolverFields::stiffness
(
    const fvPatch& patch,
    const nagataContactSettings& settings,
    const formulation form
)
{
    scalarField rho, twoMuLambda;
    solidMaterial::patchStiffness(patch, rho, twoMuLambda);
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
    if (form == formulation::finiteStrain)
    {
        const scalarField a(areaRatio(patch));
        return nagataStiffness{rho, twoMuLambda, h, a*k, a*kt};
    }
    return nagataStiffness{rho, twoMuLambda, h, k, kt};
}


Foam::tmp<Foam::scalarField> Foam::nagataSolverFields::areaRatio
(
    const fvPatch& patch
)
{
    const fvPatchField<tensor>& gradD =
        patch.lookupPatchField<volTensorField, tensor>("gradD");
    const vectorField N(patch.nf());
    tmp<scalarField> tratio(new scalarField(N.size()));
    forAll(N, i)
    {
        const tensor F(I + gradD[i].T());
        tratio.ref()[i] = det(F)*mag(inv(F).T() & N[i]);
    }
    return tratio;
}


// ************************************************************************* //

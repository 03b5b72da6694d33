/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "nagataSolverFields.H"
#include "volFields.H"
#include "IOdictionary.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::nagataSolverFields::check(const fvPatchVectorField& field)
{
    const objectRegistry& db = field.db();
    const word& patchName = field.patch().name();
    if
    (
        !db.foundObject<IOdictionary>("mechanicalProperties")
     || !db.foundObject<volSymmTensorField>("sigmaD")
     || !db.foundObject<volScalarField>("rho")
    )
    {
        FatalErrorInFunction
            << "nagataContact on patch " << patchName << " of field "
            << field.internalField().name() << " needs mechanicalProperties,"
            << " rho, E, nu and sigmaD, which this solver does not provide:"
            << " use solidDisplacementFoam"
            << exit(FatalError);
    }
    if (field.internalField().name() == "Dcorr")
    {
        FatalErrorInFunction
            << "nagataContact on patch " << patchName << " of field "
            << "Dcorr: solidEquilibriumDisplacementFoam solves for a"
            << " displacement correction, which nagataContact does not"
            << " support: use solidDisplacementFoam"
            << exit(FatalError);
    }
}


// E is stored times rho by solidDisplacementFoam (its D equation is per
// density); h is the size of the patch cells normal to the face, twice the
// distance from the cell centre to the face
Foam::nagataStiffness Foam::nagataSolverFields::stiffness
(
    const fvPatch& patch,
    const nagataContactSettings& settings
)
{
    const dictionary& mechanicalProperties =
        patch.boundaryMesh().mesh().lookupObject<IOdictionary>
        (
            "mechanicalProperties"
        );
    const fvPatchField<scalar>& rho =
        patch.lookupPatchField<volScalarField, scalar>("rho");
    const fvPatchField<scalar>& rhoE =
        patch.lookupPatchField<volScalarField, scalar>("E");
    const fvPatchField<scalar>& nu =
        patch.lookupPatchField<volScalarField, scalar>("nu");
    const scalarField E(rhoE/rho);
    const scalarField mu(E/(2.0*(1.0 + nu)));
    scalarField lambda(nu*E/((1.0 + nu)*(1.0 - 2.0*nu)));
    if (mechanicalProperties.get<bool>("planeStress"))
    {
        lambda = nu*E/((1.0 + nu)*(1.0 - nu));
    }
    const scalarField twoMuLambda(2*mu + lambda);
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
    return nagataStiffness{rho, twoMuLambda, h, k, kt};
}


Foam::tmp<Foam::vectorField> Foam::nagataSolverFields::explicitTraction
(
    const fvPatchVectorField& field,
    const scalarField& twoMuLambda
)
{
    const fvPatch& patch = field.patch();
    const vectorField n(patch.nf());
    const fvPatchField<symmTensor>& sigmaD =
        patch.lookupPatchField<volSymmTensorField, symmTensor>("sigmaD");
    // the plain snGrad of the face values, not directionMixed's
    tmp<vectorField> tS
    (
        (n & sigmaD) - twoMuLambda*field.fvPatchField<vector>::snGrad()
    );
    const objectRegistry& db = field.db();
    if (db.foundObject<IOdictionary>("thermalProperties"))
    {
        const dictionary& thermalProperties =
            db.lookupObject<IOdictionary>("thermalProperties");
        if (thermalProperties.getOrDefault<bool>("thermalStress", false))
        {
            const fvPatchField<scalar>& threeKalpha =
                patch.lookupPatchField<volScalarField, scalar>("threeKalpha");
            const fvPatchField<scalar>& T =
                patch.lookupPatchField<volScalarField, scalar>("T");
            tS.ref() -= n*threeKalpha*T;
        }
    }
    return tS;
}


// ************************************************************************* //

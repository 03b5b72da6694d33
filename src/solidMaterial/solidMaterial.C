/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "solidMaterial.H"
#include "volFields.H"
#include "IOdictionary.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::solidMaterial::formulation Foam::solidMaterial::find
(
    const objectRegistry& db
)
{
    const bool smallStrain = db.foundObject<volSymmTensorField>("sigmaD");
    const bool finiteStrain =
        db.foundObject<volTensorField>("PD")
     && db.foundObject<volTensorField>("gradD");
    if (smallStrain == finiteStrain)
    {
        return formulation::none;
    }
    return smallStrain ? formulation::smallStrain : formulation::finiteStrain;
}


// E is stored times rho by solidDisplacementFoam (its D equation is per
// density)
void Foam::solidMaterial::patchStiffness
(
    const fvPatch& patch,
    scalarField& rho,
    scalarField& twoMuLambda
)
{
    const dictionary& mechanicalProperties =
        patch.boundaryMesh().mesh().lookupObject<IOdictionary>
        (
            "mechanicalProperties"
        );
    rho = patch.lookupPatchField<volScalarField, scalar>("rho");
    const scalarField E
    (
        patch.lookupPatchField<volScalarField, scalar>("E")/rho
    );
    const scalarField& nu =
        patch.lookupPatchField<volScalarField, scalar>("nu");
    twoMuLambda =
        2*shearModulus(E, nu)
      + lameLambda(E, nu, mechanicalProperties.get<bool>("planeStress"));
}


Foam::tmp<Foam::vectorField> Foam::solidMaterial::stressTraction
(
    const fvPatch& patch,
    const formulation form
)
{
    const vectorField n(patch.nf());
    if (form == formulation::finiteStrain)
    {
        return n & patch.lookupPatchField<volTensorField, tensor>("PD");
    }
    tmp<vectorField> tS
    (
        n & patch.lookupPatchField<volSymmTensorField, symmTensor>("sigmaD")
    );
    const objectRegistry& db = patch.boundaryMesh().mesh();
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


Foam::tmp<Foam::vectorField> Foam::solidMaterial::explicitTraction
(
    const fvPatchVectorField& field,
    const scalarField& twoMuLambda,
    const formulation form
)
{
    return
        stressTraction(field.patch(), form)
      - twoMuLambda*field.fvPatchField<vector>::snGrad();
}


// ************************************************************************* //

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
    const bool smallStrain = db.foundObject<volSymmTensorField>("sigmaD");
    const bool finiteStrain =
        db.foundObject<volTensorField>("PD")
     && db.foundObject<volTensorField>("gradD");
    if
    (
        !db.foundObject<IOdictionary>("mechanicalProperties")
     || !db.foundObject<volScalarField>("rho")
     || smallStrain == finiteStrain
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
    return smallStrain ? formulation::smallStrain : formulation::finiteStrain;
}


// E is stored times rho by solidDisplacementFoam (its D equation is per
// density); h is the size of the patch cells normal to the face, twice the
// distance from the cell centre to the face
Foam::nagataStiffness Foam::nagataSolverFields::stiffness
(
    const fvPatch& patch,
    const nagataContactSettings& settings,
    const formulation form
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
    if (form == formulation::finiteStrain)
    {
        const scalarField a(areaRatio(patch));
        return nagataStiffness{rho, twoMuLambda, h, a*k, a*kt};
    }
    return nagataStiffness{rho, twoMuLambda, h, k, kt};
}


Foam::tmp<Foam::vectorField> Foam::nagataSolverFields::explicitTraction
(
    const fvPatchVectorField& field,
    const scalarField& twoMuLambda,
    const formulation form
)
{
    const fvPatch& patch = field.patch();
    const vectorField n(patch.nf());
    // the plain snGrad of the face values, not directionMixed's
    const vectorField KsnGrad
    (
        twoMuLambda*field.fvPatchField<vector>::snGrad()
    );
    if (form == formulation::finiteStrain)
    {
        const fvPatchField<tensor>& PD =
            patch.lookupPatchField<volTensorField, tensor>("PD");
        return tmp<vectorField>(new vectorField((n & PD) - KsnGrad));
    }
    const fvPatchField<symmTensor>& sigmaD =
        patch.lookupPatchField<volSymmTensorField, symmTensor>("sigmaD");
    tmp<vectorField> tS(new vectorField((n & sigmaD) - KsnGrad));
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

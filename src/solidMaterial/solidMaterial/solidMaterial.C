/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "solidMaterial.H"
#include "volFields.H"
#include "nagataKeywords.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(solidMaterial, 0);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

// As solidDisplacementFoam v1912 reads them: registered under their own
// names, at time 0
Foam::autoPtr<Foam::volScalarField> Foam::solidMaterial::readProperty
(
    const fvMesh& mesh,
    const dictionary* mechanicalProperties,
    const word& name,
    const dimensionSet& dims
)
{
    if (!mechanicalProperties)
    {
        return nullptr;
    }
    const dictionary& dict = mechanicalProperties->subDict(name);
    const wordList types({"uniform", "field"});
    const label type = nagataKeywords::readChoice(dict, "type", types, -1);
    if (type < 0)
    {
        FatalIOErrorInFunction(dict)
            << "keyword " << name << ".type missing; allowed values:"
            << " uniform | field" << nl << exit(FatalIOError);
    }

    IOobject io
    (
        name,
        mesh.time().timeName(0),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    );
    if (types[type] == "uniform")
    {
        return autoPtr<volScalarField>::New
        (
            io,
            mesh,
            dimensionedScalar(name, dims, dict.get<scalar>("value"))
        );
    }
    io.readOpt() = IOobject::MUST_READ;
    return autoPtr<volScalarField>::New(io, mesh);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solidMaterial::solidMaterial
(
    const fvMesh& mesh,
    const volVectorField* D
)
:
    regIOobject
    (
        IOobject
        (
            typeName,
            mesh.time().constant(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        )
    ),
    dictPtr_
    (
        D
      ? new IOdictionary
        (
            IOobject
            (
                "mechanicalProperties",
                mesh.time().constant(),
                mesh,
                IOobject::MUST_READ_IF_MODIFIED,
                IOobject::NO_WRITE
            )
        )
      : nullptr
    ),
    rhoPtr_(readProperty(mesh, dictPtr_.get(), "rho", dimDensity)),
    rhoEPtr_(readProperty(mesh, dictPtr_.get(), "E", dimPressure)),
    nuPtr_(readProperty(mesh, dictPtr_.get(), "nu", dimless)),
    dict_
    (
        D ? *dictPtr_ : mesh.lookupObject<IOdictionary>("mechanicalProperties")
    ),
    rho_(D ? *rhoPtr_ : mesh.lookupObject<volScalarField>("rho")),
    rhoE_(D ? *rhoEPtr_ : mesh.lookupObject<volScalarField>("E")),
    nu_(D ? *nuPtr_ : mesh.lookupObject<volScalarField>("nu")),
    planeStress_(dict_.get<bool>("planeStress")),
    E_(rhoE_/rho_),
    mu_("mu", shearModulus(E_, nu_)),
    lambda_("lambda", lameLambda(E_, nu_, planeStress_)),
    K_("K", 2*mu_ + lambda_),
    formulation_(formulation::none)
{
    if (!D)
    {
        formulation_ = find(mesh);
        return;
    }
    Info<< (planeStress_ ? "Plane Stress\n" : "Plane Strain\n") << endl;
    law_ = solidMaterialLaw::New(dict_, *D, mu_, lambda_);
    formulation_ = law_->formulation();
    if (planeStress_ && !law_->planeStressAllowed())
    {
        FatalIOErrorInFunction(dict_)
            << "planeStress yes: model " << law_->type()
            << " is plane strain (2D) or 3D only; set planeStress no"
            << " or model linearElastic"
            << nl << exit(FatalIOError);
    }
}


Foam::solidMaterial::solidMaterial(const volVectorField& D)
:
    solidMaterial(D.mesh(), &D)
{}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

const Foam::solidMaterial* Foam::solidMaterial::lookup(const fvMesh& mesh)
{
    const solidMaterial* found = mesh.findObject<solidMaterial>(typeName);
    if (found)
    {
        return found;
    }
    if
    (
        !mesh.foundObject<IOdictionary>("mechanicalProperties")
     || !mesh.foundObject<volScalarField>("rho")
     || !mesh.foundObject<volScalarField>("E")
     || !mesh.foundObject<volScalarField>("nu")
     || find(mesh) == formulation::none
    )
    {
        return nullptr;
    }
    return &regIOobject::store(new solidMaterial(mesh, nullptr));
}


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


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::solidMaterialLaw& Foam::solidMaterial::law()
{
    if (!law_.valid())
    {
        FatalErrorInFunction
            << "solidMaterial: no material law (built from the fields of "
            << "a solver that evaluates its own stress)" << exit(FatalError);
    }
    return *law_;
}


Foam::tmp<Foam::vectorField> Foam::solidMaterial::stressTraction
(
    const fvPatch& patch
) const
{
    const vectorField n(patch.nf());
    if (formulation_ == formulation::finiteStrain)
    {
        return n & patch.lookupPatchField<volTensorField, tensor>("PD");
    }
    tmp<vectorField> tS
    (
        n & patch.lookupPatchField<volSymmTensorField, symmTensor>("sigmaD")
    );
    const objectRegistry& db = patch.boundaryMesh().mesh();
    const IOdictionary* thermalProperties =
        db.findObject<IOdictionary>("thermalProperties");
    if
    (
        thermalProperties
     && thermalProperties->getOrDefault<bool>("thermalStress", false)
    )
    {
        const fvPatchField<scalar>& threeKalpha =
            patch.lookupPatchField<volScalarField, scalar>("threeKalpha");
        const fvPatchField<scalar>& T =
            patch.lookupPatchField<volScalarField, scalar>("T");
        tS.ref() -= n*threeKalpha*T;
    }
    return tS;
}


Foam::tmp<Foam::vectorField> Foam::solidMaterial::explicitTraction
(
    const fvPatchVectorField& field
) const
{
    return
        stressTraction(field.patch())
      - K_.boundaryField()[field.patch().index()]
       *field.fvPatchField<vector>::snGrad();
}


Foam::tmp<Foam::tensorField> Foam::solidMaterial::deformationGradient
(
    const fvPatch& patch
) const
{
    const fvPatchField<tensor>& gradD =
        patch.lookupPatchField<volTensorField, tensor>("gradD");
    tmp<tensorField> tF(new tensorField(gradD.size()));
    forAll(gradD, i)
    {
        tF.ref()[i] = I + gradD[i].T();
    }
    return tF;
}


Foam::tmp<Foam::scalarField> Foam::solidMaterial::nansonFactor
(
    const fvPatch& patch
) const
{
    const tensorField F(deformationGradient(patch));
    const vectorField N(patch.nf());
    tmp<scalarField> tratio(new scalarField(N.size()));
    forAll(N, i)
    {
        tratio.ref()[i] = det(F[i])*mag(inv(F[i]).T() & N[i]);
    }
    return tratio;
}


// ************************************************************************* //

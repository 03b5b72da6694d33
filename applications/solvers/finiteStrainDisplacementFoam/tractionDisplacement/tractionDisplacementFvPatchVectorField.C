/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "tractionDisplacementFvPatchVectorField.H"
#include "solidMaterial.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"
#include "IOdictionary.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::tractionDisplacementFvPatchVectorField::
tractionDisplacementFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    fixedGradientFvPatchVectorField(p, iF),
    traction_(p.size(), Zero),
    pressure_(p.size(), Zero)
{
    fvPatchVectorField::operator=(patchInternalField());
    gradient() = Zero;
}


Foam::tractionDisplacementFvPatchVectorField::
tractionDisplacementFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    fixedGradientFvPatchVectorField(p, iF),
    traction_("traction", dict, p.size()),
    pressure_("pressure", dict, p.size())
{
    // A restart continues from the written gradient and face values: at
    // finite strain the face values enter the boundary's deformation
    // gradient and stress, and started from the cells' values (the stock
    // condition's start) the first iteration after a restart can invert
    // cells next to the patch
    if (dict.found("gradient") && dict.found("value"))
    {
        gradient() = vectorField("gradient", dict, p.size());
        fvPatchVectorField::operator=(vectorField("value", dict, p.size()));
    }
    else
    {
        fvPatchVectorField::operator=(patchInternalField());
        gradient() = Zero;
    }
}


Foam::tractionDisplacementFvPatchVectorField::
tractionDisplacementFvPatchVectorField
(
    const tractionDisplacementFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    fixedGradientFvPatchVectorField(ptf, p, iF, mapper),
    traction_(ptf.traction_, mapper),
    pressure_(ptf.pressure_, mapper)
{}


Foam::tractionDisplacementFvPatchVectorField::
tractionDisplacementFvPatchVectorField
(
    const tractionDisplacementFvPatchVectorField& ptf
)
:
    fixedGradientFvPatchVectorField(ptf),
    traction_(ptf.traction_),
    pressure_(ptf.pressure_)
{}


Foam::tractionDisplacementFvPatchVectorField::
tractionDisplacementFvPatchVectorField
(
    const tractionDisplacementFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    fixedGradientFvPatchVectorField(ptf, iF),
    traction_(ptf.traction_),
    pressure_(ptf.pressure_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::tractionDisplacementFvPatchVectorField::autoMap
(
    const fvPatchFieldMapper& m
)
{
    fixedGradientFvPatchVectorField::autoMap(m);
    traction_.autoMap(m);
    pressure_.autoMap(m);
}


void Foam::tractionDisplacementFvPatchVectorField::rmap
(
    const fvPatchVectorField& ptf,
    const labelList& addr
)
{
    fixedGradientFvPatchVectorField::rmap(ptf, addr);

    const auto& tptf =
        refCast<const tractionDisplacementFvPatchVectorField>(ptf);

    traction_.rmap(tptf.traction_, addr);
    pressure_.rmap(tptf.pressure_, addr);
}


void Foam::tractionDisplacementFvPatchVectorField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    // the solver's material and stress (solidMaterial)
    const solidMaterial* materialPtr =
        solidMaterial::lookup(patch().boundaryMesh().mesh());
    if (!materialPtr)
    {
        FatalErrorInFunction
            << "tractionDisplacement on patch " << patch().name()
            << ": the solver registers no solid material (mechanicalProperties,"
            << " rho, E, nu and sigmaD or PD)" << exit(FatalError);
    }
    const solidMaterial& material = *materialPtr;
    const label patchi = patch().index();
    const scalarField& rho = material.rho().boundaryField()[patchi];
    const scalarField& K = material.K().boundaryField()[patchi];
    const vectorField n(patch().nf());
    gradient() =
    (
        (traction_ - pressure_*n)/rho
      + K*fvPatchField<vector>::snGrad()
      - material.stressTraction(patch())
    )/K;

    fixedGradientFvPatchVectorField::updateCoeffs();
}


void Foam::tractionDisplacementFvPatchVectorField::write(Ostream& os) const
{
    fvPatchVectorField::write(os);
    traction_.writeEntry("traction", os);
    pressure_.writeEntry("pressure", os);
    gradient().writeEntry("gradient", os);
    writeEntry("value", os);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    makePatchTypeField
    (
        fvPatchVectorField,
        tractionDisplacementFvPatchVectorField
    );
}

// ************************************************************************* //

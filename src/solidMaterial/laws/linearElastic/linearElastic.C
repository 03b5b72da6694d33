/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "linearElastic.H"
#include "fvc.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace solidMaterialLaws
{
    defineTypeNameAndDebug(linearElastic, 0);
    addToRunTimeSelectionTable(solidMaterialLaw, linearElastic, displacement);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

// As solidDisplacementFoam's createFields.H: sigmaD of grad(D), by correct
Foam::solidMaterialLaws::linearElastic::linearElastic
(
    const volVectorField& D,
    const volScalarField& mu,
    const volScalarField& lambda
)
:
    solidMaterialLaw(mu, lambda),
    sigmaD_
    (
        IOobject
        (
            "sigmaD",
            D.mesh().time().timeName(),
            D.mesh(),
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        D.mesh(),
        dimensionedSymmTensor(mu.dimensions(), Zero)
    )
{
    const volTensorField gradD(fvc::grad(D));
    sigmaD_ = mu*twoSymm(gradD) + lambda*(I*tr(gradD));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::solidMaterialLaws::linearElastic::correct(const volTensorField& gradD)
{
    // solidDisplacementFoam's expression, term for term
    sigmaD_ = mu_*twoSymm(gradD) + (lambda_*I)*tr(gradD);
}


Foam::tmp<Foam::volVectorField>
Foam::solidMaterialLaws::linearElastic::divExplicit
(
    const volTensorField& gradD,
    const volScalarField& K,
    const bool compact
) const
{
    return
        compact
      ? fvc::div(sigmaD_ - K*gradD, "div(sigmaD)")
      : fvc::div(sigmaD_, "div(sigmaD)");
}


// ************************************************************************* //

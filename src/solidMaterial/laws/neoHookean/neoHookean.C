/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "neoHookean.H"
#include "fvc.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace solidMaterialLaws
{
    defineTypeNameAndDebug(neoHookean, 0);
    addToRunTimeSelectionTable(solidMaterialLaw, neoHookean, displacement);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solidMaterialLaws::neoHookean::neoHookean
(
    const volVectorField& D,
    const volScalarField& mu,
    const volScalarField& lambda
)
:
    hyperelasticLaw(D, mu, lambda)
{
    correct(fvc::grad(D));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

// sigma = (mu (b - I) + lambda ln(J) I)/J, ln J = log1p(J - 1)
Foam::symmTensor Foam::solidMaterialLaws::neoHookean::cauchy
(
    const symmTensor& bMinusI,
    const scalar Jm1,
    const scalar mu,
    const scalar lambda
) const
{
    const scalar J = 1 + Jm1;
    return (mu*bMinusI + (lambda*std::log1p(Jm1))*I)/J;
}


// ************************************************************************* //

/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "neoHookeanIsochoric.H"
#include "fvc.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace solidMaterialLaws
{
    defineTypeNameAndDebug(neoHookeanIsochoric, 0);
    addToRunTimeSelectionTable(solidMaterialLaw, neoHookeanIsochoric, displacement);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solidMaterialLaws::neoHookeanIsochoric::neoHookeanIsochoric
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

// sigma = mu/J J^-2/3 dev(b - I) + K (J - 1) I (dev(b) = dev(b - I));
// J^-2/3 from log1p(J - 1)
Foam::symmTensor Foam::solidMaterialLaws::neoHookeanIsochoric::cauchy
(
    const symmTensor& bMinusI,
    const scalar Jm1,
    const scalar mu,
    const scalar lambda
) const
{
    const scalar J = 1 + Jm1;
    const scalar K = lambda + 2.0/3.0*mu;
    const scalar Jm23 = std::exp(-2.0/3.0*std::log1p(Jm1));
    return (mu*Jm23/J)*dev(bMinusI) + (K*Jm1)*I;
}


// ************************************************************************* //

/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "solidMaterialLaw.H"
#include "nagataKeywords.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(solidMaterialLaw, 0);
    defineRunTimeSelectionTable(solidMaterialLaw, displacement);
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::solidMaterialLaw> Foam::solidMaterialLaw::New
(
    const dictionary& mechanicalProperties,
    const volVectorField& D,
    const volScalarField& mu,
    const volScalarField& lambda
)
{
    const wordList models(displacementConstructorTablePtr_->sortedToc());
    const word model
    (
        models
        [
            nagataKeywords::readChoice
            (
                mechanicalProperties,
                "model",
                models,
                models.find("linearElastic")
            )
        ]
    );
    Info<< "Material model " << model << nl << endl;
    return (*displacementConstructorTablePtr_)[model](D, mu, lambda);
}


// ************************************************************************* //

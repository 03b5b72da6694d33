/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "nagataContactScheme.H"
#include "nagataKeywords.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(nagataContactScheme, 0);
    defineRunTimeSelectionTable(nagataContactScheme, dictionary);
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::nagataContactScheme> Foam::nagataContactScheme::New
(
    const dictionary& dict
)
{
    const wordList schemes(dictionaryConstructorTablePtr_->sortedToc());
    const label i = nagataKeywords::readChoice
    (
        dict, "contactScheme", schemes, schemes.find("implicit")
    );
    return dictionaryConstructorTablePtr_->cfind(schemes[i])()(dict);
}


// ************************************************************************* //

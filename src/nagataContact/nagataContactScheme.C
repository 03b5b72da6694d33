/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "nagataContactScheme.H"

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
    const entry* e = dict.findEntry("contactScheme", keyType::LITERAL);
    word name("implicit");
    if (e)
    {
        ITstream& is = e->stream();
        token tok(is);
        name = tok.isWord() && is.eof() ? tok.wordToken() : word::null;
    }
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(name);
    if (!cstrIter.found())
    {
        string schemes;
        for (const word& w : dictionaryConstructorTablePtr_->sortedToc())
        {
            schemes += (schemes.empty() ? "" : " | ") + w;
        }
        FatalIOErrorInFunction(dict)
            << "keyword contactScheme: unknown value '"
            << (e ? e->stream().toString().c_str() : "") << "'; allowed"
            << " values: " << schemes.c_str() << nl << exit(FatalIOError);
    }
    return cstrIter()(dict);
}


// ************************************************************************* //

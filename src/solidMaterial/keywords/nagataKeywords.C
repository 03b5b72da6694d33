/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "nagataKeywords.H"

#include <cmath>

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::label Foam::nagataKeywords::readChoice
(
    const dictionary& dict,
    const word& keyword,
    const wordList& allowed,
    const label deflt
)
{
    const entry* e = dict.findEntry(keyword, keyType::LITERAL);
    if (!e)
    {
        return deflt;
    }
    ITstream& is = e->stream();
    token tok(is);
    const label i = tok.isWord() ? allowed.find(tok.wordToken()) : -1;
    if (i < 0 || !is.eof())
    {
        string words;
        for (const word& w : allowed)
        {
            words += (words.empty() ? "" : " | ") + w;
        }
        FatalIOErrorInFunction(dict)
            << "keyword " << keyword << ": unknown value '"
            << e->stream().toString().c_str()
            << "'; allowed values: " << words.c_str() << nl
            << exit(FatalIOError);
    }
    return i;
}


Foam::label Foam::nagataKeywords::readLabel
(
    const dictionary& dict,
    const word& keyword,
    const label deflt,
    const label lo,
    const label hi
)
{
    const entry* e = dict.findEntry(keyword, keyType::LITERAL);
    if (!e)
    {
        return deflt;
    }
    ITstream& is = e->stream();
    token tok(is);
    if (!tok.isLabel() || !is.eof())
    {
        FatalIOErrorInFunction(dict)
            << "keyword " << keyword << ": '" << e->stream().toString().c_str()
            << "' is not a whole number" << nl
            << exit(FatalIOError);
    }
    const label value = tok.labelToken();
    if (value < lo || value > hi)
    {
        FatalIOErrorInFunction(dict)
            << "keyword " << keyword << ": value " << value
            << " is outside the allowed range [" << lo << ", " << hi << "]" << nl
            << exit(FatalIOError);
    }
    return value;
}


Foam::scalar Foam::nagataKeywords::readScalar
(
    const dictionary& dict,
    const word& keyword,
    const scalar deflt,
    const scalar lo,
    const scalar hi,
    const bool loOpen,
    const bool hiOpen
)
{
    const entry* e = dict.findEntry(keyword, keyType::LITERAL);
    if (!e)
    {
        return deflt;
    }
    ITstream& is = e->stream();
    token tok(is);
    if (!tok.isNumber() || !is.eof())
    {
        FatalIOErrorInFunction(dict)
            << "keyword " << keyword << ": '" << e->stream().toString().c_str()
            << "' is not a number" << nl
            << exit(FatalIOError);
    }
    const scalar value = tok.number();
    const bool below = loOpen ? !(value > lo) : !(value >= lo);
    const bool above = hiOpen ? !(value < hi) : !(value <= hi);
    if (below || above || !std::isfinite(value))
    {
        FatalIOErrorInFunction(dict)
            << "keyword " << keyword << ": value " << value
            << " is outside the allowed range " << (loOpen ? "(" : "[")
            << lo << ", ";
        if (hi >= GREAT)
        {
            FatalIOError << "infinity)";
        }
        else
        {
            FatalIOError << hi << (hiOpen ? ")" : "]");
        }
        FatalIOError << nl
            << exit(FatalIOError);
    }
    return value;
}


// ************************************************************************* //

/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/
/*
Namespace
    Foam::nagataKeywords

Description
    The keyword readers of the material, the condition and the surface: each checks its
    value and stops with a FatalIOError that names the keyword, the value
    and what is allowed.

SourceFiles
    nagataKeywords.C

\*---------------------------------------------------------------------------*/

#ifndef nagataKeywords_H
#define nagataKeywords_H

#include "dictionary.H"
#include "wordList.H"
#include "Enum.H"

namespace Foam
{
namespace nagataKeywords
{

    //- Word-valued keyword checked against the allowed words:
    //- FatalIOError naming keyword, value and the allowed values
    label readChoice
    (
        const dictionary& dict,
        const word& keyword,
        const wordList& allowed,
        const label deflt
    );

    //- The same for a keyword whose values an Enum names
    template<class EnumType>
    EnumType readChoice
    (
        const dictionary& dict,
        const word& keyword,
        const Enum<EnumType>& names,
        const EnumType deflt
    )
    {
        const label i =
            readChoice(dict, keyword, names.names(), names.find(deflt));
        return names[names.names()[i]];
    }

    //- Whole-number keyword in [lo, hi]: FatalIOError naming keyword
    //- and value when not a whole number or outside the range
    label readLabel
    (
        const dictionary& dict,
        const word& keyword,
        const label deflt,
        const label lo,
        const label hi
    );

    //- Scalar keyword in [lo, hi] (open ends when the flags say so):
    //- FatalIOError naming keyword and value when not a number or
    //- outside the range
    scalar readScalar
    (
        const dictionary& dict,
        const word& keyword,
        const scalar deflt,
        const scalar lo,
        const scalar hi,
        const bool loOpen = false,
        const bool hiOpen = false
    );

} // End namespace nagataKeywords
} // End namespace Foam

#endif

// ************************************************************************* //

/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Class
    Foam::nagataContactScheme

Description
    How the contact law's tractions enter the displacement equation: the
    directionMixed coefficients (refValue, refGrad, valueFraction) of the
    contact patch, set once per outer iteration.  Selected at run time by
    the condition's keyword contactScheme, like OpenFOAM's own models:

        implicit    Robin conditions of the penalties (nagataImplicitScheme)
        explicit    the paper's relaxed traction (nagataExplicitScheme)

    A new scheme is a class derived from this one, registered with
    addToRunTimeSelectionTable(nagataContactScheme, <class>, dictionary).

SourceFiles
    nagataContactScheme.C

\*---------------------------------------------------------------------------*/

#ifndef nagataContactScheme_H
#define nagataContactScheme_H

#include "directionMixedFvPatchFields.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "nagataFaceLaw.H"
#include "nagataContactSettings.H"
#include "nagataRelaxation.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class nagataContactScheme Declaration
\*---------------------------------------------------------------------------*/

class nagataContactScheme
{
public:

    //- One outer iteration, as the scheme sees it (per density)
    struct iteration
    {
        const nagataContactSettings& settings;
        const nagataContactState& state;    //- the last iteration's traction
        const scalarField& magSf;           //- the faces' areas
        const scalarField& gap;
        const scalarField& gapPrev;         //- the last iteration's gap
        const vectorField& m;               //- the tool's unit normals
        const vectorField& D0;              //- D on the faces
        const vectorField& S;               //- the traction's explicit part
        const nagataStiffness& s;
        const label number;                 //- outer iteration, from 1
    };


    //- Runtime type information
    TypeName("nagataContactScheme");

    declareRunTimeSelectionTable
    (
        autoPtr,
        nagataContactScheme,
        dictionary,
        (const dictionary& dict),
        (dict)
    );


    // Constructors

        nagataContactScheme() = default;

        //- The scheme dict's contactScheme names (default implicit):
        //- FatalIOError naming the keyword, the value and the schemes
        static autoPtr<nagataContactScheme> New(const dictionary& dict);

        virtual autoPtr<nagataContactScheme> clone() const = 0;

    virtual ~nagataContactScheme() = default;


    // Member Functions

        //- relaxationFactor when not given
        virtual scalar defaultRelaxationFactor() const = 0;

        //- Whether the relaxation factor is used (and logged)
        virtual bool relaxes(const nagataContactSettings& settings) const = 0;

        //- Set the patch's coefficients from the law (whose tractions it
        //- may relax), watching the relaxation; returns the contact
        //- traction per density
        virtual tmp<vectorField> apply
        (
            const iteration& it,
            nagataFaceLaw& law,
            nagataRelaxation& relaxation,
            directionMixedFvPatchVectorField& patchField
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //

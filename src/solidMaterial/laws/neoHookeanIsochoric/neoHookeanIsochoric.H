/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Class
    Foam::solidMaterialLaws::neoHookeanIsochoric

Description
    The compressible Neo-Hookean of CalculiX's and Abaqus's *HYPERELASTIC,
    NEO HOOKE, split into isochoric and volumetric parts,
        W = mu/2 (J^-2/3 tr(b) - 3) + K/2 (J - 1)^2,   K = lambda + 2/3 mu,
        sigma = mu/J dev(J^-2/3 b) + K (J - 1) I,
    (C10 = mu/2, D1 = 2/K in CalculiX's terms), with the small-strain limit
    of neoHookean; registered as hyperelasticLaw says.  The two differ at
    finite strain: a block squeezed 20% carries a few per cent more with
    this one.

SourceFiles
    neoHookeanIsochoric.C

\*---------------------------------------------------------------------------*/

#ifndef solidMaterialLaws_neoHookeanIsochoric_H
#define solidMaterialLaws_neoHookeanIsochoric_H

#include "hyperelasticLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace solidMaterialLaws
{

/*---------------------------------------------------------------------------*\
                       Class neoHookeanIsochoric Declaration
\*---------------------------------------------------------------------------*/

class neoHookeanIsochoric
:
    public hyperelasticLaw
{
public:

    //- Runtime type information
    TypeName("neoHookeanIsochoric");


    // Constructors

        //- From the displacement and Lame's coefficients per density; the
        //  stress is evaluated from D
        neoHookeanIsochoric
        (
            const volVectorField& D,
            const volScalarField& mu,
            const volScalarField& lambda
        );


    // Member Functions

        symmTensor cauchy
        (
            const symmTensor& bMinusI,
            const scalar Jm1,
            const scalar mu,
            const scalar lambda
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace solidMaterialLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //

/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Class
    Foam::solidMaterialLaws::neoHookean

Description
    Compressible Neo-Hookean, total Lagrangian (e.g. Bonet and Wood,
    Nonlinear Continuum Mechanics for Finite Element Analysis, sec. 6.4.3):
        W = mu/2 (tr(C) - 3) - mu ln(J) + lambda/2 ln(J)^2,
        P = mu (F - F^-T) + lambda ln(J) F^-T,
        sigma = (mu (b - I) + lambda ln(J) I)/J,   b = F F^T, J = det F,
    whose small-strain limit (F = I + H, ln J ~ tr H) is the linear elastic
    law with the same mu and lambda (E, nu).  Registered as
    hyperelasticLaw says.

SourceFiles
    neoHookean.C

\*---------------------------------------------------------------------------*/

#ifndef solidMaterialLaws_neoHookean_H
#define solidMaterialLaws_neoHookean_H

#include "hyperelasticLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace solidMaterialLaws
{

/*---------------------------------------------------------------------------*\
                       Class neoHookean Declaration
\*---------------------------------------------------------------------------*/

class neoHookean
:
    public hyperelasticLaw
{
public:

    //- Runtime type information
    TypeName("neoHookean");


    // Constructors

        //- From the displacement and Lame's coefficients per density; the
        //  stress is evaluated from D
        neoHookean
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

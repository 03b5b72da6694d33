/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Class
    Foam::solidMaterialLaws::linearElastic

Description
    Small-strain linear elasticity, exactly solidDisplacementFoam's:
        sigmaD = mu twoSymm(gradD) + lambda tr(gradD) I,
    registered as volSymmTensorField "sigmaD", which is also the stress in
    divergence form.  The default model; the only one that holds in plane
    stress.

SourceFiles
    linearElastic.C

\*---------------------------------------------------------------------------*/

#ifndef solidMaterialLaws_linearElastic_H
#define solidMaterialLaws_linearElastic_H

#include "solidMaterialLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace solidMaterialLaws
{

/*---------------------------------------------------------------------------*\
                        Class linearElastic Declaration
\*---------------------------------------------------------------------------*/

class linearElastic
:
    public solidMaterialLaw
{
    // Private Data

        //- The registered small-strain stress per density
        volSymmTensorField sigmaD_;


public:

    //- Runtime type information
    TypeName("linearElastic");


    // Constructors

        //- From the displacement and Lame's coefficients per density
        linearElastic
        (
            const volVectorField& D,
            const volScalarField& mu,
            const volScalarField& lambda
        );


    // Member Functions

        solidFormulation formulation() const
        {
            return solidFormulation::smallStrain;
        }

        bool planeStressAllowed() const
        {
            return true;
        }

        void correct(const volTensorField& gradD);

        const volSymmTensorField& cauchyD() const
        {
            return sigmaD_;
        }

        tmp<volVectorField> divExplicit
        (
            const volTensorField& gradD,
            const volScalarField& K,
            const bool compact
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace solidMaterialLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //

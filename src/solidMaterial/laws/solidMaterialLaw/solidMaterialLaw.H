/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Class
    Foam::solidMaterialLaw

Description
    A material model of finiteStrainDisplacementFoam: the stress, per density
    (E/rho, as solidDisplacementFoam), from the displacement gradient.
    Selected at run time by the keyword `model` of
    constant/mechanicalProperties (default linearElastic); a new model is a
    new class in its own folder under laws/, added to the table with
    addToRunTimeSelectionTable.

    A law registers the stress in divergence form that the boundary
    conditions read (solidMaterial::find):
    - small strain: volSymmTensorField "sigmaD" (linearElastic);
    - finite strain: volTensorField "PD", the first Piola-Kirchhoff stress
      per density (hyperelasticLaw), and no "sigmaD".

Usage
    \verbatim
    // constant/mechanicalProperties
    model       neoHookean;     // linearElastic | neoHookean | neoHookeanIsochoric
    \endverbatim

SourceFiles
    solidMaterialLaw.C

\*---------------------------------------------------------------------------*/

#ifndef solidMaterialLaw_H
#define solidMaterialLaw_H

#include "volFields.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- How the solver's equation of D is written: by the stress it registers
enum class solidFormulation { none, smallStrain, finiteStrain };

/*---------------------------------------------------------------------------*\
                      Class solidMaterialLaw Declaration
\*---------------------------------------------------------------------------*/

class solidMaterialLaw
{
protected:

    // Protected Data

        //- Lame's coefficients per density
        const volScalarField& mu_;
        const volScalarField& lambda_;


public:

    //- Runtime type information
    TypeName("solidMaterialLaw");

    declareRunTimeSelectionTable
    (
        autoPtr,
        solidMaterialLaw,
        displacement,
        (
            const volVectorField& D,
            const volScalarField& mu,
            const volScalarField& lambda
        ),
        (D, mu, lambda)
    );


    // Constructors

        //- From Lame's coefficients per density
        solidMaterialLaw(const volScalarField& mu, const volScalarField& lambda)
        :
            mu_(mu),
            lambda_(lambda)
        {}

        //- No copy
        solidMaterialLaw(const solidMaterialLaw&) = delete;
        void operator=(const solidMaterialLaw&) = delete;


    // Selectors

        //- The law named by mechanicalProperties' keyword `model` (default
        //  linearElastic; FatalIOError naming the keyword and the allowed
        //  models otherwise), its stress evaluated from D
        static autoPtr<solidMaterialLaw> New
        (
            const dictionary& mechanicalProperties,
            const volVectorField& D,
            const volScalarField& mu,
            const volScalarField& lambda
        );


    //- Destructor
    virtual ~solidMaterialLaw() = default;


    // Member Functions

        //- The formulation the law's registered stress gives the solver
        virtual solidFormulation formulation() const = 0;

        //- Whether the law holds in plane stress (2D planeStress yes)
        virtual bool planeStressAllowed() const
        {
            return false;
        }

        //- Re-evaluate the stress from the displacement gradient
        virtual void correct(const volTensorField& gradD) = 0;

        //- The Cauchy stress per density
        virtual const volSymmTensorField& cauchyD() const = 0;

        //- The explicit part of the D equation's divergence:
        //  compact: div(S - K gradD), else div(S), with S the stress in
        //  divergence form (sigmaD or PD), scheme div(sigmaD)
        virtual tmp<volVectorField> divExplicit
        (
            const volTensorField& gradD,
            const volScalarField& K,
            const bool compact
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //

/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Class
    Foam::solidMaterialLaws::hyperelasticLaw

Description
    The common part of the total-Lagrangian finite-strain laws: a law gives
    the Cauchy stress from b - I and J - 1 (b = F F^T, J = det F,
    F = I + gradD.T(), OpenFOAM's grad(D)_ij = d D_j/d X_i); this class
    evaluates it in every cell and face and registers
    - volTensorField "PD", the first Piola-Kirchhoff stress per density in
      OpenFOAM's index order, PD = J F^-1 . sigmaD, so that n & PD is the
      traction per undeformed area and fvc::div(PD) is Div P;
    - the Cauchy stress per density (not registered).
    No "sigmaD" is registered, so a condition that expects the small-strain
    stress stops with a message.

    An inverted cell (det(F) <= 0) stops the run with the fraction of the
    step's load increment that keeps det(F) above half its step-start value
    in every cell.

SourceFiles
    hyperelasticLaw.C

\*---------------------------------------------------------------------------*/

#ifndef solidMaterialLaws_hyperelasticLaw_H
#define solidMaterialLaws_hyperelasticLaw_H

#include "solidMaterialLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace solidMaterialLaws
{

/*---------------------------------------------------------------------------*\
                       Class hyperelasticLaw Declaration
\*---------------------------------------------------------------------------*/

class hyperelasticLaw
:
    public solidMaterialLaw
{
    // Private Data

        //- The registered PD and the Cauchy stress per density
        volTensorField PD_;
        volSymmTensorField cauchyD_;

        //- det(F) per cell at the latest evaluation and at the start of
        //  time step stepIndex_ (the step-size estimate)
        scalarField lastJ_;
        scalarField stepJ_;
        label stepIndex_ = -1;


    // Private Member Functions

        //- The Cauchy stress sigma and P^T of one point from its grad(D);
        //  false when det(F) <= 0
        bool pointStress
        (
            const tensor& gradD,
            const scalar mu,
            const scalar lambda,
            symmTensor& sigma,
            tensor& PT,
            scalar& J
        ) const;

        //- The fraction of this step's load increment that would keep
        //  det(F) above half its value at the step's start in every cell
        //  (det(F) taken linear in the increment)
        scalar safeStepFraction() const;


protected:

    //- From the displacement's mesh and Lame's coefficients; the derived
    //  law's constructor evaluates the stress (correct)
    hyperelasticLaw
    (
        const volVectorField& D,
        const volScalarField& mu,
        const volScalarField& lambda
    );


public:

    // Member Functions

        //- The law: the Cauchy stress per density from b - I and J - 1
        //  (both formed from H = gradD.T(), not from F, for digits at small
        //  strain)
        virtual symmTensor cauchy
        (
            const symmTensor& bMinusI,
            const scalar Jm1,
            const scalar mu,
            const scalar lambda
        ) const = 0;

        solidFormulation formulation() const
        {
            return solidFormulation::finiteStrain;
        }

        void correct(const volTensorField& gradD);

        const volSymmTensorField& cauchyD() const
        {
            return cauchyD_;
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

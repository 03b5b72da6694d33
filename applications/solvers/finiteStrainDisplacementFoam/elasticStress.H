/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Class
    Foam::elasticStress

Description
    The stress of finiteStrainDisplacementFoam, per density (E/rho, as
    solidDisplacementFoam), from the displacement gradient: the material
    model named by the keyword `model` of constant/mechanicalProperties.

    - linearElastic (default): sigmaD = mu twoSymm(gradD) + lambda tr(gradD) I,
      exactly solidDisplacementFoam's; registered as volSymmTensorField
      "sigmaD", which is also the divergence-form stress.
    - neoHookean: compressible Neo-Hookean, total Lagrangian,
          P = mu (F - F^-T) + lambda ln(J) F^-T,
          sigma = (mu (b - I) + lambda ln(J) I)/J,   b = F F^T, J = det F,
      whose small-strain limit is the linear elastic law with the same mu
      and lambda (E, nu).  Registered: volTensorField "PD", the first
      Piola-Kirchhoff stress per density in OpenFOAM's index order,
      PD = J F^-1 . sigmaD (so that n & PD is the traction per undeformed
      area and fvc::div(PD) is Div P); no "sigmaD" is registered, so a
      condition that expects the small-strain stress stops with a message.
      F = I + gradD.T() (OpenFOAM's grad(D)_ij = d D_j/d X_i).
    - neoHookeanIsochoric: the compressible Neo-Hookean of CalculiX's and
      Abaqus's *HYPERELASTIC, NEO HOOKE, split into isochoric and
      volumetric parts,
          W = mu/2 (J^-2/3 tr(b) - 3) + K/2 (J - 1)^2,   K = lambda + 2/3 mu,
          sigma = mu/J dev(J^-2/3 b) + K (J - 1) I,
      (C10 = mu/2, D1 = 2/K in CalculiX's terms), the same small-strain
      limit; registered like neoHookean.  The two differ at finite strain:
      a block squeezed 20% carries a few per cent more with this one.

SourceFiles
    elasticStress.C

\*---------------------------------------------------------------------------*/

#ifndef elasticStress_H
#define elasticStress_H

#include "volFields.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class elasticStress Declaration
\*---------------------------------------------------------------------------*/

class elasticStress
{
public:

    //- The material models
    enum class modelType
    {
        linearElastic,
        neoHookean,
        neoHookeanIsochoric
    };

    //- Their keywords
    static const Enum<modelType> modelTypeNames;

    //- The model of a mechanicalProperties dictionary: keyword `model`,
    //  default linearElastic; FatalIOError naming the keyword and the
    //  allowed words otherwise
    static modelType readModel(const dictionary& mechanicalProperties);


private:

    // Private Data

        const modelType model_;

        //- Lame's coefficients per density
        const volScalarField& mu_;
        const volScalarField& lambda_;

        //- linearElastic: the registered "sigmaD"
        autoPtr<volSymmTensorField> sigmaDPtr_;

        //- neoHookean: the registered "PD" and the Cauchy stress per
        //  density (not registered)
        autoPtr<volTensorField> PDPtr_;
        autoPtr<volSymmTensorField> cauchyDPtr_;

        //- neoHookean: det(F) per cell at the latest evaluation and at the
        //  start of time step stepIndex_ (the step-size estimate)
        scalarField lastJ_;
        scalarField stepJ_;
        label stepIndex_ = -1;


    // Private Member Functions

        //- Neo-Hookean PD and Cauchy stress from gradD
        void correctNeoHookean(const volTensorField& gradD);

        //- The fraction of this step's load increment that would keep
        //  det(F) above half its value at the step's start in every cell
        //  (det(F) taken linear in the increment)
        scalar safeStepFraction() const;


public:

    // Constructors

        //- From the model, the displacement and Lame's coefficients per
        //  density; the stress is evaluated from D
        elasticStress
        (
            const modelType model,
            const volVectorField& D,
            const volScalarField& mu,
            const volScalarField& lambda
        );

        //- No copy
        elasticStress(const elasticStress&) = delete;
        void operator=(const elasticStress&) = delete;


    // Member Functions

        modelType model() const
        {
            return model_;
        }

        //- Re-evaluate the stress from the displacement gradient
        void correct(const volTensorField& gradD);

        //- The Cauchy stress per density (sigmaD of linearElastic)
        const volSymmTensorField& cauchyD() const;

        //- The explicit part of the D equation's divergence:
        //  compact: div(S - K gradD), else div(S), with S the stress in
        //  divergence form (sigmaD or PD), scheme div(sigmaD)
        tmp<volVectorField> divExplicit
        (
            const volTensorField& gradD,
            const volScalarField& K,
            const bool compact
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //

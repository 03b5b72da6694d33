/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "elasticStress.H"
#include "fvc.H"

// * * * * * * * * * * * * * * * Static Data  * * * * * * * * * * * * * * * //

const Foam::Enum<Foam::elasticStress::modelType>
Foam::elasticStress::modelTypeNames
({
    { modelType::linearElastic, "linearElastic" },
    { modelType::neoHookean, "neoHookean" },
    { modelType::neoHookeanIsochoric, "neoHookeanIsochoric" },
});


Foam::elasticStress::modelType Foam::elasticStress::readModel
(
    const dictionary& mechanicalProperties
)
{
    const word name
    (
        mechanicalProperties.getOrDefault<word>
        (
            "model",
            modelTypeNames[modelType::linearElastic]
        )
    );
    if (!modelTypeNames.found(name))
    {
        string allowed;
        for (const word& w : modelTypeNames.toc())
        {
            allowed += (allowed.empty() ? "" : " | ") + w;
        }
        FatalIOErrorInFunction(mechanicalProperties)
            << "keyword model: unknown value '" << name
            << "'; allowed values: " << allowed.c_str()
            << nl << exit(FatalIOError);
    }
    return modelTypeNames[name];
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::elasticStress::elasticStress
(
    const modelType model,
    const volVectorField& D,
    const volScalarField& mu,
    const volScalarField& lambda
)
:
    model_(model),
    mu_(mu),
    lambda_(lambda)
{
    const fvMesh& mesh = D.mesh();
    const volTensorField gradD(fvc::grad(D));

    if (model_ == modelType::linearElastic)
    {
        // As solidDisplacementFoam's createFields.H
        sigmaDPtr_.reset
        (
            new volSymmTensorField
            (
                IOobject
                (
                    "sigmaD",
                    mesh.time().timeName(),
                    mesh,
                    IOobject::NO_READ,
                    IOobject::NO_WRITE
                ),
                mu*twoSymm(gradD) + lambda*(I*tr(gradD))
            )
        );
        return;
    }

    const dimensionSet dimStress(mu.dimensions());
    PDPtr_.reset
    (
        new volTensorField
        (
            IOobject
            (
                "PD",
                mesh.time().timeName(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
            mesh,
            dimensionedTensor(dimStress, Zero)
        )
    );
    cauchyDPtr_.reset
    (
        new volSymmTensorField
        (
            IOobject
            (
                "cauchyD",
                mesh.time().timeName(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh,
            dimensionedSymmTensor(dimStress, Zero)
        )
    );
    correctNeoHookean(gradD);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

// Compressible Neo-Hookean (e.g. Bonet and Wood, Nonlinear Continuum
// Mechanics for Finite Element Analysis, sec. 6.4.3): the stored energy
//     W = mu/2 (tr(C) - 3) - mu ln(J) + lambda/2 ln(J)^2
// gives
//     P = dW/dF = mu (F - F^-T) + lambda ln(J) F^-T,
//     sigma = P F^T/J = (mu (b - I) + lambda ln(J) I)/J,   b = F F^T.
// At small strain (F = I + H, |H| << 1, ln J ~ tr H) both reduce to
// mu (H + H^T) + lambda tr(H) I, the linear elastic law with the same
// mu and lambda.  OpenFOAM's grad(D) is H^T, so H = gradD.T(); the
// divergence fvc::div(T) contracts T's first index (sum_f S_f & T_f), so
// the equation Div P = 0 is fvc::div(P^T), with
//     P^T = J F^-1 sigma,
// computed from sigma so that it is exactly P^T wherever it is evaluated.
// b - I and J - 1 are formed from H, not from F: at the strains of a small
// load (1e-7) b - I = F F^T - I would keep only 9 digits, a noise in the
// stress above a D tolerance of 1e-10:
//     b - I = H + H^T + H H^T,   J - 1 = I1(H) + I2(H) + I3(H),
//     ln J = log1p(J - 1).
// Point by point: v1912's field products reuse a tmp operand's storage for
// the result, and a product such as inv(F) & sigma written as one field
// expression then reads components it has already overwritten.
namespace
{

//- The Cauchy stress sigma and P^T of one point from its grad(D); false
//  when det(F) <= 0.  isochoric: the split form (elasticStress.H),
//      sigma = mu/J J^-2/3 dev(b - I) + K (J - 1) I
//  (dev(b) = dev(b - I); J^-2/3 from log1p as well)
bool neoHookeanPoint
(
    const Foam::tensor& gradD,
    const Foam::scalar mu,
    const Foam::scalar lambda,
    const bool isochoric,
    Foam::symmTensor& sigma,
    Foam::tensor& PT,
    Foam::scalar& J
)
{
    using namespace Foam;

    const tensor H(gradD.T());
    const scalar Jm1 = tr(H) + invariantII(H) + det(H);
    J = 1 + Jm1;
    if (J <= 0)
    {
        sigma = Zero;
        PT = Zero;
        return false;
    }
    const symmTensor bMinusI(twoSymm(H) + symm(H & H.T()));
    if (isochoric)
    {
        const scalar K = lambda + 2.0/3.0*mu;
        const scalar Jm23 = std::exp(-2.0/3.0*std::log1p(Jm1));
        sigma = (mu*Jm23/J)*dev(bMinusI) + (K*Jm1)*I;
    }
    else
    {
        sigma = (mu*bMinusI + (lambda*std::log1p(Jm1))*I)/J;
    }
    PT = J*(inv(I + H) & sigma);
    return true;
}

} // End anonymous namespace


void Foam::elasticStress::correctNeoHookean(const volTensorField& gradD)
{
    volSymmTensorField& cauchyD = cauchyDPtr_();
    volTensorField& PD = PDPtr_();

    const bool isochoric = model_ == modelType::neoHookeanIsochoric;
    label inverted = 0;
    scalar minJ = GREAT;
    scalar J = 1;
    const label timeIndex = gradD.mesh().time().timeIndex();
    if (lastJ_.size() != gradD.size())
    {
        lastJ_.setSize(gradD.size(), 1);
    }
    if (timeIndex != stepIndex_)
    {
        stepJ_ = lastJ_;
        stepIndex_ = timeIndex;
    }

    forAll(gradD, celli)
    {
        if
        (
           !neoHookeanPoint
            (
                gradD[celli], mu_[celli], lambda_[celli], isochoric,
                cauchyD[celli], PD[celli], J
            )
        )
        {
            ++inverted;
        }
        minJ = min(minJ, J);
        lastJ_[celli] = J;
    }

    // Every patch from its own grad(D); constraint and coupled patches are
    // then re-evaluated as the field assignment of linearElastic does
    forAll(gradD.boundaryField(), patchi)
    {
        const fvPatchTensorField& pGradD = gradD.boundaryField()[patchi];
        fvPatchSymmTensorField& pSigma = cauchyD.boundaryFieldRef()[patchi];
        fvPatchTensorField& pPD = PD.boundaryFieldRef()[patchi];
        const scalarField& pMu = mu_.boundaryField()[patchi];
        const scalarField& pLambda = lambda_.boundaryField()[patchi];

        forAll(pGradD, facei)
        {
            neoHookeanPoint
            (
                pGradD[facei], pMu[facei], pLambda[facei], isochoric,
                pSigma[facei], pPD[facei], J
            );
        }
    }
    cauchyD.correctBoundaryConditions();
    PD.correctBoundaryConditions();

    reduce(inverted, sumOp<label>());
    reduce(minJ, minOp<scalar>());
    if (inverted)
    {
        const scalar s = safeStepFraction();
        const scalar deltaT = gradD.mesh().time().deltaTValue();
        FatalErrorInFunction
            << "model " << modelTypeNames[model_] << ": " << inverted
            << " inverted cells"
            << " (det(F) <= 0, min " << minJ << ") at time "
            << gradD.mesh().time().timeName()
            << "; use smaller load increments (deltaT): by this iterate,"
            << " about " << s << " of this step's, deltaT " << s*deltaT
            << " for a load proportional to time, keeps det(F) above half"
            << " its value at the step's start in every cell (det(F) taken"
            << " linear in the increment; the outer iterations may still"
            << " overshoot, and a smaller step then says so again)"
            << exit(FatalError);
    }
}


// With J0 a cell's det(F) at the step's start and J now, the increment
// scaled by s gives about J0 + s (J - J0); above J0/2 while
// s < J0/(2 (J0 - J)) in every cell whose det(F) fell
Foam::scalar Foam::elasticStress::safeStepFraction() const
{
    scalar s = 1;
    forAll(lastJ_, celli)
    {
        const scalar J0 = stepJ_[celli], J = lastJ_[celli];
        if (J < J0 && J0 > 0)
        {
            s = min(s, J0/(2*(J0 - J)));
        }
    }
    return returnReduce(s, minOp<scalar>());
}


void Foam::elasticStress::correct(const volTensorField& gradD)
{
    if (model_ == modelType::linearElastic)
    {
        // solidDisplacementFoam's expression, term for term
        sigmaDPtr_() = mu_*twoSymm(gradD) + (lambda_*I)*tr(gradD);
    }
    else
    {
        correctNeoHookean(gradD);
    }
}


const Foam::volSymmTensorField& Foam::elasticStress::cauchyD() const
{
    return
        model_ == modelType::linearElastic
      ? sigmaDPtr_()
      : cauchyDPtr_();
}


Foam::tmp<Foam::volVectorField> Foam::elasticStress::divExplicit
(
    const volTensorField& gradD,
    const volScalarField& K,
    const bool compact
) const
{
    if (model_ == modelType::linearElastic)
    {
        const volSymmTensorField& sigmaD = sigmaDPtr_();
        return
            compact
          ? fvc::div(sigmaD - K*gradD, "div(sigmaD)")
          : fvc::div(sigmaD, "div(sigmaD)");
    }

    const volTensorField& PD = PDPtr_();
    return
        compact
      ? fvc::div(PD - K*gradD, "div(sigmaD)")
      : fvc::div(PD, "div(sigmaD)");
}


// ************************************************************************* //

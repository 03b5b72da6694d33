/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "hyperelasticLaw.H"
#include "fvc.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solidMaterialLaws::hyperelasticLaw::hyperelasticLaw
(
    const volVectorField& D,
    const volScalarField& mu,
    const volScalarField& lambda
)
:
    solidMaterialLaw(mu, lambda),
    PD_
    (
        IOobject
        (
            "PD",
            D.mesh().time().timeName(),
            D.mesh(),
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        D.mesh(),
        dimensionedTensor(mu.dimensions(), Zero)
    ),
    cauchyD_
    (
        IOobject
        (
            "cauchyD",
            D.mesh().time().timeName(),
            D.mesh(),
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        D.mesh(),
        dimensionedSymmTensor(mu.dimensions(), Zero)
    )
{}


// * * * * * * * * * * * * * * Private Functions * * * * * * * * * * * * * * //

// The law gives sigma; the equation Div P = 0 is fvc::div(P^T) (fvc::div(T)
// contracts T's first index, sum_f S_f & T_f), with
//     P^T = J F^-1 sigma,
// computed from sigma so that it is exactly P^T wherever it is evaluated.
// b - I and J - 1 are formed from H = gradD.T(), not from F: at the strains
// of a small load (1e-7) b - I = F F^T - I would keep only 9 digits, a noise
// in the stress above a D tolerance of 1e-10:
//     b - I = H + H^T + H H^T,   J - 1 = I1(H) + I2(H) + I3(H).
// Point by point: v1912's field products reuse a tmp operand's storage for
// the result, and a product such as inv(F) & sigma written as one field
// expression then reads components it has already overwritten.
bool Foam::solidMaterialLaws::hyperelasticLaw::pointStress
(
    const tensor& gradD,
    const scalar mu,
    const scalar lambda,
    symmTensor& sigma,
    tensor& PT,
    scalar& J
) const
{
    const tensor H(gradD.T());
    const scalar Jm1 = tr(H) + invariantII(H) + det(H);
    J = 1 + Jm1;
    if (J <= 0)
    {
        sigma = Zero;
        PT = Zero;
        return false;
    }
    sigma = cauchy(twoSymm(H) + symm(H & H.T()), Jm1, mu, lambda);
    PT = J*(inv(I + H) & sigma);
    return true;
}


// With J0 a cell's det(F) at the step's start and J now, the increment
// scaled by s gives about J0 + s (J - J0); above J0/2 while
// s < J0/(2 (J0 - J)) in every cell whose det(F) fell
Foam::scalar Foam::solidMaterialLaws::hyperelasticLaw::safeStepFraction() const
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


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::solidMaterialLaws::hyperelasticLaw::correct
(
    const volTensorField& gradD
)
{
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
           !pointStress
            (
                gradD[celli], mu_[celli], lambda_[celli],
                cauchyD_[celli], PD_[celli], J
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
        fvPatchSymmTensorField& pSigma = cauchyD_.boundaryFieldRef()[patchi];
        fvPatchTensorField& pPD = PD_.boundaryFieldRef()[patchi];
        const scalarField& pMu = mu_.boundaryField()[patchi];
        const scalarField& pLambda = lambda_.boundaryField()[patchi];

        forAll(pGradD, facei)
        {
            pointStress
            (
                pGradD[facei], pMu[facei], pLambda[facei],
                pSigma[facei], pPD[facei], J
            );
        }
    }
    cauchyD_.correctBoundaryConditions();
    PD_.correctBoundaryConditions();

    reduce(inverted, sumOp<label>());
    reduce(minJ, minOp<scalar>());
    if (inverted)
    {
        const scalar s = safeStepFraction();
        const scalar deltaT = gradD.mesh().time().deltaTValue();
        FatalErrorInFunction
            << "model " << type() << ": " << inverted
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


Foam::tmp<Foam::volVectorField>
Foam::solidMaterialLaws::hyperelasticLaw::divExplicit
(
    const volTensorField& gradD,
    const volScalarField& K,
    const bool compact
) const
{
    return
        compact
      ? fvc::div(PD_ - K*gradD, "div(sigmaD)")
      : fvc::div(PD_, "div(sigmaD)");
}


// ************************************************************************* //

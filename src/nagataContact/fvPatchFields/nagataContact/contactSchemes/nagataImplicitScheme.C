/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "nagataImplicitScheme.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(nagataImplicitScheme, 0);
    addToRunTimeSelectionTable
    (
        nagataContactScheme,
        nagataImplicitScheme,
        dictionary
    );
}

const Foam::scalar Foam::nagataImplicitScheme::slidingRelaxationFloor = 0.5;


namespace
{
    // A gap this large is "not found" (the gap of a face beyond the search
    // radius starts as GREAT)
    const Foam::scalar noGap = 0.5*Foam::GREAT;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::nagataImplicitScheme::relaxSlidingFriction
(
    const iteration& it,
    nagataFaceLaw& law,
    nagataRelaxation& relaxation
) const
{
    const scalarField& magSf = it.magSf;
    const scalar omega = relaxation.factor();
    vectorField& tT = law.tT;
    scalar dF = 0, F = 0;
    forAll(tT, i)
    {
        if (!law.held[i])
        {
            const vector tTOld(it.state.tractionT[i]/it.s.rho[i]);
            tT[i] = omega*tT[i] + (1 - omega)*tTOld;
            if (law.kAcross[i] > 0)
            {
                tT[i] = (law.slipDir[i] & tT[i])*law.slipDir[i];
            }
            dF += (mag(tT[i]) - mag(tTOld))*magSf[i];
        }
        F += mag(tT[i])*magSf[i];
    }
    relaxation.watch
    (
        dF, F, slidingRelaxationFloor*it.settings.relaxationFactor
    );
}


// A face held active by the hysteresis (gap >= 0) is kept where it is, not
// pulled onto the surface (no adhesion): a Robin condition of stiffness k
// anchored at its current position, under which it covers K/(K + k) of the
// way to where the body puts it per outer iteration.  Where that is back in
// contact, it would creep there, the slower the higher the penalty, until
// the creep's residual fell below the solver's tolerance with the face
// still off the surface and the normal force low.  The step it took since
// the last iteration, extrapolated by (K + k)/K, estimates its free gap;
// when that is negative the face is closing, and is put on the surface as a
// penetrating face is.  Not on a step's first iteration, where the step is
// the load's.
bool Foam::nagataImplicitScheme::closing
(
    const iteration& it,
    const label i,
    const scalar K
)
{
    const scalar g = it.gap[i];
    return
        g >= 0 && it.number > 1 && it.gapPrev[i] < noGap
     && g + (K + it.s.k[i])/K*(g - it.gapPrev[i]) < 0;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::vectorField> Foam::nagataImplicitScheme::apply
(
    const iteration& it,
    nagataFaceLaw& law,
    nagataRelaxation& relaxation,
    directionMixedFvPatchVectorField& pf
) const
{
    if (it.settings.frictional())
    {
        relaxSlidingFriction(it, law, relaxation);
    }
    const scalarField& deltaCoeffs = pf.patch().deltaCoeffs();
    const vectorField& m = it.m;
    forAll(it.gap, i)
    {
        if (!it.state.active[i])
        {
            pf.valueFraction()[i] = Zero;
            pf.refValue()[i] = it.D0[i];
            continue;
        }
        const scalar K = it.s.twoMuLambda[i]*deltaCoeffs[i];
        const scalar k = it.s.k[i], kt = it.s.kt[i], ka = law.kAcross[i];
        const scalar f = k/(k + K), ft = kt/(kt + K), fa = ka/(ka + K);
        const scalar gapTarget =
            closing(it, i, K) ? it.gap[i] : min(it.gap[i], scalar(0));
        // across the slip direction of a slipping face: held where it is
        const symmTensor across
        (
            symmTensor::I - sqr(m[i]) - sqr(law.slipDir[i])
        );
        pf.valueFraction()[i] =
            law.held[i]
          ? symmTensor(f*sqr(m[i]) + ft*(symmTensor::I - sqr(m[i])))
          : symmTensor(f*sqr(m[i]) + fa*across);
        pf.refValue()[i] =
            ((m[i] & it.D0[i]) - gapTarget)*m[i] + law.stickTarget[i]
          + (ka > 0 ? vector(across & it.D0[i]) : vector(Zero));
    }
    forAll(law.tT, i)
    {
        pf.refGrad()[i] =
            ((law.held[i] ? Zero : law.tT[i]) - it.S[i])/it.s.twoMuLambda[i];
    }
    return law.tN + law.tT;
}


// ************************************************************************* //

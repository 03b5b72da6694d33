/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "nagataExplicitScheme.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(nagataExplicitScheme, 0);
    addToRunTimeSelectionTable
    (
        nagataContactScheme,
        nagataExplicitScheme,
        dictionary
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::vectorField> Foam::nagataExplicitScheme::apply
(
    const iteration& it,
    nagataFaceLaw& law,
    nagataRelaxation& relaxation,
    directionMixedFvPatchVectorField& pf
) const
{
    const scalarField& deltaCoeffs = pf.patch().deltaCoeffs();
    const scalarField& magSf = it.magSf;
    const scalar rf0 = it.settings.relaxationFactor;
    const vectorField tOld(it.state.traction/it.s.rho);
    tmp<vectorField> tt(new vectorField(tOld.size(), Zero));
    vectorField& t = tt.ref();
    scalar dF = 0, F = 0;
    forAll(t, i)
    {
        const vector& m = it.m[i];
        if (!it.state.active[i] || magSqr(m) == 0)
        {
            t[i] = (1 - rf0)*tOld[i];
            F += mag(t[i] & m)*magSf[i];
            continue;
        }
        const scalar K = it.s.twoMuLambda[i]*deltaCoeffs[i];
        const ng_contact_law cl =
            {it.s.k[i], it.s.kt[i], it.settings.frictionCoeff};
        double tNew[3];
        if
        (
            ng_contact_relax_explicit
            (
                &cl, it.gap[i], m.cdata(), K, relaxation.factor(),
                tOld[i].cdata(), law.tT[i].cdata(), law.sticking[i], tNew
            ) != NG_OK
        )
        {
            FatalErrorInFunction
                << "nagataContact on patch " << pf.patch().name() << ": face "
                << i << " at " << pf.patch().Cf()[i] << " has no relaxed"
                << " traction: gap " << it.gap[i] << ", last traction "
                << tOld[i] << ", body stiffness " << K << " (not finite: the"
                << " displacement has diverged; lower relaxationFactor, see"
                << " the README's Troubleshooting)"
                << exit(FatalError);
        }
        t[i] = vector(tNew[0], tNew[1], tNew[2]);
        const scalar pOld = max(tOld[i] & m, scalar(0));
        const scalar p = t[i] & m;
        dF += (p - pOld)*magSf[i];
        F += p*magSf[i];
    }
    relaxation.watch(dF, F, 0);
    pf.valueFraction() = Zero;
    pf.refValue() = it.D0;
    pf.refGrad() = (t - it.S)/it.s.twoMuLambda;
    law.tN = (t & it.m)*it.m;
    law.tT = t - law.tN;
    return tt;
}


// ************************************************************************* //

/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "nagataFaceLaw.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::nagataFaceLaw::nagataFaceLaw
(
    const fvPatch& patch,
    nagataContactState& state,
    const scalarField& gap,
    const vectorField& m,
    const vectorField& pos,
    const vectorField& D0,
    const nagataStiffness& s,
    const scalar frictionCoeff,
    const septernion& motion
)
:
    tN(gap.size(), Zero),
    tT(gap.size(), Zero),
    sticking(gap.size(), false),
    held(gap.size(), false),
    stickTarget(gap.size(), Zero),
    slipDir(gap.size(), Zero),
    kAcross(gap.size(), 0)
{
    const bool frictional = frictionCoeff > 0;
    forAll(gap, i)
    {
        if (!state.active[i])
        {
            state.slipping[i] = 0;
            continue;
        }
        const ng_contact_law cl = {s.k[i], s.kt[i], frictionCoeff};
        const vector mt = motion.r().invTransform(m[i]);
        // no history, and no friction work, when frictionless
        const ng_contact_history hist =
            frictional
          ? history(state, i, motion, s.rho[i])
          : ng_contact_history();
        ng_contact_result res;
        const ng_status status = ng_contact_evaluate
        (
            &cl, gap[i], mt.cdata(), pos[i].cdata(),
            frictional ? &hist : nullptr, &res
        );
        if (status != NG_OK)
        {
            FatalErrorInFunction
                << "nagataContact on patch " << patch.name() << ": face " << i
                << " at " << patch.Cf()[i] << " has no contact traction: gap "
                << gap[i] << ", normal " << m[i] << ", body point " << pos[i]
                << ", penalty " << s.k[i] << " (not finite: the displacement"
                << " has diverged; lower penaltyScale or relaxationFactor,"
                << " see the README's Troubleshooting)"
                << exit(FatalError);
        }
        state.slipping[i] = res.slipping;
        store(i, res, m[i], D0[i], s.kt[i], frictional, motion);
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

ng_contact_history Foam::nagataFaceLaw::history
(
    const nagataContactState& state,
    const label i,
    const septernion& motion,
    const scalar rho
)
{
    ng_contact_history hist = {};
    const vector told =
        state.activeOld[i]
      ? motion.r().invTransform(state.tractionTOld[i]/rho)
      : Zero;
    for (direction c = 0; c < 3; ++c)
    {
        hist.traction_t[c] = told[c];
        hist.position[c] = state.positionOld[i][c];
    }
    hist.slipping = state.slipping[i];
    return hist;
}


// A sticking face is held at the core's stick target, D_t + stick_offset
void Foam::nagataFaceLaw::store
(
    const label i,
    const ng_contact_result& res,
    const vector& m,
    const vector& D0,
    const scalar kt,
    const bool frictional,
    const septernion& motion
)
{
    const auto global = [&motion](const double v[3])
    {
        return motion.r().transform(vector(v[0], v[1], v[2]));
    };
    tN[i] = res.pressure*m;
    tT[i] = global(res.traction_t);
    sticking[i] = res.active && !res.slipping;
    if (frictional && res.active && !res.slipping)
    {
        held[i] = true;
        stickTarget[i] = ((I - sqr(m)) & D0) + global(res.stick_offset);
    }
    else if (frictional && res.active && mag(tT[i]) > 0)
    {
        slipDir[i] = tT[i]/mag(tT[i]);
        kAcross[i] = kt*res.across_stiffness;
    }
}


// ************************************************************************* //

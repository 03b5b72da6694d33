/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "nagataContactState.H"
#include "dictionary.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::nagataContactState::nagataContactState(const label n)
:
    traction(n, Zero),
    tractionT(n, Zero),
    position(n, Zero),
    active(n),
    slipping(n, 0),
    tractionTOld(n, Zero),
    positionOld(n, Zero),
    activeOld(n, 0),
    gap(n, GREAT),
    positionKnown(false)
{}


Foam::nagataContactState::nagataContactState
(
    const nagataContactState& s,
    const fvPatchFieldMapper& m
)
:
    traction(s.traction, m),
    tractionT(s.tractionT, m),
    position(s.position, m),
    active(s.active, m),
    slipping(s.slipping, m),
    tractionTOld(s.tractionTOld, m),
    positionOld(s.positionOld, m),
    activeOld(s.activeOld, m),
    gap(s.gap, m),
    positionKnown(s.positionKnown),
    surfaceFingerprint(s.surfaceFingerprint)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::nagataContactState::read(const dictionary& dict, const label n)
{
    if (dict.found("contactTraction"))
    {
        traction = vectorField("contactTraction", dict, n);
        tractionT = vectorField("contactTangentialTraction", dict, n);
        active.set(scalarField("contactActive", dict, n));
    }
    if (dict.found("contactSlipping"))
    {
        slipping = labelField("contactSlipping", dict, n);
    }
    // the body points, once a run has computed them (decomposePar of the
    // initial field writes none)
    if (dict.found("contactPosition"))
    {
        position = vectorField("contactPosition", dict, n);
        positionKnown = true;
    }
    surfaceFingerprint =
        dict.getOrDefault<word>("contactSurfaceFingerprint", word::null);
}


void Foam::nagataContactState::commit()
{
    tractionTOld = tractionT;
    positionOld = position;
    activeOld = active.active();
}


void Foam::nagataContactState::autoMap(const fvPatchFieldMapper& m)
{
    traction.autoMap(m);
    tractionT.autoMap(m);
    position.autoMap(m);
    active.autoMap(m);
    slipping.autoMap(m);
    tractionTOld.autoMap(m);
    positionOld.autoMap(m);
    activeOld.autoMap(m);
    gap.autoMap(m);
}


void Foam::nagataContactState::rmap
(
    const nagataContactState& s,
    const labelList& addr
)
{
    traction.rmap(s.traction, addr);
    tractionT.rmap(s.tractionT, addr);
    position.rmap(s.position, addr);
    active.rmap(s.active, addr);
    slipping.rmap(s.slipping, addr);
    tractionTOld.rmap(s.tractionTOld, addr);
    positionOld.rmap(s.positionOld, addr);
    activeOld.rmap(s.activeOld, addr);
    gap.rmap(s.gap, addr);
}


void Foam::nagataContactState::write(Ostream& os, const bool frictional) const
{
    traction.writeEntry("contactTraction", os);
    tractionT.writeEntry("contactTangentialTraction", os);
    if (positionKnown)
    {
        position.writeEntry("contactPosition", os);
    }
    // 0 or 1 in a scalar field, the format of earlier runs
    scalarField activeFlags(active.active().size());
    forAll(activeFlags, i)
    {
        activeFlags[i] = active[i];
    }
    activeFlags.writeEntry("contactActive", os);
    if (!surfaceFingerprint.empty())
    {
        os.writeEntry("contactSurfaceFingerprint", surfaceFingerprint);
    }
    if (frictional)
    {
        slipping.writeEntry("contactSlipping", os);
    }
}


// ************************************************************************* //

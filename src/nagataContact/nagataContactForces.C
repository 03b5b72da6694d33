/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "nagataContactForces.H"
#include "nagataContactFvPatchVectorField.H"
#include "volFields.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(nagataContactForces, 0);
    addToRunTimeSelectionTable(functionObject, nagataContactForces, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::nagataContactForces::selectPatches()
{
    const volVectorField& D = lookupObject<volVectorField>(fieldName_);
    DynamicList<label> ids;
    forAll(D.boundaryField(), patchi)
    {
        const fvPatchVectorField& pf = D.boundaryField()[patchi];
        const bool isContact = isA<nagataContactFvPatchVectorField>(pf);
        const bool named =
            patchNames_.empty() ? isContact : patchNames_.match(pf.patch().name());
        if (named)
        {
            if (!isContact)
            {
                FatalErrorInFunction
                    << "function object " << name() << ": patch "
                    << pf.patch().name() << " of " << fieldName_
                    << " is of type " << pf.type() << ", not nagataContact"
                    << exit(FatalError);
            }
            ids.append(patchi);
        }
    }
    for (const wordRe& w : patchNames_)
    {
        bool found = false;
        for (const label patchi : ids)
        {
            found = found || w.match(mesh_.boundary()[patchi].name());
        }
        if (!found)
        {
            FatalErrorInFunction
                << "function object " << name() << ": keyword patches names "
                << w << ", which is no patch of the mesh; patches: "
                << mesh_.boundaryMesh().names() << exit(FatalError);
        }
    }
    patchIDs_ = ids;

    files_.clear();
    if (Pstream::master())
    {
        files_.setSize(patchIDs_.size());
        forAll(patchIDs_, i)
        {
            files_.set(i, createFile(mesh_.boundary()[patchIDs_[i]].name()));
            OFstream& os = files_[i];
            os  << "# Time Fx Fy Fz Fnx Fny Fnz Ftx Fty Ftz area maxPenetration"
                << " activePoints points newtonMean newtonMax failed" << endl;
        }
    }
}


void Foam::functionObjects::nagataContactForces::writeProfile
(
    const label patchi
) const
{
    const volVectorField& D = lookupObject<volVectorField>(fieldName_);
    const nagataContactFvPatchVectorField& bc =
        refCast<const nagataContactFvPatchVectorField>(D.boundaryField()[patchi]);
    const fvPatch& p = bc.patch();

    List<vectorField> Cf(Pstream::nProcs()), nf(Pstream::nProcs()),
        t(Pstream::nProcs());
    List<scalarField> gap(Pstream::nProcs()), act(Pstream::nProcs()),
        area(Pstream::nProcs());
    const label me = Pstream::myProcNo();
    Cf[me] = p.Cf() + bc;
    nf[me] = p.nf();
    t[me] = bc.traction();
    gap[me] = bc.gap();
    act[me] = bc.active();
    area[me] = p.magSf();
    Pstream::gatherList(Cf);
    Pstream::gatherList(nf);
    Pstream::gatherList(t);
    Pstream::gatherList(gap);
    Pstream::gatherList(act);
    Pstream::gatherList(area);
    if (!Pstream::master())
    {
        return;
    }
    const fileName dir(baseTimeDir());
    mkDir(dir);
    OFstream os(dir/(p.name() + "_faces.dat"));
    os  << "# x y z nx ny nz gap pressure tx ty tz active area" << nl;
    forAll(Cf, proci)
    {
        forAll(Cf[proci], i)
        {
            const vector& c = Cf[proci][i];
            const vector& n = nf[proci][i];
            const vector& tr = t[proci][i];
            os  << c.x() << ' ' << c.y() << ' ' << c.z() << ' '
                << n.x() << ' ' << n.y() << ' ' << n.z() << ' '
                << gap[proci][i] << ' ' << -(tr & n) << ' '
                << tr.x() << ' ' << tr.y() << ' ' << tr.z() << ' '
                << act[proci][i] << ' ' << area[proci][i] << nl;
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::nagataContactForces::nagataContactForces
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, typeName, dict),
    fieldName_("D"),
    writeFields_(false)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::nagataContactForces::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);
    fieldName_ = dict.getOrDefault<word>("field", "D");
    patchNames_ = dict.getOrDefault<wordRes>("patches", wordRes());
    writeFields_ = dict.getOrDefault<bool>("writeFields", false);
    patchIDs_.clear();
    files_.clear();
    return true;
}


bool Foam::functionObjects::nagataContactForces::execute()
{
    if (!foundObject<volVectorField>(fieldName_))
    {
        FatalErrorInFunction
            << "function object " << name() << ": no field " << fieldName_
            << exit(FatalError);
    }
    if (patchIDs_.empty() && files_.empty())
    {
        selectPatches();
    }
    const volVectorField& D = lookupObject<volVectorField>(fieldName_);
    forAll(patchIDs_, i)
    {
        const nagataContactFvPatchVectorField& bc =
            refCast<const nagataContactFvPatchVectorField>
            (
                D.boundaryField()[patchIDs_[i]]
            );
        nagataContactFvPatchVectorField::summary s = bc.contactSummary();
        s.reduce();
        if (Pstream::master())
        {
            const vector F(s.normalForce + s.tangentialForce);
            OFstream& os = files_[i];
            os.precision(10);
            os  << time_.value() << ' '
                << F.x() << ' ' << F.y() << ' ' << F.z() << ' '
                << s.normalForce.x() << ' ' << s.normalForce.y() << ' '
                << s.normalForce.z() << ' '
                << s.tangentialForce.x() << ' ' << s.tangentialForce.y() << ' '
                << s.tangentialForce.z() << ' '
                << s.area << ' ' << s.maxPenetration << ' '
                << s.activePoints << ' ' << s.points << ' '
                << (s.projected ? scalar(s.newtonSum)/s.projected : 0) << ' '
                << s.newtonMax << ' ' << s.failed << endl;
        }
    }
    return true;
}


bool Foam::functionObjects::nagataContactForces::write()
{
    if (writeFields_)
    {
        for (const label patchi : patchIDs_)
        {
            writeProfile(patchi);
        }
    }
    return true;
}


// ************************************************************************* //

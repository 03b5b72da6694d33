/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "nagataContactForces.H"
#include "nagataContactFvPatchVectorField.H"
#include "volFields.H"
#include "addToRunTimeSelectionTable.H"
#include "volPointInterpolation.H"
#include "ListListOps.H"
#include "triSurface.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(nagataContactForces, 0);
    addToRunTimeSelectionTable(functionObject, nagataContactForces, dictionary);
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// A patch field of every processor, in processor order, on the master
// (what the master's output files list); empty elsewhere
template<class Type>
Foam::Field<Type> gathered(const Foam::UList<Type>& local)
{
    using namespace Foam;
    List<Field<Type>> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = local;
    Pstream::gatherList(all);
    return ListListOps::combine<Field<Type>>(all, accessOp<Field<Type>>());
}

} // End anonymous namespace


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


const Foam::nagataContactFvPatchVectorField&
Foam::functionObjects::nagataContactForces::contactCondition
(
    const label patchi
) const
{
    return refCast<const nagataContactFvPatchVectorField>
    (
        lookupObject<volVectorField>(fieldName_).boundaryField()[patchi]
    );
}


void Foam::functionObjects::nagataContactForces::writeProfile
(
    const label patchi
) const
{
    const nagataContactFvPatchVectorField& bc = contactCondition(patchi);
    const fvPatch& p = bc.patch();

    const vectorField Cf(gathered(vectorField(p.Cf() + bc)));
    const vectorField nf(gathered(p.nf()()));
    const vectorField t(gathered(bc.traction()));
    const scalarField gap(gathered(bc.gap()));
    const scalarField act(gathered(bc.active()));
    const scalarField area(gathered(p.magSf()));
    if (!Pstream::master())
    {
        return;
    }
    const fileName dir(baseTimeDir());
    mkDir(dir);
    OFstream os(dir/(p.name() + "_faces.dat"));
    os  << "# x y z nx ny nz gap pressure tx ty tz active area" << nl;
    forAll(Cf, i)
    {
        const vector& c = Cf[i];
        const vector& n = nf[i];
        const vector& tr = t[i];
        os  << c.x() << ' ' << c.y() << ' ' << c.z() << ' '
            << n.x() << ' ' << n.y() << ' ' << n.z() << ' '
            << gap[i] << ' ' << -(tr & n) << ' '
            << tr.x() << ' ' << tr.y() << ' ' << tr.z() << ' '
            << act[i] << ' ' << area[i] << nl;
    }
}


// The moved tool: the refined smoothed surface through the tool's current
// placement.  The deformed patch: its points moved by D interpolated to the
// points, its faces with the contact fields; gathered over processors, the
// master writes both.
void Foam::functionObjects::nagataContactForces::writeVTK
(
    const label patchi
) const
{
    const nagataContactFvPatchVectorField& bc = contactCondition(patchi);
    const fvPatch& p = bc.patch();
    const word name(p.name());

    // the patch, deformed, and its fields
    const pointVectorField pointD
    (
        volPointInterpolation::New(mesh_).interpolate
        (
            lookupObject<volVectorField>(fieldName_)
        )
    );
    const labelList& meshPoints = p.patch().meshPoints();
    const vectorField n(p.nf());
    const scalar mu = bc.frictionCoeff();
    const scalarField pressure(-(bc.traction() & n));
    scalarField stick(p.size(), 0);
    forAll(stick, i)
    {
        const vector tt = bc.traction()[i] + pressure[i]*n[i];
        stick[i] =
            bc.active()[i] > 0.5 && mu > 0 && pressure[i] > 0
         && mag(tt) < (1 - 1e-6)*mu*pressure[i];
    }
    const pointField allPoints
    (
        gathered(pointField(p.patch().localPoints() + vectorField(pointD.primitiveField(), meshPoints)))
    );
    // faces numbered into allPoints: each processor's points follow the last's
    List<faceList> faces(Pstream::nProcs());
    labelList nPoints(Pstream::nProcs());
    faces[Pstream::myProcNo()] = p.patch().localFaces();
    nPoints[Pstream::myProcNo()] = p.patch().nPoints();
    Pstream::gatherList(faces);
    Pstream::gatherList(nPoints);
    const scalarField gap(gathered(bc.gap()));
    const scalarField allPressure(gathered(pressure));
    const scalarField active(gathered(bc.active()));
    const scalarField allStick(gathered(stick));
    const vectorField traction(gathered(bc.traction()));
    if (!Pstream::master())
    {
        return;
    }
    const fileName dir(baseTimeDir());
    mkDir(dir);

    // the tool
    triSurface tool(nagataRigidSurface::refined(bc.rigidSurface().surface(), vtkRefine_));
    const septernion placement(bc.toolTransformation());
    pointField moved(tool.points());
    for (point& x : moved)
    {
        x = placement.transformPoint(x);
    }
    tool.movePoints(moved);
    tool.write(dir/(name + "_tool.vtk"));

    // the patch
    label nFaces = 0, nEntries = 0;
    forAll(faces, proci)
    {
        nFaces += faces[proci].size();
        for (const face& f : faces[proci])
        {
            nEntries += f.size() + 1;
        }
    }
    OFstream os(dir/(name + "_contact.vtk"));
    os.precision(10);
    os  << "# vtk DataFile Version 2.0" << nl
        << "nagataContact patch " << name << " at t = " << time_.value() << nl
        << "ASCII" << nl << "DATASET POLYDATA" << nl
        << "POINTS " << allPoints.size() << " double" << nl;
    for (const point& x : allPoints)
    {
        os  << x.x() << ' ' << x.y() << ' ' << x.z() << nl;
    }
    os  << "POLYGONS " << nFaces << ' ' << nEntries << nl;
    label offset = 0;
    forAll(faces, proci)
    {
        for (const face& f : faces[proci])
        {
            os  << f.size();
            for (const label v : f)
            {
                os  << ' ' << v + offset;
            }
            os  << nl;
        }
        offset += nPoints[proci];
    }
    os  << "CELL_DATA " << nFaces << nl;
    const auto scalars = [&](const char* what, const scalarField& f)
    {
        os  << "SCALARS " << what << " double 1" << nl << "LOOKUP_TABLE default" << nl;
        for (const scalar x : f)
        {
            os  << x << nl;
        }
    };
    scalars("gap", gap);
    scalars("pressure", allPressure);
    scalars("active", active);
    scalars("stick", allStick);
    os  << "VECTORS traction double" << nl;
    for (const vector& t : traction)
    {
        os  << t.x() << ' ' << t.y() << ' ' << t.z() << nl;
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
    writeFields_(false),
    writeVTK_(false),
    vtkRefine_(4)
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
    writeVTK_ = dict.getOrDefault<bool>("writeVTK", false);
    vtkRefine_ = dict.getOrDefault<label>("vtkRefine", 4);
    if (vtkRefine_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "function object " << name() << ": keyword vtkRefine: "
            << vtkRefine_ << " must be at least 1" << nl << exit(FatalIOError);
    }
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
    forAll(patchIDs_, i)
    {
        const nagataContactFvPatchVectorField& bc = contactCondition(patchIDs_[i]);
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
    for (const label patchi : patchIDs_)
    {
        if (writeFields_)
        {
            writeProfile(patchi);
        }
        if (writeVTK_)
        {
            writeVTK(patchi);
        }
    }
    return true;
}


// ************************************************************************* //

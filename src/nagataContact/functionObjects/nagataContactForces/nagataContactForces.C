/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "nagataContactForces.H"
#include "nagataContactFvPatchVectorField.H"
#include "nagataKeywords.H"
#include "volFields.H"
#include "addToRunTimeSelectionTable.H"
#include "volPointInterpolation.H"
#include "ListListOps.H"
#include "triSurface.H"
#include "foamVtkSurfaceWriter.H"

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
    if (writeToFile())
    {
        files_.setSize(patchIDs_.size());
        forAll(patchIDs_, i)
        {
            files_.set(i, createFile(mesh_.boundary()[patchIDs_[i]].name()));
            writeFileHeader(files_[i]);
        }
    }
    const wordList names(mesh_.boundaryMesh().names());
    Info<< type() << ' ' << name() << ": patches "
        << flatOutput(UIndirectList<word>(names, patchIDs_))
        << ", moments about CofR " << CofR_ << endl;
}


void Foam::functionObjects::nagataContactForces::writeFileHeader
(
    Ostream& os
) const
{
    writeCommented(os, "Time");
    for
    (
        const char* column :
        {
            "Fx", "Fy", "Fz", "Fnx", "Fny", "Fnz", "Ftx", "Fty", "Ftz", "area",
            "maxPenetration", "activePoints", "points", "newtonMean",
            "newtonMax", "failed", "Mx", "My", "Mz"
        }
    )
    {
        writeTabbed(os, column);
    }
    os  << endl;
}


Foam::vector Foam::functionObjects::nagataContactForces::moment
(
    const nagataContactFvPatchVectorField& bc
) const
{
    const fvPatch& p = bc.patch();
    const vectorField r(p.Cf() + bc - CofR_);
    return gSum(r ^ (bc.traction()*p.magSf()));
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
    const labelField act(gathered(bc.active()));
    const scalarField area(gathered(p.magSf()));
    if (!Pstream::master())
    {
        return;
    }
    const fileName dir(baseTimeDir());
    mkDir(dir);
    OFstream os(dir/(p.name() + "_faces.dat"));
    initStream(os);
    writeCommented(os, "x");
    for
    (
        const char* column :
        {
            "y", "z", "nx", "ny", "nz", "gap", "pressure", "tx", "ty", "tz",
            "active", "area"
        }
    )
    {
        writeTabbed(os, column);
    }
    os  << nl;
    forAll(Cf, i)
    {
        const vector& c = Cf[i];
        const vector& n = nf[i];
        const vector& tr = t[i];
        os  << c.x() << tab << c.y() << tab << c.z() << tab
            << n.x() << tab << n.y() << tab << n.z() << tab
            << gap[i] << tab << -(tr & n) << tab
            << tr.x() << tab << tr.y() << tab << tr.z() << tab
            << act[i] << tab << area[i] << nl;
    }
}


// The moved tool: the refined smoothed surface through the tool's current
// placement, which every processor holds whole: the master writes it.  The
// deformed patch: its points moved by D interpolated to the points, its
// faces with the contact fields; vtk::surfaceWriter gathers the processors'
// pieces into one (without merging the points they share).
void Foam::functionObjects::nagataContactForces::writeVTK
(
    const label patchi
) const
{
    const nagataContactFvPatchVectorField& bc = contactCondition(patchi);
    const fvPatch& p = bc.patch();
    const word name(p.name());
    const fileName dir(baseTimeDir());

    // the patch, deformed, and its fields
    const pointVectorField pointD
    (
        volPointInterpolation::New(mesh_).interpolate
        (
            lookupObject<volVectorField>(fieldName_)
        )
    );
    const pointField points
    (
        p.patch().localPoints()
      + vectorField(pointD.primitiveField(), p.patch().meshPoints())
    );
    const vectorField n(p.nf());
    const scalar mu = bc.frictionCoeff();
    const scalarField pressure(-(bc.traction() & n));
    scalarField stick(p.size(), 0);
    forAll(stick, i)
    {
        const vector tt = bc.traction()[i] + pressure[i]*n[i];
        stick[i] =
            bc.active()[i] && mu > 0 && pressure[i] > 0
         && mag(tt) < (1 - 1e-6)*mu*pressure[i];
    }

    vtk::surfaceWriter writer
    (
        points,
        p.patch().localFaces(),
        vtk::formatType::LEGACY_ASCII,
        dir/(name + "_contact.vtk"),
        Pstream::parRun()
    );
    writer.beginFile
    (
        "nagataContact patch " + name + " at t = " + time_.timeName()
    );
    writer.writeGeometry();
    writer.beginCellData(5);
    writer.write("gap", bc.gap());
    writer.write("pressure", pressure);
    scalarField active(p.size());
    forAll(active, i)
    {
        active[i] = bc.active()[i];
    }
    writer.write("active", active);
    writer.write("stick", stick);
    writer.write("traction", bc.traction());
    writer.endCellData();
    writer.close();

    // the tool
    if (Pstream::master())
    {
        triSurface tool
        (
            nagataRigidSurface::refined(bc.rigidSurface().surface(), vtkRefine_)
        );
        const septernion placement(bc.toolTransformation());
        pointField moved(tool.points());
        for (point& x : moved)
        {
            x = placement.transformPoint(x);
        }
        tool.movePoints(moved);
        tool.write(dir/(name + "_tool.vtk"));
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
    writeFile(mesh_, name),
    fieldName_("D"),
    writeFields_(false),
    writeVTK_(false),
    vtkRefine_(4),
    CofR_(Zero)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::nagataContactForces::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);
    // the digits the .dat files always had, unless told
    if (!dict.found("writePrecision"))
    {
        writePrecision_ = max(writePrecision_, label(10));
    }
    fieldName_ = dict.getOrDefault<word>("field", "D");
    patchNames_ = dict.getOrDefault<wordRes>("patches", wordRes());
    writeFields_ = dict.getOrDefault<bool>("writeFields", false);
    writeVTK_ = dict.getOrDefault<bool>("writeVTK", false);
    vtkRefine_ = nagataKeywords::readLabel(dict, "vtkRefine", 4, 1, 64);
    CofR_ = dict.getOrDefault<point>("CofR", Zero);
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
        const vector M(moment(bc));
        if (i < files_.size() && files_.set(i))
        {
            const vector F(s.normalForce + s.tangentialForce);
            OFstream& os = files_[i];
            writeCurrentTime(os);
            for
            (
                const scalar x :
                {
                    F.x(), F.y(), F.z(),
                    s.normalForce.x(), s.normalForce.y(), s.normalForce.z(),
                    s.tangentialForce.x(), s.tangentialForce.y(),
                    s.tangentialForce.z(), s.area, s.maxPenetration
                }
            )
            {
                os  << tab << x;
            }
            os  << tab << s.activePoints << tab << s.points
                << tab << (s.projected ? scalar(s.newtonSum)/s.projected : 0)
                << tab << s.newtonMax << tab << s.failed
                << tab << M.x() << tab << M.y() << tab << M.z() << endl;
        }
    }
    return true;
}


bool Foam::functionObjects::nagataContactForces::end()
{
    for (const label patchi : patchIDs_)
    {
        contactCondition(patchi).printStepSummary();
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

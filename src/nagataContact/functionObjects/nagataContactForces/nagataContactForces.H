/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::nagataContactForces

Group
    grpForcesFunctionObjects

Description
    Contact force history of nagataContact patches: one row per time step in
    postProcessing/<name>/<startTime>/<patch>.dat, whitespace (tab)
    separated, first line a # comment naming the columns (writeFile's
    header, as the forces function object writes it):

        Time Fx Fy Fz Fnx Fny Fnz Ftx Fty Ftz area maxPenetration
        activePoints points newtonMean newtonMax failed Mx My Mz

    Forces in N (per mesh thickness in 2D): the contact traction the tool
    exerts on the body integrated over the patch; Fn and Ft its parts normal
    and tangential to the rigid surface; area the patch area in contact;
    maxPenetration >= 0.  M, in N m (per mesh thickness in 2D), the moment
    of the same traction about the point CofR, sum over the faces of
    (x - CofR) ^ t A with x the deformed face centre (in 2D the face centres
    lie mid-thickness, which is the lever arm of Mx and My).  The moment
    about any other point c is M - (c - CofR) ^ F.  Sums over processors,
    written by the master.

    With writeFields true, at every write time also
    postProcessing/<name>/<time>/<patch>_faces.dat: one row per face
    (x y z of the face centre, nx ny nz of the face, gap, pressure, traction
    tx ty tz, active, area), gathered over processors.

    With writeVTK true, at the function object's write times (writeControl;
    OpenFOAM's default is every time step), for ParaView, legacy VTK written
    by OpenFOAM's own writers: postProcessing/<name>/<time>/<patch>_tool.vtk
    (triSurface), the smoothed rigid surface where surfaceMotion has moved
    it, each patch sampled vtkRefine times per edge; and <patch>_contact.vtk
    (vtk::surfaceWriter, ASCII), the deformed contact patch with the face
    fields gap, pressure, traction, active and stick (1: sticking, 0: sliding
    or open) as CELL_DATA field arrays (float).

Usage
    \table
        Property    | Description                                | Required | Default
        type        | nagataContactForces                        | yes      |
        libs        | ("libnagataContact.so")                    | yes      |
        patches     | patch names or regular expressions         | no       | every nagataContact patch
        field       | the displacement field                     | no       | D
        writeFields | also write the per-face profile            | no       | false
        writeVTK    | also write the tool and the contact patch as VTK | no | false
        vtkRefine   | samples per tool triangle edge, 1 to 64    | no       | 4
        CofR        | the point the moment is taken about        | no       | (0 0 0)
        writePrecision | digits of the .dat files                | no       | 10 or controlDict's if more
        writeToFile | write the .dat files                       | no       | true
    \endtable

    CofR is a fixed point in the global frame: a tool's surfaceMotion has
    no centre the function object could follow in general (linearMotion has
    none); take the moment about a moving point c(t) as M - (c - CofR) ^ F.

    \verbatim
    contact
    {
        type     nagataContactForces;
        libs     ("libnagataContact.so");
        patches  (contactPatch);
        CofR     (0 0.05 0);          // optional: moment about this point
    }
    \endverbatim

SourceFiles
    nagataContactForces.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_nagataContactForces_H
#define functionObjects_nagataContactForces_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "OFstream.H"
#include "PtrList.H"
#include "point.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class nagataContactFvPatchVectorField;

namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                     Class nagataContactForces Declaration
\*---------------------------------------------------------------------------*/

class nagataContactForces
:
    public fvMeshFunctionObject,
    public writeFile
{
    // Private Data

        //- Displacement field name
        word fieldName_;

        //- The patch selection as given (empty: every nagataContact patch)
        wordRes patchNames_;

        //- Write the per-face profile at write times
        bool writeFields_;

        //- Write the moved tool and the contact patch as VTK at write times
        bool writeVTK_;

        //- Samples per tool triangle edge in the VTK output
        label vtkRefine_;

        //- The point the moment is taken about
        point CofR_;

        //- Selected patches
        labelList patchIDs_;

        //- One file per patch (master only, when writing to file)
        PtrList<OFstream> files_;


    // Private Member Functions

        //- Resolve the patch selection against the field's patches and
        //- open their files
        void selectPatches();

        //- The column names, the first line of a patch's file
        void writeFileHeader(Ostream& os) const;

        //- The moment of a patch's contact traction about CofR, summed over
        //- processors
        vector moment(const nagataContactFvPatchVectorField& bc) const;

        //- The (selected, checked) nagataContact condition of a patch
        const nagataContactFvPatchVectorField& contactCondition
        (
            const label patchi
        ) const;

        //- Write the per-face profile of one patch
        void writeProfile(const label patchi) const;

        //- Write the moved tool and the deformed patch of one patch as VTK
        void writeVTK(const label patchi) const;


public:

    //- Runtime type information
    TypeName("nagataContactForces");


    // Constructors

        nagataContactForces
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );

        nagataContactForces(const nagataContactForces&) = delete;
        void operator=(const nagataContactForces&) = delete;


    //- Destructor
    virtual ~nagataContactForces() = default;


    // Member Functions

        virtual bool read(const dictionary&);

        //- Append the row of this time step
        virtual bool execute();

        //- Per-face profile and VTK files at write times (writeFields,
        //- writeVTK true)
        virtual bool write();

        //- At the run's end: the last time step's summary line of each
        //- condition, which they print only when the next step begins
        virtual bool end();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //

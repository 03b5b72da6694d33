/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::nagataContactForces

Group
    grpForcesFunctionObjects

Description
    Contact force history of nagataContact patches: one row per time step in
    postProcessing/<name>/<startTime>/<patch>.dat, whitespace separated,
    first line a # comment naming the columns:

        Time Fx Fy Fz Fnx Fny Fnz Ftx Fty Ftz area maxPenetration
        activePoints points newtonMean newtonMax failed

    Forces in N (per mesh thickness in 2D): the contact traction the tool
    exerts on the body integrated over the patch; Fn and Ft its parts normal
    and tangential to the rigid surface; area the patch area in contact;
    maxPenetration >= 0.  Sums over processors, written by the master.

    With writeFields true, at every write time also
    postProcessing/<name>/<time>/<patch>_faces.dat: one row per face
    (x y z of the face centre, nx ny nz of the face, gap, pressure, traction
    tx ty tz, active, area), gathered over processors.

    With writeVTK true, at the function object's write times (writeControl;
    OpenFOAM's default is every time step), for ParaView (legacy VTK):
    postProcessing/<name>/<time>/<patch>_tool.vtk, the smoothed rigid surface
    where surfaceMotion has moved it, each patch sampled vtkRefine times per
    edge; and <patch>_contact.vtk, the deformed contact patch with the face
    fields gap, pressure, traction, active and stick (1: sticking, 0: sliding
    or open).

Usage
    \table
        Property    | Description                                | Required | Default
        type        | nagataContactForces                        | yes      |
        libs        | ("libnagataContact.so")                    | yes      |
        patches     | patch names or regular expressions         | no       | every nagataContact patch
        field       | the displacement field                     | no       | D
        writeFields | also write the per-face profile            | no       | false
        writeVTK    | also write the tool and the contact patch as VTK | no | false
        vtkRefine   | samples per tool triangle edge, >= 1       | no       | 4
    \endtable

    \verbatim
    contact
    {
        type     nagataContactForces;
        libs     ("libnagataContact.so");
        patches  (contactPatch);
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

        //- Selected patches
        labelList patchIDs_;

        //- One file per patch (master only)
        PtrList<OFstream> files_;


    // Private Member Functions

        //- Resolve the patch selection against the field's patches
        void selectPatches();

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
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //

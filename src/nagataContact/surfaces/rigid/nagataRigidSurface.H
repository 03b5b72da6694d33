/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Class
    Foam::nagataRigidSurface

Description
    A rigid tool surface read once from constant/triSurface (STL and VTP by
    nagataStlReader and nagataVtpReader, other formats such as OBJ and VTK
    by OpenFOAM's triSurface reader) and built by the nagata core
    (libnagata).  Held in the Time registry under a name
    made of the file and the build settings, so that every patch naming the
    same file with the same settings shares one surface in memory.

    Also the OpenFOAM <-> C adapter for surfaces and build settings: reading
    and checking the keywords surfaceModel, pointNormals, featureAngle and
    flipNormals, with errors that name the keyword, the value and the
    allowed values.

Usage
    The keywords, in the dictionary of the boundary condition or utility:
    \table
        Property     | Description                               | Required | Default
        surface      | surface file in constant/triSurface       | yes      |
        surfaceModel | arc, nagata or flat                       | no       | arc
        pointNormals | jet, angle, equal, area, max, fit or file | no       | jet
        featureAngle | crease angle [deg], in [0,180]            | no       | 60
        flipNormals  | reverse the side the gap is positive on   | no       | false
        surfaceTransform | placement of the file (below)         | no       | none
    \endtable

    surfaceTransform { scale s; rotation { axis a; angle deg; origin o; }
    translate t; }, every entry optional: the file's points become
    R (s x - o) + o + t once, as read (R the right-handed turn by angle
    degrees about a), and its normals (pointNormals file) R n.  The
    fingerprint a restart checks is of the placed tool.

Note
    surfaceModel: arc (the default), cubic Bezier triangles whose edges
    follow circular arcs, with Nagata's guarded edge where the normals fit
    no smooth curve (a CAD corner below the feature angle); nagata, the
    paper's quadratic Nagata patches; flat, the triangles themselves.  A
    surface extruded along one direction (a 2D tool: every triangle has two
    corners at one profile point, or is an end cap) gets its profile swept
    exactly in either curved model, whichever diagonal split its quads; the
    log line says so.

    pointNormals: jet, an osculating jet fitted to the neighbours (order 4
    on irregular meshes); angle, area and max, the face normals weighted by
    the corner angle, the face area and Max's sin(a)/(|e1||e2|); equal,
    their plain mean (the paper); fit, a quadratic fit of the neighbours;
    file, the file's own normals (OBJ vn, VTK NORMALS, VTP Normals).  Except
    with file, edges whose face normals differ by more than featureAngle are
    creases, and each side of a crease has its own normals.

SourceFiles
    nagataRigidSurface.C

\*---------------------------------------------------------------------------*/

#ifndef nagataRigidSurface_H
#define nagataRigidSurface_H

#include "regIOobject.H"
#include "dictionary.H"
#include "fileName.H"
#include "pointField.H"
#include "Enum.H"
#include "Switch.H"

#include "nagata/nagata.h"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class Time;
class triSurface;

/*---------------------------------------------------------------------------*\
                      Class nagataRigidSurface Declaration
\*---------------------------------------------------------------------------*/

class nagataRigidSurface
:
    public regIOobject
{
    // Private Data

        //- The file read, with its path
        fileName file_;

        //- The built surface (owned)
        ng_surface* surface_;

        //- 64-bit FNV-1a hash of the points and triangles read: "fnv" and
        //- 16 hex digits
        word fingerprint_;


public:

    //- Runtime type information
    TypeName("nagataRigidSurface");


    // Constructors

        //- Read file and build with config; errors name dict's keywords
        nagataRigidSurface
        (
            const IOobject& io,
            const fileName& file,
            const ng_surface_config& config,
            const dictionary& dict
        );

        //- No copy
        nagataRigidSurface(const nagataRigidSurface&) = delete;


    //- Destructor
    virtual ~nagataRigidSurface();


    // Static Functions

        //- The build settings from dict (keywords above), checked
        static ng_surface_config readConfig(const dictionary& dict);

        //- The placement of the file's geometry, surfaceTransform:
        //- x' = R (scale x - origin) + origin + translate
        struct placement
        {
            scalar scale = 1;
            tensor R = tensor::I;
            point origin = Zero;
            vector translate = Zero;
        };

        //- dict's surfaceTransform (identity without it), checked
        static placement readPlacement(const dictionary& dict);

        //- points placed by p
        static pointField placed(const pointField& points, const placement& p);

        //- The surfaceModel and pointNormals words
        static const Enum<ng_surface_model> surfaceModelNames;
        static const Enum<ng_normal_weighting> pointNormalsNames;

        //- The surfaceModel words, in the order of ng_surface_model
        static const wordList& modelNames();

        //- The keywords readConfig reads, with surface, into dict
        static void writeConfig
        (
            dictionary& dict,
            const fileName& surface,
            const ng_surface_config& config
        );

        //- The shared surface of dict's "surface" file and settings:
        //- found in, or added to, the registry of runTime
        static const nagataRigidSurface& New
        (
            const Time& runTime,
            const dictionary& dict
        );

        //- Read a surface file: STL (any case of the extension) in double
        //- precision by nagataStlReader, VTP by nagataVtpReader, other
        //- formats by OpenFOAM's triSurface reader; for every format,
        //- points closer than 1e-8 of the size are merged and zero-area and
        //- duplicate triangles dropped, each with a warning; a missing,
        //- empty or unreadable file stops with a FatalIOError naming it
        //- (dict gives the context)
        static triSurface readFile
        (
            const fileName& file,
            const dictionary& dict
        );

        //- Build the core's surface from tri (read from file), placed by
        //- dict's surfaceTransform (points, and the file's normals turned
        //- by its rotation): triangles
        //- oriented against their neighbours are flipped with a warning;
        //- any other defect stops with a FatalIOError naming the file, the
        //- defect and the item (index and position)
        static ng_surface* build
        (
            const triSurface& tri,
            const fileName& file,
            const ng_surface_config& config,
            const dictionary& dict,
            ng_surface_info& info
        );

        //- The smoothed surface sampled n times along each triangle edge:
        //- n^2 flat triangles per patch; grid point (i, j), j <= i, of
        //- triangle t is point t(n+1)(n+2)/2 + i(i+1)/2 + j, at the local
        //- coordinates (i/n, j/n)
        static triSurface refined(const ng_surface* surf, const label n);

    // Member Functions

        //- The core's surface
        const ng_surface* surface() const
        {
            return surface_;
        }

        //- The file it was read from
        const fileName& file() const
        {
            return file_;
        }

        //- The hash of the geometry read (points and triangles, as the
        //- file gives them): another file or a changed one differs
        const word& fingerprint() const
        {
            return fingerprint_;
        }

        //- A length scale of the surface (mean edge length)
        scalar lengthScale() const
        {
            return ng_surface_length_scale(surface_);
        }

        //- Nothing to write
        virtual bool writeData(Ostream&) const
        {
            return true;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //

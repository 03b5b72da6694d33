/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Namespace
    Foam::nagataFileNormals

Description
    The vertex normals a surface file carries, for pointNormals file: OBJ
    vertex normals (vn, referenced by the faces' v//vn or v/vt/vn corners),
    legacy ASCII VTK point data (NORMALS, or a 3-component FIELD array
    named Normals) and VTK XML PolyData point data (.vtp: the Normals
    array, nagataVtpReader).  They are matched to the surface's points by their exact
    coordinates, so the reader's numbering and the merging of points do not
    matter.

    Errors (FatalIOError naming the file and the keyword): a format that
    carries no normals, a file without normals, a count that differs from
    the points, a point without a normal, a zero or non-finite normal.  A
    point given different normals by different faces (an OBJ crease) takes
    the first, with one warning.

SourceFiles
    nagataFileNormals.C

\*---------------------------------------------------------------------------*/

#ifndef nagataFileNormals_H
#define nagataFileNormals_H

#include "triSurface.H"
#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace nagataFileNormals
{

//- The unit normal at every point of tri, read from file
vectorField read
(
    const fileName& file,
    const triSurface& tri,
    const dictionary& dict
);

} // End namespace nagataFileNormals
} // End namespace Foam

#endif

// ************************************************************************* //

/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Namespace
    Foam::nagataObjReader

Description
    Reads Wavefront OBJ surfaces (.obj, any case) in double precision: the
    vertices (v), the vertex normals (vn) the face corners name (v//vn,
    v/vt/vn), the faces (f, polygons split into triangles as fans; negative
    indices count back from the last vertex), one region per group or
    object (g, o).  Texture coordinates, lines, smoothing groups and
    materials are skipped.  OpenFOAM's reader stopped the solver with a
    floating-point exception in readDouble on a 'nan' coordinate, naming
    no file.

    Every error is a FatalIOError naming the file and the line: a non-finite
    or missing coordinate, a face of fewer than three corners, an index that
    is no number, zero, or names a vertex or normal not defined before it.

SourceFiles
    nagataObjReader.C

\*---------------------------------------------------------------------------*/

#ifndef nagataObjReader_H
#define nagataObjReader_H

#include "triSurface.H"
#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace nagataObjReader
{

//- What an OBJ file holds
struct surface
{
    pointField points;
    List<labelledTri> triangles;
    //- per point, the normal its first face corner names; empty when no
    //  corner names one (points no corner gives a normal get zero)
    vectorField normals;
    //- points whose corners name different normals (an OBJ crease)
    label nConflicting = 0;
};

//- Whether file's extension is .obj (any case)
bool isObj(const fileName& file);

//- Read file (dict gives the error context)
surface read(const fileName& file, const dictionary& dict);

} // End namespace nagataObjReader
} // End namespace Foam

#endif

// ************************************************************************* //

/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Namespace
    Foam::nagataStlReader

Description
    Reads STL surfaces, ASCII or binary, whatever the case of the extension
    (.stl, .STL, .stlb), with the coordinates in double precision.
    OpenFOAM's reader stores ASCII STL points as float: a plane at y = 1.1 m
    is then 2.4e-8 m off, which a 10 um press turns into a 0.24% force
    error.  Points with the same three coordinates are merged; each
    "solid" of an ASCII file is a region.

    Checks what OpenFOAM's reader could not report: a binary file shorter
    than its header announces, binary bytes in an ASCII file, non-finite
    coordinates, a syntax error (with its line).  Every error is a
    FatalIOError naming the file.

SourceFiles
    nagataStlReader.C

\*---------------------------------------------------------------------------*/

#ifndef nagataStlReader_H
#define nagataStlReader_H

#include "triSurface.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace nagataStlReader
{

//- Whether file's extension is an STL one (any case)
bool isStl(const fileName& file);

//- Read file (dict gives the error context)
triSurface read(const fileName& file, const dictionary& dict);

} // End namespace nagataStlReader
} // End namespace Foam

#endif

// ************************************************************************* //

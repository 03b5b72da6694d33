/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Namespace
    Foam::nagataVtpReader

Description
    Reads VTK XML PolyData (.vtp), as ParaView and OpenFOAM write it, which
    OpenFOAM v1912's triSurface does not read: the points (in double
    precision whatever their type), the polygons (split into triangles as
    fans) and, when there is one, the 3-component point array named Normals
    (or the one PointData's Normals attribute names).

    Data formats: ascii, binary (base64 inline) and appended (raw or
    base64), each uncompressed or compressed with vtkZLibDataCompressor;
    header_type UInt32 or UInt64; LittleEndian.  Every error (not a
    PolyData, big-endian data, another compressor, a truncated array, an
    index out of range) is a FatalIOError naming the file.

SourceFiles
    nagataVtpReader.C

\*---------------------------------------------------------------------------*/

#ifndef nagataVtpReader_H
#define nagataVtpReader_H

#include "triSurface.H"
#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace nagataVtpReader
{

//- What a .vtp file holds
struct surface
{
    pointField points;
    List<labelledTri> triangles;
    vectorField normals;        //- empty when the file has none
};

//- Whether file's extension is .vtp (any case)
bool isVtp(const fileName& file);

//- Read file (dict gives the error context)
surface read(const fileName& file, const dictionary& dict);

} // End namespace nagataVtpReader
} // End namespace Foam

#endif

// ************************************************************************* //

/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Class
    Foam::nagataBodySurface

Description
    Where the body's boundary really is: the offsets from a patch's deformed
    face centres to the body's smoothed surface above them (the nagata
    core's body.h: exact on spheres, cylinders and arcs where the point
    normals are; they are on regular and graded meshes, while skewed meshes
    of other shapes leave a few per cent of the sagitta), so that the gap is
    measured there, not at face centres inside it by the chord's sagitta.

Note
    Point normals are Max-weighted sums of the face normals, summed over
    processors; points on the patch's open edges (edges of one face, over
    all processors) get the arc correction of the core, its outline
    directions and equations summed over processors too, so that every
    decomposition gives the serial normals.  A corner whose point normal is more than
    half the feature angle off its face's keeps the face's own normal (a
    crease of the body stays sharp).

    The patch's topology (corner lists, open points) is set up once; the
    offsets and the samples near the corners are recomputed for each
    deformed state.

SourceFiles
    nagataBodySurface.C

\*---------------------------------------------------------------------------*/

#ifndef nagataBodySurface_H
#define nagataBodySurface_H

#include "fvPatch.H"
#include "vectorField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class nagataBodySurface
{
    // Private Data

        const fvPatch& patch_;

        //- Corner lists of the patch's local faces (the core's layout)
        List<int32_t> faceStart_;
        List<int32_t> facePoints_;

        //- Points on an open edge of the patch (over all processors)
        List<unsigned char> open_;


    // Private Member Functions

        //- Fatal error naming the patch unless status is NG_OK
        void check(const int status) const;

        //- Unit point normals of the deformed patch, over all processors,
        //- corrected at the open points
        tmp<vectorField> pointNormals(const pointField& deformedPoints) const;


public:

    // Constructors

        explicit nagataBodySurface(const fvPatch& patch);


    // Member Functions

        //- Offsets of the true face centres from the face centres of the
        //- patch whose local points are at deformedPoints; featureAngle in
        //- degrees.  Fatal error naming the patch on a non-finite point.
        tmp<vectorField> offsets
        (
            const pointField& deformedPoints,
            const scalar featureAngle
        ) const;

        //- Points of the smoothed surface near each face's corners
        //- (ng_body_face_samples), face by face in the order of the
        //- corners, for the deformed points and the faces' smoothed
        //- centres (surfaceCentres)
        tmp<pointField> samples
        (
            const pointField& deformedPoints,
            const pointField& surfaceCentres,
            const scalar featureAngle
        ) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //

/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "nagataBodySurface.H"
#include "fvMesh.H"
#include "syncTools.H"

extern "C"
{
#include "nagata/body.h"
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::nagataBodySurface::nagataBodySurface(const fvPatch& patch)
:
    patch_(patch)
{
    const polyPatch& pp = patch.patch();
    const faceList& faces = pp.localFaces();
    faceStart_.setSize(faces.size() + 1);
    label n = 0;
    forAll(faces, facei)
    {
        faceStart_[facei] = n;
        n += faces[facei].size();
    }
    faceStart_[faces.size()] = n;
    facePoints_.setSize(n);
    n = 0;
    for (const face& f : faces)
    {
        for (const label p : f)
        {
            facePoints_[n++] = p;
        }
    }

    // An edge is open when it has one patch face over all processors
    const polyMesh& mesh = patch.boundaryMesh().mesh();
    const labelList& meshEdges = pp.meshEdges();
    labelList edgeFaces(mesh.nEdges(), 0);
    forAll(meshEdges, edgei)
    {
        edgeFaces[meshEdges[edgei]] = pp.edgeFaces()[edgei].size();
    }
    syncTools::syncEdgeList(mesh, edgeFaces, plusEqOp<label>(), label(0));
    labelList open(pp.nPoints(), 0);
    forAll(meshEdges, edgei)
    {
        if (edgeFaces[meshEdges[edgei]] == 1)
        {
            const edge& e = pp.edges()[edgei];
            open[e.first()] = open[e.second()] = 1;
        }
    }
    // and a point is open when any processor holds an open edge at it (a
    // processor may hold only its faces between two open edges)
    syncTools::syncPointList(mesh, pp.meshPoints(), open, maxEqOp<label>(), label(0));
    open_.setSize(open.size());
    forAll(open, pointi)
    {
        open_[pointi] = open[pointi];
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

namespace
{

ng_body_faces bodyFaces
(
    const Foam::pointField& points,
    const Foam::List<int32_t>& faceStart,
    const Foam::List<int32_t>& facePoints
)
{
    static_assert(sizeof(Foam::vector) == 3*sizeof(double), "vector layout");
    return
    {
        size_t(points.size()), points.cdata()->cdata(),
        size_t(faceStart.size() - 1), faceStart.cdata(), facePoints.cdata()
    };
}

} // End anonymous namespace


void Foam::nagataBodySurface::check(const int status) const
{
    if (status != NG_OK)
    {
        FatalErrorInFunction
            << "patch " << patch_.name() << ": the body's deformed boundary: "
            << ng_strerror(ng_status(status)) << exit(FatalError);
    }
}


Foam::tmp<Foam::vectorField> Foam::nagataBodySurface::pointNormals
(
    const pointField& deformedPoints
) const
{
    const polyMesh& mesh = patch_.boundaryMesh().mesh();
    const labelList& meshPoints = patch_.patch().meshPoints();
    const ng_body_faces body = bodyFaces(deformedPoints, faceStart_, facePoints_);

    tmp<vectorField> tnormals(new vectorField(deformedPoints.size()));
    vectorField& normals = tnormals.ref();
    check(ng_body_normal_sums(&body, normals.data()->data()));
    syncTools::syncPointList(mesh, meshPoints, normals, plusEqOp<vector>(), vector::zero);
    long bad = -1;
    if (ng_body_normalise(size_t(normals.size()), normals.data()->data(), &bad) != NG_OK)
    {
        FatalErrorInFunction
            << "patch " << patch_.name() << ": the body's deformed boundary"
            << " has no normal at point " << deformedPoints[bad] << " (its"
            << " faces' normals cancel: the patch is folded onto itself)"
            << exit(FatalError);
    }

    // The outline's directions and the open points' arc correction, its
    // equations (m00 m01 m11 | r0 r1 and the anchors inside the patch),
    // each summed over processors
    vectorField outline(normals.size());
    check
    (
        ng_body_outline_directions
        (
            &body, normals.cdata()->cdata(), open_.cdata(), outline.data()->data()
        )
    );
    syncTools::syncPointList(mesh, meshPoints, outline, plusEqOp<vector>(), vector::zero);
    List<scalar> equations(NG_BODY_OPEN_TERMS*normals.size());
    vectorField m(normals.size()), r(normals.size());
    for (int sweep = 0; sweep < NG_BODY_OPEN_SWEEPS; ++sweep)
    {
        equations = 0;
        check
        (
            ng_body_open_equations
            (
                &body, normals.cdata()->cdata(), open_.cdata(),
                outline.cdata()->cdata(), equations.data()
            )
        );
        forAll(m, i)
        {
            const scalar* e = &equations[NG_BODY_OPEN_TERMS*i];
            m[i] = vector(e[0], e[1], e[2]);
            r[i] = vector(e[3], e[4], e[5]);
        }
        syncTools::syncPointList(mesh, meshPoints, m, plusEqOp<vector>(), vector::zero);
        syncTools::syncPointList(mesh, meshPoints, r, plusEqOp<vector>(), vector::zero);
        forAll(m, i)
        {
            scalar* e = &equations[NG_BODY_OPEN_TERMS*i];
            for (direction c = 0; c < 3; ++c)
            {
                e[c] = m[i][c];
                e[3 + c] = r[i][c];
            }
        }
        ng_body_open_tilt
        (
            size_t(normals.size()), equations.cdata(), open_.cdata(),
            outline.cdata()->cdata(), normals.data()->data()
        );
    }
    return tnormals;
}


Foam::tmp<Foam::vectorField> Foam::nagataBodySurface::offsets
(
    const pointField& deformedPoints,
    const scalar featureAngle
) const
{
    const ng_body_faces body = bodyFaces(deformedPoints, faceStart_, facePoints_);
    const vectorField normals(pointNormals(deformedPoints));

    tmp<vectorField> toffsets(new vectorField(patch_.size()));
    vectorField& off = toffsets.ref();
    check
    (
        ng_body_surface_offsets
        (
            &body, normals.cdata()->cdata(), featureAngle,
            off.data()->data()
        )
    );

    // The core offsets from the corner mean; OpenFOAM's face centre is the
    // area-weighted centroid, which differs from it on faces that are not
    // parallelograms
    const faceList& faces = patch_.patch().localFaces();
    forAll(faces, facei)
    {
        const face& f = faces[facei];
        vector mean(Zero);
        for (const label p : f)
        {
            mean += deformedPoints[p];
        }
        off[facei] += mean/f.size() - f.centre(deformedPoints);
    }
    return toffsets;
}


Foam::tmp<Foam::pointField> Foam::nagataBodySurface::samples
(
    const pointField& deformedPoints,
    const pointField& surfaceCentres,
    const scalar featureAngle
) const
{
    const ng_body_faces body = bodyFaces(deformedPoints, faceStart_, facePoints_);
    const vectorField normals(pointNormals(deformedPoints));
    tmp<pointField> tsamples(new pointField(facePoints_.size()));
    check
    (
        ng_body_face_samples
        (
            &body, normals.cdata()->cdata(), featureAngle,
            surfaceCentres.cdata()->cdata(), tsamples.ref().data()->data()
        )
    );
    return tsamples;
}


// ************************************************************************* //

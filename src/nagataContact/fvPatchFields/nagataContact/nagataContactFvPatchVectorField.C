/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "nagataContactFvPatchVectorField.H"
#include "nagataSolverFields.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"
#include "pointFields.H"
#include "volPointInterpolation.H"
#include "syncTools.H"
#include "Time.H"
#include "boundBox.H"

#include <chrono>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// The automatic search radius: this many of the patch's largest face
// size (undeformed), and at least this many of the surface's mean edges
const Foam::scalar radiusFaceSizes = 5;
const Foam::scalar radiusSurfaceEdges = 2;

} // End anonymous namespace


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::nagataContactFvPatchVectorField::summary::reduce()
{
    Foam::reduce(normalForce, sumOp<vector>());
    Foam::reduce(tangentialForce, sumOp<vector>());
    Foam::reduce(area, sumOp<scalar>());
    Foam::reduce(maxPenetration, maxOp<scalar>());
    Foam::reduce(activePoints, sumOp<label>());
    Foam::reduce(points, sumOp<label>());
    Foam::reduce(newtonSum, sumOp<label>());
    Foam::reduce(newtonMax, maxOp<label>());
    Foam::reduce(projected, sumOp<label>());
    Foam::reduce(failed, sumOp<label>());
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::nagataContactFvPatchVectorField::readSettings(const dictionary& dict)
{
    scheme_ = nagataContactScheme::New(dict);
    settings_.read
    (
        dict, patch().name(), scheme_->type(),
        scheme_->defaultRelaxationFactor()
    );
    searchRadius_ = settings_.searchRadius;
    relaxation_.reset(settings_.relaxationFactor);
    if (!settings_.surfaceMotion.empty())
    {
        motion_ = solidBodyMotionFunction::New
        (
            settings_.surfaceMotion,
            db().time()
        );
    }
}


const Foam::nagataRigidSurface&
Foam::nagataContactFvPatchVectorField::surface() const
{
    if (!surface_)
    {
        surface_ = &nagataRigidSurface::New(db().time(), settings_.surfaceDict());
    }
    return *surface_;
}


// The body points in the tool's frame are the deformed face centres
// whatever is evaluated, as anchorAtFaces takes them: the surface offsets
// are constant within a time step, so the slip is the same, and a restart
// needs no offsets to re-anchor
void Foam::nagataContactFvPatchVectorField::project
(
    scalarField& gap,
    vectorField& normal,
    vectorField& position,
    const scalar radius
)
{
    const bool atPoints =
        settings_.evaluateAt == nagataContactSettings::evaluation::points;
    const bool mean =
        settings_.evaluateAt == nagataContactSettings::evaluation::surfaceMean;
    pointField x(atPoints ? deformedPatchPoints() : bodyFacePoints());
    boolList exact(exactPoints(atPoints));
    // the face of each evaluation point (-1 for patch points): the
    // centres, then with surfaceMean the samples, face by face
    labelList pointFace(x.size(), -1);
    if (!atPoints)
    {
        pointFace = identity(size());
    }
    if (mean)
    {
        // the samples of the faces near the tool are exact (a lower bound
        // in a mean is no bound)
        const pointField centres(x);
        const boolList near(nearFaces(centres, exact));
        x.append(faceSamplePoints(centres, near));
        exact.setSize(x.size());
        pointFace.setSize(x.size());
        label i = size();
        const faceList& faces = patch().patch().localFaces();
        forAll(faces, facei)
        {
            exact[facei] = near[facei];
            for (label k = 0; k < faces[facei].size(); ++k, ++i)
            {
                pointFace[i] = facei;
                exact[i] = near[facei];
            }
        }
    }
    scalarField g(x.size(), radius);
    vectorField m(x.size(), Zero);
    projectPoints(x, exact, pointFace, radius, g, m);

    const septernion motion = toolTransformation();
    const vectorField deformedCf(patch().Cf() + *this);
    forAll(position, i)
    {
        position[i] = motion.invTransformPoint(deformedCf[i]);
    }
    if (atPoints)
    {
        pointsToFaces(x, deformedCf, g, m, gap, normal);
    }
    else if (mean)
    {
        faceMeanGaps(SubField<vector>(x, size()), g, m, gap, normal);
    }
    else
    {
        gap = g;
        normal = m;
    }
}


// A face is near the tool unless its centre's last gap, less the distance
// the centre has moved since (in the tool's frame), exceeds twice its
// largest corner distance: the gap is a distance, so within that of the
// centre every point of the face has a positive gap, and so has the mean
Foam::boolList Foam::nagataContactFvPatchVectorField::nearFaces
(
    const pointField& centres,
    const boolList& exact
) const
{
    const septernion motion = toolTransformation();
    const faceList& faces = patch().patch().localFaces();
    const pointField& points = patch().patch().localPoints();
    const pointField& Cf = patch().Cf();
    boolList near(faces.size(), true);
    if (debug || lazy_.gap.size() < faces.size())
    {
        return near;
    }
    forAll(faces, facei)
    {
        scalar reach = 0;
        for (const label p : faces[facei])
        {
            reach = max(reach, mag(points[p] - Cf[facei]));
        }
        const point inTool = motion.invTransformPoint(centres[facei]);
        const scalar bound =
            lazy_.gap[facei] - mag(inTool - lazy_.position[facei]);
        near[facei] = exact[facei] || !(bound > 2*reach);
    }
    return near;
}


// The samples near each face's corners on the body's smoothed surface, face
// by face; a face far from the tool keeps its centre for each (its lazy
// bound keeps them from being projected), and with no face near on any
// processor no point is interpolated
Foam::tmp<Foam::pointField>
Foam::nagataContactFvPatchVectorField::faceSamplePoints
(
    const pointField& centres,
    const boolList& near
) const
{
    const faceList& faces = patch().patch().localFaces();
    tmp<pointField> tsamples(new pointField(0));
    pointField& samples = tsamples.ref();
    if (returnReduce(findIndex(near, true) >= 0, orOp<bool>()))
    {
        samples = bodySurface().samples
        (
            patchDeformedPoints(), centres,
            ng_surface_get_config(surface().surface())->feature_angle
        );
    }
    else
    {
        label n = 0;
        for (const face& f : faces)
        {
            n += f.size();
        }
        samples.setSize(n);
    }
    label sample = 0;
    forAll(faces, facei)
    {
        for (label k = 0; k < faces[facei].size(); ++k, ++sample)
        {
            if (!near[facei])
            {
                samples[sample] = centres[facei];
            }
        }
    }
    return tsamples;
}


// evaluateAt surfaceMean: the gap g at the face centres xf (the first
// size()) and at the samples near the corners (the rest, face by face),
// averaged over each face by ng_contact_face_gap (the normals are the
// centres'); the fan's areas from the undeformed face moved to xf
void Foam::nagataContactFvPatchVectorField::faceMeanGaps
(
    const UList<point>& xf,
    const scalarField& g,
    const vectorField& m,
    scalarField& gap,
    vectorField& normal
) const
{
    const faceList& faces = patch().patch().localFaces();
    const pointField& points = patch().patch().localPoints();
    label sample = faces.size();
    std::vector<double> corners, sampleGaps;
    forAll(faces, facei)
    {
        const face& f = faces[facei];
        corners.resize(3*f.size());
        sampleGaps.resize(f.size());
        const vector shift = xf[facei] - patch().Cf()[facei];
        forAll(f, k)
        {
            for (direction d = 0; d < 3; ++d)
            {
                corners[3*k + d] = points[f[k]][d] + shift[d];
            }
            sampleGaps[k] = g[sample++];
        }
        const double centre[3] = {xf[facei].x(), xf[facei].y(), xf[facei].z()};
        double meanGap;
        if
        (
            ng_contact_face_gap
            (
                f.size(),
                reinterpret_cast<const double (*)[3]>(corners.data()),
                centre, g[facei], sampleGaps.data(), &meanGap
            ) != NG_OK
        )
        {
            FatalErrorInFunction
                << "nagataContact on patch " << patch().name() << ": face "
                << facei << " has a non-finite gap (at its centre "
                << g[facei] << "): the solution has diverged"
                << exit(FatalError);
        }
        gap[facei] = meanGap;
        normal[facei] = m[facei];
    }
}


// A point the core finds no patch for within radius keeps gap = radius
// (open); one whose Newton iteration ran out is used, counted as failed.
// Only the points near the tool are projected: a point that was at gap
// g0 > 0 when last projected and has since moved by s (in the tool's frame)
// is at least g0 - s from the surface, so while that bound is positive it
// is open whatever its exact gap, and unless exact says otherwise
// (a face in contact or with traction left: the schemes use its gap and
// normal) it keeps the bound and its last normal.  With the debug switch
// (DebugSwitches { nagataContact 1; }) every point is projected.
void Foam::nagataContactFvPatchVectorField::projectPoints
(
    const pointField& x,
    const boolList& exact,
    const labelList& pointFace,
    const scalar radius,
    scalarField& g,
    vectorField& m
)
{
    const ng_surface* surf = surface().surface();
    const septernion motion = toolTransformation();
    const bool open = openTool();
    const vectorField nf(open ? patch().nf() : tmp<vectorField>(new vectorField()));
    if (warmPatch_.size() != x.size())
    {
        warmPatch_.setSize(x.size(), -1);
        lazy_.position.setSize(x.size(), Zero);
        lazy_.gap.setSize(x.size(), -1);
        lazy_.normal.setSize(x.size(), Zero);
        lazy_.side.setSize(x.size(), 0);
    }
    lazy_.face = pointFace;
    summary_.projected = 0;
    summary_.newtonSum = 0;
    summary_.newtonMax = 0;
    summary_.failed = 0;
    label offEdge = 0;
    forAll(x, i)
    {
        const point inTool = motion.invTransformPoint(x[i]);
        const scalar bound = lazy_.gap[i] - mag(inTool - lazy_.position[i]);
        if (!exact[i] && bound > 0 && !debug)
        {
            g[i] = bound;
            m[i] = motion.r().transform(lazy_.normal[i]);
            continue;
        }
        lazy_.position[i] = inTool;
        lazy_.gap[i] = radius;
        lazy_.normal[i] = Zero;
        ng_projection pr;
        const ng_status st = ng_project_point
        (
            surf, inTool.cdata(), radius, warmPatch_[i], nullptr, &pr
        );
        if (st == NG_NOT_FOUND)
        {
            continue;
        }
        ++summary_.projected;
        summary_.newtonSum += pr.iterations;
        summary_.newtonMax = max(summary_.newtonMax, label(pr.iterations));
        if (st != NG_OK)
        {
            ++summary_.failed;
            if (st != NG_ERR_MAXITER)
            {
                lazy_.gap[i] = -1;      // projected again next time
                continue;
            }
        }
        warmPatch_[i] = pr.patch;
        offEdge += pr.beyond_boundary && pr.distance < 0.2*radius;
        scalar gap = pr.gap;
        vector normal(pr.normal[0], pr.normal[1], pr.normal[2]);
        if (open && pointFace[i] >= 0 && !pr.beyond_boundary)
        {
            label& side = lazy_.side[i];
            if (side == 0)
            {
                const label facei = pointFace[i];
                side = sheetSide
                (
                    nf[facei], 2/patch().deltaCoeffs()[facei], gap,
                    motion.r().transform(normal)
                );
            }
            gap *= side;
            normal *= side;
        }
        g[i] = gap;
        lazy_.gap[i] = gap;
        lazy_.normal[i] = normal;
        m[i] = motion.r().transform(normal);
    }
    step_.offEdge = max(step_.offEdge, offEdge);
}


// Open: an edge of one triangle where the body can reach, which in a 2D
// case is within the slab (a tube extruded across it, its ends open beyond
// the slab, is closed to the body); taken where the tool stands at the
// first call
bool Foam::nagataContactFvPatchVectorField::openTool() const
{
    if (open_ >= 0)
    {
        return open_;
    }
    const ng_surface* s = surface().surface();
    open_ = 0;
    if (ng_surface_get_info(s)->n_boundary_edges == 0)
    {
        return open_;
    }
    const polyMesh& mesh = patch().boundaryMesh().mesh();
    label d = -1;
    for (direction k = 0; k < 3; ++k)
    {
        d = mesh.solutionD()[k] < 0 ? k : d;
    }
    const septernion motion = toolTransformation();
    const boundBox& slab = mesh.bounds();
    const scalar tol = 1e-9*max(mag(slab.span()), SMALL);
    for (size_t t = 0; t < ng_surface_n_triangles(s) && !open_; ++t)
    {
        ng_index idx[3];
        ng_surface_triangle(s, ng_index(t), idx);
        for (int k = 0; k < 3 && !open_; ++k)
        {
            if (ng_surface_neighbour(s, ng_index(t), k, nullptr) >= 0)
            {
                continue;
            }
            if (d < 0)
            {
                open_ = 1;
                break;
            }
            const double* a = ng_surface_point(s, idx[k]);
            const double* b = ng_surface_point(s, idx[(k + 1) % 3]);
            const scalar za = motion.transformPoint(point(a[0], a[1], a[2]))[d];
            const scalar zb = motion.transformPoint(point(b[0], b[1], b[2]))[d];
            const bool below = za < slab.min()[d] - tol && zb < slab.min()[d] - tol;
            const bool above = za > slab.max()[d] + tol && zb > slab.max()[d] + tol;
            open_ = !below && !above;
        }
    }
    return open_;
}


// An open tool (a sheet, or a part of a skin) has no inside: a point behind
// it has not gone through it, it is on the other side, and contact is with
// the side the point is on.  A face is on the side its normals face (+1)
// when its outward normal looks at them (n_f.m <= -1/2, as when it meets
// the tool from there, overlapping already or not); on the other (-1) when
// it looks the same way within a cell of the tool (it presses on the back,
// or has just passed the sheet doing so); otherwise (beside a sheet, far on
// either side) on the side its gap says.  Taken at a point's first
// projection and again at each time step's for faces not in contact then;
// points beyond the open boundary are never in contact and take no side
Foam::label Foam::nagataContactFvPatchVectorField::sheetSide
(
    const vector& faceNormal,
    const scalar h,
    const scalar gap,
    const vector& m
)
{
    const scalar c = m & faceNormal;
    if (c <= -0.5)
    {
        return 1;
    }
    if (c >= 0.5 && mag(gap) < h)
    {
        return -1;
    }
    return gap < 0 ? -1 : 1;
}


Foam::boolList Foam::nagataContactFvPatchVectorField::exactPoints
(
    const bool atPoints
) const
{
    boolList faceExact(size());
    forAll(faceExact, i)
    {
        faceExact[i] = state_.active[i] || magSqr(state_.traction[i]) > 0;
    }
    if (!atPoints)
    {
        return faceExact;
    }
    const labelListList& pointFaces = patch().patch().pointFaces();
    boolList pointExact(pointFaces.size(), false);
    forAll(pointFaces, pi)
    {
        for (const label facei : pointFaces[pi])
        {
            pointExact[pi] = pointExact[pi] || faceExact[facei];
        }
    }
    return pointExact;
}


void Foam::nagataContactFvPatchVectorField::pointsToFaces
(
    const pointField& x,
    const pointField& xf,
    const scalarField& g,
    const vectorField& m,
    scalarField& gap,
    vectorField& normal
) const
{
    const faceList& faces = patch().patch().localFaces();
    forAll(faces, facei)
    {
        const face& f = faces[facei];
        scalar wsum = 0, gsum = 0;
        vector msum(Zero);
        forAll(f, k)
        {
            const scalar w = 1/max(mag(x[f[k]] - xf[facei]), VSMALL);
            wsum += w;
            gsum += w*g[f[k]];
            msum += w*m[f[k]];
        }
        gap[facei] = gsum/wsum;
        normal[facei] = msum/max(mag(msum), VSMALL);
    }
}


Foam::tmp<Foam::pointField>
Foam::nagataContactFvPatchVectorField::deformedPatchPoints() const
{
    const volVectorField& D =
        db().lookupObject<volVectorField>(internalField().name());
    tmp<pointVectorField> tpointD =
        volPointInterpolation::New(D.mesh()).interpolate(D);
    return
        patch().patch().localPoints()
      + tpointD().boundaryField()[patch().index()].patchInternalField();
}


const Foam::nagataBodySurface&
Foam::nagataContactFvPatchVectorField::bodySurface() const
{
    if (!body_)
    {
        body_.reset(new nagataBodySurface(patch()));
    }
    return *body_;
}


// D at the patch points as volPointInterpolation takes a boundary point's
// (the inverse-distance mean of the boundary face values around it, summed
// over processors), from this patch's faces only: at the points inside the
// patch it is volPointInterpolation's, at its outline it leaves out the
// neighbouring patches' faces, and it interpolates no other point of the
// mesh, which on every outer iteration would cost more than the contact
Foam::tmp<Foam::pointField>
Foam::nagataContactFvPatchVectorField::patchDeformedPoints() const
{
    const pointField& points = patch().patch().localPoints();
    const labelListList& pointFaces = patch().patch().pointFaces();
    const vectorField& Cf = patch().Cf();
    vectorField sum(points.size(), Zero);
    scalarField weights(points.size(), 0);
    forAll(pointFaces, pi)
    {
        for (const label facei : pointFaces[pi])
        {
            const scalar w = 1/mag(points[pi] - Cf[facei]);
            sum[pi] += w*(*this)[facei];
            weights[pi] += w;
        }
    }
    const polyMesh& mesh = patch().boundaryMesh().mesh();
    const labelList& meshPoints = patch().patch().meshPoints();
    syncTools::syncPointList(mesh, meshPoints, sum, plusEqOp<vector>(), vector::zero);
    syncTools::syncPointList(mesh, meshPoints, weights, plusEqOp<scalar>(), scalar(0));
    return points + sum/weights;
}


Foam::tmp<Foam::vectorField>
Foam::nagataContactFvPatchVectorField::surfaceOffsets() const
{
    // the body's creases by the tool's featureAngle
    return bodySurface().offsets
    (
        deformedPatchPoints(),
        ng_surface_get_config(surface().surface())->feature_angle
    );
}


Foam::tmp<Foam::pointField>
Foam::nagataContactFvPatchVectorField::bodyFacePoints()
{
    tmp<pointField> tx(new pointField(patch().Cf() + *this));
    if
    (
        settings_.evaluateAt != nagataContactSettings::evaluation::surface
     && settings_.evaluateAt != nagataContactSettings::evaluation::surfaceMean
    )
    {
        return tx;
    }
    // Once per time step, from the state the step starts from: offsets
    // that follow the outer iterations feed the body's shape back into its
    // own gap, which keeps a body dragged with friction from converging.
    // After a restart the written ones: recomputed from D as written (to the
    // write precision), the round-off of the shape of a large displacement
    // moves the gaps, and the restart would not repeat the uninterrupted run
    const label timeIndex = db().time().timeIndex();
    if (offsetTimeIndex_ != timeIndex || surfaceOffset_.size() != size())
    {
        offsetTimeIndex_ = timeIndex;
        if (offsetsPending_ && surfaceOffset_.size() == size())
        {
            offsetsPending_ = false;
        }
        else
        {
            surfaceOffset_ = surfaceOffsets();
        }
    }
    tx.ref() += surfaceOffset_;
    return tx;
}


void Foam::nagataContactFvPatchVectorField::printStepSummary() const
{
    if (step_.timeIndex < 0 || step_.printedIndex == step_.timeIndex)
    {
        return;
    }
    step_.printedIndex = step_.timeIndex;
    summary s = summary_;
    s.reduce();
    warnOffEdge(returnReduce(step_.offEdge, sumOp<label>()));
    Info<< "nagataContact " << patch().name() << ": active "
        << s.activePoints << "/" << s.points
        << ", max penetration " << s.maxPenetration
        << ", Fn " << mag(s.normalForce) << ", Ft " << mag(s.tangentialForce)
        << ", Newton mean "
        << (s.projected ? scalar(s.newtonSum)/s.projected : 0)
        << " max " << s.newtonMax << ", failed " << s.failed
        << ", condition " << returnReduce(step_.seconds, maxOp<scalar>())
        << " s";
    if (scheme_->relaxes(settings_))
    {
        Info<< ", relaxation " << relaxation_.factor();
    }
    Info<< endl;
}


void Foam::nagataContactFvPatchVectorField::beginTimeStep()
{
    warnForceUnsettled();
    step_.iterations = 0;
    step_.forceChange = 0;
    step_.forceChangeBefore = 0;
    printStepSummary();
    step_.seconds = 0;
    step_.offEdge = 0;
    // the sides of an open tool are taken again for faces not in contact
    forAll(lazy_.side, i)
    {
        if (lazy_.face[i] >= 0 && !state_.active[lazy_.face[i]])
        {
            lazy_.side[i] = 0;
        }
    }
    state_.commit();
    relaxation_.reset(settings_.relaxationFactor);
    step_.timeIndex = db().time().timeIndex();
    step_.timeName = db().time().timeName();
}


void Foam::nagataContactFvPatchVectorField::trackForce()
{
    const vector F = returnReduce
    (
        summary_.normalForce + summary_.tangentialForce, sumOp<vector>()
    );
    step_.forceChangeBefore = step_.forceChange;
    step_.forceChange = mag(F - step_.force);
    step_.force = F;
}


// The outer iterations converge about geometrically near the end: with the
// force's last changes d1 (the latest) and d0 before it, the ratio
// r = d1/d0 and the changes still to come sum to d1 r/(1 - r).  From the
// step's third iteration on (the first change is the load's); a ratio of
// 1 or more (not contracting) counts as the last change itself, an under-
// estimate
void Foam::nagataContactFvPatchVectorField::warnForceUnsettled() const
{
    const scalar F = mag(step_.force);
    if (step_.forceWarned || step_.iterations < 3 || F <= VSMALL)
    {
        return;
    }
    const scalar d1 = step_.forceChange, d0 = step_.forceChangeBefore;
    const scalar r = d0 > 0 ? d1/d0 : 1;
    const scalar remaining = r < 1 ? d1*r/(1 - r) : d1;
    if (remaining > settings_.forceTolerance*F)
    {
        step_.forceWarned = true;
        WarningInFunction
            << "nagataContact " << patch().name() << ": time step t = "
            << step_.timeName << " stopped after " << step_.iterations
            << " outer iterations with the contact force " << F
            << " N still changing by " << d1/F << " of it per iteration"
            << " (an estimated " << remaining/F << " from converged, above"
            << " forceTolerance " << settings_.forceTolerance << "): lower"
            << " stressAnalysis D, or use finiteStrainDisplacementFoam's"
            << " solutionAlgorithm anderson. Not repeated for later steps"
            << endl;
    }
}


// OpenFOAM v1912 keeps every solve of a time step in the mesh's
// solverPerformance dictionary and re-reads and re-writes the whole list on
// every solve (data::setSolverPerformance): quadratic in the outer
// iterations per time step, most of the run time of a contact case with
// many outer iterations (README, "Where the time goes").  Dropping the
// field's entry before each solve leaves the latest solve only, at no cost
// (keeping the first solve as well would mean parsing the list each time).
void Foam::nagataContactFvPatchVectorField::trimSolverPerformance() const
{
    const fvMesh& mesh = patch().boundaryMesh().mesh();
    const_cast<dictionary&>(mesh.solverPerformanceDict()).remove
    (
        internalField().name()
    );
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::nagataContactFvPatchVectorField::nagataContactFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    directionMixedFvPatchVectorField(p, iF),
    state_(p.size()),
    relaxation_(settings_.relaxationFactor),
    searchRadius_(-1),
    offsetTimeIndex_(-1),
    offsetsPending_(false),
    surfaceChecked_(false)
{
    refValue() = Zero;
    refGrad() = Zero;
    valueFraction() = Zero;
}


Foam::nagataContactFvPatchVectorField::nagataContactFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    nagataContactFvPatchVectorField(p, iF)
{
    readSettings(dict);
    const label n = p.size();
    state_.read(dict, n);
    if (dict.found("contactSurfaceOffset"))
    {
        surfaceOffset_ = vectorField("contactSurfaceOffset", dict, n);
        offsetsPending_ = true;
    }
    if (dict.found("value"))
    {
        fvPatchVectorField::operator=(vectorField("value", dict, n));
        if (state_.positionKnown && settings_.frictional())
        {
            // the body points as evaluate() places them, from the written
            // value: then the first iteration after a restart sees them
            // exactly where they are anchored (zero slip, as in the
            // uninterrupted run), not off by the written precision, which
            // the stiff k_t would turn into a spurious traction.  At t = 0
            // (a decomposed initial field) the tool is at rest and its
            // motion is not asked (v1912's motion tables read and write
            // out of bounds at t = 0: it corrupted a body point on 2 ranks)
            anchorAtFaces(db().time().value() == 0);
        }
    }
    else
    {
        fvPatchVectorField::operator=(patchInternalField());
    }
    if (!state_.positionKnown && settings_.frictional())
    {
        // a run's start: the body points in the tool's frame as the tool
        // stands now, at the start time; taken at the first iteration
        // instead, the tool would already be where the first step moves it,
        // and that step's slip against it would read zero.  At t = 0 the
        // motion functions (which integrate from 0) are the identity, and
        // v1912's table integration over the empty interval (0, 0) writes
        // out of bounds: not asked then
        anchorAtFaces(db().time().value() == 0);
        state_.positionOld = state_.position;
        state_.positionKnown = true;
    }
    // The coefficients of the last iteration, when written: the solver's
    // first gradient after a restart (its boundary snGrad) then equals the
    // uninterrupted run's, and so does every iteration after it
    if (dict.found("refValue"))
    {
        refValue() = vectorField("refValue", dict, n);
        refGrad() = vectorField("refGradient", dict, n);
        valueFraction() = symmTensorField("valueFraction", dict, n);
    }
    else
    {
        refValue() = *this;
    }
}


Foam::nagataContactFvPatchVectorField::nagataContactFvPatchVectorField
(
    const nagataContactFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    directionMixedFvPatchVectorField(ptf, p, iF, mapper),
    settings_(ptf.settings_),
    scheme_(ptf.scheme_.valid() ? ptf.scheme_->clone() : nullptr),
    motion_(ptf.motion_.valid() ? ptf.motion_->clone() : nullptr),
    state_(ptf.state_, mapper),
    relaxation_(ptf.relaxation_),
    searchRadius_(ptf.searchRadius_),
    offsetTimeIndex_(-1),
    offsetsPending_(ptf.offsetsPending_),
    surfaceChecked_(ptf.surfaceChecked_),
    step_(ptf.step_)
{
    relaxation_.forget();
    // written offsets not used yet (decomposePar, reconstructPar) travel
    // with the faces; others are recomputed for the new patch
    if (offsetsPending_)
    {
        surfaceOffset_ = vectorField(ptf.surfaceOffset_, mapper);
    }
}


Foam::nagataContactFvPatchVectorField::nagataContactFvPatchVectorField
(
    const nagataContactFvPatchVectorField& ptf
)
:
    nagataContactFvPatchVectorField(ptf, ptf.internalField())
{}


Foam::nagataContactFvPatchVectorField::nagataContactFvPatchVectorField
(
    const nagataContactFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    directionMixedFvPatchVectorField(ptf, iF),
    settings_(ptf.settings_),
    scheme_(ptf.scheme_.valid() ? ptf.scheme_->clone() : nullptr),
    motion_(ptf.motion_.valid() ? ptf.motion_->clone() : nullptr),
    state_(ptf.state_),
    relaxation_(ptf.relaxation_),
    searchRadius_(ptf.searchRadius_),
    surfaceOffset_(ptf.surfaceOffset_),
    offsetTimeIndex_(-1),
    offsetsPending_(ptf.offsetsPending_),
    surfaceChecked_(ptf.surfaceChecked_),
    warmPatch_(ptf.warmPatch_),
    lazy_(ptf.lazy_),
    step_(ptf.step_),
    summary_(ptf.summary_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::nagataContactFvPatchVectorField::autoMap(const fvPatchFieldMapper& m)
{
    directionMixedFvPatchVectorField::autoMap(m);
    body_.clear();              // the patch's topology changed: set up anew
    if (offsetsPending_)
    {
        surfaceOffset_.autoMap(m);
    }
    else
    {
        surfaceOffset_.clear();
    }
    state_.autoMap(m);
    relaxation_.forget();
    warmPatch_.clear();
    lazy_ = lazyProjection();
}


void Foam::nagataContactFvPatchVectorField::rmap
(
    const fvPatchVectorField& ptf,
    const labelList& addr
)
{
    directionMixedFvPatchVectorField::rmap(ptf, addr);
    body_.clear();
    const nagataContactFvPatchVectorField& t =
        refCast<const nagataContactFvPatchVectorField>(ptf);
    if (t.offsetsPending_)
    {
        surfaceOffset_.setSize(size(), Zero);
        surfaceOffset_.rmap(t.surfaceOffset_, addr);
        offsetsPending_ = true;
    }
    state_.rmap(t.state_, addr);
    relaxation_.forget();
    warmPatch_.clear();
    lazy_ = lazyProjection();
}


// One outer iteration, as the data flows: the solver's material and
// explicit traction, the gaps, the active set, the contact law (the core's),
// the scheme's coefficients, the summary
void Foam::nagataContactFvPatchVectorField::updateCoeffs()
{
    if (updated())
    {
        return;
    }
    const auto started = std::chrono::steady_clock::now();
    if (settings_.trimSolverPerformance)
    {
        trimSolverPerformance();
    }
    if (db().time().timeIndex() != step_.timeIndex)
    {
        beginTimeStep();
    }
    warnLastIteration();
    if (!surfaceChecked_)
    {
        checkSurfaceFingerprint();
        checkTwoDimensionalTool();
    }
    const solidMaterial& material = nagataSolverFields::check(*this);
    const nagataStiffness s(nagataSolverFields::stiffness(patch(), settings_, material));
    const vectorField S(material.explicitTraction(*this));

    const vectorField D0(*this);
    const scalar radius = searchRadius();
    scalarField gap(size(), radius);
    vectorField m(size(), Zero);
    vectorField pos(state_.position);
    project(gap, m, pos, radius);
    if (!state_.positionKnown)
    {
        // the first iteration of a run without a written contactPosition:
        // the body points where the run starts
        state_.position = pos;
        state_.positionOld = pos;
        state_.positionKnown = true;
    }
    const scalarField gapPrev(state_.gap);
    state_.gap = gap;
    warnStartingSide(gap, m, s.h);
    const labelField activeBefore(state_.active.active());
    const labelField slippingBefore(state_.slipping);
    const scalar relaxationBefore = relaxation_.factor();
    state_.active.update
    (
        gap, s.h, settings_.releaseTolerance, settings_.releaseIterations
    );

    nagataFaceLaw law
    (
        patch(), state_, gap, m, pos, D0, s, settings_.frictionCoeff,
        toolTransformation()
    );
    state_.position = pos;
    const nagataContactScheme::iteration it
    {
        settings_, state_, patch().magSf(), gap, gapPrev, m, D0, S, s,
        step_.iterations
    };
    state_.traction = s.rho*scheme_->apply(it, law, relaxation_, *this);
    state_.tractionT = s.rho*law.tT;
    switched_ =
        activeBefore != state_.active.active()
     || slippingBefore != state_.slipping
     || relaxationBefore != relaxation_.factor();
    record(gap, law, s);
    trackForce();

    step_.seconds += std::chrono::duration<scalar>
    (
        std::chrono::steady_clock::now() - started
    ).count();
    directionMixedFvPatchVectorField::updateCoeffs();
}


// The solver's last allowed outer iteration of this step: D has not
// converged before it, so the contact may not have settled
void Foam::nagataContactFvPatchVectorField::warnLastIteration()
{
    const label nCorr =
        patch().boundaryMesh().mesh().solutionDict()
       .subOrEmptyDict("stressAnalysis").getOrDefault<label>("nCorrectors", -1);
    if (++step_.iterations == nCorr && nCorr > 1)
    {
        WarningInFunction
            << "nagataContact " << patch().name() << ": time step t = "
            << db().time().value() << " reached the last of the " << nCorr
            << " outer iterations stressAnalysis nCorrectors allows without D"
            << " converging: the contact may not have settled. Lower"
            << " penaltyScale, raise nCorrectors, or see the README's"
            << " Troubleshooting" << endl;
    }
}


// Automatic, once: 5 face sizes (undeformed) or 2 surface edges
Foam::scalar Foam::nagataContactFvPatchVectorField::searchRadius()
{
    if (searchRadius_ <= 0)
    {
        scalar faceSize = 0;
        const pointField& pts = patch().patch().localPoints();
        for (const face& f : patch().patch().localFaces())
        {
            faceSize = max(faceSize, boundBox(pts, f, false).mag());
        }
        reduce(faceSize, maxOp<scalar>());  // one radius on every processor
        searchRadius_ = max
        (
            radiusFaceSizes*faceSize,
            radiusSurfaceEdges*surface().lengthScale()
        );
        Info<< "nagataContact " << patch().name() << ": search radius "
            << searchRadius_ << " (the larger of " << radiusFaceSizes
            << " face sizes, " << radiusFaceSizes*faceSize << ", and "
            << radiusSurfaceEdges << " surface edges, "
            << radiusSurfaceEdges*surface().lengthScale() << ")" << endl;
    }
    return searchRadius_;
}


// Where faces start against the tool, from the tool's normal m at each
// face's foot and the face's own outward normal nf.  Facing the tool from
// its front, m.nf < 0.  m.nf > 0 means the face sees the tool's back:
// - most faces within a cell of the surface do (touching or just in): the
//   tool's normals face away from the body, and flipNormals is the cure
//   (untold, a tool just touching gave zero force: penetration read as a
//   gap); an open tool never does, its sides are told apart (sheetSide);
// - faces more than a cell deep do: the tool starts past its middle, and
//   the contact would push them out through its far side (a block's top
//   wrapped over a cylinder), which flipping does not cure: an error;
// - faces more than a cell deep on the front side are a deep start, whose
//   first step carries the penalty times that depth.
// (The old test, most penetrating faces deeper than a cell, said flip
// normals for all of them.)
void Foam::nagataContactFvPatchVectorField::warnStartingSide
(
    const scalarField& gap,
    const vectorField& toolNormal,
    const scalarField& h
)
{
    if (step_.warned)
    {
        return;
    }
    step_.warned = true;
    const vectorField nf(patch().nf());
    const scalar radius = searchRadius();
    label near = 0, nearBack = 0, deepBack = 0, deepFront = 0;
    scalar deepest = 0;
    forAll(gap, i)
    {
        if (!(gap[i] < radius))
        {
            continue;   // no surface within the search radius
        }
        const scalar c = toolNormal[i] & nf[i];
        if (mag(gap[i]) < h[i])
        {
            ++near;
            nearBack += c > 0.5;
        }
        else if (gap[i] < -h[i])
        {
            deepBack += c > 0;
            deepFront += c <= 0;
            deepest = max(deepest, -gap[i]);
        }
    }
    reduce(near, sumOp<label>());
    reduce(nearBack, sumOp<label>());
    reduce(deepBack, sumOp<label>());
    reduce(deepFront, sumOp<label>());
    reduce(deepest, maxOp<scalar>());
    const nagataRigidSurface& surf = surface();
    if (nearBack > 0 && 2*nearBack > near)
    {
        WarningInFunction
            << "patch " << patch().name() << ": " << nearBack << " of the "
            << near << " faces within a cell of the surface " << surf.file()
            << " see its back (the surface's normal at their foot points out"
            << " of the body, as the face's own does): its normals face away"
            << " from the body, and contact reads as a gap. Set flipNormals "
            << (settings_.surfaceConfig.flip_normals ? "false" : "true")
            << endl;
    }
    else if (deepBack > 0)
    {
        // no answer comes of it (a block's top wrapped over the cylinder
        // and pulled on it): stop, saying what to do
        FatalErrorInFunction
            << "patch " << patch().name() << ": " << deepBack << " faces start"
            << " more than a cell deep inside the surface " << surf.file()
            << " (up to " << deepest << "), nearer its far side than the side"
            << " they came in by: the tool starts past its middle, and the"
            << " contact would push them out through its far side. Start the"
            << " tool outside the body and move it in (surfaceMotion), or take"
            << " a smaller first step; flipNormals does not help"
            << exit(FatalError);
    }
    else if (deepFront > 0)
    {
        WarningInFunction
            << "patch " << patch().name() << ": " << deepFront << " faces start"
            << " more than a cell deep behind the surface " << surf.file()
            << " (up to " << deepest << "): the first step's traction is the"
            << " penalty times that depth. If that is not meant, start the tool"
            << " nearer and move it in (surfaceMotion)" << endl;
    }
}


void Foam::nagataContactFvPatchVectorField::record
(
    const scalarField& gap,
    const nagataFaceLaw& law,
    const nagataStiffness& s
)
{
    const scalarField& magSf = patch().magSf();
    summary_.normalForce = Zero;
    summary_.tangentialForce = Zero;
    summary_.area = 0;
    summary_.maxPenetration = 0;
    summary_.activePoints = 0;
    summary_.points = size();
    forAll(gap, i)
    {
        summary_.normalForce += s.rho[i]*law.tN[i]*magSf[i];
        summary_.tangentialForce += s.rho[i]*law.tT[i]*magSf[i];
        if (state_.active[i])
        {
            ++summary_.activePoints;
            summary_.area += magSf[i];
            summary_.maxPenetration = max(summary_.maxPenetration, -gap[i]);
        }
    }
}


// Reduced here, when an accelerated loop asks (every processor does, patch
// by patch), not in every update
bool Foam::nagataContactFvPatchVectorField::switched() const
{
    return returnReduce(switched_, orOp<bool>());
}


Foam::UPtrList<Foam::vectorField>
Foam::nagataContactFvPatchVectorField::iterationState()
{
    UPtrList<vectorField> lists(1);
    lists.set(0, &state_.tractionT);
    return lists;
}


// updateCoeffs sees the body points before the solve; the solve then moves
// them on.  A step's friction history must be anchored where the step
// converged, after its last solve: anchored one solve early, the next step's
// first trial traction would be off by k_t times that solve's move, which
// can put a sliding face inside the cone: called stuck, it would be held
// with k_t while the body is dragged on.
void Foam::nagataContactFvPatchVectorField::evaluate
(
    const Pstream::commsTypes commsType
)
{
    directionMixedFvPatchVectorField::evaluate(commsType);
    if (settings_.frictional())
    {
        anchorAtFaces();
        state_.positionKnown = true;
    }
}


// Points beyond the tool's open boundary are never penetrating (the tool
// ends there); near the surface they are contact running off its edge (a
// half-cylinder whose open edge turns into the contact: the force stops
// rising, before with no word).  n: the most such points of the step's
// iterations, summed over the processors
void Foam::nagataContactFvPatchVectorField::warnOffEdge(const label n) const
{
    if (step_.offEdgeWarned || n == 0)
    {
        return;
    }
    step_.offEdgeWarned = true;
    WarningInFunction
        << "patch " << patch().name() << ": at time " << step_.timeName
        << ", " << n << " of its points near the"
        << " surface " << surface().file() << " (within "
        << 0.2*searchRadius_ << ") lie beyond its open boundary, where the"
        << " tool ends and nothing counts as penetrating: the contact runs"
        << " off the tool's edge and loses force there. Extend the tool past"
        << " the contact (said once a run)" << endl;
}


// A restart whose tool file changed carries the old tool's friction history
// and active set onto the new one: say so, once, naming the file
void Foam::nagataContactFvPatchVectorField::checkSurfaceFingerprint()
{
    const nagataRigidSurface& surf = surface();
    const word& now = surf.fingerprint();
    if (!state_.surfaceFingerprint.empty() && state_.surfaceFingerprint != now)
    {
        WarningInFunction
            << "patch " << patch().name() << ": the contact state read from "
            << db().time().timeName(db().time().startTime().value())
            << "/" << internalField().name()
            << " was computed against another surface than "
            << surf.file() << " (contactSurfaceFingerprint "
            << state_.surfaceFingerprint << ", the file's now " << now
            << "): its traction, active faces and friction history"
            << " (contactPosition, contactSlipping) carry over to the new tool."
            << " If the file changed by mistake, restore it; to start afresh"
            << " with the new tool, remove those entries from the patch"
            << endl;
    }
    state_.surfaceFingerprint = now;
    surfaceChecked_ = true;
}


// A 2D case sees the tool's section at the slab: a tool that is not a
// profile along the empty direction (turned in the plane, a 3D part) gives
// a section that depends on where the slab is, and one that misses the
// slab gives no force at all (before: silently Fn = 0, or Ft/Fn 0.85 at
// mu 0.3 from a tool turned upright).  Extruded: every triangle's corner
// normals normal to e (within 0.1), or all along it (an end cap).
void Foam::nagataContactFvPatchVectorField::checkTwoDimensionalTool()
{
    const polyMesh& mesh = patch().boundaryMesh().mesh();
    if (mesh.nSolutionD() != 2)
    {
        return;
    }
    direction d = 0;
    for (direction k = 0; k < 3; ++k)
    {
        d = mesh.solutionD()[k] < 0 ? k : d;
    }
    vector e(Zero);
    e[d] = 1;
    const septernion motion = toolTransformation();
    const vector eTool(motion.r().invTransform(e));    // e in the tool's frame
    const nagataRigidSurface& surf = surface();
    const ng_surface* s = surf.surface();
    label across = 0;
    for (size_t t = 0; t < ng_surface_n_triangles(s); ++t)
    {
        label along = 0, tilted = 0;
        for (int k = 0; k < 3; ++k)
        {
            double n[3];
            ng_surface_corner_normal(s, ng_index(t), k, n);
            const scalar c = mag(n[0]*eTool.x() + n[1]*eTool.y() + n[2]*eTool.z());
            along += c > 0.99;
            tilted += c > 0.1;
        }
        across += (tilted > 0 && along < 3);
    }
    const word axis(word("xyz").substr(d, 1));
    if (across > 0)
    {
        WarningInFunction
            << "patch " << patch().name() << ": the mesh is 2D (empty"
            << " direction " << axis << "), but " << across << " of the "
            << ng_surface_n_triangles(s) << " triangles of the surface "
            << surf.file() << " lean out of the plane normal to " << axis
            << " (corner normals with |n." << axis << "| > 0.1): the faces"
            << " meet the section of the tool at the slab, which depends on"
            << " where the slab is. A 2D tool is a profile extruded along "
            << axis << " (surfaceTransform can turn one)" << endl;
    }
    // the tool's extent along e where it stands now, against the slab's
    const ng_surface_info* info = ng_surface_get_info(s);
    scalar lo = GREAT, hi = -GREAT;
    for (label corner = 0; corner < 8; ++corner)
    {
        const point c
        (
            corner & 1 ? info->bbox_hi[0] : info->bbox_lo[0],
            corner & 2 ? info->bbox_hi[1] : info->bbox_lo[1],
            corner & 4 ? info->bbox_hi[2] : info->bbox_lo[2]
        );
        const scalar z = motion.transformPoint(c)[d];
        lo = min(lo, z);
        hi = max(hi, z);
    }
    const boundBox& slab = mesh.bounds();
    const scalar tol = 1e-9*max(mag(slab.span()), SMALL);
    if (lo > slab.min()[d] + tol || hi < slab.max()[d] - tol)
    {
        const scalar mid = 0.5*(slab.min()[d] + slab.max()[d]);
        WarningInFunction
            << "patch " << patch().name() << ": the mesh is 2D (empty"
            << " direction " << axis << ", the slab from " << slab.min()[d]
            << " to " << slab.max()[d] << "), but the surface " << surf.file()
            << " spans " << axis << " from " << lo << " to " << hi
            << (lo > mid || hi < mid
                ? ": it misses the slab's faces, and no face can touch it"
                  " (zero force)"
                : ": points of the slab beyond it see no tool")
            << ". Extrude the tool across the slab" << endl;
    }
}


void Foam::nagataContactFvPatchVectorField::anchorAtFaces(const bool atRest)
{
    const septernion motion = atRest ? septernion::I : toolTransformation();
    const vectorField x(patch().Cf() + *this);
    forAll(x, i)
    {
        state_.position[i] = motion.invTransformPoint(x[i]);
    }
}


void Foam::nagataContactFvPatchVectorField::write(Ostream& os) const
{
    warnForceUnsettled();
    fvPatchVectorField::write(os);
    settings_.write(os);
    state_.write(os, settings_.frictional());
    if (settings_.evaluateAt == nagataContactSettings::evaluation::surface)
    {
        // the offsets the next time step starts from (restart: exactly the
        // uninterrupted run's)
        if (offsetsPending_)
        {
            surfaceOffset_.writeEntry("contactSurfaceOffset", os);
        }
        else if (offsetTimeIndex_ >= 0)
        {
            // a solver run (not decomposePar: a processor's offsets taken
            // without its neighbours would see its processor edges as open)
            surfaceOffsets()().writeEntry("contactSurfaceOffset", os);
        }
    }
    refValue().writeEntry("refValue", os);
    refGrad().writeEntry("refGradient", os);
    valueFraction().writeEntry("valueFraction", os);
    writeEntry("value", os);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    makePatchTypeField
    (
        fvPatchVectorField,
        nagataContactFvPatchVectorField
    );
}

// ************************************************************************* //

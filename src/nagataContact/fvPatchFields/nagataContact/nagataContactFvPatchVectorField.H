/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Class
    Foam::nagataContactFvPatchVectorField

Group
    grpSolidDisplacementBoundaryConditions

Description
    Contact of the patch with a rigid tool whose surface is a triangulated
    file, smoothed by Nagata patches (or flat), for the displacement D of
    solidDisplacementFoam or finiteStrainDisplacementFoam, 2D and 3D: a
    penalty pressure p = k max(0, -gap) and a Coulomb friction traction, the
    gaps from the nagata core's closest-point projection onto the smoothed
    surface.  Under finiteStrainDisplacementFoam's Neo-Hookean models the
    pressure acts on the deformed area, per undeformed area through Nanson's
    formula (nagataSolverFields); the condition finds the formulation itself.
    (solidEquilibriumDisplacementFoam solves for a correction Dcorr with its
    own boundary conditions: it would need a Dcorr variant of this
    condition, which does not exist yet.)

Usage
    \table
        Property         | Description                                  | Required | Default
        surface          | surface file in constant/triSurface          | yes      |
        surfaceModel     | arc, nagata or flat                          | no       | arc
        pointNormals     | jet, angle, equal, area, max, fit or file    | no       | jet
        featureAngle     | crease angle [deg], in [0,180]               | no       | 60
        flipNormals      | reverse the side the gap is positive on      | no       | false
        surfaceTransform | place the file: scale, rotation, translate   | no       | none
        penaltyScale     | k = penaltyScale (2mu+lambda)/h, > 0         | no       | 10
        penaltyFactor    | absolute k [Pa/m], > 0; overrides penaltyScale | no     | none
        frictionCoeff    | Coulomb coefficient mu, >= 0                 | no       | 0
        tangentialPenaltyScale | kt = min(k, this (2mu+lambda)/h), > 0  | no       | 10
        contactScheme    | implicit or explicit                         | no       | implicit
        relaxationFactor | initial under-relaxation factor, in (0,1]    | no       | 0.5 (implicit), 0.01 (explicit)
        evaluateAt       | surface, surfaceMean, faces or points        | no       | surface
        surfaceMotion    | solidBodyMotionFunction dictionary of the tool | no     | none
        searchRadius     | [m] points farther from the tool are open    | no       | max(5 face sizes, 2 tool edges)
        releaseTolerance | gap/h above which an active face may open    | no       | 1e-3
        forceTolerance | warn (once) when a step stops with its force an estimated more than this fraction from converged | no | 1e-4
        releaseIterations | outer iterations a face must stay open      | no       | 10
        trimSolverPerformance | keep only the latest solve of the step  | no       | true
        value            | initial D on the patch                       | no       | patch internal field
    \endtable

    In system/controlDict: libs ("libnagataContact.so");

    \verbatim
    contactPatch
    {
        type             nagataContact;
        surface          rigidTube.stl;
        surfaceModel     arc;
        penaltyScale     10;
        frictionCoeff    0;
        value            uniform (0 0 0);
    }
    \endverbatim

Note
    On every outer iteration: the body's evaluation points are mapped into
    the tool's own frame (inverse of surfaceMotion: the surface is never
    rebuilt), projected onto the smoothed surface by the nagata core, and
    the contact law gives the penalty pressure and the friction traction.
    h is the size of the patch cells normal to the face, 2/deltaCoeffs.
    A multiMotion surfaceMotion applies its last sub-motion first (OpenFOAM
    composes them as T0 T1 ... Tn): list a rotatingMotion after a
    linearMotion to spin the tool about its axis where it has moved to,
    before it to spin it about the fixed origin.

    Friction: a face keeps its last stick or slip state within NG_SLIP_BAND
    of the Coulomb limit; a sliding face is held across its slip direction
    implicitly, by the return map's stiffness k_t mu p/|t_trial|.  Restart
    files carry contactSlipping besides the traction and position history,
    and contactSurfaceFingerprint, a hash of the tool file's points and
    triangles: a restart whose tool file changed warns once.

    Surface keywords (nagataRigidSurface): surfaceModel arc (the default) is
    a cubic whose edges follow circular arcs, nagata the paper's quadratic
    patch;
    pointNormals equal is the paper's, file takes the file's own normals
    (OBJ vn, VTK NORMALS, VTP Normals); unless flipNormals is true, the gap
    is positive on the side the surface's normals face; an open tool (a
    sheet, a strip, a plane: an edge of one triangle the body can reach)
    is two-sided, contact is with the side each face is on (sheetSide).

    contactScheme implicit (nagataImplicitScheme): an active face is a
    Robin condition of the penalty in the tool's normal direction, through
    directionMixed; explicit (nagataExplicitScheme): the paper's relaxed
    traction, pure Neumann.  relaxationFactor relaxes the implicit scheme's
    sliding friction and the explicit scheme's traction; nagataRelaxation
    halves it while the relaxed force oscillates, and the log line reports
    the factor a step ended with.

    Evaluation points (evaluateAt): surface, the deformed face centres moved
    onto the body's smoothed boundary above them (nagataBodySurface, exact
    on spheres, cylinders and arcs meshed regularly or graded; on a curved
    body a face centre lies inside it by the chord's sagitta), the offsets
    taken once per time
    step; surfaceMean, the mean gap over each face of that boundary,
    (2/3) of its centre's and (1/3) of samples near its corners
    (nagataBodySurface::samples, heights from the point normals of each
    outer iteration; ng_contact_face_gap), so that a face the contact's
    edge crosses carries the part it covers, only faces near the tool
    sampled; faces, the deformed face centres; points, the deformed patch
    points, their gaps and normals taken to the faces by inverse distance
    (the paper).

    Active set (nagataActiveSet): a face enters contact when its gap turns
    negative and leaves only after its gap has exceeded releaseTolerance*h
    for releaseIterations outer iterations in a row.  searchRadius is
    computed once, from the undeformed faces, when not given.

    Only the points near the tool are projected on each outer iteration: a
    point last found at gap g0 > 0 that has since moved by s (in the tool's
    frame) is at least g0 - s away, and while that bound is positive (and
    its face is not in contact) it is not projected again; its gap is the
    bound.  DebugSwitches { nagataContact 1; } projects every point.

    trimSolverPerformance: OpenFOAM's solver performance record of a time
    step grows with every solve, and its bookkeeping is quadratic in the
    outer iterations; trimmed, the residuals function object reports the
    latest outer iteration.

    The state of the last converged time step (tangential traction and the
    body point in the tool's frame: the friction history) and the contact
    traction are patch fields written with D (contactTraction,
    contactTangentialTraction, contactPosition, contactActive, and with
    evaluateAt surface contactSurfaceOffset, the next step's offsets), with
    the condition's last coefficients (refValue, refGradient,
    valueFraction), so a restart continues where the run stopped and
    decomposePar/reconstructPar carry them.

    The surface file is read by nagataRigidSurface::readFile (STL and VTP by
    the plugin's own readers, other formats by OpenFOAM's triSurface
    reader; STL files are checked for what that reader cannot report:
    truncated binary files, binary bytes in ASCII ones, non-finite binary
    coordinates).  Triangles oriented against their neighbours are flipped
    with a warning; other defects stop with an error naming the triangle.

    One log line per time step (for the step just converged, printed when
    the next one starts): active faces/faces, max penetration, normal and
    tangential force, Newton iterations mean/max, failed projections, and
    the wall time spent in the condition (the slowest processor's) and, with
    the explicit scheme or friction, the relaxation factor the step ended
    with.

    The parts, each a class of its own: nagataContactSettings (the
    keywords), nagataContactState (the written fields), nagataActiveSet,
    nagataFaceLaw (the adapter to the core's contact law),
    nagataContactScheme (implicit, explicit: run-time selectable),
    nagataRelaxation and nagataSolverFields (what is read of the solver).

SourceFiles
    nagataContactFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef nagataContactFvPatchVectorField_H
#define nagataContactFvPatchVectorField_H

#include "fvPatchFields.H"
#include "directionMixedFvPatchFields.H"
#include "outerIterationState.H"
#include "solidBodyMotionFunction.H"
#include "nagataRigidSurface.H"
#include "nagataBodySurface.H"
#include "nagataContactSettings.H"
#include "nagataContactState.H"
#include "nagataContactScheme.H"
#include "nagataRelaxation.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
               Class nagataContactFvPatchVectorField Declaration
\*---------------------------------------------------------------------------*/

class nagataContactFvPatchVectorField
:
    public directionMixedFvPatchVectorField,
    public outerIterationState
{
public:

    //- What a contact patch reports (this processor's part; forces in N)
    struct summary
    {
        vector normalForce = Zero;
        vector tangentialForce = Zero;
        scalar area = 0;
        scalar maxPenetration = 0;
        label activePoints = 0;
        label points = 0;
        label newtonSum = 0;
        label newtonMax = 0;
        label projected = 0;
        label failed = 0;

        //- Sum (max for the maxima) over processors
        void reduce();
    };


private:

    //- The time step's bookkeeping (not written)
    struct stepCounters
    {
        //- The time step being iterated (its index and time), and the last
        //- one logged
        label timeIndex = -1;
        word timeName;
        mutable label printedIndex = -1;
        //- Outer iterations (updateCoeffs calls) of this time step
        label iterations = 0;
        //- Wall time spent in updateCoeffs this time step [s]
        scalar seconds = 0;
        //- The start-side check was done (a run's first iteration)
        bool warned = false;
        //- The most points of an outer iteration within a fifth of the
        //- search radius of the surface, beyond its open boundary (never
        //- penetrating), this processor's
        label offEdge = 0;
        //- The contact was found running off the tool's edge (once a run)
        mutable bool offEdgeWarned = false;
        //- The patch's total force (all processors) at the last outer
        //- iteration, and its last two changes from one to the next
        vector force = Zero;
        scalar forceChange = 0;
        scalar forceChangeBefore = 0;
        //- A step stopped short of converged forces (once a run)
        mutable bool forceWarned = false;
    };


    // Private Data

        nagataContactSettings settings_;

        autoPtr<nagataContactScheme> scheme_;

        //- Motion of the tool, if any
        autoPtr<solidBodyMotionFunction> motion_;

        nagataContactState state_;

        nagataRelaxation relaxation_;

        //- The search radius in use (settings' or computed once)
        scalar searchRadius_;

        //- evaluateAt surface: the body's smoothed boundary (set up on
        //- first use) and the offsets from the deformed face centres to it,
        //- computed at the first projection of time step offsetTimeIndex_
        mutable autoPtr<nagataBodySurface> body_;
        vectorField surfaceOffset_;
        label offsetTimeIndex_;
        //- surfaceOffset_ was read (contactSurfaceOffset, written by the
        //- run that stopped) and is the next time step's
        bool offsetsPending_;

        //- checkSurfaceFingerprint ran
        bool surfaceChecked_;

        //- The shared surface, once looked up (its registry key parses
        //- the surface keywords; copies look it up again)
        mutable const nagataRigidSurface* surface_ = nullptr;

        //- Whether the tool is open to the body (openTool; -1 not known)
        mutable label open_ = -1;

        //- The patch each point was projected onto last (warm start)
        labelList warmPatch_;

        //- Where each evaluation point was last projected (tool frame),
        //- its gap then (< 0: to be projected) and its normal (tool frame);
        //- on an open tool the side of it the point is on (sheetSide: +1
        //- the side its normals face, -1 the other, 0 not yet known), and
        //- the face it belongs to (-1: none, a patch point)
        struct lazyProjection
        {
            pointField position;
            scalarField gap;
            vectorField normal;
            labelList side;
            labelList face;
        };
        lazyProjection lazy_;

        stepCounters step_;

        //- The last update changed the active set, stick/slip or the
        //- relaxation factor on this processor
        bool switched_ = false;

        summary summary_;


    // Private Member Functions

        //- Read and check the keywords, select the scheme and the motion
        void readSettings(const dictionary& dict);

        //- The surface (shared, built on first use)
        const nagataRigidSurface& surface() const;

        //- Project the evaluation points: face gap, unit normal in the global
        //- frame and the body point in the tool's frame
        void project
        (
            scalarField& gap,
            vectorField& normal,
            vectorField& position,
            const scalar radius
        );

        //- evaluateAt surfaceMean: the faces that may touch the tool (all
        //- but those whose centre's lazy bound clears the face)
        boolList nearFaces
        (
            const pointField& centres,
            const boolList& exact
        ) const;

        //- evaluateAt surfaceMean: the samples near each face's corners
        //- (nagataBodySurface::samples), the centre for each of a face
        //- not near
        tmp<pointField> faceSamplePoints
        (
            const pointField& centres,
            const boolList& near
        ) const;

        //- Project points x onto the surface: gap (radius where none is
        //- found), unit normal (global frame); points not exact whose last
        //- gap bounds them away from the tool keep a bound; counts the
        //- projected.  On an open tool a point of face pointFace[i] (-1:
        //- none, as patch points are) takes the gap and normal of the side
        //- it is on (sheetSide)
        void projectPoints
        (
            const pointField& x,
            const boolList& exact,
            const labelList& pointFace,
            const scalar radius,
            scalarField& g,
            vectorField& m
        );

        //- Whether the tool has an open edge the body can reach (in 2D,
        //- within the slab): its sides are then told apart (sheetSide)
        bool openTool() const;

        //- The side of an open tool a point of a face (outward normal
        //- faceNormal, cell size h) is on, from its gap and the tool's
        //- global normal m at its foot (the rule atop sheetSide)
        static label sheetSide
        (
            const vector& faceNormal,
            const scalar h,
            const scalar gap,
            const vector& m
        );

        //- The evaluation points whose gaps must be exact: of faces in
        //- contact or with traction left
        boolList exactPoints(const bool atPoints) const;

        //- evaluateAt surfaceMean: the face gaps, the mean over each face
        //- (ng_contact_face_gap) of the gaps g at the centres xf (the
        //- first size()) and at the samples (the rest, face by face); the
        //- normals the centres'
        void faceMeanGaps
        (
            const UList<point>& xf,
            const scalarField& g,
            const vectorField& m,
            scalarField& gap,
            vectorField& normal
        ) const;

        //- Point gaps and normals to the faces by inverse distance (the
        //- paper), the points x deformed, the faces' centres xf
        void pointsToFaces
        (
            const pointField& x,
            const pointField& xf,
            const scalarField& g,
            const vectorField& m,
            scalarField& gap,
            vectorField& normal
        ) const;

        //- Warn on the solver's last allowed outer iteration of a step
        void warnLastIteration();

        //- searchRadius, computed once when automatic
        scalar searchRadius();

        //- Warn once a run when n points near the surface lay beyond its
        //- open boundary in a step: the contact runs off the tool's edge
        void warnOffEdge(const label n) const;

        //- A run's first iteration: warn when the state read was computed
        //- against another surface (its fingerprint), then take this one's
        void checkSurfaceFingerprint();

        //- A run's first iteration of a 2D case: warn when the tool is no
        //- profile along the empty direction, or does not span the slab
        void checkTwoDimensionalTool();

        //- At a run's first iteration: warn when faces start on the tool's
        //- back (its normals facing away) or deeper than a cell, and stop
        //- when they start past the tool's middle, saying which
        void warnStartingSide
        (
            const scalarField& gap,
            const vectorField& toolNormal,
            const scalarField& h
        );

        //- The summary's contact figures of this iteration
        void record
        (
            const scalarField& gap,
            const nagataFaceLaw& law,
            const nagataStiffness& s
        );

        //- Start of a new time step: commit the friction history, log
        void beginTimeStep();

        //- The force's change at this outer iteration, from the summary
        void trackForce();

        //- At the start of a step, and when the state is written: warn
        //- once a run when the step
        //- stopped with its force an estimated more than forceTolerance
        //- from converged (its last changes extrapolated geometrically)
        void warnForceUnsettled() const;

        //- The friction history's anchors: the face centres where the last
        //- evaluation left them, in the tool's frame (atRest: the tool's
        //- frame taken as the global one)
        void anchorAtFaces(const bool atRest = false);

        //- Offsets from the deformed face centres to the body's smoothed
        //- boundary, for D as it is now
        tmp<vectorField> surfaceOffsets() const;

        //- The body's smoothed boundary (set up on first use)
        const nagataBodySurface& bodySurface() const;

        //- Deformed patch points: local points plus D interpolated to them
        tmp<pointField> deformedPatchPoints() const;

        //- The same from this patch's face values only (no other point of
        //- the mesh interpolated; at the patch's outline the neighbouring
        //- patches' faces left out): evaluateAt surfaceMean's samples
        tmp<pointField> patchDeformedPoints() const;

        //- The body's points whose gaps the faces take: the deformed face
        //- centres, with evaluateAt surface moved onto the body's smoothed
        //- boundary (offsets computed at the first call of a time step)
        tmp<pointField> bodyFacePoints();

        //- Drop the field's solves so far from the mesh's solver
        //- performance dictionary (the coming solve is kept)
        void trimSolverPerformance() const;


public:

    //- Runtime type information
    TypeName("nagataContact");


    // Constructors

        nagataContactFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&
        );

        nagataContactFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const dictionary&
        );

        nagataContactFvPatchVectorField
        (
            const nagataContactFvPatchVectorField&,
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const fvPatchFieldMapper&
        );

        nagataContactFvPatchVectorField
        (
            const nagataContactFvPatchVectorField&
        );

        virtual tmp<fvPatchVectorField> clone() const
        {
            return tmp<fvPatchVectorField>
            (
                new nagataContactFvPatchVectorField(*this)
            );
        }

        nagataContactFvPatchVectorField
        (
            const nagataContactFvPatchVectorField&,
            const DimensionedField<vector, volMesh>&
        );

        virtual tmp<fvPatchVectorField> clone
        (
            const DimensionedField<vector, volMesh>& iF
        ) const
        {
            return tmp<fvPatchVectorField>
            (
                new nagataContactFvPatchVectorField(*this, iF)
            );
        }


    // Member Functions

        //- The relaxed sliding-friction traction, the base of the next
        //  outer iteration's relaxation (outerIterationState: an
        //  accelerated outer loop mixes it with D)
        virtual UPtrList<vectorField> iterationState();

        //- Whether the last update changed the active set or a face's
        //  stick or slip (on any processor)
        virtual bool switched() const;

        //- Contact traction on the body [Pa]
        const vectorField& traction() const
        {
            return state_.traction;
        }

        //- Signed gap of the evaluation points [m]
        const scalarField& gap() const
        {
            return state_.gap;
        }

        //- Active set (1 in contact)
        const labelField& active() const
        {
            return state_.active.active();
        }

        //- The latest iteration's figures, this processor
        const summary& contactSummary() const
        {
            return summary_;
        }

        //- The rigid surface, in its own frame
        const nagataRigidSurface& rigidSurface() const
        {
            return surface();
        }

        //- Where surfaceMotion has moved the tool to (identity without)
        septernion toolTransformation() const
        {
            return motion_.valid() ? motion_->transformation() : septernion::I;
        }

        //- Print the last time step's summary line (once per step; every
        //- processor must call it: it reduces)
        void printStepSummary() const;

        //- Coulomb coefficient
        scalar frictionCoeff() const
        {
            return settings_.frictionCoeff;
        }

        // Mapping

            virtual void autoMap(const fvPatchFieldMapper&);

            virtual void rmap
            (
                const fvPatchVectorField&,
                const labelList&
            );

        // Evaluation

            virtual void updateCoeffs();

            //- After each solve: the body points where it left them (the
            //- friction history's anchor at the end of a step)
            virtual void evaluate
            (
                const Pstream::commsTypes commsType =
                    Pstream::commsTypes::blocking
            );

        // I-O

            virtual void write(Ostream&) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //

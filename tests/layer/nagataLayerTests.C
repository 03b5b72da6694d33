/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Application
    nagataLayerTests

Description
    Tests of the C++ layer on its own, in seconds: the active set and the
    relaxation factor as classes, and the nagataContact condition driven
    directly (updateCoeffs, no solver) on the one-patch fixture
    tests/cases/layerFixture: a 4 x 2 mm block of 4 x 2 cells whose top
    (y = 2 mm) lies 1 um past the flat plane y = 2 mm - 1 um, facing it, at
    D = 0.  E = 2e8 Pa, nu 0.3, rho 1000 (plane strain): 2 mu + lambda =
    E (1 - nu)/((1 + nu)(1 - 2 nu)) = 2.6923e8 Pa; the top cells are h =
    1 mm high, so the face's body stiffness per density is
    K = (2 mu + lambda)/rho deltaCoeffs = 2 (2 mu + lambda)/(rho h) and the
    penalty k = penaltyScale (2 mu + lambda)/(rho h) = 5 K (penaltyScale 10).
    Each check compares a number with its closed form:
    - solidMaterial (the solver fields): rho, K = 2 mu + lambda, h;
    - implicit scheme: every face active, gap -1 um, valueFraction along
      the normal k/(k + K) = 5/6, refValue the plane's point -1 um m, the
      traction rho k 1 um = 2.6923e6 Pa towards -y;
    - explicit scheme, relaxationFactor 0.5, from no traction: the
      pressure omega K/(K + k) k (-gap) = 0.5/6 of the penalty's,
      valueFraction 0, refGrad = t/(2 mu + lambda);
    - the summary: normal force = traction times the patch's area;
    - friction 0.3 with tangentialPenaltyScale 1000: kt = min(k, ...) = k,
      a face at rest held tangentially with kt/(kt + K) = 5/6;
    - the implicit scheme's closing rule on a face the hysteresis holds.
    Prints TAP: ok/not ok per check, then "N passed, N failed".

Usage
    nagataLayerTests -case tests/cases/layerFixture (after blockMesh)

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "solidMaterial.H"
#include "nagataContactFvPatchVectorField.H"
#include "nagataActiveSet.H"
#include "nagataRelaxation.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

int passed = 0, failed = 0;

//- One check: |value - expected| <= tol |expected| (or tol when expected
//  is 0)
void check
(
    const char* what,
    const double value,
    const double expected,
    const double tol
)
{
    const double scale = expected == 0 ? 1 : std::fabs(expected);
    const bool ok = std::fabs(value - expected) <= tol*scale;
    (ok ? passed : failed)++;
    Foam::Info<< (ok ? "ok " : "not ok ") << passed + failed << " - " << what
        << ": " << value << " (expected " << expected << ", tolerance "
        << tol << ")" << Foam::endl;
}


// Enter at gap < 0; leave after releaseIterations iterations in a row
// with gap > tol h; a gap within tol h resets the count
void checkActiveSet()
{
    using namespace Foam;
    nagataActiveSet set(3);
    const scalarField h(3, 1.0);
    set.update(scalarField({-1, 0.5, 0}), h, 1e-3, 2);
    check("active set: a penetrating face enters", set[0], 1, 0);
    check("active set: an open face stays out", set[1] + set[2], 0, 0);
    set.update(scalarField({0.01, 0.5, 0}), h, 1e-3, 2);
    check("active set: open once, still active", set[0], 1, 0);
    set.update(scalarField({5e-4, 0.5, 0}), h, 1e-3, 2);
    set.update(scalarField({0.01, 0.5, 0}), h, 1e-3, 2);
    check("active set: a gap within tol h resets the count", set[0], 1, 0);
    set.update(scalarField({0.01, 0.5, 0}), h, 1e-3, 2);
    check("active set: released after 2 open iterations in a row", set[0], 0, 0);
    nagataActiveSet slight(1);
    slight.update(scalarField(1, -1e-12), scalarField(1, 1.0), 1e-3, 2);
    check("active set: any penetration enters (gap -1e-12 h)", slight[0], 1, 0);
}


// Halved (not below the floor) when the force's change flips sign and grows
// above relaxationNoise of the force; kept otherwise
void checkRelaxation()
{
    using namespace Foam;
    nagataRelaxation r(0.5);
    r.watch(1, 100, 0.1);
    r.watch(-2, 100, 0.1);
    check("relaxation: a growing oscillation halves the factor", r.factor(), 0.25, 0);
    r.watch(1, 100, 0.1);
    check("relaxation: a shrinking one keeps it", r.factor(), 0.25, 0);
    r.watch(-0.05, 100, 0.1);
    r.watch(0.09, 100, 0.1);
    check("relaxation: changes below 1e-3 of the force are noise", r.factor(), 0.25, 0);
    r.watch(-3, 100, 0.2);
    check("relaxation: not below the floor", r.factor(), 0.2, 0);
    r.reset(0.5);
    check("relaxation: a new step starts again", r.factor(), 0.5, 0);
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::noParallel();
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    checkActiveSet();
    checkRelaxation();

    volVectorField D
    (
        IOobject("D", runTime.timeName(), mesh, IOobject::MUST_READ),
        mesh
    );
    volVectorField Dexp
    (
        IOobject("Dexp", runTime.timeName(), mesh, IOobject::MUST_READ),
        mesh
    );
    volTensorField gradD("gradD", fvc::grad(D));
    const solidMaterial material(D);
    ++runTime;

    const scalar E = 2e8, nu = 0.3, rho = 1000, h = 1e-3, delta = 1e-6;
    const scalar twoMuLambda = E*(1 - nu)/((1 + nu)*(1 - 2*nu));
    const label top = mesh.boundaryMesh().findPatchID("top");
    const fvPatch& patch = mesh.boundary()[top];
    check("solidMaterial: rho", material.rho().boundaryField()[top][0], rho, 1e-14);
    check
    (
        "solidMaterial: K = (2 mu + lambda)/rho",
        material.K().boundaryField()[top][0], twoMuLambda/rho, 1e-12
    );
    check("the top cells' h = 2/deltaCoeffs", 2/patch.deltaCoeffs()[0], h, 1e-12);

    auto& imp = refCast<nagataContactFvPatchVectorField>(D.boundaryFieldRef()[top]);
    imp.updateCoeffs();
    const scalar k = 10*twoMuLambda/(rho*h), K = 2*twoMuLambda/(rho*h);
    label active = 0;
    scalar worstGap = 0, worstFraction = 0, worstRef = 0, worstT = 0;
    forAll(imp, i)
    {
        active += imp.active()[i];
        worstGap = max(worstGap, mag(imp.gap()[i] + delta));
        worstFraction = max(worstFraction, mag(imp.valueFraction()[i].yy() - k/(k + K)));
        worstRef = max(worstRef, mag(imp.refValue()[i] - vector(0, -delta, 0)));
        worstT = max(worstT, mag(imp.traction()[i] - vector(0, -rho*k*delta, 0)));
    }
    check("implicit: every face active", active, imp.size(), 0);
    check("implicit: gap -1 um (largest error, m)", worstGap, 0, 3e-18);
    check("implicit: valueFraction_yy - k/(k + K)", worstFraction, 0, 1e-15);
    check("implicit: refValue - the plane's point (m)", worstRef, 0, 3e-18);
    check("implicit: traction - rho k 1 um (Pa)", worstT/(rho*k*delta), 0, 3e-12);
    const scalar area = gSum(patch.magSf());
    check
    (
        "summary: normal force = traction times area",
        mag(imp.contactSummary().normalForce), rho*k*delta*area, 1e-10
    );

    auto& exp = refCast<nagataContactFvPatchVectorField>(Dexp.boundaryFieldRef()[top]);
    exp.updateCoeffs();
    const scalar p = 0.5*K/(K + k)*k*delta;
    scalar worstP = 0, worstVf = 0, worstGrad = 0;
    forAll(exp, i)
    {
        worstP = max(worstP, mag(exp.traction()[i] - vector(0, -rho*p, 0)));
        worstVf = max(worstVf, mag(exp.valueFraction()[i]));
        worstGrad = max(worstGrad, mag(exp.refGrad()[i] - vector(0, -p*rho/twoMuLambda, 0)));
    }
    check("explicit: traction - omega K/(K + k) k 1 um rho (relative)", worstP/(rho*p), 0, 3e-12);
    check("explicit: valueFraction 0", worstVf, 0, 0);
    check("explicit: refGrad - t/(2 mu + lambda) (relative)", worstGrad/(p*rho/twoMuLambda), 0, 3e-12);

    // friction 0.3, tangentialPenaltyScale 1000: kt = min(k, 1000 (2 mu +
    // lambda)/(rho h)) = k; at rest the face sticks, held tangentially with
    // kt/(kt + K) = 5/6
    volVectorField Dfric
    (
        IOobject("Dfric", "0", mesh, IOobject::MUST_READ),
        mesh
    );
    auto& fric = refCast<nagataContactFvPatchVectorField>(Dfric.boundaryFieldRef()[top]);
    fric.updateCoeffs();
    scalar worstFt = 0;
    forAll(fric, i)
    {
        worstFt = max(worstFt, mag(fric.valueFraction()[i].xx() - k/(k + K)));
    }
    check("friction: held along x with kt/(kt + K), kt = min(k, ...) = k", worstFt, 0, 1e-15);

    // The closing rule (evaluateAt faces: the gap is -(D0_y + 1 um)): a
    // face held active by the hysteresis at gap 2 nm after -1 um has the
    // target 0, refValue = (m.D0 - 0) m, refValue_y = D0_y; when its gap
    // then falls to 1 nm, g + (K + k)/K (g - gPrev) = 1 - 6 < 0 nm: it is
    // closing and its target is its own gap, refValue_y = D0_y + 1 nm
    volVectorField Dclose
    (
        IOobject("Dclose", "0", mesh, IOobject::MUST_READ),
        mesh
    );
    auto& cl = refCast<nagataContactFvPatchVectorField>(Dclose.boundaryFieldRef()[top]);
    cl.updateCoeffs();
    const scalar d2 = -1.002e-6, d1 = -1.001e-6;
    cl.evaluate();
    cl == vectorField(cl.size(), vector(0, d2, 0));
    cl.updateCoeffs();
    check("closing: gap 2 nm, still active", cl.active()[0], 1, 0);
    check("closing: opening face pulled onto the surface (refValue_y)", cl.refValue()[0].y(), d2, 1e-9);
    cl.evaluate();
    cl == vectorField(cl.size(), vector(0, d1, 0));
    cl.updateCoeffs();
    check("closing: gap 1 nm after 2 nm, target its gap (refValue_y)", cl.refValue()[0].y(), d1 + 1e-9, 1e-9);

    Info<< passed << " passed, " << failed << " failed" << endl;
    return failed ? 1 : 0;
}


// ************************************************************************* //

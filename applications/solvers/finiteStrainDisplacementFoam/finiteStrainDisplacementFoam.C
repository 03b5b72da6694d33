/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Application
    finiteStrainDisplacementFoam

Group
    grpStressAnalysisSolvers

Description
    Segregated, quasi-static, total-Lagrangian finite-volume solver of the
    displacement D of an elastic solid, in the style of v1912's
    solidDisplacementFoam: the same case (0/D, constant/mechanicalProperties,
    fvSolution's stressAnalysis), pseudo-time steps as load increments, and
    a choice of material:
    - linearElastic (default): small strain, solidDisplacementFoam's
      equations and answers;
    - neoHookean: compressible Neo-Hookean at finite strain,
      P = mu (F - F^-T) + lambda ln(J) F^-T;
    - neoHookeanIsochoric: CalculiX's and Abaqus's NEO HOOKE,
      mu/2 (J^-2/3 tr(b) - 3) + K/2 (J - 1)^2;
    each a run-time selectable solidMaterialLaw of src/solidMaterial, held
    by the registered solidMaterial with rho, mu, lambda and K.

    Each outer iteration solves (all stresses per density)
        d2dt2(D) = laplacian(K, D) + divSigmaExp,   K = 2 mu + lambda,
    with the explicit part
        compactNormalStress yes:  divSigmaExp = div(S - K grad(D))
        compactNormalStress no:   divSigmaExp = div(S) - laplacian(K, D)
    evaluated with the previous iterate, where S is the stress in
    divergence form: sigmaD (linearElastic), or PD, the first
    Piola-Kirchhoff stress (neoHookean, on the undeformed mesh).  At the
    fixed point the implicit and explicit laplacians cancel and
    div(S) = 0 (Jasak and Weller 2000, Int J Numer Meth Eng 48:267;
    Cardiff et al.'s total-Lagrangian solids4foam solver for the finite
    strain form).  With d2dt2Schemes steadyState, as in the tutorials, the
    solver is quasi-static.

    Writes D, sigma (Cauchy stress, real units: rho times the per-density
    stress) and sigmaEq.  Registered for boundary conditions:
    linearElastic "sigmaD" (volSymmTensorField, as solidDisplacementFoam),
    neoHookean "PD" (volTensorField, n & PD is the traction per undeformed
    area) and no "sigmaD"; both "gradD", grad(D) of the last iterate (the
    nagataContact condition takes the faces' deformation from it).  The
    tractionDisplacement condition is compiled
    in (tractionDisplacement/).

Usage
    constant/mechanicalProperties: rho, E, nu, planeStress and model, as
    solidMaterial.H's Usage says (src/solidMaterial/solidMaterial).

    system/fvSolution:
    \table
        Property                   | Description                     | Required | Default
        stressAnalysis.compactNormalStress | explicit part, see above | yes     |
        stressAnalysis.nCorrectors | outer iterations per step, at most | no    | 1
        stressAnalysis.D           | stop when D's initial residual is below | yes |
        stressAnalysis.solutionAlgorithm | segregated or anderson (below) | no | segregated
        stressAnalysis.andersonDepth | anderson: differences kept, m [1, 50] | no | 10
        stressAnalysis.andersonIterations | anderson: outer iterations of a step before it goes on segregated | no | 500
    \endtable

    solutionAlgorithm:
    - segregated: the fixed-point loop above, solidDisplacementFoam's;
    - anderson: the same loop with Anderson acceleration of its iterate
      (andersonAcceleration.H): D in the cells and faces, the patches'
      coefficients and what conditions carry (nagataContact's sliding
      traction).  Fewer outer iterations without contact, with
      frictionless contact and in frictional presses; on the sliding
      half-tube (friction, every face slipping) it stalls in the sliding
      steps and falls back, slower than segregated (measured:
      docs/outerLoop.md, tests/scale/outerLoop).  The answers
      are the segregated loop's, to the stopping test.

    Each step ends with a line
        stressAnalysis: <algorithm>, time t: N outer iterations, M linear
        iterations[, R restarts], initial residual r, s s

    constant/thermalProperties is optional; thermalStress yes is an error.
    fvSchemes as solidDisplacementFoam's: grad(D), div(sigmaD),
    laplacian(DD,D), d2dt2 (steadyState).

    \verbatim
    // constant/mechanicalProperties
    rho         { type uniform; value 1000; }
    E           { type uniform; value 1e6; }
    nu          { type uniform; value 0.3; }
    planeStress no;
    model       neoHookean;
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "solidMaterial.H"
#include "andersonAcceleration.H"
#include "nagataKeywords.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Segregated quasi-static total-Lagrangian solver of linear elastic"
        " or Neo-Hookean finite-strain deformation of a solid body"
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createControls.H"
    #include "createFields.H"

    // * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

    Info<< "\nCalculating displacement field\n" << endl;

    while (runTime.loop())
    {
        Info<< "Iteration: " << runTime.value() << nl << endl;

        #include "readControls.H"

        int iCorr = 0;
        scalar initialResidual = 0;
        label linearIterations = 0;
        const scalar stepStart = runTime.elapsedCpuTime();
        acceleration.newStep();

        do
        {
            #include "outerIteration.H"
        } while (initialResidual > convergenceTolerance && ++iCorr < nCorr);

        Info<< "stressAnalysis: " << solutionAlgorithmNames[algorithm]
            << ", time " << runTime.timeName() << ": "
            << min(iCorr + 1, nCorr) << " outer iterations, "
            << linearIterations << " linear iterations";
        if (anderson)
        {
            Info<< ", " << acceleration.restarts() << " restarts";
        }
        Info<< ", initial residual "
            << initialResidual << ", "
            << runTime.elapsedCpuTime() - stepStart << " s" << nl << endl;

        #include "calculateStress.H"

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //

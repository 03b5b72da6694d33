// fvSolution's stressAnalysis, as solidDisplacementFoam reads it, and the
// solution algorithm of the outer loop

#include "createControl.H"

int nCorr = stressControl.getOrDefault<int>("nCorrectors", 1);

scalar convergenceTolerance(stressControl.get<scalar>("D"));

// segregated: solidDisplacementFoam's fixed-point loop; anderson: the same
// loop with Anderson acceleration of the cells' D (andersonAcceleration)
const wordList solutionAlgorithmNames({"segregated", "anderson"});
label algorithm =
    nagataKeywords::readChoice
    (
        stressControl, "solutionAlgorithm", solutionAlgorithmNames, 0
    );
bool anderson = algorithm == 1;
andersonAcceleration acceleration
(
    nagataKeywords::readLabel(stressControl, "andersonDepth", 10, 1, 50)
);
label andersonIterations =
    nagataKeywords::readLabel
    (
        stressControl, "andersonIterations", 500, 1, labelMax
    );

// A linear-solver tolerance above stressAnalysis D: each outer iteration's
// solve stops at about that residual, so the next one's initial residual
// cannot fall below D, and every step runs to nCorrectors
{
    const scalar linearTolerance =
        mesh.solverDict("D").getOrDefault<scalar>("tolerance", 1e-6);
    if (linearTolerance > convergenceTolerance)
    {
        WarningInFunction
            << "system/fvSolution: solvers D tolerance " << linearTolerance
            << " is above stressAnalysis D " << convergenceTolerance
            << ": an outer iteration's initial residual does not fall below"
            << " the linear solver's tolerance, so no step stops on D and"
            << " each runs to nCorrectors (" << nCorr << "); set solvers D"
            << " tolerance below " << convergenceTolerance << endl;
    }
}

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

// fvSolution's stressAnalysis again on every step (runTimeModifiable)

nCorr = stressControl.getOrDefault<int>("nCorrectors", 1);
convergenceTolerance = stressControl.get<scalar>("D");
compactNormalStress = stressControl.get<bool>("compactNormalStress");
algorithm =
    nagataKeywords::readChoice
    (
        stressControl, "solutionAlgorithm", solutionAlgorithmNames, 0
    );
anderson = algorithm == 1;
acceleration.setDepth
(
    nagataKeywords::readLabel(stressControl, "andersonDepth", 10, 1, 50)
);
andersonIterations =
    nagataKeywords::readLabel
    (
        stressControl, "andersonIterations", 500, 1, labelMax
    );

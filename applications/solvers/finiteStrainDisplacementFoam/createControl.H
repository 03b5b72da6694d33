// fvSolution's stressAnalysis (also included by postProcess.H)

const dictionary& stressControl =
    mesh.solutionDict().subDict("stressAnalysis");

bool compactNormalStress(stressControl.get<bool>("compactNormalStress"));

// One outer iteration of finiteStrainDisplacementFoam: D's equation with
// the explicit part of the last iterate solved (anderson: the iterate then
// mixed, accelerate.H), the stress and the explicit part from the new D,
// and the registered gradD

{
    fvVectorMatrix DEqn
    (
        fvm::d2dt2(D)
     ==
        fvm::laplacian(K, D, "laplacian(DD,D)")
      + divSigmaExp
    );

    // anderson: past andersonIterations the step goes on
    // segregated, from where the accelerated loop left it
    const bool mixing = anderson && iCorr < andersonIterations;
    if (anderson && iCorr == andersonIterations)
    {
        Info<< "stressAnalysis: anderson has not converged in "
            << andersonIterations << " outer iterations: the"
            << " step goes on segregated" << nl << endl;
    }
    const vectorField Dstart
    (
        mixing
      ? andersonAcceleration::state(D)
      : tmp<vectorField>(new vectorField())
    );
    SolverPerformance<vector> performance(DEqn.solve());
    initialResidual = performance.max().initialResidual();
    linearIterations += cmptSum(performance.nIterations());

    if (mixing)
    {
        #include "accelerate.H"
    }

    if (!compactNormalStress)
    {
        // -laplacian(K, D), as the matrix's own face fluxes
        divSigmaExp = fvc::div(DEqn.flux());
    }
}

{
    volTensorField gradDNew(fvc::grad(D));
    stress.correct(gradDNew);

    if (compactNormalStress)
    {
        divSigmaExp = stress.divExplicit(gradDNew, K, true);
    }
    else
    {
        divSigmaExp += stress.divExplicit(gradDNew, K, false);
    }
    // the registered copy, value by value (assigning the
    // whole field changed the linearElastic answers in the
    // 5th digit: v1912's GeometricField assignment does more
    // than copy the values)
    gradD.primitiveFieldRef() = gradDNew.primitiveField();
    forAll(gradD.boundaryField(), patchi)
    {
        gradD.boundaryFieldRef()[patchi] ==
            gradDNew.boundaryField()[patchi];
    }
}

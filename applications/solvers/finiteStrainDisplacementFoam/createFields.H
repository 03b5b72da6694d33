#include "readThermalProperties.H"

Info<< "Reading field D\n" << endl;
volVectorField D
(
    IOobject
    (
        "D",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

// grad(D) of the last iterate, registered: boundary conditions read the
// faces' deformation gradient F = I + gradD^T from it (nagataContact)
volTensorField gradD
(
    IOobject
    (
        "gradD",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    ),
    fvc::grad(D)
);

// constant/mechanicalProperties, read as solidDisplacementFoam v1912 reads
// it, and the material law (model), registered as "solidMaterial" for the
// boundary conditions; the stress (sigmaD or PD) evaluated from D
Info<< "Reading mechanical properties\n" << endl;
solidMaterial material(D);
const volScalarField& rho = material.rho();
const volScalarField& K = material.K();
solidMaterialLaw& stress = material.law();
const bool finiteStrain =
    material.form() == solidMaterial::formulation::finiteStrain;

// The explicit part of the D equation's divergence, started as
// solidDisplacementFoam starts it (linearElastic)
Info<< "Calculating explicit part of div(sigma) divSigmaExp\n" << endl;
volVectorField divSigmaExp
(
    IOobject
    (
        "divSigmaExp",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    ),
    stress.divExplicit(fvc::grad(D), K, false)
);

if (finiteStrain && compactNormalStress)
{
    // at finite strain as the outer iteration leaves it, so that a restart
    // takes the same first step as the uninterrupted run
    divSigmaExp = stress.divExplicit(gradD, K, true);
}
else if (compactNormalStress)
{
    divSigmaExp -= fvc::laplacian(K, D, "laplacian(DD,D)");
}
else
{
    divSigmaExp -= fvc::div(K*fvc::grad(D), "div(sigmaD)");
}

mesh.setFluxRequired(D.name());

// constant/mechanicalProperties, read as solidDisplacementFoam v1912 reads
// it: rho, E and nu each "uniform" (value) or "field" (0/<name>), registered
// under those names; E is divided by rho (the D equation is per density),
// planeStress switches lambda.  Added: model (elasticStress).

Info<< "Reading mechanical properties\n" << endl;

IOdictionary mechanicalProperties
(
    IOobject
    (
        "mechanicalProperties",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ_IF_MODIFIED,
        IOobject::NO_WRITE
    )
);

// readProperty(name, dims): the registered volScalarField of a uniform or
// field entry
auto readProperty = [&](const word& name, const dimensionSet& dims)
{
    const dictionary& dict = mechanicalProperties.subDict(name);
    const word type(dict.get<word>("type"));

    IOobject io
    (
        name,
        runTime.timeName(0),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    );

    if (type == "uniform")
    {
        return autoPtr<volScalarField>::New
        (
            io,
            mesh,
            dimensionedScalar(name, dims, dict.get<scalar>("value"))
        );
    }
    if (type != "field")
    {
        FatalIOErrorInFunction(dict)
            << "keyword " << name << ".type: unknown value '" << type
            << "'; allowed values: (uniform field)"
            << nl << exit(FatalIOError);
    }
    io.readOpt() = IOobject::MUST_READ;
    return autoPtr<volScalarField>::New(io, mesh);
};

autoPtr<volScalarField> rhoPtr(readProperty("rho", dimMass/dimVolume));
volScalarField& rho = rhoPtr();

autoPtr<volScalarField> EPtr(readProperty("E", dimPressure));
volScalarField& rhoE = EPtr();

autoPtr<volScalarField> nuPtr(readProperty("nu", dimless));
volScalarField& nu = nuPtr();

Info<< "Normalising E : E/rho\n" << endl;
volScalarField E(rhoE/rho);

Info<< "Calculating Lame's coefficients\n" << endl;

const bool planeStress(mechanicalProperties.get<bool>("planeStress"));
Info<< (planeStress ? "Plane Stress\n" : "Plane Strain\n") << endl;

volScalarField mu(solidMaterial::shearModulus(E, nu));
volScalarField lambda(solidMaterial::lameLambda(E, nu, planeStress));

// The implicit stiffness of the D equation, 2 mu + lambda per density
volScalarField K("K", 2*mu + lambda);

const elasticStress::modelType model
(
    elasticStress::readModel(mechanicalProperties)
);

Info<< "Material model " << elasticStress::modelTypeNames[model] << nl << endl;

if (planeStress && model != elasticStress::modelType::linearElastic)
{
    FatalIOErrorInFunction(mechanicalProperties)
        << "planeStress yes: model "
        << elasticStress::modelTypeNames[model]
        << " is plane strain (2D) or 3D only; set planeStress no"
        << " or model linearElastic"
        << nl << exit(FatalIOError);
}

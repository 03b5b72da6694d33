// constant/thermalProperties: optional here; registered (as
// solidDisplacementFoam does) because conditions written for that solver
// look it up.  Thermal stress is not implemented.

IOdictionary thermalProperties
(
    IOobject
    (
        "thermalProperties",
        runTime.constant(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::NO_WRITE
    )
);

if (thermalProperties.getOrDefault<bool>("thermalStress", false))
{
    FatalIOErrorInFunction(thermalProperties)
        << "constant/thermalProperties: thermalStress yes is not supported"
        << " by finiteStrainDisplacementFoam; set thermalStress no"
        << " (or use solidDisplacementFoam)"
        << nl << exit(FatalIOError);
}

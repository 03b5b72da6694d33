/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "nagataContactSettings.H"
#include "nagataKeywords.H"
#include "nagataRigidSurface.H"

// * * * * * * * * * * * * * * * Static Data * * * * * * * * * * * * * * * * //

const Foam::Enum<Foam::nagataContactSettings::evaluation>
Foam::nagataContactSettings::evaluationNames
({
    {evaluation::faces, "faces"},
    {evaluation::points, "points"},
    {evaluation::surface, "surface"},
    {evaluation::surfaceMean, "surfaceMean"},
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::nagataContactSettings::nagataContactSettings()
:
    surfaceConfig(ng_surface_config_default())
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::nagataContactSettings::read
(
    const dictionary& dict,
    const word& patchName,
    const word& scheme,
    const scalar defaultRelaxation
)
{
    using namespace nagataKeywords;
    if (!dict.found("surface"))
    {
        FatalIOErrorInFunction(dict)
            << "keyword surface (a file in constant/triSurface) is missing"
            << " for patch " << patchName << nl << exit(FatalIOError);
    }
    surface = dict.get<fileName>("surface");
    surfaceConfig = nagataRigidSurface::readConfig(dict);

    const scalar great = GREAT;
    penaltyScale = readScalar(dict, "penaltyScale", 10, 0, great, true);
    tangentialPenaltyScale =
        readScalar(dict, "tangentialPenaltyScale", 10, 0, great, true);
    penaltyFactor = dict.found("penaltyFactor")
      ? readScalar(dict, "penaltyFactor", 1, 0, great, true)
      : -1;
    frictionCoeff = readScalar(dict, "frictionCoeff", 0, 0, great);
    contactScheme = scheme;
    relaxationFactor =
        readScalar(dict, "relaxationFactor", defaultRelaxation, 0, 1, true);
    evaluateAt =
        readChoice(dict, "evaluateAt", evaluationNames, evaluation::surface);
    searchRadius = dict.found("searchRadius")
      ? readScalar(dict, "searchRadius", 1, 0, great, true)
      : -1;
    releaseTolerance = readScalar(dict, "releaseTolerance", 1e-3, 0, great);
    forceTolerance = readScalar(dict, "forceTolerance", 1e-4, 0, great);
    releaseIterations = readLabel(dict, "releaseIterations", 10, 1, 1000000);
    trimSolverPerformance =
        dict.getOrDefault<bool>("trimSolverPerformance", true);
    surfaceMotion = dict.subOrEmptyDict("surfaceMotion");

    surfaceDict_ = dictionary(dict.name());
    nagataRigidSurface::writeConfig(surfaceDict_, surface, surfaceConfig);
    if (dict.found("surfaceTransform"))
    {
        nagataRigidSurface::readPlacement(dict);    // checked now
        surfaceDict_.add("surfaceTransform", dict.subDict("surfaceTransform"));
    }
}


void Foam::nagataContactSettings::write(Ostream& os) const
{
    for (const entry& e : surfaceDict_)
    {
        e.write(os);
    }
    os.writeEntry("penaltyScale", penaltyScale);
    if (penaltyFactor > 0)
    {
        os.writeEntry("penaltyFactor", penaltyFactor);
    }
    os.writeEntry("frictionCoeff", frictionCoeff);
    os.writeEntry("tangentialPenaltyScale", tangentialPenaltyScale);
    os.writeEntry("contactScheme", contactScheme);
    os.writeEntry("relaxationFactor", relaxationFactor);
    os.writeEntry("evaluateAt", evaluationNames[evaluateAt]);
    if (!surfaceMotion.empty())
    {
        surfaceMotion.writeEntry("surfaceMotion", os);
    }
    if (searchRadius > 0)
    {
        os.writeEntry("searchRadius", searchRadius);
    }
    os.writeEntry("releaseTolerance", releaseTolerance);
    os.writeEntry("forceTolerance", forceTolerance);
    os.writeEntry("releaseIterations", releaseIterations);
    os.writeEntry("trimSolverPerformance", Switch(trimSolverPerformance));
}


// ************************************************************************* //

/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Application
    nagataSurface

Description
    Builds a rigid tool surface as the nagataContact boundary condition does
    (same keywords, as options) and reports what it found: triangles, edges,
    open boundary edges, creases, guarded edges, the largest and mean
    distance between the flat and the smoothed surface, and an estimate of
    the smoothed surface's own error.  Writes the smoothed surface refined
    n x n per triangle as <output>.vtk and <output>.stl, so it can be looked
    at before running.

Usage
    nagataSurface <surfaceFile> [OPTIONS]

    \table
        Option          | Description                               | Required | Default
        -surfaceModel   | nagata, flat or arc                       | no       | nagata
        -pointNormals   | jet, angle, equal, area, max, fit or file | no       | jet
        -featureAngle   | crease angle [deg]                        | no       | 60
        -flipNormals    | reverse the normals                       | no       | off
        -refine         | subdivisions per triangle edge            | no       | 4
        -overlap        | expected penetration [m]                  | no       | none
        -output         | output file name without extension        | no       | <surface>_smoothed
    \endtable

Note
    The error estimate is a length: the largest distance from the smoothed
    surface to the same file smoothed by the other curved model (nagata <->
    arc) and by other vertex normals (jet <-> max); where the two differ, at
    least one is that far off the true surface.  With -overlap it warns when
    the estimate is more than a tenth of the overlap (the contact force then
    depends on the tool mesh).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "triSurface.H"
#include "OSspecific.H"
#include "IStringStream.H"
#include "nagataRigidSurface.H"

using namespace Foam;

// The largest distance from points of surf (an n x n sample of every
// patch) to the surface other, by closest-point projection within radius.
static scalar spread(const ng_surface* surf, const ng_surface* other,
                     const label n, const scalar radius)
{
    scalar worst = 0;
    for (size_t t = 0; t < ng_surface_n_triangles(surf); ++t)
    {
        for (label i = 0; i <= n; ++i)
        {
            for (label j = 0; j <= i; ++j)
            {
                double x[3];
                ng_patch_point(surf, ng_index(t), scalar(i)/n, scalar(j)/n, x);
                ng_projection p;
                ng_project_point(other, x, radius, ng_index(t), nullptr, &p);
                worst = max(worst, scalar(p.distance));
            }
        }
    }
    return worst;
}


// surf's file built again with one setting changed
static ng_surface* rebuilt
(
    const triSurface& tri,
    const fileName& file,
    ng_surface_config cfg,
    const dictionary& dict,
    const bool otherModel
)
{
    if (otherModel)
    {
        cfg.model = cfg.model == NG_MODEL_ARC ? NG_MODEL_NAGATA : NG_MODEL_ARC;
    }
    else
    {
        cfg.normals = cfg.normals == NG_NORMALS_JET ? NG_NORMALS_MAX : NG_NORMALS_JET;
    }
    ng_surface_info info;
    return nagataRigidSurface::build(tri, file, cfg, dict, info);
}


// The largest and mean distance between refined (nagataRigidSurface::refined
// of surf, n per edge) and the flat triangles at the same local coordinates.
// The corners are surf's own (ng_surface_triangle): the build may have
// flipped triangles of tri oriented against their neighbours, and (eta, zeta)
// follow the corner order of the patch, not of the file.
static void flatDistance
(
    const ng_surface* surf,
    const triSurface& tri,
    const triSurface& refined,
    const label n,
    scalar& maxDist,
    scalar& meanDist
)
{
    scalar sumDist = 0;
    label k = 0;
    maxDist = 0;
    forAll(tri, t)
    {
        ng_index v[3];
        ng_surface_triangle(surf, ng_index(t), v);
        const point& a = tri.points()[v[0]];
        const point& b = tri.points()[v[1]];
        const point& c = tri.points()[v[2]];
        for (label i = 0; i <= n; ++i)
        {
            for (label j = 0; j <= i; ++j)
            {
                const scalar eta = scalar(i)/n, zeta = scalar(j)/n;
                const point flat = a*(1 - eta) + b*(eta - zeta) + c*zeta;
                const scalar d = mag(refined.points()[k++] - flat);
                maxDist = max(maxDist, d);
                sumDist += d;
            }
        }
    }
    meanDist = sumDist/max(k, label(1));
}


// The error estimate: the spreads to the other curved model and to other
// normals; with -overlap, the warning when it exceeds a tenth of that
static void reportErrorEstimate
(
    const ng_surface* surf,
    const triSurface& tri,
    const fileName& file,
    const ng_surface_config& cfg,
    const dictionary& dict,
    const ng_surface_info& info,
    const label n,
    const argList& args
)
{
    const scalar radius = 2*info.mean_edge_length;
    ng_surface* byModel = rebuilt(tri, file, cfg, dict, true);
    ng_surface* byNormals = rebuilt(tri, file, cfg, dict, false);
    const scalar modelSpread = spread(surf, byModel, n, radius);
    const scalar normalsSpread = spread(surf, byNormals, n, radius);
    ng_surface_destroy(byModel);
    ng_surface_destroy(byNormals);
    const scalar estimate = max(modelSpread, normalsSpread);
    Info<< "    error estimate " << estimate << " (to surfaceModel "
        << nagataRigidSurface::modelNames()
           [cfg.model == NG_MODEL_ARC ? NG_MODEL_NAGATA : NG_MODEL_ARC]
        << ": " << modelSpread << ", to pointNormals "
        << (cfg.normals == NG_NORMALS_JET ? "max" : "jet") << ": "
        << normalsSpread << ")" << nl;
    if (!args.found("overlap"))
    {
        return;
    }
    const scalar overlap = args.get<scalar>("overlap");
    if (!(overlap > 0))
    {
        FatalErrorInFunction
            << "option -overlap: " << overlap << " must be positive"
            << exit(FatalError);
    }
    Info<< "    error estimate / overlap " << estimate/overlap << nl;
    if (estimate > 0.1*overlap)
    {
        WarningInFunction
            << "the smoothed surface of " << file << " may be "
            << estimate << " off the true surface, "
            << 100*estimate/overlap << "% of the overlap " << overlap
            << ": the contact force will depend on the tool mesh."
            << " Refine the surface file, or try -surfaceModel arc"
            << nl << endl;
    }
}


// The command line: the surface file and the options of the table above
static void addOptions()
{
    argList::addNote
    (
        "Build a rigid surface as nagataContact does, report it and write the"
        " smoothed surface refined (VTK and STL)"
    );
    argList::noParallel();
    argList::noFunctionObjects();
    argList::addArgument("surfaceFile");
    argList::addOption("surfaceModel", "word", "nagata (default), flat or arc");
    argList::addOption("pointNormals", "word", "jet (default), angle, equal, area, max, fit or file");
    argList::addOption("featureAngle", "deg", "crease angle (default 60)");
    argList::addBoolOption("flipNormals", "reverse the side the gap is positive on");
    argList::addOption("refine", "n", "subdivisions per triangle edge (default 4)");
    argList::addOption("output", "name", "output name without extension");
    argList::addOption
    (
        "overlap", "m",
        "expected penetration: warn when the error estimate exceeds a tenth of it"
    );
}


// The options given as the boundary condition's keywords, in dictionary
// syntax, so that they are checked the same way
static string optionKeywords(const argList& args)
{
    string text;
    for (const word key : {"surfaceModel", "pointNormals", "featureAngle"})
    {
        if (args.found(key))
        {
            text += key + " " + args[key] + ";\n";
        }
    }
    return text;
}


// What the build found, and the distance of the refined surface to the
// flat triangles at the same local coordinates
static void reportSurface
(
    const ng_surface* surf,
    const triSurface& tri,
    const triSurface& refined,
    const fileName& file,
    const ng_surface_config& cfg,
    const ng_surface_info& info,
    const label n
)
{
    scalar maxDist = 0, meanDist = 0;
    flatDistance(surf, tri, refined, n, maxDist, meanDist);

    Info<< "surface " << file << nl
        << "    triangles      " << tri.size() << nl
        << "    points         " << tri.nPoints() << nl
        << "    edges          " << info.n_edges << nl
        << "    open edges     " << info.n_boundary_edges << nl
        << "    crease edges   " << info.n_crease_edges
        << " (feature angle " << cfg.feature_angle << " deg)" << nl
        << "    guarded edges  " << info.n_guarded_edges << nl
        << "    mean edge      " << info.mean_edge_length << nl
        << "    flat to " << nagataRigidSurface::modelNames()[cfg.model]
        << " distance: max " << maxDist << ", mean " << meanDist
        << " (" << maxDist/max(info.mean_edge_length, VSMALL)
        << " mean edges)" << nl;
}


// The refined surface as <output>.vtk and <output>.stl
static void writeRefined
(
    const triSurface& refined,
    const fileName& file,
    const label n,
    const argList& args
)
{
    const word output
    (
        args.getOrDefault<word>("output", file.nameLessExt() + "_smoothed")
    );
    refined.write(output + ".vtk");
    refined.write(output + ".stl");
    Info<< "wrote " << output << ".vtk and " << output << ".stl ("
        << refined.size() << " triangles, " << n << "x" << n
        << " per triangle)" << endl;
}


int main(int argc, char *argv[])
{
    addOptions();
    argList args(argc, argv, false, false, false);

    const fileName file(args[1]);
    IStringStream is(optionKeywords(args));
    dictionary dict(is);
    dict.add("surface", file);
    dict.add("flipNormals", args.found("flipNormals"));
    const ng_surface_config cfg = nagataRigidSurface::readConfig(dict);
    const label n = args.getOrDefault<label>("refine", 4);
    if (n < 1)
    {
        FatalErrorInFunction
            << "option -refine: " << n << " must be at least 1" << exit(FatalError);
    }

    const triSurface tri(nagataRigidSurface::readFile(file, dict));
    ng_surface_info info;
    ng_surface* surf = nagataRigidSurface::build(tri, file, cfg, dict, info);

    const triSurface refined(nagataRigidSurface::refined(surf, n));
    reportSurface(surf, tri, refined, file, cfg, info, n);
    reportErrorEstimate(surf, tri, file, cfg, dict, info, n, args);
    writeRefined(refined, file, n, args);

    ng_surface_destroy(surf);
    return 0;
}

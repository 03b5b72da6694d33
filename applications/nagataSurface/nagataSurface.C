/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
-------------------------------------------------------------------------------
Application
    nagataSurface

Description
    Builds a rigid tool surface as the nagataContact boundary condition does
    (same keywords, as options) and reports what it found: triangles, edges,
    open boundary edges, creases, guarded edges, the largest and mean
    distance from the smoothed surface to the flat one (closest points), and
    an estimate of the smoothed surface's own error.  Writes the smoothed surface refined
    n x n per triangle as <output>.vtk and <output>.stl, so it can be looked
    at before running.

Usage
    nagataSurface <surfaceFile> [OPTIONS]

    \table
        Option          | Description                               | Required | Default
        -surfaceModel   | arc, nagata or flat                       | no       | arc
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
    arc) and by other vertex normals (jet <-> max), where the two differ at
    least one is that far off the true surface; and the sagitta the normals
    imply across the edges every model keeps straight (creases, guarded
    edges: a cone's rim), which no comparison of models sees.  With -overlap
    it warns when the estimate is more than a tenth of the overlap (the
    contact force then depends on the tool mesh), saying which of the three
    parts is the largest.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "triSurface.H"
#include "OSspecific.H"
#include "IStringStream.H"
#include "nagataRigidSurface.H"

using namespace Foam;

// The largest and mean distance from points of surf (an n x n sample of
// every patch) to the surface other, by closest-point projection within
// radius: how far apart the two surfaces are, not their points at the same
// local coordinates (which slide along a surface as its model changes)
static void distances
(
    const ng_surface* surf,
    const ng_surface* other,
    const label n,
    const scalar radius,
    scalar& maxDist,
    scalar& meanDist
)
{
    scalar sum = 0;
    label k = 0;
    maxDist = 0;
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
                maxDist = max(maxDist, scalar(p.distance));
                sum += p.distance;
                ++k;
            }
        }
    }
    meanDist = sum/max(k, label(1));
}


static scalar spread
(
    const ng_surface* surf,
    const ng_surface* other,
    const label n,
    const scalar radius
)
{
    scalar maxDist, meanDist;
    distances(surf, other, n, radius, maxDist, meanDist);
    return maxDist;
}


// surf's file built again with the configuration cfg
static ng_surface* rebuilt
(
    const triSurface& tri,
    const fileName& file,
    const ng_surface_config& cfg,
    const dictionary& dict
)
{
    ng_surface_info info;
    return nagataRigidSurface::build(tri, file, cfg, dict, info);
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
    ng_surface_config otherModel = cfg, otherNormals = cfg;
    otherModel.model = cfg.model == NG_MODEL_ARC ? NG_MODEL_NAGATA : NG_MODEL_ARC;
    otherNormals.normals = cfg.normals == NG_NORMALS_JET ? NG_NORMALS_MAX : NG_NORMALS_JET;
    ng_surface* byModel = rebuilt(tri, file, otherModel, dict);
    ng_surface* byNormals = rebuilt(tri, file, otherNormals, dict);
    const scalar modelSpread = spread(surf, byModel, n, radius);
    const scalar normalsSpread = spread(surf, byNormals, n, radius);
    ng_surface_destroy(byModel);
    ng_surface_destroy(byNormals);
    const scalar straightSpread = ng_surface_straight_edge_error(surf);
    const scalar estimate = max(max(modelSpread, normalsSpread), straightSpread);
    Info<< "    error estimate " << estimate << " (to surfaceModel "
        << nagataRigidSurface::modelNames()
           [cfg.model == NG_MODEL_ARC ? NG_MODEL_NAGATA : NG_MODEL_ARC]
        << ": " << modelSpread << ", to pointNormals "
        << (cfg.normals == NG_NORMALS_JET ? "max" : "jet") << ": "
        << normalsSpread << ", at straight edges: " << straightSpread << ")" << nl;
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
            << (
                   straightSpread >= max(modelSpread, normalsSpread)
                 ? " Most of it is at edges every model keeps straight"
                   " (creases, guarded edges) that the normals say are"
                   " curved, as along a rim: refine the surface file there"
                 : modelSpread >= normalsSpread
                 ? " The surface models disagree most: refine the surface"
                   " file where its facets turn by large angles"
                 : " The vertex normals decide it: refine the surface file,"
                   " or give exact normals (-pointNormals file)"
               )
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
    argList::addOption("surfaceModel", "word", "arc (default), nagata or flat");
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


// What the build found, and the distance from the smoothed surface to the
// flat triangles
static void reportSurface
(
    const ng_surface* surf,
    const triSurface& tri,
    const fileName& file,
    const ng_surface_config& cfg,
    const dictionary& dict,
    const ng_surface_info& info,
    const label n
)
{
    ng_surface_config flatCfg = cfg;
    flatCfg.model = NG_MODEL_FLAT;
    ng_surface* flat = rebuilt(tri, file, flatCfg, dict);
    scalar maxDist = 0, meanDist = 0;
    distances(surf, flat, n, 2*info.mean_edge_length, maxDist, meanDist);
    ng_surface_destroy(flat);

    Info<< "surface " << file << nl
        << "    triangles      " << tri.size() << nl
        << "    points         " << tri.nPoints() << nl
        << "    edges          " << info.n_edges << nl
        << "    open edges     " << info.n_boundary_edges;
    if (info.n_boundary_edges)
    {
        // the first few, so that a sheet or a hole can be found
        label shown = 0;
        Info<< " (";
        for (size_t t = 0; t < ng_surface_n_triangles(surf) && shown < 3; ++t)
        {
            for (int k = 0; k < 3 && shown < 3; ++k)
            {
                if (ng_surface_neighbour(surf, ng_index(t), k, nullptr) < 0)
                {
                    // the core's corner order (flipped triangles swap two)
                    ng_index f[3];
                    ng_surface_triangle(surf, ng_index(t), f);
                    Info<< (shown++ ? ", " : "") << tri.points()[f[k]] << "-"
                        << tri.points()[f[(k + 1)%3]];
                }
            }
        }
        Info<< (label(info.n_boundary_edges) > shown ? ", ..." : "")
            << "): points beyond an open boundary never count as"
            << " penetrating, and an open surface is two-sided (contact is"
            << " with the side a body is on)";
    }
    Info<< nl
        << "    crease edges   " << info.n_crease_edges
        << " (feature angle " << cfg.feature_angle << " deg)" << nl
        << "    guarded edges  " << info.n_guarded_edges << nl
        << "    mean edge      " << info.mean_edge_length << nl;
    if (info.n_extruded_triangles)
    {
        Info<< "    extruded along (" << info.extrusion[0] << " "
            << info.extrusion[1] << " " << info.extrusion[2] << "): "
            << info.n_extruded_triangles << " strip triangles, the profile swept exactly" << nl;
    }
    Info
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

    reportSurface(surf, tri, file, cfg, dict, info, n);
    const triSurface refined(nagataRigidSurface::refined(surf, n));
    reportErrorEstimate(surf, tri, file, cfg, dict, info, n, args);
    writeRefined(refined, file, n, args);

    ng_surface_destroy(surf);
    return 0;
}

/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "nagataRigidSurface.H"
#include "nagataKeywords.H"
#include "Time.H"
#include "triSurface.H"
#include "nagataStlReader.H"
#include "nagataFileNormals.H"
#include "nagataVtpReader.H"
#include "nagataObjReader.H"
#include "mergePoints.H"
#include "OSspecific.H"
#include "HashSet.H"
#include "OStringStream.H"
#include "unitConversion.H"
#include "quaternion.H"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>




#include <strings.h>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(nagataRigidSurface, 0);
}


// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

const Foam::Enum<ng_surface_model>
Foam::nagataRigidSurface::surfaceModelNames
({
    {NG_MODEL_NAGATA, "nagata"},
    {NG_MODEL_FLAT, "flat"},
    {NG_MODEL_ARC, "arc"},
});


const Foam::Enum<ng_normal_weighting>
Foam::nagataRigidSurface::pointNormalsNames
({
    {NG_NORMALS_JET, "jet"},
    {NG_NORMALS_ANGLE, "angle"},
    {NG_NORMALS_EQUAL, "equal"},
    {NG_NORMALS_AREA, "area"},
    {NG_NORMALS_MAX, "max"},
    {NG_NORMALS_FIT, "fit"},
    {NG_NORMALS_SUPPLIED, "file"},
});


const Foam::wordList& Foam::nagataRigidSurface::modelNames()
{
    return surfaceModelNames.names();
}


ng_surface_config Foam::nagataRigidSurface::readConfig(const dictionary& dict)
{
    using nagataKeywords::readChoice;
    ng_surface_config cfg = ng_surface_config_default();
    cfg.model =
        readChoice(dict, "surfaceModel", surfaceModelNames, NG_MODEL_ARC);
    cfg.normals =
        readChoice(dict, "pointNormals", pointNormalsNames, NG_NORMALS_JET);
    cfg.feature_angle = nagataKeywords::readScalar(dict, "featureAngle", 60, 0, 180);
    cfg.flip_normals = dict.getOrDefault<bool>("flipNormals", false);
    return cfg;
}


Foam::nagataRigidSurface::placement Foam::nagataRigidSurface::readPlacement
(
    const dictionary& dict
)
{
    placement p;
    if (!dict.found("surfaceTransform"))
    {
        return p;
    }
    const dictionary& t = dict.subDict("surfaceTransform");
    const wordList known({"scale", "rotation", "translate"});
    for (const entry& e : t)
    {
        if (!known.found(e.keyword()))
        {
            FatalIOErrorInFunction(t)
                << "keyword surfaceTransform: unknown entry '" << e.keyword()
                << "'; allowed: scale (a factor about the origin, first),"
                << " rotation { axis (x y z); angle [deg]; origin (x y z); }"
                << " and translate (x y z), applied in this order"
                << nl << exit(FatalIOError);
        }
    }
    p.scale = nagataKeywords::readScalar(t, "scale", 1, 0, GREAT, true);
    if (t.found("rotation"))
    {
        const dictionary& r = t.subDict("rotation");
        vector axis(r.get<vector>("axis"));
        const scalar angle = r.get<scalar>("angle");
        if (!(mag(axis) > 0) || !std::isfinite(angle))
        {
            FatalIOErrorInFunction(r)
                << "keyword surfaceTransform.rotation: axis " << axis
                << " and angle " << angle << " must be a non-zero vector and"
                << " a finite angle in degrees" << nl << exit(FatalIOError);
        }
        axis /= mag(axis);
        p.R = quaternion(axis, degToRad(angle)).R();
        p.origin = r.getOrDefault<point>("origin", Zero);
    }
    p.translate = t.getOrDefault<vector>("translate", Zero);
    return p;
}


Foam::pointField Foam::nagataRigidSurface::placed
(
    const pointField& points,
    const placement& p
)
{
    pointField out(points.size());
    forAll(points, i)
    {
        out[i] = (p.R & (p.scale*points[i] - p.origin)) + p.origin + p.translate;
    }
    return out;
}


void Foam::nagataRigidSurface::writeConfig
(
    dictionary& dict,
    const fileName& surface,
    const ng_surface_config& config
)
{
    dict.add("surface", surface, true);
    dict.add("surfaceModel", surfaceModelNames[config.model], true);
    dict.add("pointNormals", pointNormalsNames[config.normals], true);
    dict.add("featureAngle", config.feature_angle, true);
    dict.add("flipNormals", Switch(bool(config.flip_normals)), true);
}


const Foam::nagataRigidSurface& Foam::nagataRigidSurface::New
(
    const Time& runTime,
    const dictionary& dict
)
{
    const fileName name(dict.get<fileName>("surface"));
    const ng_surface_config cfg = readConfig(dict);

    // keyed by the path under constant/triSurface ('/' is no word
    // character), so that a/tool.stl and b/tool.stl are two surfaces
    fileName path(name);
    path.clean();
    path.replaceAll("/", ":");
    // and by the placement
    const placement p(readPlacement(dict));
    OStringStream place;
    place.precision(17);
    place << p.scale << p.R << p.origin << p.translate;
    std::string text(place.str());
    for (char& ch : text)
    {
        ch = (ch == ' ' || ch == '(' || ch == ')') ? '_' : ch;
    }
    const word key
    (
        "nagataRigidSurface:" + path
      + ":" + Foam::name(int(cfg.model)) + Foam::name(int(cfg.normals))
      + ":" + Foam::name(cfg.feature_angle) + ":" + Foam::name(cfg.flip_normals)
      + ":" + text
    );
    if (runTime.foundObject<nagataRigidSurface>(key))
    {
        return runTime.lookupObject<nagataRigidSurface>(key);
    }

    nagataRigidSurface* surf = new nagataRigidSurface
    (
        IOobject
        (
            key,
            runTime.constant(),
            runTime,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            true
        ),
        runTime.constant()/"triSurface"/name,
        cfg,
        dict
    );
    surf->store();
    return *surf;
}


// Points closer than 1e-8 of the surface's size are one point (CAD exports
// compute a vertex once per face, a few ulps apart, which leaves the
// triangles unconnected): merged, with one warning giving the count.
static Foam::triSurface withMergedPoints
(
    const Foam::triSurface& tri,
    const Foam::fileName& file
)
{
    using namespace Foam;
    const pointField& pts = tri.points();
    if (pts.empty())
    {
        return tri;
    }
    const scalar tol = 1e-8*mag(max(pts) - min(pts));
    labelList pointMap;
    pointField merged;
    if (!mergePoints(pts, tol, false, pointMap, merged))
    {
        return tri;
    }
    List<labelledTri> tris(tri);
    for (labelledTri& f : tris)
    {
        for (label k = 0; k < 3; ++k)
        {
            f[k] = pointMap[f[k]];
        }
    }
    WarningInFunction
        << "surface file " << file << ": merged " << pts.size() - merged.size()
        << " point(s) closer than " << tol << " (1e-8 of the surface's size)"
        << " to another" << endl;
    return triSurface(tris, merged);
}


// CAD exports hold zero-area triangles (slivers collapsed to a line) and
// exact duplicates; neither changes the surface, so they are dropped, with
// one warning giving the count and the first few, and the points no
// triangle uses any more go with them.
static Foam::triSurface withoutDegenerate
(
    const Foam::triSurface& tri,
    const Foam::fileName& file
)
{
    using namespace Foam;
    const double tol = ng_surface_config_default().zero_area_tol;
    const pointField& pts = tri.points();
    DynamicList<label> zeroArea, duplicate, kept;
    HashSet<FixedList<label, 3>, FixedList<label, 3>::Hash<>> seen;
    forAll(tri, t)
    {
        const labelledTri& f = tri[t];
        FixedList<label, 3> key({f[0], f[1], f[2]});
        std::sort(key.begin(), key.end());
        if
        (
            key[0] == key[1] || key[1] == key[2]
         || ng_triangle_zero_area
            (
                pts[f[0]].cdata(), pts[f[1]].cdata(), pts[f[2]].cdata(), tol
            )
        )
        {
            zeroArea.append(t);
        }
        else if (!seen.insert(key))
        {
            duplicate.append(t);
        }
        else
        {
            kept.append(t);
        }
    }
    if (zeroArea.empty() && duplicate.empty())
    {
        return tri;
    }
    auto firstFew = [](const labelUList& list)
    {
        OStringStream os;
        for (label i = 0; i < min(list.size(), label(5)); ++i)
        {
            os << (i ? " " : "") << list[i];
        }
        if (list.size() > 5)
        {
            os << " ...";
        }
        return os.str();
    };
    WarningInFunction
        << "surface file " << file << ": dropped " << zeroArea.size()
        << " zero-area triangle(s) (" << firstFew(zeroArea).c_str() << ") and "
        << duplicate.size() << " duplicate triangle(s) ("
        << firstFew(duplicate).c_str() << "), counting from 0 in the file;"
        << " later messages count the " << kept.size() << " triangles kept"
        << endl;
    labelList newPoint(pts.size(), -1);
    DynamicList<point> newPoints;
    List<labelledTri> tris(kept.size());
    forAll(kept, i)
    {
        tris[i] = tri[kept[i]];
        for (label k = 0; k < 3; ++k)
        {
            label& p = newPoint[tris[i][k]];
            if (p < 0)
            {
                p = newPoints.size();
                newPoints.append(pts[tris[i][k]]);
            }
            tris[i][k] = p;
        }
    }
    return triSurface(tris, pointField(newPoints));
}


// The surface read, its degenerate triangles dropped: a fatal error naming
// the file when none is left (a file of zero facets, or of slivers only)
static Foam::triSurface withTriangles
(
    const Foam::triSurface& tri,
    const Foam::fileName& file,
    const Foam::dictionary& dict
)
{
    using namespace Foam;
    triSurface kept(withoutDegenerate(withMergedPoints(tri, file), file));
    if (kept.empty())
    {
        FatalIOErrorInFunction(dict)
            << "keyword surface: the surface file " << file
            << " holds no triangles" << (tri.empty() ? "" : " of non-zero area")
            << nl << exit(FatalIOError);
    }
    return kept;
}


Foam::triSurface Foam::nagataRigidSurface::readFile
(
    const fileName& file,
    const dictionary& dict
)
{
    if (!isFile(file))
    {
        FatalIOErrorInFunction(dict)
            << "keyword surface: the surface file " << file
            << " does not exist (surfaces are read from constant/triSurface)"
            << nl << exit(FatalIOError);
    }
    if (nagataStlReader::isStl(file))
    {
        return withTriangles(nagataStlReader::read(file, dict), file, dict);
    }
    if (nagataObjReader::isObj(file))
    {
        const nagataObjReader::surface obj(nagataObjReader::read(file, dict));
        return withTriangles(triSurface(obj.triangles, obj.points), file, dict);
    }
    if (nagataVtpReader::isVtp(file))
    {
        const nagataVtpReader::surface vtp(nagataVtpReader::read(file, dict));
        return withTriangles(triSurface(vtp.triangles, vtp.points), file, dict);
    }
    // What OpenFOAM v1912's triSurface reads (checked on Debian's build;
    // its own message for others lists no extension at all)
    const wordList readable({"vtk", "off", "gts", "ftr", "ac", "nas", "tri"});
    if (!readable.found(file.ext()))
    {
        FatalIOErrorInFunction(dict)
            << "surface file " << file << ": the format '." << file.ext()
            << "' is not read. Readable: .stl (ASCII or binary), .stlb, .obj"
            << " and .vtp (VTK XML PolyData), the extension in any case, and"
            << " in lower case .vtk (legacy), .off, .gts, .ftr, .ac, .nas, .tri"
            << nl << exit(FatalIOError);
    }

    // The reader's own errors (a syntax error, a non-number), caught to say
    // which file they are about
    const bool throwing = FatalError.throwExceptions();
    const bool throwingIO = FatalIOError.throwExceptions();
    string message;
    triSurface tri;
    try
    {
        tri = triSurface(file);
    }
    catch (const Foam::error& err)
    {
        message = err.message();
    }
    FatalError.throwExceptions(throwing);
    FatalIOError.throwExceptions(throwingIO);
    if (!message.empty())
    {
        FatalIOErrorInFunction(dict)
            << "surface file " << file << " could not be read: " << message.c_str()
            << nl << exit(FatalIOError);
    }
    return withTriangles(tri, file, dict);
}


// A feature angle above 90 degrees rounds off edges sharper than a right
// angle (a box's 12 edges vanish and its faces bulge): say so, with the
// creases a 90-degree setting would keep.
static void warnRoundedCreases
(
    const ng_surface_input& in,
    const ng_surface_config& cfg,
    const ng_surface_info& info,
    const Foam::fileName& file
)
{
    using namespace Foam;
    if (!(cfg.feature_angle > 90))
    {
        return;
    }
    ng_surface_config right = cfg;
    right.feature_angle = 90;
    ng_surface_info rightInfo;
    ng_surface* rightSurf = nullptr;
    if
    (
        ng_surface_build(&in, &right, &rightSurf, &rightInfo) == NG_OK
     && rightInfo.n_crease_edges > info.n_crease_edges
    )
    {
        WarningInFunction
            << "surface file " << file << ": featureAngle "
            << cfg.feature_angle << " rounds off "
            << rightInfo.n_crease_edges - info.n_crease_edges
            << " edges that featureAngle 90 keeps as creases (their face"
            << " normals differ by 90 degrees or more); lower featureAngle"
            << " to keep them sharp" << endl;
    }
    ng_surface_destroy(rightSurf);
}


// pointNormals file: the file's own normals, matched to tri's points by
// their coordinates, as the core's 3 per point; empty for other settings
static Foam::List<double> fileNormalCoords
(
    const Foam::triSurface& tri,
    const Foam::fileName& file,
    const ng_surface_config& config,
    const Foam::dictionary& dict
)
{
    using namespace Foam;
    List<double> coords;
    if (config.normals != NG_NORMALS_SUPPLIED)
    {
        return coords;
    }
    const vectorField normals(nagataFileNormals::read(file, tri, dict));
    coords.setSize(3*normals.size());
    forAll(normals, i)
    {
        for (direction c = 0; c < 3; ++c)
        {
            coords[3*i + c] = normals[i][c];
        }
    }
    return coords;
}


ng_surface* Foam::nagataRigidSurface::build
(
    const triSurface& tri,
    const fileName& file,
    const ng_surface_config& config,
    const dictionary& dict,
    ng_surface_info& info
)
{
    const pointField& pts = tri.points();
    const placement place(readPlacement(dict));
    const pointField placedPts(placed(pts, place));
    List<double> coords(3*pts.size());
    forAll(pts, i)
    {
        for (direction c = 0; c < 3; ++c)
        {
            coords[3*i + c] = placedPts[i][c];
        }
    }
    List<ng_index> tris(3*tri.size());
    forAll(tri, i)
    {
        for (label k = 0; k < 3; ++k)
        {
            tris[3*i + k] = tri[i][k];
        }
    }

    ng_surface_input in;
    in.n_points = size_t(pts.size());
    in.points = coords.cdata();
    in.n_triangles = size_t(tri.size());
    in.triangles = tris.cdata();
    List<double> normalCoords(fileNormalCoords(tri, file, config, dict));
    for (label i = 0; 3*i < normalCoords.size(); ++i)
    {
        const vector n
        (
            place.R
          & vector(normalCoords[3*i], normalCoords[3*i + 1], normalCoords[3*i + 2])
        );
        for (direction c = 0; c < 3; ++c)
        {
            normalCoords[3*i + c] = n[c];
        }
    }
    in.point_normals = normalCoords.empty() ? nullptr : normalCoords.cdata();

    ng_surface_config cfg = config;
    cfg.orient_consistently = 1;
    ng_surface* surf = nullptr;
    const ng_status st = ng_surface_build(&in, &cfg, &surf, &info);
    if (st != NG_OK)
    {
        const bool isPoint =
            st == NG_ERR_NONFINITE || st == NG_ERR_UNUSED_POINT
         || st == NG_ERR_DEGENERATE;
        FatalIOErrorInFunction(dict)
            << "surface file " << file << ": " << ng_strerror(st);
        const label item = label(info.bad_item), other = label(info.other_item);
        if (item >= 0 && isPoint)
        {
            FatalIOError << ": point " << item << " at " << pts[item];
        }
        else if (item >= 0 && item < tri.size())
        {
            const auto corners = [&](const label t)
            {
                OStringStream os;
                os  << pts[tri[t][0]] << ", " << pts[tri[t][1]] << ", "
                    << pts[tri[t][2]];
                return os.str();
            };
            FatalIOError
                << ": triangle " << item << " (" << corners(item).c_str() << ")";
            if (other >= 0 && other < tri.size())
            {
                FatalIOError
                    << (st == NG_ERR_DUPLICATE ? " repeats" : " meets")
                    << " triangle " << other << " (" << corners(other).c_str()
                    << ")";
            }
            FatalIOError << "; triangles count from 0";
        }
        FatalIOError << nl << exit(FatalIOError);
    }
    warnRoundedCreases(in, cfg, info, file);
    if (info.n_flipped_triangles)
    {
        WarningInFunction
            << "surface file " << file << ": " << info.n_flipped_triangles
            << " of " << tri.size() << " triangles were oriented against"
            << " their neighbours and have been flipped to agree with them"
            << " (the orientation of the larger area kept)" << endl;
    }
    return surf;
}


Foam::triSurface Foam::nagataRigidSurface::refined
(
    const ng_surface* surf,
    const label n
)
{
    const label nt = label(ng_surface_n_triangles(surf));
    // (n + 1)(n + 2)/2 points and n^2 triangles per patch, counted in labels
    if (double(nt)*(n + 1)*(n + 2)/2 > double(labelMax))
    {
        FatalErrorInFunction
            << "sampling the " << nt << " patches of the surface " << n
            << " times per edge gives " << double(nt)*(n + 1)*(n + 2)/2
            << " points, more than a label holds (" << labelMax << "): "
            << "lower vtkRefine (nagataContactForces) or -refine"
            << " (nagataSurface)" << exit(FatalError);
    }
    pointField points(nt*(n + 1)*(n + 2)/2);
    List<labelledTri> faces(nt*n*n);
    label np = 0, nf = 0;
    for (label t = 0; t < nt; ++t)
    {
        const label base = np;
        for (label i = 0; i <= n; ++i)
        {
            for (label j = 0; j <= i; ++j)
            {
                double x[3];
                ng_patch_point(surf, t, scalar(i)/n, scalar(j)/n, x);
                points[np++] = point(x[0], x[1], x[2]);
            }
        }
        const auto at = [base](label i, label j) { return base + i*(i + 1)/2 + j; };
        for (label i = 0; i < n; ++i)
        {
            for (label j = 0; j <= i; ++j)
            {
                faces[nf++] = labelledTri(at(i, j), at(i + 1, j), at(i + 1, j + 1), 0);
                if (j < i)
                {
                    faces[nf++] = labelledTri(at(i, j), at(i + 1, j + 1), at(i, j + 1), 0);
                }
            }
        }
    }
    return triSurface(faces, points);
}


// FNV-1a, 64 bits, over the points' coordinates and the triangles' point
// indices as bytes, written as "fnv" and 16 hex digits (a word: a leading
// digit would read back as a number)
static Foam::word fingerprintOf(const Foam::triSurface& tri)
{
    std::uint64_t h = 14695981039346656037ull;
    const auto mix = [&h](const void* data, const std::size_t n)
    {
        const unsigned char* b = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < n; ++i)
        {
            h = (h ^ b[i])*1099511628211ull;
        }
    };
    for (const Foam::point& p : tri.points())
    {
        const double x[3] = {p.x(), p.y(), p.z()};
        mix(x, sizeof x);
    }
    for (const Foam::labelledTri& f : tri)
    {
        const std::int64_t v[3] = {f[0], f[1], f[2]};
        mix(v, sizeof v);
    }
    char text[20];
    std::snprintf(text, sizeof text, "fnv%016llx", static_cast<unsigned long long>(h));
    return Foam::word(text);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::nagataRigidSurface::nagataRigidSurface
(
    const IOobject& io,
    const fileName& file,
    const ng_surface_config& config,
    const dictionary& dict
)
:
    regIOobject(io),
    file_(file),
    surface_(nullptr)
{
    const auto started = std::chrono::steady_clock::now();
    const triSurface tri(readFile(file_, dict));
    // of the tool as placed: moving it is changing it
    fingerprint_ = fingerprintOf
    (
        triSurface(tri, tri.patches(), placed(tri.points(), readPlacement(dict)))
    );
    ng_surface_info info;
    surface_ = build(tri, file_, config, dict, info);
    const scalar seconds = std::chrono::duration<scalar>
    (
        std::chrono::steady_clock::now() - started
    ).count();

    Info<< "nagataContact: surface " << file_.name() << ": "
        << tri.size() << " triangles, " << info.n_edges << " edges ("
        << info.n_boundary_edges << " open, " << info.n_crease_edges
        << " creases, " << info.n_guarded_edges << " guarded), model "
        << modelNames()[config.model] << ", read and built in " << seconds
        << " s" << endl;
    if (info.n_extruded_triangles)
    {
        Info<< "nagataContact: surface " << file_.name()
            << ": extruded along ("
            << info.extrusion[0] << " " << info.extrusion[1] << " "
            << info.extrusion[2] << "), " << info.n_extruded_triangles
            << " strip triangles: the profile is swept exactly" << endl;
    }
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::nagataRigidSurface::~nagataRigidSurface()
{
    ng_surface_destroy(surface_);
}


// ************************************************************************* //

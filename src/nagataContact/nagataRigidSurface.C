/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "nagataRigidSurface.H"
#include "Time.H"
#include "triSurface.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(nagataRigidSurface, 0);
}


// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

Foam::label Foam::nagataRigidSurface::readChoice
(
    const dictionary& dict,
    const word& keyword,
    const wordList& allowed,
    const label deflt
)
{
    const entry* e = dict.findEntry(keyword, keyType::LITERAL);
    if (!e)
    {
        return deflt;
    }
    ITstream& is = e->stream();
    token tok(is);
    const label i = tok.isWord() ? allowed.find(tok.wordToken()) : -1;
    if (i < 0 || !is.eof())
    {
        string words;
        for (const word& w : allowed)
        {
            words += (words.empty() ? "" : " | ") + w;
        }
        FatalIOErrorInFunction(dict)
            << "keyword " << keyword << ": unknown value '"
            << e->stream().toString().c_str()
            << "'; allowed values: " << words.c_str() << nl
            << exit(FatalIOError);
    }
    return i;
}


Foam::scalar Foam::nagataRigidSurface::readScalar
(
    const dictionary& dict,
    const word& keyword,
    const scalar deflt,
    const scalar lo,
    const scalar hi,
    const bool loOpen,
    const bool hiOpen
)
{
    const entry* e = dict.findEntry(keyword, keyType::LITERAL);
    if (!e)
    {
        return deflt;
    }
    ITstream& is = e->stream();
    token tok(is);
    if (!tok.isNumber() || !is.eof())
    {
        FatalIOErrorInFunction(dict)
            << "keyword " << keyword << ": '" << e->stream().toString().c_str()
            << "' is not a number" << nl
            << exit(FatalIOError);
    }
    const scalar value = tok.number();
    const bool below = loOpen ? !(value > lo) : !(value >= lo);
    const bool above = hiOpen ? !(value < hi) : !(value <= hi);
    if (below || above || !std::isfinite(value))
    {
        FatalIOErrorInFunction(dict)
            << "keyword " << keyword << ": value " << value
            << " is outside the allowed range " << (loOpen ? "(" : "[")
            << lo << ", ";
        if (hi >= GREAT)
        {
            FatalIOError << "infinity)";
        }
        else
        {
            FatalIOError << hi << (hiOpen ? ")" : "]");
        }
        FatalIOError << nl
            << exit(FatalIOError);
    }
    return value;
}


ng_surface_config Foam::nagataRigidSurface::readConfig(const dictionary& dict)
{
    ng_surface_config cfg = ng_surface_config_default();
    cfg.model = ng_surface_model
    (
        readChoice(dict, "surfaceModel", wordList({"nagata", "flat"}), 0)
    );
    const ng_normal_weighting normals[] =
        {NG_NORMALS_ANGLE, NG_NORMALS_EQUAL, NG_NORMALS_AREA, NG_NORMALS_MAX,
         NG_NORMALS_FIT};
    cfg.normals = normals
    [
        readChoice
        (
            dict, "pointNormals",
            wordList({"angle", "equal", "area", "max", "fit"}), 0
        )
    ];
    cfg.feature_angle = readScalar(dict, "featureAngle", 60, 0, 180);
    cfg.flip_normals = dict.getOrDefault<bool>("flipNormals", false);
    return cfg;
}


const Foam::nagataRigidSurface& Foam::nagataRigidSurface::New
(
    const Time& runTime,
    const dictionary& dict
)
{
    const fileName name(dict.get<fileName>("surface"));
    const ng_surface_config cfg = readConfig(dict);

    const word key
    (
        "nagataRigidSurface:" + name.name()
      + ":" + Foam::name(int(cfg.model)) + Foam::name(int(cfg.normals))
      + ":" + Foam::name(cfg.feature_angle) + ":" + Foam::name(cfg.flip_normals)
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


ng_surface* Foam::nagataRigidSurface::build
(
    const triSurface& tri,
    const ng_surface_config& config,
    ng_surface_info& info
)
{
    const pointField& pts = tri.points();
    List<double> coords(3*pts.size());
    forAll(pts, i)
    {
        for (direction c = 0; c < 3; ++c)
        {
            coords[3*i + c] = pts[i][c];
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
    in.point_normals = nullptr;

    ng_surface* surf = nullptr;
    ng_surface_build(&in, &config, &surf, &info);
    return surf;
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
    if (!isFile(file_))
    {
        FatalIOErrorInFunction(dict)
            << "keyword surface: the surface file " << file_
            << " does not exist (surfaces are read from constant/triSurface)"
            << nl << exit(FatalIOError);
    }
    const triSurface tri(file_);
    if (tri.empty())
    {
        FatalIOErrorInFunction(dict)
            << "keyword surface: the surface file " << file_
            << " holds no triangles" << nl << exit(FatalIOError);
    }

    ng_surface_info info;
    surface_ = build(tri, config, info);
    const ng_status st = info.status;
    if (st != NG_OK)
    {
        const bool isPoint =
            st == NG_ERR_NONFINITE || st == NG_ERR_UNUSED_POINT
         || st == NG_ERR_DEGENERATE;
        FatalIOErrorInFunction(dict)
            << "surface file " << file_ << ": " << ng_strerror(st);
        if (info.bad_item >= 0)
        {
            FatalIOError
                << " (" << (isPoint ? "point " : "triangle ") << info.bad_item
                << ")";
        }
        FatalIOError << nl << exit(FatalIOError);
    }

    Info<< "nagataContact: surface " << file_.name() << ": "
        << tri.size() << " triangles, " << info.n_edges << " edges ("
        << info.n_boundary_edges << " open, " << info.n_crease_edges
        << " creases, " << info.n_guarded_edges << " guarded), model "
        << (config.model == NG_MODEL_FLAT ? "flat" : "nagata") << endl;
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::nagataRigidSurface::~nagataRigidSurface()
{
    ng_surface_destroy(surface_);
}


// ************************************************************************* //

/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "nagataFileNormals.H"
#include "nagataVtpReader.H"
#include "nagataObjReader.H"
#include "IFstream.H"
#include "IStringStream.H"

#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

using Key = std::array<double, 3>;
using NormalMap = std::map<Key, std::array<double, 3>>;

[[noreturn]] static void fail
(
    const Foam::dictionary& dict,
    const Foam::fileName& file,
    const std::string& what
)
{
    FatalIOErrorInFunction(dict)
        << "keyword pointNormals file: surface file " << file << ": "
        << what.c_str() << Foam::nl << Foam::exit(Foam::FatalIOError);
    std::abort();
}


// OBJ: the normal of each point from the vn its face corners name
// (nagataObjReader: the points the surface was built from)
static NormalMap readObj
(
    const Foam::fileName& file,
    const Foam::dictionary& dict,
    long& nConflicting
)
{
    const Foam::nagataObjReader::surface obj(Foam::nagataObjReader::read(file, dict));
    if (obj.normals.empty())
    {
        fail(dict, file, "it has no vertex normals (no face corner names a 'vn')");
    }
    NormalMap map;
    forAll(obj.points, i)
    {
        const Foam::vector& n = obj.normals[i];
        if (Foam::magSqr(n) > 0)
        {
            const Foam::point& x = obj.points[i];
            map.emplace(Key{{x.x(), x.y(), x.z()}}, std::array<double, 3>{{n.x(), n.y(), n.z()}});
        }
    }
    nConflicting = obj.nConflicting;
    return map;
}


// Legacy ASCII VTK: POINTS, then NORMALS or a FIELD array Normals in POINT_DATA
static NormalMap readVtk(const Foam::fileName& file, const Foam::dictionary& dict)
{
    std::ifstream is(file.c_str());
    std::string line;
    for (int i = 0; i < 3 && std::getline(is, line); ++i)
    {
        if (i == 2 && line.find("ASCII") == std::string::npos)
        {
            fail(dict, file, "normals are read from ASCII legacy VTK only");
        }
    }
    std::vector<Key> points, normals;
    std::string word;
    const auto readTriples = [&](std::vector<Key>& out, long n, const char* what)
    {
        out.resize(std::size_t(n));
        for (auto& x : out)
        {
            if (!(is >> x[0] >> x[1] >> x[2]))
            {
                fail(dict, file, std::string("fewer ") + what + " than announced");
            }
        }
    };
    long nPointData = -1;
    while (is >> word)
    {
        if (word == "POINTS")
        {
            long n;
            std::string type;
            is >> n >> type;
            readTriples(points, n, "points");
        }
        else if (word == "POINT_DATA")
        {
            is >> nPointData;
        }
        else if (word == "CELL_DATA")
        {
            nPointData = -1;
        }
        else if (nPointData >= 0 && word == "NORMALS")
        {
            std::string name, type;
            is >> name >> type;
            readTriples(normals, nPointData, "normals");
            break;
        }
        else if (nPointData >= 0 && word == "Normals")
        {
            long components, n;
            std::string type;
            if ((is >> components >> n >> type) && components == 3)
            {
                readTriples(normals, n, "normals");
                break;
            }
        }
    }
    if (normals.empty())
    {
        fail(dict, file, "it has no point normals (no NORMALS or Normals"
             " array in its POINT_DATA)");
    }
    if (normals.size() != points.size())
    {
        fail(dict, file, "it has " + std::to_string(normals.size())
             + " normals for " + std::to_string(points.size()) + " points");
    }
    NormalMap map;
    for (std::size_t i = 0; i < points.size(); ++i)
    {
        map.emplace(points[i], normals[i]);
    }
    return map;
}



// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::vectorField Foam::nagataFileNormals::read
(
    const fileName& file,
    const triSurface& tri,
    const dictionary& dict
)
{
    const word ext = file.ext();
    long nConflicting = 0;
    NormalMap map;
    if (nagataObjReader::isObj(file))
    {
        map = readObj(file, dict, nConflicting);
    }
    else if (ext == "vtk")
    {
        map = readVtk(file, dict);
    }
    else if (nagataVtpReader::isVtp(file))
    {
        const nagataVtpReader::surface vtp(nagataVtpReader::read(file, dict));
        if (vtp.normals.empty())
        {
            fail(dict, file, "it has no point normals (no 3-component Normals"
                 " array in its PointData)");
        }
        forAll(vtp.points, i)
        {
            const point& x = vtp.points[i];
            const vector& n = vtp.normals[i];
            map.emplace(Key{{x.x(), x.y(), x.z()}}, std::array<double, 3>{{n.x(), n.y(), n.z()}});
        }
    }
    else
    {
        fail(dict, file, "the format '." + ext + "' carries no vertex normals"
             " that are read; use .obj (vn), ASCII .vtk (NORMALS) or .vtp"
             " (Normals), or another pointNormals");
    }
    const pointField& pts = tri.points();
    vectorField normals(pts.size());
    forAll(pts, i)
    {
        const auto it = map.find(Key{{pts[i].x(), pts[i].y(), pts[i].z()}});
        if (it == map.end())
        {
            OStringStream os;
            os << pts[i];
            fail(dict, file, "point " + std::to_string(i) + " at "
                 + os.str() + " has no normal in the file");
        }
        const vector n(it->second[0], it->second[1], it->second[2]);
        if (!std::isfinite(n.x()) || !std::isfinite(n.y()) || !std::isfinite(n.z())
         || !(mag(n) > 0))
        {
            OStringStream os;
            os << pts[i];
            fail(dict, file, "the normal of point " + std::to_string(i)
                 + " at " + os.str() + " is zero or not finite");
        }
        normals[i] = n/mag(n);
    }
    if (nConflicting)
    {
        WarningInFunction
            << "surface file " << file << ": " << nConflicting
            << " face corners give their point another normal than an"
            << " earlier face (a crease in the file's normals); each point"
            << " keeps the first" << endl;
    }
    return normals;
}


// ************************************************************************* //

/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "nagataObjReader.H"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <strings.h>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

[[noreturn]] void fail
(
    const Foam::dictionary& dict,
    const Foam::fileName& file,
    const long lineNo,
    const std::string& what
)
{
    FatalIOErrorInFunction(dict)
        << "keyword surface: surface file " << file << ", line " << lineNo
        << ": " << what.c_str() << Foam::nl << Foam::exit(Foam::FatalIOError);
    std::abort();
}


// One finite number from ls, or an error naming what it is for
double number
(
    std::istringstream& ls,
    const Foam::dictionary& dict,
    const Foam::fileName& file,
    const long lineNo,
    const std::string& tag
)
{
    std::string word;
    if (!(ls >> word))
    {
        fail(dict, file, lineNo, "'" + tag + "' needs three numbers");
    }
    char* end = nullptr;
    errno = 0;
    const double x = std::strtod(word.c_str(), &end);
    if (end == word.c_str() || *end != '\0')
    {
        fail(dict, file, lineNo, "'" + word + "' in '" + tag + "' is no number");
    }
    if (!std::isfinite(x) || errno == ERANGE)
    {
        fail(dict, file, lineNo, "'" + word + "' in '" + tag
             + "' is not a finite number (NaN, Inf or out of range)");
    }
    return x;
}


// The 0-based index an OBJ index text names among count items defined so
// far (1-based, or negative counting back from the last), or an error
long objIndex
(
    const std::string& text,
    const long count,
    const std::string& corner,
    const char* what,
    const Foam::dictionary& dict,
    const Foam::fileName& file,
    const long lineNo
)
{
    char* end = nullptr;
    const long i = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0')
    {
        fail(dict, file, lineNo, "face corner '" + corner + "': the " + what
             + " index '" + text + "' is no integer");
    }
    const long k = i < 0 ? count + i : i - 1;
    if (i == 0 || k < 0 || k >= count)
    {
        fail(dict, file, lineNo, "face corner '" + corner + "' names " + what
             + " " + text + ", but " + std::to_string(count)
             + " are defined before it");
    }
    return k;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

bool Foam::nagataObjReader::isObj(const fileName& file)
{
    return strcasecmp(file.ext().c_str(), "obj") == 0;
}


Foam::nagataObjReader::surface Foam::nagataObjReader::read
(
    const fileName& file,
    const dictionary& dict
)
{
    std::ifstream is(file.c_str());
    if (!is)
    {
        FatalIOErrorInFunction(dict)
            << "keyword surface: surface file " << file << " cannot be opened"
            << nl << exit(FatalIOError);
    }
    std::vector<point> points;
    std::vector<vector> normals;
    std::vector<long> normalOf;
    std::vector<labelledTri> triangles;
    label region = 0, facesInRegion = 0, nConflicting = 0;
    bool anyNormal = false;
    std::string line;
    long lineNo = 0;
    while (std::getline(is, line))
    {
        ++lineNo;
        std::istringstream ls(line);
        std::string tag;
        if (!(ls >> tag) || tag[0] == '#')
        {
            continue;
        }
        if (tag == "v" || tag == "vn")
        {
            const double x = number(ls, dict, file, lineNo, tag);
            const double y = number(ls, dict, file, lineNo, tag);
            const double z = number(ls, dict, file, lineNo, tag);
            if (tag == "v")
            {
                points.push_back(point(x, y, z));
                normalOf.push_back(-1);
            }
            else
            {
                normals.push_back(vector(x, y, z));
            }
        }
        else if (tag == "g" || tag == "o")
        {
            // a group or object after faces starts a new region
            if (facesInRegion > 0)
            {
                ++region;
                facesInRegion = 0;
            }
        }
        else if (tag == "f")
        {
            std::vector<label> corners;
            std::string corner;
            while (ls >> corner)
            {
                const std::size_t a = corner.find('/');
                const long v = objIndex
                (
                    corner.substr(0, a), long(points.size()), corner, "vertex",
                    dict, file, lineNo
                );
                const std::size_t b =
                    a == std::string::npos ? a : corner.find('/', a + 1);
                if (b != std::string::npos && b + 1 < corner.size())
                {
                    const long n = objIndex
                    (
                        corner.substr(b + 1), long(normals.size()), corner,
                        "normal", dict, file, lineNo
                    );
                    anyNormal = true;
                    if (normalOf[v] < 0)
                    {
                        normalOf[v] = n;
                    }
                    else if
                    (
                        normalOf[v] != n && normals[normalOf[v]] != normals[n]
                    )
                    {
                        ++nConflicting;
                    }
                }
                corners.push_back(label(v));
            }
            if (corners.size() < 3)
            {
                fail(dict, file, lineNo, "a face needs three or more corners, this"
                     " one has " + std::to_string(corners.size()));
            }
            for (std::size_t k = 1; k + 1 < corners.size(); ++k)
            {
                triangles.push_back
                (
                    labelledTri(corners[0], corners[k], corners[k + 1], region)
                );
                ++facesInRegion;
            }
        }
    }

    surface out;
    out.points = pointField(points.size());
    forAll(out.points, i)
    {
        out.points[i] = points[i];
    }
    out.triangles = List<labelledTri>(triangles.size());
    forAll(out.triangles, i)
    {
        out.triangles[i] = triangles[i];
    }
    if (anyNormal)
    {
        out.normals = vectorField(points.size(), Zero);
        forAll(out.normals, i)
        {
            if (normalOf[i] >= 0)
            {
                out.normals[i] = normals[normalOf[i]];
            }
        }
    }
    out.nConflicting = nConflicting;
    return out;
}


// ************************************************************************* //

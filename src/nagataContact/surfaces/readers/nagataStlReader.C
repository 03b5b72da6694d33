/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "nagataStlReader.H"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <strings.h>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// What OpenFOAM's STL reader could not say: it takes a file for binary only
// when its size matches the triangle count in the header, and otherwise
// parses it as ASCII, where binary bytes crash the scanner.  So: a
// file not starting with "solid" must hold the 84-byte header and 50 bytes per
// announced triangle, with finite coordinates; one starting with "solid"
// must be text.
// Returns whether the file is ASCII.
bool checkStl
(
    const Foam::fileName& file,
    const std::string& bytes,
    const Foam::dictionary& dict
)
{
    using namespace Foam;
    std::size_t pos = 0;
    while (pos < bytes.size() && pos < 80 && std::isspace(bytes[pos]))
    {
        ++pos;
    }
    const bool solid =
        bytes.size() >= pos + 5
     && strncasecmp(bytes.c_str() + pos, "solid", 5) == 0;
    if (bytes.empty())
    {
        FatalIOErrorInFunction(dict)
            << "surface file " << file << " is empty" << nl
            << exit(FatalIOError);
    }
    if (!solid)
    {
        if (bytes.size() < 84)
        {
            FatalIOErrorInFunction(dict)
                << "surface file " << file << ": neither an ASCII STL (it does"
                << " not start with 'solid') nor a binary STL (" << bytes.size()
                << " bytes, shorter than the 84-byte header)" << nl
                << exit(FatalIOError);
        }
        uint32_t nTris = 0;
        std::memcpy(&nTris, bytes.data() + 80, 4);
        const double expected = 84 + 50.0*nTris;
        if (bytes.size() < expected)
        {
            FatalIOErrorInFunction(dict)
                << "surface file " << file << ": truncated binary STL: its"
                << " header announces " << nTris << " triangles ("
                << expected << " bytes), the file has " << bytes.size()
                << " bytes" << nl << exit(FatalIOError);
        }
        // the reader merges points by sorting them: NaN or Inf traps
        for (uint32_t t = 0; t < nTris; ++t)
        {
            for (int k = 0; k < 9; ++k)
            {
                float x;
                std::memcpy(&x, bytes.data() + 84 + 50*std::size_t(t) + 12 + 4*k, 4);
                if (!std::isfinite(x))
                {
                    FatalIOErrorInFunction(dict)
                        << "surface file " << file << ": binary STL triangle "
                        << t << " (counting from 0), corner " << k/3
                        << ": non-finite coordinate " << x << nl
                        << exit(FatalIOError);
                }
            }
        }
        return false;
    }
    for (std::size_t i = 0; i < bytes.size(); ++i)
    {
        const unsigned char c = bytes[i];
        if (c == 0 || (c < 32 && !std::isspace(c)) || c == 127)
        {
            FatalIOErrorInFunction(dict)
                << "surface file " << file << ": starts with 'solid' as an"
                << " ASCII STL does, but holds binary data (byte " << i
                << "): a damaged file, or a binary STL whose header begins"
                << " with 'solid' (change the first 5 bytes)" << nl
                << exit(FatalIOError);
        }
    }
    return true;
}



// Corners (3 per triangle, double) and a region per triangle
struct soup
{
    std::vector<double> corners;
    std::vector<int> regions;
};


void syntaxError
(
    const Foam::fileName& file,
    const Foam::dictionary& dict,
    const int line,
    const std::string& what
)
{
    using namespace Foam;
    FatalIOErrorInFunction(dict)
        << "surface file " << file << " could not be read: line " << line
        << ": " << what.c_str() << nl << exit(FatalIOError);
}


// The next token of is, a finite number, or a syntax error at line.
double readNumber
(
    std::istringstream& is,
    const Foam::fileName& file,
    const Foam::dictionary& dict,
    const int line,
    const std::string& context
)
{
    std::string token;
    if (!(is >> token))
    {
        syntaxError(file, dict, line, context + ": a number is missing");
    }
    char* end = nullptr;
    const double x = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != 0 || !std::isfinite(x))
    {
        syntaxError(file, dict, line, context + ": '" + token + "' is not a finite number");
    }
    return x;
}


// The ASCII grammar, loosely: solid [name] { facet normal x y z outer loop
// vertex x y z (three times) endloop endfacet } endsolid [name], repeated;
// each solid a region.
soup readAscii
(
    const Foam::fileName& file,
    const std::string& bytes,
    const Foam::dictionary& dict
)
{
    soup s;
    std::istringstream text(bytes);
    std::string lineText;
    int line = 0, region = -1, inLoop = 0;
    auto number = [&](std::istringstream& is, const std::string& context)
    {
        return readNumber(is, file, dict, line, context);
    };
    while (std::getline(text, lineText))
    {
        ++line;
        std::istringstream is(lineText);
        std::string word;
        if (!(is >> word))
        {
            continue;
        }
        std::transform(word.begin(), word.end(), word.begin(), ::tolower);
        if (word == "solid")
        {
            ++region;
            continue;           // the rest of the line is the solid's name
        }
        if (word == "endsolid" || word == "endfacet")
        {
            continue;
        }
        if (word == "facet")
        {
            std::string normal;
            if (!(is >> normal))
            {
                syntaxError(file, dict, line, "'facet' without 'normal'");
            }
            for (int k = 0; k < 3; ++k)
            {
                number(is, "facet normal");
            }
            continue;
        }
        if (word == "outer")
        {
            inLoop = 0;
            continue;
        }
        if (word == "vertex")
        {
            for (int k = 0; k < 3; ++k)
            {
                s.corners.push_back(number(is, "vertex"));
            }
            ++inLoop;
            continue;
        }
        if (word == "endloop")
        {
            if (inLoop != 3)
            {
                syntaxError
                (
                    file, dict, line,
                    "a loop of " + std::to_string(inLoop) + " vertices, not 3"
                );
            }
            s.regions.push_back(std::max(region, 0));
            continue;
        }
        syntaxError(file, dict, line, "unexpected '" + word + "'");
    }
    if (s.corners.size() != 9*s.regions.size())
    {
        syntaxError(file, dict, line, "the last loop is not closed (endloop)");
    }
    return s;
}


soup readBinary(const std::string& bytes)
{
    soup s;
    uint32_t nTris = 0;
    std::memcpy(&nTris, bytes.data() + 80, 4);
    s.corners.reserve(9*std::size_t(nTris));
    s.regions.assign(nTris, 0);
    for (uint32_t t = 0; t < nTris; ++t)
    {
        for (int k = 0; k < 9; ++k)
        {
            float x;
            std::memcpy(&x, bytes.data() + 84 + 50*std::size_t(t) + 12 + 4*k, 4);
            s.corners.push_back(x);
        }
    }
    return s;
}


// Points with the same three coordinates merged, in the order first seen.
Foam::triSurface merge(const soup& s)
{
    using namespace Foam;
    const std::size_t n = s.corners.size()/3;
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        order[i] = i;
    }
    auto less = [&](std::size_t a, std::size_t b)
    {
        return std::lexicographical_compare
        (
            &s.corners[3*a], &s.corners[3*a] + 3, &s.corners[3*b], &s.corners[3*b] + 3
        );
    };
    std::stable_sort(order.begin(), order.end(), less);
    std::vector<label> first(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        const bool same = i > 0 && !less(order[i - 1], order[i]);
        first[order[i]] = same ? first[order[i - 1]] : label(order[i]);
    }
    std::vector<label> index(n, -1);
    DynamicList<point> points;
    List<labelledTri> tris(n/3);
    for (std::size_t i = 0; i < n; ++i)
    {
        label& p = index[first[i]];
        if (p < 0)
        {
            p = points.size();
            points.append(point(s.corners[3*i], s.corners[3*i + 1], s.corners[3*i + 2]));
        }
        tris[i/3][i%3] = p;
    }
    forAll(tris, t)
    {
        tris[t].region() = s.regions[t];
    }
    return triSurface(tris, pointField(points));
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

bool Foam::nagataStlReader::isStl(const fileName& file)
{
    const word ext = file.ext();
    return strcasecmp(ext.c_str(), "stl") == 0 || strcasecmp(ext.c_str(), "stlb") == 0;
}


Foam::triSurface Foam::nagataStlReader::read
(
    const fileName& file,
    const dictionary& dict
)
{
    std::ifstream is(file, std::ios::binary);
    const std::string bytes
    (
        (std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>()
    );
    const bool ascii = checkStl(file, bytes, dict);
    return merge(ascii ? readAscii(file, bytes, dict) : readBinary(bytes));
}


// ************************************************************************* //

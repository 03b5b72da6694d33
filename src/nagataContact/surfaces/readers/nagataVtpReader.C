/*---------------------------------------------------------------------------*\
  nagataContact: finite-volume contact with Nagata-smoothed rigid surfaces
\*---------------------------------------------------------------------------*/

#include "nagataVtpReader.H"

#include <zlib.h>

#include <cstdint>
#include <cstdlib>
#include <cctype>
#include <new>
#include <stdexcept>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <strings.h>
#include <utility>
#include <vector>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

[[noreturn]] void fail
(
    const Foam::dictionary& dict,
    const Foam::fileName& file,
    const std::string& what
)
{
    FatalIOErrorInFunction(dict)
        << "surface file " << file << ": " << what.c_str() << Foam::nl
        << Foam::exit(Foam::FatalIOError);
    std::abort();
}


// One XML start tag: its name, attributes and where its content begins
struct tag
{
    std::string name;
    std::map<std::string, std::string> attributes;
    std::size_t contentBegin = std::string::npos;

    std::string get(const std::string& key, const std::string& def = "") const
    {
        const auto it = attributes.find(key);
        return it == attributes.end() ? def : it->second;
    }
};


// The next start tag named name at or after pos (npos: none)
tag findTag(const std::string& text, const std::string& name, std::size_t pos)
{
    tag t;
    for (;;)
    {
        pos = text.find("<" + name, pos);
        if (pos == std::string::npos)
        {
            return t;
        }
        const char next = text[pos + 1 + name.size()];
        if (next == ' ' || next == '>' || next == '/' || next == '\n' || next == '\t')
        {
            break;
        }
        ++pos;
    }
    const std::size_t end = text.find('>', pos);
    if (end == std::string::npos)
    {
        return t;   // a tag cut short: as if absent
    }
    std::size_t i = pos + 1 + name.size();
    while (i < end)
    {
        while (i < end && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
        const std::size_t eq = text.find('=', i);
        if (eq == std::string::npos || eq > end) break;
        std::string key = text.substr(i, eq - i);
        while (!key.empty() && std::isspace(static_cast<unsigned char>(key.back()))) key.pop_back();
        std::size_t q = eq + 1;
        while (q < end && std::isspace(static_cast<unsigned char>(text[q]))) ++q;
        const char quote = text[q];
        const std::size_t close = text.find(quote, q + 1);
        if (close == std::string::npos || close > end) break;
        t.attributes[key] = text.substr(q + 1, close - q - 1);
        i = close + 1;
    }
    t.name = name;
    t.contentBegin = end + 1;
    return t;
}


std::string base64Decode(const char* s, std::size_t n)
{
    static int table[256];
    static bool ready = false;
    if (!ready)
    {
        const char* a =
            "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        for (int& v : table) v = -1;
        for (int i = 0; i < 64; ++i) table[static_cast<unsigned char>(a[i])] = i;
        ready = true;
    }
    std::string out;
    unsigned value = 0;
    int bits = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        const int v = table[static_cast<unsigned char>(s[i])];
        if (v < 0)
        {
            continue;   // whitespace, padding
        }
        value = (value << 6) | unsigned(v);
        bits += 6;
        if (bits >= 8)
        {
            bits -= 8;
            out.push_back(char((value >> bits) & 0xff));
        }
    }
    return out;
}


// Number of base64 characters, whitespace skipped, that encode n bytes
// (padded), counted from s: the position after them
std::size_t base64Skip(const char* s, std::size_t avail, std::size_t nBytes)
{
    const std::size_t chars = 4*((nBytes + 2)/3);
    std::size_t seen = 0, i = 0;
    for (; i < avail && seen < chars; ++i)
    {
        if (!std::isspace(static_cast<unsigned char>(s[i]))) ++seen;
    }
    return i;
}


// The file's text and the settings of its VTKFile element, and the
// decoding of its DataArrays
struct reader
{
    const Foam::fileName& file;
    const Foam::dictionary& dict;
    std::string text;
    std::size_t headerBytes = 4;
    bool zlib = false;
    std::size_t appended = std::string::npos;   // first byte after '_'
    bool appendedBase64 = false;

    reader(const Foam::fileName& f, const Foam::dictionary& d, std::string t)
    :
        file(f), dict(d), text(std::move(t))
    {}

    // What a binary array's header says: its own length in bytes, the data's
    // length and, compressed, the blocks' sizes
    struct arrayHeader
    {
        std::size_t H = 0;
        std::vector<std::size_t> sizes;
        std::size_t blockSize = 0, lastSize = 0, D = 0;
    };

    std::uint64_t headerInt(const std::string& bytes, std::size_t i) const;
    std::string bytesAt
    (
        const char* s, std::size_t avail, bool base64, std::size_t from, std::size_t n
    ) const;
    std::size_t dataStream
    (
        const char* s, std::size_t avail, bool base64, std::size_t H
    ) const;
    arrayHeader header(const char* s, std::size_t avail, bool base64) const;
    std::string inflate(const std::string& data, const arrayHeader& h) const;
    std::string decode(const char* s, std::size_t avail, bool base64) const;
    std::string encoded
    (
        const tag& array, const std::string& format, std::size_t close
    ) const;
    template<class T>
    static void convert(const std::string& bytes, std::vector<double>& out);
    void convertType
    (
        const std::string& type, const std::string& bytes, std::vector<double>& out
    ) const;
    std::vector<double> values(const tag& array) const;
    tag array(std::size_t begin, const std::string& section, const std::string& name) const;
};


// Integer i of a binary array's header (headerBytes each)
std::uint64_t reader::headerInt(const std::string& bytes, std::size_t i) const
{
    if (bytes.size() < (i + 1)*headerBytes)
    {
        fail(dict, file, "a binary array is shorter than its header");
    }
    if (headerBytes == 4)
    {
        std::uint32_t v;
        std::memcpy(&v, bytes.data() + 4*i, 4);
        return v;
    }
    std::uint64_t v;
    std::memcpy(&v, bytes.data() + 8*i, 8);
    return v;
}


// The bytes [from, from + n) of the stream that starts at s (avail
// characters or bytes, base64 or raw)
std::string reader::bytesAt
(
    const char* s, std::size_t avail, bool base64, std::size_t from, std::size_t n
) const
{
    if (!base64)
    {
        if (from + n > avail) fail(dict, file, "a binary array is truncated");
        return std::string(s + from, n);
    }
    const std::size_t used = base64Skip(s, avail, from + n);
    std::string all = base64Decode(s, used);
    if (all.size() < from + n) fail(dict, file, "a binary array is truncated");
    return all.substr(from, n);
}


// VTK encodes the header and the data as two base64 streams (the header's
// padded with '='), OpenFOAM as one: told apart by that padding.  With the
// header's length H known, where the data's own stream starts, or 0 when
// there is one stream
std::size_t reader::dataStream
(
    const char* s, std::size_t avail, bool base64, std::size_t H
) const
{
    if (!base64 || H % 3 == 0) return 0;
    const std::size_t end = base64Skip(s, avail, H);
    if (end == 0 || s[end - 1] != '=') return 0;
    return end;
}


// The header of a binary array at s: one integer, the data's length, or,
// compressed, the number of blocks, the block size, the last block's size
// and each block's compressed size
reader::arrayHeader reader::header
(
    const char* s, std::size_t avail, bool base64
) const
{
    arrayHeader h;
    h.H = headerBytes;
    if (!zlib)
    {
        h.D = std::size_t(headerInt(bytesAt(s, avail, base64, 0, headerBytes), 0));
        return h;
    }
    const std::string first = bytesAt(s, avail, base64, 0, 3*headerBytes);
    const std::size_t nBlocks = std::size_t(headerInt(first, 0));
    h.blockSize = std::size_t(headerInt(first, 1));
    h.lastSize = std::size_t(headerInt(first, 2));
    h.H = (3 + nBlocks)*headerBytes;
    const std::string head = bytesAt(s, avail, base64, 0, h.H);
    for (std::size_t b = 0; b < nBlocks; ++b)
    {
        h.sizes.push_back(std::size_t(headerInt(head, 3 + b)));
        h.D += h.sizes.back();
    }
    return h;
}


// deflate's largest ratio of inflated to compressed size (about 1032:1)
static const std::size_t maxInflation = 1032;


// The compressed data's blocks inflated one by one (each blockSize bytes,
// the last lastSize when not 0) and joined
std::string reader::inflate(const std::string& data, const arrayHeader& h) const
{
    const std::vector<std::size_t>& sizes = h.sizes;
    std::string out;
    std::size_t at = 0;
    for (std::size_t b = 0; b < sizes.size(); ++b)
    {
        uLongf size = uLongf(b + 1 == sizes.size() && h.lastSize ? h.lastSize : h.blockSize);
        if (size > maxInflation*sizes[b] + 1024)
        {
            // a corrupt header: allocated, the block would exhaust the
            // memory, and OpenFOAM's new handler aborts before bad_alloc
            fail(dict, file, "a zlib-compressed array's block size is beyond what its data can inflate to (a corrupt header)");
        }
        std::string block(size, '\0');
        if
        (
            uncompress
            (
                reinterpret_cast<Bytef*>(&block[0]), &size,
                reinterpret_cast<const Bytef*>(data.data() + at), uLong(sizes[b])
            ) != Z_OK
        )
        {
            fail(dict, file, "a zlib-compressed array does not inflate");
        }
        block.resize(size);
        out += block;
        at += sizes[b];
    }
    return out;
}


// The raw bytes of a binary array from its encoded form at s (avail
// characters or bytes), base64 or raw: the header, then the data from the
// data's own base64 stream or after the header in the same one, inflated
// when compressed
std::string reader::decode(const char* s, std::size_t avail, bool base64) const
{
    const arrayHeader h = header(s, avail, base64);
    const std::size_t dataChars = dataStream(s, avail, base64, h.H);
    std::string data;
    if (dataChars)
    {
        const std::string all = base64Decode(s + dataChars, base64Skip(s + dataChars, avail - dataChars, h.D));
        if (all.size() < h.D) fail(dict, file, "a binary array is truncated");
        data = all.substr(0, h.D);
    }
    else
    {
        data = bytesAt(s, avail, base64, h.H, h.D);
    }
    if (!zlib)
    {
        return data;
    }
    return inflate(data, h);
}


// The raw bytes of a binary or appended DataArray (close: where its
// inline content ends)
std::string reader::encoded
(
    const tag& array, const std::string& format, std::size_t close
) const
{
    if (format == "binary")
    {
        return decode(text.data() + array.contentBegin, close - array.contentBegin, true);
    }
    else if (format == "appended")
    {
        if (appended == std::string::npos)
        {
            fail(dict, file, "an appended array but no AppendedData");
        }
        const std::size_t offset = std::strtoull(array.get("offset", "0").c_str(), nullptr, 10);
        if (appended + offset > text.size())
        {
            fail(dict, file, "an appended array's offset is beyond the file");
        }
        return decode
        (
            text.data() + appended + offset, text.size() - appended - offset,
            appendedBase64
        );
    }
    fail(dict, file, "DataArray format '" + format + "' is not known");
}


// bytes as values of type T, converted to doubles
template<class T>
void reader::convert(const std::string& bytes, std::vector<double>& out)
{
    const std::size_t n = bytes.size()/sizeof(T);
    out.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        T v;
        std::memcpy(&v, bytes.data() + i*sizeof(T), sizeof(T));
        out[i] = double(v);
    }
}


// bytes as values of the DataArray type named type, converted to doubles
void reader::convertType
(
    const std::string& type, const std::string& bytes, std::vector<double>& out
) const
{
    if (type == "Float32") convert<float>(bytes, out);
    else if (type == "Float64") convert<double>(bytes, out);
    else if (type == "Int8") convert<std::int8_t>(bytes, out);
    else if (type == "UInt8") convert<std::uint8_t>(bytes, out);
    else if (type == "Int16") convert<std::int16_t>(bytes, out);
    else if (type == "UInt16") convert<std::uint16_t>(bytes, out);
    else if (type == "Int32") convert<std::int32_t>(bytes, out);
    else if (type == "UInt32") convert<std::uint32_t>(bytes, out);
    else if (type == "Int64") convert<std::int64_t>(bytes, out);
    else if (type == "UInt64") convert<std::uint64_t>(bytes, out);
    else fail(dict, file, "DataArray type '" + type + "' is not known");
}


// The values of a DataArray as doubles
std::vector<double> reader::values(const tag& array) const
{
    if (array.contentBegin == std::string::npos)
    {
        fail(dict, file, "a DataArray is missing or cut short");
    }
    const std::string type = array.get("type");
    const std::string format = array.get("format", "ascii");
    std::vector<double> out;
    const std::size_t close = text.find("</DataArray>", array.contentBegin);
    if (format != "appended" && close == std::string::npos)
    {
        fail(dict, file, "a DataArray is not closed (a truncated file)");
    }
    if (format == "ascii")
    {
        const std::size_t end = close;
        std::istringstream is(text.substr(array.contentBegin, end - array.contentBegin));
        double x;
        while (is >> x) out.push_back(x);
        return out;
    }
    const std::string bytes = encoded(array, format, close);
    convertType(type, bytes, out);
    return out;
}


// The DataArray named name inside the section starting at begin (up to
// its closing tag), or the first one when name is empty
tag reader::array
(
    std::size_t begin, const std::string& section, const std::string& name
) const
{
    const std::size_t end = text.find("</" + section + ">", begin);
    for (tag t = findTag(text, "DataArray", begin);
         t.contentBegin != std::string::npos && t.contentBegin < end;
         t = findTag(text, "DataArray", t.contentBegin))
    {
        if (name.empty() || t.get("Name") == name)
        {
            return t;
        }
    }
    return tag();
}


// The VTKFile element: a PolyData, little-endian; its header type and
// compressor, and where the appended data start (after the '_') and how
// they are encoded
tag readRoot(reader& r)
{
    const tag root = findTag(r.text, "VTKFile", 0);
    if (root.contentBegin == std::string::npos || root.get("type") != "PolyData")
    {
        fail(r.dict, r.file, "not a VTK XML PolyData file (no <VTKFile type=\"PolyData\">)");
    }
    if (root.get("byte_order", "LittleEndian") != "LittleEndian")
    {
        fail(r.dict, r.file, "big-endian data is not read");
    }
    r.headerBytes = root.get("header_type", "UInt32") == "UInt64" ? 8 : 4;
    const std::string compressor = root.get("compressor");
    r.zlib = compressor == "vtkZLibDataCompressor";
    if (!compressor.empty() && !r.zlib)
    {
        fail(r.dict, r.file, "compressor " + compressor + " is not read (only vtkZLibDataCompressor)");
    }
    const tag appended = findTag(r.text, "AppendedData", 0);
    if (appended.contentBegin != std::string::npos)
    {
        r.appended = r.text.find('_', appended.contentBegin);
        r.appended += r.appended == std::string::npos ? 0 : 1;
        r.appendedBase64 = appended.get("encoding", "raw") == "base64";
    }
    return root;
}


// The Piece's NumberOfPoints, within what a label can index three times
Foam::label numberOfPoints(const reader& r, const tag& piece)
{
    const long nPointsRead = std::atol(piece.get("NumberOfPoints", "0").c_str());
    if (nPointsRead < 0 || nPointsRead > long(Foam::labelMax/3))
    {
        fail(r.dict, r.file, "NumberOfPoints " + std::to_string(nPointsRead) + " is out of range");
    }
    return Foam::label(nPointsRead);
}


// The polygons (connectivity conn, ends offs) split into triangles as fans
// from their first point, every index checked against nPoints, into
// triangles
void fanTriangles
(
    const reader& r,
    const std::vector<double>& conn,
    const std::vector<double>& offs,
    const Foam::label nPoints,
    Foam::List<Foam::labelledTri>& triangles
)
{
    using namespace Foam;
    DynamicList<labelledTri> tris;
    std::size_t first = 0;
    for (const double o : offs)
    {
        const std::size_t last = std::size_t(o);
        if (last > conn.size() || last < first)
        {
            fail(r.dict, r.file, "a polygon offset is out of range");
        }
        for (std::size_t k = first + 2; k < last; ++k)
        {
            const label a = label(conn[first]), b = label(conn[k - 1]), c = label(conn[k]);
            if (a < 0 || b < 0 || c < 0 || a >= nPoints || b >= nPoints || c >= nPoints)
            {
                fail(r.dict, r.file, "a polygon names a point beyond the " + std::to_string(nPoints));
            }
            tris.append(labelledTri(a, b, c, 0));
        }
        first = last;
    }
    triangles.transfer(tris);
}


// The point normals, when the Piece's PointData holds a 3-component array
// of the name its Normals attribute gives (default Normals); else none
void readNormals
(
    const reader& r,
    const tag& piece,
    const Foam::label nPoints,
    Foam::vectorField& normals
)
{
    using namespace Foam;
    const tag pointData = findTag(r.text, "PointData", piece.contentBegin);
    if (pointData.contentBegin == std::string::npos)
    {
        return;
    }
    const std::string name = pointData.get("Normals", "Normals");
    const tag normalsArray = r.array(pointData.contentBegin, "PointData", name);
    if (normalsArray.contentBegin != std::string::npos && normalsArray.get("NumberOfComponents") == "3")
    {
        const std::vector<double> n = r.values(normalsArray);
        if (long(n.size()) != 3*nPoints)
        {
            fail(r.dict, r.file, "its Normals hold " + std::to_string(n.size())
                 + " values for " + std::to_string(nPoints) + " points");
        }
        normals.setSize(nPoints);
        for (label i = 0; i < nPoints; ++i)
        {
            normals[i] = vector(n[3*i], n[3*i + 1], n[3*i + 2]);
        }
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

bool Foam::nagataVtpReader::isVtp(const fileName& file)
{
    return strcasecmp(file.ext().c_str(), "vtp") == 0;
}


static Foam::nagataVtpReader::surface readVtp
(
    const Foam::fileName& file,
    const Foam::dictionary& dict
);

Foam::nagataVtpReader::surface Foam::nagataVtpReader::read
(
    const fileName& file,
    const dictionary& dict
)
{
    // a defect the checks above missed is still an error naming the file
    try
    {
        return readVtp(file, dict);
    }
    catch (const std::logic_error& err)
    {
        fail(dict, file, std::string("could not be read: ") + err.what());
    }
    catch (const std::bad_alloc&)
    {
        fail(dict, file, "could not be read: its sizes exceed the memory");
    }
}


static Foam::nagataVtpReader::surface readVtp
(
    const Foam::fileName& file,
    const Foam::dictionary& dict
)
{
    using namespace Foam;
    using nagataVtpReader::surface;
    std::ifstream is(file, std::ios::binary);
    reader r
    (
        file, dict,
        std::string
        (
            (std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>()
        )
    );
    const tag root = readRoot(r);
    const tag piece = findTag(r.text, "Piece", root.contentBegin);
    const tag points = findTag(r.text, "Points", piece.contentBegin);
    const tag polys = findTag(r.text, "Polys", piece.contentBegin);
    if (piece.contentBegin == std::string::npos || points.contentBegin == std::string::npos)
    {
        fail(dict, file, "no <Piece> with <Points>");
    }
    const label nPoints = numberOfPoints(r, piece);
    const std::vector<double> x = r.values(r.array(points.contentBegin, "Points", ""));
    if (long(x.size()) != 3*nPoints)
    {
        fail(dict, file, "its Points hold " + std::to_string(x.size()) + " values for "
             + std::to_string(nPoints) + " points");
    }
    if (polys.contentBegin == std::string::npos)
    {
        fail(dict, file, "no <Polys>: the file holds no triangles");
    }
    const std::vector<double> conn = r.values(r.array(polys.contentBegin, "Polys", "connectivity"));
    const std::vector<double> offs = r.values(r.array(polys.contentBegin, "Polys", "offsets"));

    surface s;
    s.points.setSize(nPoints);
    for (label i = 0; i < nPoints; ++i)
    {
        s.points[i] = point(x[3*i], x[3*i + 1], x[3*i + 2]);
    }
    fanTriangles(r, conn, offs, nPoints, s.triangles);
    readNormals(r, piece, nPoints, s.normals);
    return s;
}


// ************************************************************************* //

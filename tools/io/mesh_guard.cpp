// Pre-scan of mesh files before OpenMesh reads them (see mesh_guard.h and mesh_reader.h).
//
// Each guard mirrors how OpenMesh 9.0 consumes its format (token-based ASCII OFF and PLY, fixed
// records in the binary variants) so that "the guard accepts" means "OpenMesh will read exactly
// this". OBJ no longer goes through OpenMesh: obj_reader.cpp reads it in one pass. The walks are bounded by
// the bytes present, never by a declared count, so a header claiming a billion elements costs nothing;
// nothing is allocated per element except the per-face size and line that the reader compares with OpenMesh's
// result.
#include "mesh_guard.h"

#include "big_buffers.h"
#include "text_scan.h"

#include <algorithm>
#include <bit>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

namespace hamstrip::io::detail
{
namespace
{

constexpr uint64_t max_count = 0xfffffffeu; // the core indexes with uint32 (invalid_index reserved)

GuardResult fail(std::string message)
{
    GuardResult r;
    r.error = std::move(message);
    return r;
}

// Whitespace-separated tokens across lines, as istream >> reads them, with the line of each.
struct Tokens
{
    std::string_view s;
    size_t pos = 0;
    uint64_t line = 1; // line of the last token returned

    std::string_view next()
    {
        while (pos < s.size() && is_space(s[pos]))
        {
            if (s[pos] == '\n') ++line;
            ++pos;
        }
        size_t b = pos;
        while (pos < s.size() && !is_space(s[pos]))
            ++pos;
        return s.substr(b, pos - b);
    }
    // True when only blanks remain before the end of the current line.
    bool line_rest_blank() const
    {
        for (size_t i = pos; i < s.size() && s[i] != '\n'; ++i)
            if (!is_blank(s[i])) return false;
        return true;
    }
    // Number of tokens left on the current line.
    size_t line_rest_tokens() const
    {
        size_t n = 0;
        for (size_t i = pos; i < s.size() && s[i] != '\n';)
        {
            while (i < s.size() && is_blank(s[i]))
                ++i;
            if (i >= s.size() || s[i] == '\n') break;
            ++n;
            while (i < s.size() && !is_space(s[i]))
                ++i;
        }
        return n;
    }
    // Consumes the rest of the current line (std::getline).
    void skip_line()
    {
        while (pos < s.size() && s[pos] != '\n')
            ++pos;
        if (pos < s.size())
        {
            ++pos;
            ++line;
        }
    }
};

uint32_t clamp_line(uint64_t line)
{
    return uint32_t(std::min<uint64_t>(line, 0xffffffffu));
}

// ---------------------------------------------------------------------------------------------
// Binary reading helpers
// ---------------------------------------------------------------------------------------------

template <typename T> T load(const char* p, bool big_endian)
{
    unsigned char b[sizeof(T)];
    std::memcpy(b, p, sizeof(T));
    if (big_endian != (std::endian::native == std::endian::big)) std::reverse(b, b + sizeof(T));
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
}

} // namespace

// ---------------------------------------------------------------------------------------------
// OFF: OpenMesh takes the first line as the keyword ([ST][C][N][4][n]OFF [BINARY]) and reads the
// counts from what follows it with istream >>; there is no comment handling. Vertices are three
// floats (plus a normal for N) and the rest of their line; faces are a count and that many indices
// (plus the rest of the line with C). On a bad number the stream fails and OpenMesh goes on
// delivering uninitialised values; on a short file it repeats the last face; a huge count makes
// it loop for minutes. Hence the full walk below.
// ---------------------------------------------------------------------------------------------

namespace
{

struct OffHeader
{
    bool texcoord = false, color = false, normal = false, binary = false;
    size_t body = 0; // offset just past the keyword line
};

bool parse_off_keyword(std::string_view s, OffHeader& h, std::string& error)
{
    size_t eol = s.find('\n');
    std::string_view first = s.substr(0, eol);
    h.body = eol == std::string_view::npos ? s.size() : eol + 1;
    std::string_view p = first;
    if (p.starts_with("ST"))
    {
        h.texcoord = true;
        p.remove_prefix(2);
    }
    if (p.starts_with("C"))
    {
        h.color = true;
        p.remove_prefix(1);
    }
    if (p.starts_with("N"))
    {
        h.normal = true;
        p.remove_prefix(1);
    }
    if (p.starts_with("4") || p.starts_with("n"))
    {
        error = "line 1: 4OFF and nOFF (vertex dimension other than 3) are not supported";
        return false;
    }
    if (!p.starts_with("OFF"))
    {
        error = "line 1: not an OFF file (it does not begin with the OFF keyword)";
        return false;
    }
    p.remove_prefix(3);
    size_t i = 0;
    while (i < p.size() && is_blank(p[i]))
        ++i;
    p.remove_prefix(i);
    if (p.starts_with("BINARY"))
    {
        h.binary = true;
        p.remove_prefix(6);
    }
    for (char c : p)
        if (!is_blank(c))
        {
            error = "line 1: text after the OFF keyword (OpenMesh reads the counts from the next line)";
            return false;
        }
    return true;
}

} // namespace

GuardResult guard_off(std::string_view s)
{
    GuardResult r;
    OffHeader h;
    if (!parse_off_keyword(s, h, r.error)) return r;
    r.binary = h.binary;

    if (h.binary)
    {
        // OpenMesh reads little-endian uint32 counts and float32 values. Only the variants whose
        // record layout does not depend on reader options are accepted.
        if (h.color)
            return fail("binary COFF is not supported (OpenMesh's colour layout depends on options)");
        size_t p = h.body;
        if (s.size() < p + 12) return fail("binary OFF header is truncated (no vertex and face counts)");
        uint64_t nv = load<uint32_t>(s.data() + p, false);
        uint64_t nf = load<uint32_t>(s.data() + p + 4, false);
        p += 12;
        uint64_t vrec = 12u + (h.normal ? 12u : 0u) + (h.texcoord ? 8u : 0u);
        if (nv > max_count || nf > max_count || nv * vrec + nf * 16 > s.size() - p)
            return fail("header declares " + str(nv) + " vertices and " + str(nf) +
                        " faces, more than the file's " + str(uint64_t(s.size())) + " bytes can hold");
        for (uint64_t v = 0; v < nv; ++v, p += vrec)
            for (int c = 0; c < 3; ++c)
            {
                float x = load<float>(s.data() + p + 4 * size_t(c), false);
                if (!std::isfinite(x)) return fail("vertex " + str(v) + " has a non-finite coordinate");
            }
        r.face_sizes.reserve(size_t(nf));
        for (uint64_t f = 0; f < nf; ++f)
        {
            if (s.size() - p < 4) return fail("file ends inside face " + str(f) + " of " + str(nf));
            uint64_t k = load<uint32_t>(s.data() + p, false);
            p += 4;
            if (k > (s.size() - p) / 4)
                return fail("file ends inside face " + str(f) + " of " + str(nf) + " (it declares " + str(k) +
                            " vertices)");
            if (k < 3)
                return fail("face " + str(f) + " has " + str(k) + " vertices (a face needs at least 3)");
            for (uint64_t j = 0; j < k; ++j, p += 4)
            {
                uint64_t idx = load<uint32_t>(s.data() + p, false);
                if (idx >= nv)
                    return fail("face " + str(f) + " refers to vertex " + str(idx) + ", but the file has " +
                                str(nv) + " vertices");
            }
            r.face_sizes.push_back(uint32_t(k));
        }
        r.vertices = nv;
        r.faces = nf;
        return r;
    }

    if (has_nul(s, r.error)) return r;
    Tokens t{s, h.body, 2};
    uint64_t counts[3] = {};
    const char* names[3] = {"vertex count", "face count", "edge count"};
    for (int c = 0; c < 3; ++c)
    {
        std::string_view tok = t.next();
        int64_t v;
        bool overflow;
        if (tok.empty()) return fail(at_line(t.line) + "file ends before the " + names[c]);
        if (tok[0] == '#')
            return fail(at_line(t.line) +
                        "comment before the counts (OpenMesh's OFF reader does not skip comments)");
        if (!parse_int(tok, v, overflow) || v < 0)
            return fail(at_line(t.line) + "bad " + names[c] + " " + quote(tok));
        counts[c] = overflow ? std::numeric_limits<uint64_t>::max() : uint64_t(v);
    }
    const uint64_t nv = counts[0], nf = counts[1];
    if (nv > max_count || nf > max_count)
        return fail(at_line(t.line) + "header declares " + str(nv) + " vertices and " + str(nf) +
                    " faces, beyond 32-bit indices");
    // The walk below stops at the end of the bytes, whatever the header says; when it stops early
    // and the counts could never have fitted (the shortest vertex is "0 0 0" plus a separator, the
    // shortest face "3 0 1 2" plus one), the message says so.
    const uint64_t rest = s.size() - std::min(s.size(), t.pos);
    const bool impossible = nv * 6 + nf * 8 > rest + 1;
    const std::string header_note = impossible ? "; the header declares " + str(nv) + " vertices and " +
                                                     str(nf) + " faces, more than the " + str(rest) +
                                                     " bytes after it can hold"
                                               : "";
    // No skip to the end of the counts' line: OpenMesh goes straight on with istream >>.

    const int per_vertex = h.normal ? 6 : 3;
    for (uint64_t v = 0; v < nv; ++v)
    {
        for (int c = 0; c < per_vertex; ++c)
        {
            std::string_view tok = t.next();
            if (tok.empty())
                return fail("file ends inside vertex " + str(v) + " of " + str(nv) + " (line " + str(t.line) +
                            ")" + header_note);
            double x;
            Num n = parse_coord(tok, x);
            if (n != Num::ok)
                return fail(at_line(t.line) + "vertex " + str(v) + ": " + coord_problem(n, tok) +
                            (tok[0] == '#' ? " (OpenMesh's OFF reader does not skip comments)" : ""));
        }
        // OpenMesh reads colours and texture coordinates from the rest of the line; with more
        // than 4 colour values it prints an error straight to the console.
        if (h.color && t.line_rest_tokens() > (h.texcoord ? 6u : 4u))
            return fail(at_line(t.line) + "vertex " + str(v) + ": more than 4 colour values");
        t.skip_line();
    }
    r.face_sizes.reserve(size_t(std::min(nf, rest / 8 + 1)));
    r.face_lines.reserve(size_t(std::min(nf, rest / 8 + 1)));
    for (uint64_t f = 0; f < nf; ++f)
    {
        std::string_view tok = t.next();
        if (tok.empty())
            return fail("file ends after " + str(f) + " of " + str(nf) + " faces (line " + str(t.line) + ")" +
                        header_note);
        uint64_t face_line = t.line;
        int64_t k;
        bool overflow;
        if (!parse_int(tok, k, overflow) || k < 0 || overflow)
            return fail(at_line(t.line) + "face " + str(f) + ": bad vertex count " + quote(tok) +
                        (tok[0] == '#' ? " (OpenMesh's OFF reader does not skip comments)" : ""));
        if (k < 3)
            return fail(at_line(t.line) + "face " + str(f) + " has " + str(k) +
                        (k == 1 ? " vertex" : " vertices") + " (a face needs at least 3)");
        for (int64_t j = 0; j < k; ++j)
        {
            tok = t.next();
            if (tok.empty())
                return fail("file ends inside face " + str(f) + " of " + str(nf) + " (line " + str(t.line) +
                            ")" + header_note);
            int64_t idx;
            if (!parse_int(tok, idx, overflow))
                return fail(at_line(t.line) + "face " + str(f) + ": bad vertex index " + quote(tok));
            if (idx < 0 || uint64_t(idx) >= nv)
                return fail(at_line(t.line) + "face " + str(f) + " refers to vertex " + std::string(tok) +
                            ", but the file has " + str(nv) + " vertices");
        }
        if (h.color)
        {
            if (t.line_rest_tokens() > 4)
                return fail(at_line(t.line) + "face " + str(f) + ": more than 4 colour values");
            t.skip_line();
        }
        else if (!t.line_rest_blank())
            return fail(at_line(t.line) + "unexpected values after face " + str(f) +
                        "'s indices (per-face colours need a COFF header)");
        r.face_sizes.push_back(uint32_t(k));
        r.face_lines.push_back(clamp_line(face_line));
    }
    r.vertices = nv;
    r.faces = nf;
    return r;
}

// ---------------------------------------------------------------------------------------------
// PLY: the header is parsed here in full; the body is walked element by element, property by
// property, in ASCII (tokens) or binary (fixed-size scalars, counted lists). OpenMesh accepts an
// ASCII "nan" by failing its stream and returning empty faces, and a short ASCII file by
// returning fewer faces, both with success; so every token must be a finite number of its type.
// ---------------------------------------------------------------------------------------------

namespace
{

enum class PlyType : uint8_t
{
    none,
    i8,
    u8,
    i16,
    u16,
    i32,
    u32,
    f32,
    f64,
};

PlyType ply_type(std::string_view n)
{
    if (n == "char" || n == "int8") return PlyType::i8;
    if (n == "uchar" || n == "uint8") return PlyType::u8;
    if (n == "short" || n == "int16") return PlyType::i16;
    if (n == "ushort" || n == "uint16") return PlyType::u16;
    if (n == "int" || n == "int32") return PlyType::i32;
    if (n == "uint" || n == "uint32") return PlyType::u32;
    if (n == "float" || n == "float32") return PlyType::f32;
    if (n == "double" || n == "float64") return PlyType::f64;
    return PlyType::none;
}

size_t ply_size(PlyType t)
{
    switch (t)
    {
    case PlyType::i8:
    case PlyType::u8:
        return 1;
    case PlyType::i16:
    case PlyType::u16:
        return 2;
    case PlyType::i32:
    case PlyType::u32:
    case PlyType::f32:
        return 4;
    case PlyType::f64:
        return 8;
    case PlyType::none:
        break;
    }
    return 0;
}

bool ply_is_float(PlyType t)
{
    return t == PlyType::f32 || t == PlyType::f64;
}

// What a property is to the mesh: a coordinate of a vertex position, the face's vertex list, or
// nothing that hamstrip keeps. Found once from the header, not per element.
enum class PlyRole : uint8_t
{
    other,
    x,
    y,
    z,
    face_list,
};

struct PlyProperty
{
    std::string name;
    PlyType type = PlyType::none;       // scalar type, or the list's item type
    PlyType count_type = PlyType::none; // list count type; none for a scalar
    uint64_t line = 0;                  // header line, for messages
    PlyRole role = PlyRole::other;
};

struct PlyElement
{
    std::string name;
    uint64_t count = 0;
    std::vector<PlyProperty> props;
};

// Reads one binary scalar as a double (integers exactly up to 2^53, which covers every index).
double load_ply(const char* p, PlyType t, bool be)
{
    switch (t)
    {
    case PlyType::i8:
        return double(int8_t(*p));
    case PlyType::u8:
        return double(uint8_t(*p));
    case PlyType::i16:
        return double(load<int16_t>(p, be));
    case PlyType::u16:
        return double(load<uint16_t>(p, be));
    case PlyType::i32:
        return double(load<int32_t>(p, be));
    case PlyType::u32:
        return double(load<uint32_t>(p, be));
    case PlyType::f32:
        return double(load<float>(p, be));
    case PlyType::f64:
        return load<double>(p, be);
    case PlyType::none:
        break;
    }
    return 0;
}

bool is_face_list(const PlyElement& e, const PlyProperty& p)
{
    return e.name == "face" && p.count_type != PlyType::none &&
           (p.name == "vertex_indices" || p.name == "vertex_index");
}

bool is_position(const PlyElement& e, const PlyProperty& p)
{
    return e.name == "vertex" && p.count_type == PlyType::none &&
           (p.name == "x" || p.name == "y" || p.name == "z");
}

PlyRole role_of(const PlyElement& e, const PlyProperty& p)
{
    if (is_face_list(e, p)) return PlyRole::face_list;
    if (!is_position(e, p)) return PlyRole::other;
    return p.name == "x" ? PlyRole::x : p.name == "y" ? PlyRole::y : PlyRole::z;
}

// Binary PLY, an element of scalars only: fixed-size records, the position properties read at
// their offsets. False with error set as the property-by-property walk would set it.
bool ply_fixed_records(std::string_view s, uint64_t& p, const PlyElement& e, bool be, double* xyz,
                       std::string& error)
{
    uint64_t record = 0;
    struct Coord
    {
        uint64_t offset;
        const PlyProperty* prop;
    };
    std::vector<Coord> coords;
    for (const PlyProperty& q : e.props)
    {
        if (q.role != PlyRole::other) coords.push_back({record, &q});
        record += ply_size(q.type);
    }
    const uint64_t avail = s.size() - p;
    if (record > 0 && avail / record < e.count)
    {
        error = "file ends inside " + e.name + " " + str(avail / record) + " of " + str(e.count);
        return false;
    }
    const char* base = s.data() + p;
    for (uint64_t i = 0; i < e.count; ++i, base += record)
        for (const Coord& c : coords)
        {
            const double v = c.prop->type == PlyType::f32 ? double(load<float>(base + c.offset, be))
                                                          : load_ply(base + c.offset, c.prop->type, be);
            if (!std::isfinite(v))
            {
                error = e.name + " " + str(i) + " of " + str(e.count) + ": property " + c.prop->name +
                        " is not finite";
                return false;
            }
            if (xyz) xyz[3 * i + size_t(c.prop->role) - size_t(PlyRole::x)] = v;
        }
    p += record * e.count;
    return true;
}

// Binary PLY, a face element holding only its vertex list: a count and that many indices per face.
template <typename Index>
bool ply_face_lists_of(std::string_view s, uint64_t& p, const PlyElement& e, bool be, uint64_t nv,
                       GuardResult& r, PolyMesh* out)
{
    const PlyProperty& prop = e.props[0];
    const size_t cs = ply_size(prop.count_type);
    const char* const base = s.data();
    auto where = [&](uint64_t i) { return e.name + " " + str(i) + " of " + str(e.count); };
    for (uint64_t i = 0; i < e.count; ++i)
    {
        if (s.size() - p < cs)
        {
            r.error = "file ends inside " + where(i);
            return false;
        }
        const double k = load_ply(base + p, prop.count_type, be);
        p += cs;
        if (k < 0)
        {
            r.error = where(i) + ": negative list count";
            return false;
        }
        const uint64_t n = uint64_t(k);
        if (n < 3)
        {
            r.error = where(i) + " has " + str(n) + (n == 1 ? " vertex" : " vertices") +
                      " (a face needs at least 3)";
            return false;
        }
        r.face_sizes.push_back(uint32_t(n));
        if ((s.size() - p) / sizeof(Index) < n)
        {
            r.error = "file ends inside " + where(i);
            return false;
        }
        if (out) room_for(out->indices, size_t(n));
        for (uint64_t j = 0; j < n; ++j)
        {
            const Index v = load<Index>(base + p + j * sizeof(Index), be);
            if (v < 0 || uint64_t(v) >= nv)
            {
                r.error = where(i) + " refers to vertex " + str(int64_t(v)) + ", but the file has " +
                          str(nv) + " vertices";
                return false;
            }
            if (out) out->indices.push_back(uint32_t(v));
        }
        p += n * sizeof(Index);
    }
    return true;
}

bool ply_face_lists(std::string_view s, uint64_t& p, const PlyElement& e, bool be, uint64_t nv,
                    GuardResult& r, PolyMesh* out)
{
    switch (e.props[0].type)
    {
    case PlyType::i8:
        return ply_face_lists_of<int8_t>(s, p, e, be, nv, r, out);
    case PlyType::u8:
        return ply_face_lists_of<uint8_t>(s, p, e, be, nv, r, out);
    case PlyType::i16:
        return ply_face_lists_of<int16_t>(s, p, e, be, nv, r, out);
    case PlyType::u16:
        return ply_face_lists_of<uint16_t>(s, p, e, be, nv, r, out);
    case PlyType::i32:
        return ply_face_lists_of<int32_t>(s, p, e, be, nv, r, out);
    case PlyType::u32:
        return ply_face_lists_of<uint32_t>(s, p, e, be, nv, r, out);
    default:
        break; // floating-point indices were refused with the header
    }
    r.error =
        "property " + e.props[0].name + " of element " + e.name + ": vertex indices of a floating-point type";
    return false;
}

} // namespace

GuardResult read_ply(std::string_view s, PolyMesh* out)
{
    GuardResult r;
    if (!(s.starts_with("ply\n") || s.starts_with("ply\r\n")))
        return fail("line 1: not a PLY file (it does not begin with 'ply')");

    // Header. OpenMesh reads it token by token with istream >>: a number that fails to parse
    // (a version of 1e391, a count of 99999999999) or a missing end_header leaves its stream
    // failed and its header loop spinning forever, logging each turn. Hence the strict checks.
    std::vector<PlyElement> elements;
    int format = -1; // 0 ascii, 1 binary little endian, 2 binary big endian
    uint64_t line = 0;
    size_t pos = 0;
    size_t stream_pos = 0; // where OpenMesh's header stream stands before reading end_header
    bool ended = false;
    while (pos < s.size() && !ended)
    {
        size_t end = s.find('\n', pos);
        if (end == std::string_view::npos) return fail("the header has no end_header line");
        std::string_view ln = s.substr(pos, end - pos);
        const size_t line_start = pos;
        pos = end + 1;
        ++line;
        if (line == 1)
        {
            stream_pos = pos; // std::getline
            continue;
        }
        std::vector<std::string_view> w;
        size_t last_token_end = 0;
        for (size_t i = 0; i < ln.size();)
        {
            while (i < ln.size() && is_blank(ln[i]))
                ++i;
            size_t b = i;
            while (i < ln.size() && !is_blank(ln[i]))
                ++i;
            if (i > b)
            {
                w.push_back(ln.substr(b, i - b));
                last_token_end = line_start + i;
            }
        }
        if (w.empty()) continue;
        if (w[0] == "end_header")
        {
            ended = true;
            break;
        }
        stream_pos = w[0] == "comment" ? pos : last_token_end; // comments are read with getline
        if (w[0] == "comment") continue;
        if (w[0] == "obj_info")
        {
            // OpenMesh takes every word of an unknown line as a keyword of its own.
            for (std::string_view word : w)
                if (word == "element" || word == "property" || word == "comment" || word == "end_header" ||
                    word == "format")
                    return fail(at_line(line) + "obj_info containing the keyword " + quote(word) +
                                " (OpenMesh would read it as one)");
        }
        else if (w[0] == "format")
        {
            double version;
            if (w.size() != 3 || parse_coord(w[2], version) != Num::ok)
                return fail(at_line(line) + "bad format line (expected 'format TYPE 1.0')");
            if (w[1] == "ascii")
                format = 0;
            else if (w[1] == "binary_little_endian")
                format = 1;
            else if (w[1] == "binary_big_endian")
                format = 2;
            else
                return fail(at_line(line) + "unknown PLY format " + quote(w[1]));
        }
        else if (w[0] == "element")
        {
            int64_t n;
            bool overflow;
            if (w.size() != 3 || !parse_int(w[2], n, overflow) || n < 0)
                return fail(at_line(line) + "bad element line");
            for (const PlyElement& e : elements)
                if (e.name == w[1] && (e.name == "vertex" || e.name == "face"))
                    return fail(at_line(line) + "a second " + e.name + " element");
            elements.push_back(
                {std::string(w[1]), overflow ? std::numeric_limits<uint64_t>::max() : uint64_t(n), {}});
        }
        else if (w[0] == "property")
        {
            if (elements.empty()) return fail(at_line(line) + "property before any element");
            PlyProperty p;
            p.line = line;
            if (w.size() == 5 && w[1] == "list")
            {
                p.count_type = ply_type(w[2]);
                p.type = ply_type(w[3]);
                p.name = std::string(w[4]);
                if (p.count_type == PlyType::none || ply_is_float(p.count_type) || p.type == PlyType::none)
                    return fail(at_line(line) + "bad list property types");
                // The only list count types OpenMesh's PLY reader knows.
                if (w[2] != "uint8" && w[2] != "uint16" && w[2] != "uchar" && w[2] != "int")
                    return fail(at_line(line) + "list count type " + quote(w[2]) +
                                " (OpenMesh reads uint8, uint16, uchar and int)");
            }
            else if (w.size() == 3)
            {
                p.type = ply_type(w[1]);
                p.name = std::string(w[2]);
                if (p.type == PlyType::none)
                    return fail(at_line(line) + "unknown property type " + quote(w[1]));
            }
            else
                return fail(at_line(line) + "bad property line");
            elements.back().props.push_back(std::move(p));
        }
        else
            return fail(at_line(line) + "unknown header keyword " + quote(w[0]));
    }
    if (!ended) return fail("the header has no end_header line");
    if (format < 0) return fail("the header has no format line");
    r.binary = format != 0;
    const bool be = format == 2;
    if (r.binary)
    {
        // OpenMesh seeks to 12 bytes past where its stream stood before "end_header" (14 after a
        // "\r\n"), assuming exactly "\nend_header\n". A comment or trailing blanks just before it,
        // or blanks after it, would shift every binary value.
        const bool crlf = s.substr(stream_pos, 2) == "\r\n";
        if (stream_pos + (crlf ? 14 : 12) != pos)
            return fail(at_line(line) + "end_header not alone on its line right after the last property "
                                        "(OpenMesh would misplace the binary data)");
    }
    // What OpenMesh reads of each element, property by property (PLYReader read_ascii and
    // read_binary): anything it would misread is refused. It reads elements up to the face element.
    size_t last_read = elements.size();
    for (size_t i = 0; i < elements.size(); ++i)
        if (elements[i].name == "face") last_read = i + 1;
    for (size_t i = 0; i < last_read; ++i)
    {
        const PlyElement& e = elements[i];
        for (size_t k = 0; k < e.props.size(); ++k)
        {
            const PlyProperty& p = e.props[k];
            const std::string at = at_line(p.line) + "property " + p.name + " of element " + e.name + ": ";
            const bool list = p.count_type != PlyType::none;
            if (e.name == "face" && list && (p.name == "vertex_indices" || p.name == "vertex_index"))
            {
                if (k > 0) return fail(at + "comes after other face properties (OpenMesh drops those)");
                if (ply_is_float(p.type)) return fail(at + "vertex indices of a floating-point type");
                continue;
            }
            if (list && !(e.name == "face" && p.name == "texcoord"))
                return fail(at + "a list OpenMesh reads as a single value");
            if (!r.binary || list) continue;
            // Binary scalars: OpenMesh converts these names to float, or colours to integers, and
            // reads nothing at all for a type it cannot convert.
            const std::string& n = p.name;
            const bool as_float =
                e.name == "vertex" && (n == "x" || n == "y" || n == "z" || n == "nx" || n == "ny" ||
                                       n == "nz" || n == "u" || n == "v" || n == "s" || n == "t");
            const bool colour =
                n == "red" || n == "green" || n == "blue" || n == "alpha" ||
                (e.name == "vertex" && (n == "diffuse_red" || n == "diffuse_green" || n == "diffuse_blue"));
            if (as_float && !ply_is_float(p.type))
                return fail(at + "an integer type in binary PLY (OpenMesh reads only float or double here)");
            if ((e.name == "vertex" || e.name == "face") && colour && p.type == PlyType::f64)
                return fail(at + "a double colour in binary PLY (OpenMesh cannot read it)");
            if (e.name == "face" && n == "texnumber" && ply_is_float(p.type))
                return fail(at + "a floating-point texture number in binary PLY (OpenMesh cannot read it)");
        }
    }

    uint64_t nv = 0;
    bool have_faces = false;
    const uint64_t body = s.size() - pos;
    uint64_t min_bytes = 0;
    for (const PlyElement& e : elements)
    {
        uint64_t item = 0; // the smallest encoding of one item
        for (const PlyProperty& p : e.props)
            item += format == 0 ? 2 : ply_size(p.count_type == PlyType::none ? p.type : p.count_type);
        if (e.count > max_count || (e.count > 0 && item == 0 && e.count > body) ||
            (item > 0 && e.count > (body + 1) / item) || (min_bytes += e.count * item) > body + 1)
            return fail("header declares " + str(e.count) + " " + e.name + " elements, more than the " +
                        str(body) + " bytes after the header can hold");
        if (e.name == "vertex") nv = e.count;
        if (e.name == "face")
        {
            r.faces = e.count;
            for (const PlyProperty& p : e.props)
                have_faces = have_faces || is_face_list(e, p);
            if (!have_faces && e.count > 0) return fail("the face element has no vertex_indices list");
        }
    }
    r.vertices = nv;
    r.face_sizes.reserve(size_t(r.faces));
    for (PlyElement& e : elements)
        for (PlyProperty& p : e.props)
            p.role = role_of(e, p);
    // The counts are bounded by the bytes above; an index takes at least one byte.
    if (out)
    {
        reserve_huge(out->positions, size_t(3 * nv));
        out->positions.assign(size_t(3 * nv), 0.0); // a coordinate the file does not give is 0
        reserve_huge(out->indices, size_t(std::min<uint64_t>(3 * r.faces, body)));
    }
    double* const xyz = out ? out->positions.data() : nullptr;
    const auto axis = [](PlyRole role) { return size_t(role) - size_t(PlyRole::x); };

    if (format == 0)
    {
        if (has_nul(s.substr(pos), r.error))
            return fail("after the header: binary data in an ASCII PLY file");
        Tokens t{s, pos, line + 1};
        for (const PlyElement& e : elements)
            for (uint64_t i = 0; i < e.count; ++i)
                for (const PlyProperty& p : e.props)
                {
                    auto where = [&] { return e.name + " " + str(i) + " (line " + str(t.line) + ")"; };
                    uint64_t n = 1;
                    const bool face_list = p.role == PlyRole::face_list;
                    if (p.count_type != PlyType::none)
                    {
                        std::string_view tok = t.next();
                        int64_t k;
                        bool overflow;
                        if (tok.empty()) return fail("file ends inside " + where());
                        if (!parse_int(tok, k, overflow) || k < 0 || overflow)
                            return fail(where() + ": bad list count " + quote(tok));
                        if (face_list)
                        {
                            if (k < 3)
                                return fail(where() + " has " + str(k) + (k == 1 ? " vertex" : " vertices") +
                                            " (a face needs at least 3)");
                            r.face_sizes.push_back(uint32_t(std::min<int64_t>(k, 0xffffffff)));
                            r.face_lines.push_back(clamp_line(t.line));
                        }
                        n = uint64_t(k);
                    }
                    for (uint64_t j = 0; j < n; ++j)
                    {
                        std::string_view tok = t.next();
                        if (tok.empty()) return fail("file ends inside " + where());
                        if (ply_is_float(p.type))
                        {
                            double x;
                            const Num num = parse_coord(tok, x, Range::float64);
                            // A position is kept as the double nearest its text, so only beyond
                            // double range is it out of range; a nan or inf anywhere is refused
                            // (it failed OpenMesh's stream, and nothing here wants one).
                            const bool position = p.role != PlyRole::other && !face_list;
                            if (num == Num::bad || num == Num::non_finite ||
                                (num == Num::overflow && position))
                                return fail(where() + ": property " + p.name + ": " +
                                            coord_problem(num, tok, Range::float64));
                            if (position && xyz) xyz[3 * i + axis(p.role)] = x;
                        }
                        else
                        {
                            int64_t v;
                            bool overflow;
                            if (!parse_int(tok, v, overflow))
                                return fail(where() + ": property " + p.name + ": " + quote(tok) +
                                            " is not an integer");
                            if (face_list && (v < 0 || uint64_t(v) >= nv))
                                return fail(where() + " refers to vertex " + std::string(tok) +
                                            ", but the file has " + str(nv) + " vertices");
                            if (face_list && out)
                            {
                                room_for(out->indices, 1);
                                out->indices.push_back(uint32_t(v));
                            }
                            else if (p.role != PlyRole::other && xyz) // an integer coordinate
                                xyz[3 * i + axis(p.role)] = double(v);
                        }
                    }
                }
        return r;
    }

    const char* base = s.data();
    uint64_t p = pos;
    for (const PlyElement& e : elements)
    {
        // The common layouts get a loop of their own (same checks, same messages): an element of
        // scalars only is fixed records, and a face element of only its vertex list is a count
        // and indices per face. Anything else goes property by property below.
        const bool scalars = std::all_of(e.props.begin(), e.props.end(),
                                         [](const PlyProperty& q) { return q.count_type == PlyType::none; });
        if (scalars)
        {
            if (!ply_fixed_records(s, p, e, be, xyz, r.error)) return r;
            continue;
        }
        if (e.props.size() == 1 && e.props[0].role == PlyRole::face_list)
        {
            if (!ply_face_lists(s, p, e, be, nv, r, out)) return r;
            continue;
        }
        for (uint64_t i = 0; i < e.count; ++i)
            for (const PlyProperty& prop : e.props)
            {
                auto where = [&] { return e.name + " " + str(i) + " of " + str(e.count); };
                uint64_t n = 1;
                const bool face_list = prop.role == PlyRole::face_list;
                if (prop.count_type != PlyType::none)
                {
                    size_t cs = ply_size(prop.count_type);
                    if (s.size() - p < cs) return fail("file ends inside " + where());
                    double k = load_ply(base + p, prop.count_type, be);
                    p += cs;
                    if (k < 0) return fail(where() + ": negative list count");
                    n = uint64_t(k);
                    if (face_list)
                    {
                        if (n < 3)
                            return fail(where() + " has " + str(n) + (n == 1 ? " vertex" : " vertices") +
                                        " (a face needs at least 3)");
                        r.face_sizes.push_back(uint32_t(n));
                    }
                }
                size_t size = ply_size(prop.type);
                if ((s.size() - p) / size < n) return fail("file ends inside " + where());
                if (face_list)
                {
                    if (out) room_for(out->indices, size_t(n));
                    for (uint64_t j = 0; j < n; ++j)
                    {
                        double v = load_ply(base + p + j * size, prop.type, be);
                        if (v < 0 || v >= double(nv))
                            return fail(where() + " refers to vertex " + str(int64_t(v)) +
                                        ", but the file has " + str(nv) + " vertices");
                        if (out) out->indices.push_back(uint32_t(v));
                    }
                }
                else if (prop.role != PlyRole::other)
                {
                    double v = load_ply(base + p, prop.type, be);
                    if (!std::isfinite(v))
                        return fail(where() + ": property " + prop.name + " is not finite");
                    if (xyz) xyz[3 * i + axis(prop.role)] = v; // float or double, exact
                }
                p += n * size;
            }
    }
    return r;
}

// ---------------------------------------------------------------------------------------------
// STL: binary when the size is exactly 84 + 50 * (the count at offset 80), else ASCII if it opens
// with "solid" (OpenMesh's own test). OpenMesh merges equal corners through an ordered map, so a
// nan corner breaks the merge and drops triangles; ASCII facets that do not parse vanish.
// ---------------------------------------------------------------------------------------------

GuardResult guard_stl(std::string_view s)
{
    GuardResult r;
    if (s.size() >= 84)
    {
        uint64_t n = load<uint32_t>(s.data() + 80, false);
        if (84 + 50 * n == s.size())
        {
            r.binary = true;
            for (uint64_t t = 0; t < n; ++t)
                for (int c = 0; c < 9; ++c)
                {
                    float x = load<float>(s.data() + 84 + 50 * t + 12 + 4 * uint64_t(c), false);
                    if (!std::isfinite(x)) return fail("triangle " + str(t) + " has a non-finite coordinate");
                }
            if (n > max_count) return fail("more than " + str(max_count) + " triangles");
            r.vertices = 3 * n;
            r.vertices_at_most = true;
            r.faces = n;
            return r;
        }
    }
    size_t lead = 0;
    while (lead < s.size() && is_space(s[lead]))
        ++lead;
    if (s.substr(lead, 5) != "solid")
    {
        if (s.size() < 84) return fail("not an STL file (too short for binary STL and no 'solid' keyword)");
        uint64_t n = load<uint32_t>(s.data() + 80, false);
        return fail("not an STL file: binary STL declaring " + str(n) + " triangles needs " +
                    str(84 + 50 * n) + " bytes, the file has " + str(uint64_t(s.size())) +
                    ", and there is no 'solid' keyword");
    }
    if (has_nul(s, r.error)) return r;
    Tokens t{s, 0, 1};
    uint64_t facets = 0, corners = 0, facet_line = 0;
    bool in_facet = false;
    for (std::string_view w = t.next(); !w.empty(); w = t.next())
    {
        if (w == "facet")
        {
            if (in_facet) return fail(at_line(t.line) + "facet inside facet (missing endfacet)");
            in_facet = true;
            corners = 0;
            facet_line = t.line;
        }
        else if (w == "vertex")
        {
            if (!in_facet) return fail(at_line(t.line) + "vertex outside a facet");
            for (int c = 0; c < 3; ++c)
            {
                std::string_view tok = t.next();
                double x;
                Num n = parse_coord(tok, x);
                if (n != Num::ok)
                    return fail(at_line(t.line) + "facet " + str(facets) + ": " + coord_problem(n, tok));
            }
            ++corners;
        }
        else if (w == "endfacet")
        {
            if (!in_facet || corners != 3)
                return fail(at_line(t.line) + "facet " + str(facets) + " has " + str(corners) +
                            " vertices (STL facets are triangles)");
            in_facet = false;
            ++facets;
        }
        else if (w == "solid" || w == "endsolid")
            t.skip_line(); // the solid's name
    }
    if (in_facet)
        return fail("file ends inside facet " + str(facets) + " (begun on line " + str(facet_line) + ")");
    if (facets > max_count) return fail("more than " + str(max_count) + " facets");
    r.vertices = 3 * facets;
    r.vertices_at_most = true;
    r.faces = facets;
    return r;
}

// ---------------------------------------------------------------------------------------------
// OM: a 16-byte header (magic "OM", mesh type, version, then vertex, face and edge counts) and
// chunks, each a 16-bit header (entity, type, dimension, scalar size, named or not) and its data.
// Debian's OpenMesh is built with assertions on: a chunk whose dimension its reader does not
// expect aborts the whole process, and a custom property chunk met before its elements exist
// trips another assertion. Its face topology loop has no end-of-file test either. So the chunks
// are walked here exactly as OpenMesh's reader will walk them, and anything it would assert on,
// loop over past the end of the file, or misread is refused first.
// ---------------------------------------------------------------------------------------------

namespace
{

struct OmChunk
{
    unsigned name, entity, type, is_float, dim, bits;
};

OmChunk om_chunk(uint16_t v)
{
    // Bit offsets from OMFormat::Chunk (OFF_NAME .. OFF_BITS).
    return {(v >> 1) & 1u, (v >> 2) & 7u, (v >> 5) & 15u, (v >> 10) & 1u, (v >> 11) & 7u, (v >> 14) & 3u};
}

} // namespace

GuardResult guard_om(std::string_view s)
{
    GuardResult r;
    r.binary = true;
    if (s.size() < 16 || s[0] != 'O' || s[1] != 'M' || (s[2] != 'T' && s[2] != 'Q' && s[2] != 'P'))
        return fail("not an OpenMesh OM file (bad magic)");
    const char mesh_type = s[2];
    const unsigned version = static_cast<unsigned char>(s[3]);
    const unsigned major = (version >> 5) & 7u, minor = version & 31u;
    if (version > ((2u << 5) | 2u))
        return fail("OM format version " + str(uint64_t(major)) + "." + str(uint64_t(minor)) +
                    " is newer than OpenMesh 9.0 reads (2.2)");
    const bool v2 = major >= 2, custom_typed = version > ((2u << 5) | 1u);
    const uint64_t nv = load<uint32_t>(s.data() + 4, false);
    const uint64_t nf = load<uint32_t>(s.data() + 8, false);
    const uint64_t ne = load<uint32_t>(s.data() + 12, false);
    // A position takes at least 12 bytes, a face 1, an edge 6 (one byte per topology field).
    if (nv > max_count || nf > max_count || ne > max_count || nv * 12 + nf + ne * 6 > s.size())
        return fail("header declares " + str(nv) + " vertices, " + str(nf) + " faces and " + str(ne) +
                    " edges, more than the file's " + str(uint64_t(s.size())) + " bytes can hold");
    r.vertices = nv;
    r.faces = nf;

    bool have_positions = false, have_faces = false, have_halfedges = false;
    uint64_t p = 16;
    auto take = [&](uint64_t n)
    {
        if (n > s.size() - p) return false;
        p += n;
        return true;
    };
    while (s.size() - p >= 2) // OpenMesh stops at a lone trailing byte
    {
        const uint64_t at = p;
        const OmChunk c = om_chunk(load<uint16_t>(s.data() + p, false));
        p += 2;
        const std::string where = "OM chunk at byte " + str(at) + ": ";
        const std::string truncated = where + "the file ends inside it";
        auto name = [&]() { // a property name: one length byte, then the characters
            return p < s.size() && take(1 + uint64_t(static_cast<unsigned char>(s[p])));
        };
        if (c.name && !name()) return fail(truncated);
        if (c.entity == 7) break; // sentinel: OpenMesh stops reading here
        uint64_t count;
        switch (c.entity)
        {
        case 0:
            count = nv;
            break;
        case 1:
            count = 1;
            break;
        case 2:
            count = nf;
            break;
        case 4:
            count = ne;
            break;
        case 6:
            count = 2 * ne;
            break;
        default:
            return fail(where + "unknown element kind " + str(uint64_t(c.entity)));
        }
        const uint64_t dims = c.dim + 1u;
        const uint64_t int_size = uint64_t(1) << c.bits;
        const bool float32 = c.bits == 0, float64 = c.bits == 1;
        auto need_dims = [&](uint64_t want, const char* what)
        {
            if (dims == want) return std::string();
            return where + what + " with " + str(dims) + " components (OpenMesh asserts " + str(want) + ")";
        };
        std::string bad;
        uint64_t size = 0;
        if (c.type == 6) // custom property: [type name], a 32-bit block size, the block
        {
            const bool ready = c.entity == 1 || (c.entity == 0 && (have_positions || nv == 0)) ||
                               (c.entity == 2 && (have_faces || nf == 0)) ||
                               ((c.entity == 4 || c.entity == 6) && (have_halfedges || ne == 0));
            if (!ready) return fail(where + "custom property before its elements (OpenMesh would assert)");
            if (custom_typed && !name()) return fail(truncated);
            if (s.size() - p < 4) return fail(truncated);
            size = load<uint32_t>(s.data() + p, false);
            p += 4;
        }
        else if (c.entity == 0 && c.type == 0) // positions
        {
            if (have_positions) return fail(where + "a second position chunk");
            have_positions = true;
            if (!float32 && !float64) return fail(where + "positions of an unknown scalar size");
            bad = need_dims(3, "positions");
            size = count * 3 * (float32 ? 4 : 8);
        }
        else if ((c.entity == 0 || c.entity == 2) && c.type == 1) // normals
        {
            bad = need_dims(3, "normals");
            if (!float32 && !float64)
            {
                if (count > 0) return fail(where + "normals of an unknown scalar size");
            }
            else
                size = count * 3 * (float32 ? 4 : 8);
        }
        else if (c.entity == 0 && c.type == 2)
        {
            bad = need_dims(2, "texture coordinates");
            size = count * 8;
        }
        else if ((c.entity == 0 || c.entity == 2) && c.type == 4)
        {
            bad = need_dims(3, "colours");
            size = count * 3;
        }
        else if (c.type == 3 && c.entity != 1)
        {
            bad = need_dims(1, "status flags");
            size = count * 4;
        }
        else if (c.entity == 0 && c.type == 7)
            size = count * int_size;
        else if (c.entity == 2 && c.type == 7) // faces
        {
            if (have_faces) return fail(where + "a second face topology chunk");
            have_faces = true;
            if (v2)
                size = count * int_size;
            else
            {
                // Before 2.0 faces list their vertices: 3 or 4 each, or a 16-bit count for 'P'.
                for (uint64_t f = 0; f < nf; ++f)
                {
                    uint64_t k = mesh_type == 'T' ? 3 : mesh_type == 'Q' ? 4 : 0;
                    if (mesh_type == 'P')
                    {
                        if (s.size() - p < 2) return fail(truncated);
                        k = load<uint16_t>(s.data() + p, false);
                        p += 2;
                    }
                    if (!take(k * int_size)) return fail(truncated);
                }
                size = 0;
            }
        }
        else if (c.entity == 6 && c.type == 7) // halfedges: next, to-vertex, face for both halves
        {
            if (have_halfedges) return fail(where + "a second halfedge topology chunk");
            have_halfedges = true;
            size = ne * 6 * int_size;
        }
        else
        {
            // OpenMesh skips a chunk it does not know by its computed size (OMFormat::scalar_size).
            const uint64_t scalar = c.is_float ? (uint64_t(1) << c.bits) : (uint64_t(4) << c.bits);
            size = count * dims * scalar;
        }
        if (!bad.empty()) return fail(bad);
        if (!take(size)) return fail(truncated);
    }
    if (!have_positions && nv > 0) return fail("no vertex positions in the OM file");
    if (!have_faces && nf > 0) return fail("no face topology in the OM file");
    if (v2 && nf > 0 && !have_halfedges) return fail("no halfedge topology in the OM file");
    return r;
}

GuardResult guard(MeshFormat format, std::string_view bytes)
{
    switch (format)
    {
    case MeshFormat::obj:
        break; // read in one pass by obj_reader.cpp, not through OpenMesh
    case MeshFormat::off:
        return guard_off(bytes);
    case MeshFormat::ply:
        return read_ply(bytes, nullptr);
    case MeshFormat::stl:
        return guard_stl(bytes);
    case MeshFormat::om:
        return guard_om(bytes);
    }
    return fail("unknown format");
}

} // namespace hamstrip::io::detail

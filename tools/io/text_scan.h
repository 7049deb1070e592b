// Token and number checks shared by the text-format readers (mesh_guard.cpp, obj_reader.cpp).
//
// One definition of what a number is in a mesh file, so that the guard of OpenMesh's formats and
// the one-pass OBJ reader accept and refuse exactly the same tokens, with the same words.
// Internal to hamstrip_io.
#pragma once

#include <algorithm>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

namespace hamstrip::io::detail
{

inline bool is_blank(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}
inline bool is_space(char c)
{
    return is_blank(c) || c == '\n';
}

inline std::string str(uint64_t v)
{
    return std::to_string(v);
}
inline std::string str(int64_t v)
{
    return std::to_string(v);
}
inline std::string at_line(uint64_t line)
{
    return "line " + str(line) + ": ";
}

// A token quoted for a message, shortened so that garbage cannot flood the line.
inline std::string quote(std::string_view tok)
{
    std::string out = "'";
    for (char c : tok.substr(0, 40))
        out += (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) ? '?' : c;
    if (tok.size() > 40) out += "...";
    return out + "'";
}

enum class Num : uint8_t
{
    ok,
    bad,
    non_finite,
    overflow,
};

// How far a coordinate may go: the float formats OpenMesh reads store a float, so beyond FLT_MAX
// a value would silently become infinite; the OBJ reader keeps doubles.
enum class Range : uint8_t
{
    float32,
    float64,
};

// A whole token as a coordinate: from_chars' syntax (decimal or scientific, inf, nan) with one
// optional '+' (which istream accepts and from_chars does not; "+-1" stays refused).
inline Num parse_coord(std::string_view tok, double& out, Range range = Range::float32)
{
    if (!tok.empty() && tok[0] == '+')
    {
        tok.remove_prefix(1);
        if (!tok.empty() && (tok[0] == '-' || tok[0] == '+')) return Num::bad;
    }
    const char* end = tok.data() + tok.size();
    auto [p, ec] = std::from_chars(tok.data(), end, out);
    if (ec == std::errc::result_out_of_range && p == end)
        return Num::overflow; // beyond double range, or a non-zero value below the smallest subnormal
    if (ec != std::errc() || p != end || tok.empty()) return Num::bad;
    if (!std::isfinite(out)) return Num::non_finite;
    if (range == Range::float32 && std::fabs(out) > double(FLT_MAX)) return Num::overflow;
    return Num::ok;
}

inline std::string coord_problem(Num n, std::string_view tok, Range range = Range::float32)
{
    switch (n)
    {
    case Num::bad:
        return "coordinate " + quote(tok) + " is not a number";
    case Num::non_finite:
        return "non-finite coordinate " + quote(tok);
    case Num::overflow:
        return "coordinate " + quote(tok) +
               (range == Range::float32 ? " is out of float range" : " is out of double range");
    case Num::ok:
        break;
    }
    return {};
}

// A whole token as a decimal integer. overflow is set (and out saturated) beyond int64.
inline bool parse_int(std::string_view tok, int64_t& out, bool& overflow)
{
    overflow = false;
    if (!tok.empty() && tok[0] == '+') tok.remove_prefix(1);
    const char* end = tok.data() + tok.size();
    auto [p, ec] = std::from_chars(tok.data(), end, out);
    if (tok.empty() || p != end) return false;
    if (ec == std::errc::result_out_of_range)
    {
        overflow = true;
        out = tok[0] == '-' ? std::numeric_limits<int64_t>::min() : std::numeric_limits<int64_t>::max();
        return true;
    }
    return ec == std::errc();
}

// The 1-based line holding byte offset pos (error paths only).
inline uint64_t line_of(std::string_view s, size_t pos)
{
    return 1 + uint64_t(std::count(s.begin(), s.begin() + std::ptrdiff_t(std::min(pos, s.size())), '\n'));
}

// Text formats must not hold NUL bytes: a binary file renamed .obj is refused up front instead of
// being read as a mesh with no faces.
inline bool has_nul(std::string_view s, std::string& error)
{
    size_t z = s.find('\0');
    if (z == std::string_view::npos) return false;
    error = at_line(line_of(s, z)) + "binary data (a NUL byte at offset " + str(uint64_t(z)) +
            "); this is not a text file";
    return true;
}

} // namespace hamstrip::io::detail

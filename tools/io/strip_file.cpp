// The .strip text format (see strip_file.h): writer into TextWriter blocks, strict line parser.
#include "strip_file.h"

#include <algorithm>
#include <cassert>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sys/stat.h>

namespace hamstrip::io
{
namespace
{

bool is_blank(char c)
{
    return c == ' ' || c == '\t';
}

// One line of the text, split into its keyword and the rest.
struct Line
{
    std::string_view keyword, rest;
};

class Parser
{
  public:
    explicit Parser(std::string_view text) : text_(text) {}

    // The next line; false at the end of the text.
    bool next(Line& l)
    {
        if (pos_ >= text_.size()) return false;
        size_t end = text_.find('\n', pos_);
        if (end == std::string_view::npos) end = text_.size();
        std::string_view s = text_.substr(pos_, end - pos_);
        pos_ = end + 1;
        ++line_;
        if (!s.empty() && s.back() == '\r') s.remove_suffix(1);
        size_t k = 0;
        while (k < s.size() && !is_blank(s[k]))
            ++k;
        l.keyword = s.substr(0, k);
        l.rest = k < s.size() ? s.substr(k + 1) : std::string_view();
        return true;
    }
    uint64_t line() const { return line_; }
    bool at_end() const { return pos_ >= text_.size(); }

    bool fail(std::string& error, const std::string& problem) const
    {
        error = "line " + std::to_string(line_) + ": " + problem;
        return false;
    }

    // A line "KEYWORD value"; value a decimal integer <= max.
    bool number_line(std::string_view keyword, uint64_t max, uint64_t& value, std::string& error)
    {
        Line l;
        if (!next(l)) return fail(error, "file ends before the '" + std::string(keyword) + "' line");
        if (l.keyword != keyword)
            return fail(error,
                        "expected '" + std::string(keyword) + "', found '" + printable(l.keyword) + "'");
        std::string_view v = trim(l.rest);
        auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), value);
        if (v.empty() || p != v.data() + v.size() || ec != std::errc() || value > max)
            return fail(error, "bad " + std::string(keyword) + " value '" + printable(v) + "'");
        return true;
    }

    // A line "KEYWORD i_0 i_1 ..." of indices < bound; expected < 0 means any count.
    bool index_line(std::string_view keyword, int64_t expected, uint64_t bound, std::vector<uint32_t>& out,
                    std::string& error)
    {
        Line l;
        if (!next(l)) return fail(error, "file ends before the '" + std::string(keyword) + "' line");
        if (l.keyword != keyword)
            return fail(error,
                        "expected '" + std::string(keyword) + "', found '" + printable(l.keyword) + "'");
        // Each index takes at least two characters, so the line bounds the allocation whatever
        // the declared count; a count the line cannot hold then fails on the comparison below.
        const size_t room = (l.rest.size() + 1) / 2;
        out.clear();
        out.reserve(expected >= 0 ? std::min(size_t(expected), room) : room);
        const char* p = l.rest.data();
        const char* end = p + l.rest.size();
        while (true)
        {
            while (p < end && is_blank(*p))
                ++p;
            if (p == end) break;
            uint64_t v = 0;
            auto [q, ec] = std::from_chars(p, end, v);
            if (q == p || (q < end && !is_blank(*q)))
            {
                const char* t = p;
                while (t < end && !is_blank(*t))
                    ++t;
                return fail(error, std::string(keyword) + " entry " + std::to_string(out.size()) + ": '" +
                                       printable(std::string_view(p, size_t(t - p))) + "' is not an index");
            }
            if (ec != std::errc() || v >= bound)
                return fail(error, std::string(keyword) + " entry " + std::to_string(out.size()) +
                                       ": index " + printable(std::string_view(p, size_t(q - p))) +
                                       " out of range (" + std::to_string(bound) + " vertices)");
            out.push_back(uint32_t(v));
            p = q;
        }
        if (expected >= 0 && out.size() != uint64_t(expected))
            return fail(error, std::string(keyword) + " has " + std::to_string(out.size()) +
                                   " indices, expected " + std::to_string(expected));
        return true;
    }

    // A line "swaps BITS" of exactly `expected` 0/1 characters, appended to out as 0/1 values.
    bool swaps_line(uint64_t expected, std::vector<uint8_t>& out, std::string& error)
    {
        Line l;
        if (!next(l)) return fail(error, "file ends before the 'swaps' line");
        if (l.keyword != "swaps")
            return fail(error, "expected 'swaps', found '" + printable(l.keyword) + "'");
        std::string_view bits = trim(l.rest);
        if (bits.size() != expected)
            return fail(error, "swaps has " + std::to_string(bits.size()) + " bits, expected " +
                                   std::to_string(expected));
        const size_t base = out.size();
        out.resize(base + bits.size());
        for (size_t i = 0; i < bits.size(); ++i)
        {
            if (bits[i] != '0' && bits[i] != '1')
                return fail(error, "swap " + std::to_string(i + 1) + " is '" + printable(bits.substr(i, 1)) +
                                       "', not 0 or 1");
            out[base + i] = uint8_t(bits[i] - '0');
        }
        return true;
    }

    // The rest of the text holds only blank lines.
    bool only_blank_after(std::string_view what, std::string& error)
    {
        Line l;
        while (next(l))
            if (!l.keyword.empty() || !trim(l.rest).empty())
                return fail(error, "unexpected text after the '" + std::string(what) + "' line");
        return true;
    }

    static std::string_view trim(std::string_view s)
    {
        while (!s.empty() && is_blank(s.front()))
            s.remove_prefix(1);
        while (!s.empty() && is_blank(s.back()))
            s.remove_suffix(1);
        return s;
    }
    // A fragment quoted in a message: shortened, control bytes masked.
    static std::string printable(std::string_view s)
    {
        std::string out;
        for (char c : s.substr(0, 40))
            out += (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) ? '?' : c;
        if (s.size() > 40) out += "...";
        return out;
    }

  private:
    std::string_view text_;
    size_t pos_ = 0;
    uint64_t line_ = 0;
};

} // namespace

namespace
{

using detail::max_uint_chars;
using detail::put_text;
using detail::put_uint;
using detail::TextWriter;

// A line "KEYWORD i_0 i_1 ...": the keyword, then " i" per index.
void emit_indices(TextWriter& w, std::string_view keyword, std::span<const uint32_t> v)
{
    w.text(keyword);
    constexpr size_t per_room = 1024;
    for (size_t i = 0; i < v.size(); i += per_room)
    {
        const size_t n = std::min(per_room, v.size() - i);
        char* p = w.room(n * (1 + max_uint_chars));
        for (size_t j = i; j < i + n; ++j)
        {
            *p++ = ' ';
            p = put_uint(p, v[j]);
        }
        w.done(p);
    }
}

// A line "swaps s_1 s_2 ...": one string of 0/1 characters.
void emit_swaps(TextWriter& w, std::span<const uint8_t> swaps)
{
    w.text("swaps ");
    for (size_t i = 0; i < swaps.size(); i += TextWriter::max_room)
    {
        const size_t n = std::min(TextWriter::max_room, swaps.size() - i);
        char* q = w.room(n);
        for (size_t j = 0; j < n; ++j)
        {
            assert(swaps[i + j] <= 1);
            q[j] = swaps[i + j] ? '1' : '0';
        }
        w.done(q + n);
    }
    w.text("\n");
}

bool emit_strip(TextWriter& w, const StripView& s)
{
    assert(s.generalized.size() >= 3 && s.swaps.size() + 3 == s.generalized.size());
    char* p = w.room(80);
    p = put_uint(put_text(p, "hamstrip-strip 1\nvertices "), s.num_vertices);
    p = put_uint(put_text(p, "\ntriangles "), s.generalized.size() - 2);
    w.done(put_text(p, s.closed ? "\nclosed 1\n" : "\nclosed 0\n"));
    emit_indices(w, "generalized", s.generalized);
    w.text("\n");
    emit_swaps(w, s.swaps);
    emit_indices(w, "gl", s.gl);
    w.text("\n");
    return w.flush();
}

// Version 2: the header, then per strip its 'strip', 'generalized' and 'swaps' lines, then 'gl'.
bool emit_strip_set(TextWriter& w, const StripSetView& s)
{
    const size_t n = s.strip_closed.size();
    assert(n >= 1 && s.strip_first.size() == n + 1 && s.strip_first[0] == 0);
    const size_t t = s.strip_first[n];
    assert(s.generalized.size() == t + 2 * n && s.swaps.size() + n == t);
    char* p = w.room(96);
    p = put_uint(put_text(p, "hamstrip-strip 2\nvertices "), s.num_vertices);
    p = put_uint(put_text(p, "\ntriangles "), t);
    p = put_uint(put_text(p, "\nstrips "), n);
    w.done(put_text(p, "\n"));
    for (size_t k = 0; k < n; ++k)
    {
        const size_t first = s.strip_first[k], len = s.strip_first[k + 1] - first;
        assert(len >= 1 && s.strip_closed[k] <= 1);
        p = put_uint(put_text(w.room(64), "strip "), k);
        p = put_uint(put_text(p, s.strip_closed[k] ? " closed " : " open "), len);
        w.done(put_text(p, "\n"));
        emit_indices(w, "generalized", s.generalized.subspan(first + 2 * k, len + 2));
        w.text("\n");
        emit_swaps(w, s.swaps.subspan(first - k, len - 1));
    }
    emit_indices(w, "gl", s.gl);
    w.text("\n");
    return w.flush();
}

} // namespace

void append_strip_text(std::string& out, const StripView& s)
{
    const size_t bound =
        80 + (1 + max_uint_chars) * (s.generalized.size() + s.gl.size()) + s.swaps.size() + 16;
    const TextSink sink = detail::appending_to(out, bound);
    TextWriter w(sink);
    emit_strip(w, s);
}

std::string strip_text(const StripView& s)
{
    std::string out;
    append_strip_text(out, s);
    return out;
}

std::string format_strip(const StripFile& s)
{
    return strip_text(s.view());
}

bool stream_strip_text(const TextSink& sink, const StripView& s)
{
    TextWriter w(sink);
    return emit_strip(w, s);
}

std::string strip_set_text(const StripSetView& s)
{
    std::string out;
    const size_t bound = 96 + (1 + max_uint_chars) * (s.generalized.size() + s.gl.size()) + s.swaps.size() +
                         s.strip_closed.size() * (48 + 2 * max_uint_chars) + 16;
    const TextSink sink = detail::appending_to(out, bound);
    TextWriter w(sink);
    emit_strip_set(w, s);
    return out;
}

bool stream_strip_set_text(const TextSink& sink, const StripSetView& s)
{
    TextWriter w(sink);
    return emit_strip_set(w, s);
}

namespace
{

bool parse_into(std::string_view text, StripFile& out, std::string& error)
{
    Parser p(text);
    Line l;
    if (!p.next(l)) return p.fail(error, "empty file, expected 'hamstrip-strip 1'");
    if (l.keyword != "hamstrip-strip")
        return p.fail(error, "not a .strip file (expected 'hamstrip-strip 1', found '" +
                                 Parser::printable(l.keyword) + "')");
    if (Parser::trim(l.rest) != "1")
        return p.fail(error, "unsupported .strip version '" + Parser::printable(Parser::trim(l.rest)) +
                                 "' (this reader knows 1)");

    uint64_t v = 0, t = 0, closed = 0;
    if (!p.number_line("vertices", 0xffffffffu, v, error)) return false;
    if (!p.number_line("triangles", 0xfffffffdu, t, error)) return false;
    if (t == 0) return p.fail(error, "a strip has at least one triangle");
    if (!p.number_line("closed", 1, closed, error)) return false;
    if (!p.index_line("generalized", int64_t(t + 2), v, out.generalized, error)) return false;

    if (!p.swaps_line(t - 1, out.swaps, error)) return false;

    if (!p.index_line("gl", -1, v, out.gl, error)) return false;
    if (!p.only_blank_after("gl", error)) return false;
    out.num_vertices = uint32_t(v);
    out.closed = closed == 1;
    return true;
}

// The version on the first line: 1, 2, or 0 (with error set) for anything else.
int header_version(std::string_view text, std::string& error)
{
    Parser p(text);
    Line l;
    if (!p.next(l)) return p.fail(error, "empty file, expected 'hamstrip-strip 1' or 'hamstrip-strip 2'");
    if (l.keyword != "hamstrip-strip")
        return p.fail(error, "not a .strip file (expected 'hamstrip-strip 1' or 2, found '" +
                                 Parser::printable(l.keyword) + "')");
    const std::string_view v = Parser::trim(l.rest);
    if (v == "1") return 1;
    if (v == "2") return 2;
    return p.fail(error,
                  "unsupported .strip version '" + Parser::printable(v) + "' (this reader knows 1 and 2)");
}

// A line "strip K open|closed T_K" for strip `k`; at most `left` triangles remain to be declared.
bool strip_line(Parser& p, uint64_t k, uint64_t left, bool& closed, uint64_t& len, std::string& error)
{
    Line l;
    if (!p.next(l)) return p.fail(error, "file ends before the line of strip " + std::to_string(k));
    if (l.keyword != "strip")
        return p.fail(error, "expected 'strip " + std::to_string(k) + "', found '" +
                                 Parser::printable(l.keyword) + "'");
    // Three fields separated by blanks.
    std::string_view f[3];
    std::string_view rest = Parser::trim(l.rest);
    for (int i = 0; i < 3; ++i)
    {
        size_t e = 0;
        while (e < rest.size() && !is_blank(rest[e]))
            ++e;
        f[i] = rest.substr(0, e);
        rest = Parser::trim(rest.substr(e));
    }
    auto number = [](std::string_view v, uint64_t& out)
    {
        auto [q, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
        return !v.empty() && q == v.data() + v.size() && ec == std::errc();
    };
    uint64_t index = 0;
    if (!rest.empty() || f[2].empty())
        return p.fail(error, "a strip line is 'strip K open|closed T_K', found 'strip " +
                                 Parser::printable(Parser::trim(l.rest)) + "'");
    if (!number(f[0], index) || index != k)
        return p.fail(error, "strip number '" + Parser::printable(f[0]) + "', expected " + std::to_string(k));
    if (f[1] != "open" && f[1] != "closed")
        return p.fail(error, "strip " + std::to_string(k) + " is '" + Parser::printable(f[1]) +
                                 "', not open or closed");
    closed = f[1] == "closed";
    if (!number(f[2], len) || len == 0)
        return p.fail(error, "bad triangle count '" + Parser::printable(f[2]) + "' of strip " +
                                 std::to_string(k) + " (a strip has at least one triangle)");
    if (len > left)
        return p.fail(error, "strip " + std::to_string(k) + " has " + std::to_string(len) +
                                 " triangles, more than the " + std::to_string(left) +
                                 " the 'triangles' line leaves");
    return true;
}

bool parse_v2(std::string_view text, StripSetFile& out, std::string& error)
{
    Parser p(text);
    Line l;
    p.next(l); // the header, checked by header_version
    uint64_t v = 0, t = 0, n = 0;
    if (!p.number_line("vertices", 0xffffffffu, v, error)) return false;
    if (!p.number_line("triangles", 0xfffffffdu, t, error)) return false;
    if (t == 0) return p.fail(error, "a strip has at least one triangle");
    if (!p.number_line("strips", t, n, error)) return false;
    if (n == 0) return p.fail(error, "a version 2 file holds at least one strip");
    // Every strip takes three lines of at least 8 characters: a count the text cannot hold is
    // refused before anything is allocated for it.
    if (n > text.size() / 24) return p.fail(error, "strips " + std::to_string(n) + " cannot fit in the file");
    out.version = 2;
    out.strip_first.assign(1, 0);
    out.strip_first.reserve(n + 1);
    out.strip_closed.reserve(n);
    out.strip_line.reserve(n);
    std::vector<uint32_t> gen;
    uint64_t done = 0;
    for (uint64_t k = 0; k < n; ++k)
    {
        bool closed = false;
        uint64_t len = 0;
        if (!strip_line(p, k, t - done - (n - 1 - k), closed, len, error)) return false;
        out.strip_line.push_back(p.line() + 1);
        if (!p.index_line("generalized", int64_t(len + 2), v, gen, error)) return false;
        out.generalized.insert(out.generalized.end(), gen.begin(), gen.end());
        if (!p.swaps_line(len - 1, out.swaps, error)) return false;
        done += len;
        out.strip_first.push_back(uint32_t(done));
        out.strip_closed.push_back(closed ? 1 : 0);
    }
    if (done != t) // named on the 'triangles' line, which is always line 3
    {
        error = "line 3: the strips hold " + std::to_string(done) + " triangles, the 'triangles' line says " +
                std::to_string(t);
        return false;
    }
    if (!p.index_line("gl", -1, v, out.gl, error)) return false;
    if (!p.only_blank_after("gl", error)) return false;
    out.num_vertices = uint32_t(v);
    return true;
}

} // namespace

bool parse_strip_set(std::string_view text, StripSetFile& out, std::string& error)
{
    out = StripSetFile();
    const int version = header_version(text, error);
    if (version == 0) return false;
    StripSetFile parsed;
    if (version == 2)
    {
        if (!parse_v2(text, parsed, error)) return false;
        out = std::move(parsed);
        return true;
    }
    StripFile one;
    if (!parse_strip(text, one, error)) return false;
    parsed.version = 1;
    parsed.num_vertices = one.num_vertices;
    parsed.strip_first = {0, one.num_triangles()};
    parsed.strip_closed = {uint8_t(one.closed ? 1 : 0)};
    parsed.generalized = std::move(one.generalized);
    parsed.swaps = std::move(one.swaps);
    parsed.gl = std::move(one.gl);
    parsed.strip_line = {5};
    out = std::move(parsed);
    return true;
}

bool parse_strip(std::string_view text, StripFile& out, std::string& error)
{
    StripFile parsed;
    if (!parse_into(text, parsed, error))
    {
        out = StripFile();
        return false;
    }
    out = std::move(parsed);
    return true;
}

namespace
{

// The whole file as text; false with "PATH: problem" in error.
bool slurp_file(const std::string& path, std::string& text, std::string& error)
{
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
    {
        error = path + ": is a directory, not a .strip file";
        return false;
    }
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f)
    {
        error = path + ": " +
                (errno == ENOENT ? std::string("no such file")
                                 : std::string("cannot open (") + std::strerror(errno) + ")");
        return false;
    }
    struct stat st
    {
    };
    if (fstat(fileno(f), &st) == 0 && S_ISREG(st.st_mode)) text.reserve(size_t(st.st_size));
    char buf[1 << 16];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0)
        text.append(buf, n);
    const bool bad = std::ferror(f) != 0;
    std::fclose(f);
    if (bad)
    {
        error = path + ": read error";
        return false;
    }
    return true;
}

} // namespace

bool read_strip_file(const std::string& path, StripFile& out, std::string& error)
{
    std::string text;
    if (!slurp_file(path, text, error)) return false;
    if (!parse_strip(text, out, error))
    {
        error = path + ": " + error;
        return false;
    }
    return true;
}

bool read_strip_set_file(const std::string& path, StripSetFile& out, std::string& error)
{
    std::string text;
    if (!slurp_file(path, text, error)) return false;
    if (!parse_strip_set(text, out, error))
    {
        error = path + ": " + error;
        return false;
    }
    return true;
}

} // namespace hamstrip::io

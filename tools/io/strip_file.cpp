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

bool emit_strip(TextWriter& w, const StripView& s)
{
    assert(s.generalized.size() >= 3 && s.swaps.size() + 3 == s.generalized.size());
    char* p = w.room(80);
    p = put_uint(put_text(p, "hamstrip-strip 1\nvertices "), s.num_vertices);
    p = put_uint(put_text(p, "\ntriangles "), s.generalized.size() - 2);
    w.done(put_text(p, s.closed ? "\nclosed 1\n" : "\nclosed 0\n"));
    emit_indices(w, "generalized", s.generalized);
    w.text("\nswaps ");
    for (size_t i = 0; i < s.swaps.size(); i += TextWriter::max_room)
    {
        const size_t n = std::min(TextWriter::max_room, s.swaps.size() - i);
        char* q = w.room(n);
        for (size_t j = 0; j < n; ++j)
        {
            assert(s.swaps[i + j] <= 1);
            q[j] = s.swaps[i + j] ? '1' : '0';
        }
        w.done(q + n);
    }
    w.text("\n");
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

    if (!p.next(l)) return p.fail(error, "file ends before the 'swaps' line");
    if (l.keyword != "swaps")
        return p.fail(error, "expected 'swaps', found '" + Parser::printable(l.keyword) + "'");
    std::string_view bits = Parser::trim(l.rest);
    if (bits.size() != t - 1)
        return p.fail(error, "swaps has " + std::to_string(bits.size()) + " bits, expected " +
                                 std::to_string(t - 1));
    out.swaps.resize(bits.size());
    for (size_t i = 0; i < bits.size(); ++i)
    {
        if (bits[i] != '0' && bits[i] != '1')
            return p.fail(error, "swap " + std::to_string(i + 1) + " is '" +
                                     Parser::printable(bits.substr(i, 1)) + "', not 0 or 1");
        out.swaps[i] = uint8_t(bits[i] - '0');
    }

    if (!p.index_line("gl", -1, v, out.gl, error)) return false;
    while (p.next(l))
        if (!l.keyword.empty() || !Parser::trim(l.rest).empty())
            return p.fail(error, "unexpected text after the 'gl' line");
    out.num_vertices = uint32_t(v);
    out.closed = closed == 1;
    return true;
}

} // namespace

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

bool read_strip_file(const std::string& path, StripFile& out, std::string& error)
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
    std::string text;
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
    if (!parse_strip(text, out, error))
    {
        error = path + ": " + error;
        return false;
    }
    return true;
}

} // namespace hamstrip::io

// The public .strip text format: one generalized triangle strip (version 1) or several
// (version 2), their swap bits and one GL form.
//
//   hamstrip-strip 1
//   vertices V
//   triangles T
//   closed 1|0
//   generalized g_0 g_1 ... g_{T+1}
//   swaps s_1 s_2 ... s_{T-1}      one string of 0/1 characters, no spaces ("swaps " + string;
//                                  the string is empty when T = 1)
//   gl j_0 j_1 ... j_{M-1}         the sequential GL_TRIANGLE_STRIP (M may be 0)
//
// Decoding rule (hamstrip::decode_generalized): window (a,b) = (g0,g1); triangle t is
// {a, b, g_{t+2}}; then the window becomes (a,c) if s_{t+1} is 1, else (b,c).
// Version 2 (docs/formats.md), for several strips or one open strip:
//
//   hamstrip-strip 2
//   vertices V
//   triangles T                    the total over all strips
//   strips N
//   strip K open|closed T_K        then, per strip K = 0..N-1 in order, its own two lines:
//   generalized ...                T_K + 2 indices
//   swaps ...                      T_K - 1 characters, decoded exactly as in version 1
//   gl j_0 ... j_{M-1}             one sequential strip for all N, joined with parity kept
//
// Lines end in "\n" ("\r\n" is accepted). Every index is < V. The parser checks the counts
// against what is actually present before it allocates, so a huge T in a small file costs nothing.
#pragma once

#include "text_buffer.h"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hamstrip::io
{

// The fields of a strip that the file carries, as views (of a hamstrip::Strip, say, without
// copying its arrays: StripView{s.num_vertices, s.closed, s.generalized, s.swaps, s.gl}).
struct StripView
{
    uint32_t num_vertices = 0;
    bool closed = false;
    std::span<const uint32_t> generalized; // T + 2
    std::span<const uint8_t> swaps;        // T - 1 values, each 0 or 1
    std::span<const uint32_t> gl;          // M
};

// The fields of hamstrip::Strip that the file carries.
struct StripFile
{
    uint32_t num_vertices = 0;
    bool closed = false;
    std::vector<uint32_t> generalized; // T + 2
    std::vector<uint8_t> swaps;        // T - 1 values, each 0 or 1
    std::vector<uint32_t> gl;          // M

    uint32_t num_triangles() const { return generalized.size() >= 2 ? uint32_t(generalized.size() - 2) : 0; }
    bool operator==(const StripFile&) const = default;
    StripView view() const { return {num_vertices, closed, generalized, swaps, gl}; }
};

// The file text, numbers by std::to_chars (text_buffer.h). Preconditions (asserted):
// generalized.size() >= 3, swaps.size() == generalized.size() - 3, every swap is 0 or 1.
std::string format_strip(const StripFile& strip);
// The same text from views (not named format_strip, so that a braced StripFile stays unambiguous).
std::string strip_text(const StripView& strip);
// Appends the text to out (reserved once for it).
void append_strip_text(std::string& out, const StripView& strip);
// The text in blocks of 256 KiB (into an AtomicFile, say). False as soon as the sink is.
bool stream_strip_text(const TextSink& sink, const StripView& strip);

// Several strips, laid out as hamstrip::StripSet lays them out (open_strips.h): strip k has
// triangles [strip_first[k], strip_first[k+1]), generalized indices from strip_first[k] + 2k
// (T_k + 2 of them) and swap bits from strip_first[k] - k (T_k - 1), so a StripSet is viewed
// without copying: StripSetView{s.num_vertices, s.strip_first, s.strip_closed, s.generalized,
// s.swaps, s.gl}.
struct StripSetView
{
    uint32_t num_vertices = 0;
    std::span<const uint32_t> strip_first; // N + 1 triangle offsets, strip_first[0] = 0
    std::span<const uint8_t> strip_closed; // N values, each 0 or 1
    std::span<const uint32_t> generalized; // T + 2N
    std::span<const uint8_t> swaps;        // T - N values, each 0 or 1
    std::span<const uint32_t> gl;          // M
};

// A parsed .strip file of either version (a version 1 file is one strip).
struct StripSetFile
{
    int version = 2;
    uint32_t num_vertices = 0;
    std::vector<uint32_t> strip_first{0};
    std::vector<uint8_t> strip_closed;
    std::vector<uint32_t> generalized;
    std::vector<uint8_t> swaps;
    std::vector<uint32_t> gl;
    std::vector<uint64_t> strip_line; // N: the line number of each strip's 'generalized' line

    uint32_t num_strips() const { return uint32_t(strip_closed.size()); }
    uint32_t num_triangles() const { return strip_first.back(); }
    bool operator==(const StripSetFile&) const = default;
    StripSetView view() const { return {num_vertices, strip_first, strip_closed, generalized, swaps, gl}; }
};

// Version 2 text. Preconditions (asserted): N >= 1, every strip has a triangle, the array sizes
// as above, every swap and closed flag 0 or 1. Same numbers and blocks as version 1.
std::string strip_set_text(const StripSetView& strips);
bool stream_strip_set_text(const TextSink& sink, const StripSetView& strips);

// Parses .strip text of version 1 or 2 (version 1 as one strip). Checks, beyond the layout,
// that the strips are numbered 0..N-1 and that their T_K add up to T. On failure returns false
// and sets error to "line N: problem".
bool parse_strip_set(std::string_view text, StripSetFile& out, std::string& error);
// Reads and parses a .strip file of either version; error "PATH: line N: problem".
bool read_strip_set_file(const std::string& path, StripSetFile& out, std::string& error);

// Parses .strip text (version 1 only). On failure returns false and sets error to "line N: problem".
bool parse_strip(std::string_view text, StripFile& out, std::string& error);

// Reads and parses a .strip file. On failure error is "PATH: problem" (with "line N: " for
// parse errors).
bool read_strip_file(const std::string& path, StripFile& out, std::string& error);

} // namespace hamstrip::io

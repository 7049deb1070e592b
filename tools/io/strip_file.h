// The public .strip text format: one generalized triangle strip, its swap bits and its GL form.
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

// Parses .strip text. On failure returns false and sets error to "line N: problem".
bool parse_strip(std::string_view text, StripFile& out, std::string& error);

// Reads and parses a .strip file. On failure error is "PATH: problem" (with "line N: " for
// parse errors).
bool read_strip_file(const std::string& path, StripFile& out, std::string& error);

} // namespace hamstrip::io

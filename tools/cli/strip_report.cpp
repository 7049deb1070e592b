// Strip statistics for the CLI: ACMR at the three standard cache sizes, GL cost, and their
// human and JSON renderings.
#include "strip_report.h"

#include <cstdio>

namespace hamstrip::cli
{

StripSummary summarize(const Strip& strip, const SplitStats& split, const std::string& strategy)
{
    StripSummary s;
    s.strategy = strategy;
    s.triangles = strip.num_triangles();
    s.cycles_before_join = split.cycles_before_join;
    s.flips = split.flips;
    s.swaps = strip.num_swaps();
    s.acmr16 = fifo_acmr(strip.triangles, strip.num_vertices, 16);
    s.acmr32 = fifo_acmr(strip.triangles, strip.num_vertices, 32);
    s.acmr64 = fifo_acmr(strip.triangles, strip.num_vertices, 64);
    s.gl_indices_per_triangle = double(strip.gl.size()) / double(s.triangles);
    s.swaps_per_triangle = double(s.swaps) / double(s.triangles);
    return s;
}

io::StripFile to_strip_file(const Strip& strip)
{
    io::StripFile f;
    f.num_vertices = strip.num_vertices;
    f.closed = strip.closed;
    f.generalized = strip.generalized;
    f.swaps = strip.swaps;
    f.gl = strip.gl;
    return f;
}

nlohmann::json mesh_json(const MeshReport& r)
{
    nlohmann::json j;
    j["vertices"] = r.vertices;
    j["faces"] = r.faces;
    j["edges"] = r.edges;
    j["euler"] = r.euler;
    j["orientable"] = r.orientable;
    j["consistently_oriented"] = r.consistently_oriented;
    j["genus"] = r.genus >= 0 ? nlohmann::json(r.genus) : nlohmann::json(nullptr);
    j["two_colorable"] = r.two_colorable;
    j["components"] = r.components;
    return j;
}

nlohmann::json strip_json(const StripSummary& s)
{
    nlohmann::json j;
    j["strategy"] = s.strategy;
    j["triangles"] = s.triangles;
    j["strips"] = s.strips;
    j["cycles_before_join"] = s.cycles_before_join;
    j["flips"] = s.flips;
    j["swaps"] = s.swaps;
    j["swaps_per_triangle"] = s.swaps_per_triangle;
    j["acmr"] = {{"16", s.acmr16}, {"32", s.acmr32}, {"64", s.acmr64}};
    j["gl_indices_per_triangle"] = s.gl_indices_per_triangle;
    return j;
}

nlohmann::json times_json(const StageTimes& t)
{
    return {{"load", t.load},   {"connectivity", t.connectivity}, {"analysis", t.analysis}, {"split", t.split},
            {"strip", t.strip}, {"write", t.write},               {"total", t.total}};
}

void print_summary(const std::string& input, const MeshReport& r, const StripSummary& s, const StageTimes& t)
{
    std::printf("%s\n", input.c_str());
    std::printf("  mesh      %u vertices, %u quads, %u edges, Euler %lld, %s%s, %s\n", r.vertices, r.faces, r.edges,
                (long long)r.euler, r.orientable ? "orientable" : "non-orientable",
                r.genus >= 0 ? (", genus " + std::to_string(r.genus)).c_str() : "",
                r.two_colorable ? "2-colourable" : "not 2-colourable");
    std::printf("  strip     %u triangles in %u closed strip%s (%s diagonals): %u cycles before joining, %u flips\n",
                s.triangles, s.strips, s.strips == 1 ? "" : "s", s.strategy.c_str(), s.cycles_before_join, s.flips);
    std::printf("  cache     ACMR %.3f / %.3f / %.3f at FIFO 16 / 32 / 64\n", s.acmr16, s.acmr32, s.acmr64);
    std::printf("  GL strip  %.3f indices per triangle (%.3f swaps per triangle)\n", s.gl_indices_per_triangle,
                s.swaps_per_triangle);
    const double core = t.connectivity + t.split + t.strip;
    std::printf("  time      load %.1f ms, connectivity %.1f ms, split %.1f ms, strip %.1f ms (%.1f M triangles/s)\n",
                t.load, t.connectivity, t.split, t.strip, core > 0 ? s.triangles / core / 1e3 : 0.0);
}

} // namespace hamstrip::cli

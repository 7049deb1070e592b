// Strip statistics for the CLI: ACMR at the three standard cache sizes, GL cost, and their
// human and JSON renderings.
#include "strip_report.h"

#include <cstdio>
#include <vector>

namespace hamstrip::cli
{

void add_order_figures(StripSummary& s, std::span<const uint32_t> triangles, uint32_t num_vertices,
                       size_t gl_indices)
{
    s.acmr16 = fifo_acmr(triangles, num_vertices, 16);
    s.acmr32 = fifo_acmr(triangles, num_vertices, 32);
    s.acmr64 = fifo_acmr(triangles, num_vertices, 64);
    s.gl_indices_per_triangle = double(gl_indices) / double(s.triangles);
    s.swaps_per_triangle = double(s.swaps) / double(s.triangles);
}

StripSummary summarize(const Strip& strip, const SplitStats& split, const std::string& strategy)
{
    StripSummary s;
    s.strategy = strategy;
    s.triangles = strip.num_triangles();
    s.cycles_before_join = split.cycles_before_join;
    s.flips = split.flips;
    s.swaps = strip.num_swaps();
    add_order_figures(s, strip.triangles, strip.num_vertices, strip.gl.size());
    return s;
}

StripSummary summarize(const StripSet& strips)
{
    StripSummary s;
    s.strategy = strips.stats.closed_quad_path ? "default" : "open";
    s.triangles = strips.num_triangles();
    s.strips = strips.stats.strips;
    s.closed_strips = strips.stats.closed_strips;
    s.lower_bound = strips.stats.lower_bound;
    s.boundary_edges = strips.stats.boundary_edges;
    s.half_boundary = strips.stats.half_boundary;
    s.pass_through_faces = strips.stats.pass_through_faces;
    for (uint8_t b : strips.swaps)
        s.swaps += b;
    add_order_figures(s, strips.triangles, strips.num_vertices, strips.gl.size());
    return s;
}

PolygonReport polygon_report(const PolygonMesh& m)
{
    PolygonReport r;
    r.vertices = m.num_vertices;
    r.faces = m.num_faces();
    r.pieces = m.num_pieces;
    r.boundary_edges = m.boundary_edges;
    r.edges = (m.num_halfedges() + m.boundary_edges) / 2;
    r.consistently_oriented = m.consistently_oriented;
    for (uint32_t f = 0; f < r.faces; ++f)
    {
        const uint32_t n = m.face_size(f);
        (n == 3 ? r.triangles : n == 4 ? r.quads : r.ngons) += 1;
    }
    std::vector<uint8_t> used(m.num_vertices, 0);
    for (uint32_t v : m.corners)
        used[v] = 1;
    for (uint8_t u : used)
        r.used_vertices += u;
    r.euler = int64_t(r.used_vertices) - int64_t(r.edges) + int64_t(r.faces);
    return r;
}

nlohmann::json polygon_mesh_json(const PolygonReport& r)
{
    nlohmann::json j;
    j["vertices"] = r.vertices;
    j["faces"] = r.faces;
    j["edges"] = r.edges;
    j["euler"] = r.euler;
    // Not computed on this path (no quad analysis): null rather than a guess.
    j["orientable"] = r.consistently_oriented ? nlohmann::json(true) : nlohmann::json(nullptr);
    j["consistently_oriented"] = r.consistently_oriented;
    j["genus"] = nullptr;
    j["two_colorable"] = nullptr;
    j["components"] = r.pieces;
    j["boundary_edges"] = r.boundary_edges;
    j["face_sizes"] = {{"3", r.triangles}, {"4", r.quads}, {"more", r.ngons}};
    return j;
}

void print_polygon_summary(const std::string& input, const PolygonReport& r, const StripSummary& s,
                           const StageTimes& t)
{
    std::printf("%s\n", input.c_str());
    std::printf(
        "  mesh      %u vertices, %u faces (%u triangles, %u quads, %u larger), %u edges, %u boundary "
        "edges, %u piece%s\n",
        r.vertices, r.faces, r.triangles, r.quads, r.ngons, r.edges, r.boundary_edges, r.pieces,
        r.pieces == 1 ? "" : "s");
    std::printf(
        "  strips    %u triangles in %u strip%s (%u closed) against a lower bound of %u; B/2 = %u, %u "
        "pass-through faces\n",
        s.triangles, s.strips, s.strips == 1 ? "" : "s", s.closed_strips, s.lower_bound, s.half_boundary,
        s.pass_through_faces);
    std::printf("  cache     ACMR %.3f / %.3f / %.3f at FIFO 16 / 32 / 64\n", s.acmr16, s.acmr32, s.acmr64);
    std::printf("  GL strip  %.3f indices per triangle, joins included (%.3f swaps per triangle)\n",
                s.gl_indices_per_triangle, s.swaps_per_triangle);
    const double core = t.connectivity + t.strip;
    std::printf("  time      load %.1f ms, connectivity %.1f ms, strips %.1f ms (%.1f M triangles/s)\n",
                t.load, t.connectivity, t.strip, core > 0 ? s.triangles / core / 1e3 : 0.0);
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
    j["lower_bound"] = s.lower_bound;
    j["boundary_edges"] = s.boundary_edges;
    j["half_boundary"] = s.half_boundary;
    j["pass_through_faces"] = s.pass_through_faces;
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
    std::printf(
        "  strip     %u triangles in %u closed strip%s (%s diagonals): %u cycles before joining, %u flips; "
        "lower bound %u\n",
        s.triangles, s.strips, s.strips == 1 ? "" : "s", s.strategy.c_str(), s.cycles_before_join, s.flips,
        s.lower_bound);
    std::printf("  cache     ACMR %.3f / %.3f / %.3f at FIFO 16 / 32 / 64\n", s.acmr16, s.acmr32, s.acmr64);
    std::printf("  GL strip  %.3f indices per triangle (%.3f swaps per triangle)\n", s.gl_indices_per_triangle,
                s.swaps_per_triangle);
    const double core = t.connectivity + t.split + t.strip;
    std::printf("  time      load %.1f ms, connectivity %.1f ms, split %.1f ms, strip %.1f ms (%.1f M triangles/s)\n",
                t.load, t.connectivity, t.split, t.strip, core > 0 ? s.triangles / core / 1e3 : 0.0);
}

} // namespace hamstrip::cli

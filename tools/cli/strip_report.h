// Statistics of a strip as the CLI reports them: the human summary and the JSON objects.
#pragma once

#include <io/strip_file.h>

#include <hamstrip/hamstrip.h>
#include <hamstrip/open_strips.h>

#include <nlohmann/json.hpp>

#include <span>
#include <string>

namespace hamstrip::cli
{

struct StageTimes
{
    double load = 0, connectivity = 0, analysis = 0, split = 0, strip = 0, write = 0, total = 0;
};

struct StripSummary
{
    std::string strategy;
    uint32_t triangles = 0, strips = 1, cycles_before_join = 0, flips = 0, swaps = 0;
    double acmr16 = 0, acmr32 = 0, acmr64 = 0;
    double gl_indices_per_triangle = 0, swaps_per_triangle = 0;
    // Issue 16: the count against the lower bound (a closed connected quad mesh: 1 of 1, no
    // boundary, no pass-through face).
    uint32_t closed_strips = 1, lower_bound = 1, boundary_edges = 0, half_boundary = 0,
             pass_through_faces = 0;
};

// Facts of a validated polygon mesh (open_strips.h) in MeshReport's terms, where they are
// known without a quad mesh's analysis: orientability, genus and 2-colourability are left out.
struct PolygonReport
{
    uint32_t vertices = 0, used_vertices = 0, faces = 0, edges = 0, pieces = 0, boundary_edges = 0;
    uint32_t triangles = 0, quads = 0, ngons = 0; // faces by size
    int64_t euler = 0;                            // over used vertices
    bool consistently_oriented = false;
};

StripSummary summarize(const Strip& strip, const SplitStats& split, const std::string& strategy);
// The figures of the drawing order, given s.triangles and s.swaps: ACMR at FIFO 16/32/64 over
// `triangles` (3 indices each), GL indices and swaps per triangle.
void add_order_figures(StripSummary& s, std::span<const uint32_t> triangles, uint32_t num_vertices,
                       size_t gl_indices);
io::StripFile to_strip_file(const Strip& strip);
// Several strips (build_strips): their figures over all of them, in strip order.
StripSummary summarize(const StripSet& strips);
PolygonReport polygon_report(const PolygonMesh& mesh);
nlohmann::json polygon_mesh_json(const PolygonReport& r);
void print_polygon_summary(const std::string& input, const PolygonReport& r, const StripSummary& s,
                           const StageTimes& t);

nlohmann::json mesh_json(const MeshReport& r);
nlohmann::json strip_json(const StripSummary& s);
nlohmann::json times_json(const StageTimes& t);
void print_summary(const std::string& input, const MeshReport& r, const StripSummary& s, const StageTimes& t);

} // namespace hamstrip::cli

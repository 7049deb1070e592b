// `hamstrip strip`: one Hamiltonian strip for a closed quad mesh file, written as OBJ
// triangles in strip order and as a .strip file, with a summary or JSON statistics.
#include "cli_common.h"
#include "commands.h"
#include "gltf_export.h"
#include "strip_report.h"

#include <io/obj_writer.h>
#include <io/strip_file.h>

#include <hamstrip/strategies.h>

#include <nlohmann/json.hpp>

#include <cstdio>

namespace hamstrip::cli
{
namespace
{

struct StripOptions
{
    std::string input, obj_out, strip_out;
    uint64_t seed = 1;
    bool json = false;
    std::string strategy = "default", traversal = "spiral", components = "one";
    uint32_t cache_size = 16;
    bool subdivide_first = false;
    GltfCliOptions gltf; // --gltf: the strip as a one-level glTF mesh
};

// One closed strip for one validated part of the input.
struct PartResult
{
    MeshReport report;
    StrategyResult chosen;
    Strip strip;
};

PartResult strip_part(const StripOptions& o, const PolyMesh& poly, StageTimes& t, Timer& stage)
{
    PartResult r;
    const QuadMesh mesh = to_quad_mesh(o.input, poly);
    t.connectivity += stage.lap();
    r.report = analyze_mesh(mesh);
    t.analysis += stage.lap();

    StrategyOptions so;
    so.name = o.strategy;
    so.seed = o.seed;
    so.cache_size = o.cache_size;
    so.traversal = o.traversal == "input" ? Traversal::input : Traversal::spiral;
    MeshStrip job;
    if (std::string p = strip_mesh(mesh, so, job); !p.empty()) throw Error(exit_internal, o.input + ": " + p);
    stage.lap();
    t.split += job.split_ms;
    t.strip += job.strip_ms;
    r.chosen = std::move(job.chosen);
    r.strip = std::move(job.strip);
    add_diagonal_statistics(mesh, r.chosen);
    t.analysis += stage.lap();
    return r;
}

nlohmann::json diagonals_json(const StrategyResult& c)
{
    return {{"components", c.components},
            {"min_flip_set", c.min_flip_set},
            {"flip_candidates", c.flip_candidates},
            {"fell_back", c.fell_back}};
}

int run_strip(const StripOptions& o)
{
    Timer total, stage;
    StageTimes t;
    const InputPolicy policy{o.subdivide_first, o.components == "each"};
    const PolyMesh poly = apply_subdivide_first(o.input, load_mesh(o.input), policy);
    t.load = stage.lap();
    const std::vector<PolyMesh> parts = apply_components(poly, policy);
    std::vector<PartResult> results;
    for (const PolyMesh& part : parts)
        results.push_back(strip_part(o, part, t, stage));

    if (!o.gltf.path.empty())
    {
        if (results.size() != 1) throw Error(exit_usage, "--gltf writes one strip: not with several components");
        GltfExport gltf(o.gltf, o.input);
        const PartResult& r = results[0];
        gltf.add_level(0, poly, r.strip, strip_json(summarize(r.strip, r.chosen.split, r.chosen.name)));
        gltf.write({{"input", o.input}, {"strategy", r.chosen.name}});
    }
    // Outputs: the triangles of every part in strip order in one OBJ over the (possibly
    // subdivided) input's vertices, and one .strip per part ("out.k.strip" for several parts).
    std::vector<uint32_t> all_triangles;
    for (const PartResult& r : results)
        all_triangles.insert(all_triangles.end(), r.strip.triangles.begin(), r.strip.triangles.end());
    if (!o.obj_out.empty()) write_output(o.obj_out, io::obj_text(poly.positions, {}, all_triangles, 3), o.input);
    if (!o.strip_out.empty())
        for (size_t k = 0; k < results.size(); ++k)
            write_output(part_path(o.strip_out, k, results.size()),
                         io::format_strip(to_strip_file(results[k].strip)), o.input);
    t.write = stage.lap();
    t.total = total.ms();

    // One part: its own figures. Several: the strips' figures added up, and ACMR over their
    // concatenation, since that is the order a renderer would draw them in.
    StripSummary s = summarize(results[0].strip, results[0].chosen.split, results[0].chosen.name);
    MeshReport report = results[0].report;
    if (results.size() > 1)
    {
        Strip joined;
        joined.num_vertices = poly.num_vertices();
        SplitStats split{};
        report = MeshReport{};
        report.vertices = poly.num_vertices();
        report.orientable = report.consistently_oriented = report.two_colorable = true;
        report.genus = 0;
        for (const PartResult& r : results)
        {
            joined.triangle_ids.insert(joined.triangle_ids.end(), r.strip.triangle_ids.begin(),
                                       r.strip.triangle_ids.end());
            joined.triangles.insert(joined.triangles.end(), r.strip.triangles.begin(), r.strip.triangles.end());
            joined.swaps.insert(joined.swaps.end(), r.strip.swaps.begin(), r.strip.swaps.end());
            joined.gl.insert(joined.gl.end(), r.strip.gl.begin(), r.strip.gl.end());
            split.cycles_before_join += r.chosen.split.cycles_before_join;
            split.flips += r.chosen.split.flips;
            report.faces += r.report.faces;
            report.edges += r.report.edges;
            report.used_vertices += r.report.used_vertices;
            report.euler += r.report.euler;
            report.orientable = report.orientable && r.report.orientable;
            report.consistently_oriented = report.consistently_oriented && r.report.consistently_oriented;
            report.two_colorable = report.two_colorable && r.report.two_colorable;
            report.genus = r.report.genus < 0 || report.genus < 0 ? -1 : report.genus + r.report.genus;
        }
        report.components = uint32_t(results.size());
        s = summarize(joined, split, results[0].chosen.name);
        s.strips = uint32_t(results.size());
    }
    if (o.json)
    {
        nlohmann::json j;
        j["input"] = o.input;
        j["mesh"] = mesh_json(report);
        j["diagonals"] = diagonals_json(results[0].chosen);
        j["strip"] = strip_json(s);
        j["time_ms"] = times_json(t);
        if (results.size() > 1)
        {
            j["parts"] = nlohmann::json::array();
            for (const PartResult& r : results)
                j["parts"].push_back({{"mesh", mesh_json(r.report)},
                                      {"diagonals", diagonals_json(r.chosen)},
                                      {"strip", strip_json(summarize(r.strip, r.chosen.split, r.chosen.name))}});
        }
        std::printf("%s\n", j.dump(2).c_str());
    }
    else
        print_summary(o.input, report, s, t);
    return exit_ok;
}

} // namespace

void register_strip(CLI::App& app)
{
    auto o = std::make_shared<StripOptions>();
    CLI::App* c = app.add_subcommand("strip", "Split every quad along one diagonal so that the triangles form one "
                                              "closed Hamiltonian strip");
    c->add_option("input", o->input, "closed, connected, manifold quad mesh (OBJ, OFF, PLY, STL, OM)")->required();
    c->add_option("-o,--output", o->obj_out, "write the input's vertices and the triangles in strip order (OBJ)");
    c->add_option("--strip", o->strip_out, "write the strip in the .strip format (docs/formats.md)");
    c->add_option("--strategy", o->strategy, "diagonal strategy (docs/strategies.md); default runs bands")
        ->capture_default_str()
        ->check(CLI::IsMember(strategy_names()));
    c->add_option("--cache-size", o->cache_size, "FIFO size the cache strategy targets")
        ->capture_default_str()
        ->check(CLI::Range(1u, 4096u));
    c->add_option("--traversal", o->traversal, "face traversal of the valence and spiral strategies")
        ->capture_default_str()
        ->check(CLI::IsMember({"spiral", "input"}));
    c->add_option("--seed", o->seed, "seed of the random diagonal choice")->capture_default_str();
    c->add_option("--components", o->components,
                  "'each': one strip per connected component (files out.K.strip) instead of an error")
        ->capture_default_str()
        ->check(CLI::IsMember({"one", "each"}));
    c->add_flag("--subdivide-first", o->subdivide_first,
                "refine non-quad input once with Catmull-Clark (OpenSubdiv) and strip level 1");
    c->add_flag("--json", o->json, "print statistics as JSON on stdout");
    add_gltf_options(c, o->gltf, false);
    commands().push_back({c, [o] { return run_strip(*o); }});
}

} // namespace hamstrip::cli

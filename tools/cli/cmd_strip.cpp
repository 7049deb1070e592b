// `hamstrip strip`: one Hamiltonian strip for a closed quad mesh file, written as OBJ
// triangles in strip order and as a .strip file, with a summary or JSON statistics.
#include "cli_common.h"
#include "commands.h"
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
    std::string strategy = "default", traversal = "spiral";
    uint32_t cache_size = 16;
};

int run_strip(const StripOptions& o)
{
    Timer total, stage;
    StageTimes t;
    const PolyMesh poly = load_mesh(o.input);
    t.load = stage.lap();
    const QuadMesh mesh = to_quad_mesh(o.input, poly);
    t.connectivity = stage.lap();
    const MeshReport report = analyze_mesh(mesh);
    t.analysis = stage.lap();

    StrategyOptions so;
    so.name = o.strategy;
    so.seed = o.seed;
    so.cache_size = o.cache_size;
    so.traversal = o.traversal == "input" ? Traversal::input : Traversal::spiral;
    const StrategyResult chosen = run_strategy(mesh, so);
    const std::vector<uint8_t>& bits = chosen.bits;
    const SplitStats& split = chosen.split;
    t.split = stage.lap();
    if (split.cycles_after_join != 1)
        throw Error(exit_internal, o.input + ": JoinCycles left " + std::to_string(split.cycles_after_join) +
                                       " cycles (S = F must always succeed)");
    Strip strip;
    if (!extract_strip(mesh, bits, strip))
        throw Error(exit_internal, o.input + ": the split does not define a single cycle");
    t.strip = stage.lap();

    if (!o.obj_out.empty())
        write_output(o.obj_out, io::obj_text(poly.positions, {}, strip.triangles, 3), o.input);
    if (!o.strip_out.empty()) write_output(o.strip_out, io::format_strip(to_strip_file(strip)), o.input);
    t.write = stage.lap();
    t.total = total.ms();

    const StripSummary s = summarize(strip, split, chosen.name);
    if (o.json)
    {
        nlohmann::json j;
        j["input"] = o.input;
        j["mesh"] = mesh_json(report);
        j["diagonals"] = {{"components", chosen.components},
                          {"min_flip_set", chosen.min_flip_set},
                          {"flip_candidates", chosen.flip_candidates},
                          {"fell_back", chosen.fell_back}};
        j["strip"] = strip_json(s);
        j["time_ms"] = times_json(t);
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
    c->add_flag("--json", o->json, "print statistics as JSON on stdout");
    commands().push_back({c, [o] { return run_strip(*o); }});
}

} // namespace hamstrip::cli

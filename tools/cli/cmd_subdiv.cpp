// `hamstrip subdiv`: Catmull-Clark levels of a cage through OpenSubdiv, one Hamiltonian strip
// per level and fine strategy (paper sec. 9), with the per-level metrics of docs/subdivision.md.
// The pipeline is hamstrip::subdiv::StripHierarchy (strip_hierarchy.h); this file parses the
// options, names the files and prints.
#include "cli_common.h"
#include "commands.h"
#include "gltf_export.h"
#include "output_set.h"
#include "strip_report.h"

#include <io/obj_writer.h>
#include <io/strip_file.h>

#include <hamstrip/strip_hierarchy.h>

#include <nlohmann/json.hpp>

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace hamstrip::cli
{
namespace
{

struct SubdivOptions
{
    std::string input, out_dir, fine = "all";
    uint32_t levels = 3, cache_size = 16;
    uint64_t max_faces = 50'000'000;
    bool json = false, allow_non_manifold = false, refine_only = false, verify = false;
    GltfCliOptions gltf; // --gltf: the levels of the one --fine strategy as a glTF LOD chain
};

double peak_rss_mb()
{
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_maxrss) / 1024.0; // Linux reports kilobytes
}

std::vector<FineStrategy> parse_fine(const std::string& fine)
{
    if (fine == "all") return {fine_strategies().begin(), fine_strategies().end()};
    std::vector<FineStrategy> out;
    for (size_t at = 0; at <= fine.size();)
    {
        const size_t comma = std::min(fine.find(',', at), fine.size());
        const std::string name = fine.substr(at, comma - at);
        FineStrategy s;
        if (!parse_fine_strategy(name, s))
            throw Error(exit_usage,
                        "--fine " + name + ": unknown (parallel, orthogonal, hier, fresh, native, all)");
        if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
        at = comma + 1;
    }
    return out;
}

nlohmann::json level_json(const subdiv::StripLevel& l, const subdiv::LevelStrip& s)
{
    const subdiv::StripStats& t = s.stats;
    nlohmann::json j;
    j["level"] = l.level;
    j["faces"] = l.quads.num_faces();
    j["strategy"] = fine_strategy_name(s.strategy);
    j["cycles_before_join"] = t.cycles_before_join;
    j["flips"] = t.flips;
    j["flip_candidates"] = t.flip_candidates;
    j["widened"] = t.widened;
    j["strips"] = 1;
    j["u_turns"] = t.has_pass_span ? nlohmann::json(t.u_turns) : nlohmann::json(nullptr);
    j["inherited"] = t.inherited;
    j["inherited_kept"] = t.inherited ? nlohmann::json(double(t.inherited_kept) / double(t.inherited))
                                      : nlohmann::json(nullptr);
    const PassSpan& p = t.pass_span;
    j["pass_span"] =
        t.has_pass_span ? nlohmann::json{{"median", p.median}, {"p75", p.p75}, {"p95", p.p95}, {"max", p.max}}
                        : nlohmann::json(nullptr);
    j["acmr"] = {{"16", t.acmr16}, {"32", t.acmr32}, {"64", t.acmr64}};
    j["gl_indices_per_triangle"] = t.gl_indices_per_triangle;
    j["swaps_per_triangle"] = t.swaps_per_triangle;
    if (s.strategy == FineStrategy::hier) j["band"] = {{"source", t.band_source}, {"width", t.band_width}};
    return j;
}

nlohmann::json level_times(const subdiv::StripLevel& l, const subdiv::LevelStrip* s)
{
    nlohmann::json t = {{"refine", l.refine_ms}, {"refine_total", l.refine_total_ms}};
    if (s) t.update({{"connectivity", l.connectivity_ms}, {"strip", s->stats.strip_ms}});
    return t;
}

void print_row(const subdiv::StripLevel& l, const subdiv::LevelStrip& s)
{
    const subdiv::StripStats& t = s.stats;
    char kept[16] = "-", s50[16] = "-", s75[16] = "-", s95[16] = "-";
    if (t.has_pass_span)
    {
        std::snprintf(kept, sizeof kept, "%.3f", double(t.inherited_kept) / double(t.inherited));
        std::snprintf(s50, sizeof s50, "%.0f", t.pass_span.median);
        std::snprintf(s75, sizeof s75, "%.0f", t.pass_span.p75);
        std::snprintf(s95, sizeof s95, "%.0f", t.pass_span.p95);
    }
    std::printf("%-5u %9u %-10s %6.3f %6.3f %6.3f %7s %8s %8s %8s %6u %9.1f %9.1f\n", l.level,
                l.quads.num_faces(), fine_strategy_name(s.strategy), t.acmr16, t.acmr32, t.acmr64, kept, s50,
                s75, s95, t.flips, l.refine_ms, t.strip_ms + l.connectivity_ms);
}

std::string file_name(const std::string& dir, uint32_t level, const char* strategy, const char* ext)
{
    std::string name = "level-" + std::to_string(level);
    if (strategy) name += std::string(".") + strategy;
    return (std::filesystem::path(dir) / (name + ext)).string();
}

int run_subdiv(const SubdivOptions& o)
{
    Timer total;
    OutputSet log; // a failed or interrupted run leaves none of its level files (output_set.h)
    subdiv::HierarchyOptions ho;
    ho.levels = o.levels;
    ho.strategies = parse_fine(o.fine);
    ho.cache_size = o.cache_size;
    ho.verify = o.verify;
    ho.strips = !o.refine_only;
    ho.max_faces = o.max_faces;
    ho.allow_non_manifold = o.allow_non_manifold;
    const bool tagged = ho.strategies.size() > 1; // several: the strategy goes into file names
    GltfExport gltf(o.gltf, o.input);
    if (gltf.enabled() && (tagged || o.refine_only))
        throw Error(exit_usage, "--gltf needs one --fine strategy and strips");
    ho.limit_positions = gltf.enabled(); // the levels' geometric errors and the shared buffer

    subdiv::StripHierarchy h(load_mesh(o.input), ho);
    const PolyMesh& cage = h.level().mesh;
    if (h.ok() && !o.out_dir.empty())
    {
        std::error_code ec;
        if (!std::filesystem::exists(o.out_dir, ec)) log.set_created_dir(o.out_dir);
        std::filesystem::create_directories(o.out_dir, ec);
        if (ec) throw Error(exit_output, o.out_dir + ": cannot create the directory (" + ec.message() + ")");
    }
    nlohmann::json levels = nlohmann::json::array();
    if (!o.json && h.ok())
        std::printf(
            "%s: %u vertices, %u faces, levels 0-%u, FIFO %u\n%-5s %9s %-10s %6s %6s %6s %7s %8s %8s %8s %6s "
            "%9s %9s\n",
            o.input.c_str(), cage.num_vertices(), cage.num_faces(), o.levels, o.cache_size, "level", "faces",
            "strategy", "acmr16", "acmr32", "acmr64", "kept", "span50", "span75", "span95", "flips",
            "refine_ms", "strip_ms");
    bool progress = false;
    while (h.next())
    {
        subdiv::StripLevel& l = h.level();
        const PolyMesh& m = l.mesh;
        if (!o.out_dir.empty())
            log.stream(file_name(o.out_dir, l.level, nullptr, ".obj"), o.input,
                       [&](const io::TextSink& sink) {
                           return io::stream_obj_text(sink, {m.positions, m.face_sizes, m.indices});
                       });
        if (l.strips.empty() && o.json)
            levels.push_back({{"level", l.level},
                              {"faces", m.num_faces()},
                              {"strips", 0},
                              {"time_ms", level_times(l, nullptr)}});
        else if (l.strips.empty())
            std::printf(
                "%-5u %9u %-10s refine %.1f ms (%.1f ms with checks)\n", l.level, m.num_faces(),
                std::all_of(m.face_sizes.begin(), m.face_sizes.end(), [](uint32_t n) { return n == 4; })
                    ? "-"
                    : "(no strip)",
                l.refine_ms, l.refine_total_ms);
        for (subdiv::LevelStrip& s : l.strips)
        {
            const char* tag = tagged ? fine_strategy_name(s.strategy) : nullptr;
            if (!o.out_dir.empty())
            {
                // Streamed in blocks: a level's text is never held whole (issue 18).
                log.stream(file_name(o.out_dir, l.level, tag, ".tris.obj"), o.input,
                           [&](const io::TextSink& sink) {
                               return io::stream_obj_text(sink, {m.positions, {}, s.strip.triangles, 3});
                           });
                log.stream(file_name(o.out_dir, l.level, tag, ".strip"), o.input,
                           [&](const io::TextSink& sink)
                           {
                               const Strip& t = s.strip;
                               return io::stream_strip_text(
                                   sink,
                                   io::StripView{t.num_vertices, t.closed, t.generalized, t.swaps, t.gl});
                           });
            }
            nlohmann::json j = level_json(l, s);
            j["time_ms"] = level_times(l, &s);
            gltf.add_level(l.level, m, s.strip, o.gltf.timings_in_extras ? j : level_json(l, s),
                           l.limit_positions);
            o.json ? levels.push_back(std::move(j)) : print_row(l, s);
        }
        if (total.ms() > 1000 || progress)
        {
            progress = true;
            std::fprintf(stderr, "hamstrip: subdiv: level %u/%u done: %u faces, %.1f s elapsed\n", l.level,
                         o.levels, m.num_faces(), total.ms() / 1000);
        }
    }
    if (!h.ok())
    {
        std::string e = o.input + ": " + h.message();
        if (h.error() == subdiv::HierarchyError::too_large) e += " (--max-faces)";
        if (e.find("allow_non_manifold") != std::string::npos) e += " (the flag is --allow-non-manifold)";
        throw Error(hierarchy_exit(h.error()), e);
    }
    gltf.write({{"fine", o.fine}, {"cache_size", o.cache_size}});
    log.commit();
    if (o.json)
        std::printf("%s\n", nlohmann::json{{"input", o.input},
                                           {"cache_size", o.cache_size},
                                           {"levels", std::move(levels)},
                                           {"peak_rss_mb", peak_rss_mb()},
                                           {"time_ms", total.ms()}}
                                .dump(1)
                                .c_str());
    return exit_ok;
}

} // namespace

void register_subdiv(CLI::App& app)
{
    auto o = std::make_shared<SubdivOptions>();
    CLI::App* c =
        app.add_subcommand("subdiv", "Refine a closed cage with Catmull-Clark (OpenSubdiv) and give every "
                                     "level one Hamiltonian strip (docs/subdivision.md)");
    c->add_option("input", o->input, "closed, connected, manifold polygon cage (OBJ, OFF, PLY, STL, OM)")
        ->required();
    c->add_option("--levels", o->levels, "refinement levels (strips on 0..N; from 1 for a non-quad cage)")
        ->required()
        ->check(CLI::Range(0u, 15u));
    c->add_option("--fine", o->fine,
                  "parallel, orthogonal, hier, fresh, native, a comma-separated list, or all")
        ->capture_default_str();
    c->add_option(
        "-o,--output-dir", o->out_dir,
        "write DIR/level-L.obj, level-L[.S].tris.obj and level-L[.S].strip (S with several strategies)");
    c->add_flag("--json", o->json, "print the per-level metrics as JSON on stdout");
    c->add_option("--cache-size", o->cache_size, "FIFO size that fresh and hier tune their band width for")
        ->capture_default_str()
        ->check(CLI::Range(3u, 4096u));
    c->add_option("--max-faces", o->max_faces, "refuse (exit 7) when the last level would have more faces")
        ->capture_default_str();
    c->add_flag("--allow-non-manifold", o->allow_non_manifold,
                "refine cages whose windings disagree (Klein bottles); OpenSubdiv makes those edges sharp");
    c->add_flag("--refine-only", o->refine_only, "refine and time the levels, no strips (memory baseline)");
    c->add_flag("--verify", o->verify, "also check every strip with verify_strip");
    add_gltf_options(c, o->gltf, true);
    commands().push_back({c, [o] { return run_subdiv(*o); }});
}

} // namespace hamstrip::cli

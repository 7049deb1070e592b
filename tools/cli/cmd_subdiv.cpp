// `hamstrip subdiv`: Catmull-Clark levels of a cage through OpenSubdiv, one Hamiltonian strip
// per level and fine strategy (paper sec. 9), with the per-level metrics of docs/subdivision.md.
//
// Levels are refined one at a time, each from the previous one as OpenSubdiv's cage, so that
// the refine time of level L is measured on its own (side by side with the strip time) and
// only two levels are ever held. Catmull-Clark is stationary and the child rule holds on each
// step (subdiv.h checks it), so the levels are the ones a single multi-level refine gives.
#include "cli_common.h"
#include "commands.h"
#include "gltf_export.h"
#include "strip_report.h"

#include <io/obj_writer.h>
#include <io/strip_file.h>

#include <hamstrip/subdiv.h>
#include <hamstrip/subdivision.h>

#include <nlohmann/json.hpp>

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>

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

// One strategy's state carried from level to level: the coarse bits are all a fine level needs.
struct Track
{
    FineStrategy strategy;
    std::vector<uint8_t> bits; // of the last strip level; empty before the base level
    LevelOptions options;
};

nlohmann::json level_json(uint32_t level, uint32_t faces, const Track& t, const LevelSplit& s, const Strip& strip,
                          const std::optional<PassSpan>& span, double refine_ms, double refine_total_ms,
                          double connectivity_ms, double strip_ms)
{
    const StripSummary sum = summarize(strip, s.split, fine_strategy_name(t.strategy));
    nlohmann::json j;
    j["level"] = level;
    j["faces"] = faces;
    j["strategy"] = sum.strategy;
    j["cycles_before_join"] = s.split.cycles_before_join;
    j["flips"] = s.split.flips;
    j["flip_candidates"] = s.flip_candidates;
    j["widened"] = s.widened;
    j["strips"] = 1;
    j["u_turns"] = span ? nlohmann::json(s.u_turns) : nlohmann::json(nullptr);
    j["inherited"] = s.inherited;
    j["inherited_kept"] = s.inherited ? nlohmann::json(double(s.inherited_kept) / double(s.inherited))
                                      : nlohmann::json(nullptr);
    if (span)
        j["pass_span"] = {{"median", span->median}, {"p75", span->p75}, {"p95", span->p95}, {"max", span->max}};
    else
        j["pass_span"] = nullptr;
    j["acmr"] = {{"16", sum.acmr16}, {"32", sum.acmr32}, {"64", sum.acmr64}};
    j["gl_indices_per_triangle"] = sum.gl_indices_per_triangle;
    j["swaps_per_triangle"] = sum.swaps_per_triangle;
    if (t.strategy == FineStrategy::hier)
        j["band"] = {{"source", t.options.plan.source}, {"width", t.options.plan.width}};
    j["time_ms"] = {{"refine", refine_ms},
                    {"refine_total", refine_total_ms},
                    {"connectivity", connectivity_ms},
                    {"strip", strip_ms}};
    return j;
}

std::string file_name(const std::string& dir, uint32_t level, const char* strategy, const char* ext)
{
    std::string name = "level-" + std::to_string(level);
    if (strategy) name += std::string(".") + strategy;
    return (std::filesystem::path(dir) / (name + ext)).string();
}

// The files a run has written. A run that fails part-way removes them again (and the output
// directory if it made it), so a failure leaves no output behind, as for a single atomic file.
struct OutputLog
{
    std::vector<std::string> files;
    std::string created_dir;
    bool committed = false;

    void write(const std::string& path, const std::string& content, const std::string& input)
    {
        write_output(path, content, input);
        files.push_back(path);
    }
    ~OutputLog()
    {
        if (committed) return;
        std::error_code ec;
        for (const std::string& f : files)
            std::filesystem::remove(f, ec);
        if (!created_dir.empty() && std::filesystem::is_empty(created_dir, ec)) std::filesystem::remove(created_dir, ec);
    }
};

int run_subdiv(const SubdivOptions& o)
{
    Timer total;
    OutputLog log;
    std::vector<FineStrategy> strategies;
    if (o.fine == "all")
        strategies.assign(fine_strategies().begin(), fine_strategies().end());
    else
        for (size_t at = 0; at <= o.fine.size();)
        {
            const size_t comma = std::min(o.fine.find(',', at), o.fine.size());
            const std::string name = o.fine.substr(at, comma - at);
            FineStrategy s;
            if (!parse_fine_strategy(name, s))
                throw Error(exit_usage, "--fine " + name + ": unknown (parallel, orthogonal, hier, fresh, native, all)");
            if (std::find(strategies.begin(), strategies.end(), s) == strategies.end()) strategies.push_back(s);
            at = comma + 1;
        }
    const bool tagged = strategies.size() > 1; // several: the strategy goes into file names
    GltfExport gltf(o.gltf, o.input);
    if (gltf.enabled() && (tagged || o.refine_only)) throw Error(exit_usage, "--gltf needs one --fine strategy and strips");

    PolyMesh cage = load_mesh(o.input);
    if (const Diagnostic d = validate_polygon_mesh(cage.num_vertices(), cage.face_sizes, cage.indices); !d.ok())
        throw Error(exit_topology, o.input + ": " + d.message());
    const uint64_t last_faces = subdiv::refined_face_count(cage.face_sizes, o.levels);
    if (last_faces > o.max_faces)
        throw Error(exit_too_large, o.input + ": level " + std::to_string(o.levels) + " would have " +
                                        std::to_string(last_faces) + " faces, over --max-faces " +
                                        std::to_string(o.max_faces));
    if (!o.out_dir.empty())
    {
        std::error_code ec;
        if (!std::filesystem::exists(o.out_dir, ec)) log.created_dir = o.out_dir;
        std::filesystem::create_directories(o.out_dir, ec);
        if (ec) throw Error(exit_output, o.out_dir + ": cannot create the directory (" + ec.message() + ")");
    }

    std::vector<Track> tracks;
    for (FineStrategy s : strategies)
    {
        Track t{s, {}, {}};
        t.options.cache_size = o.cache_size;
        tracks.push_back(std::move(t));
    }

    nlohmann::json levels = nlohmann::json::array();
    if (!o.json)
        std::printf("%s: %u vertices, %u faces, levels 0-%u, FIFO %u\n%-5s %9s %-10s %6s %6s %6s %7s %8s %8s %8s %6s "
                    "%9s %9s\n",
                    o.input.c_str(), cage.num_vertices(), cage.num_faces(), o.levels, o.cache_size, "level", "faces",
                    "strategy", "acmr16", "acmr32", "acmr64", "kept", "span50", "span75", "span95", "flips",
                    "refine_ms", "strip_ms");
    bool progress = false;
    QuadMesh coarse; // the last strip level's connectivity
    for (uint32_t level = 0; level <= o.levels; ++level)
    {
        Timer stage;
        double refine_ms = 0, refine_total_ms = 0;
        if (level > 0)
        {
            // One level from the previous one (see the file comment).
            subdiv::RefineOptions ro;
            ro.levels = 1;
            ro.max_faces = o.max_faces;
            ro.allow_non_manifold = o.allow_non_manifold;
            subdiv::Hierarchy h;
            if (std::string e = subdiv::refine_uniform(cage, ro, h); !e.empty())
            {
                if (e.find("allow_non_manifold") != std::string::npos)
                    e += " (the flag is --allow-non-manifold)";
                throw Error(level == 1 ? exit_topology : exit_internal, o.input + ": level " +
                                                                              std::to_string(level) + ": " + e);
            }
            refine_ms = h.refine_ms + h.interpolate_ms;
            subdiv::Level& l = h.levels[1];
            cage = PolyMesh{std::move(l.positions), std::vector<uint32_t>(l.indices.size() / 4, 4),
                            std::move(l.indices)};
            refine_total_ms = stage.lap();
        }
        const bool quads = std::all_of(cage.face_sizes.begin(), cage.face_sizes.end(), [](uint32_t n) { return n == 4; });
        if (!o.out_dir.empty())
            log.write(file_name(o.out_dir, level, nullptr, ".obj"),
                         io::obj_text(cage.positions, cage.face_sizes, cage.indices), o.input);
        if (!quads || o.refine_only)
        {
            if (o.json)
                levels.push_back({{"level", level},
                                  {"faces", cage.num_faces()},
                                  {"strips", 0},
                                  {"time_ms", {{"refine", refine_ms}, {"refine_total", refine_total_ms}}}});
            else
                std::printf("%-5u %9u %-10s refine %.1f ms (%.1f ms with checks)\n", level, cage.num_faces(),
                            quads ? "-" : "(no strip)", refine_ms, refine_total_ms);
            continue;
        }
        stage.lap();
        // From the coarse level's connectivity in one pass where there is one (subdivision.h),
        // else (the base level, or should its check ever fail) by sorting the edges.
        QuadMesh mesh;
        if (coarse.num_faces() == 0 || !refine_connectivity(coarse, std::vector<uint32_t>(cage.indices),
                                                            cage.num_vertices(), mesh))
            if (const Diagnostic d = build_quad_mesh(cage.num_vertices(), cage.face_sizes, cage.indices, mesh);
                !d.ok())
                throw Error(level == 0 ? exit_topology : exit_internal, o.input + ": level " +
                                                                             std::to_string(level) + ": " +
                                                                             d.message());
        const double connectivity_ms = stage.lap();

        for (Track& t : tracks)
        {
            stage.lap();
            const bool base = t.bits.empty();
            LevelSplit s = base ? split_base_level(mesh, t.strategy, t.options)
                                : split_fine_level(mesh, t.bits, t.strategy, t.options);
            if (s.split.cycles_after_join != 1)
                throw Error(exit_internal, o.input + ": level " + std::to_string(level) + ": " +
                                               fine_strategy_name(t.strategy) + " left " +
                                               std::to_string(s.split.cycles_after_join) + " cycles");
            Strip strip;
            if (!extract_strip(mesh, s.bits, strip))
                throw Error(exit_internal, o.input + ": level " + std::to_string(level) + ": " +
                                               fine_strategy_name(t.strategy) + " bits are not a single cycle");
            const double strip_ms = stage.lap();
            if (o.verify)
                if (std::string p = verify_strip(mesh, strip.generalized, strip.swaps, strip.gl, strip.closed);
                    !p.empty())
                    throw Error(exit_internal, o.input + ": level " + std::to_string(level) + ": " + p);
            std::optional<PassSpan> span;
            if (!base) span = pass_span(strip, t.bits, s.bits);
            const char* tag = tagged ? fine_strategy_name(t.strategy) : nullptr;
            if (!o.out_dir.empty())
            {
                log.write(file_name(o.out_dir, level, tag, ".tris.obj"),
                             io::obj_text(cage.positions, {}, strip.triangles, 3), o.input);
                log.write(file_name(o.out_dir, level, tag, ".strip"), io::format_strip(to_strip_file(strip)),
                             o.input);
            }
            nlohmann::json j = level_json(level, mesh.num_faces(), t, s, strip, span, refine_ms, refine_total_ms,
                                          connectivity_ms, strip_ms);
            gltf.add_level(level, cage, strip, j, true, o.allow_non_manifold);
            if (o.json)
                levels.push_back(std::move(j));
            else
            {
                char kept[16] = "-", s50[16] = "-", s75[16] = "-", s95[16] = "-";
                if (span)
                {
                    std::snprintf(kept, sizeof kept, "%.3f", double(s.inherited_kept) / double(s.inherited));
                    std::snprintf(s50, sizeof s50, "%.0f", span->median);
                    std::snprintf(s75, sizeof s75, "%.0f", span->p75);
                    std::snprintf(s95, sizeof s95, "%.0f", span->p95);
                }
                std::printf("%-5u %9u %-10s %6.3f %6.3f %6.3f %7s %8s %8s %8s %6u %9.1f %9.1f\n", level,
                            mesh.num_faces(), fine_strategy_name(t.strategy), j["acmr"]["16"].get<double>(),
                            j["acmr"]["32"].get<double>(), j["acmr"]["64"].get<double>(), kept, s50, s75, s95,
                            s.split.flips, refine_ms, strip_ms + connectivity_ms);
            }
            t.bits = std::move(s.bits);
        }
        coarse = std::move(mesh);
        if (total.ms() > 1000 || progress)
        {
            progress = true;
            std::fprintf(stderr, "hamstrip: subdiv: level %u/%u done: %u faces, %.1f s elapsed\n", level, o.levels,
                         cage.num_faces(), total.ms() / 1000);
        }
    }
    gltf.write({{"input", o.input}, {"fine", o.fine}, {"cache_size", o.cache_size}});
    log.committed = true;
    if (o.json)
    {
        nlohmann::json j;
        j["input"] = o.input;
        j["cache_size"] = o.cache_size;
        j["levels"] = std::move(levels);
        j["peak_rss_mb"] = peak_rss_mb();
        j["time_ms"] = total.ms();
        std::printf("%s\n", j.dump(1).c_str());
    }
    return exit_ok;
}

} // namespace

void register_subdiv(CLI::App& app)
{
    auto o = std::make_shared<SubdivOptions>();
    CLI::App* c = app.add_subcommand("subdiv", "Refine a closed cage with Catmull-Clark (OpenSubdiv) and give every "
                                               "level one Hamiltonian strip (docs/subdivision.md)");
    c->add_option("input", o->input, "closed, connected, manifold polygon cage (OBJ, OFF, PLY, STL, OM)")->required();
    c->add_option("--levels", o->levels, "refinement levels (strips on 0..N; from 1 for a non-quad cage)")
        ->required()
        ->check(CLI::Range(0u, 15u));
    c->add_option("--fine", o->fine, "parallel, orthogonal, hier, fresh, native, a comma-separated list, or all")
        ->capture_default_str();
    c->add_option("-o,--output-dir", o->out_dir,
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

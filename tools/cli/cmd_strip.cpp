// `hamstrip strip`: one Hamiltonian strip for a closed connected quad mesh file, or the fewest
// strips we find for any other manifold polygon mesh (issue 16), written as OBJ triangles in strip
// order and as a .strip file, with a summary or JSON statistics.
#include "cli_common.h"
#include "commands.h"
#include "gltf_export.h"
#include "strip_report.h"

#include <io/obj_writer.h>
#include <io/strip_file.h>

#include <hamstrip/open_strips.h>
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

// The strips of one validated part of the input: one closed strip (the paper's path) or, for a
// mesh with boundary, other face sizes or several pieces, a StripSet (open_strips.h).
struct PartResult
{
    MeshReport report;
    StrategyResult chosen;
    Strip strip;
    bool open = false; // went through build_polygon_mesh + build_strips
    PolygonReport polygon;
    StripSet strips;

    // A single closed strip: written as version 1 and as an OBJ without groups, as before.
    bool single_closed() const { return !open || (strips.num_strips() == 1 && strips.strip_closed[0]); }
    uint32_t num_strips() const { return open ? strips.num_strips() : 1; }
};

// Failures of build_quad_mesh that build_polygon_mesh accepts: such meshes take the open path.
bool open_path_status(Status s)
{
    return s == Status::not_quad || s == Status::boundary_edge || s == Status::disconnected;
}

void strip_open_part(const StripOptions& o, const PolyMesh& poly, StageTimes& t, Timer& stage, PartResult& r)
{
    PolygonMesh mesh;
    const Diagnostic d = build_polygon_mesh(poly.num_vertices(), poly.face_sizes, poly.indices, mesh);
    if (!d.ok()) throw Error(exit_topology, o.input + ": " + d.message());
    t.connectivity += stage.lap();
    r.open = true;
    r.polygon = polygon_report(mesh);
    t.analysis += stage.lap();
    r.strips = build_strips(mesh);
    t.strip += stage.lap();
    // The core checks its own output in its tests; a CLI run re-checks only what it writes
    // through verify, so a failure here would be a bug, not bad input.
    if (r.strips.num_triangles() == 0) throw Error(exit_internal, o.input + ": no strips were built");
}

PartResult strip_part(const StripOptions& o, const PolyMesh& poly, StageTimes& t, Timer& stage)
{
    PartResult r;
    // The closed connected all-quad mesh first, exactly as before (same bits, same speed); the
    // polygon mesh is built only when that validation fails in a way it accepts.
    QuadMesh mesh;
    const Diagnostic d = build_quad_mesh(poly.num_vertices(), poly.face_sizes, poly.indices, mesh);
    if (!d.ok())
    {
        if (!open_path_status(d.status)) (void)to_quad_mesh(o.input, poly); // throws today's refusal
        stage.lap();
        strip_open_part(o, poly, t, stage, r);
        return r;
    }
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

    bool all_single_closed = true;
    for (const PartResult& r : results)
        all_single_closed = all_single_closed && r.single_closed();
    if (!o.gltf.path.empty())
    {
        if (results.size() != 1)
            throw Error(exit_usage, "--gltf writes one strip: not with several components");
        if (results[0].open)
            throw Error(exit_usage,
                        "--gltf writes one closed quad-mesh strip: not yet for meshes with boundary, "
                        "non-quad faces or several pieces (issue 16)");
        GltfExport gltf(o.gltf, o.input);
        const PartResult& r = results[0];
        gltf.add_level(0, poly, r.strip, strip_json(summarize(r.strip, r.chosen.split, r.chosen.name)));
        gltf.write({{"input", o.input}, {"strategy", r.chosen.name}});
    }
    // Outputs: the triangles of every part in strip order in one OBJ over the (possibly
    // subdivided) input's vertices, and one .strip per part ("out.k.strip" for several parts).
    // Single closed strips write what they always wrote; otherwise every strip of the OBJ starts
    // with "g strip-K", K counting the OBJ's strips from 0, and a part with several strips or an
    // open one writes .strip version 2.
    if (!o.obj_out.empty())
    {
        if (all_single_closed)
        {
            // Streamed in blocks from the strips' own arrays: no copy of the triangles and no
            // whole text in memory (issue 18).
            stream_output(
                o.obj_out, o.input,
                [&](const io::TextSink& sink)
                {
                    if (!io::stream_obj_text(sink, io::ObjContent{poly.positions, {}, {}, 3})) return false;
                    for (const PartResult& r : results)
                        if (!io::stream_obj_text(
                                sink,
                                io::ObjContent{{}, {}, r.open ? r.strips.triangles : r.strip.triangles, 3}))
                            return false;
                    return true;
                });
        }
        else
        {
            std::string text = io::obj_text(poly.positions, {}, {}, 3);
            uint32_t group = 0;
            auto add_group = [&](std::span<const uint32_t> triangles)
            {
                text += "g strip-" + std::to_string(group++) + "\n";
                io::append_obj_text(text, io::ObjContent{{}, {}, triangles, 3});
            };
            for (const PartResult& r : results)
                if (!r.open)
                    add_group(r.strip.triangles);
                else
                    for (uint32_t k = 0; k < r.strips.num_strips(); ++k)
                        add_group(r.strips.strip_triangle_list(k));
            write_output(o.obj_out, text, o.input);
        }
    }
    if (!o.strip_out.empty())
        for (size_t k = 0; k < results.size(); ++k)
        {
            const PartResult& r = results[k];
            const StripSet& ss = r.strips;
            const std::string path = part_path(o.strip_out, k, results.size());
            if (!r.open)
            {
                stream_output(path, o.input,
                              [&](const io::TextSink& sink)
                              {
                                  const Strip& st = r.strip;
                                  return io::stream_strip_text(
                                      sink, {st.num_vertices, st.closed, st.generalized, st.swaps, st.gl});
                              });
                continue;
            }
            std::string text;
            if (r.single_closed())
                text = io::strip_text({ss.num_vertices, true, ss.generalized, ss.swaps, ss.gl});
            else
                text = io::strip_set_text(
                    {ss.num_vertices, ss.strip_first, ss.strip_closed, ss.generalized, ss.swaps, ss.gl});
            write_output(path, text, o.input);
        }
    t.write = stage.lap();
    t.total = total.ms();

    // One part: its own figures. Several: the strips' figures added up, and ACMR over their
    // concatenation, since that is the order a renderer would draw them in.
    if (results.size() == 1 && results[0].open)
    {
        const PartResult& r = results[0];
        const StripSummary s = summarize(r.strips);
        if (o.json)
        {
            nlohmann::json j;
            j["input"] = o.input;
            j["mesh"] = polygon_mesh_json(r.polygon);
            j["strip"] = strip_json(s);
            j["time_ms"] = times_json(t);
            std::printf("%s\n", j.dump(2).c_str());
        }
        else
            print_polygon_summary(o.input, r.polygon, s, t);
        return exit_ok;
    }
    if (!all_single_closed || results[0].open)
    {
        // --components each over parts of which some took the open path: the parts' strips
        // joined in part order (their GL strips are not rejoined: each part's file has its own).
        StripSummary s;
        s.strategy = "open";
        PolygonReport total_report;
        std::vector<uint32_t> tris;
        size_t gl_indices = 0; // over the parts' own GL strips
        for (const PartResult& r : results)
        {
            const StripSummary p =
                r.open ? summarize(r.strips) : summarize(r.strip, r.chosen.split, r.chosen.name);
            s.triangles += p.triangles;
            s.strips += p.strips;
            s.closed_strips += p.closed_strips;
            s.lower_bound += p.lower_bound;
            s.boundary_edges += p.boundary_edges;
            s.half_boundary += p.half_boundary;
            s.pass_through_faces += p.pass_through_faces;
            s.swaps += p.swaps;
            gl_indices += size_t(p.gl_indices_per_triangle * p.triangles + 0.5);
            const std::span<const uint32_t> t3 = r.open ? std::span<const uint32_t>(r.strips.triangles)
                                                        : std::span<const uint32_t>(r.strip.triangles);
            tris.insert(tris.end(), t3.begin(), t3.end());
        }
        s.strips -= 1, s.closed_strips -= 1, s.lower_bound -= 1; // StripSummary starts at 1 of 1
        add_order_figures(s, tris, poly.num_vertices(), gl_indices);
        PolygonMesh whole;
        if (build_polygon_mesh(poly.num_vertices(), poly.face_sizes, poly.indices, whole).ok())
            total_report = polygon_report(whole);
        if (o.json)
        {
            nlohmann::json j;
            j["input"] = o.input;
            j["mesh"] = polygon_mesh_json(total_report);
            j["strip"] = strip_json(s);
            j["time_ms"] = times_json(t);
            j["parts"] = nlohmann::json::array();
            for (const PartResult& r : results)
                j["parts"].push_back(
                    r.open ? nlohmann::json{{"mesh", polygon_mesh_json(r.polygon)},
                                            {"strip", strip_json(summarize(r.strips))}}
                           : nlohmann::json{
                                 {"mesh", mesh_json(r.report)},
                                 {"diagonals", diagonals_json(r.chosen)},
                                 {"strip", strip_json(summarize(r.strip, r.chosen.split, r.chosen.name))}});
            std::printf("%s\n", j.dump(2).c_str());
        }
        else
            print_polygon_summary(o.input, total_report, s, t);
        return exit_ok;
    }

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
            joined.triangles.insert(joined.triangles.end(), r.strip.triangles.begin(),
                                    r.strip.triangles.end());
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
        s.closed_strips = s.lower_bound = s.strips; // one closed strip per closed quad piece, the bound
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
                j["parts"].push_back(
                    {{"mesh", mesh_json(r.report)},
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
    CLI::App* c =
        app.add_subcommand("strip", "Split every quad along one diagonal so that the triangles form one "
                                    "closed Hamiltonian strip; other manifold meshes (boundary, "
                                    "triangles, n-gons, several pieces) get the fewest strips found");
    c->add_option(
         "input", o->input,
         "manifold polygon mesh (OBJ, OFF, PLY, STL, OM); closed connected quads get one closed strip")
        ->required();
    c->add_option("-o,--output", o->obj_out,
                  "write the input's vertices and the triangles in strip order (OBJ)");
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
                  "'each': strip each connected component on its own (files out.K.strip)")
        ->capture_default_str()
        ->check(CLI::IsMember({"one", "each"}));
    c->add_flag(
        "--subdivide-first", o->subdivide_first,
        "refine non-quad input once with Catmull-Clark (OpenSubdiv) and strip level 1 instead of the input");
    c->add_flag("--json", o->json, "print statistics as JSON on stdout");
    add_gltf_options(c, o->gltf, false);
    commands().push_back({c, [o] { return run_strip(*o); }});
}

} // namespace hamstrip::cli

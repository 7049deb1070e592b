// `hamstrip bench`: every strategy and every peer on each mesh, repeated, checked and timed, then
// rendered as the Markdown and JSON of docs/results.{md,json}. Nothing in those files is typed by
// hand: every figure is computed here, in this run.
#include "bench.h"

#include "end_to_end.h"

#include <hamstrip/strategies.h>
#include <io/mesh_reader.h>

#include <meshoptimizer.h>
#include <nlohmann/json.hpp>

#include <OpenMesh/Core/System/config.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>
#include <thread>

namespace hamstrip::bench
{
namespace
{

struct MeshEntry
{
    std::string name;
    QuadMesh mesh;
    bool two_colorable = false;
    uint32_t min_flip_set = 0;
    std::vector<OrderResult> orders;
};

double median(std::vector<double> v)
{
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const size_t m = v.size() / 2;
    return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

double mean(const std::vector<double>& v)
{
    return v.empty() ? 0 : std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
}

PolyMesh load(const std::string& spec)
{
    auto nums = [&](size_t from)
    {
        std::vector<uint32_t> v;
        std::stringstream ss(spec.substr(from));
        std::string part;
        while (std::getline(ss, part, ':'))
            v.push_back(uint32_t(std::stoul(part)));
        return v;
    };
    if (spec.rfind("torus:", 0) == 0)
    {
        auto v = nums(6);
        return make_torus(v.at(0), v.at(1));
    }
    if (spec.rfind("cube:", 0) == 0) return make_cube(nums(5).at(0));
    if (spec.rfind("klein:", 0) == 0)
    {
        auto v = nums(6);
        return make_klein(v.at(0), v.at(1));
    }
    if (spec.rfind("genus:", 0) == 0)
    {
        auto v = nums(6);
        return make_genus(v.at(0), v.size() > 1 ? v[1] : 1);
    }
    io::ReadResult r = io::read_mesh(spec);
    if (!r.ok) throw std::runtime_error(r.message);
    return std::move(r.mesh);
}

std::string display_name(const std::string& spec)
{
    if (spec.find(':') != std::string::npos && !std::filesystem::exists(spec)) return spec;
    return std::filesystem::path(spec).filename().string();
}

struct OurStrategy
{
    std::string label;
    StrategyOptions options;
};

std::vector<OurStrategy> our_strategies()
{
    std::vector<OurStrategy> s;
    auto add = [&](std::string label, std::string name, Traversal t = Traversal::spiral, uint32_t k = 16)
    {
        StrategyOptions o;
        o.name = std::move(name);
        o.traversal = t;
        o.cache_size = k;
        s.push_back({std::move(label), o});
    };
    add("random", "random");
    add("valence (spiral)", "valence");
    add("valence (input)", "valence", Traversal::input);
    add("spiral (spiral)", "spiral");
    add("spiral (input)", "spiral", Traversal::input);
    add("default (bands)", "default");
    for (uint32_t k : {16u, 32u, 64u})
        add("cache k=" + std::to_string(k), "cache", Traversal::spiral, k);
    add("short", "short");
    return s;
}

OrderResult run_ours(const QuadMesh& mesh, const OurStrategy& s, unsigned reps)
{
    OrderResult r;
    r.order = s.label;
    r.strip = true;
    StrategyResult res;
    Strip strip;
    for (unsigned i = 0; i < reps; ++i)
        timed(r.ms, r.cpu_ms,
              [&]
              {
                  res = run_strategy(mesh, s.options);
                  if (!extract_strip(mesh, res.bits, strip))
                      throw std::logic_error(s.label + ": not a single cycle");
              });
    const std::string problem = verify_strip(mesh, strip.generalized, strip.swaps, strip.gl, strip.closed);
    if (!problem.empty()) throw std::logic_error(s.label + ": " + problem);
    add_diagonal_statistics(mesh, res);
    measure_acmr(strip.triangles, mesh.num_vertices, r.acmr);
    const double t = strip.num_triangles();
    r.indices_per_triangle = double(strip.gl.size()) / t;
    r.swaps_per_triangle = double(strip.num_swaps()) / t;
    r.flips = res.split.flips;
    r.flip_candidates = res.flip_candidates;
    r.min_flip_set = res.min_flip_set;
    r.fell_back = res.fell_back;
    return r;
}

std::vector<uint32_t> v0v2_triangles(const QuadMesh& mesh)
{
    std::vector<uint32_t> t;
    t.reserve(6 * size_t(mesh.num_faces()));
    for (uint32_t f = 0; f < mesh.num_faces(); ++f)
    {
        const uint32_t* c = mesh.corners.data() + 4 * f;
        t.insert(t.end(), {c[0], c[1], c[2], c[2], c[3], c[0]});
    }
    return t;
}

std::string machine()
{
    std::ifstream in("/proc/cpuinfo");
    std::string line, model = "unknown CPU";
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0)
        {
            model = line.substr(line.find(':') + 2);
            break;
        }
    return model + ", " + std::to_string(std::thread::hardware_concurrency()) + " logical cores";
}

std::string build_type()
{
#ifdef HAMSTRIP_BUILD_TYPE
    std::string b = HAMSTRIP_BUILD_TYPE;
#else
    std::string b = "unknown";
#endif
#ifdef NDEBUG
    return b + " (NDEBUG)";
#else
    return b + " (assertions on: timings are not representative)";
#endif
}

std::string today()
{
    const std::time_t now = std::time(nullptr);
    char buf[64];
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    return buf;
}

std::string fmt(double v, int digits = 3)
{
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

// Throughput of `hamstrip strip`'s core stages on the 1000 x 1000 torus. Connectivity and
// strip are timed twice: into fresh objects, as a program that links the library and calls it
// once would run them (glibc's default malloc, the page faults of new memory included), and
// rebuilt into the same objects, as a tool that processes mesh after mesh (or level after
// level) would. `bench` is the one command that leaves malloc at its defaults; `hamstrip
// strip` itself keeps freed memory (heap_policy.h), so its stages reuse its loader's pages.
struct Stage
{
    const char* name;
    std::vector<double> wall = {}, cpu = {}; // ms
};

struct Throughput
{
    uint32_t triangles = 0;
    Stage conn_fresh{"connectivity (build_quad_mesh), fresh QuadMesh"};
    Stage conn_reused{"connectivity (build_quad_mesh), rebuilt into the same QuadMesh"};
    Stage split_random{"split: random diagonals + PartitionEdges + JoinCycles over S = F (the paper's split)"};
    Stage split_default{"split: default strategy (bands)"};
    Stage strip_fresh{"strip (extract_strip), fresh Strip"};
    Stage strip_reused{"strip (extract_strip), into the same Strip"};
    std::vector<const Stage*> all() const
    {
        return {&conn_fresh, &conn_reused, &split_random, &split_default, &strip_fresh, &strip_reused};
    }
    // The notes' reference peers, timed in the same repetitions on the same torus.
    std::vector<ReferenceClock> peers;
};

Throughput measure_throughput(unsigned reps)
{
    Throughput t;
    const PolyMesh poly = make_torus(1000, 1000);
    t.triangles = 2 * poly.num_faces();
    QuadMesh reused_mesh;
    Strip reused_strip;
    auto build = [&](QuadMesh& m) { build_quad_mesh(poly.num_vertices(), poly.face_sizes, poly.indices, m); };
    build(reused_mesh);
    ReferencePeers reference(v0v2_triangles(reused_mesh), reused_mesh.num_vertices);
    for (unsigned i = 0; i < reps; ++i)
    {
        QuadMesh mesh;
        timed(t.conn_fresh.wall, t.conn_fresh.cpu, [&] { build(mesh); });
        timed(t.conn_reused.wall, t.conn_reused.cpu, [&] { build(reused_mesh); });
        StrategyResult res;
        timed(t.split_default.wall, t.split_default.cpu, [&] { res = run_strategy(mesh, StrategyOptions{}); });
        // The paper's split alone, as issue 2 defines it.
        std::vector<uint8_t> bits;
        timed(t.split_random.wall, t.split_random.cpu, [&] {
            bits = random_diagonals(mesh.num_faces(), 1);
            hamiltonian_split(mesh, bits);
        });
        if (i == 0) extract_strip(reused_mesh, bits, reused_strip);
        Strip s;
        timed(t.strip_fresh.wall, t.strip_fresh.cpu, [&] { extract_strip(mesh, bits, s); });
        timed(t.strip_reused.wall, t.strip_reused.cpu, [&] { extract_strip(reused_mesh, bits, reused_strip); });
        reference.time_once();
    }
    t.peers = std::move(reference.clocks);
    return t;
}

// Median wall and CPU ms of a pipeline: the sum of its stages' medians.
struct Pipeline
{
    const char* name;
    double wall = 0, cpu = 0;
    Pipeline(const char* n, std::initializer_list<const Stage*> stages) : name(n)
    {
        for (const Stage* s : stages)
        {
            wall += median(s->wall);
            cpu += median(s->cpu);
        }
    }
};

std::vector<Pipeline> pipelines(const Throughput& t)
{
    return {{"connectivity + paper's split + strip, fresh objects", {&t.conn_fresh, &t.split_random, &t.strip_fresh}},
            {"connectivity + paper's split + strip, reused objects",
             {&t.conn_reused, &t.split_random, &t.strip_reused}},
            {"connectivity + default strategy + strip, fresh objects",
             {&t.conn_fresh, &t.split_default, &t.strip_fresh}}};
}

double mb(double bytes) { return bytes / 1e6; }

// The end-to-end section: strip rows with the CLI's stage times, subdiv rows against the run
// without output (the issue 18 targets are ratios to it).
std::string end_to_end_markdown(const EndToEnd& e, unsigned reps)
{
    std::ostringstream md;
    md << "\n## End to end: the CLI as a user runs it\n\n"
       << "Each command runs as a child process of this binary, " << reps
       << " times (outputs removed before each run, outside the timing); medians. Wall: from spawn to "
          "exit; peak RSS: the child's ru_maxrss (wait4); stage times: the command's own --json. IN is the "
          "1000 x 1000 torus OBJ from `hamstrip gen torus 1000 1000` for strip, "
          "keenan_blub_quadrangulated.obj for subdiv. MB are 10^6 bytes.\n";
    for (const std::string& n : e.notes)
        md << "\n- " << n << "\n";
    bool header = false;
    for (const EndToEndRow& r : e.rows)
    {
        if (r.command.rfind("strip", 0) != 0) continue;
        if (!header)
            md << "\n| command | input MB | wall ms | peak RSS MB | load ms | load MB/s | connectivity + analysis + "
                  "split + strip ms | write ms | written MB | write MB/s | total ms (--json) |\n"
               << "|---|---|---|---|---|---|---|---|---|---|---|\n";
        header = true;
        const nlohmann::json& t = r.time_ms;
        const double load = t.value("load", 0.0), write = t.value("write", 0.0);
        const double core = t.value("connectivity", 0.0) + t.value("analysis", 0.0) + t.value("split", 0.0) +
                            t.value("strip", 0.0);
        md << "| `" << r.command << "` | " << fmt(mb(double(r.input_bytes)), 1) << " | "
           << fmt(median(r.wall_ms), 0) << " | " << fmt(median(r.peak_mb), 0) << " | " << fmt(load, 0) << " | "
           << fmt(mb(double(r.input_bytes)) / load * 1e3, 0) << " | " << fmt(core, 0) << " | " << fmt(write, 0)
           << " | " << fmt(mb(double(r.output_bytes)), 1) << " | "
           << (r.output_bytes ? fmt(mb(double(r.output_bytes)) / write * 1e3, 0) : std::string("-")) << " | "
           << fmt(t.value("total", 0.0), 0) << " |\n";
    }
    const EndToEndRow* plain = nullptr;
    header = false;
    for (const EndToEndRow& r : e.rows)
    {
        if (r.command.rfind("subdiv", 0) != 0) continue;
        if (!plain) plain = &r;
        if (!header)
            md << "\n| command | wall s | peak RSS MB | refine + connectivity + strip s (all levels) | rest of the "
                  "wall s | written MB | wall / without output | peak RSS / without output | written MB per "
                  "extra second |\n"
               << "|---|---|---|---|---|---|---|---|---|\n";
        header = true;
        const double wall = median(r.wall_ms), extra = wall - median(plain->wall_ms);
        md << "| `" << r.command << "` | " << fmt(wall / 1e3, 2) << " | " << fmt(median(r.peak_mb), 0) << " | "
           << fmt(r.core_ms / 1e3, 2) << " | " << fmt((wall - r.core_ms) / 1e3, 2) << " | "
           << fmt(mb(double(r.output_bytes)), 1) << " | " << fmt(wall / median(plain->wall_ms), 2) << " | "
           << fmt(median(r.peak_mb) / median(plain->peak_mb), 2) << " | "
           << (r.output_bytes && extra > 0 ? fmt(mb(double(r.output_bytes)) / extra * 1e3, 0) : std::string("-"))
           << " |\n";
    }
    return md.str();
}

nlohmann::json end_to_end_json(const EndToEnd& e)
{
    nlohmann::json rows = nlohmann::json::array();
    for (const EndToEndRow& r : e.rows)
        rows.push_back({{"command", r.command},
                        {"input", r.input},
                        {"input_bytes", r.input_bytes},
                        {"output_bytes", r.output_bytes},
                        {"wall_ms", r.wall_ms},
                        {"peak_rss_mb", r.peak_mb},
                        {"time_ms", r.time_ms},
                        {"core_ms", r.core_ms}});
    return {{"rows", rows}, {"notes", e.notes}};
}

} // namespace

std::vector<std::string> default_meshes(const std::string& models_dir, bool quick)
{
    std::vector<std::string> m = {"torus:50:50", "torus:300:300"};
    if (!quick) m.push_back("torus:1000:1000");
    m.push_back("cube:5");
    if (!quick) m.push_back("cube:7");
    m.insert(m.end(), {"klein:100:60", "genus:2:16", "genus:3:16"});
    std::vector<std::string> files;
    if (std::filesystem::is_directory(models_dir))
        for (const auto& e : std::filesystem::directory_iterator(models_dir))
            if (e.path().extension() == ".obj") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    m.insert(m.end(), files.begin(), files.end());
    return m;
}

Report run_bench(const BenchConfig& config)
{
    const unsigned reps = std::max(1u, config.quick ? 1u : config.reps);
    const std::vector<std::string> specs =
        config.meshes.empty() ? default_meshes(config.models_dir, config.quick) : config.meshes;
    // The CLI as a user runs it: seconds to minutes of child processes, so not in a quick run.
    // First, while this process is small: a child's ru_maxrss starts from its parent's peak
    // (posix_spawn shares the parent's memory until the exec, whose peak the kernel carries over).
    EndToEnd e2e;
    if (config.quick)
        e2e.notes.push_back("end-to-end rows skipped: --quick");
    else
        e2e = run_end_to_end(config.models_dir, reps);
    std::vector<MeshEntry> meshes;
    for (const std::string& spec : specs)
    {
        MeshEntry e;
        e.name = display_name(spec);
        const PolyMesh poly = load(spec);
        const Diagnostic d = build_quad_mesh(poly.num_vertices(), poly.face_sizes, poly.indices, e.mesh);
        if (!d.ok()) throw std::runtime_error(spec + ": " + d.message());
        e.two_colorable = !two_coloring(e.mesh).empty();
        e.min_flip_set = min_flip_set_size(e.mesh);
        std::fprintf(stderr, "bench: %s (%u quads)\n", e.name.c_str(), e.mesh.num_faces());
        for (const OurStrategy& s : our_strategies())
            e.orders.push_back(run_ours(e.mesh, s, reps));
        for (OrderResult& r : run_peers(v0v2_triangles(e.mesh), e.mesh.num_vertices, reps))
            e.orders.push_back(std::move(r));
        meshes.push_back(std::move(e));
    }
    std::fprintf(stderr, "bench: throughput on the 1000 x 1000 torus\n");
    const Throughput tp = measure_throughput(reps);

    // ---- aggregates over the meshes of 2,000 faces or more (the paper's table) ----
    std::vector<const MeshEntry*> large;
    for (const MeshEntry& e : meshes)
        if (e.mesh.num_faces() >= 2000) large.push_back(&e);
    std::vector<std::string> order_names;
    for (const OrderResult& r : meshes.empty() ? std::vector<OrderResult>{} : meshes[0].orders)
        order_names.push_back(r.order);
    struct Agg
    {
        double acmr[3] = {0, 0, 0}, idx = 0, swaps = 0, mtri = 0, mtri_cpu = 0;
        uint64_t flips = 0;
        size_t n = 0;
    };
    auto find = [](const MeshEntry& e, const std::string& name) -> const OrderResult*
    {
        for (const OrderResult& r : e.orders)
            if (r.order == name && r.available) return &r;
        return nullptr;
    };
    std::vector<Agg> agg(order_names.size());
    for (size_t i = 0; i < order_names.size(); ++i)
        for (const MeshEntry* e : large)
            if (const OrderResult* r = find(*e, order_names[i]))
            {
                for (int k = 0; k < 3; ++k)
                    agg[i].acmr[k] += r->acmr[k];
                agg[i].idx += r->indices_per_triangle;
                agg[i].swaps += r->swaps_per_triangle;
                agg[i].flips += r->flips;
                agg[i].mtri += 2.0 * e->mesh.num_faces() / median(r->ms) / 1e3;
                agg[i].mtri_cpu += 2.0 * e->mesh.num_faces() / median(r->cpu_ms) / 1e3;
                ++agg[i].n;
            }
    for (Agg& a : agg)
        if (a.n)
        {
            for (double& x : a.acmr)
                x /= double(a.n);
            a.idx /= double(a.n), a.swaps /= double(a.n), a.mtri /= double(a.n), a.mtri_cpu /= double(a.n);
        }
    auto agg_of = [&](const std::string& name) -> const Agg&
    {
        const size_t i =
            size_t(std::find(order_names.begin(), order_names.end(), name) - order_names.begin());
        return agg.at(i);
    };

    // ---- targets of issue 3 ----
    struct Target
    {
        std::string what, measured;
        bool met;
    };
    std::vector<Target> targets;
    const int ks[3] = {16, 32, 64};
    for (const char* paper : {"valence (spiral)", "spiral (spiral)", "random"})
    {
        const Agg& a = agg_of(paper);
        targets.push_back({std::string("paper strategy `") + paper + "`: averages <= 0.70 / 0.64 / 0.60",
                           fmt(a.acmr[0]) + " / " + fmt(a.acmr[1]) + " / " + fmt(a.acmr[2]),
                           a.acmr[0] <= 0.70 && a.acmr[1] <= 0.64 && a.acmr[2] <= 0.60});
    }
    const double cache_avg_target[3] = {0.62, 0.57, 0.545};
    for (int k = 0; k < 3; ++k)
    {
        const std::string ours = "cache k=" + std::to_string(ks[k]);
        const std::string peer = "meshopt_optimizeVertexCacheFifo k=" + std::to_string(ks[k]);
        size_t wins = 0;
        for (const MeshEntry* e : large)
            wins += find(*e, ours)->acmr[k] <= find(*e, peer)->acmr[k];
        targets.push_back({"`cache` at K=" + std::to_string(ks[k]) +
                               ": ACMR_K <= optimizeVertexCacheFifo(K) on >= 80% of meshes",
                           std::to_string(wins) + " of " + std::to_string(large.size()),
                           wins * 5 >= large.size() * 4});
        const double avg = agg_of(ours).acmr[k];
        targets.push_back(
            {"`cache` at K=" + std::to_string(ks[k]) + ": average ACMR_K <= " + fmt(cache_avg_target[k], 3),
             fmt(avg) + " (meshopt Fifo: " + fmt(agg_of(peer).acmr[k]) + ")", avg <= cache_avg_target[k]});
    }
    {
        const Agg& d = agg_of("default (bands)");
        const Agg& vc = agg_of("meshopt_optimizeVertexCache");
        targets.push_back({"default: averages <= 0.66 / 0.60 / 0.57",
                           fmt(d.acmr[0]) + " / " + fmt(d.acmr[1]) + " / " + fmt(d.acmr[2]),
                           d.acmr[0] <= 0.66 && d.acmr[1] <= 0.60 && d.acmr[2] <= 0.57});
        targets.push_back({"default: better than meshopt_optimizeVertexCache at every size",
                           "meshopt " + fmt(vc.acmr[0]) + " / " + fmt(vc.acmr[1]) + " / " + fmt(vc.acmr[2]),
                           d.acmr[0] < vc.acmr[0] && d.acmr[1] < vc.acmr[1] && d.acmr[2] < vc.acmr[2]});
        const Agg& s = agg_of("short");
        targets.push_back({"`short`: averages <= 1.25 GL indices/triangle at ACMR16 <= 0.66",
                           fmt(s.idx) + " indices at " + fmt(s.acmr[0]), s.idx <= 1.25 && s.acmr[0] <= 0.66});
        targets.push_back({"`short` goal: 1.10 indices/triangle at ACMR16 0.66",
                           fmt(s.idx) + " at " + fmt(s.acmr[0]), s.idx <= 1.10 && s.acmr[0] <= 0.66});
    }
    {
        bool zero = true, within = true;
        size_t colourable = 0;
        for (const MeshEntry& e : meshes)
            for (const OrderResult& r : e.orders)
            {
                if (!r.strip || r.order == "random") continue;
                within = within && r.flips <= e.min_flip_set && !r.fell_back;
                const bool band =
                    r.order.rfind("default", 0) == 0 || r.order.rfind("cache", 0) == 0 || r.order == "short";
                if (band && e.two_colorable) zero = zero && r.flips == 0;
            }
        for (const MeshEntry& e : meshes)
            colourable += e.two_colorable;
        targets.push_back({"flips: zero on every 2-colourable mesh (band strategies, sec. 6.3 construction)",
                           std::to_string(colourable) + " 2-colourable meshes", zero});
        targets.push_back({"flips: only in S, at most C+F-V (every forest-based strategy, no fallback)",
                           std::to_string(meshes.size()) + " meshes", within});
    }
    // Speed targets in thread CPU time (the work itself), wall time beside it: on this shared
    // machine wall time also counts the other processes' turns on the core.
    std::string cache_speed;
    bool cache_fast = false;
    for (const MeshEntry& e : meshes)
        if (e.name == "torus:1000:1000")
        {
            cache_fast = true;
            std::string wall;
            for (uint32_t k : {16u, 32u, 64u})
            {
                const OrderResult* r = find(e, "cache k=" + std::to_string(k));
                const double cpu = 2.0 * e.mesh.num_faces() / median(r->cpu_ms) / 1e3;
                cache_fast = cache_fast && cpu >= 5;
                cache_speed += (k == 16 ? "" : " / ") + fmt(cpu, 1);
                wall += (k == 16 ? "" : " / ") + fmt(2.0 * e.mesh.num_faces() / median(r->ms) / 1e3, 1);
            }
            cache_speed = "k=16 / 32 / 64: " + cache_speed + " M triangles/s CPU (wall: " + wall + ")";
        }
    if (!cache_speed.empty())
        targets.push_back(
            {"speed: `cache` >= 5 M triangles/s (1000 x 1000 torus, strategy + split + strip, every k)",
             cache_speed, cache_fast});
    {
        const std::vector<Pipeline> p = pipelines(tp);
        auto rate = [&](double ms) { return fmt(tp.triangles / ms / 1e3, 1); };
        targets.push_back({"speed: `strip` connectivity + split + strip >= 30 M triangles/s (1000 x 1000 torus, the "
                           "paper's split, fresh objects)",
                           rate(p[0].cpu) + " M triangles/s CPU (wall " + rate(p[0].wall) + "); reused objects: " +
                               rate(p[1].cpu) + "; default strategy: " + rate(p[2].cpu),
                           tp.triangles / p[0].cpu / 1e3 >= 30});
        // The same target carried over by each reference peer: our speed here times the peer's
        // speed in the notes over its speed here, in the same repetitions. Met when every peer
        // carries it over.
        std::string carried, ratios;
        double lowest = 1e30;
        for (const ReferenceClock& c : tp.peers)
        {
            const double here = tp.triangles / median(c.cpu) / 1e3;
            const double equivalent = tp.triangles / p[0].cpu / 1e3 * c.notes_mtri_per_s / here;
            lowest = std::min(lowest, equivalent);
            carried += (carried.empty() ? "" : " / ") + fmt(equivalent, 1);
            ratios += std::string(ratios.empty() ? "" : "; ") + c.name + " " + fmt(here, 1) + " here, " +
                      fmt(c.notes_mtri_per_s, 1) + " in the notes";
        }
        targets.push_back({"speed, carried over by the notes' peers: the line above at >= 30 M triangles/s on the "
                           "machine of `../shared/notes/peers.md`, each reference peer timed beside it",
                           carried + " M triangles/s there by optimizeVertexCache / Fifo(16) / StripifierT (" +
                               ratios + ")",
                           lowest >= 30});
    }

    // ---- Markdown ----
    std::ostringstream md;
    if (config.quick)
        md << "# Benchmark results, quick run (one repetition): not the published figures\n\n"
           << "Made by `hamstrip bench --quick` (by default a smaller set of meshes), a check that the "
              "benchmark runs. The published figures are docs/results.md, which "
              "`scripts/regenerate_results.sh` makes with the full run.\n\n";
    else
        md << "# Benchmark results\n\n"
           << "Generated by `scripts/regenerate_results.sh`, which builds Release and runs `hamstrip bench "
              "--out docs/results.md`; do not edit by hand. Rerun the script to refresh.\n\n";
    md << "- machine: " << machine() << "\n- build: " << build_type() << "\n- date: " << today()
       << "\n- repetitions: " << reps << " (times: mean and median over them)"
       << "\n- meshoptimizer " << MESHOPTIMIZER_VERSION / 1000 << "." << MESHOPTIMIZER_VERSION % 1000 / 10
       << ", OpenMesh " << OM_GET_VER << "." << OM_GET_MAJ
       << "\n- ACMR: FIFO misses per triangle from hamstrip's simulator, each figure cross-checked equal to "
          "`meshopt_analyzeVertexCache(..., k, 0, 0)` ("
       << crosschecks_done() << " comparisons, all equal)"
       << "\n- peers run on the (v0,v2) triangulation of the quads, in this process\n\n";
    md << "## Averages over the " << large.size() << " meshes with 2,000 faces or more\n\n"
       << "| order | ACMR 16 | ACMR 32 | ACMR 64 | indices/tri | swaps/tri | flips (sum) | M tri/s wall "
          "(mean of medians) | M tri/s CPU |\n"
       << "|---|---|---|---|---|---|---|---|---|\n";
    for (size_t i = 0; i < order_names.size(); ++i)
    {
        const Agg& a = agg[i];
        if (!a.n) continue;
        const bool ours = meshes[0].orders[i].strip;
        md << "| " << order_names[i] << (a.n < large.size() ? " (" + std::to_string(a.n) + " meshes)" : "")
           << " | " << fmt(a.acmr[0]) << " | " << fmt(a.acmr[1]) << " | " << fmt(a.acmr[2]) << " | "
           << fmt(a.idx) << " | " << (ours ? fmt(a.swaps) : "-") << " | "
           << (ours ? std::to_string(a.flips) : "-") << " | " << fmt(a.mtri, 1) << " | " << fmt(a.mtri_cpu, 1)
           << " |\n";
    }
    md << "\n## Targets (issue 3)\n\n| target | measured | met |\n|---|---|---|\n";
    for (const Target& t : targets)
        md << "| " << t.what << " | " << t.measured << " | " << (t.met ? "yes" : "**no**") << " |\n";
    md << "\n## Throughput of `hamstrip strip` stages, 1000 x 1000 torus (" << tp.triangles
       << " triangles), median of " << reps
       << "\n\n| stage | ms (mean) | ms (median) | M tri/s (median) | CPU ms (median) | M tri/s CPU "
          "|\n|---|---|---|---|---|---|\n";
    for (const Stage* st : tp.all())
        md << "| " << st->name << " | " << fmt(mean(st->wall), 1) << " | " << fmt(median(st->wall), 1) << " | "
           << fmt(tp.triangles / median(st->wall) / 1e3, 1) << " | " << fmt(median(st->cpu), 1) << " | "
           << fmt(tp.triangles / median(st->cpu) / 1e3, 1) << " |\n";
    for (const Pipeline& p : pipelines(tp))
        md << "| **" << p.name << "** | | " << fmt(p.wall, 1) << " | " << fmt(tp.triangles / p.wall / 1e3, 1)
           << " | " << fmt(p.cpu, 1) << " | " << fmt(tp.triangles / p.cpu / 1e3, 1) << " |\n";
    for (const ReferenceClock& c : tp.peers)
        md << "| peer, in the same repetitions: " << c.name << " (notes: " << fmt(c.notes_mtri_per_s, 1)
           << " M tri/s) | " << fmt(mean(c.wall), 1) << " | " << fmt(median(c.wall), 1) << " | "
           << fmt(tp.triangles / median(c.wall) / 1e3, 1) << " | " << fmt(median(c.cpu), 1) << " | "
           << fmt(tp.triangles / median(c.cpu) / 1e3, 1) << " |\n";
    md << end_to_end_markdown(e2e, reps);
    md << "\n## Per mesh\n";
    for (const MeshEntry& e : meshes)
    {
        md << "\n### " << e.name << "\n\n"
           << e.mesh.num_faces() << " quads, " << used_vertex_count(e.mesh) << " vertices, "
           << (e.two_colorable ? "2-colourable" : "not 2-colourable") << ", |S| = C+F-V = " << e.min_flip_set
           << "\n\n"
           << "| order | ACMR 16 | ACMR 32 | ACMR 64 | indices/tri | swaps/tri | flips | ms mean | ms median "
              "| M tri/s | CPU ms median |\n"
           << "|---|---|---|---|---|---|---|---|---|---|---|\n";
        for (const OrderResult& r : e.orders)
        {
            if (!r.available)
            {
                md << "| " << r.order << " | n/a: " << r.note << " ||||||||||\n";
                continue;
            }
            md << "| " << r.order << " | " << fmt(r.acmr[0]) << " | " << fmt(r.acmr[1]) << " | "
               << fmt(r.acmr[2]) << " | " << fmt(r.indices_per_triangle) << " | "
               << (r.strip ? fmt(r.swaps_per_triangle) : "-") << " | "
               << (r.strip ? std::to_string(r.flips) + (r.fell_back ? " (fallback S=F)" : "") : "-") << " | "
               << fmt(mean(r.ms), 2) << " | " << fmt(median(r.ms), 2) << " | "
               << fmt(2.0 * e.mesh.num_faces() / median(r.ms) / 1e3, 1) << " | " << fmt(median(r.cpu_ms), 2)
               << " |\n";
        }
    }

    // ---- JSON ----
    nlohmann::json j;
    j["machine"] = machine();
    j["build"] = build_type();
    j["date"] = today();
    j["repetitions"] = reps;
    j["crosschecks"] = crosschecks_done();
    for (const MeshEntry& e : meshes)
    {
        nlohmann::json m;
        m["name"] = e.name;
        m["faces"] = e.mesh.num_faces();
        m["vertices"] = used_vertex_count(e.mesh);
        m["two_colorable"] = e.two_colorable;
        m["min_flip_set"] = e.min_flip_set;
        for (const OrderResult& r : e.orders)
        {
            nlohmann::json o;
            o["order"] = r.order;
            o["available"] = r.available;
            if (!r.available)
            {
                o["note"] = r.note;
                m["orders"].push_back(o);
                continue;
            }
            o["acmr"] = {{"16", r.acmr[0]}, {"32", r.acmr[1]}, {"64", r.acmr[2]}};
            o["indices_per_triangle"] = r.indices_per_triangle;
            if (r.strip)
            {
                o["swaps_per_triangle"] = r.swaps_per_triangle;
                o["flips"] = r.flips;
                o["flip_candidates"] = r.flip_candidates;
                o["fell_back"] = r.fell_back;
            }
            o["ms"] = r.ms;
            o["ms_mean"] = mean(r.ms);
            o["ms_median"] = median(r.ms);
            o["cpu_ms"] = r.cpu_ms;
            m["orders"].push_back(o);
        }
        j["meshes"].push_back(m);
    }
    for (size_t i = 0; i < order_names.size(); ++i)
        if (agg[i].n)
            j["averages_2000_faces_or_more"][order_names[i]] = {
                {"meshes", agg[i].n},
                {"acmr", {{"16", agg[i].acmr[0]}, {"32", agg[i].acmr[1]}, {"64", agg[i].acmr[2]}}},
                {"indices_per_triangle", agg[i].idx},
                {"mtri_per_s", agg[i].mtri},
                {"mtri_per_s_cpu", agg[i].mtri_cpu}};
    for (const Target& t : targets)
        j["targets"].push_back({{"target", t.what}, {"measured", t.measured}, {"met", t.met}});
    nlohmann::json stages = nlohmann::json::array();
    for (const Stage* st : tp.all())
        stages.push_back({{"stage", st->name}, {"ms", st->wall}, {"cpu_ms", st->cpu}});
    nlohmann::json peers = nlohmann::json::array();
    for (const ReferenceClock& c : tp.peers)
        peers.push_back(
            {{"peer", c.name}, {"notes_mtri_per_s", c.notes_mtri_per_s}, {"ms", c.wall}, {"cpu_ms", c.cpu}});
    j["throughput_torus_1000"] = {{"triangles", tp.triangles}, {"stages", stages}, {"reference_peers", peers}};
    j["end_to_end"] = end_to_end_json(e2e);
    return {md.str(), j.dump(1) + "\n"};
}

} // namespace hamstrip::bench

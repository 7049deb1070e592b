// The measurements of `hamstrip scale` (scale.h): time per triangle and peak memory per face of
// the core pipeline from 10k to 16M faces, generated tori and real models subdivided.
//
// Each size runs in a child process of its own (fork), so the peak RSS it reports belongs to
// that size alone: the child builds the face list, notes its resident memory, runs
// connectivity + split + strip, and reports the peak (getrusage) over that baseline.
//
// Repetitions after the first are "warm": the child tells malloc to keep the memory it frees
// (keep_freed_memory, heap_policy.h), so they time the algorithms on memory the process
// already owns, at every size.
// Without that, glibc returns blocks over 32 MB to the kernel on free and takes fresh
// zero-filled pages for the next repetition, while smaller blocks are reused: large meshes
// would pay page faults that small ones do not, which measures the allocator, not linearity.
// The first repetition ("cold", every page new) is reported beside the warm median.
//
// Warm repetitions continue until they add up to min_warm_ms, so that a small mesh is timed in
// its steady state too. Four of them were not enough: on the 100 x 100 torus a process's
// repetitions 2 to 5 ran at 21.8-29.7 ns per triangle (paper's split) and its repetitions from
// the 100th on at 16.2-24.7 (measured 2026-12-18, four processes of 1000 repetitions), so the
// smallest mesh, the denominator of the linearity ratio, came out up to 1.4x too slow.
//
// A small mesh is timed in several processes and the median process is reported: on a shared
// virtual machine the same 10k-face run comes out at two distinct speeds from one process to
// the next (measured: 0.8 or 1.4 ms for its connectivity, about half the processes each, with
// every repetition inside a process alike), which no number of repetitions inside one process
// averages out, and the smallest mesh is the denominator of the linearity ratio.
#include "scale.h"

#include "bench.h" // thread_cpu_ms

#include <cli/heap_policy.h> // the CLI's malloc policy, which the warm repetitions run under
#include <hamstrip/shapes.h>
#include <hamstrip/strategies.h>
#include <hamstrip/subdiv.h>
#include <io/mesh_reader.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <stdexcept>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace hamstrip::bench
{
namespace
{

// One row: a mesh and the measured figures (medians over repetitions).
struct Row
{
    std::string mesh, strategy;
    uint64_t faces = 0;
    double connectivity_ms = 0, split_ms = 0, strip_ms = 0; // warm: median of repetitions 2..n
    double cold_ms = 0;                                     // all three stages, first repetition
    unsigned warm_reps = 0;                                 // repetitions the warm medians are of
    double core_peak_bytes_per_face = 0;                    // peak RSS over the input face list, per face
    double input_bytes_per_face = 0;                        // the face list itself (16 bytes a quad)
    unsigned processes = 1;                                 // processes the row is the median of
    double warm_ns_min = 0, warm_ns_max = 0; // warm ns per triangle: fastest and slowest process
};

double warm_ns_per_triangle(const Row& r)
{
    return (r.connectivity_ms + r.split_ms + r.strip_ms) * 1e6 / double(2 * r.faces);
}

long current_rss_kb()
{
    std::ifstream in("/proc/self/statm");
    long pages_total = 0, resident = 0;
    in >> pages_total >> resident;
    return resident * (::sysconf(_SC_PAGESIZE) / 1024);
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}

// Runs in the child: everything after the face list is built.
Row measure(const std::string& name, const PolyMesh& mesh, const std::string& strategy, const ScaleOptions& o)
{
    Row r;
    r.mesh = name;
    r.strategy = strategy;
    r.faces = mesh.num_faces();
    r.input_bytes_per_face = double(mesh.indices.size() * sizeof(uint32_t)) / double(r.faces);
    std::vector<double> conn, split, strip;
    const long base_kb = current_rss_kb();
    cli::keep_freed_memory(); // see the top of this file
    double warm_ms = 0;
    const unsigned reps = o.reps;
    for (unsigned rep = 0; rep < reps || (reps > 1 && warm_ms < o.min_warm_ms && rep < o.max_reps); ++rep)
    {
        std::vector<uint32_t> quads = mesh.indices; // the core takes its own copy by move
        const double t0 = thread_cpu_ms();
        QuadMesh q;
        const Diagnostic d = build_quad_mesh(mesh.num_vertices(), std::move(quads), q);
        if (!d.ok()) throw std::logic_error(name + ": " + d.message());
        const double t1 = thread_cpu_ms();
        StrategyOptions so;
        so.name = strategy;
        const StrategyResult s = run_strategy(q, so);
        const double t2 = thread_cpu_ms();
        Strip out;
        if (!extract_strip(q, s.bits, out)) throw std::logic_error(name + ": no single strip");
        const double t3 = thread_cpu_ms();
        if (rep == 0)
        {
            r.cold_ms = t3 - t0;
            if (reps > 1) continue;
        }
        conn.push_back(t1 - t0);
        split.push_back(t2 - t1);
        strip.push_back(t3 - t2);
        warm_ms += t3 - t0;
    }
    rusage u{};
    ::getrusage(RUSAGE_SELF, &u);
    r.warm_reps = unsigned(conn.size());
    r.connectivity_ms = median(conn);
    r.split_ms = median(split);
    r.strip_ms = median(strip);
    r.core_peak_bytes_per_face = double(u.ru_maxrss - base_kb) * 1024.0 / double(r.faces);
    return r;
}

// Builds a mesh from its spec in the child: torus:N:M or subdivide:FILE:L.
PolyMesh build_mesh(const std::string& spec, const std::string& models)
{
    if (spec.rfind("torus:", 0) == 0)
    {
        unsigned n = 0, m = 0;
        std::sscanf(spec.c_str(), "torus:%u:%u", &n, &m);
        return make_torus(n, m);
    }
    const size_t a = spec.find(':'), b = spec.rfind(':');
    const std::string file = models + "/" + spec.substr(a + 1, b - a - 1);
    subdiv::RefineOptions o;
    o.levels = uint32_t(std::stoul(spec.substr(b + 1)));
    subdiv::Hierarchy h;
    io::ReadResult cage = io::read_mesh(file);
    if (!cage.ok) throw std::runtime_error(cage.message);
    const std::string error = subdiv::refine_uniform(cage.mesh, o, h);
    if (!error.empty()) throw std::runtime_error(file + ": " + error);
    PolyMesh m;
    m.positions = std::move(h.levels.back().positions);
    m.indices = std::move(h.levels.back().indices);
    m.face_sizes.assign(m.indices.size() / 4, 4);
    return m;
}

// Forks a child per (mesh, strategy); the child prints one JSON row on a pipe.
bool run_child(const std::string& spec, const std::string& strategy, const ScaleOptions& o, Row& row)
{
    int fd[2];
    if (::pipe(fd) != 0) return false;
    const pid_t pid = ::fork();
    if (pid == 0)
    {
        ::close(fd[0]);
        int code = 0;
        try
        {
            const PolyMesh mesh = build_mesh(spec, o.models);
            const Row r = measure(spec, mesh, strategy, o);
            const nlohmann::json j = {{"faces", r.faces},
                                      {"connectivity_ms", r.connectivity_ms},
                                      {"split_ms", r.split_ms},
                                      {"strip_ms", r.strip_ms},
                                      {"cold_ms", r.cold_ms},
                                      {"warm_repetitions", r.warm_reps},
                                      {"core_peak_bytes_per_face", r.core_peak_bytes_per_face},
                                      {"input_bytes_per_face", r.input_bytes_per_face}};
            const std::string text = j.dump();
            if (::write(fd[1], text.data(), text.size()) < 0) code = 1;
        }
        catch (const std::exception& e)
        {
            std::fprintf(stderr, "hamstrip scale: %s: %s\n", spec.c_str(), e.what());
            code = 1;
        }
        ::close(fd[1]);
        ::_exit(code);
    }
    ::close(fd[1]);
    std::string text;
    char buf[4096];
    for (ssize_t n; (n = ::read(fd[0], buf, sizeof buf)) > 0;)
        text.append(buf, size_t(n));
    ::close(fd[0]);
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || text.empty()) return false;
    const nlohmann::json j = nlohmann::json::parse(text);
    row.mesh = spec;
    row.strategy = strategy;
    row.faces = j["faces"];
    row.connectivity_ms = j["connectivity_ms"];
    row.split_ms = j["split_ms"];
    row.strip_ms = j["strip_ms"];
    row.cold_ms = j["cold_ms"];
    row.warm_reps = j["warm_repetitions"];
    row.core_peak_bytes_per_face = j["core_peak_bytes_per_face"];
    row.input_bytes_per_face = j["input_bytes_per_face"];
    return true;
}

// The median of the processes' rows by total warm time (its stage times together, so they
// add up), with the median cold time and the largest peak memory of them all.
Row median_process(std::vector<Row> runs)
{
    std::sort(runs.begin(), runs.end(),
              [](const Row& a, const Row& b) { return warm_ns_per_triangle(a) < warm_ns_per_triangle(b); });
    Row out = runs[runs.size() / 2];
    std::vector<double> cold;
    for (const Row& r : runs)
    {
        cold.push_back(r.cold_ms);
        out.core_peak_bytes_per_face = std::max(out.core_peak_bytes_per_face, r.core_peak_bytes_per_face);
    }
    out.cold_ms = median(cold);
    out.processes = unsigned(runs.size());
    out.warm_ns_min = warm_ns_per_triangle(runs.front());
    out.warm_ns_max = warm_ns_per_triangle(runs.back());
    return out;
}

} // namespace

Report run_scale(const ScaleOptions& o)
{
    // Tori from 10k to 16M faces, and real models subdivided to about 4M and 16M faces
    // (bob 5,344 x 4^5 = 5.5M; gargoyle 4,115 x 4^6 = 16.9M).
    std::vector<std::string> specs = {"torus:100:100",
                                      "torus:316:316",
                                      "torus:1000:1000",
                                      "torus:2000:2000",
                                      "torus:4000:4000",
                                      "subdivide:keenan_bob_quad.obj:5",
                                      "subdivide:quadriflow_gargoyle.obj:6"};
    std::vector<Row> rows;
    for (const std::string& strategy : {std::string("random"), std::string("default")})
        for (const std::string& spec : specs)
        {
            // Skip what would pass --max-faces before building it (tori: N*M; the subdivided
            // models are about 5.5M and 16.9M faces).
            unsigned n = 0, m = 0;
            const uint64_t estimate = std::sscanf(spec.c_str(), "torus:%u:%u", &n, &m) == 2 ? uint64_t(n) * m
                                      : spec.back() == '5'                                  ? 5'500'000u
                                                                                            : 16'900'000u;
            if (estimate > o.max_faces) continue;
            const unsigned processes = estimate < o.large_faces ? o.small_processes : o.large_processes;
            std::fprintf(stderr, "hamstrip scale: %s, %s (%u processes)\n", spec.c_str(), strategy.c_str(),
                         processes);
            std::vector<Row> runs;
            for (unsigned p = 0; p < processes; ++p)
            {
                Row r;
                if (!run_child(spec, strategy, o, r)) break;
                runs.push_back(r);
            }
            if (runs.size() != processes)
            {
                std::fprintf(stderr, "hamstrip scale: %s skipped (see above)\n", spec.c_str());
                continue;
            }
            rows.push_back(median_process(std::move(runs)));
        }

    char date[64];
    const std::time_t now = std::time(nullptr);
    std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    std::string md =
        "# Scale: time per triangle and memory per face\n\nGenerated by "
        "`scripts/regenerate_results.sh`, which builds Release and runs `hamstrip scale --out "
        "docs/scale.md`; do not edit by hand. Release build, one thread, date " +
        std::string(date) + ", thread CPU time, " + std::to_string(o.reps) +
        " repetitions or more. Each row runs in processes of its own; *core peak* is the peak "
        "resident "
        "memory of connectivity + strategy + split + strip over the resident memory with the "
        "face list already built, divided by the number of faces. Times are from face list to "
        "strip; ns per triangle = (connectivity + split + strip) / 2F. The stage times and *warm* "
        "are the median of the repetitions after the first (at least " +
        std::to_string(o.reps - 1) + ", and on small meshes as many as add up to " +
        std::to_string(int(o.min_warm_ms)) +
        " ms, so that they too are timed in their steady state), on memory the process "
        "already owns (malloc keeps what it frees); *cold* is the first "
        "repetition, where every page is new to the process. Each row is the median of " +
        std::to_string(o.small_processes) + " processes below " + std::to_string(o.large_faces) +
        " faces and of " + std::to_string(o.large_processes) +
        " from there up, by total warm time (cold: the median cold time; core peak: the largest), "
        "since one process's speed on this shared machine is not the next one's (see "
        "tools/bench/scale.cpp); *processes* gives the fastest and slowest process's warm "
        "ns per triangle.\n\n"
        "| mesh | strategy | faces | connectivity ms | split ms | strip ms | ns / triangle warm | "
        "processes (warm ns / triangle) | ns / triangle cold | core peak bytes / face |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n";
    nlohmann::json j = nlohmann::json::array();
    for (const Row& r : rows)
    {
        const double ns_per_tri = warm_ns_per_triangle(r);
        const double cold_ns = r.cold_ms * 1e6 / double(2 * r.faces);
        char line[512];
        std::snprintf(line, sizeof line,
                      "| %s | %s | %llu | %.1f | %.1f | %.1f | %.1f | %u: %.1f - %.1f | %.1f | %.0f |\n",
                      r.mesh.c_str(), r.strategy.c_str(), (unsigned long long)r.faces, r.connectivity_ms,
                      r.split_ms, r.strip_ms, ns_per_tri, r.processes, r.warm_ns_min, r.warm_ns_max, cold_ns,
                      r.core_peak_bytes_per_face);
        md += line;
        j.push_back({{"mesh", r.mesh},
                     {"strategy", r.strategy},
                     {"faces", r.faces},
                     {"connectivity_ms", r.connectivity_ms},
                     {"split_ms", r.split_ms},
                     {"strip_ms", r.strip_ms},
                     {"ns_per_triangle", ns_per_tri},
                     {"ns_per_triangle_cold", cold_ns},
                     {"core_peak_bytes_per_face", r.core_peak_bytes_per_face},
                     {"processes", r.processes},
                     {"warm_repetitions", r.warm_reps},
                     {"ns_per_triangle_fastest_process", r.warm_ns_min},
                     {"ns_per_triangle_slowest_process", r.warm_ns_max}});
    }
    // Linearity over the tori: the largest size over the smallest (the headline ratio), the
    // slowest size over the smallest (growth anywhere in the range), and how far the headline
    // ratio could move within the spread of the processes (fastest large over slowest small,
    // slowest large over fastest small).
    md += "\n## Linearity (target: within 1.5x from 10k to 16M faces) and memory (target: <= 200 bytes per "
          "face)\n\n"
          "Over the tori. *Slowest size* is the largest warm ns per triangle of any size over the smallest "
          "size's; *process spread* is the warm ratio with the fastest and with the slowest processes of "
          "the two sizes against each other. The smallest torus's whole pipeline (about 1.5 MB) runs from "
          "the processor's caches and the 1M-face one's (about 110 MB) from memory, so *largest / 1M* "
          "gives the growth once a mesh is out of the caches.\n\n"
          "| strategy | ns/tri at smallest (warm / cold) | ns/tri at largest torus (warm / cold) | ratio "
          "warm | "
          "ratio cold | slowest size / smallest (warm) | process spread of the warm ratio | "
          "largest / 1M faces (warm) | max core peak bytes/face |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const std::string strategy : {"random", "default"})
    {
        double small[2] = {0, 0}, large[2] = {0, 0}, peak = 0, slowest = 0;
        const Row *rs = nullptr, *rl = nullptr, *rm = nullptr;
        for (const Row& r : rows)
        {
            if (r.strategy != strategy) continue;
            const double ns[2] = {warm_ns_per_triangle(r), r.cold_ms * 1e6 / double(2 * r.faces)};
            peak = std::max(peak, r.core_peak_bytes_per_face);
            if (r.mesh.rfind("torus", 0) != 0) continue;
            slowest = std::max(slowest, ns[0]);
            if (r.faces == 1'000'000) rm = &r;
            if (!rs || r.faces < rs->faces) rs = &r, small[0] = ns[0], small[1] = ns[1];
            if (!rl || r.faces > rl->faces) rl = &r, large[0] = ns[0], large[1] = ns[1];
        }
        if (!rs) continue;
        auto ratio = [](double a, double b) { return b > 0 ? a / b : 0.0; };
        char from_1m[32] = "-";
        if (rm && rl->faces > rm->faces)
            std::snprintf(from_1m, sizeof from_1m, "%.2f", ratio(large[0], warm_ns_per_triangle(*rm)));
        char line[360];
        std::snprintf(line, sizeof line,
                      "| %s | %.1f / %.1f | %.1f / %.1f | %.2f | %.2f | %.2f | %.2f - %.2f | %s | %.0f |\n",
                      strategy.c_str(), small[0], small[1], large[0], large[1], ratio(large[0], small[0]),
                      ratio(large[1], small[1]), ratio(slowest, small[0]),
                      ratio(rl->warm_ns_min, rs->warm_ns_max), ratio(rl->warm_ns_max, rs->warm_ns_min),
                      from_1m, peak);
        md += line;
    }
    return {md, j.dump(2) + "\n"};
}

} // namespace hamstrip::bench

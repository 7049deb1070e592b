// `hamstrip bench`: hamstrip's strategies and the peers (meshoptimizer, OpenMesh) on the same
// meshes in one process, rendered as the report that docs/results.md and docs/results.json hold.
#pragma once

#include "report.h"

#include <hamstrip/hamstrip.h>
#include <hamstrip/shapes.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <ctime>
#include <stdexcept>
#include <string>
#include <vector>

namespace hamstrip::bench
{

// One rendering order of one mesh: ours (a strip) or a peer's (a list or strips).
struct OrderResult
{
    std::string order;     // e.g. "cache k=16", "meshopt_optimizeVertexCacheFifo k=32"
    bool strip = false;    // a single hamstrip strip
    bool available = true; // false: the peer cannot handle this mesh (reason in note)
    std::string note;
    double acmr[3] = {0, 0, 0};      // FIFO 16 / 32 / 64, from our simulator (cross-checked)
    double indices_per_triangle = 3; // 3 for lists; GL strip indices for strips
    double swaps_per_triangle = 0;   // ours only
    uint32_t flips = 0, flip_candidates = 0, min_flip_set = 0; // ours only
    bool fell_back = false;                                    // ours: JoinCycles needed every face
    std::vector<double> ms;                                    // one wall-clock time per repetition
    std::vector<double> cpu_ms;                                // the same runs in thread CPU time
};

// Thread CPU time in ms. On a shared machine wall time also counts the time other processes held
// the core, so both are recorded: wall for what a user waits, CPU for the work itself.
inline double thread_cpu_ms()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

// Runs f once, appending its wall-clock and CPU times in ms.
template <class F> void timed(std::vector<double>& wall, std::vector<double>& cpu, F&& f)
{
    const double c0 = thread_cpu_ms();
    const auto t0 = std::chrono::steady_clock::now();
    f();
    wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    cpu.push_back(thread_cpu_ms() - c0);
}

// The peers, each run on the (v0,v2) triangulation of the quads (peers.cpp).
// `triangles`: 3T indices; every result's ACMR is checked against meshopt_analyzeVertexCache.
std::vector<OrderResult> run_peers(const std::vector<uint32_t>& triangles, uint32_t num_vertices,
                                   unsigned reps);

// The peers whose speed ../shared/notes/peers.md records on the 1000 x 1000 torus, with that
// speed. The notes come from another machine, and this shared one runs the same code several
// times slower or faster from day to day; timing these peers again beside hamstrip, in the same
// run, gives each one's ratio between the two machines, which carries the notes' absolute speed
// targets over to this one.
struct ReferenceClock
{
    const char* name;
    double notes_mtri_per_s; // the notes' figure
    std::vector<double> wall, cpu; // ms, one per run here
};
// The reference peers on one triangle list (the torus's (v0,v2) triangulation), with
// OpenMesh's mesh of it built once, outside every timing, as the notes time StripifierT.
class ReferencePeers
{
public:
    ReferencePeers(std::vector<uint32_t> triangles, uint32_t num_vertices);
    ~ReferencePeers();
    // Runs each reference peer once, appending its times to clocks.
    void time_once();
    std::vector<ReferenceClock> clocks;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// ACMR at 16 / 32 / 64 from fifo_cache_misses, asserted equal to meshopt_analyzeVertexCache(
// ..., k, 0, 0). Throws std::logic_error on any disagreement. Counts every comparison.
void measure_acmr(const std::vector<uint32_t>& triangles, uint32_t num_vertices, double acmr[3]);
uint64_t crosschecks_done();

// Decodes a GL_TRIANGLE_STRIP (degenerate triangles skipped, optional restart index) into a
// triangle list, as a GPU would draw it.
std::vector<uint32_t> gl_strip_triangles(const std::vector<uint32_t>& strip,
                                         uint32_t restart = invalid_index);

// What `hamstrip bench` runs. A mesh is a file (any format the reader takes) or a generator
// spec: torus:N:M, cube:L, klein:N:M, genus:G:R.
struct BenchConfig
{
    std::vector<std::string> meshes; // empty: default_meshes(models_dir, quick)
    std::string models_dir;          // ../shared/models/closed_quad
    unsigned reps = 3;
    bool quick = false; // fewer, smaller meshes, one repetition, no end-to-end rows (end_to_end.h)
};

std::vector<std::string> default_meshes(const std::string& models_dir, bool quick);

// Runs everything and renders the report; prints progress on stderr. Throws std::runtime_error
// naming the mesh on a load failure, std::logic_error on a failed cross-check or invalid strip.
// A quick run's report says so in its first line, so that it is never taken for the published one.
Report run_bench(const BenchConfig& config);

} // namespace hamstrip::bench

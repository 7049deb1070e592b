// The core's own time for the stages hamstrip.strip() runs (connectivity, strategy and split, strip
// walk), for tools/python/bench/overhead.py to set the module's time against: same faces, same
// fresh result objects per call, no Python in the process.
// Usage: hamstrip_core_stages FACES.u32 NUM_VERTICES STRATEGY REPETITIONS [keep]  (raw uint32 quads;
// keep: the CLI's heap policy, heap_policy.h, which hamstrip.keep_freed_memory() sets in Python)
#include <heap_policy.h>

#include <hamstrip/hamstrip.h>
#include <hamstrip/strategies.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
    if (argc != 5 && argc != 6)
        return std::fprintf(stderr, "usage: %s FACES.u32 V STRATEGY REPS [keep]\n", argv[0]), 1;
    if (argc == 6) hamstrip::cli::keep_freed_memory();
    std::ifstream in(argv[1], std::ios::binary | std::ios::ate);
    std::vector<uint32_t> quads(size_t(in.tellg()) / 4);
    in.seekg(0).read(reinterpret_cast<char*>(quads.data()), std::streamsize(quads.size() * 4));
    const auto nv = uint32_t(std::stoul(argv[2]));
    hamstrip::StrategyOptions options;
    options.name = argv[3];
    // Thread CPU time as well as wall time: on a shared machine the wall clock also counts the
    // time other processes had the core.
    auto cpu_ms = []
    {
        timespec ts{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
        return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) / 1e6;
    };
    std::vector<double> ms, cpu;
    for (int rep = 0, reps = std::stoi(argv[4]); rep < reps; ++rep)
    {
        const auto t = std::chrono::steady_clock::now();
        const double c = cpu_ms();
        hamstrip::QuadMesh mesh;
        if (!hamstrip::build_quad_mesh(nv, std::span<const uint32_t>(quads), mesh).ok()) return 2;
        hamstrip::MeshStrip job;
        if (!hamstrip::strip_mesh(mesh, options, job).empty()) return 3;
        cpu.push_back(cpu_ms() - c);
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count());
    }
    std::sort(ms.begin(), ms.end());
    std::sort(cpu.begin(), cpu.end());
    std::printf("{\"median_ms\": %.6f, \"cpu_median_ms\": %.6f}\n", ms[ms.size() / 2], cpu[cpu.size() / 2]);
}

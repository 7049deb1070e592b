// `hamstrip scale`: time per triangle and peak memory per face of the core pipeline from 10k to
// 16M faces (generated tori and real models subdivided), rendered as the report that
// docs/scale.md and docs/scale.json hold. How it measures, and why: scale.cpp.
#pragma once

#include "report.h"

#include <cstdint>
#include <string>

namespace hamstrip::bench
{

struct ScaleOptions
{
    std::string models = "../shared/models/closed_quad"; // the real models to subdivide
    uint64_t max_faces = 17'000'000;                     // meshes larger than this are skipped
    unsigned reps = 5;                                   // at least this many repetitions, the first cold
    double min_warm_ms = 200;     // and warm ones until they add up to this much thread CPU time
    unsigned max_reps = 5000;     // (a bound on the small meshes' repetitions)
    unsigned small_processes = 7; // processes per row below large_faces
    unsigned large_processes = 3; // processes per row from large_faces up
    uint64_t large_faces = 1'000'000;
};

// Runs every size in child processes of its own and renders the report; prints progress (and
// any size it skips, with the child's reason) on stderr. Writes nothing.
Report run_scale(const ScaleOptions& options);

} // namespace hamstrip::bench

// `hamstrip bench`'s end-to-end rows: the CLI's own `strip` and `subdiv` commands, run as a user
// runs them (a child process of this very binary), with their wall time, peak RSS and the stage
// times their --json reports, so that the report shows where a user's time goes beside the
// core-only rows. How, and why: end_to_end.cpp.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace hamstrip::bench
{

// One command line, timed over several runs.
struct EndToEndRow
{
    std::string command; // as typed, with IN / OUT standing for the scratch paths
    std::string input;   // the input's file name
    uint64_t input_bytes = 0;
    uint64_t output_bytes = 0;            // every file the command wrote (median run)
    std::vector<double> wall_ms, peak_mb; // per run: wall clock around the child, its ru_maxrss
    nlohmann::json time_ms;               // the command's "time_ms" (stage medians over the runs)
    double core_ms = 0;                   // subdiv: refine + connectivity + strip over every level
};

struct EndToEnd
{
    std::vector<EndToEndRow> rows;
    std::vector<std::string> notes; // what was skipped, and why
};

// Runs `strip` on the 1000 x 1000 torus OBJ (made with `gen torus 1000 1000`) without output,
// with -o and --strip, and with --gltf; and `subdiv --levels 5 --fine hier` of
// models_dir/keenan_blub_quadrangulated.obj without output, with -o and with --gltf (skipped
// with a note when the model is absent). Each `reps` times, outputs removed between runs, in a
// scratch directory removed afterwards. Throws std::runtime_error with the command and its
// message when a run fails. Call it while the calling process is small: the kernel carries the
// parent's peak RSS into the child's ru_maxrss at the exec.
EndToEnd run_end_to_end(const std::string& models_dir, unsigned reps);

} // namespace hamstrip::bench

// Statistics of a strip as the CLI reports them: the human summary and the JSON objects.
#pragma once

#include <io/strip_file.h>

#include <hamstrip/hamstrip.h>

#include <nlohmann/json.hpp>

#include <string>

namespace hamstrip::cli
{

struct StageTimes
{
    double load = 0, connectivity = 0, analysis = 0, split = 0, strip = 0, write = 0, total = 0;
};

struct StripSummary
{
    std::string strategy;
    uint32_t triangles = 0, strips = 1, cycles_before_join = 0, flips = 0, swaps = 0;
    double acmr16 = 0, acmr32 = 0, acmr64 = 0;
    double gl_indices_per_triangle = 0, swaps_per_triangle = 0;
};

StripSummary summarize(const Strip& strip, const SplitStats& split, const std::string& strategy);
io::StripFile to_strip_file(const Strip& strip);

nlohmann::json mesh_json(const MeshReport& r);
nlohmann::json strip_json(const StripSummary& s);
nlohmann::json times_json(const StageTimes& t);
void print_summary(const std::string& input, const MeshReport& r, const StripSummary& s, const StageTimes& t);

} // namespace hamstrip::cli

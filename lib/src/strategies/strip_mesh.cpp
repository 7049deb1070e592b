// strip_mesh (strategies.h): a named strategy, the split and the strip walk as one call.
#include <hamstrip/strategies.h>

#include <chrono>

namespace hamstrip
{

std::string strip_mesh(const QuadMesh& mesh, const StrategyOptions& options, MeshStrip& out)
{
    using Clock = std::chrono::steady_clock;
    const auto ms = [](Clock::time_point a, Clock::time_point b)
    { return std::chrono::duration<double, std::milli>(b - a).count(); };
    const Clock::time_point start = Clock::now();
    out.chosen = run_strategy(mesh, options);
    const Clock::time_point split = Clock::now();
    out.split_ms = ms(start, split);
    if (out.chosen.split.cycles_after_join != 1)
        return "JoinCycles left " + std::to_string(out.chosen.split.cycles_after_join) +
               " cycles (S = F must always succeed)";
    if (!extract_strip(mesh, out.chosen.bits, out.strip)) return "the split does not define a single cycle";
    out.strip_ms = ms(split, Clock::now());
    return {};
}

} // namespace hamstrip

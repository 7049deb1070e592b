// `hamstrip bench`: strategies against meshoptimizer and OpenMesh; writes docs/results.md and
// the JSON beside it (tools/bench/bench.h).
#include "cli_common.h"
#include "commands.h"

#include <bench/bench.h>

#include <cstdio>
#include <filesystem>

namespace hamstrip::cli
{
namespace
{

struct BenchCliOptions
{
    bench::BenchConfig config;
    std::string out = "docs/results.md";
};

int run_bench_command(BenchCliOptions o)
{
    if (o.config.models_dir.empty())
    {
        // ../shared/models/closed_quad beside the source tree (this file is tools/cli/).
        const std::filesystem::path src = std::filesystem::path(__FILE__).parent_path().parent_path().parent_path();
        o.config.models_dir = (src / ".." / "shared" / "models" / "closed_quad").lexically_normal().string();
    }
    bench::BenchOutput result;
    try
    {
        result = bench::run_bench(o.config);
    }
    catch (const std::logic_error& e)
    {
        throw Error(exit_internal, e.what());
    }
    catch (const std::runtime_error& e)
    {
        throw Error(exit_input, e.what());
    }
    std::filesystem::path json = o.out;
    json.replace_extension(".json");
    write_output(o.out, result.markdown, "");
    write_output(json.string(), result.json, "");
    std::printf("%s\n%s and %s written\n", result.markdown.substr(0, result.markdown.find("\n## Per mesh")).c_str(),
                o.out.c_str(), json.string().c_str());
    return exit_ok;
}

} // namespace

void register_bench(CLI::App& app)
{
    auto o = std::make_shared<BenchCliOptions>();
    CLI::App* c = app.add_subcommand("bench", "Benchmark the strategies against meshoptimizer and OpenMesh "
                                              "(ACMR 16/32/64, strip cost, flips, time)");
    c->add_option("meshes", o->config.meshes,
                  "mesh files or generator specs torus:N:M, cube:L, klein:N:M, genus:G:R (default: the standard set)");
    c->add_option("--reps", o->config.reps, "repetitions per timing")->capture_default_str()->check(CLI::Range(1u, 100u));
    c->add_option("--out", o->out, "Markdown report; the JSON goes beside it")->capture_default_str();
    c->add_option("--models", o->config.models_dir, "folder of closed quad OBJ models (default: ../shared/models/closed_quad)");
    c->add_flag("--quick", o->config.quick, "smaller default set (no 1000x1000 torus, no cube level 7), one repetition");
    commands().push_back({.app = c, .run = [o] { return run_bench_command(*o); }, .keeps_freed_memory = false});
}

} // namespace hamstrip::cli

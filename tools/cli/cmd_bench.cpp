// `hamstrip bench`: the command line of the benchmark (tools/bench/bench.h), strategies against
// meshoptimizer and OpenMesh. The report goes to the terminal; only --out writes it (and the
// JSON beside it) to files.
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
    std::string out; // empty: the terminal
    bool json = false;
};

int run_bench_command(BenchCliOptions o)
{
    if (o.config.models_dir.empty())
    {
        // ../shared/models/closed_quad beside the source tree (this file is tools/cli/).
        const std::filesystem::path src =
            std::filesystem::path(__FILE__).parent_path().parent_path().parent_path();
        o.config.models_dir = (src / ".." / "shared" / "models" / "closed_quad").lexically_normal().string();
    }
    bench::Report report;
    try
    {
        report = bench::run_bench(o.config);
    }
    catch (const std::logic_error& e)
    {
        throw Error(exit_internal, e.what());
    }
    catch (const std::runtime_error& e)
    {
        throw Error(exit_input, e.what());
    }
    if (o.out.empty())
    {
        std::fputs((o.json ? report.json : report.markdown).c_str(), stdout);
        return exit_ok;
    }
    const std::string json = bench::json_beside(o.out);
    write_output(o.out, report.markdown, "");
    write_output(json, report.json, "");
    std::fprintf(stderr, "hamstrip bench: %s and %s written\n", o.out.c_str(), json.c_str());
    // The files hold the whole report; the terminal gets its summary (everything before the
    // per-mesh tables), or the JSON.
    if (o.json)
        std::fputs(report.json.c_str(), stdout);
    else
        std::printf("%s\n", report.markdown.substr(0, report.markdown.find("\n## Per mesh")).c_str());
    return exit_ok;
}

} // namespace

void register_bench(CLI::App& app)
{
    auto o = std::make_shared<BenchCliOptions>();
    CLI::App* c = app.add_subcommand("bench", "Benchmark the strategies against meshoptimizer and OpenMesh "
                                              "(ACMR 16/32/64, strip cost, flips, time); prints the report");
    c->add_option(
        "meshes", o->config.meshes,
        "mesh files or generator specs torus:N:M, cube:L, klein:N:M, genus:G:R (default: the standard set)");
    c->add_option("--reps", o->config.reps, "repetitions per timing")
        ->capture_default_str()
        ->check(CLI::Range(1u, 100u));
    c->add_option("--out", o->out,
                  "write the Markdown report to this file and the JSON beside it (FILE.json)");
    c->add_flag("--json", o->json, "print the JSON report instead of the Markdown");
    c->add_option("--models", o->config.models_dir,
                  "folder of closed quad OBJ models (default: ../shared/models/closed_quad)");
    c->add_flag("--quick", o->config.quick,
                "smaller default set (no 1000x1000 torus, no cube level 7), one repetition; writes no file "
                "without --out");
    commands().push_back(
        {.app = c, .run = [o] { return run_bench_command(*o); }, .keeps_freed_memory = false});
}

} // namespace hamstrip::cli

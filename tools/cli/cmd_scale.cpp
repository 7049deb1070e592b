// `hamstrip scale`: the command line of the scale measurements (tools/bench/scale.h). The report
// goes to the terminal; only --out writes it (and the JSON beside it) to files.
#include "cli_common.h"
#include "commands.h"

#include <bench/scale.h>

#include <cstdio>
#include <stdexcept>

namespace hamstrip::cli
{
namespace
{

struct ScaleCliOptions
{
    bench::ScaleOptions scale;
    std::string out; // empty: the terminal
    bool json = false;
};

int run_scale_command(const ScaleCliOptions& o)
{
    bench::Report report;
    try
    {
        report = bench::run_scale(o.scale);
    }
    catch (const std::logic_error& e)
    {
        throw Error(exit_internal, e.what());
    }
    if (!o.out.empty())
    {
        write_output(o.out, report.markdown, "");
        write_output(bench::json_beside(o.out), report.json, "");
        std::fprintf(stderr, "hamstrip scale: %s and %s written\n", o.out.c_str(),
                     bench::json_beside(o.out).c_str());
    }
    std::fputs((o.json ? report.json : report.markdown).c_str(), stdout);
    return exit_ok;
}

} // namespace

void register_scale(CLI::App& app)
{
    auto o = std::make_shared<ScaleCliOptions>();
    bench::ScaleOptions& s = o->scale;
    CLI::App* c =
        app.add_subcommand("scale", "Measure time per triangle and memory per face from 10k to 16M faces "
                                    "(prints the report; --out writes it)");
    c->add_option("--out", o->out,
                  "write the Markdown report to this file and the JSON beside it (FILE.json)");
    c->add_flag("--json", o->json, "print the JSON report instead of the Markdown");
    c->add_option("--models", s.models, "folder of the real models to subdivide")->capture_default_str();
    c->add_option("--max-faces", s.max_faces, "skip meshes larger than this")->capture_default_str();
    c->add_option(
         "--reps", s.reps,
         "repetitions per mesh, at least: the first is reported as cold, the median of the others as warm")
        ->capture_default_str();
    c->add_option("--min-warm-ms", s.min_warm_ms,
                  "warm repetitions continue until they add up to this much thread CPU time (small meshes)")
        ->capture_default_str();
    commands().push_back(
        {.app = c, .run = [o] { return run_scale_command(*o); }, .keeps_freed_memory = false});
}

} // namespace hamstrip::cli
